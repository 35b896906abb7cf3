/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The secular restarts (roots_secular.c) applied to the engine's state: which roots they place,
 * in which coordinates, and which of their values a root may take (roots_state.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "roots_state.h"

/* Whether root i may take the secular restarts' value zd[i]: one kept on the real axis only when that
 * value is real to double's resolution (else the half of a pair double cannot part would meet its
 * other half on the axis), and no value within 2^-50 of another approximation (Aberth's correction is
 * singular where two meet). */
static int secular_value_usable(const fiv_state_t *s, const double complex *zd, long n, long i)
{
    double a = cabs(zd[i]);
    int kept_real = s->partner[i] == i, paired = s->partner[i] >= 0 && !kept_real;
    if (kept_real && !(fabs(cimag(zd[i])) <= 0x1p-45 * a)) return 0;
    double complex v = kept_real ? creal(zd[i]) : zd[i];
    if (paired && fabs(cimag(v)) <= 0x1p-50 * a) return 0; /* it would meet its conjugate */
    for (long j = 0; j < n; j++) {
        double complex w = s->partner[j] == j ? creal(zd[j]) : zd[j];
        if (j != i && cabs(v - w) <= 0x1p-50 * a) return 0;
    }
    return 1;
}

#define SECULAR_MIN_ROOTS 8

/* Roots the floating-point tier left with discs wider than double's resolution (the double stage's
 * noise on ill-conditioned roots) are placed afresh by secular restarts, every root a node; the rest
 * keep their exact values, and so do all when fewer than SECULAR_MIN_ROOTS need it. Adds the restarts'
 * Aberth steps to *iters. */
int fiv_secular_refine(const fiv_stage_t *st)
{
    fiv_state_t *s = st->s;
    const fiv_discs_t *d = st->d;
    const fiv_eval_t *ev = st->ev;
    const fiv_roots_opts_t *o = st->o;
    long n = s->n, need = 0;
    if (!ev->lead_d) return FIV_OK;
    double complex *zd = malloc(sizeof(double complex) * (size_t)n);
    char *mark = calloc((size_t)n, 1);
    long *mirror = malloc(sizeof(long) * (size_t)n);
    if (!zd || !mark || !mirror) {
        free(zd), free(mark), free(mirror);
        return fiv_err_set(st->err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    }
    int in_range = 1;
    for (long i = 0; i < n && in_range; i++) {
        zd[i] = mpc_get_dc(s->z[i], MPC_RNDNN);
        mirror[i] = s->slave[i] ? s->partner[i] : -1;
        in_range = fiv_in_double_range(zd[i]);
        if (!s->final[i] && !s->slave[i] && !(d->radius_d[i] <= 0x1p-45 * cabs(zd[i]))) mark[i] = 1, need++;
    }
    for (long i = 0; i < n; i++)
        if (s->slave[i] && s->partner[i] >= 0) mark[i] = mark[s->partner[i]];
    fiv_secular_job_t job = {.z = zd, .n = n, .mirror = mirror, .open = mark, .shift = NULL, .bits0 = 64,
                             .cap = fiv_roots_prec_cap(o, n), .ev = ev, .threads = fiv_opts_threads(o),
                             .iters = &s->iterations, .restarts = 0};
    int rc = FIV_OK;
    /* a few such roots (a double root's halves, a Mignotte pair) are clusters, which double cannot
     * part and the MPFR cluster restarts take; the restarts, a few evaluations of every node, pay
     * where many roots are noise (Wilkinson's, Kirrinnis', the spirals) */
    if (in_range && need >= SECULAR_MIN_ROOTS) rc = fiv_secular_restarts(&job, st->err);
    if (!rc && job.restarts > 0)
        for (long i = 0; i < n; i++) {
            if (!mark[i] || s->slave[i] || !secular_value_usable(s, zd, n, i)) continue;
            mpc_set_dc(s->z[i], zd[i], MPC_RNDNN);
            s->fresh[i] = 0, s->at_noise[i] = 0, s->settled[i] = 0;
            fiv_state_follow_partner(s, i, NULL);
        }
    free(zd), free(mark), free(mirror);
    return rc;
}

/* A group of approximations to place: a cluster's members, centred on c, of size R (|z - c| <= R). */
typedef struct {
    long *idx, k;
    mpc_t c;
    mpfr_t R;
} group_t;

/* The engine's roots in coordinates centred on c, rounded to double, and what the restarts need
 * there: open marks g's members to be placed, mirror the conjugate pairs that stay pairs. */
typedef struct {
    double complex *zd;
    char *open;
    long *mirror;
} frame_t;

/* zd, mirror and open of g in coordinates centred on g's c: on the real axis (made so here) when the
 * coefficients are real and the axis passes through the cluster, so that conjugate nodes stay
 * conjugate and each pair is evaluated once. Returns 0 when a node is beyond double there. */
static int frame(frame_t *f, const fiv_state_t *s, const fiv_eval_t *ev, group_t *g, mpc_t t)
{
    long n = s->n;
    int real_c = ev->is_real && mpfr_cmpabs(mpc_imagref(g->c), g->R) <= 0;
    if (real_c) mpfr_set_zero(mpc_imagref(g->c), 1);
    for (long i = 0; i < n; i++) {
        mpc_sub(t, s->z[i], g->c, MPC_RNDNN); /* correctly rounded from the exact difference */
        f->zd[i] = mpc_get_dc(t, MPC_RNDNN);
        if (!fiv_in_double_range(f->zd[i])) return 0;
        f->mirror[i] = real_c && s->slave[i] ? s->partner[i] : -1;
        f->open[i] = 0;
    }
    for (long j = 0; j < g->k; j++) {
        long i = g->idx[j];
        f->open[i] = !s->final[i] && !s->slave[i];
    }
    for (long i = 0; i < n; i++)
        if (f->mirror[i] >= 0) f->open[i] = f->open[f->mirror[i]];
    return 1;
}

/* g's centre (the mean of its members) and size. */
static void group_centre(group_t *g, const fiv_state_t *s, mpfr_t a)
{
    mpc_set_ui(g->c, 0, MPC_RNDNN);
    for (long j = 0; j < g->k; j++) mpc_add(g->c, g->c, s->z[g->idx[j]], MPC_RNDNN);
    mpc_div_ui(g->c, g->c, (unsigned long)g->k, MPC_RNDNN);
    mpfr_set_zero(g->R, 1);
    for (long j = 0; j < g->k; j++) {
        fiv_dist_upper(a, s->z[g->idx[j]], g->c);
        if (mpfr_cmp(a, g->R) > 0) mpfr_set(g->R, a, MPFR_RNDU);
    }
}

/* Members of a group closer than this to another, relative to the group's size, are a nest that
 * double does not resolve in the group's frame: they are placed again in a frame of their own. */
#define NEST_LOG2 -24
/* Groups looked at per call: a nest one scale deeper each (spiral20's nine at 100 digits) */
#define NEST_MAX_GROUPS 64

/* Splits g's open members (by single linkage at 2^NEST_LOG2 R in the frame) into the nests that
 * double did not resolve; each nest of two or more, and wider than `floor` (log2, absolute), becomes
 * a group at the stack's top. */
static long split_nests(group_t *stack, long top, long cap, const group_t *g, const frame_t *f,
                        const fiv_state_t *s, long *label, double floor, mpfr_t a)
{
    double tau = ldexp(mpfr_get_d(g->R, MPFR_RNDU), NEST_LOG2);
    for (long j = 0; j < g->k; j++) label[j] = j;
    for (long j = 0; j < g->k; j++) /* a group is small: quadratic linkage */
        for (long q = 0; q < j; q++)
            if (f->open[g->idx[j]] && f->open[g->idx[q]] && cabs(f->zd[g->idx[j]] - f->zd[g->idx[q]]) <= tau) {
                long lj = label[j], lq = label[q];
                for (long r = 0; r < g->k; r++)
                    if (label[r] == lj) label[r] = lq;
            }
    for (long j = 0; j < g->k && top < cap; j++) {
        if (label[j] != j) continue;
        group_t *h = &stack[top];
        h->k = 0;
        for (long r = 0; r < g->k; r++)
            if (label[r] == j && f->open[g->idx[r]]) h->idx[h->k++] = g->idx[r];
        if (h->k < 2) continue;
        group_centre(h, s, a);
        if (!(fiv_log2_abs(h->R) > floor) || mpfr_zero_p(h->R)) continue;
        top++;
    }
    return top;
}

/* The restarts on g in its frame; the values a member may take go into s. */
static int place_group(fiv_state_t *s, const fiv_eval_t *ev, const fiv_roots_opts_t *o, group_t *g, frame_t *f,
                       mpc_t t, fiv_err_t *err)
{
    long n = s->n;
    fiv_secular_job_t job = {.z = f->zd, .n = n, .mirror = f->mirror, .open = f->open, .shift = g->c,
                             .bits0 = s->prec, .cap = s->prec, .ev = ev, .threads = fiv_opts_threads(o),
                             .iters = &s->iterations, .restarts = 0};
    int rc = fiv_secular_restarts(&job, err);
    if (rc || job.restarts == 0) return rc;
    for (long j = 0; j < g->k; j++) {
        long i = g->idx[j];
        if (!f->open[i] || !secular_value_usable(s, f->zd, n, i)) continue;
        mpc_set_dc(t, f->zd[i], MPC_RNDNN);
        mpc_add(s->z[i], g->c, t, MPC_RNDNN);
        s->fresh[i] = 0, s->at_noise[i] = 0, s->settled[i] = 0;
        fiv_state_follow_partner(s, i, NULL);
    }
    return FIV_OK;
}

#define SECULAR_MIN_CLUSTER 4

static int secular_clusters(fiv_state_t *s, const fiv_discs_t *d, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                            fiv_err_t *err)
{
    long n = s->n, most = 0;
    if (!ev->lead_d || n < 2) return FIV_OK;
    for (long r = 0; r < n; r++) { /* the largest count of such roots in one component */
        if (d->comp[r] != r) continue;
        long c = 0;
        for (long i = r; i < n; i++) c += d->comp[i] == r && s->cluster[i] < 0 && !s->final[i] && !s->slave[i];
        if (c > most) most = c;
    }
    if (most < SECULAR_MIN_CLUSTER) return FIV_OK;
    size_t k = (size_t)n;
    frame_t f = {malloc(sizeof(double complex) * k), malloc(k), malloc(sizeof(long) * k)};
    long *label = malloc(sizeof(long) * k), *pool = malloc(sizeof(long) * k * (NEST_MAX_GROUPS + 1));
    group_t *stack = malloc(sizeof(group_t) * NEST_MAX_GROUPS);
    if (!f.zd || !f.open || !f.mirror || !label || !pool || !stack) {
        free(f.zd), free(f.open), free(f.mirror), free(label), free(pool), free(stack);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    }
    for (long q = 0; q < NEST_MAX_GROUPS; q++) {
        stack[q].idx = pool + q * n;
        mpc_init2(stack[q].c, s->prec);
        mpfr_init2(stack[q].R, 64);
    }
    group_t cur;
    cur.idx = pool + NEST_MAX_GROUPS * n, cur.k = 0;
    mpc_init2(cur.c, s->prec);
    mpfr_init2(cur.R, 64);
    mpc_t t;
    mpfr_t a;
    mpc_init2(t, 53);
    mpfr_init2(a, 64);
    int rc = FIV_OK;
    long done = 0;
    for (long r = 0; r < n && rc == FIV_OK; r++) {
        if (d->comp[r] != r) continue;
        group_t *g = &stack[0];
        g->k = 0;
        for (long i = r; i < n; i++)
            if (d->comp[i] == r && s->cluster[i] < 0 && !s->final[i] && !s->slave[i]) g->idx[g->k++] = i;
        if (g->k < SECULAR_MIN_CLUSTER) continue;
        long top = 1;
        while (top > 0 && rc == FIV_OK && done++ < NEST_MAX_GROUPS) {
            /* the group taken off the stack into cur: its slot is reused by its nests */
            g = &stack[--top];
            cur.k = g->k;
            memcpy(cur.idx, g->idx, sizeof(long) * (size_t)g->k);
            group_centre(&cur, s, a);
            if (!frame(&f, s, ev, &cur, t)) continue;
            if ((rc = place_group(s, ev, o, &cur, &f, t, err))) break;
            /* nests finer than the digits asked end as clusters (and the m-gons certify them); finer
             * than this precision resolves, they wait for the next */
            double digits = 0;
            for (long j = 0; j < cur.k; j++) digits = fmax(digits, fiv_want_digits(o, cur.idx[j]));
            double floor = fiv_log2_abs_c(cur.c) - fmin(digits * FIV_LOG2_10 + 8, (double)s->prec - 64);
            top = split_nests(stack, top, NEST_MAX_GROUPS, &cur, &f, s, label, floor, a);
        }
    }
    for (long q = 0; q < NEST_MAX_GROUPS; q++) mpc_clear(stack[q].c), mpfr_clear(stack[q].R);
    mpc_clear(cur.c), mpfr_clear(cur.R);
    mpc_clear(t);
    mpfr_clear(a);
    free(f.zd), free(f.open), free(f.mirror), free(label), free(pool), free(stack);
    return rc;
}

int fiv_secular_clusters(const fiv_stage_t *st)
{
    fiv_state_t *s = st->s;
    int rc = secular_clusters(s, st->d, st->ev, st->o, st->err);
    for (long i = 0; i < s->n; i++)
        if (s->cluster[i] < 0) s->cluster[i] = 0;
    return rc;
}
