/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form in double-double balls (modal_internal.h): the templates modal_params.h and
 * modal_sums.h over ddball.h, for the engine's floating-point certified tier. The model's decimal
 * numbers are read at 256 bits and rounded to double-double; each ball's radius covers both roundings,
 * so a result ball holds the exact model's value. */
#include <stdlib.h>

#include "modal_internal.h"

/* x = v as a ball: hi + lo from v, radius the exact remainder plus extra (v's own error, >= 0). */
static void ddr_set_mpfr(fiv_ddr_t *x, mpfr_t v, double extra)
{
    mpfr_t d;
    mpfr_init2(d, mpfr_get_prec(v));
    x->c.hi = mpfr_get_d(v, MPFR_RNDN);
    mpfr_sub_d(d, v, x->c.hi, MPFR_RNDN); /* exact: v and hi share v's window */
    x->c.lo = mpfr_get_d(d, MPFR_RNDN);
    mpfr_sub_d(d, d, x->c.lo, MPFR_RNDN); /* exact likewise */
    x->r = fiv_ddb_round_up(fabs(mpfr_get_d(d, MPFR_RNDU)) + extra);
    mpfr_clear(d);
}

/* a 256-bit reading's own error: 2^-255 relative at most when inexact */
static double reading_error(mpfr_t v, int inexact) { return inexact ? fabs(mpfr_get_d(v, MPFR_RNDU)) * 0x1p-255 : 0; }

static void ddr_set_num(fiv_ddr_t *x, const fiv_num_t *num)
{
    mpfr_t v;
    mpfr_init2(v, 256);
    int inex = mpfr_set_str(v, num->text, 0, MPFR_RNDN);
    ddr_set_mpfr(x, v, reading_error(v, inex != 0));
    mpfr_clear(v);
}

static void ddr_set_pi(fiv_ddr_t *x)
{
    mpfr_t v;
    mpfr_init2(v, 256);
    mpfr_const_pi(v, MPFR_RNDN);
    ddr_set_mpfr(x, v, reading_error(v, 1));
    mpfr_clear(v);
}

/* det from its 640-bit ball (fiv_modal_det_ball): the centre's rounding plus the ball's radius */
static void ddr_set_det(fiv_ddr_t *x, const fiv_mode_t *md)
{
    fiv_cball_t b;
    fiv_cball_init(&b, 640);
    fiv_modal_det_ball(&b, md);
    ddr_set_mpfr(x, mpc_realref(b.c), fabs(mpfr_get_d(b.r, MPFR_RNDU)));
    fiv_cball_clear(&b);
}

static void ddr_inv(fiv_ddr_t *z, const fiv_ddr_t *x)
{
    if (!fiv_ddr_inv(z, *x)) *z = fiv_ddr_make(fiv_dd_d(0), INFINITY); /* k holds 0: no bound */
}

#define PM_T fiv_modal_pdd_t
#define PM_R fiv_ddr_t
#define PM_R_INIT(x) (*(x) = fiv_ddr_make(fiv_dd_d(0), 0))
#define PM_R_CLEAR(x) ((void)(x))
#define PM_SET_NUM(x, num) ddr_set_num((x), (num))
#define PM_SET_PI(x) ddr_set_pi(x)
#define PM_SET_0(x) (*(x) = fiv_ddr_make(fiv_dd_d(0), 0))
#define PM_MUL(z, x, y) (*(z) = fiv_ddr_mul(*(x), *(y)))
#define PM_MUL_2(z, x) (*(z) = fiv_ddr_make(fiv_dd_ldexp((x)->c, 1), 2 * (x)->r))
#define PM_INV(z, x) ddr_inv((z), (x))
#define PM_SET_DET(x, md) ddr_set_det((x), (md))
#define PM_FN params_init
#define PM_CLEAR_FN params_clear
#include "modal_params.h"

int fiv_modal_pdd_init(fiv_modal_pdd_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert)
{
    return params_init(p, m, f, pole, inert);
}

void fiv_modal_pdd_clear(fiv_modal_pdd_t *p) { params_clear(p); }

/* The pole factor: a ball mantissa and an exponent, renormalised after each product (exactly, by a
 * power of two) so that it never overflows. */
typedef struct {
    fiv_ddb_t m;
    long e;
} pole_factor_t;

/* An upper bound on |x| itself (not |re| + |im|): the high parts' hypot, within 2^-51 rounded, plus the
 * low parts. */
