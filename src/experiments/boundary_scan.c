/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary's scan (boundary.h): the certified roots at one value, their velocities, roots followed
 * from one value to the next, and the rules that split a step. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "boundary_internal.h"
#include "fiv/constants.h"
#include "fiv/match.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "fiv/stability.h"

double bnd_x_of_t(const bnd_ctx_t *c, double t)
{
    if (t <= 0) return c->lo;
    if (t >= 1) return c->hi;
    double x = c->log_scale ? c->lo * pow(c->hi / c->lo, t) : c->lo + t * (c->hi - c->lo);
    return fmin(fmax(x, c->lo), c->hi);
}
void bnd_point_clear(bnd_point_t *p)
{
    free(p->z), free(p->radius), free(p->dz), free(p->verdict);
    p->z = NULL, p->radius = NULL, p->dz = NULL, p->verdict = NULL;
    p->n = 0;
}

/* The model at x: the parameter (and its follower, when tied) set to the shortest decimal of x, whose
 * text is the exact value every evaluator reads; a mode factor is the double product (params.h). */
static int model_at(fiv_model_t *mv, const bnd_ctx_t *c, double x, fiv_err_t *err)
{
    int rc = fiv_model_vary_tied(mv, c->m, c->param, x, c->o->tie, err);
    const fiv_param_t *p = fiv_param_find(c->param);
    if (rc || p->offset < 0) return rc;
    fiv_num_t dec;
    memset(&dec, 0, sizeof dec);
    dec.d = x;
    fiv_shortest_decimal(dec.text, x);
    *fiv_param_num(p, &mv->c) = dec;
    const fiv_param_t *follower = c->o->tie ? fiv_param_follower(c->param) : NULL;
    if (follower) *fiv_param_num(follower, &mv->c) = dec;
    if (!strcmp(p->name, "zeta"))
        for (size_t q = 0; q < mv->table.n; q++) mv->table.modes[q].zeta = dec;
    return FIV_OK;
}

/* rs into p, each root judged: exact zeros and roots proven on the axis (axis: the model is
 * axis-symmetric, and the proof put the centre's real part at exactly 0) are marginal; the roots an
 * evaluator knows in closed form (after the iterated ones: exact pole factors) are judged by their
 * discs as the others. */
static int take(bnd_point_t *p, const fiv_rootset_t *rs, int axis)
{
    long n = rs->n;
    size_t k = (size_t)(n > 0 ? n : 1);
    p->n = n, p->iterated = rs->iterated;
    p->z = malloc(sizeof(double complex) * k), p->radius = malloc(sizeof(double) * k);
    p->dz = calloc(k, sizeof(double complex)), p->verdict = malloc(sizeof(fiv_stability_t) * k);
    if (!p->z || !p->radius || !p->dz || !p->verdict) return FIV_ENOMEM;
    p->unsure = 0;
    for (long i = 0; i < n; i++) {
        p->z[i] = rs->z[i], p->radius[i] = rs->radius[i];
        fiv_stability_t s = fiv_stability_d(creal(rs->z[i]), rs->radius[i]);
        int proven = (rs->z[i] == 0 && rs->radius[i] == 0) || (axis && creal(rs->z[i]) == 0 && isfinite(rs->radius[i]));
        int unsure = rs->status[i] != FIV_ROOT_OK || (s == FIV_MARGINAL && !proven);
        p->unsure += unsure;
        p->verdict[i] = proven || unsure ? FIV_MARGINAL : s; /* an uncertified root has no verdict */
    }
    return FIV_OK;
}

/* d/d(follower) added to p->dz: the tied parameter moves both. */
static int add_follower(const bnd_ctx_t *c, const fiv_model_t *mv, bnd_point_t *p, const char *follower,
                        fiv_err_t *err)
{
    double complex *more = malloc(sizeof(double complex) * (size_t)p->n);
    if (!more) return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    int rc = fiv_roots_dz_dtheta(more, mv, c->o->f, follower, p->x, p->z, p->n, err);
    for (long i = 0; i < p->n && !rc; i++) p->dz[i] += more[i];
    free(more);
    return rc;
}

