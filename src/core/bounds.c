/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Distances and modulus bounds rounded the safe way (bounds.h). */
#include "fiv/bounds.h"

#include <float.h>
#include <math.h>

/* |a - b| with each part of the exact difference rounded by `parts` and the modulus by `modulus`. */
static void dist_rounded(mpfr_t out, const mpc_t a, const mpc_t b, mpfr_rnd_t parts, mpfr_rnd_t modulus)
{
    mpfr_t dr, di;
    mpfr_inits2(64, dr, di, (mpfr_ptr)0);
    mpfr_sub(dr, mpc_realref(a), mpc_realref(b), parts);
    mpfr_sub(di, mpc_imagref(a), mpc_imagref(b), parts);
    mpfr_hypot(out, dr, di, modulus);
    mpfr_clears(dr, di, (mpfr_ptr)0);
}

void fiv_dist_lower(mpfr_t out, const mpc_t a, const mpc_t b) { dist_rounded(out, a, b, MPFR_RNDZ, MPFR_RNDD); }
void fiv_dist_upper(mpfr_t out, const mpc_t a, const mpc_t b) { dist_rounded(out, a, b, MPFR_RNDA, MPFR_RNDU); }

void fiv_abs_bound64(mpfr_t out, const mpc_t z, int up)
{
    mpfr_rnd_t part = up ? MPFR_RNDA : MPFR_RNDZ, r = up ? MPFR_RNDU : MPFR_RNDD;
    mpfr_t x, y;
    mpfr_inits2(64, x, y, (mpfr_ptr)0);
    mpfr_set(x, mpc_realref(z), part);
    mpfr_set(y, mpc_imagref(z), part);
    mpfr_sqr(x, x, r);
    mpfr_sqr(y, y, r);
    mpfr_add(x, x, y, r);
    mpfr_sqrt(out, x, r);
    mpfr_clears(x, y, (mpfr_ptr)0);
}

void fiv_abs_horner_upper(mpfr_t out, mpfr_t *absc, long n, const mpc_t z)
{
    mpfr_t az;
    mpfr_init2(az, 64);
    fiv_abs_bound64(az, z, 1);
    mpfr_set_zero(out, 1);
    for (long k = n; k >= 0; k--) {
        mpfr_mul(out, out, az, MPFR_RNDU);
        mpfr_add(out, out, absc[k], MPFR_RNDU);
    }
    mpfr_clear(az);
}

double fiv_disc_double(double *re, double *im, const mpc_t z, const mpfr_t r)
{
    *re = mpfr_get_d(mpc_realref(z), MPFR_RNDN);
    *im = mpfr_get_d(mpc_imagref(z), MPFR_RNDN);
    double rd = mpfr_number_p(r) ? mpfr_get_d(r, MPFR_RNDU) : INFINITY;
    if (!isfinite(*re) || !isfinite(*im) || !isfinite(rd)) return INFINITY;
    /* each part rounded to nearest moves by at most 2^-53 of itself (or half the least subnormal); the
     * sums' own roundings are covered by the factor */
    return (rd + (fabs(*re) + fabs(*im)) * 0x1p-52 + DBL_TRUE_MIN) * (1 + 0x1p-50);
}
