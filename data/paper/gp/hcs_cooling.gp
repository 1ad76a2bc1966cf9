# Haff cooling
# written by hcs cooling (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/hcs_cooling.png'
set multiplot layout 1,2 title "Haff's law: solid d = 2, dashed d = 3"
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 't  [{/Symbol l}/v_0(0)]'
set key bottom left
set ylabel 'T(t)/T(0)'
plot [:] [1e-6:2] 'data/paper/hcs_cooling.tsv' u 1:2 w l lt 1  t '{/Symbol a} = 1', 'data/paper/hcs_cooling.tsv' u 1:4 w l lt 2  t '0.95', 'data/paper/hcs_cooling.tsv' u 1:6 w l lt 3  t '0.85', 'data/paper/hcs_cooling.tsv' u 1:8 w l lt 4  t '0.7', 'data/paper/hcs_cooling.tsv' u 1:10 w l lt 1 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:12 w l lt 2 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:14 w l lt 3 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:16 w l lt 4 dt 2 t ''
set ylabel 'collisions per particle, s(t)'
plot 'data/paper/hcs_cooling.tsv' u 1:3 w l lt 1  t '{/Symbol a} = 1', 'data/paper/hcs_cooling.tsv' u 1:5 w l lt 2  t '0.95', 'data/paper/hcs_cooling.tsv' u 1:7 w l lt 3  t '0.85', 'data/paper/hcs_cooling.tsv' u 1:9 w l lt 4  t '0.7', 'data/paper/hcs_cooling.tsv' u 1:11 w l lt 1 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:13 w l lt 2 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:15 w l lt 3 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:17 w l lt 4 dt 2 t ''
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/hcs_cooling.svg'
set multiplot layout 1,2 title "Haff's law: solid d = 2, dashed d = 3"
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 't  [{/Symbol l}/v_0(0)]'
set key bottom left
set ylabel 'T(t)/T(0)'
plot [:] [1e-6:2] 'data/paper/hcs_cooling.tsv' u 1:2 w l lt 1  t '{/Symbol a} = 1', 'data/paper/hcs_cooling.tsv' u 1:4 w l lt 2  t '0.95', 'data/paper/hcs_cooling.tsv' u 1:6 w l lt 3  t '0.85', 'data/paper/hcs_cooling.tsv' u 1:8 w l lt 4  t '0.7', 'data/paper/hcs_cooling.tsv' u 1:10 w l lt 1 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:12 w l lt 2 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:14 w l lt 3 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:16 w l lt 4 dt 2 t ''
set ylabel 'collisions per particle, s(t)'
plot 'data/paper/hcs_cooling.tsv' u 1:3 w l lt 1  t '{/Symbol a} = 1', 'data/paper/hcs_cooling.tsv' u 1:5 w l lt 2  t '0.95', 'data/paper/hcs_cooling.tsv' u 1:7 w l lt 3  t '0.85', 'data/paper/hcs_cooling.tsv' u 1:9 w l lt 4  t '0.7', 'data/paper/hcs_cooling.tsv' u 1:11 w l lt 1 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:13 w l lt 2 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:15 w l lt 3 dt 2 t '', 'data/paper/hcs_cooling.tsv' u 1:17 w l lt 4 dt 2 t ''
unset multiplot

unset output
