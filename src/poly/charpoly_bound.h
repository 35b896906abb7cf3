/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The expansion's rounding bound, one rule for its every arithmetic (charpoly.c, charpoly_log2abs.c). */
#ifndef FIV_CHARPOLY_BOUND_H
#define FIV_CHARPOLY_BOUND_H

#include <math.h>
#include <mpfr.h>

/* Bound on the relative error of the expansion's terms at working precision wp: the count of roundings
 * a term can pass through (this) times the unit roundoff 2^-wp, kept apart. Counted per mode: w_j^2
 * carries 7 roundings (f read, pi, f pi, squared), a quadratic factor's product then 1 more and its
 * additions 2, so 10 a quadratic; E1 with double poles multiplies by two quadratics and adds one product
 * (2): about 22 per mode, and the final products 8. 24N + 64 covers that with room (16N + 64 before
 * 2026-12-25 did not, past 9 modes). */
static inline double gamma_count(long n) { return (double)(24 * n + 64); }

/* The bound as a double, for wp <= 1000 (2^-wp is then a normal double). */
static inline double gamma_bound(long n, mpfr_prec_t wp) { return gamma_count(n) * ldexp(1.0, -(int)wp); }

#endif
