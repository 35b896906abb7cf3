/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/charpoly.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/qpoly.h"
#include "modal_internal.h"
#include "charpoly_bound.h"
#include "thread_rule.h"

/* Model quantities at one working precision, derived by the modal form's one derivation
 * (modal_params.h). In magnitude mode every input is replaced by its absolute value and every
 * subtraction by an addition, so the same expansion yields, for each coefficient, the sum of the
 * absolute values of its terms: the scale its rounding error lives on. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole, *inert;   /* unused by the expansion (modal_params.h sets them) */
    mpfr_prec_t prec;
    mpfr_t *w2, *b;            /* w_j^2 and 2 zeta_j w_j */
    mpfr_t *a11, *a12, *a22;
    mpfr_t *det;               /* unused by the expansion (modal_params.h sets it) */
    double *split_w;           /* likewise */
    mpfr_t mu, inv_kn, inv_kt, eps;
    mpfr_t *aD;                /* a11 + mu a12 */
} expand_in_t;

#define PM_T expand_in_t
#define PM_R mpfr_t
#define PM_R_INIT(x) mpfr_init2(*(x), p->prec)
#define PM_R_CLEAR(x) mpfr_clear(*(x))
#define PM_SET_NUM(x, num) fiv_num_get_mpfr(*(x), (num))
#define PM_SET_PI(x) mpfr_const_pi(*(x), MPFR_RNDN)
#define PM_SET_0(x) mpfr_set_zero(*(x), 1)
#define PM_MUL(z, x, y) mpfr_mul(*(z), *(x), *(y), MPFR_RNDN)
#define PM_MUL_2(z, x) mpfr_mul_2ui(*(z), *(x), 1, MPFR_RNDN)
#define PM_INV(z, x) mpfr_ui_div(*(z), 1, *(x), MPFR_RNDN)
#define PM_SET_DET(x, md) ((void)(md), mpfr_set_zero(*(x), 1)) /* the expansion never reads det */
#define PM_FN params_init
#define PM_CLEAR_FN params_clear
#include "modal_params.h"

/* The expansion in MPFR at a working precision: expand_mp and its helpers. */
#define CE_IN expand_in_t
#define CE_PARAMS_INIT params_init
#define CE_PARAMS_CLEAR params_clear
#define CE_R mpfr_t
#define CE_R_INIT(x, wp) mpfr_init2((x), (wp))
#define CE_R_CLEAR(x) mpfr_clear(x)
#define CE_MUL(z, x, y) mpfr_mul((z), (x), (y), MPFR_RNDN)
#define CE_ADD(z, x, y) mpfr_add((z), (x), (y), MPFR_RNDN)
#define CE_SUB(z, x, y) mpfr_sub((z), (x), (y), MPFR_RNDN)
#define CE_SQR(z, x) mpfr_sqr((z), (x), MPFR_RNDN)
#define CE_MUL_SI(z, x, i) mpfr_mul_si((z), (x), (i), MPFR_RNDN)
#define CE_SET_UI(z, u) mpfr_set_ui((z), (u), MPFR_RNDN)
#define CE_SET_ZERO(z) mpfr_set_zero((z), 1)
#define CE_ABS(z) mpfr_abs((z), (z), MPFR_RNDN)
#define CE_IS_ZERO(x) mpfr_zero_p(x)
#define CE_POLY fiv_mpoly_t
#define CE_PINIT(p, d, wp) fiv_mpoly_init((p), (d), (wp))
#define CE_PCLEAR(p) fiv_mpoly_clear(p)
#define CE_PSET_DEGREE(p, d) fiv_mpoly_set_degree((p), (d))
#define CE_PSET(d, s) fiv_mpoly_set((d), (s))
#define CE_PADDMUL(r, a, x, sh) fiv_mpoly_addmul_shift((r), (a), (x), (sh))
#define CE_NAME(f) f##_mp
#include "charpoly_expand.h"

