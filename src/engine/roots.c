/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Aberth engine's driver: start points, the double stage, the floating-point certified tier, then
 * multiprecision stages that raise the precision only for the roots not yet certified (approximations
 * reused), with inclusion discs, clusters and real roots decided after each stage. Finding and
 * validating are separate entry points (fiv_roots_find, fiv_roots_validate) over the same pieces. */
#include "fiv/roots.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "roots_state.h"

/* ---- the multiprecision levels ---- */

/* The clusters left after a level's sweeps (roots_cluster.c), in rounds: each places its
 * components on m-gons that would certify them or that this precision resolves, or, where a
 * component has structure this precision resolves (a root at 1e-6 from a cluster at 1e-9, as
 * spiral20's nest), just outside that structure or on rings at each of its scales; the roots so
 * placed through the secular restarts (fiv_secular_clusters), then a few sweeps, the discs, the
 * judgement; until a round changes nothing (a nest deeper than this precision shows takes a round
 * per scale it then shows). An m-gon already placed for a higher precision is left as it is, in the
 * first round too: this precision has nothing new to show it, and a restart could only read the edge
 * of what it resolves as structure (kir1_40 at 320 bits: two of its 40-fold roots then called broken
 * and swept, 33 sweeps of 123 roots). *want: the precision the clusters ask for. */
static long count_components(const fiv_discs_t *d, long n)
{
    long c = 0;
    for (long i = 0; i < n; i++) c += d->comp[i] == i;
    return c;
}

static int cluster_step(const fiv_stage_t *st, const mpfr_t lead, long sweeps, long *left, mpfr_prec_t *want)
{
    fiv_state_t *s = st->s;
    fiv_discs_t *d = st->d;
    long comps = count_components(d, s->n);
    for (long round = 0; round <= 2 * s->n && *left > 0; round++) {
        int rc = fiv_cluster_restart(st, 1, 0);
        long placed = s->placed;
        if (s->want > *want) *want = s->want;
        if (!rc && placed) rc = fiv_secular_clusters(st);
        if (!rc && placed) rc = fiv_mp_sweeps(st, sweeps, 0);
        if (!rc && placed) rc = fiv_mp_evaluate_stale(st);
        if (!rc && placed && (rc = fiv_discs_compute(d, s->z, s->ub, lead)))
            fiv_stage_fail(st, rc, "computing discs after a cluster restart");
        if (rc) return rc;
        if (!placed) break;
        long was_left = *left, was_comps = comps;
        *left = fiv_judge(s, d, st->o);
        comps = count_components(d, s->n);
        if (*left == was_left && comps == was_comps) break;
    }
    /* m-gons resolved at the goal's radius that did not certify hold roots close but distinct:
     * Aberth separates them from there, at this precision (structure that stopped yielding to
     * restarts waits for the next precision, where it is looked at afresh) */
    long back = 0;
    for (long i = 0; i < s->n; i++)
        if (s->cluster[i] > 0 && !s->final[i] && s->gon_want[i] <= s->prec) s->cluster[i] = -1, back++;
    if (!back) return FIV_OK;
    int rc = fiv_secular_clusters(st);
    if (!rc) rc = fiv_mp_sweeps(st, sweeps, 0);
    if (!rc && (rc = fiv_discs_compute(d, s->z, s->ub, lead))) fiv_stage_fail(st, rc, "computing discs");
    if (rc) return rc;
    *left = fiv_judge(s, d, st->o);
    return FIV_OK;
}

/* The cap raised to a cluster's predicted need (a 40-fold root to 100 digits: about 13300 bits),
 * up to the hard limit. */
static mpfr_prec_t raised_cap(mpfr_prec_t cap, mpfr_prec_t want, mpfr_prec_t hard)
{
    return want <= cap ? cap : want < hard ? want : hard;
}

/* The tiers' sweeps and precisions, named once. Sweeps without fewer roots moving before a level's
 * sweeps are cut (fiv_mp_sweeps): */
#define STALL_SWEEPS 8
/* Double stage sweeps at most, for n roots: */
#define DOUBLE_SWEEPS(n) (200 + (n))
/* Sweeps of a multiprecision level: each level after the first, and the first from approximations
 * that a double stage or an earlier iteration left close; from start points only (far from the roots,
 * beyond double's range), the first level converges from afar, linearly at first: */
