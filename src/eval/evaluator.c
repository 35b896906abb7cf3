/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator factory and the convenience solves (evaluator.h). */
#include "fiv/evaluator.h"

#include <string.h>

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

/* A model whose polynomial is a nonzero constant (one mode, rigid contact, D) has no roots. */
static int no_roots(const fiv_model_t *m, fiv_func_t f) { return fiv_charpoly_degree(m, f) <= 0; }

int fiv_roots_of_model(fiv_roots_t *out, const fiv_model_t *m, fiv_func_t f, fiv_eval_kind_t kind,
                       const fiv_roots_opts_t *o, fiv_eval_kind_t *chosen, fiv_err_t *err)
{
    memset(out, 0, sizeof *out);
    if (no_roots(m, f)) {
        if (chosen) *chosen = kind;
        return FIV_OK;
    }
    fiv_roots_opts_t def;
    if (!o) {
        fiv_roots_opts_default(&def);
        o = &def;
    }
    fiv_eval_t ev;
    int rc = fiv_eval_model_init(&ev, m, f, kind, chosen, NULL, err);
    if (rc) return rc;
    rc = fiv_roots_find(out, &ev, o, err);
    fiv_eval_clear(&ev);
    return rc;
}

int fiv_roots_of_source(fiv_roots_t *out, const fiv_coef_source_t *src, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    memset(out, 0, sizeof *out);
    if (src->degree <= 0) return FIV_OK;
    fiv_roots_opts_t def;
    if (!o) {
        fiv_roots_opts_default(&def);
        o = &def;
    }
    fiv_eval_t ev;
    int rc = fiv_eval_poly_init(&ev, src, err);
    if (rc) return rc;
    rc = fiv_roots_find(out, &ev, o, err);
    fiv_eval_clear(&ev);
    return rc;
}
