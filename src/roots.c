/* The Aberth engine: start points, a double-precision stage, then multiprecision stages that raise
 * the precision only for the roots not yet certified (approximations reused), with inclusion discs,
 * clusters and real roots decided after each stage. */
#include "fiv/roots.h"
#include "roots_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LOG2_10 3.32192809488736234787

void fiv_roots_opts_default(fiv_roots_opts_t *o)
{
    o->goal = FIV_GOAL_DIGITS;
    o->digits = 16;
    o->double_only = 0;
    o->max_prec = 0;
    o->max_iter = 0;
    o->start = NULL;
    o->start_n = 0;
    o->no_iterate = 0;
    o->start_prec = 0;
}

mpfr_prec_t fiv_roots_prec_cap(const fiv_roots_opts_t *o, long degree)
{
    if (o->max_prec) return o->max_prec;
    /* enough for a root of multiplicity 8 to the digits asked, and never less than 4096 bits */
    double bits = 8.0 * (double)o->digits * LOG2_10 + 64.0 * log2((double)degree + 2.0);
    if (bits < 4096) bits = 4096;
    if (bits > 65536) bits = 65536;
    return (mpfr_prec_t)bits;
}

/* ---- working state ---- */

typedef struct {
    long n;
    mpc_t *z;          /* approximations at the current precision */
    mpfr_t *ub;        /* upper bound on |exact p(z_i)| at the last evaluation */
    mpfr_t *dpabs;     /* |p'(z_i)| at the last evaluation (for cond) */
    char *final;       /* certified to the goal: no more work */
    char *at_noise;    /* |p(z_i)| within the evaluation error at the current precision */
    char *fresh;       /* ub[i] belongs to the current z[i] */
    char *cluster_met; /* levels at which its cluster's disc already met the goal */
    long *partner;     /* real coefficients: the conjugate partner (i itself: kept real; -1: none) */
    char *slave;       /* the conjugate of its partner, never evaluated: p(conj z) = conj p(z) */
    mpfr_prec_t prec;
    long iterations;
} state_t;

static void state_init(state_t *s, long n, mpfr_prec_t prec)
{
    s->n = n;
    s->prec = prec;
    s->iterations = 0;
    s->z = malloc(sizeof(mpc_t) * (size_t)n);
    s->ub = malloc(sizeof(mpfr_t) * (size_t)n);
    s->dpabs = malloc(sizeof(mpfr_t) * (size_t)n);
    s->final = calloc((size_t)n, 1);
    s->at_noise = calloc((size_t)n, 1);
    s->fresh = calloc((size_t)n, 1);
    s->cluster_met = calloc((size_t)n, 1);
    s->partner = malloc(sizeof(long) * (size_t)n);
    s->slave = calloc((size_t)n, 1);
    for (long i = 0; i < n; i++) s->partner[i] = -1;
    for (long i = 0; i < n; i++) {
        mpc_init2(s->z[i], prec);
        mpfr_init2(s->ub[i], 64);
        mpfr_init2(s->dpabs[i], 64);
        mpfr_set_inf(s->ub[i], 1);
        mpfr_set_zero(s->dpabs[i], 1);
    }
}

static void state_clear(state_t *s)
{
    for (long i = 0; i < s->n; i++) {
        mpc_clear(s->z[i]);
        mpfr_clear(s->ub[i]);
        mpfr_clear(s->dpabs[i]);
    }
    free(s->z);
    free(s->ub);
    free(s->dpabs);
    free(s->final);
    free(s->at_noise);
    free(s->fresh);
    free(s->cluster_met);
    free(s->partner);
    free(s->slave);
}

/* Real coefficients: pairs each approximation above the real axis with its mutual nearest below, and
 * makes the pair exactly conjugate; approximations within 2^-40 |z| of the axis are put on it. Each
 * pair is then iterated and evaluated once (the conjugate follows), which halves the work. */
