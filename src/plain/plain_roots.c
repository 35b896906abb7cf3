/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots and certify results of the plain-data entry points (fiv/plain.h): fiv_solve_qpoly's and
 * fiv_certify_of_qpoly's results as arrays, the texts those of the printed table (printed.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/certify.h"
#include "fiv/printed.h"
#include "fiv/region.h"
#include "fiv/rootset.h"
#include "fiv/stability.h"
#include "plain_internal.h"

void fiv_plain_opts_default(fiv_plain_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->digits = 16;
    o->method = "auto";
}

int fiv_plain_engine_opts(fiv_roots_opts_t *ro, fiv_method_t *method, fiv_region_t *region, int *has_region,
                          const fiv_plain_opts_t *o, fiv_err_t *err)
{
    *has_region = 0;
    fiv_plain_opts_t def;
    if (!o) fiv_plain_opts_default(&def), o = &def;
    if (o->digits < 1 || o->digits > 100000)
        return fiv_err_set(err, FIV_EINPUT, "digits: %ld is outside 1..100000", o->digits);
    const char *name = o->method ? o->method : "auto";
    int k = 0;
    while (fiv_method_names[k] && strcmp(fiv_method_names[k], name)) k++;
    if (!fiv_method_names[k])
        return fiv_err_set(err, FIV_EINPUT, "method: '%.40s' is not auto, aberth, modal, double or gsl", name);
    *method = (fiv_method_t)k;
    /* "unstable" is fiv roots --unstable: --region right, the roots not proven stable */
    if (o->region && fiv_region_parse(region, strcmp(o->region, "unstable") ? o->region : "right", err))
        return FIV_EINPUT;
    *has_region = o->region != NULL;
    fiv_roots_opts_default(ro);
    ro->digits = o->digits;
    ro->goal = o->isolate ? FIV_GOAL_ISOLATE : FIV_GOAL_DIGITS;
    ro->want_cond = 1;
    ro->double_only = *method == FIV_METHOD_DOUBLE;
    ro->cancel = o->cancel;
    if (*has_region) fiv_region_opts(ro, region);
    return FIV_OK;
}

void fiv_plain_roots_free(fiv_plain_roots_t *r)
{
    if (!r) return;
    char **texts[] = {r->re_text, r->im_text, r->radius_text, r->freq_text, r->freq_radius_text};
    for (size_t t = 0; t < sizeof texts / sizeof *texts; t++) {
        for (long i = 0; texts[t] && i < r->n; i++) free(texts[t][i]);
        free(texts[t]);
    }
    free(r->re), free(r->im), free(r->radius), free(r->status), free(r->digits), free(r->cluster_size);
    free(r->stability), free(r->real), free(r->on_axis), free(r->cond);
    free(r->status_text), free(r->stability_text), free(r->count_by);
    free(r);
}

static int roots_alloc(fiv_plain_roots_t *r, long n)
{
    size_t sz = (size_t)(n > 0 ? n : 1);
    r->n = n;
    r->re = malloc(sz * sizeof(double)), r->im = malloc(sz * sizeof(double)), r->radius = malloc(sz * sizeof(double));
    r->digits = malloc(sz * sizeof(double)), r->cond = malloc(sz * sizeof(double));
    r->status = malloc(sz * sizeof(int)), r->stability = malloc(sz * sizeof(int)), r->real = malloc(sz * sizeof(int));
    r->on_axis = malloc(sz * sizeof(int)), r->cluster_size = malloc(sz * sizeof(long));
    r->re_text = calloc(sz, sizeof(char *)), r->im_text = calloc(sz, sizeof(char *));
    r->radius_text = calloc(sz, sizeof(char *)), r->freq_text = calloc(sz, sizeof(char *));
    r->freq_radius_text = calloc(sz, sizeof(char *));
    r->status_text = malloc(sz * sizeof(char *)), r->stability_text = malloc(sz * sizeof(char *));
    r->count_by = malloc(sz * sizeof(char *));
    return r->re && r->im && r->radius && r->digits && r->cond && r->status && r->stability && r->real && r->on_axis &&
                   r->cluster_size && r->re_text && r->im_text && r->radius_text && r->freq_text && r->freq_radius_text &&
                   r->status_text && r->stability_text && r->count_by
               ? FIV_OK
               : FIV_ENOMEM;
}