int fiv_charpoly_lead(mpfr_t out, const fiv_model_t *m, fiv_func_t f)
{
    /* the model's parameters as the expansion reads them (modal_params.h), 64 bits beyond out's */
    expand_in_t in;
    in.prec = mpfr_get_prec(out) + 64;
    if (params_init(&in, m, FIV_FUNC_D, NULL, NULL)) return FIV_ENOMEM;
    mpfr_t sD, s11, t;
    mpfr_inits2(in.prec, sD, s11, t, (mpfr_ptr)0);
    mpfr_set_zero(sD, 1);
    mpfr_set_zero(s11, 1);
    for (long j = 0; j < in.n; j++) {
        mpfr_add(s11, s11, in.a11[j], MPFR_RNDN);
        mpfr_mul(t, in.mu, in.a12[j], MPFR_RNDN);
        mpfr_add(t, t, in.a11[j], MPFR_RNDN);
        mpfr_add(sD, sD, t, MPFR_RNDN);
    }
    int kn_fin = !mpfr_zero_p(in.inv_kn), kt_fin = !mpfr_zero_p(in.inv_kt), has_eps = !mpfr_zero_p(in.eps);
    if (f == FIV_FUNC_E2) {
        if (has_eps && kt_fin) mpfr_mul(out, in.eps, in.inv_kt, MPFR_RNDN);
        else mpfr_set_ui(out, 1, MPFR_RNDN);
    } else if (f == FIV_FUNC_D || !has_eps || !kt_fin) {
        /* D, E1 = D, and E1 with rigid tangential contact: p_D P Q leads */
        mpfr_set(out, kn_fin ? in.inv_kn : sD, MPFR_RNDN);
    } else {
        mpfr_mul(t, in.eps, in.inv_kt, MPFR_RNDN);
        mpfr_mul(out, t, kn_fin ? in.inv_kn : s11, MPFR_RNDN);
    }
    mpfr_clears(sD, s11, t, (mpfr_ptr)0);
    params_clear(&in);
    return FIV_OK;
}

/* A number's exact rational value (decimal text, or the hexadecimal of a double). */
static void num_to_q(mpq_t q, const fiv_num_t *x)
{
    if (strstr(x->text, "0x") || strstr(x->text, "0X")) {
        mpfr_t v;
        mpfr_init2(v, 64);
        mpfr_set_str(v, x->text, 0, MPFR_RNDN); /* exact: a double's hex text */
        mpfr_get_q(q, v);
        mpfr_clear(v);
    } else if (fiv_q_set_decimal(q, x->text, NULL) != FIV_OK) {
        mpq_set_d(q, x->d);
    }
}

int fiv_charpoly_double_pole(const fiv_mode_t *md)
{
    mpq_t a11, a22, a12, l, r;
    mpq_inits(a11, a22, a12, l, r, (mpq_ptr)0);
    num_to_q(a11, &md->a11);
    num_to_q(a22, &md->a22);
    num_to_q(a12, &md->a12);
    mpq_mul(l, a11, a22);
    mpq_mul(r, a12, a12);
    int dbl = !mpq_equal(l, r);
    mpq_clears(a11, a22, a12, l, r, (mpq_ptr)0);
    return dbl;
}

long fiv_charpoly_degree(const fiv_model_t *m, fiv_func_t f)
{
    long n = (long)m->table.n, dbl = 0;
    int kn_fin = !m->c.kn.is_inf, kt_fin = !m->c.kt.is_inf, eps = m->c.epsN0.d != 0.0;
    if (n == 0) return kn_fin ? 0 : -1;
    long dD = kn_fin ? 2 * n : 2 * n - 2;
    switch (f) {
    case FIV_FUNC_D: return dD;
    case FIV_FUNC_E2: return eps && kt_fin ? 2 * n + 1 : 2 * n;
    default:
        if (!eps) return dD; /* E1 = D: p_E1 = p_D */
        for (long j = 0; j < n; j++) dbl += !m->reduced_poles || fiv_charpoly_double_pole(&m->table.modes[j]);
        {
            long dDPQ = dD + 2 * dbl, dsH = 1 + 2 * n + 2 * dbl - 2 * (!kn_fin + !kt_fin);
            return dDPQ > dsH ? dDPQ : dsH;
        }
    }
}

/* Highest k with mag_k != 0 (-1 if none). */
static long top_nonzero(const fiv_mpoly_t *mag)
{
    long k = mag->degree;
    while (k >= 0 && mpfr_zero_p(mag->c[k])) k--;
    return k;
}