static void pair_conjugates(state_t *s)
{
    long n = s->n;
    double complex *zd = malloc(sizeof(double complex) * (size_t)n);
    for (long i = 0; i < n; i++) zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
    for (long i = 0; i < n; i++)
        if (fabs(cimag(zd[i])) <= 0x1p-40 * cabs(zd[i])) {
            s->partner[i] = i;
            mpfr_set_zero(mpc_imagref(s->z[i]), 1);
        }
    for (long i = 0; i < n; i++) {
        if (s->partner[i] >= 0 || !(cimag(zd[i]) > 0)) continue;
        long best = -1;
        double bd = INFINITY;
        for (long j = 0; j < n; j++)
            if (s->partner[j] < 0 && cimag(zd[j]) < 0 && cabs(zd[j] - conj(zd[i])) < bd)
                bd = cabs(zd[j] - conj(zd[i])), best = j;
        if (best < 0 || bd > 1e-6 * cabs(zd[i])) continue;
        int mutual = 1; /* no other root above the axis is nearer to best's conjugate */
        for (long k = 0; k < n && mutual; k++)
            if (k != i && s->partner[k] < 0 && cimag(zd[k]) > 0 && cabs(zd[k] - conj(zd[best])) < bd) mutual = 0;
        if (!mutual) continue;
        s->partner[i] = best;
        s->partner[best] = i;
        s->slave[best] = 1;
        mpc_conj(s->z[best], s->z[i], MPC_RNDNN);
    }
    free(zd);
}

/* The slave of a pair takes its master's state, conjugated. */
static void follow_partner(state_t *s, long i, double complex *zd)
{
    long j = s->partner[i];
    if (j == i) {
        mpfr_set_zero(mpc_imagref(s->z[i]), 1);
        if (zd) zd[i] = creal(zd[i]);
        return;
    }
    if (j < 0) return;
    mpc_conj(s->z[j], s->z[i], MPC_RNDNN);
    if (zd) zd[j] = conj(zd[i]);
    mpfr_set(s->ub[j], s->ub[i], MPFR_RNDU);
    mpfr_set(s->dpabs[j], s->dpabs[i], MPFR_RNDN);
    s->at_noise[j] = s->at_noise[i];
    s->fresh[j] = s->fresh[i];
}

/* A root kept on the real axis that did not converge there may be half of a close complex pair:
 * it is set free, off the axis, for the next level. */
static void release_stuck_reals(state_t *s)
{
    long k = 0;
    for (long i = 0; i < s->n; i++) {
        if (s->partner[i] != i || s->at_noise[i] || s->final[i]) continue;
        s->partner[i] = -1;
        mpfr_t a;
        mpfr_init2(a, 64);
        mpc_abs(a, s->z[i], MPFR_RNDN);
        mpfr_mul_2si(a, a, -40, MPFR_RNDN);
        if (k++ % 2) mpfr_neg(a, a, MPFR_RNDN);
        mpfr_set(mpc_imagref(s->z[i]), a, MPFR_RNDN);
        mpfr_clear(a);
    }
}

/* Raises the precision of every approximation (exactly: the values are kept). */
static void state_set_prec(state_t *s, mpfr_prec_t prec)
{
    for (long i = 0; i < s->n; i++) {
        mpfr_prec_round(mpc_realref(s->z[i]), prec, MPFR_RNDN);
        mpfr_prec_round(mpc_imagref(s->z[i]), prec, MPFR_RNDN);
    }
    s->prec = prec;
}

/* ---- double stage ---- */

/* A = sum_{j != i} 1 / (z_i - z_j) in double, by hand (C99's complex division is slow). */
static double complex aberth_sum_d(const double complex *z, long n, long i)
{
    double ar = 0, ai = 0, zr = creal(z[i]), zi = cimag(z[i]);
    for (long j = 0; j < n; j++) {
        if (j == i) continue;
        double dr = zr - creal(z[j]), di = zi - cimag(z[j]), q = 1 / (dr * dr + di * di);
        ar += dr * q;
        ai -= di * q;
    }
    return ar + I * ai;
}

/* z_i - N / (1 - N A), or z_i itself when that is not finite. */
static double complex aberth_step(double complex zi, double complex ratio, double complex A, int *ok)
{
    double nr = creal(ratio), ni = cimag(ratio), ar = creal(A), ai = cimag(A);
    double wr = 1 - (nr * ar - ni * ai), wi = -(nr * ai + ni * ar); /* 1 - N A */
    double q = wr * wr + wi * wi;
    double cr = (nr * wr + ni * wi) / q, ci = (ni * wr - nr * wi) / q;
    *ok = isfinite(cr) && isfinite(ci);
    return *ok ? (creal(zi) - cr) + I * (cimag(zi) - ci) : zi;
}

