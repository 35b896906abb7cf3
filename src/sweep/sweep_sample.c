/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One sample of a sweep (sweep.h): its model, its certified roots (and noise trials), their families,
 * their rows as printed. */
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"
#include "fiv/perturb.h"
#include "fiv/match.h"
#include "fiv/rootset.h"
#include "sweep_internal.h"

/* The roots of one sample as the rows need them: double centres, their radii, statuses; with trials,
 * each root's numerical spread and physical scale. */
typedef struct {
    long n;
    double complex *z;
    double *radius;
    fiv_root_status_t *status;
    double *spread, *scale; /* NULL without trials */
    fiv_rootset_t rs;
    fiv_perturb_t pr;
    int from_perturb;
} sample_roots_t;

static void sample_roots_clear(sample_roots_t *r)
{
    if (r->from_perturb) fiv_perturb_clear(&r->pr);
    else fiv_rootset_clear(&r->rs);
}

/* The sample's roots: the certified solve alone, or through the perturbation harness (which solves
 * the sample first and then its noise trials, seeded by the sample index: the same whoever runs it).
 * The harness's physical scale is its first-order prediction over the sweep's own ranges (no
 * physical cloud of its own: the sweep is that cloud). */
static int solve_sample(sample_roots_t *r, const fiv_sweep_plan_t *p, const fiv_model_t *m, long k, fiv_err_t *err)
{
    memset(r, 0, sizeof *r);
    if (p->o.trials == 0) {
        int rc = fiv_rootset_solve(&r->rs, m, p->f, p->o.digits, NULL, 0, err);
        if (rc) return rc;
        r->n = r->rs.n, r->z = r->rs.z, r->radius = r->rs.radius, r->status = r->rs.status;
        return FIV_OK;
    }
    fiv_perturb_opts_t po;
    fiv_perturb_opts_default(&po);
    po.noise = p->o.noise;
    po.trials = p->o.trials;
    po.seed = p->o.seed + (unsigned long)k;
    po.digits = p->o.digits;
    po.samples = 0; /* no physical cloud: only the prediction over the ranges below */
    po.threads = 1;
    for (long q = 0; q < p->o.nvary; q++) po.vary[q] = p->o.vary[q];
    po.nvary = p->o.nvary;
    int rc = fiv_perturb_run(&r->pr, m, p->f, &po, err);
    if (rc) return rc;
    r->from_perturb = 1;
    r->n = r->pr.n, r->z = r->pr.nominal, r->radius = r->pr.nominal_radius, r->status = r->pr.nominal_status;
    r->spread = r->pr.spread[FIV_CLOUD_NUMERICAL];
    r->scale = r->pr.pred_physical;
    return FIV_OK;
}

/* [lo, hi] holding (a - r) .. (a + r), and the same divided by 2 pi, rounded outward. */
static void disc_intervals(fiv_sweep_root_t *x, double complex z, double r)
{
    mpfr_t a, b, pi_lo, pi_hi;
    mpfr_inits2(53, a, b, (mpfr_ptr)0);
    mpfr_inits2(64, pi_lo, pi_hi, (mpfr_ptr)0);
    mpfr_const_pi(pi_lo, MPFR_RNDD);
    mpfr_const_pi(pi_hi, MPFR_RNDU);
    mpfr_mul_2ui(pi_lo, pi_lo, 1, MPFR_RNDD);
    mpfr_mul_2ui(pi_hi, pi_hi, 1, MPFR_RNDU);
    mpfr_set_d(a, creal(z), MPFR_RNDD);
    mpfr_sub_d(a, a, r, MPFR_RNDD);
    mpfr_set_d(b, creal(z), MPFR_RNDU);
    mpfr_add_d(b, b, r, MPFR_RNDU);
    x->growth_lo = mpfr_get_d(a, MPFR_RNDD);
    x->growth_hi = mpfr_get_d(b, MPFR_RNDU);
    mpfr_set_d(a, cimag(z), MPFR_RNDD);
    mpfr_sub_d(a, a, r, MPFR_RNDD);
    mpfr_set_d(b, cimag(z), MPFR_RNDU);
    mpfr_add_d(b, b, r, MPFR_RNDU);
    mpfr_div(a, a, mpfr_sgn(a) >= 0 ? pi_hi : pi_lo, MPFR_RNDD); /* the smallest quotient */
    mpfr_div(b, b, mpfr_sgn(b) >= 0 ? pi_lo : pi_hi, MPFR_RNDU); /* the largest */
    x->freq_lo = mpfr_get_d(a, MPFR_RNDD);
    x->freq_hi = mpfr_get_d(b, MPFR_RNDU);
    mpfr_clears(a, b, pi_lo, pi_hi, (mpfr_ptr)0);
}