/* Measured serial cost of one pass of the expansion, per squared mode count (each mode updates six
 * polynomials of degree up to 4N, some 70 MPFR operations a coefficient): both passes took about 19 s
 * at 2500 modes (1 and 2 limbs). The rule needs the order of magnitude only. */
#define FIV_NS_EXPAND_PASS_PER_MODE2 1400.0

/* The magnitude pass (64 bits) and the first value pass (wp) are independent: on two threads, where
 * the rule says they pay, they run side by side; each does the same operations in the same order as
 * alone, so the coefficients are the same bits either way. Non-zero: out of memory. */
static int expand_both(fiv_mpoly_t *mag, fiv_mpoly_t *val, const fiv_model_t *m, fiv_func_t f,
                       mpfr_prec_t wp)
{
    double n = (double)m->table.n;
    int par = fiv_threads_pay_now(FIV_NS_EXPAND_PASS_PER_MODE2 * n * n);
    int bad_mag = 0, bad_val = 0;
#pragma omp parallel sections num_threads(2) if (par)
    {
#pragma omp section
        bad_mag = fiv_mpoly_init(mag, 0, 64) || expand_mp(mag, m, f, 64, 1);
#pragma omp section
        bad_val = fiv_mpoly_init(val, 0, wp) || expand_mp(val, m, f, wp, 0);
    }
    (void)par;
    return bad_mag || bad_val;
}

int fiv_charpoly_mp(fiv_mpoly_t *p, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec,
                    fiv_charpoly_info_t *info, fiv_err_t *err)
{
    if (prec < 2 || prec > (1L << 24))
        return fiv_err_set(err, FIV_EINPUT, "precision %ld bits out of range", (long)prec);
    if (m->table.n == 0) return fiv_err_set(err, FIV_EINPUT, "the model has no modes");
    long n = (long)m->table.n;
    mpfr_prec_t cap = 16 * prec + 1024;
    mpfr_prec_t wp = prec + 32 + (mpfr_prec_t)ceil(log2(gamma_count(n)));
    fiv_mpoly_t mag = {-1, NULL, 0}, val = {-1, NULL, 0};
    if (expand_both(&mag, &val, m, f, wp)) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
    }
    long sdeg = top_nonzero(&mag);
    if (sdeg < 0) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_EINPUT, "%s vanishes identically for this model",
                           fiv_func_name(f));
    }
    double worst = 0;
    long zeroed = 0;
    for (;;) {
        /* deficit: how many more bits the worst coefficient needs */
        /* the bound's power of two apart: 2^-wp is no double past 1074 bits, where an exact
         * cancellation takes the loop (it read as a zero bound, which stopped the loop and kept the
         * rounding residue of a cancelled coefficient as its value) */
        double gc = gamma_count(n), need = 0;
        worst = 0;
        for (long k = 0; k <= sdeg; k++) {
            if (mpfr_zero_p(mag.c[k])) continue;
            double ratio; /* bound on |error| / |c_k|, as a log2 */
            if (mpfr_zero_p(val.c[k])) ratio = INFINITY;
            else {
                long e_mag, e_val;
                double mm = mpfr_get_d_2exp(&e_mag, mag.c[k], MPFR_RNDN);
                double vv = fabs(mpfr_get_d_2exp(&e_val, val.c[k], MPFR_RNDN));
                ratio = log2(gc * mm / vv) + (double)(e_mag - e_val - wp);
            }
            double deficit = ratio + (double)prec + 1;
            if (deficit > need) need = deficit;
            if (ratio > worst || worst == 0) worst = ratio;
        }
        if (need <= 0 || wp >= cap) break;
        mpfr_prec_t next = wp + (mpfr_prec_t)(isinf(need) ? prec : ceil(need)) + 32;
        wp = next > cap ? cap : next;
        fiv_mpoly_clear(&val); /* the value pass again, at wp */
        if (fiv_mpoly_init(&val, 0, wp) || expand_mp(&val, m, f, wp, 0)) {
            fiv_mpoly_clear(&mag);
            fiv_mpoly_clear(&val);
            return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
        }
    }
    /* At the cap, coefficients whose bound still exceeds their value cancel to zero. */
    for (long k = 0; k <= sdeg; k++) {
        if (mpfr_zero_p(mag.c[k]) || mpfr_zero_p(val.c[k])) continue;
        mpfr_t bound;
        mpfr_init2(bound, 64);
        mpfr_mul_ui(bound, mag.c[k], (unsigned long)gamma_count(n), MPFR_RNDU);
        mpfr_mul_2si(bound, bound, -(long)wp, MPFR_RNDU); /* exact */
        if (mpfr_cmpabs(val.c[k], bound) <= 0) {
            mpfr_set_zero(val.c[k], 1);
            zeroed++;
        }
        mpfr_clear(bound);
    }
    long deg = sdeg;
    while (deg > 0 && mpfr_zero_p(val.c[deg])) deg--;
    long trimmed = sdeg - deg;
    for (long k = deg + 1; k <= sdeg; k++)
        if (!mpfr_zero_p(mag.c[k])) zeroed--; /* counted as trimmed, not as interior zeros */
    if (deg == 0 && mpfr_zero_p(val.c[0])) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_EINPUT, "%s cancels to zero for this model", fiv_func_name(f));
    }
    if (fiv_mpoly_init(p, deg, prec)) {
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&val);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", deg + 1);
    }
    for (long k = 0; k <= deg; k++) mpfr_set(p->c[k], val.c[k], MPFR_RNDN);
    if (info) {
        info->structural_degree = sdeg;
        info->trimmed = trimmed;
        info->zeroed = zeroed > 0 ? zeroed : 0;
        info->work_prec = wp;
        info->max_relerr = exp2(worst);
    }
    fiv_mpoly_clear(&mag);
    fiv_mpoly_clear(&val);
    return FIV_OK;
}

