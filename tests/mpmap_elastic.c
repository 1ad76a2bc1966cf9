/* mpmap_elastic.c -- the precision map of chapter 3: every output of
 * `elastic coefficients` and `elastic range` against the MPFR reference of
 * tests/mpref.h.  The reference coefficients come from the 200-bit S itself,
 * not from the printed formulas: at k = 1e-15, two-point extrapolation in
 * h = k^2 gives c0 = (4 S(k) - S(2k)) / 3 and c2 = (S(2k) - S(k)) / (3 k^2) with
 * errors O(k^2) and O(2^-200 / k^2), both far below 1e-25 (the odd entries
 * the same for S / k).  The validity ranges are recomputed with the
 * truncation error evaluated on the reference S, by the scan and bisection of
 * el_valid_k (chapter 3), for tolerances from just above el_tol_floor to 0.1.
 * Writes the check table and the figure data and script.  Support code for
 * the tests: the formulas are chapter 3's.
 *
 *   mpmap_elastic --checks FILE --out FILE [--gp FILE --fig PATH] */
#define _POSIX_C_SOURCE 200809L
#include "el.h"
#include "mpref.h"
#include "wb_check.h"
#include "wb_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const names[FH_NS] = {"rho_rho", "rho_phi", "rho_eps", "phi_phi", "phi_eps", "eps_eps"};

/* the reference coefficients lead[e], next[e] (long double) from the 200-bit S at k = 1e-15 and 2e-15 */
static void ref_coefficients(int d, long double lead[FH_NS], long double next[FH_NS])
{
    mpref_mp_coefficients c;
    mpref_mp_init(&c);
    mpfr_t one, k, k2, S1[6], S2[6], t, u;
    mpfr_inits2(MPREF_PREC, one, k, k2, t, u, (mpfr_ptr)0);
    for (int e = 0; e < 6; e++) mpfr_inits2(MPREF_PREC, S1[e], S2[e], (mpfr_ptr)0);
    mpfr_set_ui(one, 1, MPFR_RNDN);
    mpref_mp_coefficients_compute(d, one, MPREF_CORRECTED, &c);
    mpfr_set_d(k, 1e-15, MPFR_RNDN);
    mpfr_mul_ui(k2, k, 2, MPFR_RNDN);
    mpref_mp_structure(&c, k, MPREF_COLORED, S1);
    mpref_mp_structure(&c, k2, MPREF_COLORED, S2);
    for (int e = 0; e < 6; e++) {
        if (el_entry_is_odd(e)) { mpfr_div(S1[e], S1[e], k, MPFR_RNDN); mpfr_div(S2[e], S2[e], k2, MPFR_RNDN); }
        mpfr_mul_ui(t, S1[e], 4, MPFR_RNDN); /* c0 = (4 S(k) - S(2k)) / 3 */
        mpfr_sub(t, t, S2[e], MPFR_RNDN);
        mpfr_div_ui(t, t, 3, MPFR_RNDN);
        lead[e] = mpfr_get_ld(t, MPFR_RNDN);
        mpfr_sub(u, S2[e], S1[e], MPFR_RNDN); /* c2 = (S(2k) - S(k)) / (3 k^2) */
        mpfr_div(u, u, k, MPFR_RNDN);
        mpfr_div(u, u, k, MPFR_RNDN);
        mpfr_div_ui(u, u, 3, MPFR_RNDN);
        next[e] = mpfr_get_ld(u, MPFR_RNDN);
    }
    for (int e = 0; e < 6; e++) mpfr_clears(S1[e], S2[e], (mpfr_ptr)0);
    mpfr_clears(one, k, k2, t, u, (mpfr_ptr)0);
    mpref_mp_clear(&c);
}

/* |printed truncation / reference S - 1| at k, the truncation error on the reference */
static double ref_trunc_error(int d, int e, const double *lead, const double *next, double k)
{
    long double S[6];
    if (mpref_structure(d, 1.0, k, MPREF_COLORED, MPREF_CORRECTED, S)) return HUGE_VAL;
    if (e == FH_RHO_PHI) return 0.0;
    long double t = el_entry_is_odd(e) ? ((long double)lead[e] + (long double)next[e] * k * k) * k : (long double)lead[e] + (long double)next[e] * k * k;
    return (double)fabsl(t / S[e] - 1.0L);
}

/* el_valid_k's scan and bisection, with the truncation error on the reference */
static double ref_valid_k(int d, int e, const double *lead, const double *next, double tol, double k_max, int n)
{
    double prev = EL_K_LO;
    if (ref_trunc_error(d, e, lead, next, EL_K_LO) > tol) return 0.0;
    for (int i = 1; i <= n; i++) {
        double k = EL_K_LO * pow(k_max / EL_K_LO, (double)i / n);
        if (ref_trunc_error(d, e, lead, next, k) > tol) {
            double lo = prev, hi = k;
            for (int it = 0; it < 60; it++) {
                double mid = 0.5 * (lo + hi);
                if (ref_trunc_error(d, e, lead, next, mid) > tol) hi = mid; else lo = mid;
            }
            return lo;
        }
        prev = k;
    }
    return k_max;
}

