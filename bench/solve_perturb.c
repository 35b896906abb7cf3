/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv perturb as a bench setting: the experiment on a model polynomial (100 coefficient-noise
 * trials at 2^-53 and 21 samples of mu over the paper's 0.4..0.6 in magnitude, every perturbed polynomial
 * certified to 20 digits, OpenMP's default threads), as `fiv perturb --trials 100` runs it. The roots
 * returned are the certified nominal roots, so the row's accuracy columns check them like any other. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "bench.h"
#include "fiv/perturb.h"

int bench_solve_perturb(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    (void)s;
    if (!p->model) {
        snprintf(msg, 256, "needs a model");
        return 2;
    }
    const fiv_model_t *m = p->model;
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    o.trials = BENCH_PERTURB_TRIALS;
    double a = 0.4 * (m->c.mu.d < 0 ? -1 : 1), b = 0.6 * (m->c.mu.d < 0 ? -1 : 1);
    strcpy(o.vary[0].name, "mu");
    o.vary[0].lo = fmin(a, b);
    o.vary[0].hi = fmax(a, b);
    o.nvary = 1;
    fiv_perturb_t r;
    fiv_err_t err;
    int rc = fiv_perturb_run(&r, m, (fiv_func_t)p->func, &o, &err);
    if (rc) {
        snprintf(msg, 256, "%.250s", err.msg);
        return rc;
    }
    bench_roots_init(out, r.n, 64);
    long uncertified = 0, limited = 0;
    for (long i = 0; i < r.n; i++) {
        mpfr_set_d(out->re[i], creal(r.nominal[i]), MPFR_RNDN);
        mpfr_set_d(out->im[i], cimag(r.nominal[i]), MPFR_RNDN);
        /* the nominal root rounded to double: its disc plus that rounding */
        double round = 0x1p-53 * cabs(r.nominal[i]);
        mpfr_set_d(out->rad[i], r.nominal_radius[i] + 2 * round, MPFR_RNDU);
        out->cond[i] = r.kappa[i];
        out->claimed[i] = 0; /* rounded to double: 16 digits are not claimed */
        for (long t = 0; t < r.members[FIV_CLOUD_NUMERICAL]; t++)
            uncertified += r.uncertified[FIV_CLOUD_NUMERICAL][t * r.n + i] != 0;
        double num = r.spread[FIV_CLOUD_NUMERICAL][i], phys = r.spread[FIV_CLOUD_PHYSICAL][i];
        limited += !(phys > 0) || num >= phys; /* fiv perturb's "numerically-limited" */
    }
    snprintf(out->info, sizeof out->info, "%ld noise trials + %ld mu samples; %ld roots numerically limited; %ld perturbed roots uncertified",
             r.members[FIV_CLOUD_NUMERICAL], r.members[FIV_CLOUD_PHYSICAL], limited, uncertified);
    fiv_perturb_clear(&r);
    return 0;
}
