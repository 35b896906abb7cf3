/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Parameter clouds on a joint grid, and what the study reads from them (the paper's Figs. 6-16 and
 * 18-21: "the natural frequency of the third pin mode is varied by +-10 percent and the coefficient of
 * friction between 0.4 and 0.6", together). A cloud is a model's certified roots at every point of a
 * grid over one or two parameters (perturb.h's names: mu, kn, kt, epsN0, zeta, f.MODE as a factor);
 * a local and a global model on the same grid are compared point by point.
 *
 * Every verdict is read from discs (stability.h): a root counts as unstable only when growth > radius,
 * stable when growth < -radius, else marginal; marginal roots are never counted as instabilities. */
#ifndef FIV_STUDY_CLOUD_H
#define FIV_STUDY_CLOUD_H

#include <complex.h>
#include "fiv/model.h"
#include "fiv/params.h"
#include "fiv/roots.h"
#include "fiv/stability.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

typedef struct {
    long naxes;          /* 0 (the nominal model alone), 1 or 2 */
    fiv_vary_t axis[2];  /* lo..hi of each, both ends included */
    long samples;        /* values per axis (>= 2 when naxes > 0): samples^naxes grid points */
} fiv_grid_t;

typedef struct {
    long points;               /* grid points */
    long n;                    /* roots per point (all of them, with multiplicity) */
    long naxes;
    double *value;             /* [points * naxes]: the parameter values of point k */
    double complex *z;         /* [points * n]: root i of point k at z[k * n + i] */
    double *radius;            /* certified radius about each double centre (rootset.h) */
    fiv_root_status_t *status;
    long uncertified;          /* roots not certified to the digits asked */
} fiv_cloud_t;

/* The certified roots of m at every grid point (digits each), each solve continued from the previous
 * point's roots (and solved afresh when the continued solve leaves a root uncertified). A name the
 * model does not know (f.MODE of an absent mode) is FIV_EINPUT. */
int fiv_cloud_run(fiv_cloud_t *c, const fiv_model_t *m, fiv_func_t f, const fiv_grid_t *g, long digits,
                  fiv_err_t *err);
void fiv_cloud_clear(fiv_cloud_t *c);

/* What a cloud holds between lo_hz and hi_hz (positive frequencies: a conjugate carries nothing new). */
typedef struct {
    long roots;                 /* roots in the band over all points */
    long unstable, marginal, stable;
    long points_unstable;       /* grid points with at least one root proven unstable in the band */
    double max_growth;          /* largest growth (centre) in the band, -inf when none */
    double max_growth_hz;       /* its frequency */
    double max_growth_radius;   /* its radius */
} fiv_cloud_band_t;

/* The cloud's roots with lo_hz <= frequency <= hi_hz, counted by their stability read from their discs. */
void fiv_cloud_band(fiv_cloud_band_t *b, const fiv_cloud_t *c, double lo_hz, double hi_hz);

/* How far the cloud's roots in the band move from the nominal point's: the largest distance (1/s) of
 * a root of the band to the nearest positive-frequency root of grid point ref (the grid's middle point,
 * points / 2, is the nominal model when the samples are odd). 0 when the band holds no root. */
double fiv_cloud_move(const fiv_cloud_t *c, long ref, double lo_hz, double hi_hz);

/* The median of v[0..n) (NaN when n = 0); sorts v. */
double fiv_median(double *v, long n);

/* A local model's cloud against the global model's on the same grid, inside the band of validity.
 * Distances both ways, point by point: each local root of the band to its nearest global root of the
 * same grid point (any positive frequency), and each global root of the band to its nearest local
 * root; relative to the global root's modulus. A root whose nearest partner is farther than tol is
 * unpartnered. Instability per grid point: proven (a disc in Re s > 0) in the band. */
typedef struct {
    long local_roots, global_roots;         /* in the band, over all points */
    double local_median, local_worst;       /* local -> global relative distances */
    double global_median, global_worst;     /* global -> local */
    long local_unpartnered, global_unpartnered;
    long points;                            /* grid points */
    long points_both_unstable, points_global_only, points_local_only;
    double tol;
} fiv_cloud_compare_t;

/* FIV_EINPUT when the clouds are not on the same grid; FIV_ENOMEM. */
int fiv_cloud_compare(fiv_cloud_compare_t *r, const fiv_cloud_t *local, const fiv_cloud_t *global, double lo_hz,
                      double hi_hz, double tol, fiv_err_t *err);

/* The verdict of a comparison, in this order of precedence:
 *   FIV_LOCAL_MISSES        the global cloud is unstable in the band at some grid point and the local
 *                           one at none of them;
 *   FIV_LOCAL_FALSE_ALARM   the local cloud is unstable in the band where the global one never is;
 *   FIV_LOCAL_EMPTY         the local model has no root in the band;
 *   FIV_LOCAL_OVERPREDICTS  the local cloud is unstable at more grid points where the global one is
 *                           stable than where both are (it has the instability, and too much of it);
 *   FIV_LOCAL_AGREES        the local roots' median distance within good (relative) and every global
 *                           root of the band partnered (within tol);
 *   FIV_LOCAL_PARTIAL       the local roots' median within good, but some global roots of the band
 *                           have no local partner (the local model has fewer modes there);
 *   FIV_LOCAL_ROUGH         the local roots' median within 5 good;
 *   FIV_LOCAL_POOR          otherwise. */
typedef enum {
    FIV_LOCAL_AGREES = 0,
    FIV_LOCAL_PARTIAL,
    FIV_LOCAL_ROUGH,
    FIV_LOCAL_POOR,
    FIV_LOCAL_MISSES,
    FIV_LOCAL_FALSE_ALARM,
    FIV_LOCAL_EMPTY,
    FIV_LOCAL_OVERPREDICTS
} fiv_local_verdict_t;

/* The verdict above for comparison r, good the relative distance of "agrees". */
fiv_local_verdict_t fiv_cloud_verdict(const fiv_cloud_compare_t *r, double good);
/* "agrees", "agrees on its own roots" (global roots of the band left without a partner), "roughly
 * agrees", "poor approximation", "misses the instability", "predicts an instability the global model
 * does not have", "no root in the band", "over-predicts the instability". */
const char *fiv_local_verdict_name(fiv_local_verdict_t v);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
