# Appendix C chain against n_M
# written by casimir chain (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/casimir_chain.png'
set title "Appendix C step by step: -{/Symbol S}' (k_1^2-k_2^2)/(k^2+k_0^2) for the 2 x 1 box against n_M"
set logscale xy
set xlabel 'n_M'
set ylabel '-(sum at each step)'
set key bottom right
set arrow 1 from 9.5493, graph 0 to 9.5493, graph 1 nohead lt 8 dt 3
set label 1 "Appendix C's n_M" at 9.5493, graph 0.9 offset 0.5,0
plot 'data/paper/casimir_chain.tsv' u 1:(-$2) w lp lt 1 t '0: lattice sum', '' u 1:(-$3) w l lt 2 dt 2 t '1: symmetrised', '' u 1:(-$4) w lp lt 3 t '2: 2{/Symbol S}_{n>0} (axes dropped)', '' u 1:(-$5) w lp lt 4 t '3: integral', '' u 1:(-$6) w lp lt 5 t '4: approximated integrand', '' u 1:(-$7) w l lt 7 t '5: eq:f1c (fixed)', '' u 1:(4*3.0/5*(pi/2-1)*$1**2) w l lt 8 t '4 (L_1^2-L_2^2)/(L_1^2+L_2^2) ({/Symbol p}/2-1) n_M^2'

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/casimir_chain.svg'
set title "Appendix C step by step: -{/Symbol S}' (k_1^2-k_2^2)/(k^2+k_0^2) for the 2 x 1 box against n_M"
set logscale xy
set xlabel 'n_M'
set ylabel '-(sum at each step)'
set key bottom right
set arrow 1 from 9.5493, graph 0 to 9.5493, graph 1 nohead lt 8 dt 3
set label 1 "Appendix C's n_M" at 9.5493, graph 0.9 offset 0.5,0
plot 'data/paper/casimir_chain.tsv' u 1:(-$2) w lp lt 1 t '0: lattice sum', '' u 1:(-$3) w l lt 2 dt 2 t '1: symmetrised', '' u 1:(-$4) w lp lt 3 t '2: 2{/Symbol S}_{n>0} (axes dropped)', '' u 1:(-$5) w lp lt 4 t '3: integral', '' u 1:(-$6) w lp lt 5 t '4: approximated integrand', '' u 1:(-$7) w l lt 7 t '5: eq:f1c (fixed)', '' u 1:(4*3.0/5*(pi/2-1)*$1**2) w l lt 8 t '4 (L_1^2-L_2^2)/(L_1^2+L_2^2) ({/Symbol p}/2-1) n_M^2'

unset output
