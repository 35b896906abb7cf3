/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The certified roots of a model (or of any coefficient source) as plain doubles with their radii:
 * what the study-level tools (reduce.h, locus.h) compare, match and plot. The roots themselves come
 * from the certified solver (roots.h) on the exact expansion (sources.h, eval_poly.h); only the final
 * copy is rounded to double, and the radius covers that rounding: |z_double - root| <= radius. From a
 * model whose roots are symmetric about the imaginary axis, those on it are proven there (stability.h). */
#ifndef FIV_ROOTSET_H
#define FIV_ROOTSET_H

#include <complex.h>
#include "fiv/cpoly.h"
#include "fiv/model.h"
#include "fiv/roots.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

typedef struct {
    long n;                     /* all roots, with multiplicity */
    long iterated;              /* the first `iterated` come from the Aberth iteration (the rest are exact zeros) */
    double complex *z;
    double *radius;             /* certified inclusion radius about z (absolute, rounded up); +inf when none */
    fiv_root_status_t *status;
    mpfr_prec_t prec_max;       /* highest working precision the solve needed */
} fiv_rootset_t;

/* Roots of the model's characteristic polynomial for f, certified to `digits` significant digits.
 * start: NULL, or approximations to start the iteration from (continuation), start_n of them; when
 * start_n differs from the number of iterated roots the solve starts afresh. Root i of the result
 * continues start[i] (the engine keeps the order of its start points). */
int fiv_rootset_solve(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long digits,
                      const double complex *start, long start_n, fiv_err_t *err);
/* The same from a coefficient source. */
int fiv_rootset_solve_source(fiv_rootset_t *rs, const fiv_coef_source_t *src, long digits,
                             const double complex *start, long start_n, fiv_err_t *err);
/* The same on an evaluator, with the engine's options o (digits, digits_each ...; o's own start is
 * replaced by start when start_n is ev's degree, else the solve starts afresh), the roots on the
 * imaginary axis proven there when axis (the polynomial known axis-symmetric: stability.h). */
int fiv_rootset_solve_eval(fiv_rootset_t *rs, const fiv_eval_t *ev, const fiv_roots_opts_t *o,
                           const double complex *start, long start_n, int axis, fiv_err_t *err);
void fiv_rootset_clear(fiv_rootset_t *rs);
/* A certified disc D(z, r) as a double centre *zd and the radius returned (rounded up), which covers
 * r and the rounding of z to *zd; +inf when r is not finite. */
double fiv_root_to_double(double complex *zd, const mpc_t z, const mpfr_t r);
/* The order every roots table prints: order[0..n) the indices of z by frequency (Im z), then growth
 * (Re z), then index. FIV_OK, or FIV_ENOMEM. */
int fiv_order_by_frequency(long *order, const double complex *z, long n);
/* Roots not certified to the digits asked (status other than ok). */
long fiv_rootset_uncertified(const fiv_rootset_t *rs);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