int main(int argc, char **argv)
{
    const char *checks = NULL, *out = NULL, *gp = NULL, *fig = NULL;
    static const wb_prog prog = {"mpmap_elastic", "--checks FILE --out FILE [--gp FILE --fig PATH]",
                                 "The precision map of chapter 3: elastic coefficients and elastic range against a 200-bit MPFR reference."};
    wb_opt opts[] = {{"checks", WB_OPT_OUTPUT, &checks, "", "check table to write", 0, 0, 0, 0, NULL, 0},
                     WB_OPT_OUT(out), WB_OPT_GP(gp), WB_OPT_FIG(fig)};
    wb_opts_parse_or_exit(&prog, opts, sizeof opts / sizeof opts[0], argc, argv);
    if (!checks) wb_opts_refuse("checks", "is required");
    wb_cmd_need_outputs(out, gp, fig);
    wb_data *f = wb_data_open(out, "precision map of chapter 3: elastic coefficients and elastic range against a 200-bit MPFR reference");
    wb_data_note(f, "reference coefficients: two-point extrapolation of the %d-bit S at k = 1e-15, 2e-15 (tests/mpref.c); ranges: el_valid_k's scan on the reference S", MPREF_PREC);
    wb_data_note(f, "kind 0: a coefficient (x: 0 for the k^0 or k^1 one, 1 for the next; error absolute, bound: the reported err); kind 1: a range (x: tol; error relative)");
    wb_data_columns(f, "d\tkind\tentry\tx\terror\treported error bound (kind 0) or k_v (kind 1)");
    double worst_abs[2][2] = {{0}}, worst_ratio[2] = {0}, worst_err[2][2] = {{0}}, worst_kv[2] = {0}, wkv_tol[2] = {0};
    int wkv_e[2] = {0}, wr_e[2] = {0}, wr_o[2] = {0};
    long nranges[2] = {0, 0};
    for (int d = 2; d <= 3; d++) {
        hcs_coefficients c;
        hcs_coefficients_compute(d, 1.0, HCS_CORRECTED, &c);
        el_expansion x;
        el_extract(&c, 0.5, 14, &x);
        long double rl[FH_NS], rn[FH_NS];
        ref_coefficients(d, rl, rn);
        for (int e = 0; e < FH_NS; e++)
            for (int o = 0; o < 2; o++) {
                const wb_value *v = o ? &x.next[e] : &x.lead[e];
                double a = (double)fabsl((long double)v->val - (o ? rn[e] : rl[e]));
                worst_abs[d - 2][o] = fmax(worst_abs[d - 2][o], a);
                worst_err[d - 2][o] = fmax(worst_err[d - 2][o], v->err);
                double ratio = v->err > 0.0 ? a / v->err : (a > 0.0 ? HUGE_VAL : 0.0);
                if (ratio > worst_ratio[d - 2]) { worst_ratio[d - 2] = ratio; wr_e[d - 2] = e; wr_o[d - 2] = o; }
                double row[6] = {d, 0, e, o, fmax(a, 1e-18), fmax(v->err, 1e-18)};
                wb_data_row(f, row, 6);
            }
        double lead[FH_NS], next[FH_NS];
        el_printed(d, c.eta, c.kappa, lead, next);
        int worst;
        double floor_ = el_tol_floor(&c, &worst);
        const double tols[7] = {1.01 * floor_, 1e-5, 1e-4, 1e-3, 0.01, 0.03, 0.1};
        for (int t = 0; t < 7; t++)
            for (int e = 0; e < FH_NS; e++) {
                if (e == FH_RHO_PHI) continue;
                double kv = el_valid_k(&c, e, tols[t], 10.0, 200), kr = ref_valid_k(d, e, lead, next, tols[t], 10.0, 200);
                double rel = kr > 0.0 ? fabs(kv / kr - 1.0) : (kv == 0.0 ? 0.0 : HUGE_VAL);
                if (rel > worst_kv[d - 2]) { worst_kv[d - 2] = rel; wkv_tol[d - 2] = tols[t]; wkv_e[d - 2] = e; }
                nranges[d - 2]++;
                double row[6] = {d, 1, e, tols[t], fmax(rel, 1e-18), kv};
                wb_data_row(f, row, 6);
            }
    }
    wb_data *t = wb_check_open(checks);
    if (!t) return 1;
    char id[96], desc[400];
    for (int d = 2; d <= 3; d++) {
        for (int o = 0; o < 2; o++) {
            snprintf(id, sizeof id, "el.prec.%s.d%d", o ? "next" : "lead", d);
            snprintf(desc, sizeof desc, "elastic coefficients, the %s coefficients (d=%d): largest absolute error against the %d-bit MPFR extrapolation of S at k = 1e-15; tolerance EL_ACCURACY",
                     o ? "k^2 (k^3)" : "k^0 (k^1)", d, MPREF_PREC);
            wb_check(t, id, "eq:epep0", desc, worst_abs[d - 2][o], 0.0, EL_ACCURACY);
            snprintf(id, sizeof id, "el.prec.%s_bound.d%d", o ? "next" : "lead", d);
            snprintf(desc, sizeof desc, "elastic coefficients, the largest error bound reported for the %s coefficients (d=%d): the accuracy stated is at most EL_ACCURACY",
                     o ? "k^2 (k^3)" : "k^0 (k^1)", d);
            wb_check(t, id, "eq:epep0", desc, worst_err[d - 2][o], 0.0, EL_ACCURACY);
        }
        snprintf(id, sizeof id, "el.prec.err_honest.d%d", d);
        snprintf(desc, sizeof desc, "elastic coefficients (d=%d): largest ratio of the actual error (against MPFR) to the reported error bound, at the k^%d coefficient of %s; "
                 "at most 1: every reported error is an upper bound", d, el_entry_is_odd(wr_e[d - 2]) ? (wr_o[d - 2] ? 3 : 1) : (wr_o[d - 2] ? 2 : 0), names[wr_e[d - 2]]);
        wb_check(t, id, "eq:epep0", desc, worst_ratio[d - 2], 0.0, 1.0);
        snprintf(id, sizeof id, "el.prec.range.d%d", d);
        snprintf(desc, sizeof desc, "elastic range (d=%d): largest relative error of k_v against the same scan on the MPFR S, over %ld ranges (tol from 1.01 times the floor to 0.1), "
                 "at %s, tol = %.3g; tolerance EL_RANGE_ACCURACY", d, nranges[d - 2], names[wkv_e[d - 2]], wkv_tol[d - 2]);
        wb_check(t, id, "sec:sc D", desc, worst_kv[d - 2], 0.0, EL_RANGE_ACCURACY);
    }
    if (wb_data_commit(t)) return 1;
    wb_gp *g = NULL;
    if (gp) {
        g = wb_gp_open(gp, fig, "precision map of chapter 3");
        fprintf(wb_gp_body(g),
                "set multiplot layout 1,2 title \"elastic against a 200-bit MPFR reference\"\n"
                "unset logscale x\nset format x\nunset xlabel\nset logscale y\nset format y '10^{%%L}'\nset yrange [1e-18:1e-6]\nset key top left font ',8'\nset xtics ('rho rho' 0, 'rho phi (= 0)' 1, 'rho eps' 2, 'phi phi' 3, 'phi eps' 4, 'eps eps' 5)\n"
                "set xrange [-0.5:5.5]\nset ylabel 'absolute error'\nset title 'coefficients: actual error (filled) and reported bound (open)'\n"
                "plot '%s' u ($2 == 0 && $1 == 2 && $4 == 0 ? $3 - 0.15 : 1/0):5 w p pt 7 lt 1 t 'k^0, k^1 (d = 2)', '' u ($2 == 0 && $1 == 2 && $4 == 0 ? $3 - 0.15 : 1/0):6 w p pt 6 lt 1 notitle, "
                "'' u ($2 == 0 && $1 == 2 && $4 == 1 ? $3 - 0.05 : 1/0):5 w p pt 5 lt 2 t 'k^2, k^3 (d = 2)', '' u ($2 == 0 && $1 == 2 && $4 == 1 ? $3 - 0.05 : 1/0):6 w p pt 4 lt 2 notitle, "
                "'' u ($2 == 0 && $1 == 3 && $4 == 0 ? $3 + 0.05 : 1/0):5 w p pt 9 lt 3 t 'k^0, k^1 (d = 3)', '' u ($2 == 0 && $1 == 3 && $4 == 0 ? $3 + 0.05 : 1/0):6 w p pt 8 lt 3 notitle, "
                "'' u ($2 == 0 && $1 == 3 && $4 == 1 ? $3 + 0.15 : 1/0):5 w p pt 11 lt 4 t 'k^2, k^3 (d = 3)', '' u ($2 == 0 && $1 == 3 && $4 == 1 ? $3 + 0.15 : 1/0):6 w p pt 10 lt 4 notitle, "
                "%g w l lt 8 dt 2 t 'EL\\_ACCURACY'\n"
                "set title 'validity ranges: relative error of k_v'\nset ylabel '|k_v / k_v(MPFR) - 1|'\nset logscale x\nset format x '10^{%%L}'\nset xtics auto\nset xrange [1e-6:0.2]\nset yrange [1e-18:1e-2]\nset xlabel 'tol'\n"
                "plot '%s' u ($2 == 1 && $1 == 2 ? $4 : 1/0):5 w p pt 7 lt 1 t 'd = 2', '' u ($2 == 1 && $1 == 3 ? $4 : 1/0):5 w p pt 5 lt 2 t 'd = 3', %g w l lt 8 dt 2 t 'EL\\_RANGE\\_ACCURACY'\n"
                "unset multiplot\n",
                out, EL_ACCURACY, out, EL_RANGE_ACCURACY);
    }
    return wb_cmd_commit(f, g);
}