/* Row k of r: root i of s as the printed table t has it. */
static int fill_row(fiv_plain_roots_t *r, long k, const fiv_solution_t *s, const fiv_printed_t *t, long i)
{
    const fiv_root_t *w = &s->roots.r[i];
    const fiv_decimal_disc_t *d = &t->disc[i];
    double complex zd;
    r->radius[k] = fiv_root_to_double(&zd, w->z, w->radius);
    r->re[k] = creal(zd), r->im[k] = cimag(zd);
    r->status[k] = (int)t->status[i];
    r->status_text[k] = fiv_root_status_name(t->status[i]);
    r->digits[k] = d->digits;
    r->cluster_size[k] = w->cluster_size;
    r->stability[k] = (int)d->stability;
    r->stability_text[k] = fiv_stability_name(d->stability);
    r->real[k] = w->is_real ? 1 : d->off_real_axis ? 0 : -1;
    r->on_axis[k] = s->on_axis && s->on_axis[i];
    r->cond[k] = w->cond;
    r->count_by[k] = fiv_printed_count_by(t, &s->roots, i);
    r->re_text[k] = strdup(d->re), r->im_text[k] = strdup(d->im), r->radius_text[k] = strdup(d->radius);
    r->freq_text[k] = strdup(d->freq), r->freq_radius_text[k] = strdup(d->freq_radius);
    return r->re_text[k] && r->im_text[k] && r->radius_text[k] && r->freq_text[k] && r->freq_radius_text[k] ? FIV_OK
                                                                                                          : FIV_ENOMEM;
}

/* The row of printed root i is left out: its printed disc lies in D(z, reach), proven outside the region
 * (fiv roots' rule, src/cli/print.c). */
static int outside(const fiv_region_t *region, const fiv_solution_t *s, const fiv_printed_t *t, long i)
{
    return region && fiv_region_disc_outside(region, s->roots.r[i].z, t->disc[i].reach);
}

int fiv_plain_roots_of(fiv_plain_roots_t **out, const fiv_solution_t *s, long digits, const fiv_region_t *region,
                       fiv_err_t *err)
{
    *out = NULL;
    long n = s->roots.n, kept = 0;
    fiv_plain_roots_t *r = calloc(1, sizeof *r);
    fiv_printed_t t = {0};
    int rc = r ? fiv_printed_init(&t, &s->roots, digits, s->method == FIV_METHOD_DOUBLE || s->method == FIV_METHOD_GSL)
               : FIV_ENOMEM;
    for (long k = 0; k < n && !rc; k++) kept += !outside(region, s, &t, t.order[k]);
    if (!rc) rc = roots_alloc(r, kept);
    for (long k = 0, row = 0; k < n && !rc; k++)
        if (!outside(region, s, &t, t.order[k])) rc = fill_row(r, row++, s, &t, t.order[k]);
    fiv_printed_clear(&t);
    if (rc) {
        fiv_plain_roots_free(r);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld roots", n);
    }
    r->method = fiv_method_names[s->method];
    r->why = s->why;
    r->what = s->what;
    r->prec_max = (long)s->roots.prec_max;
    r->region_out = n - kept;
    *out = r;
    return FIV_OK;
}

int fiv_plain_roots(fiv_plain_roots_t **out, const fiv_plain_poly_t *p, const fiv_plain_opts_t *o, fiv_err_t *err)
{
    *out = NULL;
    fiv_roots_opts_t ro;
    fiv_method_t method;
    fiv_region_t region;
    int has_region, rc = fiv_plain_engine_opts(&ro, &method, &region, &has_region, o, err);
    if (rc) return rc;
    if (method == FIV_METHOD_MODAL)
        return fiv_err_set(err, FIV_EINPUT, "method modal evaluates a model's modal form: a polynomial has none");
    fiv_solution_t s;
    if ((rc = fiv_solve_qpoly(&s, &p->q, method, &ro, err))) return rc;
    rc = fiv_plain_roots_of(out, &s, ro.digits, has_region ? &region : NULL, err);
    fiv_solution_clear(&s);
    return rc;
}

/* ---- certify ---- */

