/* mpref.c -- the multiple-precision reference of the precision maps (see mpref.h).
 * Every formula is written again from the paper (Appendix A, eq:km, eq:cw,
 * eq:cep1, eq:cep2, eq:matA, eq:matm, eq:matq, eq:smm1q), as printed, in
 * MPFR; nothing of chapters 1-2 is called.  Support code for the tests. */
#include "mpref.h"

#include <math.h>
#include <stddef.h>

#define RND MPFR_RNDN

/* A few local temporaries at MPREF_PREC bits. */
#define TMP(...)                                                    \
    mpfr_t __VA_ARGS__;                                             \
    mpfr_ptr tmp_list_[] = {__VA_ARGS__};                           \
    const size_t tmp_n_ = sizeof tmp_list_ / sizeof tmp_list_[0];   \
    for (size_t tmp_i_ = 0; tmp_i_ < tmp_n_; tmp_i_++) mpfr_init2(tmp_list_[tmp_i_], MPREF_PREC)
#define TMP_CLEAR() \
    for (size_t tmp_i_ = 0; tmp_i_ < tmp_n_; tmp_i_++) mpfr_clear(tmp_list_[tmp_i_])

void mpref_mp_init(mpref_mp_coefficients *c)
{
    mpfr_ptr v[] = {c->alpha, c->a2, c->zeta0, c->I, c->eta, c->J, c->lambda5, c->kappa, c->mu, c->lambda4, c->a33, c->k_m};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) mpfr_init2(v[i], MPREF_PREC);
}

void mpref_mp_clear(mpref_mp_coefficients *c)
{
    mpfr_ptr v[] = {c->alpha, c->a2, c->zeta0, c->I, c->eta, c->J, c->lambda5, c->kappa, c->mu, c->lambda4, c->a33, c->k_m};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) mpfr_clear(v[i]);
}

/* pi^{(d-1)/2} / Gamma(d/2), by mpfr_pow and mpfr_gamma */
static void collision_factor(int d, mpfr_t C)
{
    TMP(pi, e, g);
    mpfr_const_pi(pi, RND);
    mpfr_set_si(e, d - 1, RND);
    mpfr_div_ui(e, e, 2, RND);
    mpfr_pow(C, pi, e, RND);
    mpfr_set_si(g, d, RND);
    mpfr_div_ui(g, g, 2, RND);
    mpfr_gamma(g, g, RND);
    mpfr_div(C, C, g, RND);
    TMP_CLEAR();
}

/* a2 = 16 (1-alpha)(1-2alpha^2) / [9 + 24d + (8d-41) alpha + 30 alpha^2 (1-alpha)] */
static void kurtosis(int d, mpfr_srcptr al, mpfr_t a2)
{
    TMP(om, s, num, den);
    mpfr_ui_sub(om, 1, al, RND);           /* 1 - alpha */
    mpfr_sqr(s, al, RND);
    mpfr_mul_ui(s, s, 2, RND);
    mpfr_ui_sub(s, 1, s, RND);             /* 1 - 2 alpha^2 */
    mpfr_mul(num, om, s, RND);
    mpfr_mul_ui(num, num, 16, RND);
    mpfr_sqr(den, al, RND);
    mpfr_mul(den, den, om, RND);
    mpfr_mul_ui(den, den, 30, RND);        /* 30 alpha^2 (1 - alpha) */
    mpfr_mul_si(s, al, 8 * d - 41, RND);
    mpfr_add(den, den, s, RND);
    mpfr_add_si(den, den, 9 + 24 * d, RND);
    mpfr_div(a2, num, den, RND);
    TMP_CLEAR();
}

