/* mpmap_hcs.c -- the precision map of chapter 1: the relative error of every
 * output of `hcs coefficients` (the eleven coefficients of hcs_coefficients,
 * k_m included) over the whole accepted domain, alpha in (0, 1] in both forms
 * (the printed one without alpha = 1, which hcs refuses), against the MPFR
 * reference of tests/mpref.h.  Writes the check table (one row per output,
 * form and dimension: the worst error and where, against HCS_ACCURACY) and
 * the figure data and gnuplot script.  For contrast it also measures the
 * direct forms the chapter replaced (the printed sums of a33 and mu, a2 with
 * a rounded alpha^2).  Support code for the tests: the formulas are chapter 1's.
 *
 *   mpmap_hcs --checks FILE --out FILE --gp FILE --fig PATH */
#define _POSIX_C_SOURCE 200809L
#include "hcs.h"
#include "mpref.h"
#include "wb_check.h"
#include "wb_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { NQ = 11, NGRID_MAX = 4096 };
static const char *const qnames[NQ] = {"zeta0", "a2", "I", "eta", "J", "lambda5", "kappa", "mu", "lambda4", "a33", "k_m"};
static const char *const forms[2] = {"corrected", "printed"};

static void values(const hcs_coefficients *c, double v[NQ])
{
    const double x[NQ] = {c->zeta0, c->a2, c->I, c->eta, c->J, c->lambda5, c->kappa, c->mu, c->lambda4, c->a33, c->k_m};
    memcpy(v, x, sizeof x);
}

static void ref_values(const mpref_coefficients *c, long double v[NQ])
{
    const long double x[NQ] = {c->zeta0, c->a2, c->I, c->eta, c->J, c->lambda5, c->kappa, c->mu, c->lambda4, c->a33, c->k_m};
    memcpy(v, x, sizeof x);
}

/* the denominator D(alpha) of a33's fraction (Appendix A), in long double: the scale of the printed a33 */
static long double a33_den(int d, long double a)
{
    return 6.0L * d * (2.0L * d + 1.0L) - 2.0L * d * (11.0L - 2.0L * d) * a + 12.0L * d * a * a - 12.0L * d * a * a * a;
}

