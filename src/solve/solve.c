/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots of a model or a file by a method (solve.h): the evaluator chosen, the engine run (or GSL's
 * roots validated), the roots brought into s and the axis roots proven. */
#include "fiv/solve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/constants.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/gsl_roots.h"
#include "fiv/sources.h"
#include "fiv/stability.h"

const char *const fiv_method_names[] = {"auto", "aberth", "modal", "double", "gsl", NULL};

long fiv_roots_digits_within_cap(const fiv_roots_opts_t *o)
{
    return (long)floor(((double)fiv_roots_prec_cap(o, 1) - 64) / FIV_LOG2_10);
}

/* What the method needs besides the evaluator: the coefficients (gsl) and where they come from. */
typedef struct {
    fiv_eval_t ev;
    fiv_coef_source_t src;
    fiv_model_source_t ms;
    long var_log2;      /* the file's variable t = s / 2^var_log2 */
} setup_t;

/* GSL's roots of src (its coefficients at 128 bits), validated by the engine as they are: its nonzero
 * roots first, the exact zeros the evaluator's. */
static int gsl_validated(fiv_solution_t *s, const setup_t *u, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    fiv_cpoly_t c;
    int rc = u->src.get(u->src.ctx, &c, 128, err);
    if (rc) return rc;
    fiv_gsl_roots_t g;
    rc = fiv_gsl_roots(&g, &c, err);
    fiv_cpoly_clear(&c);
    if (rc) return rc;
    if (g.n - g.zero_roots != u->ev.degree)
        rc = fiv_err_set(err, FIV_ENUM, "GSL deflated %ld zero roots, the evaluator %ld", g.zero_roots, u->ev.zero_roots);
    if (!rc) rc = fiv_roots_validate(&s->roots, &u->ev, g.z, g.n - g.zero_roots, 0, o, err);
    if (!rc) {
        s->gsl_underflowed = g.underflowed;
        s->n_approx = g.n;
        s->approx = g.z; /* taken over */
        g.z = NULL, g.n = 0;
    }
    fiv_gsl_roots_clear(&g);
    return rc;
}

/* The double stage's approximations as it computed them (a cluster member's own value, not the
 * cluster's centre). */
static int keep_approx(fiv_solution_t *s)
{
    long n = s->roots.n;
    s->approx = malloc(sizeof(mpc_t) * (size_t)(n > 0 ? n : 1));
    if (!s->approx) return FIV_ENOMEM;
    for (long i = 0; i < n; i++) {
        mpc_init2(s->approx[i], mpfr_get_prec(mpc_realref(s->roots.r[i].approx)));
        mpc_set(s->approx[i], s->roots.r[i].approx, MPC_RNDNN);
    }
    s->n_approx = n;
    return FIV_OK;
}

/* The roots of t = s / 2^e given in s: exact, a power of two. */
static void to_s(fiv_solution_t *s, long e)
{
    if (!e) return;
    for (long i = 0; i < s->roots.n; i++) {
        fiv_root_t *r = &s->roots.r[i];
        mpc_mul_2si(r->z, r->z, e, MPC_RNDNN);
        mpc_mul_2si(r->approx, r->approx, e, MPC_RNDNN);
        mpfr_mul_2si(r->radius, r->radius, e, MPFR_RNDU);
    }
    for (long i = 0; i < s->n_approx; i++) mpc_mul_2si(s->approx[i], s->approx[i], e, MPC_RNDNN);
}

static int run(fiv_solution_t *s, setup_t *u, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    fiv_roots_opts_t ro = *o;
    ro.double_only = s->method == FIV_METHOD_DOUBLE;
    if (u->var_log2) ro.region_outside = NULL; /* the engine works in t = s / 2^M, the region is in s */
    int rc = s->method == FIV_METHOD_GSL ? gsl_validated(s, u, &ro, err) : fiv_roots_find(&s->roots, &u->ev, &ro, err);
    if (!rc && s->method == FIV_METHOD_DOUBLE && (rc = keep_approx(s)))
        rc = fiv_err_set(err, FIV_ENOMEM, "out of memory keeping %ld roots", s->roots.n);
    if (rc) return rc;
    s->what = u->ev.what;
    to_s(s, u->var_log2);
    if (s->axis_symmetric) {
        s->on_axis = calloc((size_t)(s->roots.n > 0 ? s->roots.n : 1), 1);
        if (!s->on_axis) return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld roots", s->roots.n);
        s->on_axis_count = fiv_roots_prove_on_axis(&s->roots, s->on_axis, o->digits);
    }
    return FIV_OK;
}

static void begin(fiv_solution_t *s, fiv_method_t method, setup_t *u)
{
    memset(s, 0, sizeof *s);
    memset(u, 0, sizeof *u);
    s->method = method;
    s->why = "as asked";
}

static int finish(fiv_solution_t *s, setup_t *u, int rc)
{
    fiv_eval_clear(&u->ev);
    if (rc) fiv_solution_clear(s);
    return rc;
}

int fiv_solve_model(fiv_solution_t *out, const fiv_model_t *m, fiv_func_t f, fiv_method_t method,
                    const fiv_roots_opts_t *o, fiv_err_t *err)
{
    setup_t u;
    begin(out, method, &u);
    out->axis_symmetric = fiv_model_axis_symmetric(m, f);
    if (fiv_charpoly_degree(m, f) <= 0) { /* a nonzero constant (one mode, rigid contact, D): no roots */
        out->what = "the exact model";
        out->method = method == FIV_METHOD_AUTO ? FIV_METHOD_ABERTH : method;
        return FIV_OK;
    }
    /* the library chooses for auto; double and gsl judge double results on the expansion */
    fiv_eval_kind_t kind = method == FIV_METHOD_AUTO ? FIV_EVAL_AUTO : method == FIV_METHOD_MODAL ? FIV_EVAL_MODAL
                                                                                                : FIV_EVAL_EXPANDED,
                    got;
    int rc = fiv_eval_model_init(&u.ev, m, f, kind, &got, &out->why, err);
    if (!rc && method == FIV_METHOD_AUTO) out->method = got == FIV_EVAL_MODAL ? FIV_METHOD_MODAL : FIV_METHOD_ABERTH;
    if (!rc && method == FIV_METHOD_GSL) rc = fiv_model_source_init(&u.ms, &u.src, m, f, err);
    if (!rc) rc = run(out, &u, o, err);
    return finish(out, &u, rc);
}

int fiv_solve_qpoly(fiv_solution_t *out, const fiv_qpoly_t *q, fiv_method_t method, const fiv_roots_opts_t *o,
                    fiv_err_t *err)
{
    setup_t u;
    begin(out, method == FIV_METHOD_AUTO ? FIV_METHOD_ABERTH : method, &u);
    if (method == FIV_METHOD_AUTO) out->why = "a file's exact coefficients";
    if (method == FIV_METHOD_MODAL)
        return fiv_err_set(err, FIV_EINPUT, "the modal form is a model's: a polynomial file has none");
    out->axis_symmetric = fiv_qpoly_axis_symmetric(q);
    fiv_qpoly_source_init(&u.src, q);
    u.var_log2 = q->var_log2;
    int rc = fiv_eval_poly_init(&u.ev, &u.src, err);
    if (!rc) rc = run(out, &u, o, err);
    return finish(out, &u, rc);
}

void fiv_solution_clear(fiv_solution_t *s)
{
    if (s->roots.r) fiv_roots_clear(&s->roots);
    for (long i = 0; i < s->n_approx; i++) mpc_clear(s->approx[i]);
    free(s->approx);
    free(s->on_axis);
    memset(s, 0, sizeof *s);
}
