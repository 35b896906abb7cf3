/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal form in MPC balls (modal_internal.h): the templates modal_params.h and modal_sums.h over
 * ball.h, for the multiprecision stages; the balls' centres serve the plain multiprecision values of
 * modal.h (fiv_modal_mp_eval). */
#include <stdlib.h>

#include "modal_internal.h"

static void ball_inv(fiv_cball_t *z, const fiv_cball_t *x) { fiv_cball_inv(z, x); }

void fiv_modal_det_ball(fiv_cball_t *det, const fiv_mode_t *md)
{
    mpfr_prec_t prec = mpfr_get_prec(mpc_realref(det->c)) + 64;
    if (prec < 640) prec = 640;
    fiv_cball_t a11, a12, a22;
    fiv_cball_init(&a11, prec);
    fiv_cball_init(&a12, prec);
    fiv_cball_init(&a22, prec);
    fiv_cball_set_str(&a11, md->a11.text);
    fiv_cball_set_str(&a12, md->a12.text);
    fiv_cball_set_str(&a22, md->a22.text);
    fiv_cball_mul(&a11, &a11, &a22);
    fiv_cball_mul(&a12, &a12, &a12);
    fiv_cball_sub(&a11, &a11, &a12);
    fiv_cball_set(det, &a11);              /* rounded to det's precision, the rounding in its radius */
    fiv_cball_clear(&a11);
    fiv_cball_clear(&a12);
    fiv_cball_clear(&a22);
}

/* PM_R_INIT reads the precision from the parameter struct being set up (p in modal_params.h). */
#define PM_T fiv_modal_pmp_t
#define PM_R fiv_cball_t
#define PM_R_INIT(x) fiv_cball_init((x), p->prec)
#define PM_R_CLEAR(x) fiv_cball_clear(x)
#define PM_SET_NUM(x, num) fiv_cball_set_str((x), (num)->text)
#define PM_SET_PI(x) fiv_cball_set_pi(x)
#define PM_SET_0(x) fiv_cball_set_ui((x), 0)
#define PM_MUL(z, x, y) fiv_cball_mul((z), (x), (y))
#define PM_MUL_2(z, x) fiv_cball_mul_si((z), (x), 2)
#define PM_INV(z, x) ball_inv((z), (x))
#define PM_SET_DET(x, md) fiv_modal_det_ball((x), (md))
#define PM_FN params_init
#define PM_CLEAR_FN params_clear
#include "modal_params.h"

int fiv_modal_pmp_init(fiv_modal_pmp_t *p, const fiv_model_t *m, fiv_func_t f, const int *pole, const int *inert,
                       mpfr_prec_t prec)
{
    p->prec = prec;
    return params_init(p, m, f, pole, inert);
}

void fiv_modal_pmp_clear(fiv_modal_pmp_t *p) { params_clear(p); }

static int ball_inv_ok(fiv_cball_t *z, const fiv_cball_t *x)
{
    fiv_cball_inv(z, x);
    return fiv_cball_is_finite(z);
}

/* P <- P den as fiv_cball_mul, but the radius from the moduli (mpc_abs rounded up) rather than
 * |re| + |im|: along Pf's 2N products off the axes the latter lets the radius relative to the value grow
 * by up to 2 per product (as in modal_dd.c's pf_ball_mul). |xy - x'y'| <= |x| ry + |y| rx + rx ry; the
 * centre's rounding adds 2^(1-p) (|re| + |im|), once, as ball.c does. */
static void pf_mul_mp(fiv_cball_t *P, const fiv_cball_t *den)
{
    mpfr_t ax, ay, r, t;
    mpfr_inits2(64, ax, ay, r, t, (mpfr_ptr)0);
    mpc_abs(ax, P->c, MPFR_RNDU);
    mpc_abs(ay, den->c, MPFR_RNDU);
    mpfr_mul(r, ax, den->r, MPFR_RNDU);
    mpfr_mul(t, ay, P->r, MPFR_RNDU);
    mpfr_add(r, r, t, MPFR_RNDU);
    mpfr_mul(t, P->r, den->r, MPFR_RNDU);
    mpfr_add(r, r, t, MPFR_RNDU);
    if (mpc_mul(P->c, P->c, den->c, MPC_RNDNN)) {
        mpfr_abs(ax, mpc_realref(P->c), MPFR_RNDU);
        mpfr_abs(t, mpc_imagref(P->c), MPFR_RNDU);
        mpfr_add(ax, ax, t, MPFR_RNDU);
        mpfr_mul_2si(ax, ax, 1 - (long)mpc_get_prec(P->c), MPFR_RNDU);
        mpfr_add(r, r, ax, MPFR_RNDU);
    }
    mpfr_set(P->r, r, MPFR_RNDU);
    mpfr_clears(ax, ay, r, t, (mpfr_ptr)0);
}

static double mp_abs2_approx(const fiv_cball_t *x)
{
    double re = mpfr_get_d(mpc_realref(x->c), MPFR_RNDN), im = mpfr_get_d(mpc_imagref(x->c), MPFR_RNDN);
    return re * re + im * im;
}