#define LEVEL_SWEEPS 60
#define FIRST_LEVEL_SWEEPS_FROM_AFAR(n) (400 + 4 * (n))
/* The first level's precision before its prediction (fiv_mp_first_prec), and that of the discs of
 * double approximations judged as they stand (double_only without the floating-point tier, and
 * validation at precision 0 where that tier cannot run): */
#define FIRST_LEVEL_BITS 64
#define AS_THEY_STAND_BITS 128

/* A root not final that no restart placed and that the law does not hold still: sweeps owe it. */
static int left_unplaced(const fiv_state_t *s)
{
    for (long i = 0; i < s->n; i++)
        if (!s->final[i] && !s->slave[i] && s->cluster[i] <= 0 && s->law_held[i] != s->prec) return 1;
    return 0;
}

/* A level's sweeps, discs and judgement, in up to two passes (sweeps cut where they stall, the
 * clusters restarted; then the roots no restart took swept on to the end); *left the roots left,
 * *want the precision the clusters ask for. */
static int level_passes(const fiv_stage_t *st, mpfr_t lead, long sweeps, int iterate, long *left, mpfr_prec_t *want)
{
    fiv_state_t *s = st->s;
    const fiv_roots_opts_t *o = st->o;
    int rc = FIV_OK;
    for (int pass = 0; pass < 2; pass++) {
        if ((rc = fiv_mp_sweeps(st, sweeps, pass == 0 && !o->max_iter ? STALL_SWEEPS : 0))) return rc;
        int stalled = s->stalled; /* the cluster step's own sweeps do not count */
        st->ev->lead_lower(st->ev->ctx, lead);
        if ((rc = fiv_discs_compute(st->d, s->z, s->ub, lead))) return fiv_stage_fail(st, rc, "computing discs");
        *left = fiv_judge(s, st->d, o);
        if (*left > 0 && iterate && (rc = cluster_step(st, lead, sweeps, left, want))) return rc;
        if (!stalled || !left_unplaced(s)) break;
    }
    return FIV_OK;
}

/* Levels from prec up to the cap, each with its sweeps, discs and judgement; st->d holds the last discs. */
static int mp_levels(const fiv_stage_t *st, mpfr_prec_t prec, long sweeps_first, int iterate)
{
    fiv_state_t *s = st->s;
    const fiv_eval_t *ev = st->ev;
    const fiv_roots_opts_t *o = st->o;
    mpfr_prec_t cap = fiv_roots_prec_cap(o, s->n), hard = o->max_prec ? o->max_prec : FIV_PREC_HARD_CAP;
    mpfr_t lead;
    mpfr_init2(lead, 64);
    int rc = FIV_OK;
    for (int level = 0;; level++) {
        fiv_state_raise_prec(s, prec);
        if ((rc = ev->prepare(ev->ctx, prec, st->err))) break;
        long sweeps = !iterate ? 0 : o->max_iter ? o->max_iter : level == 0 ? sweeps_first : LEVEL_SWEEPS;
        /* a cluster whose disc met the goal at the last precision is looked at again at this one by a
         * restart first (its centre by the Taylor coefficients, the law checked as deep as this
         * precision resolves), not by sweeps, which converge only linearly on a multiple root; roots
         * the law shows apart are handed back to the sweeps */
        mpfr_prec_t want = 0;
        if (level > 0 && iterate) {
            if ((rc = fiv_cluster_restart(st, 0, 1))) break;
            cap = raised_cap(cap, s->want, hard);
            want = s->want;
        }
        /* sweeps cut where they stall, and the clusters restarted; roots that no restart took (a ring of
         * distinct roots this precision resolves takes some twenty sweeps before Aberth separates
         * it) are swept on to the end, and looked at again */
        long left = 0;
        if ((rc = level_passes(st, lead, sweeps, iterate, &left, &want))) break;
        cap = raised_cap(cap, want, hard);
        if (left == 0 || !iterate || prec >= cap) break;
        mpfr_prec_t next = fiv_mp_next_prec(s, st->d, o);
        if (want > next) next = want;
        if (next <= prec) next = 2 * prec;
        prec = next > cap ? cap : next;
        fiv_mp_release_stuck_reals(s); /* moves approximations: only between levels, never after the last discs */
    }
    mpfr_clear(lead);
    return rc;
}

