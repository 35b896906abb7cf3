/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The expansion's rounding bound, one rule for its every arithmetic (charpoly.c, charpoly_log2abs.c). */
#ifndef FIV_CHARPOLY_BOUND_H
#define FIV_CHARPOLY_BOUND_H

#include <math.h>
#include <mpfr.h>

/* Bound on the relative error of the expansion's terms at working precision wp: every term is a
 * product of at most 2N + 4 rounded factors built with a few roundings each, summed; a generous
 * count of roundings per term (this) times the unit roundoff 2^-wp, kept apart. */
static inline double gamma_count(long n) { return (double)(16 * n + 64); }

/* The bound as a double, for wp <= 1000 (2^-wp is then a normal double). */
static inline double gamma_bound(long n, mpfr_prec_t wp) { return gamma_count(n) * ldexp(1.0, -(int)wp); }

#endif
