/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial with exact rational coefficients, as read from a file: the decimals in a file are
 * exact values (as MPSolve takes its input), so the solver can round them again at whatever
 * precision a root needs. */
#ifndef FIV_QPOLY_H
#define FIV_QPOLY_H

#include <gmp.h>
#include <mpfr.h>
#include <mpc.h>
#include "fiv/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long degree;      /* n >= 0 after trimming; coefficients 0..n */
    mpq_t *re;        /* n + 1 entries, owned */
    mpq_t *im;        /* n + 1 entries when is_complex, else NULL */
    int is_complex;
    long var_log2;    /* the file's variable is t = s / 2^var_log2 (0 for plain s): roots s = 2^var_log2 t */
    long trimmed;     /* vanishing leading coefficients removed when read */
} fiv_qpoly_t;

/* A polynomial of the given degree, every coefficient 0. */
int fiv_qpoly_init(fiv_qpoly_t *p, long degree, int is_complex);
void fiv_qpoly_clear(fiv_qpoly_t *p);

/* Drops vanishing leading coefficients (exactly zero), counting them in p->trimmed. */
void fiv_qpoly_trim(fiv_qpoly_t *p);

/* c = coefficient k rounded to nearest at c's precision. */
void fiv_qpoly_get_mpc(mpc_t c, const fiv_qpoly_t *p, long k);

/* Exact decimal text ("-1.25e-3", "7", "0.e-1756", "1/3") to a rational. Exponents beyond
 * +-FIV_DECIMAL_EXP_MAX are refused (FIV_EINPUT), so hostile input cannot exhaust memory. */
#define FIV_DECIMAL_EXP_MAX 100000L
int fiv_q_set_decimal(mpq_t q, const char *text, fiv_err_t *err);

#ifdef __cplusplus
}
#endif

#endif
