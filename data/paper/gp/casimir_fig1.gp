# f1 against L1, every truncation
# written by casimir fig1 (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/casimir_fig1.png'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-6)
set title "f_1^{(c)} against L_1:  {/Symbol a} = 0.85, n_H{/Symbol s}^2 = 0.025  (solid L_2 = 1, dashed L_2 = 2)"
set xlabel 'L_1 = n_H {/Symbol s} L_1'
set ylabel 'sgn(f_1) log_{10}(1 + |f_1| / 10^{-6})'
set key outside right
set ytics ('-10^{-1}' slog(-0.1), '-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3), '10^{-1}' slog(0.1))
plot 0 w l lt 8 notitle, 'data/paper/casimir_fig1.tsv' u 1:(slog($2)) w l lt 7 t 'eq:f1c', '' u 1:(slog($3)) w l lt 1 t 'sphere |k| < 2{/Symbol p}{/Symbol l}/{/Symbol s}', '' u 1:(slog($4)) w l lt 2 t 'square |n_i| {/Symbol \243} n_M (App. C)', '' u 1:(slog($5)) w l lt 3 t 'smooth, K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($6)) w l lt 4 lw 3 t 'exact coloured M^{-1}Q, sphere', '' u 1:(slog($7)) w l lt 7 dt 2 notitle, '' u 1:(slog($8)) w l lt 1 dt 2 notitle, '' u 1:(slog($9)) w l lt 2 dt 2 notitle, '' u 1:(slog($10)) w l lt 3 dt 2 notitle, '' u 1:(slog($11)) w l lt 4 lw 3 dt 2 notitle

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/casimir_fig1.svg'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-6)
set title "f_1^{(c)} against L_1:  {/Symbol a} = 0.85, n_H{/Symbol s}^2 = 0.025  (solid L_2 = 1, dashed L_2 = 2)"
set xlabel 'L_1 = n_H {/Symbol s} L_1'
set ylabel 'sgn(f_1) log_{10}(1 + |f_1| / 10^{-6})'
set key outside right
set ytics ('-10^{-1}' slog(-0.1), '-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3), '10^{-1}' slog(0.1))
plot 0 w l lt 8 notitle, 'data/paper/casimir_fig1.tsv' u 1:(slog($2)) w l lt 7 t 'eq:f1c', '' u 1:(slog($3)) w l lt 1 t 'sphere |k| < 2{/Symbol p}{/Symbol l}/{/Symbol s}', '' u 1:(slog($4)) w l lt 2 t 'square |n_i| {/Symbol \243} n_M (App. C)', '' u 1:(slog($5)) w l lt 3 t 'smooth, K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($6)) w l lt 4 lw 3 t 'exact coloured M^{-1}Q, sphere', '' u 1:(slog($7)) w l lt 7 dt 2 notitle, '' u 1:(slog($8)) w l lt 1 dt 2 notitle, '' u 1:(slog($9)) w l lt 2 dt 2 notitle, '' u 1:(slog($10)) w l lt 3 dt 2 notitle, '' u 1:(slog($11)) w l lt 4 lw 3 dt 2 notitle

unset output
