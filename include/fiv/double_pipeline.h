/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's double pipeline, rebuilt as closely as its text allows: the characteristic polynomial's
 * coefficients expanded in IEEE double arithmetic (fiv_charpoly_double: every product and sum rounded
 * to 53 bits, as a double-precision expansion of the modal sums does), then the roots of that expanded
 * polynomial as companion-matrix eigenvalues (GSL's balanced Hessenberg QR, gsl_roots.h; its power-of-
 * two scaling is exact). Judged against certified roots of the exact model: each certified root's
 * pipeline partner (one-to-one, closest pairs first, match.h), the pipeline's error on it, and whether
 * the pipeline's value gives a wrong answer to that root's question (verdict.h's rule). */
#ifndef FIV_DOUBLE_PIPELINE_H
#define FIV_DOUBLE_PIPELINE_H

#include <complex.h>
#include "fiv/model.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

typedef struct {
    long n;                 /* the pipeline's roots (its degree) */
    double complex *z;      /* [n] the pipeline's roots, s */
    long ncert;             /* certified roots judged against */
    long *match;            /* [ncert] index into z of certified root i's partner, -1 when none */
    double *error;          /* [ncert] distance (1/s) from the partner to certified root i's disc; NaN when none */
    int *wrong;             /* [ncert] the partner answers root i's question wrongly: its stability differs from
                             * the certified one (read from the disc), or its error is large against the margin
                             * |growth| or the band (fiv_root_spread_matters) */
    long nwrong;
} fiv_double_pipeline_t;

/* Runs the pipeline on m's polynomial for f and judges it against cert[0..ncert) with radii (certified
 * discs of the same polynomial; band_hz[i] the distance in Hz from root i to its nearest other root).
 * FIV_OK; FIV_ENUM when GSL fails (said); FIV_ENOMEM. r is initialised here only on success. */
int fiv_double_pipeline_run(fiv_double_pipeline_t *r, const fiv_model_t *m, fiv_func_t f, const double complex *cert,
                            const double *radius, const double *band_hz, long ncert, fiv_err_t *err);
void fiv_double_pipeline_clear(fiv_double_pipeline_t *r);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
