/* Distances and modulus bounds rounded the safe way (bounds.h). */
#include "fiv/bounds.h"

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

void fiv_abs_horner_upper(mpfr_t out, mpfr_t *absc, long n, const mpc_t z)
{
    mpfr_t az;
    mpfr_init2(az, 64);
    mpc_abs(az, z, MPFR_RNDU);
    mpfr_set_zero(out, 1);
    for (long k = n; k >= 0; k--) {
        mpfr_mul(out, out, az, MPFR_RNDU);
        mpfr_add(out, out, absc[k], MPFR_RNDU);
    }
    mpfr_clear(az);
}
