/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Balls in double-double: a complex double-double centre and a double radius, an upper bound on the
 * distance to the exact value; real balls likewise. Every operation returns a ball that holds the
 * exact result for every choice of operands inside the operand balls (midpoint-radius arithmetic in
 * the manner of Rump's INTLAB and Arb, in floating point with rounding to nearest):
 *   - the centre's rounding error is bounded by the FIV_DD* constants of dd.h, relative to a rigorous
 *     upper bound of the centre's modulus;
 *   - the radius is formed from nonnegative terms in double, each rounding to nearest, at most eight
 *     roundings (8 2^-53 < 2^-49), so multiplying by 1 + 2^-48 rounds it up;
 *   - FIV_DDB_FLOOR is added to every radius: it covers any underflow of a result or of the low part
 *     of a centre (at most 2^-1074 absolute, propagated like any other error), which is why the bounds
 *     hold for every finite input; an overflow shows as a non-finite centre or radius, which callers
 *     test once at the end. */
#ifndef FIV_DDBALL_H
#define FIV_DDBALL_H

#include "dd.h"

#define FIV_DDB_UP (1 + 0x1p-48)
#define FIV_DDB_FLOOR 0x1p-1000

typedef struct {
    fiv_ddc_t c;
    double r;
} fiv_ddb_t;

typedef struct {
    fiv_dd_t c;
    double r;
} fiv_ddr_t;

static inline double fiv_ddb_round_up(double r) { return r * FIV_DDB_UP + FIV_DDB_FLOOR; }

static inline fiv_ddb_t fiv_ddb_make(fiv_ddc_t c, double r)
{
    fiv_ddb_t b = {c, r};
    return b;
}

static inline fiv_ddb_t fiv_ddb_exact(fiv_ddc_t c) { return fiv_ddb_make(c, 0); }

static inline int fiv_ddb_is_finite(const fiv_ddb_t *x)
{
    return isfinite(x->c.re.hi) && isfinite(x->c.im.hi) && isfinite(x->c.re.lo) && isfinite(x->c.im.lo) &&
           isfinite(x->r);
}

static inline fiv_ddb_t fiv_ddb_add(fiv_ddb_t x, fiv_ddb_t y)
{
    fiv_ddc_t c = fiv_ddc_add(x.c, y.c);
    return fiv_ddb_make(c, fiv_ddb_round_up(x.r + y.r + FIV_DDC_ADD_EPS * fiv_ddc_abs_up(c)));
}

static inline fiv_ddb_t fiv_ddb_sub(fiv_ddb_t x, fiv_ddb_t y)
{
    fiv_ddc_t c = fiv_ddc_sub(x.c, y.c);
    return fiv_ddb_make(c, fiv_ddb_round_up(x.r + y.r + FIV_DDC_ADD_EPS * fiv_ddc_abs_up(c)));
}

/* x + a for a real ball a */
static inline fiv_ddb_t fiv_ddb_add_r(fiv_ddb_t x, fiv_ddr_t a)
{
    fiv_ddc_t c = fiv_ddc_make(fiv_dd_add(x.c.re, a.c), x.c.im);
    return fiv_ddb_make(c, fiv_ddb_round_up(x.r + a.r + FIV_DD_EPS * fiv_dd_abs_up(c.re)));
}

static inline fiv_ddb_t fiv_ddb_mul(fiv_ddb_t x, fiv_ddb_t y)
{
    double ax = fiv_ddc_abs_up(x.c), ay = fiv_ddc_abs_up(y.c);
    fiv_ddc_t c = fiv_ddc_mul(x.c, y.c);
    return fiv_ddb_make(c, fiv_ddb_round_up(ax * y.r + ay * x.r + x.r * y.r + FIV_DDC_MUL_EPS * ax * ay));
}

/* x a for a real ball a */
static inline fiv_ddb_t fiv_ddb_mul_r(fiv_ddb_t x, fiv_ddr_t a)
{
    double ax = fiv_ddc_abs_up(x.c), aa = fiv_dd_abs_up(a.c) * (1 + 0x1p-50);
    fiv_ddc_t c = fiv_ddc_mul_dd(x.c, a.c);
    return fiv_ddb_make(c, fiv_ddb_round_up(ax * a.r + aa * x.r + x.r * a.r + FIV_DD_EPS * ax * aa));
}

/* x 2^k and -x: exact on the centre, the radius scaled exactly (before the floor). */
static inline fiv_ddb_t fiv_ddb_ldexp(fiv_ddb_t x, int k)
{
    return fiv_ddb_make(fiv_ddc_ldexp(x.c, k), fiv_ldexp(x.r, k) + FIV_DDB_FLOOR);
}

/* 2 x: exact (no overflow assumed; callers test finiteness at the end). */
static inline fiv_ddb_t fiv_ddb_mul2(fiv_ddb_t x)
{
    fiv_ddc_t c = {{2 * x.c.re.hi, 2 * x.c.re.lo}, {2 * x.c.im.hi, 2 * x.c.im.lo}};
    return fiv_ddb_make(c, 2 * x.r);
}

static inline fiv_ddb_t fiv_ddb_neg(fiv_ddb_t x)
{
    fiv_ddc_t c = fiv_ddc_make(fiv_dd_neg(x.c.re), fiv_dd_neg(x.c.im));
    return fiv_ddb_make(c, x.r);
}

/* 1/x. Returns 0 when the ball x may hold 0 (no finite inverse ball), 1 otherwise:
 * |1/(c + d) - 1/c| = |d| / (|c| |c + d|) <= r / (m (m - r)) with m <= |c|, plus the centre's rounding. */
static inline int fiv_ddb_inv(fiv_ddb_t *out, fiv_ddb_t x)
{
    double m = fiv_ddc_abs_down(x.c);
    double gap = (m - x.r) * (1 - 0x1p-50); /* a lower bound of m - r */
    if (!(gap > 0) || !isfinite(m)) return 0;
    fiv_ddc_t c = fiv_ddc_inv(x.c);
    double r = x.r / (m * gap) + FIV_DDC_INV_EPS / m;
    *out = fiv_ddb_make(c, fiv_ddb_round_up(r));
    return 1;
}

/* ---- real balls (the model's parameters) ---- */

static inline fiv_ddr_t fiv_ddr_make(fiv_dd_t c, double r)
{
    fiv_ddr_t b = {c, r};
    return b;
}

static inline fiv_ddr_t fiv_ddr_mul(fiv_ddr_t x, fiv_ddr_t y)
{
    double ax = fiv_dd_abs_up(x.c) * (1 + 0x1p-50), ay = fiv_dd_abs_up(y.c) * (1 + 0x1p-50);
    return fiv_ddr_make(fiv_dd_mul(x.c, y.c),
                        fiv_ddb_round_up(ax * y.r + ay * x.r + x.r * y.r + FIV_DD_EPS * ax * ay));
}

/* 1/x; returns 0 when the ball may hold 0. */
static inline int fiv_ddr_inv(fiv_ddr_t *out, fiv_ddr_t x)
{
    double m = (fabs(x.c.hi) - fabs(x.c.lo)) * (1 - 0x1p-50);
    double gap = (m - x.r) * (1 - 0x1p-50);
    if (!(gap > 0) || !isfinite(m)) return 0;
    fiv_dd_t one = {1, 0};
    *out = fiv_ddr_make(fiv_dd_div(one, x.c), fiv_ddb_round_up(x.r / (m * gap) + FIV_DD_EPS / m));
    return 1;
}

/* Upper and lower bounds on |value| over the ball. */
static inline double fiv_ddb_abs_up(const fiv_ddb_t *x) { return (fiv_ddc_abs_up(x->c) + x->r) * (1 + 0x1p-50); }

#endif