/* dz/dx of the roots (perturb.h's estimate): a mode factor as d/dphi at phi = 1 of the model
 * at x (whose frequency is already times x), over x; a tied kn as d/dkn + d/dkt; NaN (none) at x = 0
 * of a parameter that cannot be negative (zeta, epsN0), where a central difference would leave its
 * domain. */
static int velocities(const bnd_ctx_t *c, const fiv_model_t *mv, bnd_point_t *p, fiv_err_t *err)
{
    const fiv_param_t *par = fiv_param_find(c->param);
    long n = p->n;
    if (p->x == 0 && par->domain != FIV_DOMAIN_FINITE) { /* no central difference at the domain's edge: */
        for (long i = 0; i < n; i++) p->dz[i] = NAN;    /* the steps from here use their chords */
        return FIV_OK;
    }
    int factor = par->offset < 0, rc = fiv_roots_dz_dtheta(p->dz, mv, c->o->f, c->param, factor ? 1.0 : p->x, p->z, n, err);
    const fiv_param_t *follower = c->o->tie ? fiv_param_follower(c->param) : NULL;
    if (!rc && follower && n > 0) rc = add_follower(c, mv, p, follower->name, err);
    for (long i = 0; i < n && !rc; i++) {
        if (factor) p->dz[i] /= p->x;
        if (p->z[i] == 0 && p->radius[i] == 0) p->dz[i] = 0; /* an exact zero stays one */
    }
    return rc;
}

