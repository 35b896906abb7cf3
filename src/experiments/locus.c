/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Root loci by continuation (locus.h): the stepping, the result arrays. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fiv/constants.h"
#include "fiv/locus.h"
#include "fiv/modal.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"

void fiv_locus_opts_default(fiv_locus_opts_t *o)
{
    o->digits = 16;
    o->tie_kt = 1;
    o->max_splits = 10;
    o->checks = 1;
    o->tol = 1e-6;
    o->progress = NULL;
    o->progress_ctx = NULL;
}

/* Root i kept its identity: it moved less than a third of the way to the nearest other old root.
 * Inside the modal band (|s| up to `band`, 1.5 times the highest pole) a root must also move less than
 * 1 % of the band, a chart's resolution, so that the loci drawn through every solve are smooth curves
 * (roots outside the band, like the vanishing pair as kn -> inf, are exempt: they would multiply the
 * solves for nothing). */
static int continued(const double complex *old, const double complex *nw, long n, double band)
{
    for (long i = 0; i < n; i++) {
        double sep = INFINITY;
        for (long j = 0; j < n; j++)
            if (j != i) sep = fmin(sep, cabs(old[i] - old[j]));
        double mv = cabs(nw[i] - old[i]);
        if (!(mv <= sep / 3)) return 0;
        if (cabs(old[i]) <= band && !(mv <= 0.01 * band)) return 0;
    }
    return 1;
}

/* The sweep's coordinate in which steps are halved: log10 of the value, or the value. */
static double to_u(const fiv_sweep_t *s, double v) { return s->log ? log10(v) : v; }
static double from_u(const fiv_sweep_t *s, double u) { return s->log ? pow(10, u) : u; }

typedef struct {
    const fiv_model_t *m;
    const fiv_sweep_t *sw;
    const fiv_locus_opts_t *o;
    fiv_func_t f;
    int tie;
    long n;
    long solves;
    fiv_locus_t *l;     /* its trace grows with every accepted solve */
    long trace_cap;
    double band;        /* 1.5 times the highest pole's |s| */
} stepper_t;

static int trace_push(stepper_t *st, double v, const fiv_rootset_t *rs)
{
    fiv_locus_t *l = st->l;
    if (l->ntrace == st->trace_cap) {
        long cap = st->trace_cap ? 2 * st->trace_cap : 64;
        double *tv = realloc(l->trace_value, sizeof(double) * (size_t)cap);
        if (!tv) return FIV_ENOMEM;
        l->trace_value = tv;
        double complex *tz = realloc(l->trace_z, sizeof(double complex) * (size_t)(cap * st->n));
        if (!tz) return FIV_ENOMEM;
        l->trace_z = tz;
        st->trace_cap = cap;
    }
    l->trace_value[l->ntrace] = v;
    memcpy(l->trace_z + l->ntrace * st->n, rs->z, sizeof(double complex) * (size_t)st->n);
    l->ntrace++;
    return FIV_OK;
}

/* Solves at v from start (n roots); the degree must stay n. */
static int solve_at(stepper_t *st, fiv_rootset_t *rs, double v, const double complex *start, long start_n,
                    fiv_err_t *err)
{
    fiv_model_t mv;
    int rc = fiv_model_vary_tied(&mv, st->m, st->sw->name, v, st->tie, err);
    if (rc) return rc;
    rc = fiv_rootset_solve(rs, &mv, st->f, st->o->digits, start, start_n, err);
    fiv_model_clear(&mv);
    st->solves++;
    if (!rc && rs->n != st->n) {
        fiv_rootset_clear(rs);
        rc = fiv_err_set(err, FIV_ENUM, "locus: the degree of p changes from %ld to %ld at %s = %.10g; "
                                        "sweep a range that avoids it", st->n, rs->n, st->sw->name, v);
    }
    return rc;
}

/* From the roots cur at value a to value b: whole, or in pieces where a root would jump. */
static int advance(stepper_t *st, fiv_rootset_t *cur, double a, double b, long *ambiguous, fiv_err_t *err)
{
    double ua = to_u(st->sw, a), ut = to_u(st->sw, b), h = ut - ua, hmin = h / ldexp(1.0, st->o->max_splits);
    while (1) {
        int last = fabs(h) >= fabs(ut - ua);
        double v = last ? b : from_u(st->sw, ua + h);
        fiv_rootset_t nw;
        int rc = solve_at(st, &nw, v, cur->z, cur->iterated, err);
        if (rc) return rc;
        int ok = continued(cur->z, nw.z, st->n, st->band);
        if (!ok && fabs(h) > fabs(hmin) * 1.5) {
            fiv_rootset_clear(&nw);
            h /= 2;
            continue;
        }
        if (!ok) (*ambiguous)++;
        fiv_rootset_clear(cur);
        *cur = nw;
        if (trace_push(st, v, cur)) return fiv_err_set(err, FIV_ENOMEM, "out of memory");
        if (last) return FIV_OK;
        ua += h;
        h = ut - ua < 0 ? fmax(2 * h, ut - ua) : fmin(2 * h, ut - ua); /* lengthen again after a success */
    }
}

