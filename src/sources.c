#include "fiv/sources.h"

#include <math.h>

static int model_get(void *ctx, fiv_cpoly_t *out, mpfr_prec_t prec, fiv_err_t *err)
{
    fiv_model_source_t *ms = ctx;
    fiv_mpoly_t p;
    int rc = fiv_charpoly_mp(&p, ms->m, ms->f, prec, NULL, err);
    if (rc) return rc;
    fiv_cpoly_from_mpoly(out, &p);
    out->coef_relerr = ldexp(1.0, 1 - (int)prec); /* faithful: within one ulp of the exact value */
    fiv_mpoly_clear(&p);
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
    (void)err;
    const fiv_qpoly_t *q = ctx;
    fiv_cpoly_init(out, q->degree, prec);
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

void fiv_cpoly_from_mpoly(fiv_cpoly_t *out, const fiv_mpoly_t *p)
{
    fiv_cpoly_init(out, p->degree, p->prec);
    for (long k = 0; k <= p->degree; k++) mpc_set_fr(out->c[k], p->c[k], MPC_RNDNN);
    out->is_real = 1;
    out->coef_relerr = 0;
}
