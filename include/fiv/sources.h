/* Coefficient sources for the solver: the exact model (expanded again, faithfully, at each precision
 * asked) and a file's exact rational polynomial. */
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
int fiv_model_source_init(fiv_model_source_t *ms, fiv_coef_source_t *src, const fiv_model_t *m,
                          fiv_func_t f, fiv_err_t *err);

/* A rational polynomial (exact); q must outlive the source. */
void fiv_qpoly_source_init(fiv_coef_source_t *src, const fiv_qpoly_t *q);

/* p(s) = sum c_k s^k with c_k given as MPFR values taken as exact (e.g. double-rounded coefficients). */
void fiv_cpoly_from_mpoly(fiv_cpoly_t *out, const fiv_mpoly_t *p);

#ifdef __cplusplus
}
#endif

#endif