/* error of x against the reference r, relative to max(|r|, scale) */
static double err_of(double x, long double r, long double scale)
{
    if (scale > 0.0L && fabsl(r) < scale) return isfinite(x) ? (double)(fabsl((long double)x - r) / scale) : HUGE_VAL;
    return (double)mpref_relerr(x, r);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The alphas of the map: the smallest positive doubles, a uniform grid of
 * 1e-3, 1 - 10^-p (p = 1..15), the doubles just below 1, and 1/sqrt2 +- 10^-p
 * and +- a few ulps; sorted, without repeats. */
static int alpha_grid(double *a)
{
    int n = 0;
    const double tiny[] = {4.9406564584124654e-324, 1e-300, 1e-100, 1e-30, 1e-10, 1e-6, 1e-4};
    for (size_t i = 0; i < sizeof tiny / sizeof tiny[0]; i++) a[n++] = tiny[i];
    for (int j = 1; j <= 1000; j++) a[n++] = j / 1000.0;
    for (int p = 1; p <= 15; p++) {
        a[n++] = 1.0 - pow(10.0, -p);
        a[n++] = 0.70710678118654752 + pow(10.0, -p);
        a[n++] = 0.70710678118654752 - pow(10.0, -p);
    }
    double x = 1.0, y = 0.70710678118654752, z = 0.70710678118654752;
    for (int m = 0; m < 8; m++) {
        x = nextafter(x, 0.0);
        y = nextafter(y, 0.0);
        z = nextafter(z, 1.0);
        a[n++] = x;
        a[n++] = y;
        a[n++] = z;
    }
    a[n++] = 0.70710678118654752;
    for (int p = 1; p <= 12; p++) a[n++] = 0.972 + 0.001 * p; /* around the zero of the printed a33 */
    qsort(a, (size_t)n, sizeof *a, cmp_double);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (m == 0 || a[i] != a[m - 1]) a[m++] = a[i];
    return m;
}

int main(int argc, char **argv)
{
    const char *checks = NULL, *out = NULL, *gp = NULL, *fig = NULL;
    static const wb_prog prog = {"mpmap_hcs", "--checks FILE --out FILE [--gp FILE --fig PATH]",
                                 "The precision map of chapter 1: every output of hcs coefficients against a 200-bit MPFR reference."};
    wb_opt opts[] = {{"checks", WB_OPT_OUTPUT, &checks, "", "check table to write", 0, 0, 0, 0, NULL, 0},
                     WB_OPT_OUT(out), WB_OPT_GP(gp), WB_OPT_FIG(fig)};
    wb_opts_parse_or_exit(&prog, opts, sizeof opts / sizeof opts[0], argc, argv);
    if (!checks) wb_opts_refuse("checks", "is required");
    wb_cmd_need_outputs(out, gp, fig);
    static double grid[NGRID_MAX];
    int ng = alpha_grid(grid);

    /* worst[d-2][form][q] and where */
    double worst[2][2][NQ] = {{{0}}}, where[2][2][NQ] = {{{0}}}, worst_direct[2][3] = {{0}}, where_direct[2][3] = {{0}};
    int nonfinite[2][2] = {{0}};
    wb_data *f = wb_data_open(out, "precision map of chapter 1: hcs coefficients against a 200-bit MPFR reference");
    wb_data_note(f, "reference: tests/mpref.c (GNU MPFR, %d bits, Appendix A as printed); error = |x - ref| / |ref| "
                    "(printed a33: / max(|ref|, 1/D(alpha))); 0 is written as 1e-18 for the log scale; nan: refused",
                 MPREF_PREC);
    wb_data_note(f, "%d values of alpha in (0, 1]; accuracy guaranteed (HCS_ACCURACY): %g", ng, HCS_ACCURACY);
    wb_data_columns(f, "alpha\t1 - alpha\t|alpha - 1/sqrt2|\tlargest error over the 11 outputs: corrected d2\tprinted d2\tcorrected d3\tprinted d3"
                       "\tdirect forms: a33 as a sum (corrected) d2\td3\tmu as the printed difference (printed) d2\td3\ta2 with rounded alpha^2 d2\td3");
    for (int i = 0; i < ng; i++) {
        double alpha = grid[i], row[15] = {alpha, 1.0 - alpha, fabs(alpha - 0.70710678118654752)};
        for (int j = 3; j < 15; j++) row[j] = (double)NAN; /* a cell no form fills */
        for (int d = 2; d <= 3; d++)
            for (int form = 0; form < 2; form++) {
                double *cell = &row[3 + 2 * (d - 2) + form];
                if (form == HCS_PRINTED && alpha == 1.0) { *cell = (double)NAN; continue; } /* refused by hcs */
                hcs_coefficients c;
                mpref_coefficients r;
                double v[NQ];
                long double rv[NQ];
                hcs_coefficients_compute(d, alpha, (hcs_form)form, &c);
                mpref_coefficients_compute(d, alpha, (mpref_form)form, &r);
                values(&c, v);
                ref_values(&r, rv);
                nonfinite[d - 2][form] += !hcs_coefficients_finite(&c, NULL);
                double m = 0.0;
                for (int q = 0; q < NQ; q++) {
                    long double scale = form == HCS_PRINTED && q == 9 ? 1.0L / a33_den(d, alpha) : 0.0L;
                    double e = err_of(v[q], rv[q], scale);
                    if (e > worst[d - 2][form][q]) { worst[d - 2][form][q] = e; where[d - 2][form][q] = alpha; }
                    m = fmax(m, e);
                }
                *cell = fmax(m, 1e-18);
                if (form == HCS_CORRECTED) {
                    /* the direct forms: a33 as the printed sum with the corrected constant; a2 with 1 - 2 alpha*alpha */
                    double den = 6.0 * d * (2.0 * d + 1.0) - 2.0 * d * (11.0 - 2.0 * d) * alpha + 12.0 * d * alpha * alpha - 12.0 * d * alpha * alpha * alpha;
                    double num = 2.0 + d - 6.0 * d * d - (10.0 - 15.0 * d + 2.0 * d * d) * alpha - 2.0 * (2.0 + 7.0 * d) * alpha * alpha + 2.0 * (10.0 - d) * alpha * alpha * alpha;
                    double a33 = (d + 1.0) / (2.0 * d) + (d + 2.0) / (4.0 * d) * c.a2 + num / den;
                    double dena2 = 9.0 + 24.0 * d + (8.0 * d - 41.0) * alpha + 30.0 * alpha * alpha * (1.0 - alpha);
                    double a2 = 16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha) / dena2;
                    double e33 = err_of(a33, r.a33, 0.0L), ea2 = err_of(a2, r.a2, 0.0L);
                    row[7 + (d - 2)] = fmax(e33, 1e-18);
                    row[11 + (d - 2)] = fmax(ea2, 1e-18);
                    if (e33 > worst_direct[d - 2][0]) { worst_direct[d - 2][0] = e33; where_direct[d - 2][0] = alpha; }
                    if (ea2 > worst_direct[d - 2][2]) { worst_direct[d - 2][2] = ea2; where_direct[d - 2][2] = alpha; }
                } else {
                    double mu = 2.0 * c.kappa - (d + 2.0) * (2.0 + c.a2) / (4.0 * fabs(c.lambda5));
                    double emu = err_of(mu, r.mu, 0.0L);
                    row[9 + (d - 2)] = fmax(emu, 1e-18);
                    if (emu > worst_direct[d - 2][1]) { worst_direct[d - 2][1] = emu; where_direct[d - 2][1] = alpha; }
                }
            }
        wb_data_row(f, row, 15);
    }

    wb_data *t = wb_check_open(checks);
    if (!t) return 1;
    char id[96], desc[400];
    wb_check_row(t, "hcs.prec.alphas", "appen:1", "values of alpha in the map (both forms, d = 2 and 3; the printed form without alpha = 1)",
                 ng, 0.0, 0.0, WB_INFO);
    for (int d = 2; d <= 3; d++)
        for (int form = 0; form < 2; form++) {
            double all = 0.0, at = 0.0;
            const char *wq = "";
            for (int q = 0; q < NQ; q++) {
                snprintf(id, sizeof id, "hcs.prec.%s.%s.d%d", qnames[q], forms[form], d);
                snprintf(desc, sizeof desc, "%s (%s form, d=%d): largest %s error against the %d-bit MPFR reference over %d alphas in (0, 1%s "
                         "(1 - 10^-p, 1/sqrt2 +- 10^-p and +- 8 ulps included), at alpha = %.17g; tolerance: HCS_ACCURACY",
                         qnames[q], forms[form], d, form == HCS_PRINTED && q == 9 ? "error, relative to max(|a33|, 1/D(alpha)), of the" : "relative",
                         MPREF_PREC, ng - (form == HCS_PRINTED), form == HCS_PRINTED ? ")" : "]", where[d - 2][form][q]);
                wb_check(t, id, q == 10 ? "eq:km" : (q == 5 ? "appen:1 lambda5" : "appen:1"), desc, worst[d - 2][form][q], 0.0, HCS_ACCURACY);
                if (worst[d - 2][form][q] > all) { all = worst[d - 2][form][q]; at = where[d - 2][form][q]; wq = qnames[q]; }
            }
            snprintf(id, sizeof id, "hcs.prec.worst.%s.d%d", forms[form], d);
            snprintf(desc, sizeof desc, "largest error of any output, %s form (d=%d): %s at alpha = %.17g", forms[form], d, wq, at);
            wb_check(t, id, "appen:1", desc, all, 0.0, HCS_ACCURACY);
            snprintf(id, sizeof id, "hcs.prec.finite.%s.d%d", forms[form], d);
            snprintf(desc, sizeof desc, "outputs that are not finite at the alphas hcs accepts, %s form (d=%d)", forms[form], d);
            wb_check(t, id, "appen:1", desc, nonfinite[d - 2][form], 0.0, 0.0);
        }
    static const char *const dnames[3] = {"a33_direct_sum", "mu_printed_difference", "a2_rounded_square"};
    static const char *const dwhat[3] = {"a33 as the printed sum (corrected constant)", "the printed mu as printed, 2 kappa - (d+2)(2+a2)/(4|lambda5|)",
                                         "a2 with 1 - 2 alpha*alpha rounded"};
    for (int d = 2; d <= 3; d++)
        for (int j = 0; j < 3; j++) {
            snprintf(id, sizeof id, "hcs.prec.%s.d%d", dnames[j], d);
            snprintf(desc, sizeof desc, "the direct form the chapter replaced, %s: largest relative error over the map (d=%d), at alpha = %.17g",
                     dwhat[j], d, where_direct[d - 2][j]);
            wb_check_row(t, id, "appen:1", desc, worst_direct[d - 2][j], 0.0, 0.0, WB_INFO);
        }
    if (wb_data_commit(t)) return 1;

    wb_gp *g = NULL;
    if (gp) {
        g = wb_gp_open(gp, fig, "precision map of chapter 1");
        fprintf(wb_gp_body(g),
                "set multiplot layout 1,2 title \"hcs coefficients against a 200-bit MPFR reference\\nlargest relative error of the 11 outputs (points); the direct forms replaced (lines, small points)\"\n"
                "set logscale xy\nset format x '10^{%%L}'\nset format y '10^{%%L}'\nset yrange [1e-18:10]\nset ylabel 'relative error'\nset key top left font ',8'\n"
                "set arrow 1 from graph 0, first %g to graph 1, first %g nohead lt 8 dt 2\nset label 1 'guaranteed: %g' at graph 0.6, first %g offset 0,0.7 font ',8'\n"
                "set xlabel '1 - {/Symbol a}'\nset xrange [1e-17:1]\n"
                "plot '%s' u 2:4 w p pt 7 ps 0.4 lt 1 t 'corrected, d = 2', '' u 2:6 w p pt 7 ps 0.4 lt 2 t 'corrected, d = 3', "
                "'' u 2:5 w p pt 6 ps 0.5 lt 3 t 'printed, d = 2', '' u 2:7 w p pt 6 ps 0.5 lt 4 t 'printed, d = 3', "
                "'' u 2:9 w l lt 2 dt 1 t 'direct a_{33} sum, d = 3', '' u 2:10 w l lt 3 dt 1 t 'printed {/Symbol m} as a difference, d = 2'\n"
                "set xlabel '|{/Symbol a} - 1/{/Symbol \\326}2|'\nset xrange [1e-17:1]\n"
                "plot '%s' u 3:4 w p pt 7 ps 0.4 lt 1 t 'corrected, d = 2', '' u 3:6 w p pt 7 ps 0.4 lt 2 t 'corrected, d = 3', "
                "'' u 3:5 w p pt 6 ps 0.5 lt 3 t 'printed, d = 2', '' u 3:7 w p pt 6 ps 0.5 lt 4 t 'printed, d = 3', "
                "'' u 3:12 w p pt 1 ps 0.5 lt 5 t 'a_2 with a rounded {/Symbol a}^2, d = 2'\nunset multiplot\n",
                HCS_ACCURACY, HCS_ACCURACY, HCS_ACCURACY, HCS_ACCURACY, out, out);
    }
    return wb_cmd_commit(f, g);
}
