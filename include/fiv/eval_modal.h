/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator on the modal form: p(z) = F(z) Pf(z) (F = D, E1 or E2 from the modal sums, Pf the pole
 * factor, modal.h), never expanded. Double stage: the Newton ratio 1 / (F'/F + Pf'/Pf), O(N) per point.
 * Floating-point certified tier: the same sums in double-double balls; multiprecision: in MPC balls.
 * Every ball is built around the model's exact decimal numbers, so the error bound is for the exact
 * model, including the rounding of its inputs. Factors of p known in closed form (den_j of an inert
 * mode, one den_j of a rank-one mode in E1) are divided out and their roots reported as known roots.
 * Where a ball of some den_j(z) holds 0 (z on a pole), that point is evaluated by Horner on the model's
 * faithful expansion instead. Start points are the poles; the leading coefficient comes from its
 * closed form. A model whose p(0) may be 0, or whose leading coefficient may cancel, is declined
 * (FIV_EINPUT): the expansion handles it (evaluator.h does that choice). */
#ifndef FIV_EVAL_MODAL_H
#define FIV_EVAL_MODAL_H

#include "fiv/model.h"
#include "fiv/eval.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fills ev (release with fiv_eval_clear); m must outlive it. */
int fiv_eval_modal_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err);
/* Points evaluated by the expansion fallback (z on a pole), for tests and reports; ev from
 * fiv_eval_modal_init. */
long fiv_eval_modal_fallbacks(const fiv_eval_t *ev);

#ifdef __cplusplus
}
#endif

#endif
