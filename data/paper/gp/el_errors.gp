# elastic expansion error
# written by elastic errors (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/el_errors.png'
set multiplot layout 1,2 title 'Printed elastic expansions (eq:rhophi0-eq:epep0) against the exact coloured-noise solution'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'k  [1/{/Symbol l}]'
set ylabel '|truncated / exact - 1|'
set yrange [1e-14:10]
set key top left
set title 'd = 2'
plot 'data/paper/el_errors.tsv' u 1:2 w l lt 1 t '<{/Symbol dr}{/Symbol dr}*>', '' u 1:3 w l lt 2 t '<{/Symbol dr}{/Symbol de}*>', '' u 1:4 w l lt 3 t '<{/Symbol df}{/Symbol df}*>', '' u 1:5 w l lt 4 t '<{/Symbol df}{/Symbol de}*>', '' u 1:6 w l lt 5 t '<{/Symbol de}{/Symbol de}*>', 0.01 w l lt 8 t '1%', 0.1 w l lt 7 dt 2 t '10%'
set title 'd = 3'
plot 'data/paper/el_errors.tsv' u 1:7 w l lt 1 t '<{/Symbol dr}{/Symbol dr}*>', '' u 1:8 w l lt 2 t '<{/Symbol dr}{/Symbol de}*>', '' u 1:9 w l lt 3 t '<{/Symbol df}{/Symbol df}*>', '' u 1:10 w l lt 4 t '<{/Symbol df}{/Symbol de}*>', '' u 1:11 w l lt 5 t '<{/Symbol de}{/Symbol de}*>', 0.01 w l lt 8 t '1%', 0.1 w l lt 7 dt 2 t '10%'
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/el_errors.svg'
set multiplot layout 1,2 title 'Printed elastic expansions (eq:rhophi0-eq:epep0) against the exact coloured-noise solution'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'k  [1/{/Symbol l}]'
set ylabel '|truncated / exact - 1|'
set yrange [1e-14:10]
set key top left
set title 'd = 2'
plot 'data/paper/el_errors.tsv' u 1:2 w l lt 1 t '<{/Symbol dr}{/Symbol dr}*>', '' u 1:3 w l lt 2 t '<{/Symbol dr}{/Symbol de}*>', '' u 1:4 w l lt 3 t '<{/Symbol df}{/Symbol df}*>', '' u 1:5 w l lt 4 t '<{/Symbol df}{/Symbol de}*>', '' u 1:6 w l lt 5 t '<{/Symbol de}{/Symbol de}*>', 0.01 w l lt 8 t '1%', 0.1 w l lt 7 dt 2 t '10%'
set title 'd = 3'
plot 'data/paper/el_errors.tsv' u 1:7 w l lt 1 t '<{/Symbol dr}{/Symbol dr}*>', '' u 1:8 w l lt 2 t '<{/Symbol dr}{/Symbol de}*>', '' u 1:9 w l lt 3 t '<{/Symbol df}{/Symbol df}*>', '' u 1:10 w l lt 4 t '<{/Symbol df}{/Symbol de}*>', '' u 1:11 w l lt 5 t '<{/Symbol de}{/Symbol de}*>', 0.01 w l lt 8 t '1%', 0.1 w l lt 7 dt 2 t '10%'
unset multiplot

unset output
