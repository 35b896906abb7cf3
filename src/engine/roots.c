/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Aberth engine's driver: start points, the double stage, the floating-point certified tier, then
 * multiprecision stages that raise the precision only for the roots not yet certified (approximations
 * reused), with inclusion discs, clusters and real roots decided after each stage. Finding and
 * validating are separate entry points (fiv_roots_find, fiv_roots_validate) over the same pieces. */
#include "fiv/roots.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fiv/constants.h"
#include "roots_internal.h"
#include "xd.h"

/* the most precision the engine takes unasked: a cluster's predicted need may raise the cap to it */
#define FIV_PREC_HARD_CAP 65536

int fiv_default_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

void fiv_eval_clear(fiv_eval_t *ev)
{
    if (ev->free && ev->ctx) ev->free(ev->ctx);
    memset(ev, 0, sizeof *ev);
}

void fiv_roots_opts_default(fiv_roots_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->goal = FIV_GOAL_DIGITS;
    o->digits = 16;
}

mpfr_prec_t fiv_roots_prec_cap(const fiv_roots_opts_t *o, long degree)
{
    if (o->max_prec) return o->max_prec;
    /* enough for a root of multiplicity 8 to the digits asked, and never less than 4096 bits (a
     * cluster restart that measures a higher multiplicity raises it, mp_levels) */
    double bits = 8.0 * (double)o->digits * FIV_LOG2_10 + 64.0 * log2((double)degree + 2.0);
    if (bits < 4096) bits = 4096;
    if (bits > FIV_PREC_HARD_CAP) bits = FIV_PREC_HARD_CAP;
    return (mpfr_prec_t)bits;
}

/* ---- working state ---- */

int fiv_state_init(fiv_state_t *s, long n, mpfr_prec_t prec)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    memset(s, 0, sizeof *s);
    s->prec = prec;
    s->z = malloc(sizeof(mpc_t) * k);
    s->ub = malloc(sizeof(mpfr_t) * k);
    s->dpabs = malloc(sizeof(mpfr_t) * k);
    s->final = calloc(k, 1);
    s->at_noise = calloc(k, 1);
    s->fresh = calloc(k, 1);
    s->cluster = calloc(k, sizeof(long));
    s->cluster_met = calloc(k, 1);
    s->gon_want = calloc(k, sizeof *s->gon_want);
    s->law_held = calloc(k, sizeof *s->law_held);
    s->settled = calloc(k, 1);
    s->partner = malloc(sizeof(long) * k);
    s->slave = calloc(k, 1);
    if (!s->z || !s->ub || !s->dpabs || !s->final || !s->at_noise || !s->fresh || !s->cluster || !s->cluster_met || !s->gon_want || !s->law_held || !s->settled ||
        !s->partner || !s->slave) {
        fiv_state_clear(s);
        return FIV_ENOMEM;
    }
    s->n = n;
    for (long i = 0; i < n; i++) {
        s->partner[i] = -1;
        mpc_init2(s->z[i], prec);
        mpfr_init2(s->ub[i], 64);
        mpfr_init2(s->dpabs[i], 64);
        mpfr_set_inf(s->ub[i], 1);
        mpfr_set_zero(s->dpabs[i], 1);
    }
    return FIV_OK;
}

void fiv_state_clear(fiv_state_t *s)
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
    free(s->cluster);
    free(s->cluster_met);
    free(s->gon_want);
    free(s->law_held);
    free(s->settled);
    free(s->partner);
    free(s->slave);
    memset(s, 0, sizeof *s);
}

void fiv_state_raise_prec(fiv_state_t *s, mpfr_prec_t prec)
{
    for (long i = 0; i < s->n; i++) {
        mpfr_prec_t p = fiv_mpc_prec(s->z[i]);
        if (p < prec) p = prec;
        mpfr_prec_round(mpc_realref(s->z[i]), p, MPFR_RNDN); /* exact: never lowered */
        mpfr_prec_round(mpc_imagref(s->z[i]), p, MPFR_RNDN);
    }
    s->prec = prec;
}

