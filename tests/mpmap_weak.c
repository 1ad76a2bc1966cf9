/* mpmap_weak.c -- the precision map of chapter 4: the relative error of every
 * output of `weak entries` over its accepted domain -- alpha in (0, 1] where
 * chapter 2 has a steady state (1 - 10^-p and alpha = 1 included), k in
 * (k_m, WK_K_MAX] (k_m (1 + 10^-p) and 1e-8 .. 1e6) -- against the MPFR
 * reference of tests/mpref.h: k0^2 (both forms), k_m, k0/k_m and the five
 * closed forms from the reference's zeta0, eta, kappa in long double (the
 * formulas of eq:rhoal - eq:epal, eq:k02, restated here), the exact and
 * white entries from the reference's S = M^{-1} Q.  Writes the check table
 * (weak's own outputs against WK_ACCURACY; the exact and white entries,
 * chapter 2's solve, as INFO rows) and the figure data and script.
 * Support code for the tests: the formulas are chapter 4's.
 *
 *   mpmap_weak --checks FILE --out FILE [--gp FILE --fig PATH] */
#define _POSIX_C_SOURCE 200809L
#include "wk.h"
#include "mpref.h"
#include "wb_check.h"
#include "wb_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* weak's own outputs: 0 k0_sq, 1 k0_sq_appendix_c (d = 2), 2 k_m, 3 k0_over_k_m, 4.. the closed forms of the five nonzero entries */
enum { NOWN = 9 };
static const char *const own[NOWN] = {"k0_sq", "k0_sq_appendix_c", "k_m", "k0_over_k_m", "rho_rho_weak", "rho_eps_weak", "phi_phi_weak", "phi_eps_weak", "eps_eps_weak"};
static const char *const enames[FH_NS] = {"rho_rho", "rho_phi", "rho_eps", "phi_phi", "phi_eps", "eps_eps"};

