/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The polynomials fiv certify judges against, set up from a model or a file (certify.h). */
#include "fiv/certify.h"

#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/sources.h"

/* The model's double expansion (exponent unbounded) as exact 53-bit values. */
static int double_rounded(fiv_cpoly_t *out, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_xpoly_t x;
    int rc = fiv_charpoly_double(&x, m, f, err);
    if (rc) return rc;
    if (fiv_cpoly_init(out, x.degree, 53)) {
        fiv_xpoly_clear(&x);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", x.degree + 1);
    }
    for (long k = 0; k <= x.degree; k++) {
        mpc_set_d(out->c[k], x.mant[k], MPC_RNDNN);
        mpc_mul_2si(out->c[k], out->c[k], x.exp2[k], MPC_RNDNN);
    }
    out->is_real = 1;
    out->coef_relerr = 0;
    fiv_xpoly_clear(&x);
    return FIV_OK;
}

int fiv_certify_of_model(fiv_cert_t *out, const fiv_model_t *m, fiv_func_t f, mpc_t *z, long n,
                         const fiv_cert_opts_t *o, fiv_err_t *err)
{
    fiv_cpoly_t dbl;
    int rc = double_rounded(&dbl, m, f, err);
    if (rc) return rc;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    rc = fiv_fixed_source_init(&fs, &src, &dbl, "the model's coefficients rounded to double");
    fiv_cpoly_clear(&dbl);
    if (rc) return fiv_err_set(err, rc, "out of memory for the model's coefficients");
    fiv_eval_t given, exact;
    if (!(rc = fiv_eval_poly_init(&given, &src, err))) {
        if (!(rc = fiv_eval_model_init(&exact, m, f, FIV_EVAL_AUTO, NULL, NULL, err))) {
            rc = _fiv_certify(out, &given, &exact, z, n, o, err);
            fiv_eval_clear(&exact);
        }
        fiv_eval_clear(&given);
    }
    fiv_fixed_source_clear(&fs);
    return rc;
}

/* z, a value, a root or a radius times 2^e: exact. */
static void scale_all(mpc_t *z, long n, long e)
{
    for (long i = 0; i < n; i++) mpc_mul_2si(z[i], z[i], e, MPC_RNDNN);
}

static void scale_roots(fiv_roots_t *r, long e)
{
    for (long i = 0; i < r->n; i++) {
        mpc_mul_2si(r->r[i].z, r->r[i].z, e, MPC_RNDNN);
        mpfr_mul_2si(r->r[i].radius, r->r[i].radius, e, MPFR_RNDU);
    }
}

int fiv_certify_of_qpoly(fiv_cert_t *out, const fiv_qpoly_t *q, mpc_t *z, long n, const fiv_cert_opts_t *o,
                         fiv_err_t *err)
{
    fiv_coef_source_t src;
    fiv_qpoly_source_init(&src, q);
    fiv_eval_t given;
    int rc = fiv_eval_poly_init(&given, &src, err);
    if (rc) return rc;
    long e = q->var_log2;
    scale_all(z, n, -e); /* the values into t, and back after: the caller's, unchanged */
    rc = _fiv_certify(out, &given, NULL, z, n, o, err);
    scale_all(z, n, e);
    fiv_eval_clear(&given);
    if (rc) return rc;
    for (long i = 0; i < out->n_rows; i++) {
        mpc_mul_2si(out->row[i].z, out->row[i].z, e, MPC_RNDNN);
        mpfr_mul_2si(out->row[i].radius, out->row[i].radius, e, MPFR_RNDU);
    }
    scale_roots(&out->truth, e);
    scale_roots(&out->exact, e);
    return FIV_OK;
}
