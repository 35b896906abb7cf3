/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary's pieces (boundary.h): a solved value of the parameter, and the scan that splits steps
 * between two of them (boundary_scan.c) for the driver (boundary.c). */
#ifndef FIV_BOUNDARY_INTERNAL_H
#define FIV_BOUNDARY_INTERNAL_H

#include <complex.h>
#include <stddef.h>
#include "fiv/boundary.h"

/* The certified roots at one value x of the parameter (t: its scan coordinate in [0, 1]). */
typedef struct {
    double x, t;
    long n, iterated;           /* roots; the first `iterated` from the iteration (the rest exact zeros) */
    double complex *z;          /* [n] certified disc centres */
    double *radius;             /* [n] */
    double complex *dz;         /* [n] dz/dx (NaN where no estimate) */
    fiv_stability_t *verdict;   /* [n]: stable, unstable, or marginal (proven on the axis, exact zeros) */
    long unsure;                /* roots whose verdict is not certified (their disc meets the axis) */
    long solves;                /* certified solves this value took */
    int axis;                   /* the model there is axis-symmetric (stability.h) */
    int degree;                 /* an end whose number of roots differs from the interior's (not used) */
} bnd_point_t;

typedef struct {
    const fiv_model_t *m;
    const char *param;
    const fiv_boundary_opts_t *o;
    fiv_boundary_t *r;
    int log_scale;              /* x = lo (hi / lo)^t, else lo + t (hi - lo) */
    double lo, hi;              /* the range asked (t = 0 and t = 1) */
    double finest;              /* tol max(|lo|, |hi|): the finest step */
    long cap;                   /* crossings allocated in r */
    fiv_err_t *err;
} bnd_ctx_t;

/* x at scan coordinate t (t = 0 and 1 give lo and hi exactly). */
double bnd_x_of_t(const bnd_ctx_t *c, double t);
/* Solves at x (t its coordinate), from `from`'s roots when from is not NULL, the parameter set to the
 * shortest decimal that reads back to x (so the value solved is the value printed); the verdicts
 * judged, once more at twice the digits when some disc meets the axis; the velocities estimated when
 * every verdict is certified. FIV_OK (p->unsure says whether every verdict is certified), or an
 * error in err (p then empty). Reads c only: several threads may call it at once. */
int bnd_solve(const bnd_ctx_t *c, bnd_point_t *p, double x, double t, const bnd_point_t *from, fiv_err_t *err);
void bnd_point_clear(bnd_point_t *p);
/* Every crossing between a and b (both certified) into c->r, splitting the step by the rules of
 * boundary.h. FIV_OK or an error. */
int bnd_resolve(bnd_ctx_t *c, const bnd_point_t *a, const bnd_point_t *b);
/* Counts a point's solves into c->r (and calls the progress callback). */
void bnd_count(bnd_ctx_t *c, const bnd_point_t *p);


#endif