/* zeta0 = sqrt2 C (1 - alpha^2) / d (1 + 3 a2 / 16) */
static void cooling_rate(int d, mpfr_srcptr al, mpfr_srcptr a2, mpfr_srcptr C, mpfr_t z)
{
    TMP(s, t);
    mpfr_sqr(s, al, RND);
    mpfr_ui_sub(s, 1, s, RND);
    mpfr_sqrt_ui(t, 2, RND);
    mpfr_mul(s, s, t, RND);
    mpfr_mul(s, s, C, RND);
    mpfr_div_si(s, s, d, RND);
    mpfr_mul_ui(t, a2, 3, RND);
    mpfr_div_ui(t, t, 16, RND);
    mpfr_add_ui(t, t, 1, RND);
    mpfr_mul(z, s, t, RND);
    TMP_CLEAR();
}

/* J = -C (1+alpha) / (32 sqrt2 d) {16(d+2)(1-alpha) + bracket},
 * printed bracket [70 + 47d - 3(34+5d) alpha a2], corrected [70 + 47d - 3(34+5d) alpha] a2 */
static void heat_integral(int d, mpfr_srcptr al, mpfr_srcptr a2, mpfr_srcptr C, mpref_form form, mpfr_t J)
{
    TMP(b, t, pre);
    mpfr_mul_si(b, al, -3 * (34 + 5 * d), RND);
    if (form == MPREF_PRINTED) {
        mpfr_mul(b, b, a2, RND);
        mpfr_add_si(b, b, 70 + 47 * d, RND);
    } else {
        mpfr_add_si(b, b, 70 + 47 * d, RND);
        mpfr_mul(b, b, a2, RND);
    }
    mpfr_ui_sub(t, 1, al, RND);
    mpfr_mul_si(t, t, 16 * (d + 2), RND);
    mpfr_add(b, b, t, RND);
    mpfr_add_ui(pre, al, 1, RND);
    mpfr_mul(pre, pre, C, RND);
    mpfr_sqrt_ui(t, 2, RND);
    mpfr_mul_si(t, t, 32 * d, RND);
    mpfr_div(pre, pre, t, RND);
    mpfr_neg(pre, pre, RND);
    mpfr_mul(J, pre, b, RND);
    TMP_CLEAR();
}

/* (4J + (d+2) zeta0) / ((d+2) a2) at alpha, the printed 0/0 ratio of lambda5 */
static void lambda5_ratio(int d, mpfr_srcptr al, mpfr_srcptr C, mpref_form form, mpfr_t r)
{
    TMP(a2, z, J, num, den);
    kurtosis(d, al, a2);
    cooling_rate(d, al, a2, C, z);
    heat_integral(d, al, a2, C, form, J);
    mpfr_mul_ui(num, J, 4, RND);
    mpfr_mul_si(den, z, d + 2, RND);
    mpfr_add(num, num, den, RND);
    mpfr_mul_si(den, a2, d + 2, RND);
    mpfr_div(r, num, den, RND);
    TMP_CLEAR();
}

