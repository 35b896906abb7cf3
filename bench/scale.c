/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Trivial preprocessing the double and ball solvers are given: exact zero roots deflated, and the
 * variable rescaled by a power of two (s = 2^M t, exact) so that the coefficients' binary exponents
 * have the smallest spread, which puts the roots t near the unit circle where GSL's balancing and
 * Arb's start points expect them. */
#include <complex.h> /* before mpc.h */
#include <limits.h>
#include <stdlib.h>

#include "bench.h"
#include "fiv/gsl_roots.h"

long bench_zero_roots(const bench_poly_t *p)
{
    long k = 0;
    while (k < p->degree && mpq_sgn(p->re[k]) == 0 && (!p->im || mpq_sgn(p->im[k]) == 0)) k++;
    return k;
}

/* log2 |c_k| roughly (the exponent of the larger part), or LONG_MIN for 0. */
static long coef_exp(const bench_poly_t *p, long k)
{
    long e = LONG_MIN;
    mpfr_t t;
    mpfr_init2(t, 32);
    for (int part = 0; part < 2; part++) {
        if (part && !p->im) break;
        mpq_srcptr c = part ? p->im[k] : p->re[k];
        if (mpq_sgn(c) == 0) continue;
        mpfr_set_q(t, c, MPFR_RNDN);
        long x = mpfr_get_exp(t);
        if (x > e) e = x;
    }
    mpfr_clear(t);
    return e;
}

long bench_balance_exponent(const bench_poly_t *p, long low)
{
    long n = p->degree;
    long *e = malloc(sizeof(long) * (size_t)(n - low + 1));
    if (!e) return 0; /* no scaling: still a valid choice */
    for (long k = low; k <= n; k++) e[k - low] = coef_exp(p, k);
    long M = fiv_balance_exponent(e, n - low); /* the library's search, shared with its GSL bridge */
    free(e);
    return M;
}
