/* mpmap_structure.c -- the precision map of chapter 2: the error of every
 * entry of S that `structure` prints (fh_structure_solve for k > 0,
 * fh_structure_k0 at k = 0) over its accepted domain -- d = 2, 3; both noises;
 * both forms; alpha from 0.3 to 1 (1 - 10^-p, the doubles below 1
 * included); k = 0, k from 1e-8 to 1e6 (four per decade), k_m (1 + 10^-p),
 * and 1e10 ... FH_K_MAX -- wherever fh_admissible accepts, against the MPFR
 * reference of tests/mpref.h.  Writes the check table (the worst error of
 * each entry, and where, against FH_ACCURACY) and the figure data and gnuplot
 * script.  Support code for the tests: the formulas are chapter 2's.
 *
 *   mpmap_structure --checks FILE --out FILE --gp FILE --fig PATH */
#define _POSIX_C_SOURCE 200809L
#include "fh.h"
#include "mpref.h"
#include "wb_check.h"
#include "wb_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const enames[FH_NS] = {"rho_rho", "rho_phi", "rho_eps", "phi_phi", "phi_eps", "eps_eps"};
static const char *const noises[2] = {"colored", "white"};
static const char *const forms[2] = {"corrected", "printed"};

typedef struct {
    double worst, alpha, k;
} worst_at;

/* keep the largest error and where it is (the first point sets the place) */
static void note_worst(worst_at *w, double e, double alpha, double k)
{
    if (e >= w->worst) { w->worst = e; w->alpha = alpha; w->k = k; }
}

