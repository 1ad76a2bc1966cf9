# physical range of the HCS coefficients
# written by hcs physical (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/hcs_physical.png'
set multiplot layout 1,2 title 'Where Appendix A stops describing a gas (corrected form; solid d = 2, dashed d = 3)'
set xlabel '{/Symbol a}'
set key top left
set arrow 1 from 0.811859, graph 0 to 0.811859, graph 1 nohead lt 8
set arrow 2 from 0.918806, graph 0 to 0.918806, graph 1 nohead lt 8 dt 3
set ylabel 'coefficient / its elastic value'
set yrange [-3:3]
plot 0 w l lt 8 notitle, 'data/paper/hcs_physical.tsv' u 1:2 w l lt 1 t '{/Symbol h}', '' u 1:3 w l lt 2 t '{/Symbol k}', '' u 1:4 w l lt 3 t '{/Symbol l}_4', '' u 1:5 w l lt 4 t '{/Symbol l}_5', '' u 1:7 w l lt 1 dt 2 notitle, '' u 1:8 w l lt 2 dt 2 notitle, '' u 1:9 w l lt 3 dt 2 notitle, '' u 1:10 w l lt 4 dt 2 notitle
set ylabel 'k_m = ({/Symbol z}_0/2{/Symbol h})^{1/2}  [1/{/Symbol l}]'
set yrange [0:*]
set xrange [0.811859:1]
plot 'data/paper/hcs_physical.tsv' u 1:6 w l lt 1 t 'k_m, d = 2', '' u 1:11 w l lt 2 dt 2 t 'k_m, d = 3'
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/hcs_physical.svg'
set multiplot layout 1,2 title 'Where Appendix A stops describing a gas (corrected form; solid d = 2, dashed d = 3)'
set xlabel '{/Symbol a}'
set key top left
set arrow 1 from 0.811859, graph 0 to 0.811859, graph 1 nohead lt 8
set arrow 2 from 0.918806, graph 0 to 0.918806, graph 1 nohead lt 8 dt 3
set ylabel 'coefficient / its elastic value'
set yrange [-3:3]
plot 0 w l lt 8 notitle, 'data/paper/hcs_physical.tsv' u 1:2 w l lt 1 t '{/Symbol h}', '' u 1:3 w l lt 2 t '{/Symbol k}', '' u 1:4 w l lt 3 t '{/Symbol l}_4', '' u 1:5 w l lt 4 t '{/Symbol l}_5', '' u 1:7 w l lt 1 dt 2 notitle, '' u 1:8 w l lt 2 dt 2 notitle, '' u 1:9 w l lt 3 dt 2 notitle, '' u 1:10 w l lt 4 dt 2 notitle
set ylabel 'k_m = ({/Symbol z}_0/2{/Symbol h})^{1/2}  [1/{/Symbol l}]'
set yrange [0:*]
set xrange [0.811859:1]
plot 'data/paper/hcs_physical.tsv' u 1:6 w l lt 1 t 'k_m, d = 2', '' u 1:11 w l lt 2 dt 2 t 'k_m, d = 3'
unset multiplot

unset output
