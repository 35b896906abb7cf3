/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Designs of a sweep (sweep.h): the N points of the unit cube, drawn once, serially, so that sample k
 * is the same point whoever computes it. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_qrng.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <stdlib.h>
#include <strings.h>

#include "fiv/sweep.h"

static const char *const design_names[] = {"grid", "sobol", "halton", "niederreiter", "random"};

const char *fiv_design_name(fiv_design_kind_t k)
{
    return (unsigned)k < sizeof design_names / sizeof *design_names ? design_names[k] : "?";
}

int fiv_design_parse(fiv_design_kind_t *k, const char *text, fiv_err_t *err)
{
    for (unsigned i = 0; i < sizeof design_names / sizeof *design_names; i++)
        if (!strcasecmp(text, design_names[i])) {
            *k = (fiv_design_kind_t)i;
            return FIV_OK;
        }
    return fiv_err_set(err, FIV_EINPUT, "--design: '%.40s' is not one of grid, sobol, halton, niederreiter, random",
                       text);
}

/* n with n^dims = samples, or 0 when there is none. */
static long grid_side(long samples, long dims)
{
    long n = (long)llround(pow((double)samples, 1.0 / (double)dims));
    for (long c = n > 1 ? n - 1 : 1; c <= n + 1; c++) {
        long p = 1;
        for (long j = 0; j < dims && p <= samples; j++) p *= c;
        if (p == samples) return c;
    }
    return 0;
}

static void grid_points(fiv_design_t *d)
{
    long n = d->per_dim;
    for (long k = 0; k < d->samples; k++) {
        long rest = k;
        for (long j = d->dims - 1; j >= 0; j--) { /* the last parameter fastest */
            long i = rest % n;
            rest /= n;
            d->u[k * d->dims + j] = n > 1 ? (double)i / (double)(n - 1) : 0.5;
        }
    }
}

/* Fills d->u from a GSL quasi-random generator; FIV_ENOMEM when GSL cannot allocate it. */
static int qrng_points(fiv_design_t *d, const gsl_qrng_type *type)
{
    gsl_error_handler_t *old = gsl_set_error_handler_off(); /* a failed allocation returns NULL, no abort */
    gsl_qrng *q = gsl_qrng_alloc(type, (unsigned)d->dims);
    gsl_set_error_handler(old);
    if (!q) return FIV_ENOMEM;
    for (long k = 0; k < d->samples; k++) gsl_qrng_get(q, d->u + k * d->dims);
    gsl_qrng_free(q);
    return FIV_OK;
}

static int random_points(fiv_design_t *d, unsigned long seed)
{
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_set_error_handler(old);
    if (!r) return FIV_ENOMEM;
    gsl_rng_set(r, seed);
    for (long k = 0; k < d->samples * d->dims; k++) d->u[k] = gsl_rng_uniform(r);
    gsl_rng_free(r);
    return FIV_OK;
}

int fiv_design_init(fiv_design_t *d, fiv_design_kind_t kind, long dims, long samples, unsigned long seed,
                    fiv_err_t *err)
{
    d->kind = kind;
    d->dims = dims;
    d->samples = samples;
    d->per_dim = 0;
    d->u = NULL;
    if (dims < 1 || dims > FIV_SWEEP_VARY_MAX)
        return fiv_err_set(err, FIV_EINPUT, "--vary: give 1 to %d parameters to sweep (got %ld)", FIV_SWEEP_VARY_MAX, dims);
    if (samples < 1 || samples > FIV_SWEEP_SAMPLES_MAX)
        return fiv_err_set(err, FIV_EINPUT, "--samples: %ld is out of range [1, %ld]", samples, FIV_SWEEP_SAMPLES_MAX);
    if (kind == FIV_DESIGN_GRID && !(d->per_dim = grid_side(samples, dims))) {
        long lo = (long)floor(pow((double)samples, 1.0 / (double)dims)), a = 1, b = 1;
        for (long j = 0; j < dims; j++) a *= lo, b *= lo + 1;
        return fiv_err_set(err, FIV_EINPUT,
                           "--samples: a grid over %ld parameters needs n^%ld samples; %ld is not one (%ld or %ld is)",
                           dims, dims, samples, a, b);
    }
    d->u = malloc(sizeof(double) * (size_t)samples * (size_t)dims);
    if (!d->u) return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for %ld design points", samples);
    int rc = FIV_OK;
    switch (kind) {
    case FIV_DESIGN_GRID: grid_points(d); break;
    case FIV_DESIGN_SOBOL: rc = qrng_points(d, gsl_qrng_sobol); break;
    case FIV_DESIGN_HALTON: rc = qrng_points(d, gsl_qrng_halton); break;
    case FIV_DESIGN_NIEDERREITER: rc = qrng_points(d, gsl_qrng_niederreiter_2); break;
    case FIV_DESIGN_RANDOM: rc = random_points(d, seed); break;
    default: rc = FIV_EINPUT;
    }
    if (rc) {
        fiv_design_clear(d);
        return fiv_err_set(err, rc, "sweep: cannot draw the %s design (GSL: out of memory)", fiv_design_name(kind));
    }
    return FIV_OK;
}

void fiv_design_clear(fiv_design_t *d)
{
    free(d->u);
    d->u = NULL;
}
/* lo (1 - u) + hi u from the shortest decimals of lo and hi (the values as typed: "-0.6" reads to the
 * double whose shortest decimal is "-0.6"), computed at 256 bits and rounded once to the nearest double:
 * a grid's middle of -0.6:-0.3 is then -0.45 (the double arithmetic's roundings made it
 * -0.44999999999999996); u is the design's double. */
double fiv_design_value(const fiv_design_t *d, const fiv_vary_t *v, long k, long dim)
{
    double u = d->u[k * d->dims + dim];
    if (u == 0) return v->lo;
    if (u == 1) return v->hi;
    char lo_text[32], hi_text[32];
    fiv_shortest_decimal(lo_text, v->lo);
    fiv_shortest_decimal(hi_text, v->hi);
    mpfr_t lo, hi, x;
    mpfr_inits2(256, lo, hi, x, (mpfr_ptr)0);
    mpfr_set_str(lo, lo_text, 10, MPFR_RNDN);
    mpfr_set_str(hi, hi_text, 10, MPFR_RNDN);
    mpfr_sub(x, hi, lo, MPFR_RNDN);
    mpfr_mul_d(x, x, u, MPFR_RNDN);
    mpfr_add(x, x, lo, MPFR_RNDN);
    double out = mpfr_get_d(x, MPFR_RNDN);
    mpfr_clears(lo, hi, x, (mpfr_ptr)0);
    return out;
}