int fiv_charpoly_double(fiv_xpoly_t *p, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_mpoly_t ref, val, mag;
    int rc = fiv_charpoly_mp(&ref, m, f, 128, NULL, err); /* the degree, its trimming, the reference */
    if (rc) return rc;
    int bad = fiv_mpoly_init(&val, 0, 53) | fiv_mpoly_init(&mag, 0, 64);
    if (bad || expand_mp(&val, m, f, 53, 0) || expand_mp(&mag, m, f, 64, 1)) {
        fiv_mpoly_clear(&val);
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&ref);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory expanding the characteristic polynomial");
    }
    double g = gamma_bound((long)m->table.n, 53);
    size_t len = (size_t)(ref.degree + 1);
    p->degree = ref.degree;
    p->mant = malloc(sizeof(double) * len);
    p->exp2 = malloc(sizeof(long) * len);
    p->relerr = malloc(sizeof(double) * len);
    p->relerr_bound = malloc(sizeof(double) * len);
    if (!p->mant || !p->exp2 || !p->relerr || !p->relerr_bound) {
        fiv_xpoly_clear(p);
        fiv_mpoly_clear(&val);
        fiv_mpoly_clear(&mag);
        fiv_mpoly_clear(&ref);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", p->degree + 1);
    }
    mpfr_t d;
    mpfr_init2(d, 128);
    for (long k = 0; k <= p->degree; k++) {
        p->mant[k] = 0;
        p->exp2[k] = 0;
        p->relerr[k] = 0;
        p->relerr_bound[k] = 0;
        if (mpfr_zero_p(ref.c[k])) continue; /* cancels exactly: written as 0 */
        p->mant[k] = mpfr_get_d_2exp(&p->exp2[k], val.c[k], MPFR_RNDN);
        mpfr_sub(d, val.c[k], ref.c[k], MPFR_RNDN);
        mpfr_div(d, d, ref.c[k], MPFR_RNDN);
        p->relerr[k] = fabs(mpfr_get_d(d, MPFR_RNDU));
        mpfr_div(d, mag.c[k], ref.c[k], MPFR_RNDU);
        p->relerr_bound[k] = g * fabs(mpfr_get_d(d, MPFR_RNDU));
    }
    mpfr_clear(d);
    fiv_mpoly_clear(&mag);
    fiv_mpoly_clear(&val);
    fiv_mpoly_clear(&ref);
    return FIV_OK;
}

void fiv_xpoly_clear(fiv_xpoly_t *p)
{
    free(p->mant);
    free(p->exp2);
    free(p->relerr);
    free(p->relerr_bound);
    p->mant = NULL;
    p->exp2 = NULL;
    p->relerr = p->relerr_bound = NULL;
}
