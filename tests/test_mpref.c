/* test_mpref.c -- the MPFR reference of the precision maps (tests/mpref.h)
 * against exact facts that do not come from it: the elastic limits of
 * Appendix A (Chapman-Enskog eta and kappa, eq:lam5, a2 = zeta0 = mu = 0),
 * the printed a33(1) by hand, chapter 1's cancelled polynomial of lambda5 and
 * series of a33 and mu near alpha = 1, the elastic white-noise equilibrium,
 * eq:rhophi0, and the elastic k-series of Section III (eq:rhophi0-eq:epep0).
 * Every reference here is a closed form in long double (64-bit significand),
 * so the tolerances are a few 1e-19 times the size of the terms. */
#define _POSIX_C_SOURCE 200809L
#include "mpref.h"
#include "wb_test.h"

#include <math.h>
#include <stdio.h>

static const int dims[] = {2, 3};

/* long double assertions: cmocka has none, wb_test.h's are double */
#define assert_ld_rel(a, b, tol) assert_ld_rel_((a), (b), (tol), #a, #b, __LINE__)
static void assert_ld_rel_(long double a, long double b, long double tol, const char *sa, const char *sb, int line)
{
    long double e = a == b ? 0.0L : fabsl(a - b) / fmaxl(fabsl(a), fabsl(b));
    if (!(e <= tol)) {
        print_error("line %d: %s = %.21Lg, %s = %.21Lg, relative difference %.3Lg > %.3Lg\n", line, sa, a, sb, b, e, tol);
        fail();
    }
}

static long double pi_l(void) { return acosl(-1.0L); }
/* C = pi^{(d-1)/2}/Gamma(d/2): sqrt(pi) for disks, 2 sqrt(pi) for spheres */
static long double C_l(int d) { return d == 2 ? sqrtl(pi_l()) : 2.0L * sqrtl(pi_l()); }
/* Chapman-Enskog, first Sonine, in the paper's units (chapter 1, Section "Viscosity") */
static long double eta_ce(int d) { return (d + 2.0L) / (8.0L * sqrtl(2.0L) * C_l(d)); }
static long double kappa_ce(int d) { return d * (d + 2.0L) * (d + 2.0L) / (16.0L * sqrtl(2.0L) * (d - 1.0L) * C_l(d)); }

static void test_mpref__elastic_limit__chapman_enskog_and_exact_zeros(void **state)
{
    (void)state;
    /* the textbook d = 3 values, 5/(16 sqrt(pi)) and 75/(64 sqrt(pi)), over sqrt2 */
    assert_ld_rel(eta_ce(3), 5.0L / (16.0L * sqrtl(pi_l()) * sqrtl(2.0L)), 1e-18L);
    assert_ld_rel(kappa_ce(3), 75.0L / (64.0L * sqrtl(pi_l()) * sqrtl(2.0L)), 1e-18L);
    for (int i = 0; i < 2; i++) {
        int d = dims[i];
        mpref_coefficients c, p;
        assert_int_equal(mpref_coefficients_compute(d, 1.0, MPREF_CORRECTED, &c), 0);
        assert_true(c.a2 == 0.0L && c.zeta0 == 0.0L && c.mu == 0.0L && c.a33 == 0.0L && c.k_m == 0.0L && c.J == 0.0L);
        assert_ld_rel(c.eta, eta_ce(d), 4e-19L);
        assert_ld_rel(c.kappa, kappa_ce(d), 4e-19L);
        assert_ld_rel(c.lambda5, -(d + 2.0L) / (4.0L * kappa_ce(d)), 4e-19L); /* eq:lam5 at alpha = 1 */
        assert_ld_rel(c.lambda4, -1.0L / (2.0L * eta_ce(d)), 4e-19L);         /* eq:lam4 at alpha = 1 */
        /* the printed form: lambda5 is a nonzero number over a2 = 0; a33(1) by hand */
        assert_int_equal(mpref_coefficients_compute(d, 1.0, MPREF_PRINTED, &p), 0);
        assert_true(isinf(p.lambda5));
        assert_ld_rel(p.a33, d == 2 ? -1.0L / 32.0L : -1.0L / 96.0L, 4e-19L);
        /* the domain */
        assert_int_equal(mpref_coefficients_compute(d, 0.0, MPREF_CORRECTED, &c), -1);
        assert_int_equal(mpref_coefficients_compute(d, 1.5, MPREF_CORRECTED, &c), -1);
    }
    mpref_coefficients c;
    assert_int_equal(mpref_coefficients_compute(4, 0.5, MPREF_CORRECTED, &c), -1);
}

/* chapter 1's cancelled polynomial: (4J + (d+2) zeta0)/((d+2) a2) = -C (1+alpha)[16 + 11d - 3(8+d) alpha]/(2 sqrt2 d (d+2)),
 * and the reference's lambda5 is that plus 3 zeta0/2 -- including within 1e-12 of both zeros of a2 */
