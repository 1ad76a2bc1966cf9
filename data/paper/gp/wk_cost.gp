# error against cost
# written by weak cost (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/wk_cost.png'
set title 'Speed against accuracy (d = 2): median (points) and largest (bars) relative error against the exact solve'
set logscale xy
set format y '10^{%L}'
set xlabel 'ns per evaluation of the six entries'
set ylabel 'relative error'
set xrange [*:*]
set yrange [1e-16:10]
set key top right
set offsets graph 0.1, graph 0.3, 0, 0
plot 'data/paper/wk_cost.tsv' u 2:3:3:4 w yerrorbars lt 1 pt 7 ps 1.5 notitle, '' u 2:3:(stringcolumn(1) eq '0' ? 'exact' : stringcolumn(1) eq '1' ? 'white noise' : stringcolumn(1) eq '2' ? 'weak forms' : 'elastic expansion') w labels offset 0,1.5 notitle

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/wk_cost.svg'
set title 'Speed against accuracy (d = 2): median (points) and largest (bars) relative error against the exact solve'
set logscale xy
set format y '10^{%L}'
set xlabel 'ns per evaluation of the six entries'
set ylabel 'relative error'
set xrange [*:*]
set yrange [1e-16:10]
set key top right
set offsets graph 0.1, graph 0.3, 0, 0
plot 'data/paper/wk_cost.tsv' u 2:3:3:4 w yerrorbars lt 1 pt 7 ps 1.5 notitle, '' u 2:3:(stringcolumn(1) eq '0' ? 'exact' : stringcolumn(1) eq '1' ? 'white noise' : stringcolumn(1) eq '2' ? 'weak forms' : 'elastic expansion') w labels offset 0,1.5 notitle

unset output