int bnd_solve(const bnd_ctx_t *c, bnd_point_t *p, double x, double t, const bnd_point_t *from, fiv_err_t *err)
{
    memset(p, 0, sizeof *p);
    p->x = x, p->t = t;
    fiv_model_t mv;
    int rc = model_at(&mv, c, x, err);
    if (rc) return rc;
    int axis = fiv_model_axis_symmetric(&mv, c->o->f);
    p->axis = axis;
    /* from the neighbour's roots; afresh when that leaves a root uncertified (the engine started from
     * points by a collision of two roots can fail to separate them); at twice the digits */
    for (int pass = from ? 0 : 1; pass < 3 && !rc; pass++) {
        fiv_rootset_t rs;
        bnd_point_clear(p);
        long digits = pass < 2 ? c->o->digits : 2 * c->o->digits;
        rc = fiv_rootset_solve(&rs, &mv, c->o->f, digits, pass ? NULL : from->z, pass ? 0 : from->iterated, err);
        if (rc) break;
        p->solves++;
        if (take(p, &rs, axis)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld roots", rs.n);
        fiv_rootset_clear(&rs);
        if (!p->unsure) break;
    }
    if (!rc && !p->unsure) rc = velocities(c, &mv, p, err);
    fiv_model_clear(&mv);
    if (rc) bnd_point_clear(p);
    return rc;
}

void bnd_count(bnd_ctx_t *c, const bnd_point_t *p)
{
    c->r->solves += p->solves;
    if (c->o->progress) c->o->progress(c->o->progress_ctx, c->r->solves);
}

/* The root of set z[0..n) nearest z[i] other than itself, and its distance; -1 when none. */
static long nearest(double *dist, const double complex *z, long n, long i)
{
    long q = -1;
    *dist = INFINITY;
    for (long k = 0; k < n; k++)
        if (k != i && cabs(z[k] - z[i]) < *dist) *dist = cabs(z[k] - z[i]), q = k;
    return q;
}

/* Roots q and i of p are each other's mirror image in the imaginary axis (their discs allow it): in an
 * axis-symmetric model such a pair leaves the axis, and returns to it, only together. */
static int mirror(const bnd_point_t *p, long q, long i)
{
    return cabs(p->z[q] + conj(p->z[i])) <= p->radius[q] + p->radius[i];
}

/* a's roots followed to b's: mb[i] the root of b matched to a's root i, each a's root predicted at b
 * by its velocity. A root is followed surely when its match is within a third of the distance from it
 * to its nearest other root, at a and at b; *unsure counts the others, *harmful those whose confusion
 * could change a verdict: a root and its nearest other root with different verdicts at a, and also
 * their matches at b (two roots alike at either end give the same verdict changes either way), unless
 * the two are a mirror pair of an axis-symmetric model at both ends. */
static int follow(long *mb, long *unsure, long *harmful, const bnd_point_t *a, const bnd_point_t *b)
{
    long n = a->n;
    size_t k = (size_t)(n > 0 ? n : 1);
    double complex *pred = calloc(k, sizeof(double complex));
    double *rel = malloc(sizeof(double) * k);
    int rc = pred && rel ? FIV_OK : FIV_ENOMEM;
    double h = b->x - a->x;
    for (long i = 0; i < n && !rc; i++) {
        double complex v = a->dz[i];
        pred[i] = a->z[i] + (isfinite(creal(v)) && isfinite(cimag(v)) ? v * h : 0);
    }
    if (!rc) rc = fiv_match_points(mb, rel, pred, n, b->z, n, 1.0);
    *unsure = 0, *harmful = 0;
    for (long i = 0; i < n && !rc; i++) {
        long j = mb[i];
        if (j < 0) { /* cannot be: as many roots at b */
            ++*unsure, ++*harmful;
            continue;
        }
        double da, db;
        long qa = nearest(&da, a->z, n, i), qb = nearest(&db, b->z, n, j);
        if (cabs(b->z[j] - pred[i]) <= fmin(da, db) / 3) continue;
        ++*unsure;
        if (qa < 0 || qb < 0 || a->verdict[qa] == a->verdict[i] || b->verdict[qb] == b->verdict[j]) continue;
        if (a->axis && b->axis && mirror(a, qa, i) && mirror(b, qb, j)) continue; /* a pair that cannot part */
        ++*harmful;
    }
    free(pred), free(rel);
    return rc;
}

/* Whether a growth u > 0 at both ends of a step of width h (u0, u1, slopes d0, d1) provably stays > 0
 * under |u''| <= K, K twice the largest curvature the four numbers imply: u >= max(A, B) with A and B
 * the Taylor bounds from each end (boundary.h); A - B is linear, so max(A, B) is least at an end or
 * where A = B, and at the ends it is at least u0, u1 > 0. */
static int keeps_sign(double u0, double u1, double d0, double d1, double h)
{
    double c = (u1 - u0) / h;
    if (!isfinite(d0)) d0 = c;
    if (!isfinite(d1)) d1 = c;
    double K = 2 * fmax(fabs(d1 - d0) / h, 2 * fmax(fabs(c - d0), fabs(c - d1)) / h);
    double c0 = u0 - u1 + d1 * h + K * h * h / 2, c1 = d0 - d1 - K * h; /* A - B = c0 + c1 tau */
    if (c1 == 0) return 1; /* A - B constant: one of them is max(A, B) throughout, least at an end */
    double tau = -c0 / c1;
    if (!(tau > 0 && tau < h)) return 1;
    return u0 + d0 * tau - K * tau * tau / 2 > 0;
}

/* The bracket is narrow enough: hi - lo <= tol min(|lo|, |hi|), or the finest step when it reaches 0. */
static int bracket_met(const bnd_ctx_t *c, double lo, double hi)
{
    double w = hi - lo;
    if (lo <= 0 && hi >= 0) return w <= c->finest;
    return w <= c->o->tol * fmin(fabs(lo), fabs(hi));
}

static int add_crossing(bnd_ctx_t *c, const fiv_crossing_t *x)
{
    fiv_boundary_t *r = c->r;
    if (r->n == c->cap) {
        long cap = c->cap ? 2 * c->cap : 16;
        fiv_crossing_t *g = realloc(r->crossing, sizeof *g * (size_t)cap);
        if (!g) return fiv_err_set(c->err, FIV_ENOMEM, "out of memory for %ld crossings", cap);
        r->crossing = g, c->cap = cap;
    }
    r->crossing[r->n++] = *x;
    return FIV_OK;
}

/* Every root whose verdicts differ at a and b, one row each (the lower of a conjugate pair left out
 * unless asked for). */
static int record(bnd_ctx_t *c, const bnd_point_t *a, const bnd_point_t *b, const long *mb, int narrowed)
{
    int rc = FIV_OK;
    for (long i = 0; i < a->n && !rc; i++) {
        long j = mb[i];
        if (a->verdict[i] == b->verdict[j]) continue;
        if (!c->o->conjugates && cimag(a->z[i]) < -a->radius[i] && cimag(b->z[j]) < -b->radius[j]) continue;
        fiv_crossing_t x;
        memset(&x, 0, sizeof x);
        snprintf(x.param, sizeof x.param, "%s", c->param);
        x.lo = a->x, x.hi = b->x, x.root_lo = i;
        x.z_lo = a->z[i], x.z_hi = b->z[j], x.radius_lo = a->radius[i], x.radius_hi = b->radius[j];
        x.freq_hz = cimag(a->z[i]) / (2 * FIV_PI);
        x.growth_lo = a->verdict[i] == FIV_MARGINAL ? 0 : creal(a->z[i]);
        x.growth_hi = b->verdict[j] == FIV_MARGINAL ? 0 : creal(b->z[j]);
        x.stability_lo = a->verdict[i], x.stability_hi = b->verdict[j];
        x.narrowed = narrowed;
        rc = add_crossing(c, &x);
    }
    return rc;
}

/* What a step holds: *changed roots whose verdicts differ, *doubtful whether some root of one
 * certified sign at both ends may cross and return. */
static void judge_step(long *changed, int *doubtful, const bnd_point_t *a, const bnd_point_t *b, const long *mb)
{
    *changed = 0, *doubtful = 0;
    double h = b->x - a->x;
    for (long i = 0; i < a->n; i++) {
        long j = mb[i];
        if (a->verdict[i] != b->verdict[j]) {
            ++*changed;
            continue;
        }
        if (a->verdict[i] == FIV_MARGINAL) continue;
        double s = a->verdict[i] == FIV_UNSTABLE ? 1 : -1;
        if (!keeps_sign(s * creal(a->z[i]), s * creal(b->z[j]), s * creal(a->dz[i]), s * creal(b->dz[j]), h))
            *doubtful = 1;
    }
}

/* A certified value inside (a, b), at the midpoint of the scan coordinate or, when that cannot be
 * certified, near it. *got 0 when none could be (or the doubles between a and b are exhausted). */
static int midpoint(bnd_ctx_t *c, bnd_point_t *mid, int *got, const bnd_point_t *a, const bnd_point_t *b)
{
    static const double frac[] = {0.5, 0.45, 0.55, 0.35, 0.65};
    *got = 0;
    for (size_t k = 0; k < sizeof frac / sizeof *frac; k++) {
        double t = a->t + (b->t - a->t) * frac[k], x = bnd_x_of_t(c, t);
        if (!(x > a->x && x < b->x)) continue;
        int rc = bnd_solve(c, mid, x, t, a, c->err);
        if (rc) return rc;
        bnd_count(c, mid);
        if (mid->n != a->n || mid->iterated != a->iterated) {
            rc = fiv_err_set(c->err, FIV_ENUM, "%s = %.17g: %ld roots where there are %ld at %.17g (the degree changes)",
                             c->param, x, mid->n, a->n, a->x);
            bnd_point_clear(mid);
            return rc;
        }
        if (!mid->unsure) {
            *got = 1;
            c->r->points++;
            return FIV_OK;
        }
        c->r->uncertified++;
        bnd_point_clear(mid);
    }
    return FIV_OK;
}

int bnd_resolve(bnd_ctx_t *c, const bnd_point_t *a, const bnd_point_t *b)
{
    long *mb = malloc(sizeof(long) * (size_t)(a->n > 0 ? a->n : 1));
    if (!mb) return fiv_err_set(c->err, FIV_ENOMEM, "out of memory");
    long changed = 0, unsure = 0, harmful = 0;
    int doubtful = 0, rc = follow(mb, &unsure, &harmful, a, b);
    if (rc) rc = fiv_err_set(c->err, FIV_ENOMEM, "out of memory matching %ld roots", a->n);
    else judge_step(&changed, &doubtful, a, b, mb);
    int finest = b->x - a->x <= c->finest;
    int split = (unsure && !finest) || (changed && !bracket_met(c, a->x, b->x)) || (doubtful && !finest);
    bnd_point_t mid;
    int got = 0;
    if (!rc && split) rc = midpoint(c, &mid, &got, a, b);
    if (!rc && got) {
        free(mb);
        rc = bnd_resolve(c, a, &mid);
        if (!rc) rc = bnd_resolve(c, &mid, b);
        bnd_point_clear(&mid);
        return rc;
    }
    if (!rc && (doubtful || harmful)) c->r->unresolved++;
    if (!rc && changed) rc = record(c, a, b, mb, !split);
    free(mb);
    return rc;
}