/* Two Aberth sweeps with p from the evaluator's compensated double evaluation: the double stage stops
 * anywhere in a root's pseudo-zero set, up to about 4 (n + 2) kappa 2^-53 away; with p evaluated as in
 * twice the precision the approximations move to the roots of the double data themselves, which the
 * coefficients' own rounding places within about kappa 2^-53 of the exact ones. */
static void polish_d(double complex *z, long n, const fiv_eval_t *ev, long *iters)
{
    for (int sweep = 0; sweep < 2; sweep++)
        for (long i = 0; i < n; i++) {
            double complex ratio;
            int ok;
            if (ev->newton_dd(ev->ctx, z[i], &ratio)) continue;
            z[i] = aberth_step(z[i], ratio, aberth_sum_d(z, n, i), &ok);
            *iters += ok;
        }
}

/* Aberth in double, Gauss-Seidel order. Returns 0, or -1 when the evaluator cannot work in double
 * here (then the multiprecision stage starts from the start points). */
static int double_stage(double complex *z, long n, const fiv_eval_t *ev, long max_sweeps, long *iters,
                        int *converged_count)
{
    char *done = calloc((size_t)n, 1);
    unsigned char *noisy = calloc((size_t)n, 1); /* sweeps spent at the noise level */
    long left = n;
    int rc = 0;
    for (long sweep = 0; sweep < max_sweeps && left > 0 && rc == 0; sweep++) {
        for (long i = 0; i < n; i++) {
            if (done[i]) continue;
            double complex ratio;
            int noise;
            if (ev->newton_d(ev->ctx, z[i], &ratio, &noise)) {
                rc = -1;
                break;
            }
            /* At the noise level a root is done once its Newton step is also small, or after a dozen sweeps
             * there: an approximation can reach the noise level anywhere inside the wide pseudo-zero set of
             * an ill-conditioned cluster, and freezing it at once would leave some other root without an
             * approximation; a few more sweeps let the others' repulsion sort them out. */
            if (noise) noisy[i]++;
            if (noise && (cabs(ratio) <= 0x1p-26 * cabs(z[i]) || noisy[i] >= 12)) {
                done[i] = 1;
                left--;
            }
            double complex before = z[i];
            int ok;
            z[i] = aberth_step(z[i], ratio, aberth_sum_d(z, n, i), &ok);
            if (!ok) { rc = -1; break; }
            (*iters)++;
            if (!done[i] && cabs(z[i] - before) <= 0x1p-51 * cabs(before)) { /* no further progress in double */
                done[i] = 1;
                left--;
            }
        }
    }
    *converged_count = (int)(n - left);
    if (rc == 0 && ev->newton_dd) polish_d(z, n, ev, iters);
    free(done);
    free(noisy);
    return rc;
}

/* ---- multiprecision stage ---- */

/* One evaluation of root i: sets at_noise, ub, dpabs; returns the Newton ratio in N (64-bit). */
static void evaluate(state_t *s, long i, const fiv_eval_t *ev, mpc_t p, mpc_t dp, mpfr_t err, mpc_t N)
{
    mpfr_t ap;
    mpfr_init2(ap, 64);
    ev->eval_mp(ev->ctx, s->z[i], p, dp, err);
    mpc_abs(ap, p, MPFR_RNDU);
    s->at_noise[i] = mpfr_cmp(ap, err) <= 0;
    mpfr_add(s->ub[i], ap, err, MPFR_RNDU);
    mpc_abs(s->dpabs[i], dp, MPFR_RNDN);
    s->fresh[i] = 1;
    if (mpc_cmp_si_si(dp, 0, 0) == 0) mpc_set_ui(N, 0, MPC_RNDNN);
    else mpc_div(N, p, dp, MPC_RNDNN);
    mpfr_clear(ap);
}

