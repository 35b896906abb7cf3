/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The multiprecision stages' evaluations (roots_state.h): one root's p, p', error bound and
 * Newton ratio, its bound and flags into the engine's state; the open roots of a sweep side by side
 * in threads when the evaluator allows it (each result is the root's own, so the thread count
 * changes nothing); and the plain MPFR arithmetic that steers the iteration. */
#include <stdlib.h>

#include "roots_state.h"

void fiv_mp_quotient(mpc_t N, const mpc_t p, const mpc_t dp, mpfr_t *t)
{
    mpfr_srcptr a = mpc_realref(p), b = mpc_imagref(p), c = mpc_realref(dp), d = mpc_imagref(dp);
    if (mpfr_zero_p(c) && mpfr_zero_p(d)) {
        mpc_set_ui(N, 0, MPC_RNDNN);
        return;
    }
    if (mpfr_zero_p(d)) { /* a real divisor (a root kept on the real axis): two quotients */
        mpfr_div(mpc_realref(N), a, c, MPFR_RNDN);
        mpfr_div(mpc_imagref(N), b, c, MPFR_RNDN);
        return;
    }
    mpfr_prec_t q = mpfr_get_prec(mpc_realref(N));
    for (int k = 0; k < 4; k++) mpfr_set_prec(t[k], q);
    mpfr_sqr(t[0], c, MPFR_RNDN);
    mpfr_sqr(t[1], d, MPFR_RNDN);
    mpfr_add(t[0], t[0], t[1], MPFR_RNDN);
    mpfr_ui_div(t[0], 1, t[0], MPFR_RNDN); /* 1 / |dp|^2 */
    mpfr_mul(t[1], a, c, MPFR_RNDN);
    mpfr_mul(t[2], b, d, MPFR_RNDN);
    mpfr_add(t[1], t[1], t[2], MPFR_RNDN);
    mpfr_mul(t[2], b, c, MPFR_RNDN);
    mpfr_mul(t[3], a, d, MPFR_RNDN);
    mpfr_sub(t[2], t[2], t[3], MPFR_RNDN);
    mpfr_mul(mpc_realref(N), t[1], t[0], MPFR_RNDN);
    mpfr_mul(mpc_imagref(N), t[2], t[0], MPFR_RNDN);
}

void fiv_mp_one_minus_product(mpc_t x, const mpc_t N, const mpc_t A, mpfr_t *u)
{
    mpfr_prec_t q = mpfr_get_prec(mpc_realref(x));
    mpfr_set_prec(u[0], q);
    mpfr_set_prec(u[1], q);
    mpfr_mul(u[0], mpc_realref(N), mpc_realref(A), MPFR_RNDN);
    mpfr_mul(u[1], mpc_imagref(N), mpc_imagref(A), MPFR_RNDN);
    mpfr_sub(u[0], u[0], u[1], MPFR_RNDN);
    mpfr_ui_sub(mpc_realref(x), 1, u[0], MPFR_RNDN);
    mpfr_mul(u[0], mpc_realref(N), mpc_imagref(A), MPFR_RNDN);
    mpfr_mul(u[1], mpc_imagref(N), mpc_realref(A), MPFR_RNDN);
    mpfr_add(u[0], u[0], u[1], MPFR_RNDN);
    mpfr_neg(mpc_imagref(x), u[0], MPFR_RNDN);
}

void fiv_mp_temps_init(fiv_mp_temps_t *w, mpfr_prec_t prec)
{
    mpfr_inits2(64, w->a, w->b, w->ap, (mpfr_ptr)0);
    for (int k = 0; k < 4; k++) mpfr_init2(w->t[k], prec);
    for (int k = 0; k < 2; k++) mpfr_init2(w->u[k], prec);
}

void fiv_mp_temps_clear(fiv_mp_temps_t *w)
{
    mpfr_clears(w->a, w->b, w->ap, (mpfr_ptr)0);
    for (int k = 0; k < 4; k++) mpfr_clear(w->t[k]);
    for (int k = 0; k < 2; k++) mpfr_clear(w->u[k]);
}

void fiv_mp_result_init(fiv_mp_result_t *r, mpfr_prec_t prec)
{
    mpc_init2(r->p, prec);
    mpc_init2(r->dp, prec);
    mpc_init2(r->N, 64);
    mpfr_init2(r->err, 64);
}

void fiv_mp_result_clear(fiv_mp_result_t *r)
{
    mpc_clear(r->p);
    mpc_clear(r->dp);
    mpc_clear(r->N);
    mpfr_clear(r->err);
}

int fiv_mp_evaluate(fiv_state_t *s, long i, const fiv_eval_t *ev, fiv_mp_result_t *r, fiv_mp_temps_t *w)
{
    int rc = ev->eval_mp(ev->ctx, s->z[i], r->p, r->dp, r->err);
    if (rc) return rc;
    fiv_abs_bound64(w->ap, r->p, 1);
    s->at_noise[i] = mpfr_cmp(w->ap, r->err) <= 0;
    mpfr_add(s->ub[i], w->ap, r->err, MPFR_RNDU);
    fiv_abs_bound64(s->dpabs[i], r->dp, 1); /* for cond: a rounded value, 2^-62 over at most */
    s->fresh[i] = 1;
    fiv_mp_quotient(r->N, r->p, r->dp, w->t);
    return FIV_OK;
}

int fiv_mp_evaluate_many(fiv_state_t *s, const long *idx, long cnt, const fiv_eval_t *ev, fiv_mp_result_t *r,
                         int threads)
{
    int rc = FIV_OK;
#pragma omp parallel num_threads(threads)
    {
        fiv_mp_temps_t w;
        fiv_mp_temps_init(&w, s->prec);
#pragma omp for schedule(dynamic, 1)
        for (long c = 0; c < cnt; c++) {
            int e = fiv_mp_evaluate(s, idx[c], ev, &r[idx[c]], &w);
            if (e) {
#pragma omp critical(fiv_mp_evaluate_many_rc)
                rc = e;
            }
        }
        fiv_mp_temps_clear(&w);
    }
    return rc;
}