/* ---- find ---- */

/* The double stage from zd (n points in double's range); on success its approximations into s. */
static void double_stage_into(fiv_state_t *s, double complex *zd, fiv_roots_t *out, const fiv_eval_t *ev,
                              const fiv_roots_opts_t *o, int *have_double)
{
    long n = s->n, sweeps = o->max_iter ? o->max_iter : DOUBLE_SWEEPS(n);
    *have_double = fiv_double_stage(zd, n, ev, sweeps, o->threads, &out->iterations, &out->double_converged) == 0;
    if (*have_double)
        for (long i = 0; i < n; i++) mpc_set_dc(s->z[i], zd[i], MPC_RNDNN);
}

/* The caller's approximations (continuation from a neighbouring model, say) into s. Coincident ones are
 * moved apart first: Aberth's correction is singular where two points meet, and a previous result's
 * cluster rows share one centre. They then go through the double stage like the evaluator's own start
 * points (a few sweeps from close approximations) when every one is within double's range. */
static int caller_start(fiv_state_t *s, fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                        int *have_double, fiv_err_t *err)
{
    long n = s->n;
    for (long i = 0; i < n; i++) {
        mpc_set_prec(s->z[i], fiv_mpc_prec(o->start[i]));
        mpc_set(s->z[i], o->start[i], MPC_RNDNN);
    }
    double complex *zd = malloc(sizeof(double complex) * (size_t)n);
    if (!zd) return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    int in_range = 1;
    for (long i = 0; i < n && in_range; i++) {
        zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
        in_range = fiv_in_double_range(zd[i]);
    }
    long moved = 0;
    for (long i = 0; i < n && in_range; i++)
        for (long j = 0; j < i; j++) {
            double scale = fmax(cabs(zd[j]), 0x1p-900);
            if (cabs(zd[i] - zd[j]) > 0x1p-30 * scale) continue;
            /* onto a small circle about the shared point, each at its own angle */
            double th = 0.7 + 2.39996 * (double)++moved;
            zd[i] = zd[j] + 0x1p-20 * scale * CMPLX(cos(th), sin(th));
            mpc_set_dc(s->z[i], zd[i], MPC_RNDNN);
            j = -1; /* look again from the first: the new point may meet another */
        }
    *have_double = 0;
    if (in_range) double_stage_into(s, zd, out, ev, o, have_double);
    free(zd);
    return FIV_OK;
}

/* Start points (the evaluator's, or the caller's) into s, through the double stage where it can run. */
static int start(fiv_state_t *s, fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, int *have_double,
                 fiv_err_t *err)
{
    long n = s->n;
    *have_double = 0;
    if (o->start) {
        if (o->start_n != n) return fiv_err_set(err, FIV_EINPUT, "%ld approximations given for %ld roots", o->start_n, n);
        return caller_start(s, out, ev, o, have_double, err);
    }
    double *lr = malloc(sizeof(double) * (size_t)n), *ang = malloc(sizeof(double) * (size_t)n);
    double complex *zd = malloc(sizeof(double complex) * (size_t)n);
    int rc = !lr || !ang || !zd ? FIV_ENOMEM : ev->start_points(ev->ctx, lr, ang);
    if (rc) {
        free(lr), free(ang), free(zd);
        return fiv_err_set(err, rc, "out of memory choosing start points");
    }
    int in_range = 1;
    for (long i = 0; i < n; i++)
        if (fabs(lr[i]) > 1000) in_range = 0;
    if (in_range) {
        for (long i = 0; i < n; i++) zd[i] = CMPLX(exp2(lr[i]) * cos(ang[i]), exp2(lr[i]) * sin(ang[i]));
        double_stage_into(s, zd, out, ev, o, have_double);
    }
    if (!*have_double) { /* start points straight into MPFR: their moduli may be far beyond double */
        mpfr_t m;
        mpfr_init2(m, 64);
        for (long i = 0; i < n; i++) {
            mpfr_set_d(m, lr[i], MPFR_RNDN);
            mpfr_exp2(m, m, MPFR_RNDN);
            mpfr_mul_d(mpc_realref(s->z[i]), m, cos(ang[i]), MPFR_RNDN);
            mpfr_mul_d(mpc_imagref(s->z[i]), m, sin(ang[i]), MPFR_RNDN);
        }
        mpfr_clear(m);
    }
    free(lr), free(ang), free(zd);
    return FIV_OK;
}

