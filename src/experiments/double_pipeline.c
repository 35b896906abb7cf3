/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's double pipeline rebuilt and judged (double_pipeline.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/double_pipeline.h"
#include "fiv/gsl_roots.h"
#include "fiv/match.h"
#include "fiv/stability.h"
#include "fiv/verdict.h"

/* The double expansion as a polynomial GSL's bridge takes: its coefficients exactly (mant 2^exp2). */
static int expanded_in_double(fiv_cpoly_t *p, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_xpoly_t x;
    int rc = fiv_charpoly_double(&x, m, f, err);
    if (rc) return rc;
    if (fiv_cpoly_init(p, x.degree, 64)) {
        fiv_xpoly_clear(&x);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory");
    }
    for (long k = 0; k <= x.degree; k++) {
        mpc_set_d(p->c[k], x.mant[k], MPC_RNDNN);
        mpfr_mul_2si(mpc_realref(p->c[k]), mpc_realref(p->c[k]), x.exp2[k], MPFR_RNDN); /* exact: 53 of 64 bits */
    }
    p->is_real = 1;
    fiv_xpoly_clear(&x);
    return FIV_OK;
}

static int pipeline_roots(fiv_double_pipeline_t *r, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    fiv_cpoly_t p;
    int rc = expanded_in_double(&p, m, f, err);
    if (rc) return rc;
    fiv_gsl_roots_t g;
    rc = fiv_gsl_roots(&g, &p, err);
    fiv_cpoly_clear(&p);
    if (rc) return rc;
    r->n = g.n;
    r->z = malloc(sizeof(double complex) * (size_t)(g.n + 1));
    if (!r->z) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    for (long k = 0; !rc && k < g.n; k++) r->z[k] = mpc_get_dc(g.z[k], MPC_RNDNN);
    fiv_gsl_roots_clear(&g);
    return rc;
}

int fiv_double_pipeline_run(fiv_double_pipeline_t *r, const fiv_model_t *m, fiv_func_t f, const double complex *cert,
                            const double *radius, const double *band_hz, long ncert, fiv_err_t *err)
{
    memset(r, 0, sizeof *r);
    int rc = pipeline_roots(r, m, f, err);
    r->ncert = ncert;
    size_t nc = (size_t)(ncert + 1);
    double *rel = malloc(sizeof(double) * nc);
    r->match = malloc(sizeof(long) * nc), r->error = malloc(sizeof(double) * nc), r->wrong = calloc(nc, sizeof(int));
    if (!rc && (!rel || !r->match || !r->error || !r->wrong)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    if (!rc && fiv_match_points(r->match, rel, cert, ncert, r->z, r->n, 1.0))
        rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    for (long i = 0; !rc && i < ncert; i++) {
        r->error[i] = NAN;
        if (r->match[i] < 0) continue;
        double complex w = r->z[r->match[i]];
        r->error[i] = fmax(0, cabs(w - cert[i]) - radius[i]);
        fiv_root_facts_t q = {0, 0, creal(cert[i]), band_hz[i], 0, NAN, 0};
        fiv_stability_t certified = fiv_stability_d(creal(cert[i]), radius[i]);
        fiv_stability_t claimed = creal(w) > 0 ? FIV_UNSTABLE : creal(w) < 0 ? FIV_STABLE : FIV_MARGINAL;
        r->wrong[i] = (certified != FIV_MARGINAL && claimed != certified) || fiv_root_spread_matters(&q, r->error[i]);
        r->nwrong += r->wrong[i];
    }
    free(rel);
    if (rc) fiv_double_pipeline_clear(r);
    return rc;
}

void fiv_double_pipeline_clear(fiv_double_pipeline_t *r)
{
    free(r->z), free(r->match), free(r->error), free(r->wrong);
    memset(r, 0, sizeof *r);
}
