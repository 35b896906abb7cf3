/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: where a model's stability changes with the unknown damping, uniform zeta over [0, 0.02],
 * from the boundary call (boundary.h), for the conditional conclusions. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/boundary.h"
#include "study_util.h"

void study_zeta_crossings(study_t *s, study_crossings_t *c, fiv_func_t f, double mu, const char *kn, const char *eps)
{
    memset(c, 0, sizeof *c);
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, NULL, INFINITY, mu, kn, eps, &err)) return;
    study_zeta_crossings_of(c, &m, f);
    fiv_model_clear(&m);
}

void study_zeta_crossings_of(study_crossings_t *c, const fiv_model_t *m, fiv_func_t f)
{
    memset(c, 0, sizeof *c);
    fiv_err_t err;
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.f = f, o.tol = STUDY_ZETA_TOL, o.digits = 10, o.scan = 17;
    fiv_boundary_t b;
    fiv_boundary_init(&b);
    if (fiv_boundary_find(&b, m, "zeta", 0, STUDY_ZETA_MAX, &o, &err) == FIV_OK) {
        size_t n = (size_t)(b.n + 1);
        c->lo = malloc(sizeof(double) * n), c->hi = malloc(sizeof(double) * n);
        c->z = malloc(sizeof(double complex) * n), c->unstable_below = malloc(sizeof(int) * n);
        c->ok = c->lo && c->hi && c->z && c->unstable_below;
        for (long k = 0; c->ok && k < b.n; k++) {
            c->lo[k] = b.crossing[k].lo, c->hi[k] = b.crossing[k].hi, c->z[k] = b.crossing[k].z_lo;
            c->unstable_below[k] = b.crossing[k].stability_lo == FIV_UNSTABLE;
        }
        c->n = c->ok ? b.n : 0;
        c->lo_used = b.lo_used, c->hi_used = b.hi_used, c->seconds = b.seconds;
    }
    fiv_boundary_clear(&b);
}

long study_crossing_near(const study_crossings_t *c, double f_hz)
{
    long best = -1;
    for (long k = 0; c->ok && k < c->n; k++)
        if (best < 0 || fabs(fabs(cimag(c->z[k])) / FIV_TWO_PI - f_hz) < fabs(fabs(cimag(c->z[best])) / FIV_TWO_PI - f_hz))
            best = k;
    return best;
}

void study_crossings_clear(study_crossings_t *c)
{
    free(c->lo), free(c->hi), free(c->z), free(c->unstable_below);
    memset(c, 0, sizeof *c);
}
