# error maps of the weak-dissipation forms
# written by weak maps (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/wk_maps_d2.png'
set multiplot layout 2,3 title 'd = 2: log_{10} relative error of eq:rhoal-eq:epal against the exact solution; lines: the 1% and 10% contours'
set view map
set pm3d map
set contour base
set cntrparam levels discrete -2, -1
set palette defined (-6 '#0072B2', -2 '#ffffff', 0 '#D55E00')
set cbrange [-6:0]
set xlabel '{/Symbol a}'
set ylabel 'k  [1/{/Symbol l}]'
set xrange [0.7:1]
set yrange [0:3]
unset key
set title '<{/Symbol dr}{/Symbol dr}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:3 w pm3d nocontour, '' u 1:2:3 w l lc rgb 'black' nosurface
set title '<{/Symbol dr}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:4 w pm3d nocontour, '' u 1:2:4 w l lc rgb 'black' nosurface
set title '<{/Symbol df}{/Symbol df}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:5 w pm3d nocontour, '' u 1:2:5 w l lc rgb 'black' nosurface
set title '<{/Symbol df}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:6 w pm3d nocontour, '' u 1:2:6 w l lc rgb 'black' nosurface
set title '<{/Symbol de}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:7 w pm3d nocontour, '' u 1:2:7 w l lc rgb 'black' nosurface
set title 'white against coloured noise (max over entries)'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:8 w pm3d nocontour, '' u 1:2:8 w l lc rgb 'black' nosurface
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/wk_maps_d2.svg'
set multiplot layout 2,3 title 'd = 2: log_{10} relative error of eq:rhoal-eq:epal against the exact solution; lines: the 1% and 10% contours'
set view map
set pm3d map
set contour base
set cntrparam levels discrete -2, -1
set palette defined (-6 '#0072B2', -2 '#ffffff', 0 '#D55E00')
set cbrange [-6:0]
set xlabel '{/Symbol a}'
set ylabel 'k  [1/{/Symbol l}]'
set xrange [0.7:1]
set yrange [0:3]
unset key
set title '<{/Symbol dr}{/Symbol dr}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:3 w pm3d nocontour, '' u 1:2:3 w l lc rgb 'black' nosurface
set title '<{/Symbol dr}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:4 w pm3d nocontour, '' u 1:2:4 w l lc rgb 'black' nosurface
set title '<{/Symbol df}{/Symbol df}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:5 w pm3d nocontour, '' u 1:2:5 w l lc rgb 'black' nosurface
set title '<{/Symbol df}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:6 w pm3d nocontour, '' u 1:2:6 w l lc rgb 'black' nosurface
set title '<{/Symbol de}{/Symbol de}*>'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:7 w pm3d nocontour, '' u 1:2:7 w l lc rgb 'black' nosurface
set title 'white against coloured noise (max over entries)'
splot 'data/paper/wk_maps_d2.tsv' u 1:2:8 w pm3d nocontour, '' u 1:2:8 w l lc rgb 'black' nosurface
unset multiplot

unset output