/* A = sum_{j != i} 1 / (z_i - z_j). The sum only steers the iteration (the certificate does not use
 * it), so it is formed in double from double copies zd of the approximations, except for pairs that
 * double cannot tell apart (closer than 2^-30 relative: their double difference is rounding noise)
 * or represent, which take the exact difference rounded to 64 bits. */
static void aberth_sum(mpc_t A, const state_t *s, long i, const double complex *zd, mpc_t d)
{
    double ar = 0, ai = 0, zr = creal(zd[i]), zi = cimag(zd[i]);
    int zi_ok = isfinite(zr) && isfinite(zi) && (zr != 0 || zi != 0);
    mpc_set_ui(A, 0, MPC_RNDNN);
    for (long j = 0; j < s->n; j++) {
        if (j == i) continue;
        double dr = zr - creal(zd[j]), di = zi - cimag(zd[j]), q = dr * dr + di * di;
        if (zi_ok && q > 0x1p-60 * (zr * zr + zi * zi) && isfinite(q)) {
            ar += dr / q;
            ai -= di / q;
            continue;
        }
        mpc_sub(d, s->z[i], s->z[j], MPC_RNDNN); /* correctly rounded from the exact difference */
        if (mpc_cmp_si_si(d, 0, 0) == 0) continue;
        mpc_ui_div(d, 1, d, MPC_RNDNN);
        mpc_add(A, A, d, MPC_RNDNN);
    }
    mpfr_add_d(mpc_realref(A), mpc_realref(A), ar, MPFR_RNDN);
    mpfr_add_d(mpc_imagref(A), mpc_imagref(A), ai, MPFR_RNDN);
}

/* Aberth sweeps at the current precision over the roots not final, until each is at its noise level
 * or max_sweeps is reached. Corrections N / (1 - N A) need only 64 bits: they are small against z. */
static void mp_sweeps(state_t *s, const fiv_eval_t *ev, long max_sweeps)
{
    long n = s->n;
    mpc_t p, dp, N, A, d, t;
    mpfr_t err;
    mpc_init2(p, s->prec);
    mpc_init2(dp, s->prec);
    mpc_init2(N, 64);
    mpc_init2(A, 64);
    mpc_init2(d, 64);
    mpc_init2(t, 64);
    mpfr_init2(err, 64);
    for (long i = 0; i < n; i++) s->at_noise[i] = 0, s->fresh[i] = 0;
    double complex *zd = malloc(sizeof(double complex) * (size_t)n);
    for (long i = 0; i < n; i++) zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
    for (long sweep = 0; sweep < max_sweeps; sweep++) {
        long active = 0;
        for (long i = 0; i < n; i++) {
            if (s->final[i] || s->at_noise[i] || s->slave[i]) continue;
            evaluate(s, i, ev, p, dp, err, N);
            if (s->at_noise[i]) {
                follow_partner(s, i, zd);
                continue;
            }
            active++;
            aberth_sum(A, s, i, zd, d);
            mpc_mul(t, N, A, MPC_RNDNN);
            mpc_ui_sub(t, 1, t, MPC_RNDNN);
            if (mpc_cmp_si_si(t, 0, 0) != 0) mpc_div(N, N, t, MPC_RNDNN);
            mpc_sub(s->z[i], s->z[i], N, MPC_RNDNN);
            zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
            s->fresh[i] = 0;
            follow_partner(s, i, zd);
            s->iterations++;
        }
        if (active == 0) break;
    }
    free(zd);
    /* ub must describe the approximations as they now stand */
    for (long i = 0; i < n; i++)
        if (!s->final[i] && !s->fresh[i] && !s->slave[i]) {
            evaluate(s, i, ev, p, dp, err, N);
            follow_partner(s, i, NULL);
        }
    mpc_clear(p);
    mpc_clear(dp);
    mpc_clear(N);
    mpc_clear(A);
    mpc_clear(d);
    mpc_clear(t);
    mpfr_clear(err);
}

