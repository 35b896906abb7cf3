/* SPDX-License-Identifier: GPL-3.0-or-later */
/* GSL's companion-matrix roots (gsl_poly_complex_solve: balanced Hessenberg QR) of a real polynomial,
 * the peer that `fiv roots --method gsl` and the benchmarks compare with. The preprocessing is trivial
 * and exact: zero roots deflated, the variable rescaled by a power of two, s = 2^M t, with M chosen so
 * that the coefficients' binary exponents have the smallest spread (the roots t near the unit circle,
 * where GSL's balancing expects them), the coefficients divided by a power of two so the largest is of
 * order one, then rounded to double. GSL gives no error estimate: its values are approximations, to
 * be judged (fiv gives them certified discs). */
#ifndef FIV_GSL_ROOTS_H
#define FIV_GSL_ROOTS_H

#include "fiv/cpoly.h" /* also fiv_balance_exponent */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long n;            /* roots: the degree */
    long zero_roots;   /* exact zero roots: the last zero_roots entries of z */
    long scale_log2;   /* M */
    mpc_t *z;          /* n roots in s, 53-bit: exactly 2^M times GSL's doubles, then the zeros */
    long underflowed;  /* nonzero coefficients that became 0 in double after scaling (GSL then solved a
                        * polynomial other than the one given: said, not hidden) */
} fiv_gsl_roots_t;


/* Solves p (real coefficients, any precision, taken as exact). out is initialised only on success.
 * Failures, each said as it is: FIV_EINPUT for complex coefficients; FIV_ENUM when the leading
 * coefficient underflows double even after scaling, when GSL's QR iteration does not converge (or
 * GSL reports another error, named), or when it returns values that are not finite; FIV_ENOMEM. */
int fiv_gsl_roots(fiv_gsl_roots_t *out, const fiv_cpoly_t *p, fiv_err_t *err);
void fiv_gsl_roots_clear(fiv_gsl_roots_t *g);

#ifdef __cplusplus
}
#endif

#endif
