# Appendix A coefficients against alpha
# written by hcs scan (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/hcs_coefficients_d3.png'
set multiplot layout 3,3 title 'Appendix A coefficients, d = 3: corrected (solid) and printed (dashed)'
set xrange [0.05:1]
set xlabel '{/Symbol a}'
set xtics 0.2
unset key
set title 'zeta0'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:2 w l lt 1, '' u 1:11 w l lt 2 dt 2
set title 'a2'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:3 w l lt 1, '' u 1:12 w l lt 2 dt 2
set title 'eta'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:4 w l lt 1, '' u 1:13 w l lt 2 dt 2
set title 'kappa'
set yrange [0:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:5 w l lt 1, '' u 1:14 w l lt 2 dt 2
set title 'mu'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:6 w l lt 1, '' u 1:15 w l lt 2 dt 2
set title 'lambda4'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:7 w l lt 1, '' u 1:16 w l lt 2 dt 2
set title 'lambda5 (printed: > 0, off scale)'
set yrange [-5:5]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:8 w l lt 1, '' u 1:17 w l lt 2 dt 2
set title 'a33'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:9 w l lt 1, '' u 1:18 w l lt 2 dt 2
set title 'k_m'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:10 w l lt 1, '' u 1:19 w l lt 2 dt 2
unset multiplot

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/hcs_coefficients_d3.svg'
set multiplot layout 3,3 title 'Appendix A coefficients, d = 3: corrected (solid) and printed (dashed)'
set xrange [0.05:1]
set xlabel '{/Symbol a}'
set xtics 0.2
unset key
set title 'zeta0'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:2 w l lt 1, '' u 1:11 w l lt 2 dt 2
set title 'a2'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:3 w l lt 1, '' u 1:12 w l lt 2 dt 2
set title 'eta'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:4 w l lt 1, '' u 1:13 w l lt 2 dt 2
set title 'kappa'
set yrange [0:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:5 w l lt 1, '' u 1:14 w l lt 2 dt 2
set title 'mu'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:6 w l lt 1, '' u 1:15 w l lt 2 dt 2
set title 'lambda4'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:7 w l lt 1, '' u 1:16 w l lt 2 dt 2
set title 'lambda5 (printed: > 0, off scale)'
set yrange [-5:5]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:8 w l lt 1, '' u 1:17 w l lt 2 dt 2
set title 'a33'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:9 w l lt 1, '' u 1:18 w l lt 2 dt 2
set title 'k_m'
set yrange [*:*]
plot 'data/paper/hcs_coefficients_d3.tsv' u 1:10 w l lt 1, '' u 1:19 w l lt 2 dt 2
unset multiplot

unset output