#define MS_FN sums_mp
#define MS_PARAMS fiv_modal_pmp_t
#define MS_T fiv_cball_t
#define MS_PT fiv_cball_t
#define MS_SET_0(z) fiv_cball_set_ui((z), 0)
#define MS_SET_1(z) fiv_cball_set_ui((z), 1)
#define MS_SET(z, x) fiv_cball_set((z), (x))
#define MS_ADD(z, x, y) fiv_cball_add((z), (x), (y))
#define MS_SUB(z, x, y) fiv_cball_sub((z), (x), (y))
#define MS_MUL(z, x, y) fiv_cball_mul((z), (x), (y))
#define MS_ADD_R(z, x, r) fiv_cball_add((z), (x), (r))
#define MS_MUL_R(z, x, r) fiv_cball_mul((z), (x), (r))
#define MS_MUL_2(z, x) fiv_cball_mul_si((z), (x), 2)
#define MS_NEG(z, x) fiv_cball_mul_si((z), (x), -1)
#define MS_INV(z, x) ball_inv_ok((z), (x))
#define MS_P_INIT(P) fiv_cball_set_ui((P), 1)
#define MS_P_MUL(P, den) pf_mul_mp((P), (den))
#define MS_ABS2(x) mp_abs2_approx(x)
#include "modal_sums.h"

void fiv_modal_work_mp_init(fiv_modal_work_mp_t *w, mpfr_prec_t prec)
{
    fiv_cball_init(&w->F, prec);
    fiv_cball_init(&w->dF, prec);
    fiv_cball_init(&w->L, prec);
    fiv_cball_init(&w->P, prec);
    for (int k = 0; k < MS_TEMPS; k++) fiv_cball_init(&w->t[k], prec);
}

void fiv_modal_work_mp_clear(fiv_modal_work_mp_t *w)
{
    fiv_cball_clear(&w->F);
    fiv_cball_clear(&w->dF);
    fiv_cball_clear(&w->L);
    fiv_cball_clear(&w->P);
    for (int k = 0; k < MS_TEMPS; k++) fiv_cball_clear(&w->t[k]);
}

int fiv_modal_sums_mp(const fiv_modal_pmp_t *p, const fiv_cball_t *s, fiv_modal_work_mp_t *w)
{
    return sums_mp(p, s, &w->F, &w->dF, &w->L, &w->P, w->t, NULL);
}

/* ---- the plain multiprecision values of modal.h: the balls' centres ---- */

struct fiv_modal_mp_impl {
    fiv_modal_pmp_t p;
    int *own;                   /* pole orders and inert flags */
    fiv_modal_work_mp_t w;
    fiv_cball_t s;
};

int fiv_modal_mp_init(fiv_modal_mp_t *e, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec)
{
    long n = (long)m->table.n;
    struct fiv_modal_mp_impl *im = calloc(1, sizeof *im);
    int *mult = fiv_modal_multiplicities(m, f);
    if (im) im->own = malloc(sizeof(int) * (size_t)(2 * n + 1));
    if (!im || !mult || !im->own) {
        free(mult);
        if (im) free(im->own);
        free(im);
        return FIV_ENOMEM;
    }
    for (long j = 0; j < n; j++) {
        const fiv_mode_t *md = &m->table.modes[j];
        im->own[j] = mult[j];
        im->own[n + j] = md->a11.d == 0 && md->a12.d == 0 && md->a22.d == 0;
    }
    free(mult);
    if (fiv_modal_pmp_init(&im->p, m, f, im->own, im->own + n, prec)) {
        free(im->own);
        free(im);
        return FIV_ENOMEM;
    }
    fiv_modal_work_mp_init(&im->w, prec);
    fiv_cball_init(&im->s, prec);
    e->impl = im;
    return FIV_OK;
}

void fiv_modal_mp_clear(fiv_modal_mp_t *e)
{
    struct fiv_modal_mp_impl *im = e->impl;
    if (!im) return;
    fiv_modal_pmp_clear(&im->p);
    fiv_modal_work_mp_clear(&im->w);
    fiv_cball_clear(&im->s);
    free(im->own);
    free(im);
    e->impl = NULL;
}

int fiv_modal_mp_eval(const fiv_modal_mp_t *e, const mpc_t s, mpc_ptr F, mpc_ptr dF, mpc_ptr P, mpc_ptr dP)
{
    struct fiv_modal_mp_impl *im = e->impl;
    fiv_cball_set_mpc(&im->s, s);
    if (!fiv_modal_sums_mp(&im->p, &im->s, &im->w)) return -1;
    if (F) mpc_set(F, im->w.F.c, MPC_RNDNN);
    if (dF) mpc_set(dF, im->w.dF.c, MPC_RNDNN);
    if (P) mpc_set(P, im->w.P.c, MPC_RNDNN);
    if (dP) mpc_mul(dP, im->w.P.c, im->w.L.c, MPC_RNDNN);
    return 0;
}
