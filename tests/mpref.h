/* mpref.h -- the multiple-precision reference of the precision maps.
 *
 * GNU MPFR evaluates, at MPREF_PREC = 200 bits (about 60 digits), what
 * chapters 1 and 2 compute in double: every coefficient of Appendix A in the
 * printed and the corrected form (chapter 1, Section "The quantities"; the
 * corrected form differs only in the bracket of J, the numerator constant of
 * a33, and the single k^2 of c_eps2), k_m (eq:km), the noise amplitudes
 * (eq:cw, eq:cep1, eq:cep2) and the structure factors S = M^{-1} Q (eq:smm1q,
 * eq:matm, eq:matq) with coloured or white noise.  It is a second
 * implementation written from the paper's equations: it calls nothing of the
 * workbench, evaluates every formula of Appendix A directly as printed (the
 * 0/0 ratio of lambda5, the difference 2 kappa - ... of mu, the sum of a33),
 * takes the determinants |lambda I + A| of eq:matq by the rule of Sarrus on
 * the entries of A (eq:matA), and solves the 6 x 6 system of eq:matm by
 * Gaussian elimination with partial pivoting -- so its rounding errors, about
 * 1e-60 times the condition of each step, never reach the 1e-19 of its results.
 * The one limit it takes: the corrected lambda5 at alpha = 1 exactly (the
 * ratio is 0/0 there) is the ratio at alpha = 1 - 2^-100, which is off by
 * O(2^-100) relative (the ratio is a quadratic polynomial of alpha).
 *
 * Results are rounded to the nearest long double (a 64-bit significand on
 * x86-64), so relative errors of a double down to 1e-19 can be measured;
 * mpref_relerr does it.  The mp_ functions give the values themselves, for a
 * map that derives more from them (chapters 3 to 5).
 *
 * Tests only: the programs stay in double.  Linked, with -lmpfr -lgmp, into
 * the cmocka drivers the Makefile lists in MPREF_TESTS and into the map
 * writers tests/mpmap_*.c (see "multiple precision" in the Makefile).
 * Support code for the tests; the physics it restates is in chapters 1-2. */
#ifndef MPREF_H
#define MPREF_H

#include <mpfr.h>

#define MPREF_PREC 200

/* The same numbering as hcs_form and fh_noise of chapters 1 and 2. */
typedef enum { MPREF_CORRECTED = 0, MPREF_PRINTED = 1 } mpref_form;
typedef enum { MPREF_COLORED = 0, MPREF_WHITE = 1 } mpref_noise;

/* Every coefficient of Appendix A, and k_m, rounded to long double. */
typedef struct {
    long double a2, zeta0, I, eta, J, lambda5, kappa, mu, lambda4, a33, k_m;
} mpref_coefficients;

/* The same at MPREF_PREC bits (mpref_mp_init before use, mpref_mp_clear after). */
typedef struct {
    int d;
    mpref_form form;
    mpfr_t alpha, a2, zeta0, I, eta, J, lambda5, kappa, mu, lambda4, a33, k_m;
} mpref_mp_coefficients;

void mpref_mp_init(mpref_mp_coefficients *c);
void mpref_mp_clear(mpref_mp_coefficients *c);

/* Fill c at (d, alpha, form); alpha is an MPREF_PREC-bit number in (0, 1].
 * Returns 0, or -1 when d is not 2 or 3 or alpha is outside (0, 1].  The
 * printed lambda5 is infinite at alpha = 1 (a nonzero numerator over a2 = 0),
 * and kappa, mu follow from it as printed (both 0). */
int mpref_mp_coefficients_compute(int d, mpfr_srcptr alpha, mpref_form form, mpref_mp_coefficients *c);

/* The noise amplitudes c_w, c_eps1, c_eps2 (eq:cw, eq:cep1, eq:cep2, N = V = 1)
 * at wave number k; the printed form multiplies c_eps2 by k^2 once more, as
 * eq:correp prints it (chapter 1). */
void mpref_mp_noise(const mpref_mp_coefficients *c, mpfr_srcptr k, mpfr_t c_w, mpfr_t c_eps1, mpfr_t c_eps2);

/* S = M^{-1} Q (eq:smm1q) at wave number k for the coefficients c, in the
 * order of eq:sfv (rho_rho, rho_phi, rho_eps, phi_phi, phi_eps, eps_eps), six
 * initialised mpfr_t.  Returns 0, or 1 when M is singular (k = 0) or a
 * coefficient is not finite.  Nothing checks the stability of A: a k <= k_m
 * gives the (unphysical) solution of the linear system. */
int mpref_mp_structure(const mpref_mp_coefficients *c, mpfr_srcptr k, mpref_noise noise, mpfr_t S[6]);

/* The same, from doubles, rounded to long double. */
int mpref_coefficients_compute(int d, double alpha, mpref_form form, mpref_coefficients *c);
long double mpref_k_m(int d, double alpha, mpref_form form);
/* c_w, c_eps1, c_eps2 at k (N = V = 1); 0, or -1 outside the domain above. */
int mpref_noise_amplitudes(int d, double alpha, mpref_form form, double k, long double out[3]);
/* The six entries of S; 0, -1 outside the domain of the coefficients or for
 * k < 0, 1 as mpref_mp_structure. */
int mpref_structure(int d, double alpha, double k, mpref_noise noise, mpref_form form, long double S[6]);

/* |x - ref| / |ref|: 0 when x == ref (both 0 included), +inf when ref is 0
 * and x is not, or when x is not finite and ref is. */
long double mpref_relerr(double x, long double ref);

#endif
