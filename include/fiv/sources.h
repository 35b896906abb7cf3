/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Coefficient sources for the solver: the exact model (expanded again, faithfully, at each precision
 * asked), a file's exact rational polynomial, and fixed coefficients taken as exact. */
#ifndef FIV_SOURCES_H
#define FIV_SOURCES_H

#include "fiv/charpoly.h"
#include "fiv/cpoly.h"
#include "fiv/qpoly.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The model's characteristic polynomial; ctx must outlive the source. */
typedef struct {
    const fiv_model_t *m;
    fiv_func_t f;
    long degree;
    fiv_charpoly_info_t info; /* from the first expansion */
} fiv_model_source_t;
/* Makes src the model m's polynomial of function f, with ms as its context (degree and info filled). */
int fiv_model_source_init(fiv_model_source_t *ms, fiv_coef_source_t *src, const fiv_model_t *m,
                          fiv_func_t f, fiv_err_t *err);

/* A rational polynomial (exact); q must outlive the source. */
void fiv_qpoly_source_init(fiv_coef_source_t *src, const fiv_qpoly_t *q);

/* A source over a fixed cpoly, whose values are taken as exact (they are copied; p stays the caller's). */
typedef struct {
    fiv_cpoly_t p;
} fiv_fixed_source_t;
int fiv_fixed_source_init(fiv_fixed_source_t *fs, fiv_coef_source_t *src, const fiv_cpoly_t *p,
                          const char *what); /* FIV_OK or FIV_ENOMEM (fs empty, clearable) */
void fiv_fixed_source_clear(fiv_fixed_source_t *fs);

#ifdef __cplusplus
}
#endif

#endif