int main(int argc, char **argv)
{
    const char *checks = NULL, *out = NULL, *gp = NULL, *fig = NULL;
    static const wb_prog prog = {"mpmap_structure", "--checks FILE --out FILE [--gp FILE --fig PATH]",
                                 "The precision map of chapter 2: every entry of S = M^{-1} Q against a 200-bit MPFR reference."};
    wb_opt opts[] = {{"checks", WB_OPT_OUTPUT, &checks, "", "check table to write", 0, 0, 0, 0, NULL, 0},
                     WB_OPT_OUT(out), WB_OPT_GP(gp), WB_OPT_FIG(fig)};
    wb_opts_parse_or_exit(&prog, opts, sizeof opts / sizeof opts[0], argc, argv);
    if (!checks) wb_opts_refuse("checks", "is required");
    wb_cmd_need_outputs(out, gp, fig);

    /* alpha: the smallest positive doubles and a few small values (only k = 0 is
     * accepted there: below kappa = mu the heat mode grows at every k), 0.30, 0.32,
     * ..., 0.98, 0.99, 1 - 10^-p (p = 2..15), the doubles just below 1, and 1;
     * and the printed form's 1/sqrt2 from below (its lambda5 is of order 1/a2) */
    double alphas[100];
    int na = 0;
    const double small[] = {4.9406564584124654e-324, 1e-300, 1e-10, 0.01, 0.1, 0.2, 0.25};
    for (size_t j = 0; j < sizeof small / sizeof small[0]; j++) alphas[na++] = small[j];
    for (int p = 3; p <= 15; p += 3) alphas[na++] = 0.70710678118654752 - pow(10.0, -p);
    alphas[na++] = nextafter(0.70710678118654752, 0.0);
    for (int j = 0; j <= 34; j++) alphas[na++] = 0.3 + 0.02 * j;
    alphas[na++] = 0.99;
    for (int p = 2; p <= 15; p++) alphas[na++] = 1.0 - pow(10.0, -p);
    for (double x = 1.0, m = 0; m < 3; m++) alphas[na++] = x = nextafter(x, 0.0);
    alphas[na++] = 1.0;

    worst_at w[2][2][2][FH_NS], wrel_pe[2][2][2], k0[2][2], raw[2];
    memset(w, 0, sizeof w);
    memset(raw, 0, sizeof raw);
    memset(wrel_pe, 0, sizeof wrel_pe);
    memset(k0, 0, sizeof k0);
    long points[2][2][2] = {{{0}}}, refused_finite = 0, nonfinite = 0, k0_points = 0;
    wb_data *f = wb_data_open(out, "precision map of chapter 2: S = M^{-1} Q against a 200-bit MPFR reference");
    wb_data_note(f, "reference: tests/mpref.c (GNU MPFR, %d bits: eq:matm, eq:matq as printed, Gaussian elimination); "
                    "errors in units of the bound B = fh_error_bound: rho_rho, rho_eps, phi_phi, eps_eps relative, phi_eps relative to "
                    "sqrt(phi_phi eps_eps); the phi_eps error relative to itself is not divided; ratios below 1e-6 are written as 1e-6 for the log scale", MPREF_PREC);
    wb_data_note(f, "accuracy guaranteed (FH_ACCURACY): %g; index 0: coloured noise, 1: white (corrected form, d = 2 and 3)", FH_ACCURACY);
    wb_data_columns(f, "d\talpha\t1 - alpha\tk [1/lambda]\tlargest relative error of rho_rho, rho_eps, phi_phi, eps_eps / B\t"
                       "phi_eps error / sqrt(phi_phi eps_eps) / B\tphi_eps relative error\tB");
    FILE *body = wb_data_body(f);
    for (int noise = 0; noise < 2; noise++) {
        if (noise) fprintf(body, "\n\n");
        for (int form = 0; form < 2; form++)
            for (int d = 2; d <= 3; d++)
                for (int a = 0; a < na; a++) {
                    double alpha = alphas[a];
                    hcs_coefficients c;
                    hcs_coefficients_compute(d, alpha, (hcs_form)form, &c);
                    double ks[120];
                    int nk = 0;
                    for (int i = 0; i <= 56; i++) ks[nk++] = pow(10.0, -8.0 + 0.25 * i);
                    if (c.k_m > 0.0)
                        for (int p = 1; p <= 15; p++) ks[nk++] = c.k_m * (1.0 + pow(10.0, -p));
                    for (int e = 10; e <= 70; e += 10) ks[nk++] = pow(10.0, e);
                    ks[nk++] = FH_K_MAX;
                    ks[nk++] = FH_K_MAX_PRINTED;
                    ks[nk++] = 0.0;
                    for (int i = 0; i < nk; i++) {
                        double k = ks[i];
                        fh_structure S;
                        int st = fh_admissible(&c, k);
                        if (st == FH_EZERO) st = fh_structure_k0(&c, (fh_noise)noise, &S);
                        else if (st == FH_OK) st = fh_structure_solve(&c, k, (fh_noise)noise, &S);
                        if (st) continue; /* refused: not in the domain */
                        for (int e = 0; e < FH_NS; e++) nonfinite += !isfinite(S.v[e]);
                        if (k == 0.0) {
                            /* Sec. III.C: every entry 0 but eps_eps = 4 a33 (the reference's a33) */
                            mpref_coefficients r;
                            mpref_coefficients_compute(d, alpha, (mpref_form)form, &r);
                            double e = (double)mpref_relerr(S.v[FH_EPS_EPS], 4.0L * r.a33);
                            for (int j = 0; j < FH_NS - 1; j++) e = fmax(e, S.v[j] == 0.0 ? 0.0 : HUGE_VAL);
                            note_worst(&k0[d - 2][form], e, alpha, k);
                            k0_points++;
                            continue;
                        }
                        long double R[FH_NS];
                        if (mpref_structure(d, alpha, k, (mpref_noise)noise, (mpref_form)form, R)) { refused_finite++; continue; }
                        points[d - 2][noise][form]++;
                        /* each error in units of its bound B = fh_error_bound (FH_ACCURACY max(1, c_beta)) */
                        double diag = 0.0, pe_scale = 0.0, pe_rel, bound = fh_error_bound(&c, k);
                        for (int e = 0; e < FH_NS; e++) {
                            double err;
                            if (e == FH_RHO_PHI) err = S.v[e] == 0.0 ? 0.0 : HUGE_VAL;       /* exactly 0 */
                            else if (e == FH_PHI_EPS) {
                                long double sc = sqrtl(fabsl(R[FH_PHI_PHI] * R[FH_EPS_EPS]));
                                err = (double)(fabsl((long double)S.v[e] - R[e]) / sc) / bound;
                                pe_scale = err;
                            } else {
                                double rel = (double)mpref_relerr(S.v[e], R[e]);
                                note_worst(&raw[d - 2], rel, alpha, k);
                                err = rel / bound;
                                diag = fmax(diag, err);
                            }
                            note_worst(&w[d - 2][noise][form][e], err, alpha, k);
                        }
                        pe_rel = (double)mpref_relerr(S.v[FH_PHI_EPS], R[FH_PHI_EPS]);
                        note_worst(&wrel_pe[d - 2][noise][form], pe_rel, alpha, k);
                        if (form == HCS_CORRECTED) {
                            double row[8] = {d, alpha, 1.0 - alpha, k, fmax(diag, 1e-6), fmax(pe_scale, 1e-6), fmin(fmax(pe_rel, 1e-18), 10.0), bound};
                            wb_data_row(f, row, 8);
                        }
                    }
                }
    }

    wb_data *t = wb_check_open(checks);
    if (!t) return 1;
    char id[96], desc[480];
    for (int d = 2; d <= 3; d++)
        for (int noise = 0; noise < 2; noise++)
            for (int form = 0; form < 2; form++) {
                for (int e = 0; e < FH_NS; e++) {
                    const worst_at *x = &w[d - 2][noise][form][e];
                    snprintf(id, sizeof id, "fh.prec.%s.%s.%s.d%d", enames[e], noises[noise], forms[form], d);
                    snprintf(desc, sizeof desc, "<%s> (%s noise, %s form, d=%d): largest %s against the %d-bit MPFR reference over %ld admissible "
                             "(alpha, k), k in [1e-8, %g]; at alpha = %.17g, k = %.17g",
                             enames[e], noises[noise], forms[form], d,
                             e == FH_RHO_PHI ? "|value| (it is exactly 0, eq:rhophi0)"
                             : e == FH_PHI_EPS ? "error relative to sqrt(phi_phi eps_eps), its Cauchy-Schwarz bound, divided by the bound fh_error_bound,"
                                               : "relative error divided by the bound fh_error_bound (FH_ACCURACY max(1, c_beta)),",
                             MPREF_PREC, points[d - 2][noise][form], form ? (double)FH_K_MAX_PRINTED : FH_K_MAX, x->alpha, x->k);
                    wb_check(t, id, e == FH_RHO_PHI ? "eq:rhophi0" : "eq:smm1q", desc, x->worst, 0.0, e == FH_RHO_PHI ? 0.0 : 1.0);
                }
                const worst_at *x = &wrel_pe[d - 2][noise][form];
                snprintf(id, sizeof id, "fh.prec.phi_eps_relative.%s.%s.d%d", noises[noise], forms[form], d);
                snprintf(desc, sizeof desc, "<phi_eps> (%s noise, %s form, d=%d): largest error relative to phi_eps itself, where it is small "
                         "against its Cauchy-Schwarz bound (no accuracy is claimed for it); at alpha = %.17g, k = %.17g",
                         noises[noise], forms[form], d, x->alpha, x->k);
                wb_check_row(t, id, "eq:smm1q", desc, x->worst, 0.0, 0.0, WB_INFO);
            }
    for (int d = 2; d <= 3; d++)
        for (int form = 0; form < 2; form++) {
            snprintf(id, sizeof id, "fh.prec.k0.%s.d%d", forms[form], d);
            snprintf(desc, sizeof desc, "k = 0 (%s form, d=%d, both noises): eps_eps against 4 a33 of the MPFR reference, relative; "
                     "any other entry not exactly 0 counts as an infinite error; worst at alpha = %.17g", forms[form], d, k0[d - 2][form].alpha);
            wb_check(t, id, "sec:sc (k=0)", desc, k0[d - 2][form].worst, 0.0, FH_ACCURACY);
        }
    for (int d = 2; d <= 3; d++) {
        snprintf(id, sizeof id, "fh.prec.raw.d%d", d);
        snprintf(desc, sizeof desc, "largest relative error of rho_rho, rho_eps, phi_phi, eps_eps, not divided by the bound (d=%d): at alpha = %.17g, k = %.17g, "
                 "where the heat-mode rate beta is the small difference of its terms", d, raw[d - 2].alpha, raw[d - 2].k);
        wb_check_row(t, id, "eq:smm1q", desc, raw[d - 2].worst, 0.0, 0.0, WB_INFO);
    }
    wb_check(t, "fh.prec.finite", "eq:smm1q", "entries that are not finite, over every point fh_admissible accepts", nonfinite, 0.0, 0.0);
    wb_check(t, "fh.prec.reference_refused", "eq:smm1q", "accepted points where the reference found M singular", refused_finite, 0.0, 0.0);
    long total = k0_points;
    for (int i = 0; i < 8; i++) total += points[i / 4][(i / 2) % 2][i % 2];
    wb_check_row(t, "fh.prec.points", "eq:smm1q", "admissible (d, noise, form, alpha, k) points in the map, k = 0 included", total, 0.0, 0.0, WB_INFO);
    if (wb_data_commit(t)) return 1;

    wb_gp *g = NULL;
    if (gp) {
        g = wb_gp_open(gp, fig, "precision map of chapter 2");
        fprintf(wb_gp_body(g),
                "set multiplot layout 1,2 title \"S = M^{-1}Q against a 200-bit MPFR reference, corrected form, d = 2 and 3, every accepted {/Symbol a}\\n"
                "error / its guaranteed bound B (must stay below 1); grey: {/Symbol f}{/Symbol e} relative to itself (no claim)\"\n"
                "set logscale xy\nset format x '10^{%%L}'\nset format y '10^{%%L}'\nset yrange [1e-6:1e18]\nset xrange [1e-8:1e72]\nset key top right font ',8'\n"
                "set xlabel 'k  [1/{/Symbol l}]'\nset ylabel 'error / B,  B = %g max(1, c_{/Symbol b})'\n"
                "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead lt 8 dt 2\n",
                FH_ACCURACY);
        for (int noise = 0; noise < 2; noise++)
            fprintf(wb_gp_body(g),
                    "set title '%s noise'\nplot '%s' index %d u 4:($7/1e-14) w p pt 1 ps 0.3 lc rgb '#bbbbbb' t '{/Symbol f}{/Symbol e} relative to itself / 10^{-14}', "
                    "'' index %d u 4:5 w p pt 7 ps 0.3 lc rgb '#0072B2' t 'diagonal and {/Symbol r}{/Symbol e}', "
                    "'' index %d u 4:6 w p pt 7 ps 0.3 lc rgb '#D55E00' t '{/Symbol f}{/Symbol e} / ({/Symbol f}{/Symbol f} {/Symbol e}{/Symbol e})^{1/2}'\n",
                    noises[noise], out, noise, noise, noise);
        fprintf(wb_gp_body(g), "unset multiplot\n");
    }
    return wb_cmd_commit(f, g);
}