/* Real coefficients: pairs each approximation above the real axis with its mutual nearest below, and
 * makes the pair exactly conjugate; approximations within 2^-40 |z| of the axis are put on it. Each
 * pair is then iterated and evaluated once (the conjugate follows), which halves the work. */
int fiv_state_pair_conjugates(fiv_state_t *s)
{
    long n = s->n;
    double complex *zd = malloc(sizeof(double complex) * (size_t)(n > 0 ? n : 1));
    if (!zd) return FIV_ENOMEM;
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
        mpc_set_prec(s->z[best], fiv_mpc_prec(s->z[i]));
        mpc_conj(s->z[best], s->z[i], MPC_RNDNN);
    }
    free(zd);
    return FIV_OK;
}

void fiv_state_follow_partner(fiv_state_t *s, long i, double complex *zd)
{
    long j = s->partner[i];
    if (j == i) {
        mpfr_set_zero(mpc_imagref(s->z[i]), 1);
        if (zd) zd[i] = creal(zd[i]);
        return;
    }
    if (j < 0) return;
    if (fiv_mpc_prec(s->z[j]) < fiv_mpc_prec(s->z[i])) mpc_set_prec(s->z[j], fiv_mpc_prec(s->z[i]));
    mpc_conj(s->z[j], s->z[i], MPC_RNDNN);
    if (zd) zd[j] = conj(zd[i]);
    mpfr_set(s->ub[j], s->ub[i], MPFR_RNDU);
    mpfr_set(s->dpabs[j], s->dpabs[i], MPFR_RNDN);
    s->at_noise[j] = s->at_noise[i];
    s->fresh[j] = s->fresh[i];
}

/* ---- judging ---- */

/* Enclosing disc of a component: centre = mean of its approximations, radius = max(|z_i - c| + r_i). */
static void component_disc(mpc_t c, mpfr_t R, const fiv_state_t *s, const fiv_discs_t *d, long comp)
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

/* Marks final the roots that meet the goal: an isolated disc with the digits asked (or proven outside the
 * options' region), or an isolated
 * cluster whose enclosing disc has them (its k roots each known to the digits asked): at once when a
 * restart placed it as an m-gon (m >= 2: the m-fold law held from outside the cluster in to the
 * radius this precision resolves, so no sweep at this precision could separate its roots, and a
 * double root is as final as a 20-fold one), else once it has met them at two judgements in a row
 * (after a level's sweeps, after a restart round, or at the next level: the sweeps or a doubling
 * between them let distinct roots closer than the digits asked separate, as the Mignotte pair
 * 1e-20 apart does: there the law breaks at the pair's distance, and no m-gon is placed). */
/* A root of the region's no concern: its isolated disc proven outside it (the options' region). */
static int region_out(const fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o, long i)
{
    if (!o->region_outside) return 0;
    double re, im, r = fiv_disc_double(&re, &im, s->z[i], d->radius[i]);
    return fiv_region_out(o, s, i, re, im, r);
}

long fiv_judge(fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    long left = 0;
    mpc_t c;
    mpfr_t R;
    mpc_init2(c, s->prec);
    mpfr_init2(R, 64);
    for (long i = 0; i < s->n; i++) {
        if (s->final[i]) continue;
        if (d->comp_size[i] == 1) {
            if (o->goal == FIV_GOAL_ISOLATE || fiv_disc_digits(s->z[i], d->radius[i]) >= fiv_want_digits(o, i) ||
                region_out(s, d, o, i))
                s->final[i] = 1;
        } else if (o->goal == FIV_GOAL_DIGITS && d->comp[i] == i) {
            component_disc(c, R, s, d, i);
            double want = 0;
            for (long j = i; j < s->n; j++)
                if (d->comp[j] == i && fiv_want_digits(o, j) > want) want = fiv_want_digits(o, j);
            int met = fiv_disc_digits(c, R) >= want && !fiv_discs_meets_other(d, s->z, c, R, i);
            int multiple = 0;
            for (long j = i; j < s->n; j++)
                if (d->comp[j] == i && s->cluster[j] >= 2) multiple = 1;
            for (long j = i; j < s->n; j++) {
                if (d->comp[j] != i) continue;
                s->cluster_met[j] = met ? s->cluster_met[j] + 1 : 0;
                if (s->cluster_met[j] >= 2 || (met && multiple)) s->final[j] = 1;
            }
        }
    }
    for (long i = 0; i < s->n; i++) left += !s->final[i];
    mpc_clear(c);
    mpfr_clear(R);
    return left;
}

