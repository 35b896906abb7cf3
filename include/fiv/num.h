/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A real number as the user wrote it: its double value and its exact decimal text.
 * Multiprecision code reads the text again at the precision it needs (no detour through double). */
#ifndef FIV_NUM_H
#define FIV_NUM_H

#include <mpfr.h>
#include "fiv/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FIV_NUM_TEXT_MAX 80

typedef struct {
    double d;
    char text[FIV_NUM_TEXT_MAX]; /* a decimal accepted by strtod and mpfr_set_str, or "inf" */
    int is_inf;                  /* +infinity (only where the caller allows it, e.g. kn) */
} fiv_num_t;

/* Parses a finite decimal number ("1.5", "-2e-3", "+7"). Rejects empty text, trailing junk,
 * NaN, infinities, hexadecimal, overflow to +-inf in double, nonzero values below double's normal range
 * (2.2e-308: the double and multiprecision readings would differ), exponents beyond +-1000, and text
 * longer than FIV_NUM_TEXT_MAX-1. Messages show unprintable bytes of the text as '?'.
 * On failure returns FIV_EINPUT and puts a short reason (no location) in err. */
int fiv_num_parse(fiv_num_t *x, const char *text, fiv_err_t *err);

/* As fiv_num_parse but also accepts "inf" (any case) for +infinity. */
int fiv_num_parse_or_inf(fiv_num_t *x, const char *text, fiv_err_t *err);

/* x as a number with exact value: from its double (used for values computed, not typed). */
void fiv_num_from_double(fiv_num_t *x, double d);

/* rop = x rounded to nearest at rop's precision, read from the text. Infinity gives +Inf. */
void fiv_num_get_mpfr(mpfr_t rop, const fiv_num_t *x);

/* The shortest decimal that reads back to v (printf's %.15g, %.16g or %.17g). */
void fiv_shortest_decimal(char buf[32], double v);

#ifdef __cplusplus
}
#endif

#endif
