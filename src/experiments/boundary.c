/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary (boundary.h): the input checked, the initial scan solved (in parallel), marginal ends
 * narrowed, every step resolved (boundary_scan.c), the crossings sorted. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "boundary_internal.h"
#include "fiv/params.h"

void fiv_boundary_opts_default(fiv_boundary_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->tol = 1e-6;
    o->digits = 16;
    o->f = FIV_FUNC_D;
    o->scan = 33;
}

void fiv_boundary_init(fiv_boundary_t *r)
{
    memset(r, 0, sizeof *r);
}

void fiv_boundary_clear(fiv_boundary_t *r)
{
    free(r->crossing);
    fiv_boundary_init(r);
}

/* One line for what cannot be searched. */
static int check_input(const fiv_model_t *m, const char *param, double lo, double hi, const fiv_boundary_opts_t *o,
                       fiv_err_t *err)
{
    char names[160];
    const fiv_param_t *p = param ? fiv_param_find(param) : NULL;
    if (!p)
        return fiv_err_set(err, FIV_EINPUT, "unknown parameter '%.40s' (one of %s)", param ? param : "(none)",
                           fiv_param_names(names, sizeof names));
    if (!isfinite(lo) || !isfinite(hi))
        return fiv_err_set(err, FIV_EINPUT, "%s = %g..%g: the bounds must be finite", param, lo, hi);
    if (lo == hi) return fiv_err_set(err, FIV_EINPUT, "%s = %.17g..%.17g: the range has zero width", param, lo, hi);
    if (lo > hi) return fiv_err_set(err, FIV_EINPUT, "%s = %.17g..%.17g: LO is above HI", param, lo, hi);
    fiv_num_t v;
    for (int k = 0; k < 2; k++) {
        fiv_num_from_double(&v, k ? hi : lo);
        snprintf(v.text, sizeof v.text, "%.17g", k ? hi : lo); /* as the message quotes it */
        if (fiv_param_check(p, &v, err)) return FIV_EINPUT;
    }
    if (!(o->tol > 0 && o->tol < 1)) return fiv_err_set(err, FIV_EINPUT, "tol %g: must be in (0, 1)", o->tol);
    if (o->digits < 1) return fiv_err_set(err, FIV_EINPUT, "digits %ld: must be at least 1", o->digits);
    if (o->scan < 2) return fiv_err_set(err, FIV_EINPUT, "scan %ld: must be at least 2 values", o->scan);
    fiv_model_t probe; /* an unknown mode of f.MODE is the model's business */
    int rc = fiv_model_vary(&probe, m, param, lo, err);
    if (!rc) fiv_model_clear(&probe);
    return rc;
}

/* The initial scan: values t = k / (scan - 1), each solved afresh, in parallel. */
static int scan(bnd_ctx_t *c, bnd_point_t *pt, long ns)
{
    int failed = -1;
#ifdef _OPENMP
    int threads = c->o->threads > 0 ? c->o->threads : omp_get_max_threads();
#endif
    fiv_err_t *errs = calloc((size_t)ns, sizeof *errs);
    int *rcs = calloc((size_t)ns, sizeof *rcs);
    if (!errs || !rcs) {
        free(errs), free(rcs);
        return fiv_err_set(c->err, FIV_ENOMEM, "out of memory for %ld values", ns);
    }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (long k = 0; k < ns; k++) {
        double t = k == ns - 1 ? 1.0 : (double)k / (double)(ns - 1);
        rcs[k] = bnd_solve(c, &pt[k], bnd_x_of_t(c, t), t, NULL, &errs[k]);
    }
    for (long k = 0; k < ns; k++) {
        if (rcs[k] && failed < 0) failed = (int)k;
        bnd_count(c, &pt[k]);
    }
    int rc = FIV_OK;
    if (failed >= 0) *c->err = errs[failed], rc = rcs[failed];
    for (long k = 1; k < ns && !rc; k++)
        if (pt[k].n != pt[0].n || pt[k].iterated != pt[0].iterated)
            rc = fiv_err_set(c->err, FIV_ENUM, "%s = %.17g: %ld roots where there are %ld at %.17g (the degree changes)",
                             c->param, pt[k].x, pt[k].n, pt[0].n, pt[0].x);
    free(errs), free(rcs);
    return rc;
}

