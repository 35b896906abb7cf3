/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Nonnegative magnitudes with an unbounded exponent, m 2^e (m in [1/2, 1), or m = 0, or m = +Inf), for
 * the bounds of the floating-point certified tier: |p(z)| of a degree-2000 polynomial, or a product of
 * 2000 distances, leaves double's range long before it leaves this one.
 * Every operation is directed: _up results are >= the exact result of the operands, _down <=. An
 * operation rounds once or twice to nearest (relative error <= 2^-52 together), and multiplying by
 * 1 +- 2^-50 then covers that and its own rounding, as m stays in the normal range. */
#ifndef FIV_XD_H
#define FIV_XD_H

#include <math.h>
#include <mpfr.h>

#include "dd.h"
#include "fiv/fp.h"

#define FIV_XD_UP (1 + 0x1p-50)
#define FIV_XD_DOWN (1 - 0x1p-50)

static inline fiv_xd_t fiv_xd_norm(double m, long e)
{
    fiv_xd_t r = {0, 0};
    if (m == 0) return r;
    if (!isfinite(m)) {
        r.m = INFINITY;
        return r;
    }
    int k;
    r.m = fiv_frexp(m, &k);
    r.e = e + k;
    return r;
}

/* Exact. x >= 0 (or +Inf). */
static inline fiv_xd_t fiv_xd_d(double x) { return fiv_xd_norm(x, 0); }

static inline int fiv_xd_is_zero(fiv_xd_t a) { return a.m == 0; }
static inline int fiv_xd_is_finite(fiv_xd_t a) { return isfinite(a.m); }

static inline fiv_xd_t fiv_xd_mul_up(fiv_xd_t a, fiv_xd_t b) { return fiv_xd_norm(a.m * b.m * FIV_XD_UP, a.e + b.e); }
static inline fiv_xd_t fiv_xd_mul_down(fiv_xd_t a, fiv_xd_t b)
{
    if (!isfinite(a.m) || !isfinite(b.m)) return fiv_xd_norm(a.m * b.m, 0);
    return fiv_xd_norm(a.m * b.m * FIV_XD_DOWN, a.e + b.e);
}
/* a / b; b = 0 gives +Inf (an upper bound that says nothing). */
static inline fiv_xd_t fiv_xd_div_up(fiv_xd_t a, fiv_xd_t b)
{
    if (b.m == 0 || !isfinite(a.m)) return fiv_xd_norm(INFINITY, 0);
    if (!isfinite(b.m)) return fiv_xd_norm(0, 0);
    return fiv_xd_norm(a.m / b.m * FIV_XD_UP, a.e - b.e);
}

static inline fiv_xd_t fiv_xd_mul_d_up(fiv_xd_t a, double x) { return fiv_xd_mul_up(a, fiv_xd_d(x)); }

/* a + b, upward: the smaller is aligned to the larger; when it falls out of double's range its whole
 * contribution (below 2^-1000 of the larger) is covered by adding 2^-1000 instead. */
static inline fiv_xd_t fiv_xd_add_up(fiv_xd_t a, fiv_xd_t b)
{
    if (a.m == 0) return b;
    if (b.m == 0) return a;
    if (!isfinite(a.m) || !isfinite(b.m)) return fiv_xd_norm(INFINITY, 0);
    if (a.e < b.e) {
        fiv_xd_t t = a;
        a = b;
        b = t;
    }
    long d = a.e - b.e;
    double small = d < 1000 ? fiv_ldexp(b.m, (int)-d) : 0x1p-1000;
    return fiv_xd_norm((a.m + small) * FIV_XD_UP, a.e);
}

/* a - b, downward (0 when b >= a). */
static inline fiv_xd_t fiv_xd_sub_down(fiv_xd_t a, fiv_xd_t b)
{
    if (b.m == 0) return a;
    if (!isfinite(b.m)) return fiv_xd_norm(0, 0);
    if (!isfinite(a.m)) return a;
    if (a.e < b.e) return fiv_xd_norm(0, 0);
    long d = a.e - b.e;
    double small = d < 1000 ? fiv_ldexp(b.m, (int)-d) * FIV_XD_UP : 0x1p-1000;
    double m = (a.m - small) * FIV_XD_DOWN;
    return fiv_xd_norm(m > 0 ? m : 0, a.e);
}

/* -1, 0, 1 as a <, =, > b. */
static inline int fiv_xd_cmp(fiv_xd_t a, fiv_xd_t b)
{
    if (a.m == 0 || b.m == 0 || !isfinite(a.m) || !isfinite(b.m) || a.e == b.e)
        return (a.m > b.m) - (a.m < b.m);
    return a.e > b.e ? 1 : -1;
}

/* log2 of a, for estimates only (not a bound). */
static inline double fiv_xd_log2(fiv_xd_t a) { return a.m == 0 ? -INFINITY : log2(a.m) + (double)a.e; }

/* As a double when in range: upward, +Inf beyond; downward, 0 below. */
static inline double fiv_xd_get_d_up(fiv_xd_t a)
{
    if (a.m == 0 || !isfinite(a.m)) return a.m;
    if (a.e > 1020) return INFINITY;
    if (a.e < -1000) return 0x1p-1000;
    return fiv_ldexp(a.m, (int)a.e);
}

/* Exact into an MPFR number (its precision >= 53), or +Inf. */
static inline void fiv_xd_get_mpfr(mpfr_t out, fiv_xd_t a)
{
    if (!isfinite(a.m)) {
        mpfr_set_inf(out, 1);
        return;
    }
    mpfr_set_d(out, a.m, MPFR_RNDU);
    mpfr_mul_2si(out, out, a.e, MPFR_RNDU);
}

/* From an MPFR number, rounded up or down (|x| is taken). */
static inline fiv_xd_t fiv_xd_from_mpfr(const mpfr_t x, int up)
{
    if (mpfr_zero_p(x)) return fiv_xd_norm(0, 0);
    if (!mpfr_number_p(x)) return fiv_xd_norm(INFINITY, 0);
    long e;
    double m = fabs(mpfr_get_d_2exp(&e, x, up ? MPFR_RNDA : MPFR_RNDZ));
    return fiv_xd_norm(m, e);
}

#endif
