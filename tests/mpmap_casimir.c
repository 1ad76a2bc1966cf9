/* mpmap_casimir.c -- the precision map of chapter 5: the force f_i that
 * `casimir` prints, by every method, over boxes and alphas it accepts
 * (cas_force_evaluate returns CAS_OK), against references of higher
 * precision:
 *   sum, weak correlation -- the same truncated lattice sum (the same modes:
 *     membership by the double predicate of the module) with every term in
 *     long double from the MPFR reference's zeta0, eta, kappa (tests/mpref.h);
 *   sum, exact and white correlations -- the same, each mode's S_phi_eps
 *     from the 200-bit S = M^{-1} Q and eta at alpha from the reference;
 *   sum, convective flux of the weak correlation, smooth cutoff -- the theta
 *     function integral of Section sec:cas-convective at tolerance 1e-13 (a
 *     second algorithm);
 *   images -- exp(-k0^2/K^2) times the long double smooth lattice sum at
 *     K = 40 / min L_i (Section sec:cas-smooth: exact up to exp(-400));
 *   closed -- eq:f1c in long double from the reference.
 * Errors of the sums are relative to the scale of their terms (the prefactor
 * times sum |term|, the size round-off is measured against); of the closed
 * form relative to f_1.  Writes the check table (against CAS_ACCURACY) and
 * the figure data and script.  Support code for the tests: the formulas
 * are chapter 5's.
 *
 *   mpmap_casimir --checks FILE --out FILE [--gp FILE --fig PATH] */
#define _POSIX_C_SOURCE 200809L
#include "casimir.h"
#include "mpref.h"
#include "wb_check.h"
#include "wb_cmd.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { M_WEAK, M_EXACT, M_WHITE, M_CONV, M_IMAGES, M_CLOSED, NM };
static const char *const mnames[NM] = {"sum_weak", "sum_exact", "sum_white", "sum_convective", "images", "closed"};

/* The truncated lattice sum of eq:pijc in long double: the modes cas_force_sum visits (reduced, the same double
 * predicates), each term from the reference (own: the exact and white S from chapter 2's double solve instead). Fills f, returns the scale. */
static long double ref_sum(const cas_box *b, int corr, int own, long double f[3])
{
    int d = b->d;
    mpref_coefficients r, r1;
    mpref_coefficients_compute(d, b->alpha, MPREF_CORRECTED, &r);
    mpref_coefficients_compute(d, 1.0, MPREF_CORRECTED, &r1);
    long double D1 = (d - 1.0L) * (d + 2.0L) * r1.eta + 2.0L * r1.kappa, k0_sq = d * d * r.zeta0 / (4.0L * D1);
    long double A = 4.0L * ((d * d - 1.0L) * r1.eta + r1.kappa) / (d * d), pi = acosl(-1.0L);
    long double V = 1.0L, acc[3] = {0.0L, 0.0L, 0.0L}, abs_acc = 0.0L;
    for (int i = 0; i < d; i++) V *= b->L[i];
    long double pref = 2.0L * (corr == CAS_WEAK ? r1.eta : r.eta) / (d * (V / powl(b->density, d - 1)));
    long nmax[3] = {0, 0, 0}, n[3];
    for (int i = 0; i < d; i++) {
        double dk = 2.0 * M_PI / b->L[i];
        nmax[i] = b->cutoff == CAS_SQUARE ? (long)floor(b->n_M) : b->cutoff == CAS_SPHERE ? (long)floor(b->K / dk) : (long)ceil(6.5 * b->K / dk);
    }
    for (n[0] = 0; n[0] <= nmax[0]; n[0]++)
        for (n[1] = 0; n[1] <= nmax[1]; n[1]++)
            for (n[2] = 0; n[2] <= nmax[2]; n[2]++) {
                double k_sq = 0.0; /* the module's double predicate decides membership */
                long double kv[3] = {0.0L, 0.0L, 0.0L}, kl_sq = 0.0L, w = 1.0L;
                for (int i = 0; i < d; i++) {
                    double kd = 2.0 * M_PI * n[i] / b->L[i];
                    k_sq += kd * kd;
                    kv[i] = 2.0L * pi * n[i] / b->L[i];
                    kl_sq += kv[i] * kv[i];
                    if (n[i] != 0) w *= 2.0L;
                }
                if (k_sq == 0.0) continue;
                if (b->cutoff == CAS_SPHERE && k_sq >= b->K * b->K) continue;
                if (b->cutoff == CAS_SMOOTH) w *= expl(-kl_sq / ((long double)b->K * b->K));
                long double g;
                if (corr == CAS_WEAK) g = A * k0_sq / (kl_sq + k0_sq);
                else if (own) { /* chapter 2's double S, summed in long double: the sum's own error */
                    hcs_coefficients c;
                    fh_structure S;
                    hcs_coefficients_compute(d, b->alpha, HCS_CORRECTED, &c);
                    if (fh_structure_solve(&c, sqrt(k_sq), corr == CAS_WHITE ? FH_WHITE : FH_COLORED, &S)) return -1.0L;
                    g = (long double)S.v[FH_PHI_EPS] / sqrt(k_sq);
                } else {
                    long double S[6];
                    if (mpref_structure(d, b->alpha, sqrt(k_sq), corr == CAS_WHITE ? MPREF_WHITE : MPREF_COLORED, MPREF_CORRECTED, S)) return -1.0L;
                    g = S[4] / sqrtl(kl_sq);
                }
                for (int i = 0; i < d; i++) {
                    long double term = w * g * (d * kv[i] * kv[i] - kl_sq);
                    acc[i] += term;
                    if (i == 0) abs_acc += fabsl(term);
                }
            }
    for (int i = 0; i < 3; i++) f[i] = i < d ? pref * acc[i] : 0.0L;
    return pref * abs_acc;
}