int mpref_mp_coefficients_compute(int d, mpfr_srcptr alpha, mpref_form form, mpref_mp_coefficients *c)
{
    if ((d != 2 && d != 3) || !(mpfr_cmp_ui(alpha, 0) > 0 && mpfr_cmp_ui(alpha, 1) <= 0)) return -1;
    TMP(C, t, u, L, num, den);
    c->d = d;
    c->form = form;
    mpfr_set(c->alpha, alpha, RND);
    collision_factor(d, C);
    kurtosis(d, alpha, c->a2);
    cooling_rate(d, alpha, c->a2, C, c->zeta0);
    /* I = -(2d+3-3alpha)(1+alpha) C / (2 sqrt2 d (d+2)) (1 + 23 a2/16) */
    mpfr_mul_si(t, alpha, -3, RND);
    mpfr_add_si(t, t, 2 * d + 3, RND);
    mpfr_add_ui(u, alpha, 1, RND);
    mpfr_mul(t, t, u, RND);
    mpfr_mul(t, t, C, RND);
    mpfr_sqrt_ui(u, 2, RND);
    mpfr_mul_si(u, u, 2 * d * (d + 2), RND);
    mpfr_div(t, t, u, RND);
    mpfr_mul_ui(u, c->a2, 23, RND);
    mpfr_div_ui(u, u, 16, RND);
    mpfr_add_ui(u, u, 1, RND);
    mpfr_mul(t, t, u, RND);
    mpfr_neg(c->I, t, RND);
    /* eta = (8|I|/(1+a2) - zeta0)^{-1} */
    mpfr_abs(t, c->I, RND);
    mpfr_mul_ui(t, t, 8, RND);
    mpfr_add_ui(u, c->a2, 1, RND);
    mpfr_div(t, t, u, RND);
    mpfr_sub(t, t, c->zeta0, RND);
    mpfr_ui_div(c->eta, 1, t, RND);
    heat_integral(d, alpha, c->a2, C, form, c->J);
    /* lambda5 = (4J + (d+2) zeta0)/((d+2) a2) + 3 zeta0/2; the corrected ratio
     * is 0/0 only at alpha = 1 exactly (a2 = 0): there, its value at 1 - 2^-100 */
    if (form == MPREF_CORRECTED && mpfr_zero_p(c->a2)) {
        mpfr_set_ui_2exp(t, 1, -100, RND);
        mpfr_ui_sub(t, 1, t, RND);
        lambda5_ratio(d, t, C, form, c->lambda5);
    } else {
        lambda5_ratio(d, alpha, C, form, c->lambda5);
    }
    mpfr_mul_ui(t, c->zeta0, 3, RND);
    mpfr_div_ui(t, t, 2, RND);
    mpfr_add(c->lambda5, c->lambda5, t, RND);
    mpfr_abs(L, c->lambda5, RND);
    /* kappa = (d+2)(1+2a2) / (2(2|lambda5| - zeta0)) */
    mpfr_mul_ui(num, c->a2, 2, RND);
    mpfr_add_ui(num, num, 1, RND);
    mpfr_mul_si(num, num, d + 2, RND);
    mpfr_mul_ui(den, L, 2, RND);
    mpfr_sub(den, den, c->zeta0, RND);
    mpfr_mul_ui(den, den, 2, RND);
    mpfr_div(c->kappa, num, den, RND);
    /* mu = 2 kappa - (d+2)(2+a2)/(4|lambda5|), the difference as printed */
    mpfr_add_ui(num, c->a2, 2, RND);
    mpfr_mul_si(num, num, d + 2, RND);
    mpfr_mul_ui(den, L, 4, RND);
    mpfr_div(t, num, den, RND);
    mpfr_mul_ui(u, c->kappa, 2, RND);
    mpfr_sub(c->mu, u, t, RND);
    /* lambda4 = zeta0 + 4I/(1+a2) */
    mpfr_mul_ui(t, c->I, 4, RND);
    mpfr_add_ui(u, c->a2, 1, RND);
    mpfr_div(t, t, u, RND);
    mpfr_add(c->lambda4, c->zeta0, t, RND);
    /* a33 = (d+1)/(2d) + (d+2)/(4d) a2 + [c0 - (10-15d+2d^2) alpha - 2(2+7d) alpha^2 + 2(10-d) alpha^3]
     *       / [6d(2d+1) - 2d(11-2d) alpha + 12d alpha^2 - 12d alpha^3],
     * c0 = 1 + d - 6d^2 printed, 2 + d - 6d^2 corrected (Horner in alpha) */
    mpfr_mul_si(num, alpha, 2 * (10 - d), RND);
    mpfr_add_si(num, num, -2 * (2 + 7 * d), RND);
    mpfr_mul(num, num, alpha, RND);
    mpfr_add_si(num, num, -(10 - 15 * d + 2 * d * d), RND);
    mpfr_mul(num, num, alpha, RND);
    mpfr_add_si(num, num, (form == MPREF_PRINTED ? 1 : 2) + d - 6 * d * d, RND);
    mpfr_mul_si(den, alpha, -12 * d, RND);
    mpfr_add_si(den, den, 12 * d, RND);
    mpfr_mul(den, den, alpha, RND);
    mpfr_add_si(den, den, -2 * d * (11 - 2 * d), RND);
    mpfr_mul(den, den, alpha, RND);
    mpfr_add_si(den, den, 6 * d * (2 * d + 1), RND);
    mpfr_div(c->a33, num, den, RND);
    mpfr_mul_si(t, c->a2, d + 2, RND);
    mpfr_div_si(t, t, 4 * d, RND);
    mpfr_set_si(u, d + 1, RND);
    mpfr_div_si(u, u, 2 * d, RND);
    mpfr_add(t, t, u, RND);
    mpfr_add(c->a33, c->a33, t, RND);
    /* k_m = sqrt(zeta0 / (2 eta)), eq:km */
    mpfr_mul_ui(t, c->eta, 2, RND);
    mpfr_div(t, c->zeta0, t, RND);
    mpfr_sqrt(c->k_m, t, RND);
    TMP_CLEAR();
    return 0;
}

