/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form in plain double (modal.h): the parameters and the sums of the templates
 * modal_params.h and modal_sums.h over IEEE double arithmetic, and the structured condition number. */
#include "fiv/modal.h"

#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "modal_internal.h"
#include "modal_terms.h"

/* ---- double complex, by hand: C99's complex division calls a slow library routine ---- */

static inline fiv_dc_t dc(double re, double im)
{
    fiv_dc_t z = {re, im};
    return z;
}

static inline fiv_dc_t dc_mul(fiv_dc_t x, fiv_dc_t y) { return dc(x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re); }

static inline int dc_inv(fiv_dc_t *z, fiv_dc_t x)
{
    double q = x.re * x.re + x.im * x.im;
    if (!(q > 0) || !isfinite(q)) return 0;
    *z = dc(x.re / q, -x.im / q);
    return 1;
}

/* ---- parameters ---- */

/* a mode's a11 a22 - a12^2 from its decimals, rounded to double */
static double det_d(const fiv_mode_t *md)
{
    fiv_cball_t b;
    fiv_cball_init(&b, 640);
    fiv_modal_det_ball(&b, md);
    double d = mpfr_get_d(mpc_realref(b.c), MPFR_RNDN);
    fiv_cball_clear(&b);
    return d;
}

#define PM_T fiv_modal_pd_t
#define PM_R double
#define PM_R_INIT(x) (*(x) = 0)
#define PM_R_CLEAR(x) ((void)(x))
#define PM_SET_NUM(x, num) (*(x) = (num)->d)
#define PM_SET_PI(x) (*(x) = FIV_PI)
#define PM_SET_0(x) (*(x) = 0)
#define PM_MUL(z, x, y) (*(z) = *(x) * *(y))
#define PM_MUL_2(z, x) (*(z) = 2 * *(x))
#define PM_INV(z, x) (*(z) = 1 / *(x))
#define PM_SET_DET(x, md) (*(x) = det_d(md))
#define PM_FN params_init
#define PM_CLEAR_FN params_clear
#include "modal_params.h"

int fiv_modal_pd_init(fiv_modal_pd_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert)
{
    p->own = NULL;
    return params_init(p, m, f, pole, inert);
}

void fiv_modal_pd_clear(fiv_modal_pd_t *p) { params_clear(p); }

/* ---- sums ---- */

#define MS_FN sums_d
#define MS_PARAMS fiv_modal_pd_t
#define MS_T fiv_dc_t
#define MS_PT int
#define MS_SET_0(z) (*(z) = dc(0, 0))
#define MS_SET_1(z) (*(z) = dc(1, 0))
#define MS_SET(z, x) (*(z) = *(x))
#define MS_ADD(z, x, y) (*(z) = dc((x)->re + (y)->re, (x)->im + (y)->im))
#define MS_SUB(z, x, y) (*(z) = dc((x)->re - (y)->re, (x)->im - (y)->im))
#define MS_MUL(z, x, y) (*(z) = dc_mul(*(x), *(y)))
#define MS_ADD_R(z, x, r) (*(z) = dc((x)->re + *(r), (x)->im))
#define MS_MUL_R(z, x, r) (*(z) = dc((x)->re * *(r), (x)->im * *(r)))
#define MS_MUL_2(z, x) (*(z) = dc(2 * (x)->re, 2 * (x)->im))
#define MS_NEG(z, x) (*(z) = dc(-(x)->re, -(x)->im))
#define MS_INV(z, x) dc_inv((z), *(x))
#define MS_P_INIT(P) ((void)(P))
#define MS_P_MUL(P, den) ((void)(P))
#define MS_ABS2(x) ((x)->re * (x)->re + (x)->im * (x)->im)
/* |1/den| times den's own conditioning at s: its rounding error relative to |den| (moduli as
 * |re| + |im|, within sqrt 2: a scale, not a bound) */
#define MS_MAG(m11, m12, m22, j, s, r)                                                                   \
    do {                                                                                                \
        double as_ = fabs((s)->re) + fabs((s)->im), ar_ = fabs((r)->re) + fabs((r)->im);                 \
        double mr_ = ar_ * (1 + (as_ * as_ + p->b[j] * as_ + p->w2[j]) * ar_);                           \
        m11 += fabs(p->a11[j]) * mr_;                                                                   \
        m12 += fabs(p->a12[j]) * mr_;                                                                   \
        m22 += fabs(p->a22[j]) * mr_;                                                                   \
    } while (0)
