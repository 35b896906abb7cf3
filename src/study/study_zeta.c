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

/* The crossings of one model, computed once: the global models' are shared by every claim on them. */
#define ZETA_CACHE_MAX 48
struct study_zeta_cache {
    long n;
    struct {
        char key[300];
        study_crossings_t c;
    } e[ZETA_CACHE_MAX];
};

const study_crossings_t *study_zeta_cached(study_t *s, const char *modes, fiv_func_t f, double mu, const char *kn,
                                           const char *eps)
{
    char key[300];
    snprintf(key, sizeof key, "%s|%d|%.17g|%s|%s", modes ? modes : "all", (int)f, mu, kn, eps);
    if (!s->zeta_cache && !(s->zeta_cache = calloc(1, sizeof *s->zeta_cache))) return NULL;
    struct study_zeta_cache *z = s->zeta_cache;
    for (long k = 0; k < z->n; k++)
        if (!strcmp(z->e[k].key, key)) return &z->e[k].c;
    if (z->n == ZETA_CACHE_MAX) return NULL;
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, modes, INFINITY, mu, kn, eps, &err)) return NULL;
    study_zeta_crossings_of(&z->e[z->n].c, &m, f);
    fiv_model_clear(&m);
    snprintf(z->e[z->n].key, sizeof z->e[0].key, "%s", key);
    return &z->e[z->n++].c;
}

void study_zeta_cache_clear(study_t *s)
{
    if (!s->zeta_cache) return;
    for (long k = 0; k < s->zeta_cache->n; k++) study_crossings_clear(&s->zeta_cache->e[k].c);
    free(s->zeta_cache);
    s->zeta_cache = NULL;
}

int study_zeta_holds(const study_crossings_t *c, double z0, double *a, double *b)
{
    if (!c || !c->ok) return -1;
    *a = fmax(*a, c->lo_used), *b = fmin(*b, c->hi_used);
    for (long k = 0; k < c->n; k++) {
        if (c->hi[k] <= z0) *a = fmax(*a, c->hi[k]);
        else if (c->lo[k] >= z0) *b = fmin(*b, c->lo[k]);
        else return -1; /* a root changes its stability within a bracket that holds z0 */
    }
    return 0;
}

/* x rounded to 4 significant digits, up or down (so that the interval printed lies inside the one found). */
static double round4(double x, int up)
{
    if (!(x > 0)) return x;
    double q = pow(10, floor(log10(x)) - 3);
    double t = x / q, near = nearbyint(t);
    double r = (fabs(t - near) < 1e-9 * t ? near : up ? ceil(t) : floor(t)) * q; /* 0.02 stays 0.02 */
    return up ? (r < x ? r + q : r) : (r > x ? r - q : r); /* the product may round the other way */
}

void study_zeta_holds_text(char *buf, size_t size, const study_crossings_t *const *c, int nc, double z0)
{
    double a = 0, b = STUDY_ZETA_MAX;
    for (int k = 0; k < nc; k++)
        if (study_zeta_holds(c[k], z0, &a, &b)) {
            snprintf(buf, size, "at zeta = %g only", z0);
            return;
        }
    snprintf(buf, size, "holds for zeta in [%.4g, %.4g]", round4(a, 1), round4(b, 0));
}