/* Real roots: an isolated disc whose centre moved onto the real axis, enlarged by the move, that still
 * meets no other disc holds a root equal to its own conjugate. */
static void mark_real(fiv_roots_t *out, fiv_state_t *s, fiv_discs_t *d)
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
        mpc_set_prec(c, fiv_mpc_prec(s->z[i]));
        mpc_set_fr(c, mpc_realref(s->z[i]), MPC_RNDNN);
        if (fiv_discs_meets_other(d, s->z, c, r, d->comp[i])) continue;
        mpc_set(root->z, c, MPC_RNDNN);
        mpfr_set(root->radius, r, MPFR_RNDU);
        root->is_real = 1;
    }
    mpc_clear(c);
    mpfr_clears(r, ai, (mpfr_ptr)0);
}

/* cond = sum |c_k| |z|^k / (|z| |p'(z)|) from the evaluator's magnitudes. */
static double cond_number(const fiv_eval_t *ev, const mpc_t z, const mpfr_t dpabs)
{
    if (!ev->abs_eval || !(mpfr_sgn(dpabs) > 0)) return NAN;
    mpfr_t a;
    mpfr_init2(a, 64);
    mpc_abs(a, z, MPFR_RNDN);
    fiv_xd_t az = fiv_xd_from_mpfr(a, 1), den;
    mpfr_mul(a, a, dpabs, MPFR_RNDN);
    den = fiv_xd_from_mpfr(a, 0);
    mpfr_clear(a);
    fiv_xd_t num = ev->abs_eval(ev->ctx, az);
    if (num.m == 0 || den.m == 0 || !isfinite(num.m) || !isfinite(den.m)) return NAN;
    return ldexp(num.m / den.m, (int)(num.e - den.e > 2000 ? 2000 : num.e - den.e < -2000 ? -2000 : num.e - den.e));
}

static void fill_results(fiv_roots_t *out, fiv_state_t *s, fiv_discs_t *d, const fiv_eval_t *ev,
                         const fiv_roots_opts_t *o)
{
    mpc_t c;
    mpfr_t R;
    mpc_init2(c, s->prec);
    mpfr_init2(R, 64);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        mpc_set_prec(root->z, fiv_mpc_prec(s->z[i]));
        mpc_set(root->z, s->z[i], MPC_RNDNN);
        mpc_set_prec(root->approx, fiv_mpc_prec(s->z[i]));
        mpc_set(root->approx, s->z[i], MPC_RNDNN);
        mpfr_set(root->radius, d->radius[i], MPFR_RNDU);
        root->cluster_size = d->comp_size[i];
        root->gon = s->cluster[i] > 0 ? s->cluster[i] : 0;
        root->is_real = 0;
        root->cond = o->want_cond ? cond_number(ev, s->z[i], s->dpabs[i]) : NAN;
    }
    if (ev->is_real && !o->keep_centres) mark_real(out, s, d);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        if (d->comp_size[i] == 1) {
            root->digits = fiv_disc_digits(root->z, root->radius);
            int ok = mpfr_number_p(root->radius) &&
                     (o->goal == FIV_GOAL_ISOLATE || root->digits >= fiv_want_digits(o, i));
            root->status = ok ? FIV_ROOT_OK : FIV_ROOT_UNCERTIFIED;
        } else {
            mpc_set_prec(c, s->prec > 64 ? s->prec : 64);
            component_disc(c, R, s, d, d->comp[i]);
            int isolated = mpfr_number_p(R) && !fiv_discs_meets_other(d, s->z, c, R, d->comp[i]);
            mpc_set_prec(root->z, fiv_mpc_prec(c));
            mpc_set(root->z, c, MPC_RNDNN);
            mpfr_set(root->radius, R, MPFR_RNDU);
            root->digits = fiv_disc_digits(root->z, root->radius);
            root->status = isolated ? FIV_ROOT_CLUSTER : FIV_ROOT_UNCERTIFIED;
        }
    }
    mpc_clear(c);
    mpfr_clear(R);
}

