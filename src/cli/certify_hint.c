/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv certify's hint for roots given in a file's scaled variable. A `fiv poly --prec double` file whose
 * coefficients would overflow a double is written in t = s / 2^M (its '# variable' line says M); a
 * program that solves those coefficients finds roots in t, and given back as they are, every one of
 * them is judged wrong against the roots in s with nothing said about why. */
#include <complex.h>
#include <math.h>

#include "cli.h"

/* The share of a relative distance a value may be from a root to count as near it: loose, as the
 * other program's roots of an ill-conditioned polynomial may be right to few digits. */
#define NEAR_REL 1e-3

static double complex to_double(const mpc_t z)
{
    return mpfr_get_d(mpc_realref(z), MPFR_RNDN) + I * mpfr_get_d(mpc_imagref(z), MPFR_RNDN);
}

/* How many given values, multiplied by 2^e, lie within NEAR_REL (relative) of some true root. */
static long near_roots(const fiv_cert_t *c, const fiv_given_roots_t *g, long e)
{
    long near = 0;
    for (long i = 0; i < g->n; i++) {
        double complex z = to_double(g->z[i]);
        z = ldexp(creal(z), (int)e) + I * ldexp(cimag(z), (int)e);
        for (long j = 0; j < c->truth.n; j++) {
            double complex w = to_double(c->truth.r[j].z);
            if (cabs(z - w) <= NEAR_REL * cabs(w)) {
                near++;
                break;
            }
        }
    }
    return near;
}

void cli_certify_scaled_hint(FILE *out, const fiv_cert_t *c, const fiv_given_roots_t *g, long var_log2)
{
    if (var_log2 == 0 || var_log2 < -1000 || var_log2 > 1000 || c->ok == g->n) return;
    long as_given = near_roots(c, g, 0), scaled = near_roots(c, g, var_log2);
    if (scaled <= as_given || 2 * scaled < g->n) return;
    fprintf(out,
            "fiv certify: warning: %ld of the %ld given values are near roots once multiplied by 2^%ld (%ld as "
            "given): they look like roots of the file's scaled variable t = s / 2^%ld, not of s; give s = 2^%ld t\n",
            scaled, g->n, var_log2, as_given, var_log2, var_log2);
}