/* Certified significant digits of a disc D(z, r): -log10(r / (|z| - r)), 0 when the disc holds 0. */
static double disc_digits(const mpc_t z, const mpfr_t r)
{
    mpfr_t az, rel;
    mpfr_inits2(64, az, rel, (mpfr_ptr)0);
    mpc_abs(az, z, MPFR_RNDD);
    mpfr_sub(az, az, r, MPFR_RNDD);
    double out = 0;
    if (mpfr_sgn(az) > 0 && mpfr_number_p(r)) {
        if (mpfr_zero_p(r)) out = INFINITY;
        else { /* rel = m 2^e, m in [1/2, 1): log10 in double (mpfr_log10 cost as much as a Horner step),
                * understated by 1e-9 to cover its rounding */
            mpfr_div(rel, r, az, MPFR_RNDU);
            long e;
            double m = mpfr_get_d_2exp(&e, rel, MPFR_RNDU);
            out = -(log10(m) + (double)e * 0.30102999566398119521) - 1e-9;
            if (out < 0) out = 0;
        }
    }
    mpfr_clears(az, rel, (mpfr_ptr)0);
    return out;
}

/* Enclosing disc of a component: centre = mean of its approximations, radius = max(|z_i - c| + r_i). */
static void component_disc(mpc_t c, mpfr_t R, const state_t *s, const fiv_discs_t *d, long comp)
{
    long m = 0;
    mpc_set_ui(c, 0, MPC_RNDNN);
    for (long i = 0; i < s->n; i++)
        if (d->comp[i] == comp) mpc_add(c, c, s->z[i], MPC_RNDNN), m++;
    mpc_div_ui(c, c, (unsigned long)m, MPC_RNDNN);
    mpfr_t t, dr, di;
    mpfr_inits2(64, t, dr, di, (mpfr_ptr)0);
    mpfr_set_zero(R, 1);
    for (long i = 0; i < s->n; i++) {
        if (d->comp[i] != comp) continue;
        mpfr_sub(dr, mpc_realref(s->z[i]), mpc_realref(c), MPFR_RNDA);
        mpfr_sub(di, mpc_imagref(s->z[i]), mpc_imagref(c), MPFR_RNDA);
        mpfr_hypot(t, dr, di, MPFR_RNDU);
        mpfr_add(t, t, d->radius[i], MPFR_RNDU);
        if (mpfr_cmp(t, R) > 0) mpfr_set(R, t, MPFR_RNDU);
    }
    mpfr_clears(t, dr, di, (mpfr_ptr)0);
}

/* Marks final the roots that meet the goal: an isolated disc with the digits asked, or a cluster whose
 * enclosing disc has had the digits asked for three precision levels (two more doublings let close but
 * distinct roots separate, as Mignotte's pair 1e-30 apart does; a multiple root never will). Returns the number of roots not final. */
static long judge(state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    long left = 0;
    mpc_t c;
    mpfr_t R;
    mpc_init2(c, s->prec);
    mpfr_init2(R, 64);
    for (long i = 0; i < s->n; i++) {
        if (s->final[i]) continue;
        if (d->comp_size[i] == 1) {
            if (o->goal == FIV_GOAL_ISOLATE || disc_digits(s->z[i], d->radius[i]) >= (double)o->digits)
                s->final[i] = 1;
        } else if (o->goal == FIV_GOAL_DIGITS && d->comp[i] == i) {
            component_disc(c, R, s, d, i);
            int met = disc_digits(c, R) >= (double)o->digits &&
                      !fiv_discs_meets_other(d, s->z, c, R, i);
            for (long j = i; j < s->n; j++) {
                if (d->comp[j] != i) continue;
                s->cluster_met[j] = met ? s->cluster_met[j] + 1 : 0;
                if (s->cluster_met[j] >= 3) s->final[j] = 1;
            }
        }
    }
    for (long i = 0; i < s->n; i++) left += !s->final[i];
    mpc_clear(c);
    mpfr_clear(R);
    return left;
}

/* Precision that should bring the worst non-final isolated disc to the goal, judged from its size. */
static mpfr_prec_t next_prec(const state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    double need = 0;
    for (long i = 0; i < s->n; i++) {
        if (s->final[i]) continue;
        double have = disc_digits(s->z[i], d->radius[i]);
        double want = (double)(o->goal == FIV_GOAL_DIGITS ? o->digits : 1) - have;
        if (want > need) need = want;
    }
    mpfr_prec_t est = s->prec + (mpfr_prec_t)ceil(need * LOG2_10) + 32;
    mpfr_prec_t dbl = 2 * s->prec;
    return est > dbl ? est : dbl;
}

