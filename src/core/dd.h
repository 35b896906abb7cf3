/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Double-double arithmetic (a value is hi + lo, |lo| <= ulp(hi) / 2), real and complex, for the
 * engine's floating-point certified tier: about 106 bits from plain IEEE doubles and fma.
 *
 * Rounding-error bounds used by the rigorous code (ddball.h). With u = 2^-53, the algorithms below
 * are those analysed by Joldes, Muller and Popescu ("Tight and rigorous error bounds for basic
 * building blocks of double-word arithmetic", ACM TOMS 2017): accurate addition <= 3u^2 + 13u^3,
 * multiplication with fma <= 5u^2, multiplication by a double <= 2u^2, and the Newton-corrected
 * division below about 10u^2 (each relative to the exact result of the operands as given). One bound,
 * FIV_DD_EPS = 2^-100 = 64 u^2, is used for every real operation: at least four times any of them, so
 * that a slip in a published constant, or a few units more from a variant, cannot break a certificate.
 * Complex operations follow from the real ones (FIV_DDC_*_EPS, derived where they are defined).
 * The bounds hold in the normal range; callers keep magnitudes within [2^-900, 2^900] or add an
 * absolute floor to their radii (ddball.h does both). */
#ifndef FIV_DD_H
#define FIV_DD_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "fiv/fp.h"

/* 2^k exactly, from its bits, for -1022 <= k <= 1023 (glibc's ldexp is a call per use). */
static inline double fiv_pow2(int k)
{
    uint64_t u = (uint64_t)(k + 1023) << 52;
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* x 2^k: a product by an exact power of two where 2^k is a normal double, else ldexp. */
static inline double fiv_ldexp(double x, int k) { return k >= -1022 && k <= 1023 ? x * fiv_pow2(k) : ldexp(x, k); }

/* frexp for normal numbers from the bits; zero, subnormals, infinities and NaN through frexp. */
static inline double fiv_frexp(double x, int *e)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    int be = (int)((u >> 52) & 0x7ff);
    if (be == 0 || be == 0x7ff) return frexp(x, e);
    *e = be - 1022;
    u = (u & ~((uint64_t)0x7ff << 52)) | ((uint64_t)1022 << 52);
    memcpy(&x, &u, sizeof x);
    return x;
}

#define FIV_DD_EPS 0x1p-100
/* Complex product: each part is a difference (or sum) of two real products, so its error is at most
 * eps_mul (|ac| + |bd|) + eps_add (|ac| + |bd|)(1 + eps_mul) <= 2.01 eps |x||y| (Cauchy-Schwarz:
 * |ac| + |bd| <= |x||y|); the modulus of the error is at most sqrt 2 times that: 2.85 eps < 2^-98.4. */
#define FIV_DDC_MUL_EPS 0x1p-98
/* Sum or difference of complex numbers: each part within eps of itself, so the modulus too. */
#define FIV_DDC_ADD_EPS 0x1p-100
/* Inverse 1/y = conj(y) / |y|^2: |y|^2 (two products, one sum of positive terms: within 3.01 eps)
 * then a division per part (eps): each part within 4.02 eps, the modulus within 4.02 eps / |y|. */
#define FIV_DDC_INV_EPS 0x1p-97

/* ---- error-free transformations ---- */

static inline void fiv_two_sum(double a, double b, double *s, double *e)
{
    *s = a + b;
    double bb = *s - a;
    *e = (a - (*s - bb)) + (b - bb);
}

/* Exact when |a| >= |b| (or a = 0). */
static inline void fiv_fast_two_sum(double a, double b, double *s, double *e)
{
    *s = a + b;
    *e = b - (*s - a);
}

/* a b + c rounded once where the processor has a fused multiply-add (the build adds -mfma when the
 * machine has one: without it, C's fma is a slow library call); otherwise rounded twice, which the
 * 64 u^2 bound above still covers for the products below. */
#ifdef __FMA__
#define FIV_FMA(a, b, c) __builtin_fma((a), (b), (c))
#else
#define FIV_FMA(a, b, c) ((a) * (b) + (c))
#endif

/* a b = p + e exactly: with fma, e = fma(a, b, -p); without, Dekker's product of halves (Veltkamp's
 * split), exact barring overflow of the split. */
static inline void fiv_two_prod(double a, double b, double *p, double *e)
{
    *p = a * b;
#ifdef __FMA__
    *e = __builtin_fma(a, b, -*p);
#else
    const double split = 134217729.0; /* 2^27 + 1 */
    double ca = split * a, cb = split * b;
    double ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    *e = ((ah * bh - *p) + ah * bl + al * bh) + al * bl;
#endif
}

/* ---- real ---- */

static inline fiv_dd_t fiv_dd_d(double a)
{
    fiv_dd_t r = {a, 0};
    return r;
}

static inline fiv_dd_t fiv_dd_add(fiv_dd_t x, fiv_dd_t y)
{
    double sh, sl, th, tl, vh, vl;
    fiv_two_sum(x.hi, y.hi, &sh, &sl);
    fiv_two_sum(x.lo, y.lo, &th, &tl);
    fiv_fast_two_sum(sh, sl + th, &vh, &vl);
    fiv_dd_t z;
    fiv_fast_two_sum(vh, tl + vl, &z.hi, &z.lo);
    return z;
}

static inline fiv_dd_t fiv_dd_neg(fiv_dd_t x)
{
    fiv_dd_t z = {-x.hi, -x.lo};
    return z;
}

static inline fiv_dd_t fiv_dd_sub(fiv_dd_t x, fiv_dd_t y) { return fiv_dd_add(x, fiv_dd_neg(y)); }

static inline fiv_dd_t fiv_dd_add_d(fiv_dd_t x, double a)
{
    double sh, sl;
    fiv_two_sum(x.hi, a, &sh, &sl);
    fiv_dd_t z;
    fiv_fast_two_sum(sh, x.lo + sl, &z.hi, &z.lo);
    return z;
}

static inline fiv_dd_t fiv_dd_mul(fiv_dd_t x, fiv_dd_t y)
{
    double ch, cl;
    fiv_two_prod(x.hi, y.hi, &ch, &cl);
    double t = FIV_FMA(x.hi, y.lo, x.lo * y.lo);
    t = FIV_FMA(x.lo, y.hi, t);
    fiv_dd_t z;
    fiv_fast_two_sum(ch, cl + t, &z.hi, &z.lo);
    return z;
}

static inline fiv_dd_t fiv_dd_mul_d(fiv_dd_t x, double a)
{
    double ch, cl;
    fiv_two_prod(x.hi, a, &ch, &cl);
    fiv_dd_t z;
    fiv_fast_two_sum(ch, FIV_FMA(x.lo, a, cl), &z.hi, &z.lo);
    return z;
}

/* x * 2^k, exact (no overflow or underflow assumed). */
static inline fiv_dd_t fiv_dd_ldexp(fiv_dd_t x, int k)
{
    fiv_dd_t z = {fiv_ldexp(x.hi, k), fiv_ldexp(x.lo, k)};
    return z;
}

/* x / y: a first quotient, the remainder x - q y in double-double, and a correction. */
static inline fiv_dd_t fiv_dd_div(fiv_dd_t x, fiv_dd_t y)
{
    double q1 = x.hi / y.hi;
    fiv_dd_t r = fiv_dd_sub(x, fiv_dd_mul_d(y, q1));
    double q2 = r.hi / y.hi;
    fiv_dd_t z;
    fiv_fast_two_sum(q1, q2, &z.hi, &z.lo);
    return z;
}

static inline double fiv_dd_abs_up(fiv_dd_t x) { return fabs(x.hi) + fabs(x.lo); }

/* ---- complex ---- */

static inline fiv_ddc_t fiv_ddc_make(fiv_dd_t re, fiv_dd_t im)
{
    fiv_ddc_t z = {re, im};
    return z;
}

static inline fiv_ddc_t fiv_ddc_d(double re, double im)
{
    fiv_ddc_t z = {{re, 0}, {im, 0}};
    return z;
}

static inline fiv_ddc_t fiv_ddc_add(fiv_ddc_t x, fiv_ddc_t y)
{
    return fiv_ddc_make(fiv_dd_add(x.re, y.re), fiv_dd_add(x.im, y.im));
}

static inline fiv_ddc_t fiv_ddc_sub(fiv_ddc_t x, fiv_ddc_t y)
{
    return fiv_ddc_make(fiv_dd_sub(x.re, y.re), fiv_dd_sub(x.im, y.im));
}

static inline fiv_ddc_t fiv_ddc_mul(fiv_ddc_t x, fiv_ddc_t y)
{
    fiv_dd_t re = fiv_dd_sub(fiv_dd_mul(x.re, y.re), fiv_dd_mul(x.im, y.im));
    fiv_dd_t im = fiv_dd_add(fiv_dd_mul(x.re, y.im), fiv_dd_mul(x.im, y.re));
    return fiv_ddc_make(re, im);
}

/* x times a real double-double a: two real products, each part within eps, the modulus too. */
static inline fiv_ddc_t fiv_ddc_mul_dd(fiv_ddc_t x, fiv_dd_t a)
{
    return fiv_ddc_make(fiv_dd_mul(x.re, a), fiv_dd_mul(x.im, a));
}

static inline fiv_ddc_t fiv_ddc_inv(fiv_ddc_t y)
{
    fiv_dd_t n = fiv_dd_add(fiv_dd_mul(y.re, y.re), fiv_dd_mul(y.im, y.im));
    return fiv_ddc_make(fiv_dd_div(y.re, n), fiv_dd_neg(fiv_dd_div(y.im, n)));
}

static inline fiv_ddc_t fiv_ddc_ldexp(fiv_ddc_t x, int k)
{
    return fiv_ddc_make(fiv_dd_ldexp(x.re, k), fiv_dd_ldexp(x.im, k));
}

/* Upper bound on |x|: |re| + |im| from the parts (at most sqrt 2 too large), rounded up. */
static inline double fiv_ddc_abs_up(fiv_ddc_t x)
{
    return (fiv_dd_abs_up(x.re) + fiv_dd_abs_up(x.im)) * (1 + 0x1p-50);
}

/* Upper bound on |x| within a few ulps of it: hypot of the high parts plus the low parts, rounded up.
 * Where a bound is raised to the n-th power (Horner's |z|^k), fiv_ddc_abs_up's factor up to sqrt 2
 * would grow to 2^(n/2). The squares' and the root's roundings (under 2^-52 relative) and hypot's
 * (within an ulp) are covered by the factor 1 + 2^-50, the sum's by the last one. */
static inline double fiv_ddc_modulus_up(fiv_ddc_t x)
{
    double q = x.re.hi * x.re.hi + x.im.hi * x.im.hi;
    double h = (q < 0x1p1000 && q > 0x1p-1000 ? sqrt(q) : hypot(x.re.hi, x.im.hi)) * (1 + 0x1p-50);
    double l = (fabs(x.re.lo) + fabs(x.im.lo)) * (1 + 0x1p-50);
    return (h + l) * (1 + 0x1p-52);
}

/* Lower bound on |x|: hypot of the high parts, less the low parts, rounded down; 0 at the worst. */
static inline double fiv_ddc_abs_down(fiv_ddc_t x)
{
    double q = x.re.hi * x.re.hi + x.im.hi * x.im.hi;
    /* the squares overflow or underflow far from 1: hypot is slower but exact enough there */
    double h = (q < 0x1p1000 && q > 0x1p-1000 ? sqrt(q) : hypot(x.re.hi, x.im.hi)) * (1 - 0x1p-50);
    double l = (fabs(x.re.lo) + fabs(x.im.lo)) * (1 + 0x1p-50);
    return h > l ? (h - l) * (1 - 0x1p-52) : 0;
}

#endif
