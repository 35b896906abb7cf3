/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv perturb through the plain-data entry points (fiv/plain.h): fiv_perturb_run on the model of the
 * call's options, its per-root summary as arrays, rows by frequency then growth as fiv perturb prints. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "plain_internal.h"

void fiv_plain_perturb_args_default(fiv_plain_perturb_args_t *a)
{
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    memset(a, 0, sizeof *a);
    a->noise = o.noise, a->trials = o.trials, a->seed = o.seed, a->samples = o.samples, a->digits = o.digits;
}

/* The library's options from a's, with the program's bounds on each. */
static int opts_of(fiv_perturb_opts_t *o, const fiv_plain_perturb_args_t *a, const fiv_model_t *m, fiv_err_t *err)
{
    fiv_perturb_opts_default(o);
    if (!(a->noise >= 0 && a->noise < 1)) return fiv_err_set(err, FIV_EINPUT, "noise: %g is not in [0, 1)", a->noise);
    if (a->trials < 0 || a->trials > 1000000) return fiv_err_set(err, FIV_EINPUT, "trials: %ld is outside 0..1000000", a->trials);
    if (a->samples < 1 || a->samples > 100000) return fiv_err_set(err, FIV_EINPUT, "samples: %ld is outside 1..100000", a->samples);
    if (a->digits < 1 || a->digits > 1000) return fiv_err_set(err, FIV_EINPUT, "digits: %ld is outside 1..1000", a->digits);
    if (a->threads < 0 || a->threads > 256) return fiv_err_set(err, FIV_EINPUT, "threads: %d is outside 0..256", a->threads);
    long max = (long)(sizeof o->vary / sizeof *o->vary);
    if (a->nvary < 0 || a->nvary > max || (a->nvary > 0 && !a->vary))
        return fiv_err_set(err, FIV_EINPUT, "vary: from 0 to %ld parameters", max);
    if (a->nvary > 0 && a->no_physical) return fiv_err_set(err, FIV_EINPUT, "vary: given with no physical cloud");
    for (long k = 0; k < a->nvary; k++) {
        fiv_err_t e;
        if (!a->vary[k] || fiv_vary_parse(&o->vary[k], a->vary[k], &e))
            return fiv_err_set(err, FIV_EINPUT, "vary %ld: %s", k, a->vary[k] ? e.msg : "no text");
    }
    o->nvary = a->nvary;
    o->noise = a->noise, o->trials = a->trials, o->seed = a->seed, o->samples = a->samples, o->digits = a->digits;
    o->threads = a->threads, o->table_rounding = a->table_rounding != 0, o->gaussian = a->gaussian != 0;
    if (o->nvary == 0 && !a->no_physical) fiv_perturb_vary_default(o, m);
    return FIV_OK;
}

void fiv_plain_perturb_free(fiv_plain_perturb_t *r)
{
    if (!r) return;
    double *d[] = {r->re, r->im, r->radius, r->numerical_spread, r->physical_spread, r->table_spread, r->kappa,
                   r->kappa_modal, r->pred_numerical, r->pred_physical};
    for (size_t k = 0; k < sizeof d / sizeof *d; k++) free(d[k]);
    free(r->verdict), free(r->stable_certain);
    free(r);
}

static int summary_of(fiv_plain_perturb_t **out, const fiv_perturb_t *p)
{
    long n = p->n;
    size_t sz = (size_t)(n > 0 ? n : 1);
    fiv_plain_perturb_t *r = calloc(1, sizeof *r);
    long *order = malloc(sz * sizeof *order);
    if (!r || !order) goto nomem;
    double **d[] = {&r->re, &r->im, &r->radius, &r->numerical_spread, &r->physical_spread, &r->table_spread, &r->kappa,
                    &r->kappa_modal, &r->pred_numerical, &r->pred_physical};
    for (size_t k = 0; k < sizeof d / sizeof *d; k++)
        if (!(*d[k] = malloc(sz * sizeof(double)))) goto nomem;
    r->verdict = malloc(sz * sizeof(char *));
    r->stable_certain = malloc(sz * sizeof(int));
    if (!r->verdict || !r->stable_certain || fiv_order_by_frequency(order, p->nominal, n)) goto nomem;
    r->n = n;
    for (long q = 0; q < n; q++) {
        long i = order[q];
        r->re[q] = creal(p->nominal[i]), r->im[q] = cimag(p->nominal[i]), r->radius[q] = p->nominal_radius[i];
        r->numerical_spread[q] = p->spread[FIV_CLOUD_NUMERICAL][i];
        r->physical_spread[q] = p->spread[FIV_CLOUD_PHYSICAL][i];
        r->table_spread[q] = p->spread[FIV_CLOUD_TABLE][i];
        r->kappa[q] = p->kappa[i], r->kappa_modal[q] = p->kappa_modal[i];
        r->pred_numerical[q] = p->pred_numerical[i], r->pred_physical[q] = p->pred_physical[i];
        r->verdict[q] = fiv_verdict_name(fiv_perturb_verdict(p, i));
        r->stable_certain[q] = fiv_perturb_stability_kept(p, FIV_CLOUD_NUMERICAL, i) &&
                               fiv_perturb_stability_kept(p, FIV_CLOUD_PHYSICAL, i) &&
                               fiv_perturb_stability_kept(p, FIV_CLOUD_TABLE, i);
    }
    for (int k = 0; k < FIV_CLOUDS; k++) r->trials[k] = p->members[k];
    free(order);
    *out = r;
    return FIV_OK;
nomem:
    free(order);
    fiv_plain_perturb_free(r);
    return FIV_ENOMEM;
}

int fiv_plain_model_perturb(fiv_plain_perturb_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                            const fiv_plain_perturb_args_t *pa, fiv_err_t *err)
{
    *out = NULL;
    fiv_plain_perturb_args_t def;
    if (!pa) fiv_plain_perturb_args_default(&def), pa = &def;
    fiv_model_t md;
    fiv_func_t f;
    int rc = fiv_plain_model_of(&md, &f, m, a, err);
    if (rc) return rc;
    fiv_perturb_opts_t po;
    fiv_perturb_t p;
    if (!(rc = opts_of(&po, pa, &md, err)) && !(rc = fiv_perturb_run(&p, &md, f, &po, err))) {
        if ((rc = summary_of(out, &p))) fiv_err_set(err, rc, "out of memory for %ld roots", p.n);
        fiv_perturb_clear(&p);
    }
    fiv_model_clear(&md);
    return rc;
}