int fiv_plain_values(mpc_t **out, const double *re, const double *im, long n, fiv_err_t *err)
{
    *out = NULL;
    if (n <= 0 || !re) return fiv_err_set(err, FIV_EINPUT, "no values given");
    for (long i = 0; i < n; i++)
        if (!isfinite(re[i]) || (im && !isfinite(im[i])))
            return fiv_err_set(err, FIV_EINPUT, "value %ld is not a finite number", i);
    mpc_t *z = malloc(sizeof(mpc_t) * (size_t)n);
    if (!z) return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld values", n);
    for (long i = 0; i < n; i++) {
        mpc_init2(z[i], 53);
        mpc_set_d_d(z[i], re[i], im ? im[i] : 0.0, MPC_RNDNN); /* exact at 53 bits */
    }
    *out = z;
    return FIV_OK;
}

void fiv_plain_values_free(mpc_t *z, long n)
{
    for (long i = 0; z && i < n; i++) mpc_clear(z[i]);
    free(z);
}

void fiv_plain_cert_free(fiv_plain_cert_t *c)
{
    if (!c) return;
    free(c->given), free(c->status), free(c->status_text), free(c->digits), free(c->digits_exact), free(c->isolated);
    free(c->radius), free(c->true_re), free(c->true_im), free(c->true_radius), free(c->dominant);
    free(c);
}

static int cert_alloc(fiv_plain_cert_t *p, long n)
{
    size_t sz = (size_t)(n > 0 ? n : 1);
    p->n_rows = n;
    p->given = malloc(sz * sizeof(long)), p->digits = malloc(sz * sizeof(long)), p->digits_exact = malloc(sz * sizeof(long));
    p->status = malloc(sz * sizeof(int)), p->isolated = malloc(sz * sizeof(int));
    p->status_text = malloc(sz * sizeof(char *)), p->dominant = malloc(sz * sizeof(char *));
    p->radius = malloc(sz * sizeof(double)), p->true_re = malloc(sz * sizeof(double));
    p->true_im = malloc(sz * sizeof(double)), p->true_radius = malloc(sz * sizeof(double));
    return p->given && p->digits && p->digits_exact && p->status && p->isolated && p->status_text && p->dominant &&
                   p->radius && p->true_re && p->true_im && p->true_radius
               ? FIV_OK
               : FIV_ENOMEM;
}

int fiv_plain_cert_of(fiv_plain_cert_t **out, const fiv_cert_t *c, fiv_err_t *err)
{
    *out = NULL;
    fiv_plain_cert_t *p = calloc(1, sizeof *p);
    if (!p || cert_alloc(p, c->n_rows)) {
        fiv_plain_cert_free(p);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld rows", c->n_rows);
    }
    for (long i = 0; i < c->n_rows; i++) {
        const fiv_cert_row_t *w = &c->row[i];
        const fiv_root_t *t = w->truth >= 0 && w->truth < c->truth.n ? &c->truth.r[w->truth] : NULL;
        p->given[i] = w->given;
        p->status[i] = (int)w->status;
        p->status_text[i] = fiv_cert_status_name(w->status);
        p->digits[i] = w->digits, p->digits_exact[i] = w->digits_exact;
        p->isolated[i] = w->isolated;
        /* a given value is a double (exact): the disc about it needs only its radius rounded up */
        double complex tz;
        p->radius[i] = w->given >= 0 ? mpfr_get_d(w->radius, MPFR_RNDU) : fiv_root_to_double(&tz, w->z, w->radius);
        p->true_radius[i] = t ? fiv_root_to_double(&tz, t->z, t->radius) : INFINITY;
        p->true_re[i] = t ? creal(tz) : NAN, p->true_im[i] = t ? cimag(tz) : NAN;
        p->dominant[i] = fiv_cert_dominant_name(w->dominant);
    }
    p->ok = c->ok, p->cluster = c->cluster, p->wrong = c->wrong, p->missing = c->missing;
    p->truth_uncertified = c->truth_uncertified;
    p->given_what = c->given_what;
    *out = p;
    return FIV_OK;
}

int fiv_plain_certify(fiv_plain_cert_t **out, const fiv_plain_poly_t *p, const double *re, const double *im, long n,
                      const volatile int *cancel, fiv_err_t *err)
{
    *out = NULL;
    mpc_t *z;
    int rc = fiv_plain_values(&z, re, im, n, err);
    if (rc) return rc;
    fiv_cert_opts_t co;
    fiv_cert_opts_default(&co);
    co.cancel = cancel;
    fiv_cert_t c;
    rc = fiv_certify_of_qpoly(&c, &p->q, z, n, &co, err);
    if (!rc) {
        rc = fiv_plain_cert_of(out, &c, err);
        fiv_cert_clear(&c);
    }
    fiv_plain_values_free(z, n);
    return rc;
}
