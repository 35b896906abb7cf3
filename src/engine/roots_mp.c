/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The engine's multiprecision stages (MPFR/MPC): Aberth sweeps at a working precision over the roots
 * not yet final, with the evaluator's rigorous bound at every evaluation, and the choice of the next
 * precision. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "roots_state.h"

/* A = sum_{j != i} 1 / (z_i - z_j). The sum only steers the iteration (the certificate does not use
 * it), so it is formed in double from double copies zd of the approximations, except for pairs that
 * double cannot tell apart (closer than 2^-30 relative: their double difference is rounding noise)
 * or represent, which take the exact difference rounded to 64 bits. Returns log2 of the distance to
 * the nearest other approximation. d, nd: 64-bit temporaries. */
static double aberth_sum(mpc_t A, const fiv_state_t *s, long i, const double complex *zd, mpc_t d, mpfr_t nd)
{
    double ar = 0, ai = 0, zr = creal(zd[i]), zi = cimag(zd[i]), qmin = INFINITY, near_log2 = INFINITY;
    int zi_ok = isfinite(zr) && isfinite(zi) && (zr != 0 || zi != 0);
    mpc_set_ui(A, 0, MPC_RNDNN);
    for (long j = 0; j < s->n; j++) {
        if (j == i) continue;
        double dr = zr - creal(zd[j]), di = zi - cimag(zd[j]), q = dr * dr + di * di;
        if (zi_ok && q > 0x1p-60 * (zr * zr + zi * zi) && isfinite(q)) {
            ar += dr / q;
            ai -= di / q;
            if (q < qmin) qmin = q;
            continue;
        }
        mpc_sub(d, s->z[i], s->z[j], MPC_RNDNN); /* correctly rounded from the exact difference */
        double l = fiv_log2_abs_c(d);
        if (l < near_log2) near_log2 = l;
        if (mpc_cmp_si_si(d, 0, 0) == 0) continue;
        /* 1 / d as conj(d) / |d|^2 in plain roundings: it only steers (MPC's correctly rounded
         * quotient costs several times more, on every pair with a root beyond double's range) */
        mpfr_sqr(nd, mpc_realref(d), MPFR_RNDN);
        mpfr_fma(nd, mpc_imagref(d), mpc_imagref(d), nd, MPFR_RNDN);
        mpfr_div(mpc_realref(d), mpc_realref(d), nd, MPFR_RNDN);
        mpfr_div(mpc_imagref(d), mpc_imagref(d), nd, MPFR_RNDN);
        mpfr_neg(mpc_imagref(d), mpc_imagref(d), MPFR_RNDN);
        mpc_add(A, A, d, MPC_RNDNN);
    }
    mpfr_add_d(mpc_realref(A), mpc_realref(A), ar, MPFR_RNDN);
    mpfr_add_d(mpc_imagref(A), mpc_imagref(A), ai, MPFR_RNDN);
    return fmin(near_log2, 0.5 * log2(qmin));
}

/* log2 of the Aberth step that settles root i: far below its digits asked (a step that small leaves
 * an error of about its square for a simple root; the discs judge in any case). */
static double settle_log2(const fiv_roots_opts_t *o, long i, long n)
{
    return -(fiv_want_digits(o, i) * FIV_LOG2_10 + log2((double)n + 1) + 8);
}

/* A sweep's evaluations: every root in idx[0..cnt) at once, in threads, when the evaluator allows it and
 * the work pays for them (into slot); else none here, and fiv_mp_evaluate takes each at its turn. */
typedef struct {
    fiv_mp_result_t *slot; /* n results when threads may pay in this call, else NULL */
    fiv_mp_result_t one;   /* the one result of the sequential order */
    fiv_mp_temps_t w;
    long *idx;
    int threads;
} sweep_eval_t;

static int sweep_eval_init(sweep_eval_t *e, const fiv_state_t *s, const fiv_eval_t *ev, const fiv_roots_opts_t *o)
{
    long n = s->n;
    e->threads = fiv_opts_threads(o);
    e->slot = NULL;
    fiv_mp_result_init(&e->one, s->prec); /* first: sweep_eval_clear clears them whatever fails below */
    fiv_mp_temps_init(&e->w, s->prec);
    e->idx = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    if (!e->idx) return FIV_ENOMEM;
    if (fiv_mp_threads_pay(ev, e->threads, n, n, s->prec)) {
        e->slot = malloc(sizeof(fiv_mp_result_t) * (size_t)n);
        if (!e->slot) return FIV_ENOMEM;
        for (long i = 0; i < n; i++) fiv_mp_result_init(&e->slot[i], s->prec);
    }
    return FIV_OK;
}

