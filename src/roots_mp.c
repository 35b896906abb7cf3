/* The engine's multiprecision stages (MPFR/MPC): Aberth sweeps at a working precision over the roots
 * not yet final, with the evaluator's rigorous bound at every evaluation, and the choice of the next
 * precision. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "roots_internal.h"

/* |z| rounded up (RNDU) or to nearest, at 64 bits: each part rounded to 64 bits away from zero first,
 * then squares, sum and root rounded up (MPFR's correctly rounded hypot costs several times more). */
static void abs64(mpfr_t out, const mpc_t z, mpfr_rnd_t rnd, mpfr_t x, mpfr_t y)
{
    mpfr_set(x, mpc_realref(z), MPFR_RNDA);
    mpfr_set(y, mpc_imagref(z), MPFR_RNDA);
    mpfr_sqr(x, x, rnd);
    mpfr_sqr(y, y, rnd);
    mpfr_add(x, x, y, rnd);
    mpfr_sqrt(out, x, rnd);
}

/* N = p / dp at N's precision, as p conj(dp) / |dp|^2 (0 when dp is 0): it only steers, so a few
 * roundings are fine, and MPC's correctly rounded quotient costs several times more. t: four
 * temporaries of at least N's precision. */
static void quotient(mpc_t N, const mpc_t p, const mpc_t dp, mpfr_t *t)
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

/* One evaluation's scratch: p, p' at the working precision, the error bound, the Newton ratio at 64
 * bits, and temporaries (t: the working precision; a, b: 64 bits). */
typedef struct {
    mpc_t p, dp, N;
    mpfr_t err, a, b, t[4], u[2];
} eval_scratch_t;

static void scratch_init(eval_scratch_t *w, mpfr_prec_t prec)
{
    mpc_init2(w->p, prec);
    mpc_init2(w->dp, prec);
    mpc_init2(w->N, 64);
    mpfr_inits2(64, w->err, w->a, w->b, (mpfr_ptr)0);
    for (int k = 0; k < 4; k++) mpfr_init2(w->t[k], prec);
    for (int k = 0; k < 2; k++) mpfr_init2(w->u[k], prec);
}

static void scratch_clear(eval_scratch_t *w)
{
    mpc_clear(w->p);
    mpc_clear(w->dp);
    mpc_clear(w->N);
    mpfr_clears(w->err, w->a, w->b, (mpfr_ptr)0);
    for (int k = 0; k < 4; k++) mpfr_clear(w->t[k]);
    for (int k = 0; k < 2; k++) mpfr_clear(w->u[k]);
}

/* x <- 1 - N A at x's precision, by four plain products (it only steers). u: two temporaries. */
static void one_minus_product(mpc_t x, const mpc_t N, const mpc_t A, mpfr_t *u)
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

/* One evaluation of root i: sets at_noise, ub, dpabs; the Newton ratio into w->N (64-bit). */
static int evaluate(fiv_state_t *s, long i, const fiv_eval_t *ev, eval_scratch_t *w)
{
    int rc = ev->eval_mp(ev->ctx, s->z[i], w->p, w->dp, w->err);
    if (rc) return rc;
    mpfr_t ap;
    mpfr_init2(ap, 64);
    abs64(ap, w->p, MPFR_RNDU, w->a, w->b);
    s->at_noise[i] = mpfr_cmp(ap, w->err) <= 0;
    mpfr_add(s->ub[i], ap, w->err, MPFR_RNDU);
    abs64(s->dpabs[i], w->dp, MPFR_RNDN, w->a, w->b);
    s->fresh[i] = 1;
    quotient(w->N, w->p, w->dp, w->t);
    mpfr_clear(ap);
    return FIV_OK;
}

/* A = sum_{j != i} 1 / (z_i - z_j). The sum only steers the iteration (the certificate does not use
 * it), so it is formed in double from double copies zd of the approximations, except for pairs that
 * double cannot tell apart (closer than 2^-30 relative: their double difference is rounding noise)
 * or represent, which take the exact difference rounded to 64 bits. Returns log2 of the distance to
 * the nearest other approximation. */
static double aberth_sum(mpc_t A, const fiv_state_t *s, long i, const double complex *zd, mpc_t d)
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
        mpc_ui_div(d, 1, d, MPC_RNDNN);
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

