# stability map
# written by structure stability (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/fh_stability.png'
set multiplot layout 1,2 title 'Largest growth rate of the fluctuations (white: stable boundary); dashed: k_m (shear), dotted: k_{/Symbol b} (heat)'
set view map
set pm3d map corners2color c1
set palette defined (-1 '#0072B2', 0 'white', 0.3 '#D55E00')
set cbrange [-1:0.3]
set xlabel '{/Symbol a}'
set ylabel 'k  [1/{/Symbol l}]'
set xrange [0.3:1]
set yrange [0:4]
set key bottom left
set title 'd = 2, {/Symbol a}_{end} = 0.5263'
set arrow 1 from 0.5262642559, graph 0 to 0.5262642559, graph 1 nohead front lt 7 dt 4
splot 'data/paper/fh_stability.tsv' index 0 u 1:2:3 w pm3d notitle, '' index 2 u 1:2:(0) w l lt 7 dt 2 t 'k_m', '' index 2 u 1:3:(0) w l lt 7 dt 3 t 'k_{/Symbol b}'
set title 'd = 3, {/Symbol a}_{end} = 0.4530'
set arrow 1 from 0.4530120183, graph 0 to 0.4530120183, graph 1 nohead front lt 7 dt 4
splot 'data/paper/fh_stability.tsv' index 1 u 1:2:3 w pm3d notitle, '' index 2 u 1:4:(0) w l lt 7 dt 2 t 'k_m', '' index 2 u 1:5:(0) w l lt 7 dt 3 t 'k_{/Symbol b}'
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/fh_stability.svg'
set multiplot layout 1,2 title 'Largest growth rate of the fluctuations (white: stable boundary); dashed: k_m (shear), dotted: k_{/Symbol b} (heat)'
set view map
set pm3d map corners2color c1
set palette defined (-1 '#0072B2', 0 'white', 0.3 '#D55E00')
set cbrange [-1:0.3]
set xlabel '{/Symbol a}'
set ylabel 'k  [1/{/Symbol l}]'
set xrange [0.3:1]
set yrange [0:4]
set key bottom left
set title 'd = 2, {/Symbol a}_{end} = 0.5263'
set arrow 1 from 0.5262642559, graph 0 to 0.5262642559, graph 1 nohead front lt 7 dt 4
splot 'data/paper/fh_stability.tsv' index 0 u 1:2:3 w pm3d notitle, '' index 2 u 1:2:(0) w l lt 7 dt 2 t 'k_m', '' index 2 u 1:3:(0) w l lt 7 dt 3 t 'k_{/Symbol b}'
set title 'd = 3, {/Symbol a}_{end} = 0.4530'
set arrow 1 from 0.4530120183, graph 0 to 0.4530120183, graph 1 nohead front lt 7 dt 4
splot 'data/paper/fh_stability.tsv' index 1 u 1:2:3 w pm3d notitle, '' index 2 u 1:4:(0) w l lt 7 dt 2 t 'k_m', '' index 2 u 1:5:(0) w l lt 7 dt 3 t 'k_{/Symbol b}'
unset multiplot

unset output