static long marginals(const bnd_point_t *p)
{
    long k = 0;
    for (long i = 0; i < p->n; i++) k += p->verdict[i] == FIV_MARGINAL;
    return k;
}

/* The end t_bad (some root marginal there, not at the certified value good) moved toward good, by
 * bisection of the scan coordinate, to within c->finest of t_bad: into *out when some value nearer
 * than good was certified with no more marginal roots than good (*found). */
static int narrow(bnd_ctx_t *c, double t_bad, const bnd_point_t *good, bnd_point_t *out, int *found)
{
    double tb = t_bad, tg = good->t;
    const bnd_point_t *from = good;
    long want = marginals(good);
    bnd_point_t cur;
    *found = 0;
    while (fabs(bnd_x_of_t(c, tg) - bnd_x_of_t(c, tb)) > c->finest) {
        double t = (tb + tg) / 2, x = bnd_x_of_t(c, t);
        if (x == bnd_x_of_t(c, tb) || x == bnd_x_of_t(c, tg)) break;
        bnd_point_t mid;
        int rc = bnd_solve(c, &mid, x, t, from, c->err);
        if (!rc) bnd_count(c, &mid);
        if (!rc && mid.n != good->n) {
            bnd_point_clear(&mid);
            rc = fiv_err_set(c->err, FIV_ENUM, "%s = %.17g: the number of roots changes", c->param, x);
        }
        if (rc) {
            if (*found) bnd_point_clear(&cur);
            *found = 0;
            return rc;
        }
        if (mid.unsure || marginals(&mid) > want) {
            bnd_point_clear(&mid);
            tb = t;
            continue;
        }
        if (*found) bnd_point_clear(&cur);
        cur = mid, *found = 1, from = &cur, tg = t;
    }
    if (*found) *out = cur;
    return FIV_OK;
}

/* The end e (pt[e], the next certified value inward pt[g]) narrowed when some root is marginal there
 * and not at pt[g]: *count those roots, *found whether a nearer value than pt[g] was found (*out). */
static int narrow_end(bnd_ctx_t *c, const bnd_point_t *end, const bnd_point_t *good, long *count, bnd_point_t *out,
                      int *found)
{
    long extra = marginals(end) - marginals(good); /* the uncertified roots among them */
    *found = 0, *count = 0;
    if (!end->unsure && extra <= 0) return FIV_OK; /* the end as it is */
    *count = extra > end->unsure ? extra : end->unsure;
    return narrow(c, end->t, good, out, found);
}

/* The certified values in order into use[0..*nu): an end narrowed where a root is marginal there
 * and not further in (the narrowed value in *end_lo, *end_hi; the end left out when it is not
 * certified), uncertified values between them left out. */
