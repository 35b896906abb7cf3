/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Readers for polynomial files: fiv's coef format, MPSolve's .pol inputs, MPSolve's .res roots. */
#ifndef FIV_POLYIO_H
#define FIV_POLYIO_H

#include <mpc.h>
#include <stddef.h>
#include "fiv/qpoly.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads a polynomial, detecting the format:
 *  - coef (what `fiv poly --format coef` writes): '#' comment lines, then one coefficient per line in
 *    ascending powers (descending with FIV_POLY_DESCENDING: numpy's order; never guessed), "re" or
 *    "re im" (blank separated); "re,im" only under a header line "re,im" (the first line that is not a
 *    comment), as a comma elsewhere is refused: "2,5" is a decimal comma far more often than 2 + 5i.
 *    A comment line "# variable: t = s / 2^M" sets var_log2 = M (a remark in parentheses may follow,
 *    as fiv poly writes);
 *  - MPSolve legacy .pol: '!' comments, a type code [ds][rc][iqf], input precision, degree, coefficients
 *    (dense: n+1 values from degree 0; sparse: a count, then "degree value" entries; complex: re im;
 *    type q, rational: each value a numerator and a denominator, two integers);
 *  - MPSolve newer .pol: "Key = value;" / "Key;" header lines (Degree, Dense|Sparse, Real|Complex,
 *    Integer|Rational|FloatingPoint, Monomial, Precision; each key, or one of its alternatives, once),
 *    then coefficients as above, each value one number (MPSolve's documentation writes a Rational one
 *    as p/q, "45/9"; without Real each coefficient is "re im").
 * A file holding more numbers than its degree (or its sparse count) needs is refused, naming the line
 * of the first surplus number: MPSolve would drop them, and a wrong header would be read silently as
 * another polynomial.
 * A user-program .pol (type code starting with 'u', or no coefficients) is FIV_EINPUT with a clear message.
 * A .pol lists its coefficients from degree 0 by definition: FIV_POLY_DESCENDING refuses it.
 * A UTF-8 byte order mark is skipped (UTF-16 and UTF-32 text is refused, naming its mark).
 * path "-" reads standard input, named "<stdin>" in messages.
 * Every error is one line "PATH:LINE: what is wrong". Degree must be <= FIV_DEGREE_MAX. */
#define FIV_DEGREE_MAX 100000L
enum { FIV_POLY_ASCENDING = 0, FIV_POLY_DESCENDING = 1 }; /* the order of a coef file's lines */
int fiv_poly_read(fiv_qpoly_t *p, const char *path, fiv_err_t *err);
int fiv_poly_parse(fiv_qpoly_t *p, const char *text, size_t len, const char *name, fiv_err_t *err);
int fiv_poly_read_order(fiv_qpoly_t *p, const char *path, int order, fiv_err_t *err);
int fiv_poly_parse_order(fiv_qpoly_t *p, const char *text, size_t len, const char *name, int order,
                         fiv_err_t *err);

/* Reads MPSolve .res reference roots, one "(re, im)" per line, at precision prec (path "-": standard
 * input; a UTF-8 byte order mark skipped). *roots is allocated (mpc_init2 each) and must be freed with
 * fiv_res_free. */
int fiv_res_read(mpc_t **roots, size_t *n, const char *path, mpfr_prec_t prec, fiv_err_t *err);
void fiv_res_free(mpc_t *roots, size_t n);

#ifdef __cplusplus
}
#endif

#endif