/* Root i of r as its row and record fields. */
static int make_root(fiv_sweep_root_t *x, const sample_roots_t *r, long i, long family, double distance,
                     const fiv_sweep_plan_t *p)
{
    fiv_decimal_disc_t d;
    fiv_root_status_t printed;
    int rc = fiv_decimal_row_d(&d, &printed, r->z[i], r->radius[i], r->status[i], p->o.digits);
    if (rc) {
        fiv_decimal_disc_clear(&d);
        return rc;
    }
    x->family = family;
    x->stability = d.stability;
    x->uncertified = printed == FIV_ROOT_UNCERTIFIED;
    x->verdict = r->spread ? fiv_verdict_of(r->spread[i], r->scale[i]) : FIV_VERDICT_NONE;
    disc_intervals(x, r->z[i], r->radius[i]);
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        fiv_decimal_disc_clear(&d);
        return FIV_ENOMEM;
    }
    fprintf(f, "%ld,%.3e,%s,%s,%s,%s,%s,%s,%s,%.1f,%s", family, distance, d.re, d.im, d.radius, d.freq, d.re,
            fiv_root_status_name(printed), fiv_stability_name(d.stability), d.digits, d.freq_radius);
    if (r->spread) {
        double ratio = r->scale[i] > 0 ? r->spread[i] / r->scale[i] : INFINITY;
        fprintf(f, ",%.3e,%.3e,%.3e,%s", r->spread[i], r->scale[i], ratio, fiv_verdict_name(x->verdict));
    }
    int bad = ferror(f);
    if (fclose(f) || bad) {
        free(buf);
        buf = NULL;
    }
    fiv_decimal_disc_clear(&d);
    x->row = buf;
    return buf ? FIV_OK : FIV_ENOMEM;
}

/* The families of r's roots: matched to the centre roots' first-order positions at this sample. */
static int match_families(long *family, double *distance, const sample_roots_t *r, const fiv_sweep_plan_t *p,
                          const double *values)
{
    long nf = p->nfam, d = p->o.nvary;
    double complex *pred = malloc(sizeof(double complex) * (size_t)(nf + 1));
    if (!pred) return FIV_ENOMEM;
    for (long j = 0; j < nf; j++) {
        pred[j] = p->fam_z[j];
        for (long q = 0; q < d; q++) pred[j] += p->fam_dz[j * d + q] * fiv_sweep_offset(p, q, values[q]);
    }
    int rc = fiv_match_points(family, distance, r->z, r->n, pred, nf, 1.0);
    free(pred);
    return rc;
}

int fiv_sweep_sample_run(fiv_sweep_sample_t *s, const fiv_sweep_plan_t *p, long k, fiv_err_t *err)
{
    memset(s, 0, sizeof *s);
    s->sample = k;
    double values[FIV_SWEEP_VARY_MAX];
    for (long q = 0; q < p->o.nvary; q++) values[q] = fiv_design_value(&p->design, &p->o.vary[q], k, q);
    fiv_model_t m;
    int rc = fiv_sweep_model_at(&m, p, values, err);
    if (rc) return rc;
    sample_roots_t r;
    rc = solve_sample(&r, p, &m, k, err);
    fiv_model_clear(&m);
    if (rc == FIV_ENUM) { /* the sample's own numerical limit: recorded, the sweep goes on */
        s->failed = 1;
        return FIV_OK;
    }
    if (rc) return rc;
    long n = r.n;
    long *family = malloc(sizeof(long) * (size_t)(n + 1));
    double *distance = malloc(sizeof(double) * (size_t)(n + 1));
    long *ord = malloc(sizeof(long) * (size_t)(n + 1));
    s->roots = calloc((size_t)(n + 1), sizeof(fiv_sweep_root_t));
    rc = family && distance && ord && s->roots ? match_families(family, distance, &r, p, values) : FIV_ENOMEM;
    if (!rc) rc = fiv_order_by_frequency(ord, r.z, n);
    for (long i = 0; i < n && !rc; i++, s->n++) rc = make_root(&s->roots[i], &r, ord[i], family[ord[i]], distance[ord[i]], p);
    free(family);
    free(distance);
    free(ord);
    sample_roots_clear(&r);
    if (rc) {
        fiv_sweep_sample_clear(s);
        return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory at sample %ld", k);
    }
    return FIV_OK;
}

void fiv_sweep_sample_clear(fiv_sweep_sample_t *s)
{
    for (long i = 0; i < s->n; i++) free(s->roots[i].row);
    free(s->roots);
    s->roots = NULL;
    s->n = 0;
}
