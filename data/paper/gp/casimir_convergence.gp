# cutoff convergence of f1
# written by casimir convergence (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/casimir_convergence.png'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-6)
set title "Does the sum converge?  f_1^{(c)} of the 2 x 1 box against the cutoff ({/Symbol a} = 0.85, n_H{/Symbol s}^2 = 0.025)"
set logscale x
set xlabel 'cutoff K  [1/{/Symbol l}]   (square: K = 2{/Symbol p} n_M / mean L)'
set ylabel 'sgn(f_1) log_{10}(1 + |f_1| / 10^{-6})'
set key outside right
set arrow 1 from 251.327, graph 0 to 251.327, graph 1 nohead lt 8 dt 3
set label 1 "paper's K" at 251.327, graph 0.05 offset 0.5,0
set ytics ('-10^{-1}' slog(-0.1), '-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3), '10^{-1}' slog(0.1))
plot 0 w l lt 8 notitle, 'data/paper/casimir_convergence.tsv' u 1:(slog($2)) w l lt 1 t 'sphere', '' u 1:(slog($3)) w l lt 2 t 'square', '' u 1:(slog($4)) w lp lt 3 t 'smooth', '' u 1:(slog($5)) w l lt 3 dt 2 t 'smooth, K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($6)) w l lt 7 t 'eq:f1c'

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/casimir_convergence.svg'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-6)
set title "Does the sum converge?  f_1^{(c)} of the 2 x 1 box against the cutoff ({/Symbol a} = 0.85, n_H{/Symbol s}^2 = 0.025)"
set logscale x
set xlabel 'cutoff K  [1/{/Symbol l}]   (square: K = 2{/Symbol p} n_M / mean L)'
set ylabel 'sgn(f_1) log_{10}(1 + |f_1| / 10^{-6})'
set key outside right
set arrow 1 from 251.327, graph 0 to 251.327, graph 1 nohead lt 8 dt 3
set label 1 "paper's K" at 251.327, graph 0.05 offset 0.5,0
set ytics ('-10^{-1}' slog(-0.1), '-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3), '10^{-1}' slog(0.1))
plot 0 w l lt 8 notitle, 'data/paper/casimir_convergence.tsv' u 1:(slog($2)) w l lt 1 t 'sphere', '' u 1:(slog($3)) w l lt 2 t 'square', '' u 1:(slog($4)) w lp lt 3 t 'smooth', '' u 1:(slog($5)) w l lt 3 dt 2 t 'smooth, K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($6)) w l lt 7 t 'eq:f1c'

unset output