/* the closed forms eq:rhoal - eq:epal in long double from the reference's zeta0 (at alpha) and eta1, kappa1 (at alpha = 1) */
static void closed_ref(int d, long double zeta0, long double eta1, long double kappa1, long double k, long double S[FH_NS])
{
    long double D = (d - 1.0L) * (d + 2.0L) * eta1 + 2.0L * kappa1, k2 = k * k, k02 = d * d * zeta0 / (4.0L * D);
    long double L = k02 / (k2 + k02), z = 0.25L * d * zeta0, A = 4.0L * ((d * d - 1.0L) * eta1 + kappa1) / (d * d);
    S[FH_RHO_RHO] = 1.0L + z / (kappa1 * k2 - z) * ((2.0L * (d - 1.0L) * eta1 - (d - 2.0L) * kappa1) / D * k2 + k02) / (k2 + k02);
    S[FH_RHO_PHI] = 0.0L;
    S[FH_RHO_EPS] = k2 / (k2 + k02);
    S[FH_PHI_PHI] = 0.5L * k2 / (k2 + k02);
    S[FH_PHI_EPS] = A * L * k;
    S[FH_EPS_EPS] = (d + 2.0L) / d * k2 / (k2 + k02);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    const char *checks = NULL, *out = NULL, *gp = NULL, *fig = NULL;
    static const wb_prog prog = {"mpmap_weak", "--checks FILE --out FILE [--gp FILE --fig PATH]",
                                 "The precision map of chapter 4: every output of weak entries against a 200-bit MPFR reference."};
    wb_opt opts[] = {{"checks", WB_OPT_OUTPUT, &checks, "", "check table to write", 0, 0, 0, 0, NULL, 0},
                     WB_OPT_OUT(out), WB_OPT_GP(gp), WB_OPT_FIG(fig)};
    wb_opts_parse_or_exit(&prog, opts, sizeof opts / sizeof opts[0], argc, argv);
    if (!checks) wb_opts_refuse("checks", "is required");
    wb_cmd_need_outputs(out, gp, fig);
    double alphas[64];
    int na = 0;
    for (int j = 0; j <= 12; j++) alphas[na++] = 0.40 + 0.05 * j; /* 0.40 .. 1.0: the unstable ones are skipped */
    for (int p = 2; p <= 15; p++) alphas[na++] = 1.0 - pow(10.0, -p);
    alphas[na++] = nextafter(1.0, 0.0);
    qsort(alphas, (size_t)na, sizeof *alphas, cmp_double);

    double worst[2][NOWN] = {{0}}, wa[2][NOWN] = {{0}}, wk[2][NOWN] = {{0}};
    double worst_x[2][2][FH_NS] = {{{0}}}, worst_xn[2][2][FH_NS] = {{{0}}}, wxa[2][2][FH_NS] = {{{0}}}, wxk[2][2][FH_NS] = {{{0}}};
    long points[2] = {0, 0}, refused[2] = {0, 0}, nonfinite[2] = {0, 0};
    wb_data *f = wb_data_open(out, "precision map of chapter 4: weak entries against a 200-bit MPFR reference");
    wb_data_note(f, "reference: tests/mpref.c (GNU MPFR, %d bits): zeta0, eta, kappa, k_m, S = M^{-1} Q; closed forms in long double from them", MPREF_PREC);
    wb_data_note(f, "error = |x - ref| / |ref| (0 when both are 0); exact and white entries also relative to max_e |S_e| (normwise); 0 is written as 1e-18");
    wb_data_columns(f, "d\talpha\t1 - alpha\tk [1/lambda]\tk / k_m - 1 (0 at alpha = 1)\tlargest error of weak's own outputs\tlargest normwise error of the exact entries\tof the white entries");
    for (int d = 2; d <= 3; d++) {
        mpref_coefficients r1;
        mpref_coefficients_compute(d, 1.0, MPREF_CORRECTED, &r1);
        for (int a = 0; a < na; a++) {
            double alpha = alphas[a];
            hcs_coefficients c;
            hcs_coefficients_compute(d, alpha, HCS_CORRECTED, &c);
            mpref_coefficients r;
            mpref_coefficients_compute(d, alpha, MPREF_CORRECTED, &r);
            double ks[64];
            int nk = 0;
            for (int p = 1; p <= 12 && c.k_m > 0.0; p++) ks[nk++] = c.k_m * (1.0 + pow(10.0, -p));
            for (int p = -8; p <= 6; p++) if (pow(10.0, p) > c.k_m) ks[nk++] = pow(10.0, p);
            for (int j = 0; j < nk; j++) {
                double k = ks[j];
                fh_structure S, W, A;
                if (fh_structure_solve(&c, k, FH_COLORED, &S) || fh_structure_solve(&c, k, FH_WHITE, &W)) { refused[d - 2]++; continue; }
                points[d - 2]++;
                wk_structure(&c, k, &A);
                long double D1 = (d - 1.0L) * (d + 2.0L) * r1.eta + 2.0L * r1.kappa, Sr[FH_NS], Xr[2][FH_NS];
                closed_ref(d, r.zeta0, r1.eta, r1.kappa, k, Sr);
                const double v[NOWN] = {wk_k0_sq(&c), d == 2 ? wk_k0_sq_appendix_c(&c) : 0.0, c.k_m, wk_k0_over_k_m(&c),
                                        A.v[FH_RHO_RHO], A.v[FH_RHO_EPS], A.v[FH_PHI_PHI], A.v[FH_PHI_EPS], A.v[FH_EPS_EPS]};
                const long double rv[NOWN] = {d * d * r.zeta0 / (4.0L * D1), d == 2 ? r.zeta0 / (2.0L * (2.0L * r1.eta + r1.kappa)) : 0.0L, r.k_m,
                                              sqrtl(d * d * r.eta / (2.0L * D1)), Sr[FH_RHO_RHO], Sr[FH_RHO_EPS], Sr[FH_PHI_PHI], Sr[FH_PHI_EPS], Sr[FH_EPS_EPS]};
                double m = 0.0;
                for (int q = 0; q < NOWN; q++) {
                    if (!isfinite(v[q])) nonfinite[d - 2]++;
                    double e = (double)mpref_relerr(v[q], rv[q]);
                    if (e > worst[d - 2][q]) { worst[d - 2][q] = e; wa[d - 2][q] = alpha; wk[d - 2][q] = k; }
                    m = fmax(m, e);
                }
                if (mpref_structure(d, alpha, k, MPREF_COLORED, MPREF_CORRECTED, Xr[0]) || mpref_structure(d, alpha, k, MPREF_WHITE, MPREF_CORRECTED, Xr[1])) {
                    fprintf(stderr, "mpmap_weak: the reference refused d = %d, alpha = %.17g, k = %.17g\n", d, alpha, k);
                    return 1;
                }
                double mn[2] = {0.0, 0.0};
                for (int n = 0; n < 2; n++) {
                    const double *x = n ? W.v : S.v;
                    long double big = 0.0L;
                    for (int e = 0; e < FH_NS; e++) big = fmaxl(big, fabsl(Xr[n][e]));
                    for (int e = 0; e < FH_NS; e++) {
                        if (!isfinite(x[e])) nonfinite[d - 2]++;
                        double er = (double)mpref_relerr(x[e], Xr[n][e]), en = (double)(fabsl((long double)x[e] - Xr[n][e]) / big);
                        if (er > worst_x[d - 2][n][e]) { worst_x[d - 2][n][e] = er; wxa[d - 2][n][e] = alpha; wxk[d - 2][n][e] = k; }
                        worst_xn[d - 2][n][e] = fmax(worst_xn[d - 2][n][e], en);
                        mn[n] = fmax(mn[n], en);
                    }
                }
                double row[8] = {d, alpha, 1.0 - alpha, k, c.k_m > 0.0 ? k / c.k_m - 1.0 : 0.0, fmax(m, 1e-18), fmax(mn[0], 1e-18), fmax(mn[1], 1e-18)};
                wb_data_row(f, row, 8);
            }
        }
    }

    wb_data *t = wb_check_open(checks);
    if (!t) return 1;
    char id[96], desc[400];
    for (int d = 2; d <= 3; d++) {
        snprintf(id, sizeof id, "wk.prec.points.d%d", d);
        snprintf(desc, sizeof desc, "(alpha, k) points of the map where weak entries answers (alpha in [0.4, 1], 1 - 10^-p; k = k_m (1 + 10^-p), 1e-8 .. 1e6 above k_m), d=%d; "
                 "%ld more refused (no steady state)", d, refused[d - 2]);
        wb_check_row(t, id, "sec:sc E", desc, (double)points[d - 2], 0.0, 0.0, WB_INFO);
        for (int q = 0; q < NOWN; q++) {
            if (q == 1 && d == 3) continue;
            snprintf(id, sizeof id, "wk.prec.%s.d%d", own[q], d);
            snprintf(desc, sizeof desc, "%s of weak entries (d=%d): largest relative error against the %d-bit MPFR reference over the map, at alpha = %.17g, k = %.6g; "
                     "tolerance WK_ACCURACY", own[q], d, MPREF_PREC, wa[d - 2][q], wk[d - 2][q]);
            wb_check(t, id, q == 2 ? "eq:km" : q <= 3 ? "eq:k02" : "sec:sc E", desc, worst[d - 2][q], 0.0, WK_ACCURACY);
        }
        for (int n = 0; n < 2; n++)
            for (int e = 0; e < FH_NS; e++) {
                snprintf(id, sizeof id, "wk.prec.%s_%s.d%d", enames[e], n ? "white" : "exact", d);
                snprintf(desc, sizeof desc, "%s_%s of weak entries (chapter 2's solve, d=%d): largest error relative to the entry over the map, at alpha = %.17g, k = %.6g "
                         "(INFO: chapter 2 states its accuracy): %.3g; the value is the largest error relative to max_e |S_e| (normwise)", enames[e], n ? "white" : "exact", d,
                         wxa[d - 2][n][e], wxk[d - 2][n][e], worst_x[d - 2][n][e]);
                wb_check_row(t, id, "eq:smm1q", desc, worst_xn[d - 2][n][e], 0.0, 0.0, WB_INFO);
            }
        snprintf(id, sizeof id, "wk.prec.finite.d%d", d);
        snprintf(desc, sizeof desc, "outputs of weak entries that are not finite at the points of the map (d=%d)", d);
        wb_check(t, id, "sec:sc E", desc, (double)nonfinite[d - 2], 0.0, 0.0);
    }
    if (wb_data_commit(t)) return 1;
    wb_gp *g = NULL;
    if (gp) {
        g = wb_gp_open(gp, fig, "precision map of chapter 4");
        fprintf(wb_gp_body(g),
                "set multiplot layout 1,2 title \"weak entries against a 200-bit MPFR reference: largest relative error of its own outputs (k_0, k_m, k_0/k_m, closed forms; points)\\n"
                "and the normwise error of chapter 2's exact and white entries (small crosses)\"\n"
                "set logscale xy\nset format x '10^{%%L}'\nset format y '10^{%%L}'\nset yrange [1e-18:1e-8]\nset ylabel 'relative error'\nset key top left font ',8'\n"
                "set arrow 1 from graph 0, first %g to graph 1, first %g nohead lt 8 dt 2\nset label 1 'guaranteed: %g' at graph 0.55, first %g offset 0,0.7 font ',8'\n"
                "set xlabel 'k  [1/{/Symbol l}]'\nset xrange [1e-9:1e7]\n"
                "plot '%s' u 4:($1 == 2 ? $6 : 1/0) w p pt 7 ps 0.4 lt 1 t 'd = 2', '' u 4:($1 == 3 ? $6 : 1/0) w p pt 7 ps 0.4 lt 2 t 'd = 3', "
                "'' u 4:7 w p pt 1 ps 0.3 lt 3 t 'exact (chapter 2)', '' u 4:8 w p pt 2 ps 0.3 lt 4 t 'white (chapter 2)'\n"
                "set xlabel '1 - {/Symbol a}  (0 plotted at 10^{-17})'\nset xrange [1e-17:1]\n"
                "plot '%s' u ($3 > 0 ? $3 : 1e-17):($1 == 2 ? $6 : 1/0) w p pt 7 ps 0.4 lt 1 t 'd = 2', '' u ($3 > 0 ? $3 : 1e-17):($1 == 3 ? $6 : 1/0) w p pt 7 ps 0.4 lt 2 t 'd = 3'\n"
                "unset multiplot\n",
                WK_ACCURACY, WK_ACCURACY, WK_ACCURACY, WK_ACCURACY, out, out);
    }
    return wb_cmd_commit(f, g);
}