static void sweep_eval_clear(sweep_eval_t *e, long n)
{
    if (e->slot)
        for (long i = 0; i < n; i++) fiv_mp_result_clear(&e->slot[i]);
    free(e->slot);
    free(e->idx);
    fiv_mp_result_clear(&e->one);
    fiv_mp_temps_clear(&e->w);
}

/* Evaluates idx[0..cnt) at once when that pays; returns 1 if it did (results in slot), 0 if each is
 * to be evaluated at its turn, or -rc. */
static int sweep_eval_all(sweep_eval_t *e, fiv_state_t *s, const fiv_eval_t *ev, long cnt)
{
    if (!e->slot || cnt < 2 || !fiv_mp_threads_pay(ev, e->threads, cnt, s->n, s->prec)) return 0;
    int rc = fiv_mp_evaluate_many(s, e->idx, cnt, ev, e->slot, e->threads);
    return rc ? -rc : 1;
}

/* Root i's evaluation: from the batch, or now. */
static int sweep_eval_one(sweep_eval_t *e, fiv_state_t *s, long i, const fiv_eval_t *ev, int batch,
                          fiv_mp_result_t **r)
{
    if (batch) {
        *r = &e->slot[i];
        return FIV_OK;
    }
    *r = &e->one;
    return fiv_mp_evaluate(s, i, ev, &e->one, &e->w);
}

/* Every root not final whose bound does not describe it (fresh 0), masters only. */
static int evaluate_stale(sweep_eval_t *e, fiv_state_t *s, const fiv_eval_t *ev)
{
    long cnt = 0;
    for (long i = 0; i < s->n; i++)
        if (!s->final[i] && !s->fresh[i] && !s->slave[i]) e->idx[cnt++] = i;
    int batch = sweep_eval_all(e, s, ev, cnt);
    if (batch < 0) return -batch;
    for (long c = 0; c < cnt; c++) {
        fiv_mp_result_t *r;
        int rc = sweep_eval_one(e, s, e->idx[c], ev, batch, &r);
        if (rc) return rc;
        fiv_state_follow_partner(s, e->idx[c], NULL);
    }
    return FIV_OK;
}