static int certified_values(bnd_ctx_t *c, bnd_point_t *pt, long ns, const bnd_point_t **use, long *nu,
                            bnd_point_t *end_lo, bnd_point_t *end_hi)
{
    long first = 1, last = ns - 2; /* the certified values nearest each end, inside it */
    while (first < ns - 1 && pt[first].unsure) first++;
    while (last > 0 && pt[last].unsure) last--;
    if (first > last) /* no interior value: the ends alone */
        first = pt[ns - 1].unsure ? -1 : ns - 1, last = pt[0].unsure ? -1 : 0;
    if (first < 0 || last < 0)
        return fiv_err_set(c->err, FIV_ENUM,
                           "%s: no value of the %ld scanned in %.17g..%.17g at which every root is certified", c->param,
                           ns, c->lo, c->hi);
    int found_lo = 0, found_hi = 0, keep_lo = !pt[0].unsure, keep_hi = !pt[ns - 1].unsure;
    int rc = first > 0 ? narrow_end(c, &pt[0], &pt[first], &c->r->marginal_lo, end_lo, &found_lo) : FIV_OK;
    if (!rc && last < ns - 1) rc = narrow_end(c, &pt[ns - 1], &pt[last], &c->r->marginal_hi, end_hi, &found_hi);
    if (rc) {
        if (found_lo) bnd_point_clear(end_lo);
        return rc;
    }
    keep_lo = keep_lo && !c->r->marginal_lo, keep_hi = keep_hi && !c->r->marginal_hi;
    *nu = 0;
    if (keep_lo) use[(*nu)++] = &pt[0];
    if (found_lo) use[(*nu)++] = end_lo;
    for (long k = 1; k < ns - 1; k++)
        if (!pt[k].unsure) use[(*nu)++] = &pt[k];
        else c->r->uncertified++;
    if (found_hi) use[(*nu)++] = end_hi;
    if (keep_hi) use[(*nu)++] = &pt[ns - 1];
    c->r->points += *nu;
    return FIV_OK;
}

static int by_lo(const void *p, const void *q)
{
    const fiv_crossing_t *a = p, *b = q;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->freq_hz != b->freq_hz) return a->freq_hz < b->freq_hz ? -1 : 1;
    if (a->growth_lo != b->growth_lo) return a->growth_lo < b->growth_lo ? -1 : 1;
    return (a->root_lo > b->root_lo) - (a->root_lo < b->root_lo);
}

/* Scan, narrow, resolve every step. */
static int search(bnd_ctx_t *c)
{
    long ns = c->o->scan;
    bnd_point_t *pt = calloc((size_t)ns, sizeof *pt), end_lo, end_hi;
    const bnd_point_t **use = malloc(sizeof *use * (size_t)(ns + 2));
    memset(&end_lo, 0, sizeof end_lo), memset(&end_hi, 0, sizeof end_hi);
    int rc = pt && use ? scan(c, pt, ns) : fiv_err_set(c->err, FIV_ENOMEM, "out of memory for %ld values", ns);
    long nu = 0;
    if (!rc) rc = certified_values(c, pt, ns, use, &nu, &end_lo, &end_hi);
    if (!rc) {
        c->r->lo_used = use[0]->x, c->r->hi_used = use[nu - 1]->x, c->r->roots = use[0]->n;
        for (long i = 0; i < use[0]->n; i++) c->r->on_axis += use[0]->verdict[i] == FIV_MARGINAL;
    }
    for (long k = 0; k + 1 < nu && !rc; k++) rc = bnd_resolve(c, use[k], use[k + 1]);
    for (long k = 0; pt && k < ns; k++) bnd_point_clear(&pt[k]);
    bnd_point_clear(&end_lo), bnd_point_clear(&end_hi);
    free(pt), free(use);
    return rc;
}

int fiv_boundary_find(fiv_boundary_t *r, const fiv_model_t *m, const char *param, double lo, double hi,
                      const fiv_boundary_opts_t *o, fiv_err_t *err)
{
    fiv_boundary_init(r);
    int rc = check_input(m, param, lo, hi, o, err);
    if (rc) return rc;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    const fiv_param_t *p = fiv_param_find(param);
    snprintf(r->param, sizeof r->param, "%s", param);
    r->lo = lo, r->hi = hi, r->tol = o->tol, r->digits = o->digits, r->f = o->f;
    bnd_ctx_t c = {.m = m, .param = r->param, .o = o, .r = r, .log_scale = p->sweep_log && lo > 0, .lo = lo, .hi = hi,
                   .finest = o->tol * fmax(fabs(lo), fabs(hi)), .cap = 0, .err = err};
    rc = search(&c);
    if (rc) {
        fiv_boundary_clear(r);
        return rc;
    }
    if (r->n > 1) qsort(r->crossing, (size_t)r->n, sizeof *r->crossing, by_lo);
    for (long k = 0; k < r->n; k++) r->unnarrowed += !r->crossing[k].narrowed;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    r->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    return FIV_OK;
}
