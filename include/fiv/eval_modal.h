/* The evaluator on the modal form: p(z) = F(z) Pf(z) (F = D, E1 or E2 from the modal sums, Pf the pole
 * factor, modal.h), never expanded. Double stage: the Newton ratio 1 / (F'/F + Pf'/Pf), O(N) per point.
 * Multiprecision: F and Pf in complex ball arithmetic (ball.h) from balls around the model's numbers, so
 * err bounds |computed p(z) - p_exact(z)| for the exact model, including the rounding of its inputs.
 * Where a ball of some den_j(z) holds 0 (z on a pole: a pole-zero cancellation), that point is
 * evaluated by Horner on the model's faithful expansion instead. The 64-bit expansion also gives the
 * start points, the condition numbers, and the leading coefficient. */
#ifndef FIV_EVAL_MODAL_H
#define FIV_EVAL_MODAL_H

#include "fiv/model.h"
#include "fiv/roots.h"

typedef struct fiv_eval_modal fiv_eval_modal_t;

/* m must outlive the evaluator. */
int fiv_eval_modal_new(fiv_eval_modal_t **em, fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err);
void fiv_eval_modal_free(fiv_eval_modal_t *em);
/* Points evaluated by the expansion fallback (z on a pole), for tests and reports. */
long fiv_eval_modal_fallbacks(const fiv_eval_modal_t *em);

#endif