int fiv_mp_sweeps(const fiv_stage_t *st, long max_sweeps, long stall)
{
    fiv_state_t *s = st->s;
    const fiv_eval_t *ev = st->ev;
    const fiv_roots_opts_t *o = st->o;
    s->stalled = 0;
    long n = s->n;
    double complex *zd = malloc(sizeof(double complex) * (size_t)(n > 0 ? n : 1));
    /* the active counts of the last stall sweeps, a ring */
    long *seen = stall > 0 ? malloc(sizeof(long) * (size_t)stall) : NULL;
    sweep_eval_t e;
    int rc = sweep_eval_init(&e, s, ev, o);
    if (!zd || (stall > 0 && !seen)) rc = FIV_ENOMEM;
    mpc_t Nq, A, d, t;
    mpc_init2(Nq, s->prec);
    mpc_init2(A, 64);
    mpc_init2(d, 64);
    mpc_init2(t, s->prec);
    mpfr_t q64;
    mpfr_init2(q64, 64);
    for (long i = 0; i < n; i++) s->at_noise[i] = 0, s->fresh[i] = 0, s->settled[i] = 0;
    for (long i = 0; i < n && zd; i++) zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
    for (long sweep = 0; sweep < max_sweeps && rc == FIV_OK; sweep++) {
        if (o->cancel && *o->cancel) {
            rc = FIV_ECANCEL;
            break;
        }
        long active = 0, axis = 0, cnt = 0;
        /* the roots this sweep evaluates: a root's own step is the only one that changes what decides
         * this, and p(z_i) depends on z_i alone, so evaluating them all first keeps the Gauss-Seidel
         * order. A restarted cluster's m-gon is not swept: the law held all the way in to its circle,
         * so it holds the m-fold root and nothing else, and Aberth would only move it */
        for (long i = 0; i < n; i++)
            if (!(s->final[i] || s->at_noise[i] || s->settled[i] || s->slave[i] || s->cluster[i] > 0 ||
                  s->law_held[i] == s->prec))
                e.idx[cnt++] = i;
        int batch = sweep_eval_all(&e, s, ev, cnt);
        if (batch < 0) {
            rc = -batch;
            break;
        }
        for (long c = 0; c < cnt; c++) {
            long i = e.idx[c];
            fiv_mp_result_t *r;
            if ((rc = sweep_eval_one(&e, s, i, ev, batch, &r))) break;
            if (s->at_noise[i]) {
                fiv_state_follow_partner(s, i, zd);
                continue;
            }
            active++;
            axis += s->partner[i] == i;
            double near_log2 = aberth_sum(A, s, i, zd, d, q64);
            /* the correction to 32 bits more than the approximation already has: rounded to 64 bits it
             * would leave an error of 2^-64 times itself, and the iteration would gain 64 bits a sweep
             * instead of doubling its digits (A may stay at 64 bits: its error enters as N^2 A 2^-64) */
            double z_log2 = fiv_log2_abs_c(s->z[i]), have = z_log2 - fiv_log2_abs_c(r->N);
            mpfr_prec_t q = !(have > 32) ? 64 : have + 32 < (double)s->prec ? (mpfr_prec_t)have + 32 : s->prec;
            mpc_set_prec(Nq, q);
            mpc_set_prec(t, q);
            if (q > 64) fiv_mp_quotient(Nq, r->p, r->dp, e.w.t);
            else mpc_set(Nq, r->N, MPC_RNDNN);
            fiv_mp_one_minus_product(t, Nq, A, e.w.u);
            if (mpc_cmp_si_si(t, 0, 0) != 0) fiv_mp_quotient(Nq, Nq, t, e.w.t);
            /* settled: the step far below the digits asked and below the distance to the nearest other
             * approximation (roots closer than the digits then still come apart into their own discs).
             * The step is then not taken: the disc of z as it stands (about n times the step) already
             * has the digits, and its bound is fresh, where a moved z would need one more evaluation */
            double step_log2 = fiv_log2_abs_c(Nq);
            if (step_log2 < z_log2 + settle_log2(o, i, n) && step_log2 < near_log2 - 8) {
                s->settled[i] = 1;
                fiv_state_follow_partner(s, i, zd);
                continue;
            }
            mpc_sub(s->z[i], s->z[i], Nq, MPC_RNDNN);
            zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
            s->fresh[i] = 0;
            fiv_state_follow_partner(s, i, zd);
            s->iterations++;
        }
        if (rc || active == 0) break;
        if (seen) {
            /* a cluster of three or more off the axis: one or two roots still moving, or roots kept on
             * the real axis, are roots converging slowly towards a near-double root (1 and 1 + 1e-20
             * at 128 bits), which the sweeps separate and a restart would leave a cluster; on the axis
             * for three times as long, they are a multiple root's (trv_m's two real double roots) */
            if (sweep >= stall && active >= seen[sweep % stall] && active >= 3 && (axis == 0 || sweep >= 3 * stall)) {
                s->stalled = 1;
                break;
            }
            seen[sweep % stall] = active;
        }
    }
    /* ub must describe the approximations as they now stand */
    if (rc == FIV_OK) rc = evaluate_stale(&e, s, ev);
    free(seen);
    free(zd);
    sweep_eval_clear(&e, n);
    mpc_clear(Nq);
    mpc_clear(A);
    mpc_clear(d);
    mpc_clear(t);
    mpfr_clear(q64);
    return rc ? fiv_stage_fail(st, rc, "in the multiprecision stage") : FIV_OK;
}

int fiv_mp_evaluate_stale(const fiv_stage_t *st)
{
    sweep_eval_t e;
    int rc = sweep_eval_init(&e, st->s, st->ev, st->o);
    if (!rc) rc = evaluate_stale(&e, st->s, st->ev);
    sweep_eval_clear(&e, st->s->n);
    return rc ? fiv_stage_fail(st, rc, "in the multiprecision stage") : FIV_OK;
}

