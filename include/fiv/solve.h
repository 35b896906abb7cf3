/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every root of a model's or a polynomial file's characteristic polynomial by a chosen method, each with
 * its certified disc, in the variable s whatever the file's (a file in t = s / 2^M, as `fiv poly --prec
 * double` writes one when double would overflow, is solved in t and its roots rescaled exactly), the
 * roots on the imaginary axis proven there when p(-s) = +-p(s) (stability.h): the one call of `fiv roots`,
 * and of any program that wants what it prints.
 *
 * Methods:
 *   auto    a model: the library's evaluator (evaluator.h, the modal form unless it declines the model);
 *           a file: its exact coefficients
 *   aberth  the expanded coefficients (a model's expanded again, faithfully, at every precision asked)
 *   modal   the modal form, never expanded (a model only)
 *   double  the double-precision stage alone on the expanded coefficients (no escalation), its discs
 *           certified: as accurate as double coefficients allow, and the digits say how many are proven
 *   gsl     GSL's companion-matrix roots of the expanded coefficients (gsl_roots.h), validated as they are
 * For double and gsl the approximations themselves (before any disc moved a centre) are kept too, to be
 * judged by fiv_certify_of_model or fiv_certify_of_qpoly (certify.h). */
#ifndef FIV_SOLVE_H
#define FIV_SOLVE_H

#include "fiv/model.h"
#include "fiv/qpoly.h"
#include "fiv/cpoly.h"
#include "fiv/evaluator.h" /* fiv_eval_kind_t */
#include "fiv/roots.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { FIV_METHOD_AUTO = 0, FIV_METHOD_ABERTH, FIV_METHOD_MODAL, FIV_METHOD_DOUBLE, FIV_METHOD_GSL } fiv_method_t;

/* "auto", "aberth", "modal", "double", "gsl", in the enum's order, then NULL. */
extern const char *const fiv_method_names[];

typedef struct {
    fiv_roots_t roots;       /* in s; the engine's order (fiv_roots_sort sorts them) */
    char *on_axis;           /* [roots.n]: proven on the imaginary axis (only when axis_symmetric) */
    long on_axis_count;
    int axis_symmetric;      /* p(-s) = +-p(s) with real coefficients, decided exactly */
    fiv_method_t method;     /* the method used (auto resolved to aberth or modal) */
    const char *why;         /* why auto chose it, or "as asked" */
    const char *what;        /* what was certified: "the exact model", "the polynomial as given ..." */
    long gsl_underflowed;    /* gsl: nonzero coefficients that became 0 in double after scaling */
    long n_approx;           /* double, gsl: the approximations as computed, in s (else 0) */
    mpc_t *approx;
} fiv_solution_t;

/* o: the engine's options (digits, goal, want_cond ...; double_only is set for the double method).
 * out is initialised here (fiv_solution_clear); on failure it holds nothing. FIV_EINPUT for the modal
 * method on a file; FIV_ENUM when GSL cannot solve the polynomial (the message says why). */
int fiv_solve_model(fiv_solution_t *out, const fiv_model_t *m, fiv_func_t f, fiv_method_t method,
                    const fiv_roots_opts_t *o, fiv_err_t *err);
int fiv_solve_qpoly(fiv_solution_t *out, const fiv_qpoly_t *q, fiv_method_t method, const fiv_roots_opts_t *o,
                    fiv_err_t *err);
void fiv_solution_clear(fiv_solution_t *s);

/* The most significant digits the engine's precision cap lets it certify for these options (at least
 * the digits it asks when the cap allows them): a request beyond it is reported uncertified. */
long fiv_roots_digits_within_cap(const fiv_roots_opts_t *o);

/* Every root of model m's polynomial for f, certified as o asks (o NULL: 16 digits): the evaluator of
 * kind (fiv_eval_model_init), the engine, and the evaluator released. A model with no roots gives
 * out->n = 0. *chosen may be NULL. */
int fiv_roots_of_model(fiv_roots_t *out, const fiv_model_t *m, fiv_func_t f, fiv_eval_kind_t kind,
                       const fiv_roots_opts_t *o, fiv_eval_kind_t *chosen, fiv_err_t *err);

/* The same for a polynomial from a coefficient source (a file's exact rationals, a fixed cpoly). */
int fiv_roots_of_source(fiv_roots_t *out, const fiv_coef_source_t *src, const fiv_roots_opts_t *o, fiv_err_t *err);

#ifdef __cplusplus
}
#endif

#endif
