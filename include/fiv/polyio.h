/* Readers for polynomial files: fiv's coef format, MPSolve's .pol inputs, MPSolve's .res roots. */
#ifndef FIV_POLYIO_H
#define FIV_POLYIO_H

#include <mpc.h>
#include <stddef.h>
#include "fiv/qpoly.h"

/* Reads a polynomial, detecting the format:
 *  - coef (what `fiv poly --format coef` writes): '#' comment lines, then one coefficient per line in
 *    ascending powers, "re" or "re im" (whitespace or comma separated); a comment line
 *    "# variable: t = s / 2^M" sets var_log2 = M (a remark in parentheses may follow, as fiv poly writes);
 *  - MPSolve legacy .pol: '!' comments, a type code [ds][rc][iqf], input precision, degree, coefficients
 *    (dense: n+1 values from degree 0; sparse: a count, then "degree value" entries; complex: re im;
 *    rational: numerator denominator);
 *  - MPSolve newer .pol: "Key = value;" / "Key;" header lines (Degree, Dense|Sparse, Real|Complex,
 *    Integer|Rational|FloatingPoint, Monomial, Precision), then coefficients as above.
 * A user-program .pol (type code starting with 'u', or no coefficients) is FIV_EINPUT with a clear message.
 * Every error is one line "PATH:LINE: what is wrong". Degree must be <= FIV_DEGREE_MAX. */
#define FIV_DEGREE_MAX 100000L
int fiv_poly_read(fiv_qpoly_t *p, const char *path, fiv_err_t *err);
int fiv_poly_parse(fiv_qpoly_t *p, const char *text, size_t len, const char *name, fiv_err_t *err);

/* Reads MPSolve .res reference roots, one "(re, im)" per line, at precision prec. *roots is allocated
 * (mpc_init2 each) and must be freed with fiv_res_free. */
int fiv_res_read(mpc_t **roots, size_t *n, const char *path, mpfr_prec_t prec, fiv_err_t *err);
void fiv_res_free(mpc_t *roots, size_t n);

#endif
