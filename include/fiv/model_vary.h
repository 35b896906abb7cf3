/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A model with one named parameter (params.h) changed, and a parameter's value in a model: above both
 * the model (model.h) and the parameter table, which need not know each other's inside. */
#ifndef FIV_MODEL_VARY_H
#define FIV_MODEL_VARY_H

#include "fiv/error.h"
#include "fiv/model.h"
#include "fiv/params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A copy of src with parameter name set to value (f.MODE: that mode's frequency times value; zeta:
 * every mode's, the table's own zeta column included; a parameter that another follows does not move
 * it: see fiv_locus_opts_t.tie_kt). FIV_EINPUT for an unknown name or mode. */
int fiv_model_vary(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, fiv_err_t *err);
/* fiv_model_vary, and when tie, every parameter that follows name (kt following kn) set to value too. */
int fiv_model_vary_tied(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, int tie,
                        fiv_err_t *err);
/* The value of parameter name in m, as fiv_model_vary sets it (f.MODE: 1, the factor of no change;
 * zeta: the first mode's). NaN for an unknown name. */
double fiv_model_param(const fiv_model_t *m, const char *name);

#ifdef __cplusplus
}
#endif

#endif