void mpref_mp_noise(const mpref_mp_coefficients *c, mpfr_srcptr k, mpfr_t c_w, mpfr_t c_eps1, mpfr_t c_eps2)
{
    int d = c->d;
    TMP(k2, t, u);
    mpfr_sqr(k2, k, RND);
    /* c_w = 2(d-1)/d (1+a2)/4 k^2 */
    mpfr_add_ui(t, c->a2, 1, RND);
    mpfr_mul_si(t, t, 2 * (d - 1), RND);
    mpfr_div_si(t, t, 4 * d, RND);
    mpfr_mul(c_w, t, k2, RND);
    /* c_eps1 = 4 zeta0 a33 */
    mpfr_mul(t, c->zeta0, c->a33, RND);
    mpfr_mul_ui(c_eps1, t, 4, RND);
    /* c_eps2 = (d+2)/d^2 [1 + (d+8)/2 a2 + 2d zeta0 a33 (1+2a2)/(|lambda5| - zeta0/2)] k^2 */
    mpfr_abs(u, c->lambda5, RND);
    mpfr_div_ui(t, c->zeta0, 2, RND);
    mpfr_sub(u, u, t, RND);
    mpfr_mul_ui(t, c->a2, 2, RND);
    mpfr_add_ui(t, t, 1, RND);
    mpfr_mul(t, t, c->zeta0, RND);
    mpfr_mul(t, t, c->a33, RND);
    mpfr_mul_si(t, t, 2 * d, RND);
    mpfr_div(t, t, u, RND);
    mpfr_mul_si(u, c->a2, d + 8, RND);
    mpfr_div_ui(u, u, 2, RND);
    mpfr_add(t, t, u, RND);
    mpfr_add_ui(t, t, 1, RND);
    mpfr_mul_si(t, t, d + 2, RND);
    mpfr_div_si(t, t, d * d, RND);
    mpfr_mul(c_eps2, t, k2, RND);
    if (c->form == MPREF_PRINTED) mpfr_mul(c_eps2, c_eps2, k2, RND); /* eq:correp as printed */
    TMP_CLEAR();
}

/* det of the 3 x 3 matrix m (row-major), by the rule of Sarrus */
static void det3(mpfr_t m[9], mpfr_t det)
{
    static const int plus[3][3] = {{0, 4, 8}, {1, 5, 6}, {2, 3, 7}}, minus[3][3] = {{2, 4, 6}, {0, 5, 7}, {1, 3, 8}};
    TMP(p);
    mpfr_set_ui(det, 0, RND);
    for (int i = 0; i < 3; i++) {
        mpfr_mul(p, m[plus[i][0]], m[plus[i][1]], RND);
        mpfr_mul(p, p, m[plus[i][2]], RND);
        mpfr_add(det, det, p, RND);
        mpfr_mul(p, m[minus[i][0]], m[minus[i][1]], RND);
        mpfr_mul(p, p, m[minus[i][2]], RND);
        mpfr_sub(det, det, p, RND);
    }
    TMP_CLEAR();
}