static void test_mpref__lambda5__the_0_over_0_ratio_is_chapter_1s_polynomial(void **state)
{
    (void)state;
    const double alphas[] = {0.05, 0.3, 0.5, 0.70710678118654752 - 1e-12, 0.70710678118654752, 0.70710678118654752 + 1e-12, 0.85, 1.0 - 1e-12, 1.0 - 0x1p-53, 1.0};
    for (int i = 0; i < 2; i++)
        for (size_t j = 0; j < sizeof alphas / sizeof alphas[0]; j++) {
            int d = dims[i];
            long double a = alphas[j];
            mpref_coefficients c;
            assert_int_equal(mpref_coefficients_compute(d, alphas[j], MPREF_CORRECTED, &c), 0);
            long double poly = -C_l(d) * (1.0L + a) * (16.0L + 11.0L * d - 3.0L * (8.0L + d) * a) / (2.0L * sqrtl(2.0L) * d * (d + 2.0L));
            assert_ld_rel(c.lambda5 - 1.5L * c.zeta0, poly, 4e-18L);
        }
}

/* Near alpha = 1 the direct sums lose digits in double, not at 200 bits: the
 * reference's a33, mu and k_m against their leading terms in 1 - alpha
 * (chapter 1: a33 ~ (32d-29)/(16d(d-1)) (1-alpha), mu ~ kappa_CE (1-alpha)/2,
 * and k_m^2 ~ 2 pi (1-alpha) for disks), each with an O(1-alpha) remainder. */
static void test_mpref__near_alpha_1__a33_mu_k_m_vanish_linearly(void **state)
{
    (void)state;
    for (int i = 0; i < 2; i++) {
        int d = dims[i];
        for (int e = 20; e <= 50; e += 10) {
            double alpha = 1.0 - ldexp(1.0, -e);
            long double del = ldexpl(1.0L, -e);
            mpref_coefficients c;
            assert_int_equal(mpref_coefficients_compute(d, alpha, MPREF_CORRECTED, &c), 0);
            assert_ld_rel(c.a33 / del, (32.0L * d - 29.0L) / (16.0L * d * (d - 1.0L)), 100.0L * del);
            assert_ld_rel(c.mu / del, 0.5L * kappa_ce(d), 20.0L * del);
            if (d == 2) assert_ld_rel(c.k_m * c.k_m / del, 2.0L * pi_l(), 20.0L * del);
        }
    }
}

/* alpha = 1, white noise: the equilibrium (1, 0, 1, 1/2, 0, (d+2)/d) at every k (chapter 2) */
static void test_mpref__elastic_white_noise__equilibrium_at_every_k(void **state)
{
    (void)state;
    const double ks[] = {1e-8, 1e-3, 0.5, 3.0, 1e3, 1e6};
    for (int i = 0; i < 2; i++)
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++) {
            int d = dims[i];
            long double S[6];
            const long double eq[6] = {1.0L, 0.0L, 1.0L, 0.5L, 0.0L, (d + 2.0L) / d};
            assert_int_equal(mpref_structure(d, 1.0, ks[j], MPREF_WHITE, MPREF_CORRECTED, S), 0);
            for (int e = 0; e < 6; e++) {
                if (eq[e] == 0.0L) assert_true(fabsl(S[e]) <= 1e-40L);
                else assert_ld_rel(S[e], eq[e], 1e-18L);
            }
        }
}

/* eq:rhophi0, eq:rhoal: <d rho d phi*> = 0 for every k and alpha, to the
 * precision of the elimination (2^-180 of the largest entry) */
static void test_mpref__rho_phi__vanishes(void **state)
{
    (void)state;
    const double alphas[] = {1.0, 0.95, 0.85}, ks[] = {1e-6, 0.95, 2.0, 1e4};
    for (int i = 0; i < 2; i++)
        for (int a = 0; a < 3; a++)
            for (int j = 0; j < 4; j++)
                for (int noise = 0; noise < 2; noise++) {
                    long double S[6], big = 0.0L;
                    assert_int_equal(mpref_structure(dims[i], alphas[a], ks[j], (mpref_noise)noise, MPREF_CORRECTED, S), 0);
                    for (int e = 0; e < 6; e++) big = fmaxl(big, fabsl(S[e]));
                    assert_true(fabsl(S[1]) <= ldexpl(big, -180));
                }
    long double S[6];
    assert_int_equal(mpref_structure(2, 0.9, 0.0, MPREF_COLORED, MPREF_CORRECTED, S), 1); /* M singular at k = 0 */
    assert_int_equal(mpref_structure(2, 0.9, -1.0, MPREF_COLORED, MPREF_CORRECTED, S), -1);
}

