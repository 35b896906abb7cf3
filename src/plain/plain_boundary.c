/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary through the plain-data entry points (fiv/plain.h): fiv_boundary_find on the model of the
 * call's options, its crossings as arrays and its CSV as fiv boundary prints it. */
#include <complex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/boundary.h"
#include "fiv/params.h"
#include "plain_internal.h"

void fiv_plain_boundary_args_default(fiv_plain_boundary_args_t *a)
{
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    memset(a, 0, sizeof *a);
    a->tol = o.tol, a->digits = o.digits, a->scan = o.scan;
}

void fiv_plain_boundary_free(fiv_plain_boundary_t *b)
{
    if (!b) return;
    double *d[] = {b->lo, b->hi, b->freq_hz, b->growth_lo, b->growth_hi, b->re_lo, b->im_lo, b->re_hi, b->im_hi,
                   b->radius_lo, b->radius_hi};
    for (size_t k = 0; k < sizeof d / sizeof *d; k++) free(d[k]);
    free(b->stability_lo), free(b->stability_hi), free(b->narrowed), free(b->csv);
    free(b);
}

/* The result's arrays from r; FIV_ENOMEM when they cannot be made. */
static int arrays_of(fiv_plain_boundary_t *b, const fiv_boundary_t *r)
{
    size_t sz = (size_t)(r->n > 0 ? r->n : 1);
    double **d[] = {&b->lo, &b->hi, &b->freq_hz, &b->growth_lo, &b->growth_hi, &b->re_lo, &b->im_lo, &b->re_hi,
                    &b->im_hi, &b->radius_lo, &b->radius_hi};
    for (size_t k = 0; k < sizeof d / sizeof *d; k++)
        if (!(*d[k] = malloc(sz * sizeof(double)))) return FIV_ENOMEM;
    b->stability_lo = malloc(sz * sizeof(char *)), b->stability_hi = malloc(sz * sizeof(char *));
    b->narrowed = malloc(sz * sizeof(int));
    if (!b->stability_lo || !b->stability_hi || !b->narrowed) return FIV_ENOMEM;
    for (long i = 0; i < r->n; i++) {
        const fiv_crossing_t *c = &r->crossing[i];
        b->lo[i] = c->lo, b->hi[i] = c->hi, b->freq_hz[i] = c->freq_hz;
        b->growth_lo[i] = c->growth_lo, b->growth_hi[i] = c->growth_hi;
        b->re_lo[i] = creal(c->z_lo), b->im_lo[i] = cimag(c->z_lo), b->re_hi[i] = creal(c->z_hi), b->im_hi[i] = cimag(c->z_hi);
        b->radius_lo[i] = c->radius_lo, b->radius_hi[i] = c->radius_hi;
        b->stability_lo[i] = fiv_stability_name(c->stability_lo), b->stability_hi[i] = fiv_stability_name(c->stability_hi);
        b->narrowed[i] = c->narrowed;
    }
    b->n = r->n;
    return FIV_OK;
}

/* fiv boundary's CSV of r, in memory. */
static int csv_of(fiv_plain_boundary_t *b, const fiv_boundary_t *r)
{
    size_t len = 0;
    FILE *f = open_memstream(&b->csv, &len);
    if (!f) return FIV_ENOMEM;
    int rc = fiv_boundary_write_csv(f, r);
    if (fclose(f) || rc) rc = FIV_ENOMEM;
    return rc;
}

static int result_of(fiv_plain_boundary_t **out, const fiv_boundary_t *r)
{
    fiv_plain_boundary_t *b = calloc(1, sizeof *b);
    int rc = b ? arrays_of(b, r) : FIV_ENOMEM;
    if (!rc) rc = csv_of(b, r);
    if (rc) {
        fiv_plain_boundary_free(b);
        return rc;
    }
    b->lo_used = r->lo_used, b->hi_used = r->hi_used, b->marginal_lo = r->marginal_lo, b->marginal_hi = r->marginal_hi;
    b->on_axis = r->on_axis, b->roots = r->roots, b->solves = r->solves, b->points = r->points;
    b->uncertified = r->uncertified, b->unresolved = r->unresolved, b->unnarrowed = r->unnarrowed;
    *out = b;
    return FIV_OK;
}

int fiv_plain_model_boundary(fiv_plain_boundary_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                             const fiv_plain_boundary_args_t *ba, fiv_err_t *err)
{
    *out = NULL;
    fiv_plain_boundary_args_t def;
    if (!ba) fiv_plain_boundary_args_default(&def), ba = &def;
    fiv_vary_t v;
    if (!ba->vary) return fiv_err_set(err, FIV_EINPUT, "vary: PARAM=LO:HI is required (PARAM mu, kn, kt, epsN0, zeta or f.MODE)");
    if (fiv_vary_parse(&v, ba->vary, err)) return FIV_EINPUT;
    fiv_model_t md;
    fiv_func_t f;
    int rc = fiv_plain_model_of(&md, &f, m, a, err);
    if (rc) return rc;
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.tol = ba->tol, o.digits = ba->digits, o.scan = ba->scan, o.threads = ba->threads, o.f = f;
    o.conjugates = ba->conjugates != 0;
    /* kt follows kn unless kt is given, as the program's --kt does */
    o.tie = fiv_param_follower(v.name) && !(a && a->kt);
    fiv_boundary_t r;
    if (!(rc = fiv_boundary_find(&r, &md, v.name, v.lo, v.hi, &o, err)) && (rc = result_of(out, &r)))
        fiv_err_set(err, rc, "out of memory for %ld crossings", r.n);
    fiv_boundary_clear(&r);
    fiv_model_clear(&md);
    return rc;
}
