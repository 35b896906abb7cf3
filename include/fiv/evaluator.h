/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Which evaluator a model's polynomial gets, decided once, in the library, for every caller (roots,
 * certify, perturb, locus, reduce, the study). The convenience calls that solve a model or a polynomial
 * from start to finish with it (fiv_roots_of_model, fiv_roots_of_source) are in solve.h, above the engine. */
#ifndef FIV_EVALUATOR_H
#define FIV_EVALUATOR_H

#include "fiv/cpoly.h"
#include "fiv/model.h"
#include "fiv/eval.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    FIV_EVAL_AUTO = 0,     /* the library's choice, below */
    FIV_EVAL_EXPANDED = 1, /* the faithful expansion, expanded again at every precision (eval_poly.h) */
    FIV_EVAL_MODAL = 2     /* the modal form, never expanded (eval_modal.h) */
} fiv_eval_kind_t;

const char *fiv_eval_kind_name(fiv_eval_kind_t k); /* "auto", "aberth" (the expansion), "modal" */

/* An evaluator for the characteristic polynomial of f for model m (m must outlive ev; release with
 * fiv_eval_clear). FIV_EVAL_AUTO takes the modal form, which is better conditioned than the expansion
 * and cheaper to evaluate at every degree, unless it declines the model (p(0) = 0, a leading
 * coefficient that may cancel): then the expansion. *chosen (may be NULL) receives the kind used and
 * *why (may be NULL) a phrase saying why it was chosen. */
int fiv_eval_model_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_eval_kind_t kind,
                        fiv_eval_kind_t *chosen, const char **why, fiv_err_t *err);

/* The expansion's evaluator for a model (FIV_EVAL_EXPANDED above). */
int fiv_eval_expanded_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err);

#ifdef __cplusplus
}
#endif

#endif
