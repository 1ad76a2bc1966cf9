# digits lost by the naive lambda5
# written by hcs cancellation (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/hcs_cancellation.png'
set title 'The 0/0 form of {/Symbol l}_5 near the zeros of a_2: significant digits kept'
set logscale x
set format x '10^{%L}'
set xlabel 'distance to the zero of a_2, |{/Symbol a} - {/Symbol a}*|'
set ylabel 'correct significant digits'
set yrange [0:17]
set key bottom right
plot 'data/paper/hcs_cancellation.tsv' u 1:2 w l lt 1 t 'd = 2, {/Symbol a} -> 1', '' u 1:3 w l lt 2 t 'd = 3, {/Symbol a} -> 1', '' u 1:4 w l lt 3 dt 2 t 'd = 2, {/Symbol a} -> 1/{/Symbol \326}2', '' u 1:5 w l lt 4 dt 2 t 'd = 3, {/Symbol a} -> 1/{/Symbol \326}2', 16 w l lt 8 t 'cancelled form (all digits)'

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/hcs_cancellation.svg'
set title 'The 0/0 form of {/Symbol l}_5 near the zeros of a_2: significant digits kept'
set logscale x
set format x '10^{%L}'
set xlabel 'distance to the zero of a_2, |{/Symbol a} - {/Symbol a}*|'
set ylabel 'correct significant digits'
set yrange [0:17]
set key bottom right
plot 'data/paper/hcs_cancellation.tsv' u 1:2 w l lt 1 t 'd = 2, {/Symbol a} -> 1', '' u 1:3 w l lt 2 t 'd = 3, {/Symbol a} -> 1', '' u 1:4 w l lt 3 dt 2 t 'd = 2, {/Symbol a} -> 1/{/Symbol \326}2', '' u 1:5 w l lt 4 dt 2 t 'd = 3, {/Symbol a} -> 1/{/Symbol \326}2', 16 w l lt 8 t 'cancelled form (all digits)'

unset output
