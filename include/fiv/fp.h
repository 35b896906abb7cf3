/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plain floating-point types of the engine's floating-point certified tier, as an evaluator
 * sees them (roots.h): a double-double number (hi + lo, about 106 bits) and a nonnegative magnitude
 * with an unbounded exponent (m 2^e), for bounds that leave double's range. The arithmetic on them
 * is internal to the library (src/core/dd.h, src/core/xd.h). */
#ifndef FIV_FP_H
#define FIV_FP_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double hi, lo;
} fiv_dd_t;

typedef struct {
    fiv_dd_t re, im;
} fiv_ddc_t;

/* m 2^e with m in [1/2, 1), or m = 0, or m = +Inf */
typedef struct {
    double m;
    long e;
} fiv_xd_t;

#ifdef __cplusplus
}
#endif

#endif