/* ---- results ---- */

static int results_init(fiv_roots_t *out, long total)
{
    memset(out, 0, sizeof *out);
    out->r = calloc((size_t)(total > 0 ? total : 1), sizeof(fiv_root_t));
    if (!out->r) return FIV_ENOMEM;
    out->n = total;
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
    return FIV_OK;
}

/* The rows that need no iteration: exact zero roots (radius 0, real, from results_init) after the
 * iterated ones, then the evaluator's known roots. */
static int known_rows(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    /* exact zero roots follow the iterated ones: radius 0, real (already so from results_init), all k
     * of them in the one point disc D(0, 0), reported as any multiple root is: a cluster of size k (ok
     * when simple); then the evaluator's known roots */
    for (long i = 0; i < ev->zero_roots; i++) {
        out->r[ev->degree + i].cluster_size = ev->zero_roots;
        out->r[ev->degree + i].status = ev->zero_roots > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
    }
    for (long i = 0; i < ev->known_roots; i++) {
        fiv_root_t *r = &out->r[ev->degree + ev->zero_roots + i];
        mpc_set_prec(r->z, (mpfr_prec_t)((double)o->digits * FIV_LOG2_10) + 64);
        int rc = ev->known_root(ev->ctx, i, r->z, r->radius, &r->cluster_size);
        if (rc) return fiv_err_set(err, rc, "out of memory computing a known root");
        mpc_set_prec(r->approx, fiv_mpc_prec(r->z));
        mpc_set(r->approx, r->z, MPC_RNDNN);
        r->digits = fiv_disc_digits(r->z, r->radius);
        r->is_real = mpfr_zero_p(mpc_imagref(r->z)) != 0;
        r->status = r->cluster_size > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
        if (o->goal == FIV_GOAL_DIGITS && r->digits < (double)o->digits) r->status = FIV_ROOT_UNCERTIFIED;
    }
    return FIV_OK;
}

static int begin(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    if (o->goal == FIV_GOAL_DIGITS && o->digits < 1)
        return fiv_err_set(err, FIV_EINPUT, "--digits must be at least 1");
    if (results_init(out, ev->degree + ev->zero_roots + ev->known_roots))
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", ev->degree);
    int rc = known_rows(out, ev, o, err);
    if (rc) fiv_roots_clear(out);
    return rc;
}

/* ---- the multiprecision levels ---- */

/* The clusters left after a level's sweeps (roots_cluster.c), in rounds: each places its
 * components on m-gons that would certify them or that this precision resolves, or, where a
 * component has structure this precision resolves (a root at 1e-6 from a cluster at 1e-9, as
 * spiral20's nest), just outside that structure or on rings at each of its scales; the roots so
 * placed through the secular restarts (fiv_secular_clusters), then a few sweeps, the discs, the
 * judgement; until a round changes nothing (a nest deeper than this precision shows takes a round
 * per scale it then shows). *want: the precision the clusters ask for. */
static long count_components(const fiv_discs_t *d, long n)
{
    long c = 0;
    for (long i = 0; i < n; i++) c += d->comp[i] == i;
    return c;
}

