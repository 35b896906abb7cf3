/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv_charpoly_log2abs: the |c_k| the coefficient condition number needs, from the expansion in
 * fiv_sx_t (charpoly_expand.h's one expansion, in doubles with an unbounded exponent) where its own
 * rounding bound proves them, from the faithful MPFR expansion elsewhere. At 2500 modes the two MPFR
 * passes (64 and 101 bits) took some 19 s of CPU; these two take a fraction of that. */
#include "fiv/charpoly.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"

#include "charpoly_bound.h"
#include "modal_internal.h"
#include "sxpoly.h"
#include "thread_rule.h"

/* Measured serial cost of one fiv_sx_t pass per squared mode count (E1, 1000 modes: 0.27 s). */
#define FIV_NS_SX_PASS_PER_MODE2 270.0

/* The same model quantities in fiv_sx_t (53 bits, an unbounded exponent), each number read from its
 * decimals rounded once, as MPFR at 53 bits reads it. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole, *inert;
    mpfr_prec_t prec;
    fiv_sx_t *w2, *b, *a11, *a12, *a22, *det;
    double *split_w;
    fiv_sx_t mu, inv_kn, inv_kt, eps;
    fiv_sx_t *aD;
} expand_sx_in_t;

static fiv_sx_t sx_of_num(const fiv_num_t *num)
{
    mpfr_t v;
    mpfr_init2(v, 53);
    fiv_num_get_mpfr(v, num);
    fiv_sx_t r = fiv_sx_from_mpfr(v);
    mpfr_clear(v);
    return r;
}

#define PM_T expand_sx_in_t
#define PM_R fiv_sx_t
#define PM_R_INIT(x) (*(x) = fiv_sx_zero())
#define PM_R_CLEAR(x) ((void)(x))
#define PM_SET_NUM(x, num) (*(x) = sx_of_num(num))
#define PM_SET_PI(x) (*(x) = fiv_sx_d(FIV_PI)) /* pi rounded to nearest, as MPFR at 53 bits has it */
#define PM_SET_0(x) (*(x) = fiv_sx_zero())
#define PM_MUL(z, x, y) (*(z) = fiv_sx_mul(*(x), *(y)))
#define PM_MUL_2(z, x) (*(z) = fiv_sx_norm(2 * (x)->m, (x)->e))
#define PM_INV(z, x) (*(z) = fiv_sx_inv(*(x)))
#define PM_SET_DET(x, md) ((void)(md), *(x) = fiv_sx_zero()) /* the expansion never reads det */
#define PM_FN params_init_sx
#define PM_CLEAR_FN params_clear_sx
#include "modal_params.h"

/* The expansion in fiv_sx_t: expand_sx and its helpers. */
#define CE_IN expand_sx_in_t
#define CE_PARAMS_INIT params_init_sx
#define CE_PARAMS_CLEAR params_clear_sx
#define CE_R fiv_sx_t
#define CE_R_INIT(x, wp) ((void)(wp), (x) = fiv_sx_zero())
#define CE_R_CLEAR(x) ((void)(x))
#define CE_MUL(z, x, y) ((z) = fiv_sx_mul((x), (y)))
#define CE_ADD(z, x, y) ((z) = fiv_sx_add((x), (y)))
#define CE_SUB(z, x, y) ((z) = fiv_sx_add((x), fiv_sx_neg(y)))
#define CE_SQR(z, x) ((z) = fiv_sx_mul((x), (x)))
#define CE_MUL_SI(z, x, i) ((z) = fiv_sx_mul((x), fiv_sx_d(i)))
#define CE_SET_UI(z, u) ((z) = fiv_sx_d(u))
#define CE_SET_ZERO(z) ((z) = fiv_sx_zero())
#define CE_ABS(z) ((z) = fiv_sx_abs(z))
#define CE_IS_ZERO(x) ((x).m == 0)
#define CE_POLY fiv_sxpoly_t
#define CE_PINIT(p, d, wp) ((void)(wp), fiv_sxpoly_init((p), (d)))
#define CE_PCLEAR(p) fiv_sxpoly_clear(p)
#define CE_PSET_DEGREE(p, d) fiv_sxpoly_set_degree((p), (d))
#define CE_PSET(d, s) fiv_sxpoly_set((d), (s))
#define CE_PADDMUL(r, a, x, sh) fiv_sxpoly_addmul_shift((r), (a), (x), (sh))
#define CE_NAME(f) f##_sx
#include "charpoly_expand.h"
/* The faithful 53-bit coefficients' log2 |c_k|, into log2c[0..degree] (allocated here). */
static int log2abs_faithful(double **log2c, long *degree, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_mpoly_t c;
    int rc = fiv_charpoly_mp(&c, m, f, 53, NULL, err);
    if (rc) return rc;
    if (!(*log2c = malloc(sizeof(double) * (size_t)(c.degree + 1)))) {
        fiv_mpoly_clear(&c);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", c.degree + 1);
    }
    for (long k = 0; k <= c.degree; k++) {
        long e2;
        double mant = mpfr_zero_p(c.c[k]) ? 0 : mpfr_get_d_2exp(&e2, c.c[k], MPFR_RNDN);
        (*log2c)[k] = mant == 0 ? -INFINITY : log2(fabs(mant)) + (double)e2;
    }
    *degree = c.degree;
    fiv_mpoly_clear(&c);
    return FIV_OK;
}

/* The cheap pass's log2 |c_k|, or 0 when its bound does not give every |c_k| to FIV_CHARPOLY_LOG2ABS_TOL
 * (or the leading one may vanish): then the faithful expansion must decide. -1: out of memory. */
static int log2abs_sx(double **log2c, long *degree, const fiv_model_t *m, fiv_func_t f)
{
    fiv_sxpoly_t val, mag;
    int bad = fiv_sxpoly_init(&val, 0) | fiv_sxpoly_init(&mag, 0), bad_val = 0, bad_mag = 0;
    /* the two passes are independent: side by side where the rule says a team pays (the same bits) */
    double n = (double)m->table.n;
    int par = !bad && fiv_threads_pay_now(FIV_NS_SX_PASS_PER_MODE2 * n * n);
#pragma omp parallel sections num_threads(2) if (par)
    {
#pragma omp section
        bad_val = !bad && expand_sx(&val, m, f, 53, 0);
#pragma omp section
        bad_mag = !bad && expand_sx(&mag, m, f, 53, 1);
    }
    (void)par;
    if (bad || bad_val || bad_mag) {
        fiv_sxpoly_clear(&val);
        fiv_sxpoly_clear(&mag);
        return -1;
    }
    long sdeg = mag.degree;
    while (sdeg >= 0 && mag.c[sdeg].m == 0) sdeg--;
    /* |computed - exact| <= g mag_k, and mag_k itself is computed (a relative 2g at most: doubled) */
    /* and half the tolerance on |val_k| is the whole of it on |c_k| */
    double lg = log2(4 * gamma_bound((long)m->table.n, 53)), tol = log2(FIV_CHARPOLY_LOG2ABS_TOL);
    int ok = sdeg >= 0;
    for (long k = 0; k <= sdeg && ok; k++) {
        if (mag.c[k].m == 0) continue;
        ok = val.c[k].m != 0 && lg + fiv_sx_log2abs(mag.c[k]) <= tol + fiv_sx_log2abs(val.c[k]);
    }
    if (ok && !(*log2c = malloc(sizeof(double) * (size_t)(sdeg + 1)))) ok = -1;
    if (ok == 1) {
        for (long k = 0; k <= sdeg; k++) (*log2c)[k] = fiv_sx_log2abs(val.c[k]);
        *degree = sdeg;
    }
    fiv_sxpoly_clear(&val);
    fiv_sxpoly_clear(&mag);
    return ok;
}

int fiv_charpoly_log2abs(double **log2c, long *degree, int *faithful, const fiv_model_t *m, fiv_func_t f,
                         fiv_err_t *err)
{
    *log2c = NULL;
    if (m->table.n == 0) return fiv_err_set(err, FIV_EINPUT, "the model has no modes");
    int ok = log2abs_sx(log2c, degree, m, f);
    if (ok < 0) return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
    if (faithful) *faithful = !ok;
    return ok ? FIV_OK : log2abs_faithful(log2c, degree, m, f, err);
}