/* First multiprecision level, from one evaluation of every root at 64 bits: the relative radius
 * n err / (|p'| |z|) that 64 bits leave (err, the evaluator's own bound, scales as 2^-prec, whether it
 * comes from the coefficients' condition or the modal form's), and the digits asked. */
static mpfr_prec_t first_prec(state_t *s, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err,
                              int *rc)
{
    *rc = ev->prepare(ev->ctx, 64, err);
    if (*rc) return 64;
    mpc_t p, dp;
    mpfr_t e, a;
    mpc_init2(p, 64);
    mpc_init2(dp, 64);
    mpfr_inits2(64, e, a, (mpfr_ptr)0);
    double worst = -64;
    for (long i = 0; i < s->n; i++) {
        ev->eval_mp(ev->ctx, s->z[i], p, dp, e);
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
    double digits = o->goal == FIV_GOAL_DIGITS ? (double)o->digits : 4;
    double bits = 64 + worst + log2((double)s->n) + digits * LOG2_10 + 16;
    mpfr_prec_t prec = (mpfr_prec_t)(ceil(bits / 32) * 32);
    return prec < 64 ? 64 : prec;
}

/* Real roots: an isolated disc whose centre moved onto the real axis, enlarged by the move, that still
 * meets no other disc holds a root equal to its own conjugate. */
static void mark_real(fiv_roots_t *out, state_t *s, fiv_discs_t *d)
{
    mpc_t c;
    mpfr_t r, ai;
    mpc_init2(c, s->prec);
    mpfr_inits2(64, r, ai, (mpfr_ptr)0);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        if (d->comp_size[i] != 1 || !mpfr_number_p(d->radius[i])) continue;
        mpfr_abs(ai, mpc_imagref(s->z[i]), MPFR_RNDU);
        if (mpfr_cmp(ai, d->radius[i]) > 0) continue;
        mpfr_add(r, d->radius[i], ai, MPFR_RNDU);
        mpc_set_fr(c, mpc_realref(s->z[i]), MPC_RNDNN);
        if (fiv_discs_meets_other(d, s->z, c, r, d->comp[i])) continue;
        mpc_set(root->z, c, MPC_RNDNN);
        mpfr_set(root->radius, r, MPFR_RNDU);
        root->is_real = 1;
    }
    mpc_clear(c);
    mpfr_clears(r, ai, (mpfr_ptr)0);
}

static void fill_results(fiv_roots_t *out, state_t *s, fiv_discs_t *d, const fiv_eval_t *ev,
                         const fiv_roots_opts_t *o)
{
    mpc_t c;
    mpfr_t R, S, t;
    mpc_init2(c, s->prec);
    mpfr_inits2(64, R, S, t, (mpfr_ptr)0);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        mpc_set_prec(root->z, mpc_get_prec(s->z[i]));
        mpc_set(root->z, s->z[i], MPC_RNDNN);
        mpc_set_prec(root->approx, mpc_get_prec(s->z[i]));
        mpc_set(root->approx, s->z[i], MPC_RNDNN);
        mpfr_set(root->radius, d->radius[i], MPFR_RNDU);
        root->cluster_size = d->comp_size[i];
        root->is_real = 0;
        root->cond = NAN;
        if (ev->abs_eval && mpfr_sgn(s->dpabs[i]) > 0) {
            ev->abs_eval(ev->ctx, s->z[i], S);
            mpc_abs(t, s->z[i], MPFR_RNDN);
            mpfr_mul(t, t, s->dpabs[i], MPFR_RNDN);
            mpfr_div(S, S, t, MPFR_RNDN);
            root->cond = mpfr_get_d(S, MPFR_RNDN);
        }
    }
    if (ev->is_real) mark_real(out, s, d);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        if (d->comp_size[i] == 1) {
            root->digits = disc_digits(root->z, root->radius);
            int ok = mpfr_number_p(root->radius) &&
                     (o->goal == FIV_GOAL_ISOLATE || root->digits >= (double)o->digits);
            root->status = ok ? FIV_ROOT_OK : FIV_ROOT_UNCERTIFIED;
        } else {
            component_disc(c, R, s, d, d->comp[i]);
            int isolated = mpfr_number_p(R) && !fiv_discs_meets_other(d, s->z, c, R, d->comp[i]);
            mpc_set_prec(root->z, mpc_get_prec(c));
            mpc_set(root->z, c, MPC_RNDNN);
            mpfr_set(root->radius, R, MPFR_RNDU);
            root->digits = disc_digits(root->z, root->radius);
            root->status = isolated ? FIV_ROOT_CLUSTER : FIV_ROOT_UNCERTIFIED;
        }
    }
    mpc_clear(c);
    mpfr_clears(R, S, t, (mpfr_ptr)0);
}