static int cluster_step(fiv_state_t *s, fiv_discs_t *d, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                        const mpfr_t lead, long sweeps, long *left, mpfr_prec_t *want, fiv_err_t *err)
{
    long comps = count_components(d, s->n);
    for (long round = 0; round <= 2 * s->n && *left > 0; round++) {
        long placed = 0;
        mpfr_prec_t w = 0;
        int rc = fiv_cluster_restart(s, d, ev, o, round > 0, 0, &w, &placed);
        if (w > *want) *want = w;
        if (!rc && placed) rc = fiv_secular_clusters(s, d, ev, o, err);
        if (!rc && placed) rc = fiv_mp_sweeps(s, ev, o, sweeps, 0, NULL);
        if (!rc && placed) rc = fiv_mp_evaluate_stale(s, ev, o);
        if (!rc && placed) rc = fiv_discs_compute(d, s->z, s->ub, lead);
        if (rc) return fiv_err_set(err, rc, rc == FIV_ECANCEL ? "cancelled" : "out of memory in a cluster restart");
        if (!placed) break;
        long was_left = *left, was_comps = comps;
        *left = fiv_judge(s, d, o);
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
    int rc = fiv_secular_clusters(s, d, ev, o, err);
    if (rc) return rc;
    if ((rc = fiv_mp_sweeps(s, ev, o, sweeps, 0, NULL)) || (rc = fiv_discs_compute(d, s->z, s->ub, lead)))
        return fiv_err_set(err, rc, rc == FIV_ECANCEL ? "cancelled" : "out of memory in the multiprecision stage");
    *left = fiv_judge(s, d, o);
    return FIV_OK;
}

/* The cap raised to a cluster's predicted need (a 40-fold root to 100 digits: about 13300 bits),
 * up to the hard limit. */
static mpfr_prec_t raised_cap(mpfr_prec_t cap, mpfr_prec_t want, mpfr_prec_t hard)
{
    return want <= cap ? cap : want < hard ? want : hard;
}

/* Sweeps without fewer roots moving before a level's sweeps are cut (fiv_mp_sweeps). */
#define STALL_SWEEPS 8

/* A root not final that no restart placed and that the law does not hold still: sweeps owe it. */
static int left_unplaced(const fiv_state_t *s)
{
    for (long i = 0; i < s->n; i++)
        if (!s->final[i] && !s->slave[i] && s->cluster[i] <= 0 && s->law_held[i] != s->prec) return 1;
    return 0;
}

/* Levels from prec up to the cap, each with its sweeps, discs and judgement; d holds the last discs. */
static int mp_levels(fiv_state_t *s, fiv_discs_t *d, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                     mpfr_prec_t prec, long sweeps_first, int iterate, fiv_err_t *err)
{
    mpfr_prec_t cap = fiv_roots_prec_cap(o, s->n), hard = o->max_prec ? o->max_prec : FIV_PREC_HARD_CAP;
    mpfr_t lead;
    mpfr_init2(lead, 64);
    int rc = FIV_OK;
    for (int level = 0;; level++) {
        fiv_state_raise_prec(s, prec);
        if ((rc = ev->prepare(ev->ctx, prec, err))) break;
        long sweeps = !iterate ? 0 : o->max_iter ? o->max_iter : level == 0 ? sweeps_first : 60;
        /* a cluster whose disc met the goal at the last precision is looked at again at this one by a
         * restart first (its centre by the Taylor coefficients, the law checked as deep as this
         * precision resolves), not by sweeps, which converge only linearly on a multiple root; roots
         * the law shows apart are handed back to the sweeps */
        if (level > 0 && iterate) {
            mpfr_prec_t w = 0;
            long placed = 0;
            if ((rc = fiv_cluster_restart(s, d, ev, o, 0, 1, &w, &placed))) {
                fiv_err_set(err, rc, "out of memory in a cluster restart");
                break;
            }
            cap = raised_cap(cap, w, hard);
        }
        /* sweeps cut where they stall, and the clusters restarted; roots that no restart took (a ring of
         * distinct roots this precision resolves takes some twenty sweeps before Aberth separates
         * it) are swept on to the end, and looked at again */
        long left = 0;
        mpfr_prec_t want = 0;
        int stalled = 0;
        for (int pass = 0; pass < 2; pass++) {
            if ((rc = fiv_mp_sweeps(s, ev, o, sweeps, pass == 0 && !o->max_iter ? STALL_SWEEPS : 0, &stalled))) {
                fiv_err_set(err, rc, rc == FIV_ECANCEL ? "cancelled" : "out of memory in the multiprecision stage");
                break;
            }
            ev->lead_lower(ev->ctx, lead);
            if ((rc = fiv_discs_compute(d, s->z, s->ub, lead))) {
                fiv_err_set(err, rc, "out of memory computing discs");
                break;
            }
            left = fiv_judge(s, d, o);
            if (left > 0 && iterate && (rc = cluster_step(s, d, ev, o, lead, sweeps, &left, &want, err))) break;
            if (!stalled || !left_unplaced(s)) break;
        }
        if (rc) break;
        cap = raised_cap(cap, want, hard);
        if (left == 0 || !iterate || prec >= cap) break;
        mpfr_prec_t next = fiv_mp_next_prec(s, d, o);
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
    long n = s->n, sweeps = o->max_iter ? o->max_iter : 200 + n;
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
    int rc = begin(out, ev, o, err);
    long n = ev->degree;
    if (rc || n == 0) return rc;
    fiv_state_t s;
    fiv_discs_t d;
    if ((rc = state_and_discs(&s, &d, n, out, err))) return rc;
    int have_double = 0;
    rc = start(&s, out, ev, o, &have_double, err);
    /* conjugate pairs, iterated once each; not for double_only, whose approximations are the result */
    if (!rc && ev->is_real && !o->double_only && fiv_state_pair_conjugates(&s))
        rc = fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    long left = n;
    int fp_done = 0;
    if (!rc && have_double && !o->no_fp_tier) {
        left = fiv_fp_stage(&s, &d, ev, o, !o->double_only, err, &rc);
        fp_done = left >= 0;
        if (fp_done) out->prec_max = o->double_only ? 53 : 106;
        if (fp_done) out->fp_certified = n - left;
    }
    if (!rc && (!fp_done || (left > 0 && !o->double_only))) {
        /* double only without the tier: the double approximations as they stand, discs at 128 bits */
        mpfr_prec_t prec = o->double_only ? 128 : 64;
        if (!o->double_only && have_double && fp_done) rc = fiv_secular_refine(&s, &d, ev, o, &out->iterations, err);
        if (!rc && !o->double_only && have_double) {
            prec = fiv_mp_first_prec(&s, ev, o, err, &rc);
            mpfr_prec_t cap = fiv_roots_prec_cap(o, n);
            if (prec > cap) prec = cap;
        }
        long first_sweeps = have_double || s.iterations ? 60 : 400 + 4 * n;
        if (!rc) rc = mp_levels(&s, &d, ev, o, prec, first_sweeps, !o->double_only, err);
        if (!rc) out->prec_max = s.prec;
    }
    if (!rc) {
        out->iterations += s.iterations;
        fill_results(out, &s, &d, ev, o);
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
    int rc = begin(out, ev, o, err);
    if (rc || n == 0) return rc;
    fiv_state_t s;
    fiv_discs_t d;
    if ((rc = state_and_discs(&s, &d, n, out, err))) return rc;
    for (long i = 0; i < n; i++) {
        mpc_set_prec(s.z[i], fiv_mpc_prec(z[i]));
        mpc_set(s.z[i], z[i], MPC_RNDNN);
    }
    long left = prec == 0 && !o->no_fp_tier ? fiv_fp_stage(&s, &d, ev, o, 0, err, &rc) : -1;
    if (!rc && left >= 0) out->prec_max = 106;
    if (!rc && left < 0) {
        rc = mp_levels(&s, &d, ev, o, prec ? prec : 128, 0, 0, err);
        if (!rc) out->prec_max = s.prec;
    }
    if (!rc) fill_results(out, &s, &d, ev, o);
    fiv_discs_clear(&d);
    fiv_state_clear(&s);
    if (rc) fiv_roots_clear(out);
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
