/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Signed doubles with an unbounded exponent, m 2^e (|m| in [1/2, 1), or m = 0 with e = 0), rounded to
 * nearest, and polynomials of them: the arithmetic of the characteristic polynomial's cheap expansion
 * (charpoly.c), whose coefficients span some 10^4 decades at 2500 modes. Each operation rounds once
 * to 53 bits, as MPFR at 53 bits would (an addend below half an ulp of the other is that rounding),
 * so the expansion's error bound at 53 bits holds for it. Several times cheaper than MPFR per
 * operation: no allocation, no limb loops. */
#ifndef FIV_SXPOLY_H
#define FIV_SXPOLY_H

#include <math.h>
#include <mpfr.h>

#include "dd.h"

typedef struct {
    double m;
    long e;
} fiv_sx_t;

typedef struct {
    long degree; /* coefficients c[0..degree] */
    fiv_sx_t *c; /* owned */
    long alloc;
} fiv_sxpoly_t;

static inline fiv_sx_t fiv_sx_zero(void)
{
    fiv_sx_t r = {0, 0};
    return r;
}

/* m 2^e normalised; |m| < 2 takes the fast paths, anything finite the slow one. */
static inline fiv_sx_t fiv_sx_norm(double m, long e)
{
    fiv_sx_t r = {m, e};
    double a = fabs(m);
    if (a >= 1 && a < 2) r.m = 0.5 * m, r.e = e + 1;
    else if (a >= 0.5 && a < 1) return r;
    else if (a >= 0.25 && a < 0.5) r.m = 2 * m, r.e = e - 1;
    else if (m == 0) r.e = 0;
    else {
        int k;
        r.m = fiv_frexp(m, &k);
        r.e = e + k;
    }
    return r;
}

static inline fiv_sx_t fiv_sx_d(double x) { return fiv_sx_norm(x, 0); }

/* Both normalised (or 0): |a.m b.m| in [1/4, 1), so one doubling at most; the same bits as fiv_sx_norm. */
static inline fiv_sx_t fiv_sx_mul(fiv_sx_t a, fiv_sx_t b)
{
    fiv_sx_t r = {a.m * b.m, a.e + b.e};
    if (fabs(r.m) >= 0.5) return r;
    if (r.m == 0) return fiv_sx_zero();
    r.m *= 2;
    r.e--;
    return r;
}

static inline fiv_sx_t fiv_sx_add(fiv_sx_t a, fiv_sx_t b)
{
    if (b.m == 0) return a;
    if (a.m == 0) return b;
    if (a.e < b.e) {
        fiv_sx_t t = a;
        a = b;
        b = t;
    }
    long d = a.e - b.e;
    if (d > 60) return a; /* |b| < 2^-60 |a|: below half an ulp of a, so a is a + b rounded */
    return fiv_sx_norm(a.m + b.m * fiv_pow2((int)-d), a.e);
}

static inline fiv_sx_t fiv_sx_neg(fiv_sx_t a)
{
    a.m = -a.m;
    return a;
}

static inline fiv_sx_t fiv_sx_abs(fiv_sx_t a)
{
    a.m = fabs(a.m);
    return a;
}

/* 1 / a (a != 0). */
static inline fiv_sx_t fiv_sx_inv(fiv_sx_t a) { return fiv_sx_norm(1 / a.m, -a.e); }

/* x rounded to nearest (53 bits); x finite. */
static inline fiv_sx_t fiv_sx_from_mpfr(const mpfr_t x)
{
    if (mpfr_zero_p(x)) return fiv_sx_zero();
    long e;
    double m = mpfr_get_d_2exp(&e, x, MPFR_RNDN);
    return fiv_sx_norm(m, e);
}

/* log2 |a| (-Inf for 0). */
static inline double fiv_sx_log2abs(fiv_sx_t a) { return a.m == 0 ? -INFINITY : log2(fabs(a.m)) + (double)a.e; }

/* As fiv_mpoly_t's functions (mpoly.h): FIV_OK or FIV_ENOMEM, the output as it was after a failure. */
int fiv_sxpoly_init(fiv_sxpoly_t *p, long degree); /* all coefficients 0 */
void fiv_sxpoly_clear(fiv_sxpoly_t *p);
int fiv_sxpoly_set_degree(fiv_sxpoly_t *p, long degree);
int fiv_sxpoly_set(fiv_sxpoly_t *dst, const fiv_sxpoly_t *src);
/* r += x * s^shift * a */
int fiv_sxpoly_addmul_shift(fiv_sxpoly_t *r, const fiv_sxpoly_t *a, fiv_sx_t x, long shift);

#endif