/* ---- driver ---- */

static void results_init(fiv_roots_t *out, long total)
{
    out->n = total;
    out->r = calloc((size_t)(total > 0 ? total : 1), sizeof(fiv_root_t));
    for (long i = 0; i < total; i++) {
        mpc_init2(out->r[i].z, 64);
        mpc_set_ui(out->r[i].z, 0, MPC_RNDNN);
        mpc_init2(out->r[i].approx, 64);
        mpc_set_ui(out->r[i].approx, 0, MPC_RNDNN);
        mpfr_init2(out->r[i].radius, 64);
        mpfr_set_zero(out->r[i].radius, 1);
        out->r[i].status = FIV_ROOT_OK;
        out->r[i].cluster_size = 1;
        out->r[i].digits = INFINITY;
        out->r[i].is_real = 1;
        out->r[i].cond = NAN;
    }
    out->prec_max = 53;
    out->iterations = 0;
    out->double_converged = 0;
}

int fiv_roots_solve(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    long n = ev->degree, total = n + ev->zero_roots + ev->known_roots;
    if (o->goal == FIV_GOAL_DIGITS && o->digits < 1)
        return fiv_err_set(err, FIV_EINPUT, "--digits must be at least 1");
    results_init(out, total);
    /* exact zero roots follow the iterated ones: radius 0, real (already so from results_init), all k
     * of them in the one point disc D(0, 0), reported as any multiple root is: a cluster of size k (ok
     * when simple); then the evaluator's known roots */
    for (long i = 0; i < ev->zero_roots; i++) {
        out->r[n + i].cluster_size = ev->zero_roots;
        out->r[n + i].status = ev->zero_roots > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
    }
    for (long i = 0; i < ev->known_roots; i++) {
        fiv_root_t *r = &out->r[n + ev->zero_roots + i];
        mpc_set_prec(r->z, (mpfr_prec_t)((double)o->digits * LOG2_10) + 64);
        ev->known_root(ev->ctx, i, r->z, r->radius, &r->cluster_size);
        mpc_set_prec(r->approx, mpc_get_prec(r->z));
        mpc_set(r->approx, r->z, MPC_RNDNN);
        r->digits = disc_digits(r->z, r->radius);
        r->is_real = mpfr_zero_p(mpc_imagref(r->z)) != 0;
        r->status = r->cluster_size > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
        if (o->goal == FIV_GOAL_DIGITS && r->digits < (double)o->digits) r->status = FIV_ROOT_UNCERTIFIED;
    }
    if (n == 0) return FIV_OK;
    mpfr_prec_t cap = fiv_roots_prec_cap(o, n);

    double *log2c = malloc(sizeof(double) * (size_t)(n + 1));
    double *lr = malloc(sizeof(double) * (size_t)n), *ang = malloc(sizeof(double) * (size_t)n);
    ev->log2_coeffs(ev->ctx, log2c);
    fiv_start_points(lr, ang, log2c, n);
    int in_range = 1;
    for (long i = 0; i < n; i++)
        if (fabs(lr[i]) > 1000) in_range = 0;

    state_t s;
    state_init(&s, n, 64);
    int have_double = 0;
    if (o->start) {
        if (o->start_n != n) {
            free(log2c), free(lr), free(ang);
            state_clear(&s);
            return fiv_err_set(err, FIV_EINPUT, "%ld approximations given for %ld roots", o->start_n, n);
        }
        for (long i = 0; i < n; i++) {
            mpc_set_prec(s.z[i], mpc_get_prec(o->start[i]));
            mpc_set(s.z[i], o->start[i], MPC_RNDNN);
        }
        have_double = 1;
    } else if (in_range) {
        double complex *zd = malloc(sizeof(double complex) * (size_t)n);
        for (long i = 0; i < n; i++) zd[i] = exp2(lr[i]) * cos(ang[i]) + I * (exp2(lr[i]) * sin(ang[i]));
        long sweeps = o->max_iter ? o->max_iter : 200 + n;
        have_double = double_stage(zd, n, ev, sweeps, &out->iterations, &out->double_converged) == 0;
        if (have_double)
            for (long i = 0; i < n; i++) mpc_set_dc(s.z[i], zd[i], MPC_RNDNN);
        free(zd);
    }
    if (!have_double) { /* start points straight into MPFR: their moduli may be far beyond double */
        mpfr_t m;
        mpfr_init2(m, 64);
        for (long i = 0; i < n; i++) {
            mpfr_set_d(m, lr[i], MPFR_RNDN);
            mpfr_exp2(m, m, MPFR_RNDN);
            mpfr_mul_d(mpc_realref(s.z[i]), m, cos(ang[i]), MPFR_RNDN);
            mpfr_mul_d(mpc_imagref(s.z[i]), m, sin(ang[i]), MPFR_RNDN);
        }
        mpfr_clear(m);
    }
    free(log2c);
    free(lr);
    free(ang);

    int rc = FIV_OK;
    /* double only: the double approximations as they stand, their discs computed at 128 bits */
    mpfr_prec_t prec = o->double_only ? 128 : 64;
    if (o->no_iterate) prec = o->start_prec ? o->start_prec : 128;
    else if (!o->double_only && have_double) {
        prec = first_prec(&s, ev, o, err, &rc);
        if (prec > cap) prec = cap;
    }
    if (ev->is_real && !o->no_iterate && !o->double_only) pair_conjugates(&s);
    fiv_discs_t d;
    fiv_discs_init(&d, n);
    mpfr_t lead;
    mpfr_init2(lead, 64);
    while (rc == FIV_OK) {
        state_set_prec(&s, prec);
        rc = ev->prepare(ev->ctx, prec, err);
        if (rc) break;
        long sweeps = o->max_iter ? o->max_iter : (have_double || s.iterations ? 60 : 400 + 4 * n);
        if (o->double_only || o->no_iterate) sweeps = 0; /* judged as they stand */
        mp_sweeps(&s, ev, sweeps);
        ev->lead_lower(ev->ctx, lead);
        fiv_discs_compute(&d, s.z, s.ub, lead);
        long left = judge(&s, &d, o);
        if (left == 0 || o->double_only || o->no_iterate || prec >= cap) break;
        mpfr_prec_t next = next_prec(&s, &d, o);
        prec = next > cap ? cap : next;
        release_stuck_reals(&s); /* moves approximations: only between levels, never after the last discs */
    }
    if (rc == FIV_OK) {
        out->prec_max = s.prec;
        out->iterations += s.iterations;
        fill_results(out, &s, &d, ev, o);
    }
    mpfr_clear(lead);
    fiv_discs_clear(&d);
    state_clear(&s);
    return rc;
}

void fiv_roots_clear(fiv_roots_t *r)
{
    for (long i = 0; i < r->n; i++) {
        mpc_clear(r->r[i].z);
        mpc_clear(r->r[i].approx);
        mpfr_clear(r->r[i].radius);
    }
    free(r->r);
    r->r = NULL;
    r->n = 0;
}

static int cmp_root(const void *a, const void *b)
{
    const fiv_root_t *x = a, *y = b;
    int c = mpfr_cmp(mpc_imagref(x->z), mpc_imagref(y->z));
    if (c) return c;
    return mpfr_cmp(mpc_realref(x->z), mpc_realref(y->z));
}

void fiv_roots_sort(fiv_roots_t *r) { qsort(r->r, (size_t)r->n, sizeof(fiv_root_t), cmp_root); }