static int alloc_locus(fiv_locus_t *l, long steps, long n)
{
    size_t c = (size_t)(steps * (n > 0 ? n : 1));
    l->value = malloc(sizeof(double) * (size_t)steps);
    l->z = malloc(sizeof(double complex) * c);
    l->radius = malloc(sizeof(double) * c);
    l->status = malloc(sizeof(fiv_root_status_t) * c);
    return l->value && l->z && l->radius && l->status ? FIV_OK : FIV_ENOMEM;
}

static void store(fiv_locus_t *l, long k, const fiv_rootset_t *rs)
{
    for (long i = 0; i < l->n; i++) {
        l->z[k * l->n + i] = rs->z[i];
        l->radius[k * l->n + i] = rs->radius[i];
        l->status[k * l->n + i] = rs->status[i];
        l->uncertified += rs->status[i] != FIV_ROOT_OK;
    }
}

/* The roots of p_D at m's modes and contact (epsN0 -> 0): where an epsN0 sweep of E1 starts from. */
static int rigid_roots(fiv_locus_t *l, const fiv_model_t *m, long digits, fiv_err_t *err)
{
    fiv_model_t md;
    int rc = fiv_model_vary(&md, m, "epsN0", 0.0, err);
    if (rc) return rc;
    fiv_rootset_t rs;
    rc = fiv_rootset_solve(&rs, &md, FIV_FUNC_D, digits, NULL, 0, err);
    fiv_model_clear(&md);
    if (rc) return rc;
    l->rigid = rs.z, l->nrigid = rs.n;
    rs.z = NULL;
    fiv_rootset_clear(&rs);
    return FIV_OK;
}

int fiv_locus_run(fiv_locus_t *l, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_t *sw,
                  const fiv_locus_opts_t *o, fiv_err_t *err)
{
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    memset(l, 0, sizeof *l);
    l->sweep = *sw;
    l->f = f;
    l->tie_kt = o->tie_kt && fiv_param_follower(sw->name);
    l->digits = o->digits;
    l->steps = sw->steps;
    stepper_t st = {m, sw, o, f, l->tie_kt, 0, 0, l, 0, 0};
    for (size_t j = 0; j < m->table.n; j++)
        st.band = fmax(st.band, 1.5 * FIV_TWO_PI * m->table.modes[j].f_hz.d);
    fiv_rootset_t cur;
    double v0 = fiv_sweep_value(sw, 0);
    fiv_model_t m0;
    int rc = fiv_model_vary_tied(&m0, m, sw->name, v0, l->tie_kt, err);
    if (rc) return rc;
    rc = fiv_rootset_solve(&cur, &m0, f, o->digits, NULL, 0, err);
    fiv_model_clear(&m0);
    if (rc) return rc;
    st.solves = 1;
    st.n = l->n = cur.n;
    if (alloc_locus(l, l->steps, l->n)) {
        fiv_rootset_clear(&cur);
        fiv_locus_clear(l);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    l->value[0] = v0;
    store(l, 0, &cur);
    if (trace_push(&st, v0, &cur)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    for (long k = 1; k < l->steps && !rc; k++) {
        l->value[k] = fiv_sweep_value(sw, k);
        rc = advance(&st, &cur, l->value[k - 1], l->value[k], &l->ambiguous, err);
        if (!rc) store(l, k, &cur);
        if (!rc && o->progress) o->progress(o->progress_ctx, k + 1, l->steps);
    }
    fiv_rootset_clear(&cur);
    l->solves = st.solves;
    l->npoles = 2 * (long)m->table.n;
    l->poles = malloc(sizeof(double complex) * (size_t)(l->npoles > 0 ? l->npoles : 1));
    if (!rc && !l->poles) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    if (!rc) fiv_uncoupled_poles(l->poles, m);
    if (!rc && o->checks) rc = fiv_locus_checks(l->checks, &l->nchecks, m, f, sw, o, err);
    if (!rc && f == FIV_FUNC_E1 && !strcmp(sw->name, "epsN0")) rc = rigid_roots(l, m, o->digits, err);
    if (rc) {
        fiv_locus_clear(l);
        return rc;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    l->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    return FIV_OK;
}

void fiv_locus_clear(fiv_locus_t *l)
{
    free(l->value);
    free(l->z);
    free(l->radius);
    free(l->status);
    free(l->poles);
    free(l->trace_value);
    free(l->trace_z);
    free(l->rigid);
    memset(l, 0, sizeof *l);
}
