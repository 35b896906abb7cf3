/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial with MPC coefficients (real or complex) at one precision, and the sources that
 * produce one at any precision: the coefficients are rounded again from their exact origin (a file's
 * rationals, the model's algebra) whenever the solver raises its precision. */
#ifndef FIV_CPOLY_H
#define FIV_CPOLY_H

#include <complex.h> /* before mpc.h, which then declares mpc_set_dc */
#include <mpc.h>
#include "fiv/error.h"
#include "fiv/mpoly.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long degree;
    mpc_t *c;          /* c[0..degree], owned */
    int is_real;       /* every imaginary part is zero */
    mpfr_prec_t prec;
    double coef_relerr; /* bound on |c_k - exact_k| / |exact_k| (0 when the values are exact) */
} fiv_cpoly_t;

/* FIV_OK, or FIV_ENOMEM leaving p empty (degree -1, clearable). */
int fiv_cpoly_init(fiv_cpoly_t *p, long degree, mpfr_prec_t prec);
void fiv_cpoly_clear(fiv_cpoly_t *p);
/* p(s) = sum c_k s^k with c_k given as MPFR values taken as exact (e.g. double-rounded coefficients). */
int fiv_cpoly_from_mpoly(fiv_cpoly_t *out, const fiv_mpoly_t *p);

/* Where coefficients come from. get() initialises out at precision prec. */
typedef struct {
    void *ctx;
    long degree;
    int is_real;
    int (*get)(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err);
    const char *what;  /* "the exact model", "the polynomial as given" ...: said in output */
} fiv_coef_source_t;

/* An M minimising max_k (e[k] + M k) - min_k (e[k] + M k) over the k = 0..n with e[k] != LONG_MIN
 * (e[k] a binary exponent of coefficient k; the spread is convex in M, searched over |M| <= 200000). */
long fiv_balance_exponent(const long *e, long n);
/* That spread, max_k (e[k] + M k) - min_k (e[k] + M k), at M (0 when every e[k] is LONG_MIN). */
long fiv_exponent_spread(const long *e, long n, long M);

#ifdef __cplusplus
}
#endif

#endif
