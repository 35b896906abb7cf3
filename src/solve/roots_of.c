/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The convenience solves (solve.h): a model's or a coefficient source's evaluator, the engine, and the
 * evaluator released. Above both the factory (evaluator.h) and the engine (roots.h). */
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/solve.h"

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
