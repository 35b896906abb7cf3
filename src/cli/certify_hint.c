/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv certify's hints for roots given for another polynomial than the one read. A `fiv poly --prec
 * double` file whose coefficients would overflow a double is written in t = s / 2^M (its '# variable'
 * line says M); a program that solves those coefficients finds roots in t, and given back as they are,
 * every one of them is judged wrong against the roots in s with nothing said about why. Coefficients in
 * numpy's order (highest power first) read in fiv's (ascending) are the reversed polynomial, whose roots
 * are the reciprocals: the values given are then near the reciprocals of the roots read. */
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

/* How many given values, multiplied by 2^e (and inverted, 1/z, when invert is set), lie within NEAR_REL
 * (relative) of some true root. */
static long near_roots(const fiv_cert_t *c, const fiv_given_roots_t *g, long e, int invert)
{
    long near = 0;
    for (long i = 0; i < g->n; i++) {
        double complex z = to_double(g->z[i]);
        z = ldexp(creal(z), (int)e) + I * ldexp(cimag(z), (int)e);
        if (invert) z = z != 0 ? 1 / z : INFINITY;
        if (!isfinite(creal(z)) || !isfinite(cimag(z))) continue;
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
    long as_given = near_roots(c, g, 0, 0), scaled = near_roots(c, g, var_log2, 0);
    if (scaled <= as_given || 2 * scaled < g->n) return;
    fprintf(out,
            "fiv certify: warning: %ld of the %ld given values are near roots once multiplied by 2^%ld (%ld as "
            "given): they look like roots of the file's scaled variable t = s / 2^%ld, not of s; give s = 2^%ld t\n",
            scaled, g->n, var_log2, as_given, var_log2, var_log2);
}

void cli_certify_order_hint(FILE *out, const fiv_cert_t *c, const fiv_given_roots_t *g, int descending)
{
    if (c->ok == g->n) return;
    long as_given = near_roots(c, g, 0, 0), inverted = near_roots(c, g, 0, 1);
    if (inverted <= as_given || 2 * inverted < g->n) return;
    fprintf(out,
            "fiv certify: warning: %ld of the %ld given values are near roots once inverted, 1/z (%ld as given): "
            "they look like roots of the coefficients in the other order; %s\n",
            inverted, g->n, as_given,
            descending ? "if the file lists the lowest power first (fiv's order), drop --descending"
                       : "if the file lists the highest power first (numpy's order: np.poly, np.polyfit), give --descending");
}
