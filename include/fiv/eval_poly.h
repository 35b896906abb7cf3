/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator on expanded coefficients: Horner's rule with a rigorous error bound in MPC and in
 * double-double (the floating-point certified tier), and a scaled Horner in double (each evaluation
 * rescales the variable by a power of two near |z| and the coefficients by their largest term, so it
 * never overflows whatever the coefficients' range). Exact zero roots (c_0 = c_1 = ... = 0) are
 * deflated and reported as zero_roots. */
#ifndef FIV_EVAL_POLY_H
#define FIV_EVAL_POLY_H

#include "fiv/cpoly.h"
#include "fiv/eval.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fills ev with the evaluator for src (src's context must outlive ev; release with fiv_eval_clear).
 * Fails for the zero polynomial and for a degree-0 polynomial (no roots: reported to the caller). */
int fiv_eval_poly_init(fiv_eval_t *ev, const fiv_coef_source_t *src, fiv_err_t *err);

/* The coefficients currently in use (at the last prepared precision), deflated of zero roots;
 * ev must come from fiv_eval_poly_init. */
const fiv_cpoly_t *fiv_eval_poly_coeffs(const fiv_eval_t *ev);

#ifdef __cplusplus
}
#endif

#endif