int fiv_mp_sweeps(fiv_state_t *s, const fiv_eval_t *ev, const fiv_roots_opts_t *o, long max_sweeps, long stall,
                  int *stalled)
{
    if (stalled) *stalled = 0;
    long n = s->n;
    double complex *zd = malloc(sizeof(double complex) * (size_t)(n > 0 ? n : 1));
    if (!zd) return FIV_ENOMEM;
    eval_scratch_t w;
    scratch_init(&w, s->prec);
    mpc_t Nq, A, d, t;
    mpc_init2(Nq, s->prec);
    mpc_init2(A, 64);
    mpc_init2(d, 64);
    mpc_init2(t, s->prec);
    int rc = FIV_OK;
    for (long i = 0; i < n; i++) s->at_noise[i] = 0, s->fresh[i] = 0, s->settled[i] = 0;
    for (long i = 0; i < n; i++) zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
    /* the active counts of the last stall sweeps, a ring */
    long *seen = stall > 0 ? malloc(sizeof(long) * (size_t)stall) : NULL;
    if (stall > 0 && !seen) rc = FIV_ENOMEM;
    for (long sweep = 0; sweep < max_sweeps && rc == FIV_OK; sweep++) {
        long active = 0, axis = 0;
        for (long i = 0; i < n; i++) {
            /* a restarted cluster's m-gon is not swept: the law held all the way in to its circle, so
             * it holds the m-fold root and nothing else, and Aberth would only move it */
            if (s->final[i] || s->at_noise[i] || s->settled[i] || s->slave[i] || s->cluster[i] > 0 ||
                s->law_held[i] == s->prec)
                continue;
            if ((rc = evaluate(s, i, ev, &w))) break;
            if (s->at_noise[i]) {
                fiv_state_follow_partner(s, i, zd);
                continue;
            }
            active++;
            axis += s->partner[i] == i;
            double near_log2 = aberth_sum(A, s, i, zd, d);
            /* the correction to 32 bits more than the approximation already has: rounded to 64 bits it
             * would leave an error of 2^-64 times itself, and the iteration would gain 64 bits a sweep
             * instead of doubling its digits (A may stay at 64 bits: its error enters as N^2 A 2^-64) */
            double z_log2 = fiv_log2_abs_c(s->z[i]), have = z_log2 - fiv_log2_abs_c(w.N);
            mpfr_prec_t q = !(have > 32) ? 64 : have + 32 < (double)s->prec ? (mpfr_prec_t)have + 32 : s->prec;
            mpc_set_prec(Nq, q);
            mpc_set_prec(t, q);
            if (q > 64) quotient(Nq, w.p, w.dp, w.t);
            else mpc_set(Nq, w.N, MPC_RNDNN);
            one_minus_product(t, Nq, A, w.u);
            if (mpc_cmp_si_si(t, 0, 0) != 0) quotient(Nq, Nq, t, w.t);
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
        if (active == 0) break;
        if (seen) {
            /* a cluster of three or more off the axis: one or two roots still moving, or roots kept on
             * the real axis, are roots converging slowly towards a near-double root (1 and 1 + 1e-20
             * at 128 bits), which the sweeps separate and a restart would leave a cluster; on the axis
             * for three times as long, they are a multiple root's (trv_m's two real double roots) */
            if (sweep >= stall && active >= seen[sweep % stall] && active >= 3 && (axis == 0 || sweep >= 3 * stall)) {
                *stalled = 1;
                break;
            }
            seen[sweep % stall] = active;
        }
    }
    free(seen);
    /* ub must describe the approximations as they now stand */
    for (long i = 0; i < n && rc == FIV_OK; i++)
        if (!s->final[i] && !s->fresh[i] && !s->slave[i]) {
            if ((rc = evaluate(s, i, ev, &w))) break;
            fiv_state_follow_partner(s, i, NULL);
        }
    free(zd);
    scratch_clear(&w);
    mpc_clear(Nq);
    mpc_clear(A);
    mpc_clear(d);
    mpc_clear(t);
    return rc;
}

int fiv_mp_evaluate_stale(fiv_state_t *s, const fiv_eval_t *ev)
{
    eval_scratch_t w;
    scratch_init(&w, s->prec);
    int rc = FIV_OK;
    for (long i = 0; i < s->n && rc == FIV_OK; i++)
        if (!s->final[i] && !s->fresh[i] && !s->slave[i]) {
            if ((rc = evaluate(s, i, ev, &w))) break;
            fiv_state_follow_partner(s, i, NULL);
        }
    scratch_clear(&w);
    return rc;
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

mpfr_prec_t fiv_mp_first_prec(fiv_state_t *s, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err,
                              int *rc)
{
    *rc = ev->prepare(ev->ctx, 64, err);
    if (*rc) return 64;
    mpc_t p, dp;
    mpfr_t e, a;
    mpc_init2(p, 64);
    mpc_init2(dp, 64);
    mpfr_inits2(64, e, a, (mpfr_ptr)0);
    double worst = -64, most = 0;
    for (long i = 0; i < s->n && *rc == FIV_OK; i++) {
        if (s->final[i] || s->slave[i]) continue;
        if (fiv_want_digits(o, i) > most) most = fiv_want_digits(o, i);
        if ((*rc = ev->eval_mp(ev->ctx, s->z[i], p, dp, e))) {
            fiv_err_set(err, *rc, "out of memory evaluating p");
            break;
        }
        mpc_abs(a, dp, MPFR_RNDD);
        mpfr_div(e, e, a, MPFR_RNDU);
        mpc_abs(a, s->z[i], MPFR_RNDD);
        mpfr_div(e, e, a, MPFR_RNDU);          /* err / (|p'| |z|) at 64 bits */
        double l = mpfr_number_p(e) && !mpfr_zero_p(e) ? log2(mpfr_get_d(e, MPFR_RNDU)) : 0;
        if (l > worst) worst = l;
    }
    mpc_clear(p);
    mpc_clear(dp);
    mpfr_clears(e, a, (mpfr_ptr)0);
    double digits = o->goal == FIV_GOAL_DIGITS ? most : 4;
    double bits = 64 + worst + log2((double)s->n) + digits * FIV_LOG2_10 + 16;
    mpfr_prec_t prec = (mpfr_prec_t)(ceil(bits / 32) * 32);
    return prec < 64 ? 64 : prec;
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