/* Section III, eq:rhophi0-eq:epep0: the elastic coloured-noise solution to
 * order k^3, with D = (d-1)(d+2) eta + 2 kappa at the elastic eta, kappa.
 * The remainder must fall like k^4 (odd entries: k^5): from k = 1e-2 to 1e-3
 * by at least 3e3 -- a wrong k^2 or k^3 coefficient would leave 1e2 or 1e3. */
static void elastic_series(int d, long double k, long double s[6])
{
    long double e = eta_ce(d), K = kappa_ce(d), D = (d - 1.0L) * (d + 2.0L) * e + 2.0L * K, k2 = k * k, dp = d + 2.0L;
    long double r = 2.0L * ((d - 1.0L) * dp * dp * dp * e * e * e + 8.0L * K * K * K);
    s[0] = 1.0L - r / (dp * dp * D) * k2;
    s[1] = 0.0L;
    s[2] = 1.0L - r / (d * dp * D) * k2;
    s[3] = 0.5L - ((d - 1.0L) * dp * (3.0L * d * dp * e * e * e + 4.0L * e * e * K) + 8.0L * K * K * K) / (d * dp * D) * k2;
    s[4] = 8.0L * (d - 1.0L) * e * K * (4.0L * K * K - dp * dp * e * e) / (d * d * dp * D) * k2 * k;
    s[5] = dp / d - 2.0L * ((d - 1.0L) * dp * (dp * dp * dp * e * e * e + 8.0L * e * K * K) + 8.0L * (d + 4.0L) * K * K * K) / (d * d * dp * D) * k2;
}

static void test_mpref__elastic_colored__section_iii_k_series(void **state)
{
    (void)state;
    for (int i = 0; i < 2; i++) {
        int d = dims[i];
        long double rem[2][6];
        for (int j = 0; j < 2; j++) {
            double k = j ? 1e-3 : 1e-2;
            long double S[6], s[6];
            assert_int_equal(mpref_structure(d, 1.0, k, MPREF_COLORED, MPREF_CORRECTED, S), 0);
            elastic_series(d, k, s);
            for (int e = 0; e < 6; e++) rem[j][e] = fabsl(S[e] - s[e]);
        }
        for (int e = 0; e < 6; e++) {
            if (e == 1) continue; /* rho_phi: 0, the test above */
            if (!(rem[1][e] <= rem[0][e] / 3e3L))
                print_error("d = %d, entry %d: remainder %.3Lg at k = 1e-2, %.3Lg at 1e-3\n", d, e, rem[0][e], rem[1][e]);
            assert_true(rem[1][e] <= rem[0][e] / 3e3L);
            assert_true(rem[0][e] > 0.0L);
        }
    }
}

/* the noise: c_eps1 = 0 at alpha = 1 and the elastic white-noise balance of chapter 1,
 * 2 c_eps2/|lambda5| = 8 kappa k^2/d^2 and 2 c_w/|lambda4| = 2 (d-1) eta k^2/d */
static void test_mpref__noise__elastic_balance(void **state)
{
    (void)state;
    for (int i = 0; i < 2; i++) {
        int d = dims[i];
        long double n[3];
        double k = 0.7;
        assert_int_equal(mpref_noise_amplitudes(d, 1.0, MPREF_CORRECTED, k, n), 0);
        long double k2 = (long double)k * k;
        assert_true(n[1] == 0.0L);
        assert_ld_rel(2.0L * n[2] / ((d + 2.0L) / (4.0L * kappa_ce(d))), 8.0L * kappa_ce(d) * k2 / (d * d), 4e-19L);
        assert_ld_rel(2.0L * n[0] * 2.0L * eta_ce(d), 2.0L * (d - 1.0L) * eta_ce(d) * k2 / d, 4e-19L);
        long double p[3];
        assert_int_equal(mpref_noise_amplitudes(d, 1.0, MPREF_PRINTED, k, p), 0);
        assert_ld_rel(p[2], n[2] * k2, 4e-19L); /* eq:correp as printed: k^2 once more */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mpref__elastic_limit__chapman_enskog_and_exact_zeros),
        cmocka_unit_test(test_mpref__lambda5__the_0_over_0_ratio_is_chapter_1s_polynomial),
        cmocka_unit_test(test_mpref__near_alpha_1__a33_mu_k_m_vanish_linearly),
        cmocka_unit_test(test_mpref__elastic_white_noise__equilibrium_at_every_k),
        cmocka_unit_test(test_mpref__rho_phi__vanishes),
        cmocka_unit_test(test_mpref__elastic_colored__section_iii_k_series),
        cmocka_unit_test(test_mpref__noise__elastic_balance),
    };
    return cmocka_run_group_tests_name("the MPFR reference of the precision maps", tests, NULL, NULL);
}