/* with mode k split off (k >= 0), its products enter G's scale through det_k, not a11 a22 */
#define MS_MAG_TOTAL(mag, m11, m12, m22, s, k, rk)                                                       \
    do {                                                                                                \
        double as_ = fabs((s)->re) + fabs((s)->im), mk_ = 0, a11k_ = 0, a12k_ = 0, a22k_ = 0, dk_ = 0;   \
        if ((k) >= 0) {                                                                                 \
            double ar_ = fabs((rk)->re) + fabs((rk)->im);                                                \
            mk_ = ar_ * (1 + (as_ * as_ + p->b[k] * as_ + p->w2[k]) * ar_);                              \
            a11k_ = fabs(p->a11[k]), a12k_ = fabs(p->a12[k]), a22k_ = fabs(p->a22[k]);                   \
            dk_ = fabs(p->det[k]);                                                                      \
        }                                                                                               \
        double mA_ = m11 + p->inv_kn, mB_ = m22 + p->inv_kt;                                            \
        double mD_ = mA_ + fabs(p->mu) * m12 + (a11k_ + fabs(p->mu) * a12k_) * mk_;                     \
        double mG_ = mA_ * mB_ + m12 * m12 + mk_ * (a11k_ * mB_ + a22k_ * mA_ + 2 * a12k_ * m12 + mk_ * dk_); \
        if (mag)                                                                                        \
            *(mag) = p->f == FIV_FUNC_D    ? mD_                                                        \
                     : p->f == FIV_FUNC_E2 ? 1 + as_ * p->eps * (mB_ + a22k_ * mk_)                     \
                                           : mD_ + as_ * p->eps * mG_;                                  \
    } while (0)
#include "modal_sums.h"

/* The same sums with each mode's 1/den, den'/den and (1/den)' made a block of modes at once in vectors
 * (modal_terms.h: the same operations lane by lane, so the same bits; the sums still in mode order). */
static inline int block_terms(const fiv_modal_pd_t *p, const fiv_dc_t *s, fiv_modal_terms_t *blk, long j,
                              fiv_dc_t *r, fiv_dc_t *u, fiv_dc_t *r2)
{
    if (j >= blk->hi) fiv_modal_terms_d(blk, p->b, p->w2, j, j + FIV_MODAL_BLOCK < p->n ? j + FIV_MODAL_BLOCK : p->n,
                                        s->re, s->im);
    long i = j - blk->lo;
    double q = blk->q[i];
    if (!(q > 0) || !isfinite(q)) return 0; /* as dc_inv */
    *r = dc(blk->rr[i], blk->ri[i]);
    *u = dc(blk->ur[i], blk->ui[i]);
    *r2 = dc(blk->r2r[i], blk->r2i[i]);
    return 1;
}
#undef MS_FN
#define MS_FN sums_d_vec
#define MS_BLOCK_DECL fiv_modal_terms_t blk_; blk_.lo = blk_.hi = 0 /* the block is filled on first use */
#define MS_BLOCK(j, r, u, r2) block_terms(p, s, &blk_, (j), (r), (u), (r2))
#include "modal_sums.h"
#undef MS_BLOCK
#undef MS_BLOCK_DECL

int fiv_modal_sums_d(const fiv_modal_pd_t *p, fiv_dc_t s, fiv_modal_out_d_t *out)
{
    fiv_dc_t tmp[MS_TEMPS];
    int P;
    return sums_d_vec(p, &s, &out->F, &out->dF, &out->L, &P, tmp, &out->Fmag);
}

int fiv_modal_sums_d_scalar(const fiv_modal_pd_t *p, fiv_dc_t s, fiv_modal_out_d_t *out)
{
    fiv_dc_t tmp[MS_TEMPS];
    int P;
    return sums_d(p, &s, &out->F, &out->dF, &out->L, &P, tmp, &out->Fmag);
}

/* ---- the public double evaluator ---- */

int fiv_modal_d_init(fiv_modal_d_t *e, const fiv_model_t *m, fiv_func_t f)
{
    long n = (long)m->table.n;
    int *mult = fiv_modal_multiplicities(m, f);
    int *own = malloc(sizeof(int) * (size_t)(2 * n + 1));
    if (!mult || !own) {
        free(mult);
        free(own);
        return FIV_ENOMEM;
    }
    for (long j = 0; j < n; j++) {
        own[j] = mult[j];
        own[n + j] = fiv_modal_mode_inert(&m->table.modes[j], f);
    }
    free(mult);
    int rc = params_init(e, m, f, own, own + n);
    if (rc) {
        free(own);
        return rc;
    }
    e->own = own;
    return FIV_OK;
}

