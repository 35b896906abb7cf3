/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plan's first-order model of each family (sweep.h): dz/dtheta at the centre for every parameter,
 * in threads, and the plan made whole with them (fiv_sweep_plan_init). */
#include <math.h>
#include <stdlib.h>

#include "fiv/perturb.h"
#include "sweep_internal.h"

/* dz/dtheta of families [lo, hi) for parameter q, into column q of fam_dz (0 where not finite). */
static int families_dz(fiv_sweep_plan_t *p, long lo, long hi, long q, fiv_err_t *err)
{
    long d = p->o.nvary;
    const char *name = p->o.vary[q].name;
    double complex *g = malloc(sizeof(double complex) * (size_t)(hi - lo + 1));
    if (!g) return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for %ld roots", hi - lo);
    int rc = fiv_roots_dz_dtheta(g, &p->centre_model, p->f, name, fiv_model_param(&p->centre_model, name),
                                 p->fam_z + lo, hi - lo, err);
    for (long i = lo; !rc && i < hi; i++) {
        double complex x = g[i - lo];
        p->fam_dz[i * d + q] = isfinite(creal(x)) && isfinite(cimag(x)) ? x : 0;
    }
    free(g);
    return rc;
}

int fiv_sweep_plan_dz(fiv_sweep_plan_t *p, long lo, long hi, int threads, fiv_err_t *err)
{
    if (lo < 0 || hi > p->nfam || lo > hi)
        return fiv_err_set(err, FIV_EINPUT, "sweep: families %ld to %ld of %ld", lo, hi, p->nfam);
    /* a few pieces per thread, each with its own modal forms (built once per piece and parameter) */
    int nt = fiv_sweep_threads(threads);
    long pieces = hi - lo < 4L * nt ? hi - lo : 4L * nt, d = p->o.nvary;
    int rc = FIV_OK;
#pragma omp parallel num_threads(nt)
    {
#pragma omp for schedule(dynamic, 1)
        for (long t = 0; t < pieces * d; t++) {
            long c = t / d, q = t % d;
            fiv_err_t e;
            int r = families_dz(p, lo + (hi - lo) * c / pieces, lo + (hi - lo) * (c + 1) / pieces, q, &e);
#pragma omp critical(fiv_sweep_plan_dz)
            if (r && !rc) {
                rc = r;
                *err = e;
            }
        }
        mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    }
    return rc;
}

int fiv_sweep_plan_init(fiv_sweep_plan_t *p, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_opts_t *o,
                        fiv_err_t *err)
{
    int rc = fiv_sweep_plan_begin(p, m, f, o, err);
    if (!rc && (rc = fiv_sweep_plan_dz(p, 0, p->nfam, 0, err))) fiv_sweep_plan_clear(p);
    return rc;
}
