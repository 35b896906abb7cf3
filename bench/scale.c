/* Trivial preprocessing the double and ball solvers are given: exact zero roots deflated, and the
 * variable rescaled by a power of two (s = 2^M t, exact) so that the coefficients' binary exponents
 * have the smallest spread, which puts the roots t near the unit circle where GSL's balancing and
 * Arb's start points expect them. */
#include <limits.h>
#include <stdlib.h>

#include "bench.h"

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
    long *e = malloc(sizeof(long) * (size_t)(n + 1));
    long lo_m = 0, hi_m = 0;
    for (long k = low; k <= n; k++) e[k] = coef_exp(p, k);
    /* the spread max_k(e_k + M k) - min_k(e_k + M k) is convex in M: ternary search over integers */
    lo_m = -200000, hi_m = 200000;
    while (hi_m - lo_m > 2) {
        long m1 = lo_m + (hi_m - lo_m) / 3, m2 = hi_m - (hi_m - lo_m) / 3;
        long s1, s2;
        for (int w = 0; w < 2; w++) {
            long M = w ? m2 : m1, hi = LONG_MIN, lo = LONG_MAX;
            for (long k = low; k <= n; k++) {
                if (e[k] == LONG_MIN) continue;
                long v = e[k] + M * (k - low);
                hi = v > hi ? v : hi;
                lo = v < lo ? v : lo;
            }
            if (w) s2 = hi - lo;
            else s1 = hi - lo;
        }
        if (s1 <= s2) hi_m = m2;
        else lo_m = m1;
    }
    long best = lo_m, bests = LONG_MAX;
    for (long M = lo_m; M <= hi_m; M++) {
        long hi = LONG_MIN, lo = LONG_MAX;
        for (long k = low; k <= n; k++) {
            if (e[k] == LONG_MIN) continue;
            long v = e[k] + M * (k - low);
            hi = v > hi ? v : hi;
            lo = v < lo ? v : lo;
        }
        if (hi - lo < bests) bests = hi - lo, best = M;
    }
    free(e);
    return best;
}
