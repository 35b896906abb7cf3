/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/sources.h"

#include <math.h>

static int model_get(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err)
{
    fiv_model_source_t *ms = ctx;
    fiv_mpoly_t p;
    int rc = fiv_charpoly_mp(&p, ms->m, ms->f, prec, NULL, err);
    if (rc) return rc;
    rc = fiv_cpoly_from_mpoly(out, &p);
    fiv_mpoly_clear(&p);
    if (rc) return fiv_err_set(err, rc, "out of memory for %ld coefficients", ms->degree + 1);
    out->coef_relerr = ldexp(1.0, 1 - (int)prec); /* faithful: within one ulp of the exact value */
    return FIV_OK;
}

int fiv_model_source_init(fiv_model_source_t *ms, fiv_coef_source_t *src, const fiv_model_t *m,
                          fiv_func_t f, fiv_err_t *err)
{
    fiv_mpoly_t p;
    ms->m = m;
    ms->f = f;
    int rc = fiv_charpoly_mp(&p, m, f, 64, &ms->info, err);
    if (rc) return rc;
    ms->degree = p.degree;
    fiv_mpoly_clear(&p);
    src->ctx = ms;
    src->degree = ms->degree;
    src->is_real = 1;
    src->get = model_get;
    src->what = "the exact model";
    return FIV_OK;
}

static int qpoly_get(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err)
{
    const fiv_qpoly_t *q = ctx;
    if (fiv_cpoly_init(out, q->degree, prec))
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", q->degree + 1);
    for (long k = 0; k <= q->degree; k++) fiv_qpoly_get_mpc(out->c[k], q, k);
    out->is_real = !q->is_complex;
    out->coef_relerr = ldexp(1.5, -(int)prec); /* each part rounded to nearest */
    return FIV_OK;
}

void fiv_qpoly_source_init(fiv_coef_source_t *src, const fiv_qpoly_t *q)
{
    src->ctx = (void *)q;
    src->degree = q->degree;
    src->is_real = !q->is_complex;
    src->get = qpoly_get;
    src->what = "the polynomial as given (exact decimals)";
}

static int fixed_get(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err)
{
    const fiv_fixed_source_t *fs = ctx;
    if (fiv_cpoly_init(out, fs->p.degree, prec))
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", fs->p.degree + 1);
    int inexact = 0;
    for (long k = 0; k <= fs->p.degree; k++)
        inexact |= mpc_set(out->c[k], fs->p.c[k], MPC_RNDNN) != 0;
    out->is_real = fs->p.is_real;
    /* rounding to nearest: relative error of each part below 2^-prec, of the modulus below 2^(1/2-prec) */
    out->coef_relerr = fs->p.coef_relerr + (inexact ? ldexp(1.5, -(int)prec) : 0.0);
    return FIV_OK;
}

int fiv_fixed_source_init(fiv_fixed_source_t *fs, fiv_coef_source_t *src, const fiv_cpoly_t *p,
                          const char *what)
{
    if (fiv_cpoly_init(&fs->p, p->degree, p->prec)) return FIV_ENOMEM;
    for (long k = 0; k <= p->degree; k++) mpc_set(fs->p.c[k], p->c[k], MPC_RNDNN);
    fs->p.is_real = p->is_real;
    fs->p.coef_relerr = p->coef_relerr;
    src->ctx = fs;
    src->degree = p->degree;
    src->is_real = p->is_real;
    src->get = fixed_get;
    src->what = what;
    return FIV_OK;
}

void fiv_fixed_source_clear(fiv_fixed_source_t *fs) { fiv_cpoly_clear(&fs->p); }