/* The iteration's state and its discs for n roots; on failure out is cleared and the error set. */
static int state_and_discs(fiv_state_t *s, fiv_discs_t *d, long n, fiv_roots_t *out, fiv_err_t *err)
{
    if (fiv_state_init(s, n, 64)) {
        fiv_roots_clear(out);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    }
    if (fiv_discs_init(d, n)) {
        fiv_state_clear(s);
        fiv_roots_clear(out);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    }
    return FIV_OK;
}

int fiv_roots_find(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    int rc = fiv_results_begin(out, ev, o, err);
    long n = ev->degree;
    if (rc || n == 0) return rc;
    fiv_state_t s;
    fiv_discs_t d;
    if ((rc = state_and_discs(&s, &d, n, out, err))) return rc;
    const fiv_stage_t st = {&s, &d, ev, o, err};
    int have_double = 0;
    rc = start(&s, out, ev, o, &have_double, err);
    /* conjugate pairs, iterated once each; not for double_only, whose approximations are the result */
    if (!rc && ev->is_real && !o->double_only && (rc = fiv_state_pair_conjugates(&s)))
        fiv_stage_fail(&st, rc, "pairing conjugates (%ld roots)", n);
    s.left = n;
    if (!rc && have_double && !o->no_fp_tier && !(rc = fiv_fp_stage(&st, !o->double_only)) && s.fp_done) {
        out->prec_max = o->double_only ? 53 : 106;
        out->fp_certified = n - s.left;
    }
    if (!rc && (!s.fp_done || (s.left > 0 && !o->double_only))) {
        /* double only without the tier: the double approximations as they stand */
        mpfr_prec_t prec = o->double_only ? AS_THEY_STAND_BITS : FIRST_LEVEL_BITS;
        if (!o->double_only && have_double && s.fp_done) rc = fiv_secular_refine(&st);
        if (!rc && !o->double_only && have_double && !(rc = fiv_mp_first_prec(&st, &prec))) {
            mpfr_prec_t cap = fiv_roots_prec_cap(o, n);
            if (prec > cap) prec = cap;
        }
        long first_sweeps = have_double || s.iterations ? LEVEL_SWEEPS : FIRST_LEVEL_SWEEPS_FROM_AFAR(n);
        if (!rc) rc = mp_levels(&st, prec, first_sweeps, !o->double_only);
        if (!rc) out->prec_max = s.prec;
    }
    if (!rc) {
        out->iterations += s.iterations;
        fiv_results_fill(out, &s, &d, ev, o);
    }
    fiv_discs_clear(&d);
    fiv_state_clear(&s);
    if (rc) fiv_roots_clear(out);
    return rc;
}

/* ---- validate ---- */

int fiv_roots_validate(fiv_roots_t *out, const fiv_eval_t *ev, mpc_t *z, long n, mpfr_prec_t prec,
                       const fiv_roots_opts_t *o, fiv_err_t *err)
{
    if (n != ev->degree) return fiv_err_set(err, FIV_EINPUT, "%ld approximations given for %ld roots", n, ev->degree);
    int rc = fiv_results_begin(out, ev, o, err);
    if (rc || n == 0) return rc;
    fiv_state_t s;
    fiv_discs_t d;
    if ((rc = state_and_discs(&s, &d, n, out, err))) return rc;
    const fiv_stage_t st = {&s, &d, ev, o, err};
    for (long i = 0; i < n; i++) {
        mpc_set_prec(s.z[i], fiv_mpc_prec(z[i]));
        mpc_set(s.z[i], z[i], MPC_RNDNN);
    }
    if (prec == 0 && !o->no_fp_tier) rc = fiv_fp_stage(&st, 0);
    if (!rc && s.fp_done) out->prec_max = 106;
    if (!rc && !s.fp_done) {
        rc = mp_levels(&st, prec ? prec : AS_THEY_STAND_BITS, 0, 0);
        if (!rc) out->prec_max = s.prec;
    }
    if (!rc) fiv_results_fill(out, &s, &d, ev, o);
    fiv_discs_clear(&d);
    fiv_state_clear(&s);
    if (rc) fiv_roots_clear(out);
    return rc;
}