mpfr_prec_t fiv_mp_next_prec(const fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    double need = 0;
    long counted = 0;
    for (long i = 0; i < s->n; i++) {
        if (s->final[i] || s->cluster[i] > 0) continue; /* a restarted cluster states its own precision */
        counted++;
        double have = fiv_disc_digits(s->z[i], d->radius[i]);
        double want = (o->goal == FIV_GOAL_DIGITS ? fiv_want_digits(o, i) : 1) - have;
        if (want > need) need = want;
    }
    if (!counted) return 0;
    mpfr_prec_t est = s->prec + (mpfr_prec_t)ceil(need * FIV_LOG2_10) + 32;
    mpfr_prec_t dbl = 2 * s->prec;
    return est > dbl ? est : dbl;
}

/* *l = log2 of err / (|p'| |z|) for root i at the prepared 64 bits (0 when not a number); returns
 * eval_mp's code. */
static int noise_log2(const fiv_state_t *s, long i, const fiv_eval_t *ev, double *l)
{
    mpc_t p, dp;
    mpfr_t e, a;
    mpc_init2(p, 64);
    mpc_init2(dp, 64);
    mpfr_inits2(64, e, a, (mpfr_ptr)0);
    int rc = ev->eval_mp(ev->ctx, s->z[i], p, dp, e);
    if (!rc) {
        mpc_abs(a, dp, MPFR_RNDD);
        mpfr_div(e, e, a, MPFR_RNDU);
        mpc_abs(a, s->z[i], MPFR_RNDD);
        mpfr_div(e, e, a, MPFR_RNDU);
        *l = mpfr_number_p(e) && !mpfr_zero_p(e) ? log2(mpfr_get_d(e, MPFR_RNDU)) : 0;
    }
    mpc_clear(p);
    mpc_clear(dp);
    mpfr_clears(e, a, (mpfr_ptr)0);
    return rc;
}

int fiv_mp_first_prec(const fiv_stage_t *st, mpfr_prec_t *prec_out)
{
    fiv_state_t *s = st->s;
    const fiv_eval_t *ev = st->ev;
    const fiv_roots_opts_t *o = st->o;
    *prec_out = 64;
    int rc = ev->prepare(ev->ctx, 64, st->err);
    if (rc) return rc;
    double worst = -64, most = 0;
    long open = 0;
    for (long i = 0; i < s->n; i++)
        if (!s->final[i] && !s->slave[i]) {
            open++;
            if (fiv_want_digits(o, i) > most) most = fiv_want_digits(o, i);
        }
    /* one evaluation of each open root, side by side in threads where the sweeps would take them (the
     * largest value is the same in any order) */
    int threads = fiv_opts_threads(o), e = FIV_OK;
    int par = fiv_mp_threads_pay(ev, threads, open, s->n, 64);
#pragma omp parallel for schedule(dynamic, 8) num_threads(threads) if (par) reduction(max : worst)
    for (long i = 0; i < s->n; i++) {
        if (s->final[i] || s->slave[i]) continue;
        double l = 0;
        int r = noise_log2(s, i, ev, &l);
        if (r) {
#pragma omp critical(fiv_mp_first_prec_rc)
            e = r;
        }
        if (l > worst) worst = l;
    }
    if (e) return fiv_stage_fail(st, e, "evaluating p");
    double digits = o->goal == FIV_GOAL_DIGITS ? most : 4;
    double bits = 64 + worst + log2((double)s->n) + digits * FIV_LOG2_10 + 16;
    mpfr_prec_t prec = (mpfr_prec_t)(ceil(bits / 32) * 32);
    *prec_out = prec < 64 ? 64 : prec;
    return FIV_OK;
}

void fiv_mp_release_stuck_reals(fiv_state_t *s)
{
    long k = 0;
    mpfr_t a;
    mpfr_init2(a, 64);
    for (long i = 0; i < s->n; i++) {
        if (s->partner[i] != i || s->at_noise[i] || s->settled[i] || s->final[i]) continue;
        s->partner[i] = -1;
        mpc_abs(a, s->z[i], MPFR_RNDN);
        mpfr_mul_2si(a, a, -40, MPFR_RNDN);
        if (k++ % 2) mpfr_neg(a, a, MPFR_RNDN);
        mpfr_set(mpc_imagref(s->z[i]), a, MPFR_RNDN);
    }
    mpfr_clear(a);
}