int mpref_mp_structure(const mpref_mp_coefficients *c, mpfr_srcptr k, mpref_noise noise, mpfr_t S[6])
{
    int d = c->d, rc = 0;
    mpfr_srcptr chk[] = {c->eta, c->kappa, c->mu, c->zeta0, c->lambda4, c->lambda5, c->a33};
    for (size_t i = 0; i < sizeof chk / sizeof chk[0]; i++)
        if (!mpfr_number_p(chk[i])) return 1;
    if (!mpfr_number_p(k) || mpfr_zero_p(k)) return 1;
    TMP(k2, nu, beta, gamma, q, cw, c1, c2, t, u, D4, D5, piv);
    mpfr_t A[9], Ls[9], M[36], Q[6];
    for (int i = 0; i < 9; i++) { mpfr_init2(A[i], MPREF_PREC); mpfr_init2(Ls[i], MPREF_PREC); }
    for (int i = 0; i < 36; i++) mpfr_init2(M[i], MPREF_PREC);
    for (int i = 0; i < 6; i++) mpfr_init2(Q[i], MPREF_PREC);
    mpfr_sqr(k2, k, RND);
    /* the rates of eq:matA */
    mpfr_mul(nu, c->eta, k2, RND);
    mpfr_mul_si(nu, nu, 2 * (d - 1), RND);
    mpfr_div_si(nu, nu, d, RND);
    mpfr_div_ui(t, c->zeta0, 2, RND);
    mpfr_sub(nu, nu, t, RND);
    mpfr_sub(beta, c->kappa, c->mu, RND);
    mpfr_mul(beta, beta, k2, RND);
    mpfr_mul_ui(beta, beta, 2, RND);
    mpfr_div_si(beta, beta, d, RND);
    mpfr_sub(beta, beta, t, RND);
    mpfr_mul(gamma, c->kappa, k2, RND);
    mpfr_mul_ui(gamma, gamma, 2, RND);
    mpfr_div_si(gamma, gamma, d, RND);
    mpfr_add(gamma, gamma, t, RND);
    mpfr_mul_si(q, k, d + 2, RND);
    mpfr_div_si(q, q, d, RND); /* (d+2)/d k */
    /* A of eq:matA */
    for (int i = 0; i < 9; i++) mpfr_set_ui(A[i], 0, RND);
    mpfr_set(A[1], k, RND);
    mpfr_neg(A[4], nu, RND);
    mpfr_div_si(A[5], k, -2, RND);
    mpfr_set(A[6], beta, RND);
    mpfr_set(A[7], q, RND);
    mpfr_neg(A[8], gamma, RND);
    /* |lambda4 I + A| and |lambda5 I + A| (eq:matq) */
    for (int w = 0; w < 2; w++) {
        for (int i = 0; i < 9; i++) mpfr_set(Ls[i], A[i], RND);
        for (int i = 0; i < 3; i++) mpfr_add(Ls[4 * i], Ls[4 * i], w ? c->lambda5 : c->lambda4, RND);
        det3(Ls, w ? D5 : D4);
    }
    /* M of eq:matm */
    for (int i = 0; i < 36; i++) mpfr_set_ui(M[i], 0, RND);
#define MM(i, j) M[6 * ((i) - 1) + (j) - 1]
    mpfr_mul_ui(MM(1, 2), k, 2, RND);
    mpfr_neg(MM(2, 2), nu, RND);
    mpfr_div_si(MM(2, 3), k, -2, RND);
    mpfr_set(MM(2, 4), k, RND);
    mpfr_set(MM(3, 1), beta, RND);
    mpfr_set(MM(3, 2), q, RND);
    mpfr_neg(MM(3, 3), gamma, RND);
    mpfr_set(MM(3, 5), k, RND);
    mpfr_mul_si(MM(4, 4), nu, -2, RND);
    mpfr_neg(MM(4, 5), k, RND);
    mpfr_set(MM(5, 2), beta, RND);
    mpfr_set(MM(5, 4), q, RND);
    mpfr_add(MM(5, 5), nu, gamma, RND);
    mpfr_neg(MM(5, 5), MM(5, 5), RND);
    mpfr_div_si(MM(5, 6), k, -2, RND);
    mpfr_mul_ui(MM(6, 3), beta, 2, RND);
    mpfr_mul_ui(MM(6, 5), q, 2, RND);
    mpfr_mul_si(MM(6, 6), gamma, -2, RND);
#undef MM
    /* Q of eq:matq */
    mpref_mp_noise(c, k, cw, c1, c2);
    for (int i = 0; i < 6; i++) mpfr_set_ui(Q[i], 0, RND);
    if (noise == MPREF_WHITE) {
        mpfr_abs(t, c->lambda4, RND);
        mpfr_div(Q[3], cw, t, RND);
        mpfr_mul_si(Q[3], Q[3], -2, RND);                 /* -2 c_w/|lambda4| */
        mpfr_abs(t, c->lambda5, RND);
        mpfr_div(u, c2, t, RND);
        mpfr_mul_ui(u, u, 2, RND);
        mpfr_add(Q[5], c1, u, RND);
        mpfr_neg(Q[5], Q[5], RND);                        /* -c_eps1 - 2 c_eps2/|lambda5| */
    } else {
        mpfr_sub(t, gamma, c->lambda4, RND);              /* gamma - lambda4 */
        mpfr_mul(Q[1], cw, t, RND);
        mpfr_div(Q[1], Q[1], D4, RND);
        mpfr_mul(Q[3], Q[1], c->lambda4, RND);
        mpfr_mul_si(Q[3], Q[3], -2, RND);                 /* -2 c_w lambda4 (gamma - lambda4)/D4 */
        mpfr_mul(Q[1], Q[1], k, RND);                     /* c_w (gamma - lambda4)/D4 k */
        mpfr_mul(Q[2], c2, k2, RND);
        mpfr_div(Q[2], Q[2], D5, RND);
        mpfr_div_si(Q[2], Q[2], -2, RND);                 /* -c_eps2/(2 D5) k^2 */
        mpfr_mul_si(t, c->lambda4, d + 2, RND);
        mpfr_div_si(t, t, d, RND);
        mpfr_sub(t, beta, t, RND);                        /* beta - (d+2)/d lambda4 */
        mpfr_mul(t, t, cw, RND);
        mpfr_div(t, t, D4, RND);
        mpfr_mul(t, t, k, RND);
        mpfr_mul(u, c2, c->lambda5, RND);
        mpfr_div(u, u, D5, RND);
        mpfr_div_ui(u, u, 2, RND);
        mpfr_mul(u, u, k, RND);
        mpfr_add(Q[4], t, u, RND);
        mpfr_sub(t, nu, c->lambda5, RND);                 /* nu - lambda5 */
        mpfr_mul(t, t, c->lambda5, RND);
        mpfr_mul(t, t, c2, RND);
        mpfr_mul_ui(t, t, 2, RND);
        mpfr_div(t, t, D5, RND);
        mpfr_add(Q[5], c1, t, RND);
        mpfr_neg(Q[5], Q[5], RND);                        /* -c_eps1 - 2 c_eps2 lambda5 (nu - lambda5)/D5 */
    }
    /* Gaussian elimination with partial pivoting on [M | Q] */
    for (int col = 0; col < 6 && rc == 0; col++) {
        int p = col;
        for (int r = col + 1; r < 6; r++)
            if (mpfr_cmpabs(M[6 * r + col], M[6 * p + col]) > 0) p = r;
        if (mpfr_zero_p(M[6 * p + col])) { rc = 1; break; }
        if (p != col) {
            for (int j = 0; j < 6; j++) mpfr_swap(M[6 * p + j], M[6 * col + j]);
            mpfr_swap(Q[p], Q[col]);
        }
        for (int r = col + 1; r < 6; r++) {
            if (mpfr_zero_p(M[6 * r + col])) continue;
            mpfr_div(piv, M[6 * r + col], M[6 * col + col], RND);
            for (int j = col; j < 6; j++) {
                mpfr_mul(t, piv, M[6 * col + j], RND);
                mpfr_sub(M[6 * r + j], M[6 * r + j], t, RND);
            }
            mpfr_mul(t, piv, Q[col], RND);
            mpfr_sub(Q[r], Q[r], t, RND);
        }
    }
    for (int i = 5; i >= 0 && rc == 0; i--) {
        mpfr_set(t, Q[i], RND);
        for (int j = i + 1; j < 6; j++) {
            mpfr_mul(u, M[6 * i + j], S[j], RND);
            mpfr_sub(t, t, u, RND);
        }
        mpfr_div(S[i], t, M[6 * i + i], RND);
    }
    for (int i = 0; i < 9; i++) { mpfr_clear(A[i]); mpfr_clear(Ls[i]); }
    for (int i = 0; i < 36; i++) mpfr_clear(M[i]);
    for (int i = 0; i < 6; i++) mpfr_clear(Q[i]);
    TMP_CLEAR();
    return rc;
}

