# d = 3 prediction
# written by casimir box3d (revision 9cf7099); run from the project root
load 'figures/style.gp'
set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'
set output 'figures/paper/casimir_box3d.png'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-7)
set title "d = 3: force on the walls normal to L_3 of an L x L x L_3 box (L = 2, {/Symbol a} = 0.85, n_H{/Symbol s}^3 = 0.025)"
set xlabel 'L_3 / L'
set ylabel 'sgn(f) log_{10}(1 + |f| / 10^{-7})'
set key top right
set ytics ('-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3))
plot 0 w l lt 8 notitle, 'data/paper/casimir_box3d.tsv' u 1:(slog($2)) w l lt 1 t 'f_3, sphere |k| < 2{/Symbol p}{/Symbol l}/{/Symbol s}', '' u 1:(slog($3)) w l lt 3 t 'f_3, smooth K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($5)) w l lt 3 dt 2 t 'f_1 = f_2, smooth'

unset output
set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12' background rgb 'white'
set output 'figures/paper/casimir_box3d.svg'
slog(y) = sgn(y) * log10(1 + abs(y) / 1e-7)
set title "d = 3: force on the walls normal to L_3 of an L x L x L_3 box (L = 2, {/Symbol a} = 0.85, n_H{/Symbol s}^3 = 0.025)"
set xlabel 'L_3 / L'
set ylabel 'sgn(f) log_{10}(1 + |f| / 10^{-7})'
set key top right
set ytics ('-10^{-3}' slog(-1e-3), '-10^{-5}' slog(-1e-5), '0' 0, '10^{-5}' slog(1e-5), '10^{-3}' slog(1e-3))
plot 0 w l lt 8 notitle, 'data/paper/casimir_box3d.tsv' u 1:(slog($2)) w l lt 1 t 'f_3, sphere |k| < 2{/Symbol p}{/Symbol l}/{/Symbol s}', '' u 1:(slog($3)) w l lt 3 t 'f_3, smooth K {/Symbol \256} {/Symbol \245}', '' u 1:(slog($5)) w l lt 3 dt 2 t 'f_1 = f_2, smooth'

unset output