int main(int argc, char **argv)
{
    const char *checks = NULL, *out = NULL, *gp = NULL, *fig = NULL;
    static const wb_prog prog = {"mpmap_casimir", "--checks FILE --out FILE [--gp FILE --fig PATH]",
                                 "The precision map of chapter 5: the force of every casimir method against references of higher precision."};
    wb_opt opts[] = {{"checks", WB_OPT_OUTPUT, &checks, "", "check table to write", 0, 0, 0, 0, NULL, 0},
                     WB_OPT_OUT(out), WB_OPT_GP(gp), WB_OPT_FIG(fig)};
    wb_opts_parse_or_exit(&prog, opts, sizeof opts / sizeof opts[0], argc, argv);
    if (!checks) wb_opts_refuse("checks", "is required");
    wb_cmd_need_outputs(out, gp, fig);
    gsl_set_error_handler_off();
    wb_data *f = wb_data_open(out, "precision map of chapter 5: casimir against references of higher precision");
    wb_data_note(f, "references: long double lattice sums from the %d-bit MPFR coefficients and S (tests/mpref.c), the theta-function integral (convective), "
                    "exp(-k0^2/K^2) times a long double smooth sum (images), eq:f1c in long double (closed); error relative to the scale of the terms (closed: to |f1|)", MPREF_PREC);
    wb_data_columns(f, "method (0 sum weak, 1 sum exact, 2 sum white, 3 convective, 4 images, 5 closed)\td\talpha\tL1\tL2\tcutoff (0 sphere, 1 square, 2 smooth)\terror\tf1");
    double worst[NM] = {0}, wa[NM] = {0}, wl1[NM] = {0}, wl2[NM] = {0};
    double worst_total[NM] = {0}, wta[NM] = {0};
    long count[NM] = {0}, refused = 0;
    int exact_pair[NM] = {0}, exact_pair_ok[NM] = {0};
    static const double alphas[] = {0.45, 0.6, 0.75, 0.85, 0.95, 0.99, 0.999999, 1.0};
    static const double boxes2[][2] = {{2.0, 1.0}, {1.0, 1.0}, {3.1, 1.3}, {0.5, 4.0}, {0.025, 1.0}, {4.0, 3.5}, {1.0, 2.0}};
    static const double boxes3[][3] = {{2.0, 1.5, 1.0}, {1.5, 1.5, 1.5}};
    for (size_t a = 0; a < sizeof alphas / sizeof alphas[0]; a++)
        for (int d = 2; d <= 3; d++) {
            size_t nb = d == 2 ? sizeof boxes2 / sizeof boxes2[0] : sizeof boxes3 / sizeof boxes3[0];
            for (size_t j = 0; j < nb; j++) {
                double L[3] = {d == 2 ? boxes2[j][0] : boxes3[j][0], d == 2 ? boxes2[j][1] : boxes3[j][1], d == 2 ? 1.0 : boxes3[j][2]};
                for (int m = 0; m < NM; m++)
                    for (int cut = 0; cut < 3; cut++) {
                        if ((m == M_IMAGES || m == M_CLOSED) && cut != CAS_SMOOTH) continue; /* one evaluation each */
                        if (m == M_CONV && cut != CAS_SMOOTH) continue;
                        if (m == M_CLOSED && d == 3) continue;
                        if ((m == M_EXACT || m == M_WHITE) && (j > 1 || a % 2)) continue; /* a 6 x 6 200-bit solve per mode: fewer boxes */
                        cas_box b;
                        cas_box_init(&b, d, alphas[a], 0.025, L);
                        b.cutoff = (cas_cutoff)cut;
                        b.correlation = m == M_EXACT ? CAS_EXACT : m == M_WHITE ? CAS_WHITE : CAS_WEAK;
                        if (d == 3) { b.K = cut == CAS_SMOOTH ? 12.0 : 30.0; b.n_M = 8.0; }
                        else if (cut == CAS_SMOOTH) b.K = 100.0;
                        if (m == M_EXACT || m == M_WHITE) { b.K = d == 2 ? 15.0 : 6.0; b.n_M = d == 2 ? 8.0 : 3.0; }
                        if (m == M_CONV) { b.flux = CAS_FLUX_CONVECTIVE; b.K = d == 2 ? 80.0 : 20.0; }
                        cas_evaluation e;
                        cas_method meth = m == M_IMAGES ? CAS_METHOD_IMAGES : m == M_CLOSED ? CAS_METHOD_CLOSED : CAS_METHOD_SUM;
                        if (cas_force_evaluate(&b, meth, &e) != CAS_OK) { refused++; continue; }
                        long double rf[3] = {0.0L, 0.0L, 0.0L}, scale;
                        if (m == M_CLOSED) {
                            mpref_coefficients r, r1;
                            mpref_coefficients_compute(2, b.alpha, MPREF_CORRECTED, &r);
                            mpref_coefficients_compute(2, 1.0, MPREF_CORRECTED, &r1);
                            long double L1 = L[0], L2 = L[1];
                            rf[0] = -(3.0L * r1.eta + r1.kappa) * r1.eta * r.zeta0 / (16.0L * (2.0L * r1.eta + r1.kappa)) * (L1 + L2) / (L1 * L2) * (L1 * L1 - L2 * L2) / (L1 * L1 + L2 * L2);
                            rf[1] = -rf[0];
                            scale = fabsl(rf[0]);
                        } else if (m == M_CONV) {
                            double fl[3];
                            if (cas_convective_laplace(&b, 1e-13, fl) != GSL_SUCCESS) { refused++; continue; }
                            for (int i = 0; i < d; i++) rf[i] = fl[i];
                            scale = e.r.scale;
                        } else if (m == M_IMAGES) {
                            cas_box s = b;
                            double L_min = fmin(L[0], fmin(L[1], d == 3 ? L[2] : HUGE_VAL)), k0_sq;
                            s.K = 40.0 / L_min;
                            cas_weak_amplitude(d, b.alpha, &k0_sq);
                            scale = ref_sum(&s, CAS_WEAK, 0, rf) * expl(-(long double)k0_sq / ((long double)s.K * s.K));
                            for (int i = 0; i < d; i++) rf[i] *= expl(-(long double)k0_sq / ((long double)s.K * s.K));
                        } else {
                            scale = ref_sum(&b, b.correlation, 1, rf);
                            if (scale < 0.0L) { fprintf(stderr, "mpmap_casimir: the reference refused a mode\n"); return 1; }
                            if (m == M_EXACT || m == M_WHITE) { /* and the total error, with chapter 2's S against the 200-bit one */
                                long double tf[3] = {0.0L, 0.0L, 0.0L}, ts = ref_sum(&b, b.correlation, 0, tf);
                                if (ts < 0.0L) { fprintf(stderr, "mpmap_casimir: the reference refused a mode\n"); return 1; }
                                double te = 0.0;
                                for (int i = 0; i < d; i++) te = fmax(te, ts > 0.0L ? (double)(fabsl((long double)e.f[i] - tf[i]) / ts) : (e.f[i] == 0.0 ? 0.0 : HUGE_VAL));
                                if (te > worst_total[m]) { worst_total[m] = te; wta[m] = b.alpha; }
                            }
                        }
                        double err = 0.0;
                        for (int i = 0; i < d; i++) err = fmax(err, scale > 0.0L ? (double)(fabsl((long double)e.f[i] - rf[i]) / scale) : (e.f[i] == 0.0 ? 0.0 : HUGE_VAL));
                        if (!isfinite(e.f[0])) err = HUGE_VAL;
                        if (d == 2) { exact_pair[m]++; exact_pair_ok[m] += e.f[0] + e.f[1] == 0.0; }
                        count[m]++;
                        if (err > worst[m]) { worst[m] = err; wa[m] = b.alpha; wl1[m] = L[0]; wl2[m] = L[1]; }
                        double row[8] = {m, d, b.alpha, L[0], L[1], cut, fmax(err, 1e-18), e.f[0]};
                        wb_data_row(f, row, 8);
                    }
            }
        }
    wb_data *t = wb_check_open(checks);
    if (!t) return 1;
    char id[96], desc[480];
    static const char *const what[NM] = {
        "the lattice sum with the weak correlation (sphere at the paper's K, square at Appendix C's n_M, smooth at K = 100; d = 3: 30, 8, 12), against the same sum in long double from the MPFR coefficients",
        "the lattice sum with the exact coloured correlation (K = 15, n_M = 8; d = 3: 6, 3), against the same sum in long double of chapter 2's S",
        "the same with white noise",
        "the convective flux of the weak correlation, smooth cutoff K = 80 (d = 3: 20), against the theta-function integral at tolerance 1e-13",
        "the image sum, against exp(-k0^2/K^2) times the long double smooth lattice sum at K = 40 / min L_i",
        "eq:f1c, against the same formula in long double from the MPFR coefficients (relative to |f1|)"};
    for (int m = 0; m < NM; m++) {
        snprintf(id, sizeof id, "cas.prec.%s", mnames[m]);
        snprintf(desc, sizeof desc, "%s: largest error relative to the scale of its terms over %ld accepted (alpha, box, cutoff), at alpha = %.17g, %g x %g; tolerance CAS_ACCURACY",
                 what[m], count[m], wa[m], wl1[m], wl2[m]);
        wb_check(t, id, m == M_CLOSED ? "eq:f1c" : "eq:pijc", desc, worst[m], 0.0, CAS_ACCURACY);
        if (m == M_EXACT || m == M_WHITE) {
            snprintf(id, sizeof id, "cas.prec.%s_total", mnames[m]);
            snprintf(desc, sizeof desc, "%s with each mode's S from the 200-bit solve instead of chapter 2's double one: the total error, relative to the scale of the terms, "
                     "at alpha = %.17g (INFO: chapter 2 states the accuracy of S)", mnames[m], wta[m]);
            wb_check_row(t, id, "eq:pijc", desc, worst_total[m], 0.0, 0.0, WB_INFO);
        }
        snprintf(id, sizeof id, "cas.prec.f2_minus_f1.%s", mnames[m]);
        snprintf(desc, sizeof desc, "%s: d = 2 evaluations where f1 + f2 is not exactly 0 (of %d)", mnames[m], exact_pair[m]);
        wb_check(t, id, "eq:pijc", desc, (double)(exact_pair[m] - exact_pair_ok[m]), 0.0, 0.0);
    }
    wb_check_row(t, "cas.prec.refused", "eq:km", "evaluations of the map refused by cas_force_evaluate (no steady state, thin box or cost): outside the accepted domain", (double)refused, 0.0, 0.0, WB_INFO);
    if (wb_data_commit(t)) return 1;
    wb_gp *g = NULL;
    if (gp) {
        g = wb_gp_open(gp, fig, "precision map of chapter 5");
        fprintf(wb_gp_body(g),
                "set title \"casimir against references of higher precision: error relative to the scale of the terms\"\n"
                "set logscale y\nset format y '10^{%%L}'\nset yrange [1e-19:1e-10]\nset ylabel 'error / scale'\nset xlabel '1 - {/Symbol a}  (0 plotted at 10^{-8})'\n"
                "set logscale x\nset format x '10^{%%L}'\nset xrange [3e-9:1]\nset key top left font ',8'\n"
                "set arrow 1 from graph 0, first %g to graph 1, first %g nohead lt 8 dt 2\nset label 1 'guaranteed: %g' at graph 0.6, first %g offset 0,0.7 font ',8'\n"
                "om(a) = a < 1 ? 1 - a : 1e-8\n"
                "plot for [m=0:5] '%s' u (om($3) * (1 + 0.04 * m)):($1 == m ? $7 : 1/0) w p pt (m + 4) ps 0.7 lt (m + 1) t word('sum-weak sum-exact sum-white convective images closed', m + 1)\n",
                CAS_ACCURACY, CAS_ACCURACY, CAS_ACCURACY, CAS_ACCURACY, out);
    }
    return wb_cmd_commit(f, g);
}
