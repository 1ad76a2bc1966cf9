# scaling limit
# written by weak limit (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/wk_limit.png'
set title 'Largest relative error at k = r k_m as {/Symbol a} -> 1: closed forms (solid), white noise (dashed); d = 2 thick, d = 3 thin'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel '1 - {/Symbol a}'
set ylabel 'max relative error'
set key bottom right
plot 'data/paper/wk_limit.tsv' u 1:2 w l lt 1 lw 3 t 'r = 1.5', '' u 1:3 w l lt 1 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:4 w l lt 2 lw 3 t 'r = 2', '' u 1:5 w l lt 2 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:6 w l lt 3 lw 3 t 'r = 4', '' u 1:7 w l lt 3 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:8 w l lt 1 lw 1 t '', '' u 1:9 w l lt 1 lw 1 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:10 w l lt 2 lw 1 t '', '' u 1:11 w l lt 2 lw 1 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:12 w l lt 3 lw 1 t '', '' u 1:13 w l lt 3 lw 1 dt 2 notitle, 0.01 w l lt 8 t '1%'

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/wk_limit.svg'
set title 'Largest relative error at k = r k_m as {/Symbol a} -> 1: closed forms (solid), white noise (dashed); d = 2 thick, d = 3 thin'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel '1 - {/Symbol a}'
set ylabel 'max relative error'
set key bottom right
plot 'data/paper/wk_limit.tsv' u 1:2 w l lt 1 lw 3 t 'r = 1.5', '' u 1:3 w l lt 1 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:4 w l lt 2 lw 3 t 'r = 2', '' u 1:5 w l lt 2 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:6 w l lt 3 lw 3 t 'r = 4', '' u 1:7 w l lt 3 lw 3 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:8 w l lt 1 lw 1 t '', '' u 1:9 w l lt 1 lw 1 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:10 w l lt 2 lw 1 t '', '' u 1:11 w l lt 2 lw 1 dt 2 notitle, 'data/paper/wk_limit.tsv' u 1:12 w l lt 3 lw 1 t '', '' u 1:13 w l lt 3 lw 1 dt 2 notitle, 0.01 w l lt 8 t '1%'

unset output