int mpref_coefficients_compute(int d, double alpha, mpref_form form, mpref_coefficients *c)
{
    mpref_mp_coefficients m;
    mpref_mp_init(&m);
    TMP(a);
    mpfr_set_d(a, alpha, RND);
    int rc = mpref_mp_coefficients_compute(d, a, form, &m);
    if (rc == 0) {
        c->a2 = mpfr_get_ld(m.a2, RND);
        c->zeta0 = mpfr_get_ld(m.zeta0, RND);
        c->I = mpfr_get_ld(m.I, RND);
        c->eta = mpfr_get_ld(m.eta, RND);
        c->J = mpfr_get_ld(m.J, RND);
        c->lambda5 = mpfr_get_ld(m.lambda5, RND);
        c->kappa = mpfr_get_ld(m.kappa, RND);
        c->mu = mpfr_get_ld(m.mu, RND);
        c->lambda4 = mpfr_get_ld(m.lambda4, RND);
        c->a33 = mpfr_get_ld(m.a33, RND);
        c->k_m = mpfr_get_ld(m.k_m, RND);
    }
    TMP_CLEAR();
    mpref_mp_clear(&m);
    return rc;
}

long double mpref_k_m(int d, double alpha, mpref_form form)
{
    mpref_coefficients c;
    return mpref_coefficients_compute(d, alpha, form, &c) ? (long double)NAN : c.k_m;
}

