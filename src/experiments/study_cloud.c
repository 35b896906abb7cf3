/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parameter clouds on a joint grid and the verdicts read from their discs (study_cloud.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "fiv/model_vary.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "fiv/study_cloud.h"

static double grid_value(const fiv_vary_t *a, long k, long samples)
{
    return k == samples - 1 ? a->hi : a->lo + (a->hi - a->lo) * (double)k / (double)(samples - 1);
}

/* The model at grid point (i0, i1): each varied parameter set in turn. */
static int model_at(fiv_model_t *out, const fiv_model_t *m, const fiv_grid_t *g, const long *idx, fiv_err_t *err)
{
    fiv_model_t cur;
    int rc = fiv_model_init(&cur, &m->table, &m->c, err);
    if (rc) return rc;
    cur.reduced_poles = m->reduced_poles;
    for (long a = 0; a < g->naxes; a++) {
        fiv_model_t next;
        rc = fiv_model_vary(&next, &cur, g->axis[a].name, grid_value(&g->axis[a], idx[a], g->samples), err);
        fiv_model_clear(&cur);
        if (rc) return rc;
        cur = next;
    }
    *out = cur;
    return FIV_OK;
}

static int cloud_alloc(fiv_cloud_t *c, long points, long n, long naxes)
{
    c->points = points, c->n = n, c->naxes = naxes;
    size_t pn = (size_t)(points * n > 0 ? points * n : 1);
    c->value = malloc(sizeof(double) * (size_t)(points * naxes > 0 ? points * naxes : 1));
    c->z = malloc(sizeof(double complex) * pn);
    c->radius = malloc(sizeof(double) * pn);
    c->status = malloc(sizeof(fiv_root_status_t) * pn);
    return c->value && c->z && c->radius && c->status ? FIV_OK : FIV_ENOMEM;
}

int fiv_cloud_run(fiv_cloud_t *c, const fiv_model_t *m, fiv_func_t f, const fiv_grid_t *g, long digits,
                  fiv_err_t *err)
{
    memset(c, 0, sizeof *c);
    if (g->naxes < 0 || g->naxes > 2 || (g->naxes > 0 && g->samples < 2))
        return fiv_err_set(err, FIV_EINPUT, "cloud: 0 to 2 axes of at least 2 samples");
    long side = g->naxes ? g->samples : 1, points = g->naxes == 2 ? side * side : side;
    double complex *prev = NULL;
    long prev_n = 0;
    int rc = FIV_OK;
    /* snake order over the grid: each point next to the one solved before, for continuation */
    for (long step = 0; step < points && !rc; step++) {
        long i0 = step / side, i1 = step % side;
        if (g->naxes == 2 && (i0 & 1)) i1 = side - 1 - i1;
        long idx[2] = {g->naxes == 2 ? i0 : step, i1};
        long k = g->naxes == 2 ? idx[0] * side + idx[1] : step;
        fiv_model_t v;
        if ((rc = model_at(&v, m, g, idx, err))) break;
        fiv_rootset_t rs;
        rc = fiv_rootset_solve(&rs, &v, f, digits, prev, prev_n, err);
        if (!rc && prev && fiv_rootset_uncertified(&rs)) { /* continuation is a shortcut: never at the cost of a root */
            fiv_rootset_clear(&rs);
            rc = fiv_rootset_solve(&rs, &v, f, digits, NULL, 0, err);
        }
        fiv_model_clear(&v);
        if (rc) break;
        if (step == 0 && cloud_alloc(c, points, rs.n, g->naxes)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
        else if (rs.n != c->n)
            rc = fiv_err_set(err, FIV_ENUM, "cloud: the degree changes inside the grid (%ld roots, then %ld)", c->n, rs.n);
        if (!rc) {
            for (long a = 0; a < g->naxes; a++) c->value[k * g->naxes + a] = grid_value(&g->axis[a], idx[a], g->samples);
            for (long i = 0; i < rs.n; i++) {
                c->z[k * c->n + i] = rs.z[i];
                c->radius[k * c->n + i] = rs.radius[i];
                c->status[k * c->n + i] = rs.status[i];
            }
            c->uncertified += fiv_rootset_uncertified(&rs);
            free(prev);
            prev = rs.z, prev_n = rs.iterated; /* the iterated roots come first */
            rs.z = NULL;
        }
        fiv_rootset_clear(&rs);
    }
    free(prev);
    if (rc) fiv_cloud_clear(c);
    return rc;
}

void fiv_cloud_clear(fiv_cloud_t *c)
{
    free(c->value);
    free(c->z);
    free(c->radius);
    free(c->status);
    memset(c, 0, sizeof *c);
}

static int in_band(double complex z, double lo_hz, double hi_hz)
{
    double f = cimag(z) / FIV_TWO_PI;
    return cimag(z) >= 0 && f >= lo_hz && f <= hi_hz;
}

void fiv_cloud_band(fiv_cloud_band_t *b, const fiv_cloud_t *c, double lo_hz, double hi_hz)
{
    memset(b, 0, sizeof *b);
    b->max_growth = -INFINITY;
    b->max_growth_hz = b->max_growth_radius = NAN;
    for (long k = 0; k < c->points; k++) {
        int unstable = 0;
        for (long i = 0; i < c->n; i++) {
            double complex z = c->z[k * c->n + i];
            if (!in_band(z, lo_hz, hi_hz)) continue;
            double r = c->radius[k * c->n + i];
            fiv_stability_t s = fiv_stability_d(creal(z), r);
            b->roots++;
            b->unstable += s == FIV_UNSTABLE, b->marginal += s == FIV_MARGINAL, b->stable += s == FIV_STABLE;
            unstable |= s == FIV_UNSTABLE;
            if (creal(z) > b->max_growth)
                b->max_growth = creal(z), b->max_growth_hz = cimag(z) / FIV_TWO_PI, b->max_growth_radius = r;
        }
        b->points_unstable += unstable;
    }
}

double fiv_cloud_move(const fiv_cloud_t *c, long ref, double lo_hz, double hi_hz)
{
    double worst = 0;
    if (ref < 0 || ref >= c->points) return NAN;
    for (long q = 0; q < c->points * c->n; q++) {
        if (!in_band(c->z[q], lo_hz, hi_hz)) continue;
        double best = INFINITY;
        for (long j = 0; j < c->n; j++) {
            double complex w = c->z[ref * c->n + j];
            if (cimag(w) >= 0 && cabs(c->z[q] - w) < best) best = cabs(c->z[q] - w);
        }
        if (best > worst) worst = best;
    }
    return worst;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

double fiv_median(double *v, long n)
{
    if (n == 0) return NAN;
    qsort(v, (size_t)n, sizeof *v, by_value);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Relative distances from the band's roots of `from` to their nearest positive-frequency root of `to`
 * at the same grid point, appended to d; returns how many; *unpartnered counts those beyond tol. */
static long distances(double *d, const fiv_cloud_t *from, const fiv_cloud_t *to, long k, double lo_hz, double hi_hz,
                      double tol, int rel_to_from, long *unpartnered)
{
    long count = 0;
    for (long i = 0; i < from->n; i++) {
        double complex z = from->z[k * from->n + i];
        if (!in_band(z, lo_hz, hi_hz)) continue;
        double best = INFINITY;
        double complex partner = 0;
        for (long j = 0; j < to->n; j++) {
            double complex w = to->z[k * to->n + j];
            if (cimag(w) < 0) continue;
            if (cabs(z - w) < best) best = cabs(z - w), partner = w;
        }
        double scale = rel_to_from ? cabs(z) : cabs(partner);
        double rel = isfinite(best) && scale > 0 ? best / scale : INFINITY;
        d[count++] = rel;
        *unpartnered += !(rel <= tol);
    }
    return count;
}

static int band_unstable(const fiv_cloud_t *c, long k, double lo_hz, double hi_hz)
{
    for (long i = 0; i < c->n; i++) {
        double complex z = c->z[k * c->n + i];
        if (in_band(z, lo_hz, hi_hz) && fiv_stability_d(creal(z), c->radius[k * c->n + i]) == FIV_UNSTABLE) return 1;
    }
    return 0;
}

int fiv_cloud_compare(fiv_cloud_compare_t *r, const fiv_cloud_t *local, const fiv_cloud_t *global, double lo_hz,
                      double hi_hz, double tol, fiv_err_t *err)
{
    memset(r, 0, sizeof *r);
    r->tol = tol;
    r->local_median = r->global_median = NAN;
    if (local->points != global->points || local->naxes != global->naxes)
        return fiv_err_set(err, FIV_EINPUT, "cloud compare: the clouds are on different grids");
    for (long q = 0; q < local->points * local->naxes; q++)
        if (local->value[q] != global->value[q])
            return fiv_err_set(err, FIV_EINPUT, "cloud compare: the clouds are on different grids");
    double *dl = malloc(sizeof(double) * (size_t)(local->points * local->n + 1));
    double *dg = malloc(sizeof(double) * (size_t)(global->points * global->n + 1));
    if (!dl || !dg) {
        free(dl), free(dg);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    r->points = local->points;
    for (long k = 0; k < local->points; k++) {
        /* local -> global relative to the global partner; global -> local relative to the global root */
        r->local_roots += distances(dl + r->local_roots, local, global, k, lo_hz, hi_hz, tol, 0, &r->local_unpartnered);
        r->global_roots += distances(dg + r->global_roots, global, local, k, lo_hz, hi_hz, tol, 1, &r->global_unpartnered);
        int ul = band_unstable(local, k, lo_hz, hi_hz), ug = band_unstable(global, k, lo_hz, hi_hz);
        r->points_both_unstable += ul && ug, r->points_global_only += ug && !ul, r->points_local_only += ul && !ug;
    }
    for (long i = 0; i < r->local_roots; i++) r->local_worst = fmax(r->local_worst, dl[i]);
    for (long i = 0; i < r->global_roots; i++) r->global_worst = fmax(r->global_worst, dg[i]);
    r->local_median = fiv_median(dl, r->local_roots);
    r->global_median = fiv_median(dg, r->global_roots);
    free(dl), free(dg);
    return FIV_OK;
}

fiv_local_verdict_t fiv_cloud_verdict(const fiv_cloud_compare_t *r, double good)
{
    long g_unstable = r->points_both_unstable + r->points_global_only;
    long l_unstable = r->points_both_unstable + r->points_local_only;
    if (g_unstable > 0 && l_unstable == 0) return FIV_LOCAL_MISSES;
    if (l_unstable > 0 && g_unstable == 0) return FIV_LOCAL_FALSE_ALARM;
    if (r->local_roots == 0) return FIV_LOCAL_EMPTY;
    if (r->points_local_only > r->points_both_unstable) return FIV_LOCAL_OVERPREDICTS;
    if (r->local_median <= good) return r->global_unpartnered == 0 ? FIV_LOCAL_AGREES : FIV_LOCAL_PARTIAL;
    return r->local_median <= 5 * good ? FIV_LOCAL_ROUGH : FIV_LOCAL_POOR;
}

const char *fiv_local_verdict_name(fiv_local_verdict_t v)
{
    static const char *const names[] = {"agrees", "agrees on its own roots", "roughly agrees", "poor approximation", "misses the instability",
                                        "predicts an instability the global model does not have",
                                        "no root in the band", "over-predicts the instability"};
    return v >= FIV_LOCAL_AGREES && v <= FIV_LOCAL_OVERPREDICTS ? names[v] : "?";
}