void fiv_modal_d_clear(fiv_modal_d_t *e)
{
    params_clear(e);
    free(e->own);
    e->own = NULL;
}

static double complex to_c(fiv_dc_t z) { return CMPLX(z.re, z.im); }

void fiv_modal_d_eval(const fiv_modal_d_t *e, double complex s, double complex *F, double complex *dF,
                      double complex *P_mant, long *P_exp, double complex *dlogP)
{
    fiv_modal_out_d_t o;
    if (!fiv_modal_sums_d(e, dc(creal(s), cimag(s)), &o)) o.F = o.dF = o.L = dc(NAN, NAN);
    if (F) *F = to_c(o.F);
    if (dF) *dF = to_c(o.dF);
    if (dlogP) *dlogP = to_c(o.L);
    if (P_mant || P_exp) { /* P = prod den_j^m_j, its mantissa kept near 1 so that it never overflows */
        double complex Pm = 1;
        long Pe = 0;
        for (long j = 0; j < e->n; j++) {
            double complex den = (s + e->b[j]) * s + e->w2[j];
            for (int q = 0; q < e->pole[j]; q++) Pm *= den;
            double big = fmax(fabs(creal(Pm)), fabs(cimag(Pm)));
            if (big != 0 && isfinite(big)) {
                int ex;
                frexp(big, &ex);
                Pm = ldexp(creal(Pm), -ex) + I * ldexp(cimag(Pm), -ex);
                Pe += ex;
            }
        }
        if (P_mant) *P_mant = Pm;
        if (P_exp) *P_exp = Pe;
    }
}
/* Structured condition number of a root z of p = F Pf against relative perturbations of every model
 * parameter theta (a11, a12, a22, w and zeta of each mode, mu, 1/kn, 1/kt, epsN0):
 *   kappa_modal = sum_theta |theta dp/dtheta| / (|z| |p'(z)|),
 * with everything divided by Pf (a common factor): dp/dtheta / Pf = dF/dtheta + F (dPf/dtheta) / Pf. */
double fiv_modal_cond_d(const fiv_modal_d_t *e, double complex s)
{
    double complex S11 = 0, S12 = 0, S22 = 0, F, dF, L;
    fiv_modal_d_eval(e, s, &F, &dF, NULL, NULL, &L);
    for (long j = 0; j < e->n; j++) {
        double complex r = 1 / ((s + e->b[j]) * s + e->w2[j]);
        S11 += e->a11[j] * r, S12 += e->a12[j] * r, S22 += e->a22[j] * r;
    }
    int E1 = e->f == FIV_FUNC_E1, E2 = e->f == FIV_FUNC_E2;
    double complex se = s * e->eps, A = S11 + e->inv_kn, B = S22 + e->inv_kt;
    double sum = 0;
    for (long j = 0; j < e->n; j++) {
        double w = sqrt(e->w2[j]), zeta = w > 0 ? e->b[j] / (2 * w) : 0;
        double complex den = (s + e->b[j]) * s + e->w2[j], r = 1 / den;
        /* dF / d a_pq^(j) */
        double complex d11 = E2 ? 0 : r + (E1 ? se * B * r : 0);
        double complex d12 = E2 ? 0 : e->mu * r - (E1 ? 2 * se * S12 * r : 0);
        double complex d22 = E2 ? se * r : E1 ? se * A * r : 0;
        sum += cabs(e->a11[j] * d11) + cabs(e->a12[j] * d12) + cabs(e->a22[j] * d22);
        /* d/d den_j of F (through the sums) and of Pf (order mult_j), then den's dependence on w, zeta */
        double complex dFden = -(d11 * e->a11[j] + d12 * e->a12[j] + d22 * e->a22[j]) * r;
        double complex dpden = dFden + F * e->pole[j] * r;
        sum += cabs(w * dpden * (2 * zeta * s + 2 * w)) + cabs(zeta * dpden * 2 * w * s);
    }
    if (!E2) sum += cabs(e->mu * S12) + cabs(e->inv_kn * (1 + (E1 ? se * B : 0)));
    if (E1) sum += cabs(e->inv_kt * se * A) + cabs(e->eps * s * (A * B - S12 * S12));
    if (E2) sum += cabs(e->inv_kt * se) + cabs(se * B);
    double complex dp = dF + F * L;
    return sum / (cabs(s) * cabs(dp));
}