int mpref_noise_amplitudes(int d, double alpha, mpref_form form, double k, long double out[3])
{
    mpref_mp_coefficients m;
    mpref_mp_init(&m);
    TMP(a, kk, w, e1, e2);
    mpfr_set_d(a, alpha, RND);
    mpfr_set_d(kk, k, RND);
    int rc = mpref_mp_coefficients_compute(d, a, form, &m);
    if (rc == 0) {
        mpref_mp_noise(&m, kk, w, e1, e2);
        out[0] = mpfr_get_ld(w, RND);
        out[1] = mpfr_get_ld(e1, RND);
        out[2] = mpfr_get_ld(e2, RND);
    }
    TMP_CLEAR();
    mpref_mp_clear(&m);
    return rc;
}

int mpref_structure(int d, double alpha, double k, mpref_noise noise, mpref_form form, long double S[6])
{
    if (!(k >= 0.0)) return -1;
    mpref_mp_coefficients m;
    mpref_mp_init(&m);
    mpfr_t s[6];
    for (int i = 0; i < 6; i++) mpfr_init2(s[i], MPREF_PREC);
    TMP(a, kk);
    mpfr_set_d(a, alpha, RND);
    mpfr_set_d(kk, k, RND);
    int rc = mpref_mp_coefficients_compute(d, a, form, &m);
    if (rc == 0) rc = mpref_mp_structure(&m, kk, noise, s);
    if (rc == 0)
        for (int i = 0; i < 6; i++) S[i] = mpfr_get_ld(s[i], RND);
    TMP_CLEAR();
    for (int i = 0; i < 6; i++) mpfr_clear(s[i]);
    mpref_mp_clear(&m);
    return rc;
}

long double mpref_relerr(double x, long double ref)
{
    long double lx = x;
    if (lx == ref) return 0.0L;
    if (!isfinite(x) || ref == 0.0L) return (long double)INFINITY;
    return fabsl(lx - ref) / fabsl(ref);
}
