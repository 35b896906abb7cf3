/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A real polynomial with MPFR coefficients in ascending powers. */
#ifndef FIV_MPOLY_H
#define FIV_MPOLY_H

#include <mpfr.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long degree;      /* coefficients c[0..degree] */
    mpfr_t *c;        /* owned */
    mpfr_prec_t prec;
} fiv_mpoly_t;

/* Every function that allocates returns FIV_OK or FIV_ENOMEM; after a failure its output is as it was
 * (init: an empty polynomial, degree -1, that fiv_mpoly_clear accepts). */
int fiv_mpoly_init(fiv_mpoly_t *p, long degree, mpfr_prec_t prec); /* all coefficients 0 */
void fiv_mpoly_clear(fiv_mpoly_t *p);
/* Grows or shrinks to the given degree, new coefficients 0 (keeps the lower ones). */
int fiv_mpoly_set_degree(fiv_mpoly_t *p, long degree);
int fiv_mpoly_set(fiv_mpoly_t *dst, const fiv_mpoly_t *src); /* dst at its own precision */
void fiv_mpoly_swap(fiv_mpoly_t *a, fiv_mpoly_t *b);

/* r = a * b. r must not alias a or b. */
int fiv_mpoly_mul(fiv_mpoly_t *r, const fiv_mpoly_t *a, const fiv_mpoly_t *b);
/* r += x * s^shift * a */
int fiv_mpoly_addmul_shift(fiv_mpoly_t *r, const fiv_mpoly_t *a, const mpfr_t x, long shift);

#ifdef __cplusplus
}
#endif

#endif
