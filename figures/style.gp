# figures/style.gp -- the one style every workbench figure loads.
set encoding utf8
set grid lc rgb '#dddddd'
set border lw 1.2
set key box opaque samplen 2 spacing 1.1
set tics nomirror
set mxtics
set mytics
set datafile separator "\t"
set datafile commentschars "#"
# a colour-blind-safe palette (Okabe-Ito), line styles 1..8
set linetype 1 lc rgb '#0072B2' lw 2 pt 7 ps 0.8
set linetype 2 lc rgb '#D55E00' lw 2 pt 5 ps 0.8
set linetype 3 lc rgb '#009E73' lw 2 pt 9 ps 0.8
set linetype 4 lc rgb '#CC79A7' lw 2 pt 11 ps 0.8
set linetype 5 lc rgb '#E69F00' lw 2 pt 13 ps 0.8
set linetype 6 lc rgb '#56B4E9' lw 2 pt 3 ps 0.8
set linetype 7 lc rgb '#000000' lw 2 pt 1 ps 0.8
set linetype 8 lc rgb '#999999' lw 1.5 dt 2