static inline double modulus_up(fiv_ddc_t x)
{
    double q = x.re.hi * x.re.hi + x.im.hi * x.im.hi;
    double h = (q < 0x1p1000 && q > 0x1p-1000 ? sqrt(q) : hypot(x.re.hi, x.im.hi)) * (1 + 0x1p-50);
    return (h + fabs(x.re.lo) + fabs(x.im.lo)) * (1 + 0x1p-50);
}

/* The product of two balls as fiv_ddb_mul, its radius from the moduli's upper bounds. Along Pf's chain
 * of 2N products the difference matters: with |re| + |im| (up to sqrt 2 |x|) the radius relative to
 * the value grew by up to 2 per product, some 1e99 after 1000 modes at a point off the axes, and every
 * root's disc joined every other; with the moduli it grows by about 2^-104 per product. FIV_DDC_MUL_EPS
 * is relative to |x||y| (dd.h), so the bound is rigorous either way. */
static inline fiv_ddb_t pf_ball_mul(fiv_ddb_t x, fiv_ddb_t y)
{
    double ax = modulus_up(x.c), ay = modulus_up(y.c);
    fiv_ddc_t c = fiv_ddc_mul(x.c, y.c);
    return fiv_ddb_make(c, fiv_ddb_round_up(ax * y.r + ay * x.r + x.r * y.r + FIV_DDC_MUL_EPS * ax * ay));
}

static inline void pf_mul(pole_factor_t *P, const fiv_ddb_t *den)
{
    P->m = pf_ball_mul(P->m, *den);
    double big = fmax(fabs(P->m.c.re.hi), fabs(P->m.c.im.hi));
    if (big > 0x1p64 || (big < 0x1p-64 && big > 0)) {
        int k = ilogb(big);
        P->m = fiv_ddb_ldexp(P->m, -k);
        P->e += k;
    }
}

#define MS_FN sums_dd
/* every double-double operation of the sums inlined: GCC's own choice left fiv_ddb_add and others out
 * of line in the loop over modes once the split of G made the function larger (the paper's E1: 0.56 ms
 * against 0.55 so, one process solving it 300 times, 3 runs) */
#if defined(__GNUC__)
#define MS_FN_ATTR __attribute__((flatten))
#endif
#define MS_PARAMS fiv_modal_pdd_t
#define MS_T fiv_ddb_t
#define MS_PT pole_factor_t
#define MS_SET_0(z) (*(z) = fiv_ddb_exact(fiv_ddc_d(0, 0)))
#define MS_SET_1(z) (*(z) = fiv_ddb_exact(fiv_ddc_d(1, 0)))
#define MS_SET(z, x) (*(z) = *(x))
#define MS_ADD(z, x, y) (*(z) = fiv_ddb_add(*(x), *(y)))
#define MS_SUB(z, x, y) (*(z) = fiv_ddb_sub(*(x), *(y)))
#define MS_MUL(z, x, y) (*(z) = fiv_ddb_mul(*(x), *(y)))
#define MS_ADD_R(z, x, r) (*(z) = fiv_ddb_add_r(*(x), *(r)))
#define MS_MUL_R(z, x, r) (*(z) = fiv_ddb_mul_r(*(x), *(r)))
#define MS_MUL_2(z, x) (*(z) = fiv_ddb_mul2(*(x)))
#define MS_NEG(z, x) (*(z) = fiv_ddb_neg(*(x)))
#define MS_INV(z, x) fiv_ddb_inv((z), *(x))
#define MS_P_INIT(P) ((P)->m = fiv_ddb_exact(fiv_ddc_d(1, 0)), (P)->e = 0)
#define MS_P_MUL(P, den) pf_mul((P), (den))
#define MS_ABS2(x) ((x)->c.re.hi * (x)->c.re.hi + (x)->c.im.hi * (x)->c.im.hi)
#include "modal_sums.h"

int fiv_modal_sums_dd(const fiv_modal_pdd_t *p, const fiv_ddb_t *s, fiv_modal_out_dd_t *out)
{
    fiv_ddb_t tmp[MS_TEMPS];
    pole_factor_t P;
    if (!sums_dd(p, s, &out->F, &out->dF, &out->L, &P, tmp, NULL)) return 0;
    out->Pm = P.m;
    out->Pe = P.e;
    return fiv_ddb_is_finite(&out->F) && fiv_ddb_is_finite(&out->dF) && fiv_ddb_is_finite(&out->L) &&
           fiv_ddb_is_finite(&out->Pm);
}
