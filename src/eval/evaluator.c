/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator factory (evaluator.h). */
#include "fiv/evaluator.h"

#include "fiv/charpoly.h"
#include "fiv/eval_modal.h"
#include "fiv/eval_poly.h"

const char *fiv_eval_kind_name(fiv_eval_kind_t k)
{
    return k == FIV_EVAL_MODAL ? "modal" : k == FIV_EVAL_EXPANDED ? "aberth" : "auto";
}

int fiv_eval_model_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_eval_kind_t kind,
                        fiv_eval_kind_t *chosen, const char **why, fiv_err_t *err)
{
    fiv_eval_kind_t got = kind == FIV_EVAL_AUTO ? FIV_EVAL_MODAL : kind;
    const char *reason = kind == FIV_EVAL_AUTO ? "chosen: the modal form is the better conditioned" : "as asked";
    int rc;
    if (got == FIV_EVAL_MODAL) {
        fiv_err_t e;
        rc = fiv_eval_modal_init(ev, m, f, kind == FIV_EVAL_AUTO ? &e : err);
        if (rc == FIV_EINPUT && kind == FIV_EVAL_AUTO) { /* the modal form declined this model */
            got = FIV_EVAL_EXPANDED;
            reason = "chosen as the modal form declined the model (p(0) = 0 or a cancelling leading coefficient)";
            rc = fiv_eval_expanded_init(ev, m, f, err);
        } else if (rc && kind == FIV_EVAL_AUTO) {
            *err = e;
        }
    } else {
        rc = fiv_eval_expanded_init(ev, m, f, err);
    }
    if (chosen) *chosen = got;
    if (why) *why = reason;
    return rc;
}
