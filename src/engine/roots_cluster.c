/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cluster restarts (roots_state.h): a component of k >= 2 discs whose roots are not yet certified
 * is treated as what it looks like, k roots close together (a multiple root, or roots closer than
 * the working precision resolves). Aberth converges only linearly there, so instead of sweeping:
 *  - its centre c: the centroid of the k approximations (far better conditioned than any one of
 *    them), refined by Schroeder's step c -= k p(c) / p'(c) while that helps;
 *  - near the cluster p(z) ~ A |z - c|^m: m and A from probes inward from the component's radius
 *    (the component may be an m-fold root with k - m simple roots beside it, as Kirrinnis' are);
 *  - the m approximations nearest c placed on a circle around it at the radius that would certify the
 *    digits asked, rho_goal = 10^-d |c| / (2 (1 + n/m)) (a regular m-gon's Weierstrass discs have
 *    radius about (n/m) rho, so the cluster's disc is about (1 + n/m) rho), or, when this precision
 *    cannot resolve p that close, at the radius it can resolve, rho_res = (4 err / A)^(1/m);
 *  - the precision that would resolve rho_goal predicted from those two radii, for the next level;
 *  - but only where the law holds all the way in to that circle: probes every few bits find where
 *    it breaks (roots close but distinct look m-fold from outside); there the structure is what
 *    this precision resolves, and the m-gon goes just outside it, for a few sweeps and another look;
 *    where the law for fewer roots holds again below the break and breaks further in, the cluster is
 *    a nest (spiral20's), and each level's outer roots go on a ring at its own break, down to the
 *    innermost, so that every scale starts at its own radius (the secular restarts then take the
 *    rings, roots_secular_state.c).
 * The certificate is untouched by all this: placed points are approximations like any other, every
 * one is evaluated, and the discs decide. When the circle's values are resolved but its discs do not
 * make one isolated component (roots close but distinct, further apart than rho), the cluster goes
 * back to Aberth sweeps, which separate such roots from exactly this kind of start. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "roots_state.h"

/* the most rings of a nest placed at once */
#define NEST_RINGS 16

typedef struct {
    mpc_t c, p, dp, t, c0, cn; /* cn: the next level's centre while a nest's candidates are tried */
    mpc_t ring_c[NEST_RINGS]; /* a nest's rings (restart_one): centre, roots, log2 radius */
    long ring_k[NEST_RINGS];
    double ring_r[NEST_RINGS];
    mpfr_t err, a, b;
    int outward_ok; /* local_law may take its probes one step outward (first sight only) */
    int outward;    /* ... and the last call did */
} work_t;

static void work_init(work_t *w, mpfr_prec_t prec)
{
    mpc_init2(w->c, prec);
    mpc_init2(w->p, prec);
    mpc_init2(w->dp, prec);
    mpc_init2(w->t, prec);
    mpc_init2(w->c0, prec);
    mpc_init2(w->cn, prec);
    for (int q = 0; q < NEST_RINGS; q++) mpc_init2(w->ring_c[q], prec);
    mpfr_inits2(64, w->err, w->a, w->b, (mpfr_ptr)0);
    w->outward_ok = w->outward = 0;
}

static void work_clear(work_t *w)
{
    mpc_clear(w->c);
    mpc_clear(w->p);
    mpc_clear(w->dp);
    mpc_clear(w->t);
    mpc_clear(w->c0);
    mpc_clear(w->cn);
    for (int q = 0; q < NEST_RINGS; q++) mpc_clear(w->ring_c[q]);
    mpfr_clears(w->err, w->a, w->b, (mpfr_ptr)0);
}

/* The centre of an m-fold cluster as the root of t_{m-1} = p^(m-1) / (m-1)! near c, by Newton's step
 * c -= t_{m-1} / (m t_m) (its derivative), a few while they shrink: a simple root, well conditioned,
 * where p itself is flat to the noise level over a disc (err / A)^(1/m) wide. Returns 0 with *done 0
 * when the evaluator has no Taylor coefficients. */
static int centre_by_taylor(work_t *w, const fiv_eval_t *ev, long m, double log2R, int *done)
{
    *done = 0;
    if (!ev->taylor_mp) return FIV_OK;
    double last = INFINITY;
    for (int it = 0; it < 10; it++) {
        int rc = ev->taylor_mp(ev->ctx, w->c, m - 1, w->p, w->dp);
        if (rc) return rc;
        if (mpc_cmp_si_si(w->dp, 0, 0) == 0) break;
        mpc_mul_ui(w->dp, w->dp, (unsigned long)m, MPC_RNDNN);
        mpc_div(w->t, w->p, w->dp, MPC_RNDNN);
        double step = fiv_log2_abs_c(w->t);
        if (!(step < last) || step > log2R) break; /* no longer converging, or out of the cluster */
        mpc_sub(w->c, w->c, w->t, MPC_RNDNN);
        last = step;
        if (step < fiv_log2_abs_c(w->c) - (double)mpc_get_prec(w->c) + 4) break; /* at the precision */
    }
    *done = 1;
    return FIV_OK;
}

/* The centre for multiplicity m: by the Taylor coefficients when the evaluator has them, else by
 * Schroeder's step. *exact 1 for the first (the centre is then far more accurate than p resolves). */
static int refine_centre(work_t *w, const fiv_eval_t *ev, long k, double log2R);
static int centre(work_t *w, const fiv_eval_t *ev, long m, double log2R, int *exact)
{
    int rc = centre_by_taylor(w, ev, m, log2R, exact);
    if (!rc && !*exact) rc = refine_centre(w, ev, m, log2R);
    return rc;
}

/* Schroeder's step for a k-fold root from c: a few, while p(c) is resolved and the steps shrink and
 * stay inside the cluster's radius R (log2). */
static int refine_centre(work_t *w, const fiv_eval_t *ev, long k, double log2R)
{
    double last = INFINITY;
    for (int it = 0; it < 8; it++) {
        int rc = ev->eval_mp(ev->ctx, w->c, w->p, w->dp, w->err);
        if (rc) return rc;
        mpc_abs(w->a, w->p, MPFR_RNDN);
        if (mpfr_cmp(w->a, w->err) <= 0 || mpc_cmp_si_si(w->dp, 0, 0) == 0) break; /* at the noise level */
        mpc_div(w->t, w->p, w->dp, MPC_RNDNN);
        mpc_mul_ui(w->t, w->t, (unsigned long)k, MPC_RNDNN);
        double step = fiv_log2_abs_c(w->t);
        if (!(step < last - 0.5) || step > log2R) break; /* not converging, or out of the cluster */
        last = step;
        mpc_sub(w->c, w->c, w->t, MPC_RNDNN);
    }
    return FIV_OK;
}

/* One probe at z = c + r (1 + 0.3 i), r = 2^log2r (off the axes: a real polynomial's symmetric
 * points sit on them): *log2p = log2 |p(z)|, *log2err = log2 of its evaluation error; returns log2
 * |z - c|. */
static double probe(work_t *w, const fiv_eval_t *ev, double log2r, double *log2p, double *log2err, int *rc)
{
    double whole = floor(log2r); /* 2^log2r as 2^whole 2^frac: MPFR's exp2 costs far more */
    mpfr_set_d(w->a, exp2(log2r - whole), MPFR_RNDN);
    mpfr_mul_2si(w->a, w->a, (long)whole, MPFR_RNDN);
    mpc_set(w->t, w->c, MPC_RNDNN);
    mpfr_add(mpc_realref(w->t), mpc_realref(w->t), w->a, MPFR_RNDN);
    mpfr_mul_d(w->a, w->a, 0.3, MPFR_RNDN);
    mpfr_add(mpc_imagref(w->t), mpc_imagref(w->t), w->a, MPFR_RNDN);
    *rc = fiv_eval_value(ev, w->t, w->p, w->dp, w->err);
    *log2p = fiv_log2_abs_c(w->p);
    *log2err = fiv_log2_abs(w->err);
    return log2r + log2(1.0440306508910550); /* |1 + 0.3 i| */
}

/* The cluster's local law p(z) ~ A |z - c|^m: probes at z = c + rho for rho = R, R/8 (R = 2^log2R);
 * the slope of log |p| against log rho gives m (rounded, within 1..k: a k-component may be an m-fold
 * root with k - m simple roots nearby) and the inner probe log2 A. The outermost probes inside the
 * cluster's scale are the ones to ask: further in, an error in the centre flattens the slope.
 * *log2err receives log2 of the evaluation error at the inner probe. When R/8 is below the noise the
 * pair is 8R and R instead. Returns 0 when two probes are not resolved (|p| > 4 err: nothing learnt). */
static int local_law(work_t *w, const fiv_eval_t *ev, long k, double log2R, long *m, double *log2A, double *log2err,
                     double *log2probe, int *rc)
{
    double lr[2] = {0, 0}, lp[2] = {0, 0};
    int got = 0;
    for (int q = 0; q < 2; q++) {
        double v, e, r = probe(w, ev, log2R - 3.0 * q, &v, &e, rc);
        if (*rc) return 0;
        if (!(v > e + 2)) break;
        lr[0] = lr[1], lp[0] = lp[1];
        lr[1] = r, lp[1] = v;
        *log2err = e;
        got++;
    }
    w->outward = 0;
    if (got == 1 && w->outward_ok) {
        /* the inner probe at the noise (a cluster whose discs are still about its noise radius, as a
         * multiple root's are at first sight): the pair one step further out, while that stays small
         * against the centre's modulus (far from the other roots, as the component's guard asks) */
        mpc_abs(w->b, w->c, MPFR_RNDN);
        if (!(log2R + 3.0 < fiv_log2_abs(w->b) - 3)) return 0;
        double e, v, r = probe(w, ev, log2R + 3.0, &v, &e, rc);
        if (*rc || !(v > e + 2)) return 0;
        lr[0] = r, lp[0] = v;
        got = 2;
        w->outward = 1;
    }
    if (got < 2) return 0;
    double slope = (lp[0] - lp[1]) / (lr[0] - lr[1]);
    long mm = lround(slope);
    *m = mm < 1 ? 1 : mm > k ? k : mm;
    *log2A = lp[1] - (double)*m * lr[1];
    *log2probe = lr[1];
    return 1;
}

/* How far in from the probe radius `from` (log2) the law A |z - c|^m holds, towards `to`: probes
 * 6 bits in, then at steps that double while the law holds (a root at distance delta from c bends
 * |p| by about a bit at r ~ delta / 2, and by more the further in, so a long step past it still sees
 * the break: Kirrinnis' simple root 2^-12 from a 40-fold one), and at `to`, each one's A against the
 * last one's; the break then narrowed to under half a bit by bisection. A law that holds all the way
 * (a multiple root) costs a few probes, not one every 6 bits. Returns the innermost radius where it
 * held; *broke 1 when it failed at a resolved probe (p unresolved is the precision's limit, not a
 * break). */
#define LAW_STEP 6.0
#define LAW_TOL 0.75
static double law_depth(work_t *w, const fiv_eval_t *ev, long m, double from, double to, double log2A, int *broke,
                        int *rc)
{
    *broke = 0;
    *rc = FIV_OK;
    double held = from, v, e, step = LAW_STEP, at = from;
    /* the probe radius already at or inside `to` (the radius this precision resolves lies outside
     * it): nothing between to look at, and a probe out at `to` would sit at the noise */
    if (!(from > to)) return from;
    for (double r = from - step;; step *= 2, r = held - step) {
        if (r < to) r = to;
        double rr = probe(w, ev, r, &v, &e, rc);
        if (*rc || !(v > e + 2)) return held;
        double A = v - (double)m * rr;
        if (fabs(A - log2A) > LAW_TOL) {
            *broke = 1;
            at = r;
            break;
        }
        log2A = A;
        held = rr;
        if (r <= to) return held;
    }
    /* the break between the last probe that held and the one that did not (never below it: inside,
     * p may be unresolved, which bisection would read as the law holding) */
    for (double lo = at, hi = held; hi - lo > LAW_STEP / 16;) {
        double mid = (lo + hi) / 2, rr = probe(w, ev, mid, &v, &e, rc);
        if (*rc) return held;
        if (v > e + 2 && fabs(v - (double)m * rr - log2A) > LAW_TOL) lo = mid;
        else hi = held = mid;
    }
    return held;
}

/* The centroid of the members (of those on the last m-gon when m > 0): far better conditioned
 * than any one of them. Returns how many it took. */
static long centroid(work_t *w, const fiv_state_t *s, const long *mem, long k, long m)
{
    long known = 0;
    mpc_set_ui(w->c, 0, MPC_RNDNN);
    for (long j = 0; j < k; j++)
        if (!m || s->cluster[mem[j]] == m) mpc_add(w->c, w->c, s->z[mem[j]], MPC_RNDNN), known++;
    mpc_div_ui(w->c, w->c, (unsigned long)known, MPC_RNDNN);
    return known;
}

/* log2 of the circle's radius that certifies the digits asked, rho_goal = 10^-d |c| / (2 (1 + n/m))
 * (a regular m-gon's Weierstrass discs have radius about (n/m) rho). */
static double goal_radius(double log2c, double digits, long n, long m)
{
    return log2c - digits * FIV_LOG2_10 - 1 - log2(1 + (double)n / (double)m);
}

/* log2 of the radius this precision resolves, (4 err / A)^(1/m), doubled; from a centre found by p
 * alone (no better than that radius) the m-gon must be m times wider to stay round. */
static double resolved_radius(double log2err, double log2A, long m, int exact)
{
    return (2 + log2err - log2A) / (double)m + (exact ? 1 : log2((double)m) + 1);
}

/* The roots idx[0..cnt) on a circle of radius 2^log2r around c, the first at angle 2 pi phase / cnt
 * (not evaluated yet). */
static void place_ring(fiv_state_t *s, const long *idx, long cnt, double log2r, const mpc_t c, double phase, mpfr_t r)
{
    mpfr_set_d(r, log2r, MPFR_RNDN);
    mpfr_exp2(r, r, MPFR_RNDN);
    for (long j = 0; j < cnt; j++) {
        long i = idx[j];
        double th = FIV_TWO_PI * ((double)j + phase) / (double)cnt;
        mpfr_prec_t p = fiv_mpc_prec(s->z[i]) > s->prec ? fiv_mpc_prec(s->z[i]) : s->prec;
        mpc_set_prec(s->z[i], p);
        mpfr_mul_d(mpc_realref(s->z[i]), r, cos(th), MPFR_RNDN);
        mpfr_mul_d(mpc_imagref(s->z[i]), r, sin(th), MPFR_RNDN);
        mpc_add(s->z[i], s->z[i], c, MPC_RNDNN);
        s->fresh[i] = 0;
        s->at_noise[i] = 0;
    }
}

/* What a restart decides about one cluster, step by step (restart_one): its extent, its law and
 * centre, the circle it goes on, and a nest's rings. */
typedef struct {
    long k, n;              /* the members; the degree */
    long m;                 /* the multiplicity the law gives (0: none yet) */
    double digits;          /* the most digits a member asks */
    double log2R, log2gon;  /* the component's radius; the last m-gon's */
    int exact, outward;     /* the centre exact (centre()); the law seen only from outward probes */
    double log2err, log2A, log2probe; /* the local law A |z - c|^m, from the probe at 2^log2probe */
    double log2c, log2_goal, log2_res, log2rho; /* |c|; the goal's, the resolved and the chosen radius */
    int broke;              /* the law broke before the circle: structure inside */
    double held, depth_to;  /* how deep the law held, and how deep it was asked */
    long nrings;            /* a nest's rings (w->ring_*) */
} cluster_t;

/* The cluster's extent: the members a restart placed before, with their multiplicity (the m-gon of
 * the last level, whose centroid is that level's centre; else every member), the centroid, the
 * component's radius (the largest |z_i - c| + r_i), the last m-gon's radius, the digits asked. */
static void cluster_extent(cluster_t *cl, work_t *w, const fiv_state_t *s, const fiv_discs_t *d,
                           const fiv_roots_opts_t *o, const long *mem)
{
    long k = cl->k, m = 0;
    for (long j = 0; j < k && !m; j++) {
        long mj = s->cluster[mem[j]], cnt = 0;
        if (mj < 2) continue;
        for (long q = 0; q < k; q++) cnt += s->cluster[mem[q]] == mj;
        if (cnt == mj) m = mj;
    }
    centroid(w, s, mem, k, m);
    cl->m = m;
    cl->log2R = -INFINITY, cl->log2gon = -INFINITY, cl->digits = 0;
    for (long j = 0; j < k; j++) {
        fiv_dist_upper(w->a, s->z[mem[j]], w->c);
        if (m && s->cluster[mem[j]] == m) cl->log2gon = fiv_log2_abs(w->a);
        mpfr_add(w->a, w->a, d->radius[mem[j]], MPFR_RNDU);
        double l = fiv_log2_abs(w->a);
        if (l > cl->log2R) cl->log2R = l;
        if (fiv_want_digits(o, mem[j]) > cl->digits) cl->digits = fiv_want_digits(o, mem[j]);
    }
}

/* The cluster's law and centre. *go = 0 when it is no cluster to restart (left to the sweeps): one
 * spanning a whole circle of roots, as Kirrinnis' four are at first, is not small against its distance
 * from 0; or no law of multiplicity >= 2 holds. */
static int cluster_law(cluster_t *cl, work_t *w, const fiv_state_t *s, const fiv_eval_t *ev, const long *mem, int *go)
{
    long k = cl->k;
    int rc = FIV_OK;
    *go = 0;
    mpc_abs(w->b, w->c, MPFR_RNDN);
    if (!isfinite(cl->log2R) || cl->log2R > fiv_log2_abs(w->b) - 2) return FIV_OK;
    if (cl->m) { /* seen before: the centre refined at this precision, the law asked again just inside the
                  * last m-gon (now resolved far deeper), where a simple root beside the cluster no longer
                  * counts; when it fails there the cluster has structure inside that m-gon: afresh */
        if ((rc = centre(w, ev, cl->m, cl->log2R, &cl->exact))) return rc;
        long m0 = cl->m;
        int law = local_law(w, ev, k, cl->log2gon - 1, &cl->m, &cl->log2A, &cl->log2err, &cl->log2probe, &rc);
        if (rc) return rc;
        /* a new multiplicity (a simple root beside the cluster left the probes' range): Schroeder's
         * step for it first, as the centre for m0 sits between the roots of t_{m-1} */
        if (law && cl->m >= 2 && cl->m != m0 &&
            ((rc = refine_centre(w, ev, cl->m, cl->log2R)) || (rc = centre(w, ev, cl->m, cl->log2R, &cl->exact))))
            return rc;
        if (!law || cl->m < 2) cl->m = 0, centroid(w, s, mem, k, 0);
    }
    if (!cl->m) { /* first sight: the multiplicity from the local law, the centre for it */
        if ((rc = refine_centre(w, ev, k, cl->log2R))) return rc;
        w->outward_ok = 1;
        int law = local_law(w, ev, k, cl->log2R - 1, &cl->m, &cl->log2A, &cl->log2err, &cl->log2probe, &rc);
        w->outward_ok = 0;
        cl->outward = w->outward;
        if (!law || rc || cl->m < 2) return rc;
        if ((rc = centre(w, ev, cl->m, cl->log2R, &cl->exact))) return rc;
    }
    *go = 1;
    return FIV_OK;
}

/* The circle the m-gon goes on: the goal's radius or the radius this precision resolves, whichever is
 * larger; and how deep the law holds towards it. *go = 0 when there is none to aim at. */
static int cluster_circle(cluster_t *cl, work_t *w, const fiv_eval_t *ev, int *go)
{
    *go = 0;
    mpc_abs(w->b, w->c, MPFR_RNDN);
    cl->log2c = fiv_log2_abs(w->b);
    if (!isfinite(cl->log2c)) return FIV_OK; /* a cluster at 0 has no relative digits to aim at */
    cl->log2_goal = goal_radius(cl->log2c, cl->digits, cl->n, cl->m);
    cl->log2_res = resolved_radius(cl->log2err, cl->log2A, cl->m, cl->exact);
    /* a law seen only from outward probes (its discs at the noise) is a multiple root's or that of
     * roots closer than this precision resolves (1e20 + {0, 1, 2} at 160 bits): it only predicts the
     * precision, never certifies a cluster here, so that the next precision can still separate them */
    if (cl->outward && !(cl->log2_res > cl->log2_goal + 4)) return FIV_OK;
    cl->log2rho = cl->log2_goal > cl->log2_res ? cl->log2_goal : cl->log2_res;
    /* the law must hold all the way in to the circle: roots close but distinct (demi20's nineteen,
     * 1e-21 apart at 1000) look m-fold from outside, and an m-gon inside their spread converges to
     * nothing; and on below the goal as far as this precision resolves: roots closer than the goal
     * but apart by more than the precision's reach (1e20 + {0, 1, 2} at 320 bits) are structure
     * that Aberth separates, not an m-fold root */
    int rc = FIV_OK;
    cl->broke = 0;
    cl->depth_to = cl->log2_res + 1 < cl->log2rho ? cl->log2_res + 1 : cl->log2rho;
    cl->held = law_depth(w, ev, cl->m, cl->log2probe, cl->depth_to, cl->log2A, &cl->broke, &rc);
    if (rc) return rc;
    *go = 1;
    return FIV_OK;
}

/* Below a break at 2^hcur of the law for mcur roots (centre w->c0): the candidates m' for the root
 * inside, k - 1 (one simple root beside), mcur - 1, k - 2, mcur - 2, mcur - 3, then the slope `below`
 * just under the break (last: from an off-centre point it can mislead, as for Kirrinnis' roots at 640
 * bits). For each, the centre for m', the law below the break must give m' and hold from there in to
 * its own circle: *inner = 2, the innermost m'-gon (cl takes its law and circle); or hold over a
 * stretch and break again, the next level of a nest: *inner = 1, its multiplicity *mi, depth *hi and
 * centre w->cn; else *inner = 0. */
static int nest_candidates(cluster_t *cl, work_t *w, const fiv_eval_t *ev, long mcur, double hcur, long below,
                           int *inner, long *mi, double *hi)
{
    long k = cl->k;
    const long cand[] = {k - 1, mcur - 1, k - 2, mcur - 2, mcur - 3, below};
    const int ncand = (int)(sizeof cand / sizeof *cand);
    int rc = FIV_OK;
    *inner = 0;
    for (int q = 0; q < ncand && !*inner; q++) {
        long m2 = cand[q], m3 = 0, seen = 0;
        for (int u = 0; u < q; u++) seen |= cand[u] == m2;
        if (m2 < 2 || m2 >= k || (cl->nrings > 0 && m2 >= mcur) || seen) continue;
        int ex2 = 0, broke2 = 1;
        double A2, e2, p2;
        mpc_set(w->c, w->c0, MPC_RNDNN);
        /* Schroeder's step for m' first: from c0, between the m'-fold root and its neighbours, it heads
         * for the former, where Newton on t_{m'-1} (which also vanishes between them) then converges
         * to it */
        if ((rc = refine_centre(w, ev, m2, hcur)) || (rc = centre(w, ev, m2, hcur, &ex2))) return rc;
        if (!local_law(w, ev, k, hcur - 1.5, &m3, &A2, &e2, &p2, &rc) || rc) {
            if (rc) return rc;
            continue;
        }
        if (m3 != m2) {
            /* the law from this centre names another multiplicity: from a centre for m' it may see the
             * m'+1 that the centre for m'+1 missed (spiral20 at 896 bits), or the whole component
             * k-fold where the first law, off centre, said fewer (Kirrinnis' 40-fold root with its
             * simple root 2^-12 away, at 448 bits); that one from here, not yet certain (its centre
             * was for m') */
            if (m3 < 2 || m3 > k || m3 == mcur || (cl->nrings > 0 && m3 > mcur)) continue;
            m2 = m3, ex2 = 0;
        }
        double g2 = goal_radius(cl->log2c, cl->digits, cl->n, m2), r2 = resolved_radius(e2, A2, m2, ex2);
        double rho2 = g2 > r2 ? g2 : r2;
        double h2 = law_depth(w, ev, m2, p2, rho2, A2, &broke2, &rc);
        if (rc) return rc;
        if (!broke2) {
            cl->m = m2, cl->exact = ex2, cl->log2A = A2, cl->log2err = e2, cl->log2probe = p2;
            cl->log2_goal = g2, cl->log2_res = r2, cl->log2rho = rho2, cl->broke = 0, cl->held = hcur;
            *inner = 2;
        } else if (h2 < hcur - LAW_STEP / 2 && cl->nrings < NEST_RINGS) {
            mpc_set(w->cn, w->c, MPC_RNDNN), *mi = m2, *hi = h2, *inner = 1;
        }
    }
    return FIV_OK;
}

/* The law broke before the circle: an m'-fold root inside with the other roots at the break's
 * distance (Kirrinnis' 20-fold roots have a simple root each beside them), or, where the law for m'
 * holds over a stretch and breaks again (spiral20's nine scales, each 1e-6 inside the last), the next
 * level of a nest: its outer roots go on a ring at the break, and the same question is asked inside,
 * so that every level starts at its own scale. Without either, structure: the m-gon just outside
 * it, and Aberth takes it from there. */
static int cluster_nest(cluster_t *cl, work_t *w, const fiv_eval_t *ev)
{
    long mcur = cl->m;
    double hcur = cl->held;
    int rc = FIV_OK;
    for (;;) {
        mpc_set(w->c0, w->c, MPC_RNDNN);
        long below = 0, mi = 0;
        double Ab, eb, pb, hi = 0;
        if (!local_law(w, ev, cl->k, hcur - 1.5, &below, &Ab, &eb, &pb, &rc)) below = 0;
        if (rc) return rc;
        int inner;
        if ((rc = nest_candidates(cl, w, ev, mcur, hcur, below, &inner, &mi, &hi))) return rc;
        if (inner == 2) return FIV_OK;
        if (inner == 0) {
            mpc_set(w->c, w->c0, MPC_RNDNN);
            cl->m = mcur;
            cl->log2rho = hcur + 1;
            return FIV_OK;
        }
        /* this level's outer roots on a ring at its break, and inside at the next */
        long r = cl->nrings++;
        mpc_set_prec(w->ring_c[r], fiv_mpc_prec(w->c0));
        mpc_set(w->ring_c[r], w->c0, MPC_RNDNN);
        w->ring_k[r] = mcur - mi, w->ring_r[r] = hcur + 1;
        mpc_set(w->c, w->cn, MPC_RNDNN);
        mcur = mi, hcur = hi;
    }
}

/* The precision that would resolve rho_goal, with room; but the law is only known down to the radius
 * this precision resolves, and roots close but distinct may sit further in (mig1_500_1's ring of 31
 * at 2^-112 looks 31-fold down to 2^-62 at 1792 bits): the prediction reaches at most twice as deep
 * beyond that radius as the law was seen to hold (law_depth); the precision at least doubles and at
 * most quadruples. */
static mpfr_prec_t predicted_prec(const cluster_t *cl, mpfr_prec_t prec)
{
    double depth = cl->log2_res - cl->log2_goal, seen = 2 * (cl->log2probe - cl->held);
    double bits = (double)cl->m * (depth < seen ? depth : seen) + 32, p = (double)prec;
    return prec + (mpfr_prec_t)ceil(bits < p ? p : bits < 3 * p ? bits : 3 * p);
}

/* The cluster placed: the m members nearest the centre on the m-gon, turned off the axes (a real
 * polynomial's symmetric points would sit on them), a nest's rings next (swept), and the other k - m
 * (simple roots beside it, whose approximations may sit anywhere in the cluster) on a circle of half
 * the component's radius around it: from the centre of a regular m-gon Aberth would see no repulsion
 * and fall into the multiple root; from outside, it finds them. */
static void place_cluster(const cluster_t *cl, work_t *w, fiv_state_t *s, long *mem, mpfr_prec_t want)
{
    long k = cl->k, m = cl->m;
    for (long a = 0; a < k; a++) /* selection by distance to c: k is small */
        for (long b = a + 1; b < k; b++) {
            fiv_dist_upper(w->a, s->z[mem[a]], w->c);
            fiv_dist_upper(w->b, s->z[mem[b]], w->c);
            if (mpfr_cmp(w->b, w->a) < 0) {
                long t = mem[a];
                mem[a] = mem[b], mem[b] = t;
            }
        }
    for (long j = 0; j < k; j++) s->cluster[mem[j]] = 0;
    long at = m;
    for (long r = cl->nrings - 1; r >= 0; r--) { /* a nest's rings, innermost first */
        place_ring(s, mem + at, w->ring_k[r], w->ring_r[r], w->ring_c[r], 0.5 + 0.37 * (double)r, w->b);
        for (long j = at; j < at + w->ring_k[r]; j++) s->cluster[mem[j]] = -1;
        at += w->ring_k[r];
    }
    place_ring(s, mem + at, k - at, cl->log2R - 1, cl->nrings ? w->ring_c[0] : w->c, 0.7, w->b);
    place_ring(s, mem, m, cl->log2rho, w->c, 0.3, w->a);
    for (long j = 0; j < m; j++) {
        s->cluster[mem[j]] = cl->broke ? -1 : m; /* a cluster with structure: swept, then looked at afresh */
        s->gon_want[mem[j]] = want;
    }
}

/* The cluster of the k roots mem[]: centre, local law, placement of the m nearest to the centre; *want
 * the precision the goal asks (0 when this one resolves it, or unknown), *placed 1 when roots moved. */
static int restart_one(fiv_state_t *s, const fiv_discs_t *d, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                       long *mem, long k, mpfr_prec_t *want, int *placed)
{
    *want = 0;
    *placed = 0;
    work_t w;
    work_init(&w, s->prec);
    cluster_t cl = {.k = k, .n = s->n};
    int go = 0;
    cluster_extent(&cl, &w, s, d, o, mem);
    int rc = cluster_law(&cl, &w, s, ev, mem, &go);
    if (!rc && go) rc = cluster_circle(&cl, &w, ev, &go);
    if (!rc && go && cl.broke) rc = cluster_nest(&cl, &w, ev);
    if (!rc && go && !(cl.log2rho < cl.log2R)) {
        /* the circle would be no tighter than the cluster already is; when the law held as deep as
         * this precision resolves and the cluster is the m-fold root alone, sweeps would only move its
         * members about that root, linearly: they are left as they are at this precision */
        if (!cl.broke && cl.m == k && cl.held <= cl.depth_to + LAW_STEP)
            for (long j = 0; j < k; j++) s->law_held[mem[j]] = s->prec;
        go = 0;
    }
    if (!rc && go) {
        if (cl.log2_res > cl.log2_goal && !cl.broke) *want = predicted_prec(&cl, s->prec);
        place_cluster(&cl, &w, s, mem, *want);
        *placed = (int)cl.m;
    }
    work_clear(&w);
    return rc;
}

int fiv_cluster_restart(const fiv_stage_t *st, int keep_waiting, int only_met)
{
    fiv_state_t *s = st->s;
    const fiv_discs_t *d = st->d;
    long n = s->n;
    s->want = 0;
    s->placed = 0;
    long *mem = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    if (!mem) return fiv_err_set(st->err, FIV_ENOMEM, "out of memory in a cluster restart (%ld roots)", n);
    int rc = FIV_OK;
    for (long c = 0; c < n && rc == FIV_OK; c++) {
        if (d->comp[c] != c || d->comp_size[c] < 2 || s->final[c]) continue;
        long k = 0, waiting = 0, met = 0;
        for (long i = c; i < n; i++)
            if (d->comp[i] == c)
                mem[k++] = i, waiting += s->cluster[i] > 0 && s->gon_want[i] > s->prec, met += s->cluster_met[i] > 0;
        if (keep_waiting && waiting == k) continue; /* an m-gon placed for the next precision */
        if (only_met && met < k) continue;
        /* each member on its own from here: the conjugate of a member is in the mirrored cluster (or in
         * this one), and the k-gon is not symmetric */
        for (long j = 0; j < k; j++) {
            long i = mem[j], q = s->partner[i];
            if (q >= 0 && q != i) s->partner[q] = -1, s->slave[q] = 0;
            s->partner[i] = -1, s->slave[i] = 0;
        }
        mpfr_prec_t w;
        int moved;
        if ((rc = restart_one(s, d, st->ev, st->o, mem, k, &w, &moved))) break;
        if (!moved) /* left to Aberth */
            for (long j = 0; j < k; j++) s->cluster[mem[j]] = 0;
        if (w > s->want) s->want = w;
        s->placed += moved;
    }
    free(mem);
    return rc ? fiv_stage_fail(st, rc, "in a cluster restart") : FIV_OK;
}
