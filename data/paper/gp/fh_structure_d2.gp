# structure factors against k
# written by structure scan (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/fh_structure_d2.png'
set multiplot layout 2,3 title 'Structure factors (N/V^2)<...>, d = 2: coloured noise (solid), white (dashed); k_m marked; <{/Symbol dr}{/Symbol df}*> = 0'
set xlabel 'k  [1/{/Symbol l}]'
set xrange [0:3]
set key top right
set arrow 1 from 0.54661672922879234, graph 0 to 0.54661672922879234, graph 1 nohead lt 2 dt 3
set arrow 2 from 0.75572750835970925, graph 0 to 0.75572750835970925, graph 1 nohead lt 3 dt 3
set arrow 3 from 0.90645863110430236, graph 0 to 0.90645863110430236, graph 1 nohead lt 4 dt 3
set title '<{/Symbol dr}{/Symbol dr}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:3 w l lt 1 t '{/Symbol a} = 1', '' index 0 u 2:9 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:3 w l lt 2 t '0.95', '' index 1 u 2:9 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:3 w l lt 3 t '0.9', '' index 2 u 2:9 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:3 w l lt 4 t '0.85', '' index 3 u 2:9 w l lt 4 dt 2 notitle
unset key
set title '<{/Symbol dr}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:5 w l lt 1 t '', '' index 0 u 2:11 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:5 w l lt 2 t '', '' index 1 u 2:11 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:5 w l lt 3 t '', '' index 2 u 2:11 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:5 w l lt 4 t '', '' index 3 u 2:11 w l lt 4 dt 2 notitle
set title '<{/Symbol df}{/Symbol df}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:6 w l lt 1 t '', '' index 0 u 2:12 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:6 w l lt 2 t '', '' index 1 u 2:12 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:6 w l lt 3 t '', '' index 2 u 2:12 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:6 w l lt 4 t '', '' index 3 u 2:12 w l lt 4 dt 2 notitle
set title '<{/Symbol df}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:7 w l lt 1 t '', '' index 0 u 2:13 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:7 w l lt 2 t '', '' index 1 u 2:13 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:7 w l lt 3 t '', '' index 2 u 2:13 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:7 w l lt 4 t '', '' index 3 u 2:13 w l lt 4 dt 2 notitle
set title '<{/Symbol de}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:8 w l lt 1 t '', '' index 0 u 2:14 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:8 w l lt 2 t '', '' index 1 u 2:14 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:8 w l lt 3 t '', '' index 2 u 2:14 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:8 w l lt 4 t '', '' index 3 u 2:14 w l lt 4 dt 2 notitle
set title 'transverse <{/Symbol j}_i{/Symbol j}_i*>'
set logscale y
set yrange [0.05:50]
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:15 w l lt 1 t '', '' index 0 u 2:16 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:15 w l lt 2 t '', '' index 1 u 2:16 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:15 w l lt 3 t '', '' index 2 u 2:16 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:15 w l lt 4 t '', '' index 3 u 2:16 w l lt 4 dt 2 notitle, for [a=0:3] 'data/paper/fh_structure_d2.tsv' index a u 2:17 w l lt 8 notitle
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/fh_structure_d2.svg'
set multiplot layout 2,3 title 'Structure factors (N/V^2)<...>, d = 2: coloured noise (solid), white (dashed); k_m marked; <{/Symbol dr}{/Symbol df}*> = 0'
set xlabel 'k  [1/{/Symbol l}]'
set xrange [0:3]
set key top right
set arrow 1 from 0.54661672922879234, graph 0 to 0.54661672922879234, graph 1 nohead lt 2 dt 3
set arrow 2 from 0.75572750835970925, graph 0 to 0.75572750835970925, graph 1 nohead lt 3 dt 3
set arrow 3 from 0.90645863110430236, graph 0 to 0.90645863110430236, graph 1 nohead lt 4 dt 3
set title '<{/Symbol dr}{/Symbol dr}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:3 w l lt 1 t '{/Symbol a} = 1', '' index 0 u 2:9 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:3 w l lt 2 t '0.95', '' index 1 u 2:9 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:3 w l lt 3 t '0.9', '' index 2 u 2:9 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:3 w l lt 4 t '0.85', '' index 3 u 2:9 w l lt 4 dt 2 notitle
unset key
set title '<{/Symbol dr}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:5 w l lt 1 t '', '' index 0 u 2:11 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:5 w l lt 2 t '', '' index 1 u 2:11 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:5 w l lt 3 t '', '' index 2 u 2:11 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:5 w l lt 4 t '', '' index 3 u 2:11 w l lt 4 dt 2 notitle
set title '<{/Symbol df}{/Symbol df}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:6 w l lt 1 t '', '' index 0 u 2:12 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:6 w l lt 2 t '', '' index 1 u 2:12 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:6 w l lt 3 t '', '' index 2 u 2:12 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:6 w l lt 4 t '', '' index 3 u 2:12 w l lt 4 dt 2 notitle
set title '<{/Symbol df}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:7 w l lt 1 t '', '' index 0 u 2:13 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:7 w l lt 2 t '', '' index 1 u 2:13 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:7 w l lt 3 t '', '' index 2 u 2:13 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:7 w l lt 4 t '', '' index 3 u 2:13 w l lt 4 dt 2 notitle
set title '<{/Symbol de}{/Symbol de}*>'
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:8 w l lt 1 t '', '' index 0 u 2:14 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:8 w l lt 2 t '', '' index 1 u 2:14 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:8 w l lt 3 t '', '' index 2 u 2:14 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:8 w l lt 4 t '', '' index 3 u 2:14 w l lt 4 dt 2 notitle
set title 'transverse <{/Symbol j}_i{/Symbol j}_i*>'
set logscale y
set yrange [0.05:50]
plot 'data/paper/fh_structure_d2.tsv' index 0 u 2:15 w l lt 1 t '', '' index 0 u 2:16 w l lt 1 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 1 u 2:15 w l lt 2 t '', '' index 1 u 2:16 w l lt 2 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 2 u 2:15 w l lt 3 t '', '' index 2 u 2:16 w l lt 3 dt 2 notitle, 'data/paper/fh_structure_d2.tsv' index 3 u 2:15 w l lt 4 t '', '' index 3 u 2:16 w l lt 4 dt 2 notitle, for [a=0:3] 'data/paper/fh_structure_d2.tsv' index a u 2:17 w l lt 8 notitle
unset multiplot

unset output
