/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The digits a disc certifies (disc.h). */
#include "fiv/disc.h"

#include <math.h>

#include "fiv/bounds.h"

double fiv_disc_digits(const mpc_t z, const mpfr_t r)
{
    if (!mpfr_number_p(r)) return 0;
    if (mpfr_zero_p(r)) return INFINITY;
    mpfr_t az, rel;
    mpfr_inits2(64, az, rel, (mpfr_ptr)0);
    fiv_abs_bound64(az, z, 0);
    mpfr_sub(az, az, r, MPFR_RNDD);
    double out = 0;
    if (mpfr_sgn(az) > 0) {
        /* rel = m 2^e, m in [1/2, 1): log10 in double (mpfr_log10 costs as much as a Horner step, and
         * the engine asks this of every root at every level), understated by 1e-9 to cover its rounding */
        mpfr_div(rel, r, az, MPFR_RNDU);
        long e;
        double m = mpfr_get_d_2exp(&e, rel, MPFR_RNDU);
        out = -(log10(m) + (double)e * 0.30102999566398119521) - 1e-9;
        if (out < 0) out = 0;
    }
    mpfr_clears(az, rel, (mpfr_ptr)0);
    return out;
}
