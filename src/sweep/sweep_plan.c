/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plan of a sweep (sweep.h): options, the design, the centre model whose roots name the families,
 * the fingerprint that ties checkpoints to the plan. The families' dz/dtheta, computed in threads, are
 * in sweep_plan_dz.c, above the driver's thread count; the samples (sweep_sample.c), their records and
 * the driver (sweep_block.c) stand on this file. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/params.h"
#include "fiv/rootset.h"
#include "sweep_internal.h"

void fiv_sweep_opts_default(fiv_sweep_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->design = FIV_DESIGN_SOBOL;
    o->samples = 64;
    o->seed = 1;
    o->noise = 0x1p-53;
    o->digits = 16;
}

unsigned long long fiv_sweep_hash(unsigned long long h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 0x100000001b3ULL;
    return h;
}

int fiv_sweep_model_at(fiv_model_t *out, const fiv_sweep_plan_t *p, const double *values, fiv_err_t *err)
{
    fiv_model_t cur;
    int rc = fiv_model_vary(&cur, &p->base, p->o.vary[0].name, values[0], err);
    for (long q = 1; !rc && q < p->o.nvary; q++) {
        fiv_model_t next;
        rc = fiv_model_vary(&next, &cur, p->o.vary[q].name, values[q], err);
        fiv_model_clear(&cur);
        cur = next;
    }
    if (!rc) *out = cur;
    return rc;
}

double fiv_sweep_offset(const fiv_sweep_plan_t *p, long q, double v)
{
    double c = p->centre[q];
    return strncmp(p->o.vary[q].name, "f.", 2) ? v - c : v / c - 1;
}

/* Everything a sample's result depends on, hashed: the model as solved, the function, the design and
 * the per-sample options. */
static unsigned long long fingerprint(const fiv_sweep_plan_t *p)
{
    char buf[512];
    unsigned long long h = FIV_SWEEP_HASH_INIT;
#define HASH_TEXT(...) (snprintf(buf, sizeof buf, __VA_ARGS__), h = fiv_sweep_hash(h, buf, strlen(buf) + 1))
    HASH_TEXT("fiv sweep 1 %s %d", fiv_func_name(p->f), p->base.reduced_poles);
    for (size_t j = 0; j < p->base.table.n; j++) {
        const fiv_mode_t *md = &p->base.table.modes[j];
        HASH_TEXT("%s %s %s %s %s %s", md->name, md->f_hz.text, md->a11.text, md->a12.text, md->a22.text, md->zeta.text);
    }
    char contact[512] = ""; /* every contact parameter of the table (params.h), as given, in its order */
    for (size_t k = 0, n = 0; k < fiv_param_count; k++) {
        const fiv_num_t *x = fiv_param_num_const(&fiv_param_table[k], &p->base.c);
        size_t len = strlen(contact);
        if (x) snprintf(contact + len, sizeof contact - len, "%s%s", n++ ? " " : "", x->text);
    }
    HASH_TEXT("%s", contact);
    for (long q = 0; q < p->o.nvary; q++) HASH_TEXT("%s %a %a", p->o.vary[q].name, p->o.vary[q].lo, p->o.vary[q].hi);
    HASH_TEXT("%s %ld %lu %ld %a %ld", fiv_design_name(p->o.design), p->o.samples, p->o.seed, p->o.trials, p->o.noise,
              p->o.digits);
#undef HASH_TEXT
    return h;
}

/* The centre model's roots: the families, in order of frequency, then growth (their moves: plan_dz). */
static int centre_roots(fiv_sweep_plan_t *p, fiv_err_t *err)
{
    fiv_rootset_t rs;
    int rc = fiv_rootset_solve(&rs, &p->centre_model, p->f, p->o.digits, NULL, 0, err);
    if (rc) return rc;
    long n = rs.n, d = p->o.nvary;
    p->nfam = n;
    p->fam_z = malloc(sizeof(double complex) * (size_t)(n + 1));
    p->fam_radius = malloc(sizeof(double) * (size_t)(n + 1));
    p->fam_status = malloc(sizeof(fiv_root_status_t) * (size_t)(n + 1));
    p->fam_dz = calloc((size_t)(n * d + 1), sizeof(double complex));
    long *ord = malloc(sizeof(long) * (size_t)(n + 1));
    if (!p->fam_z || !p->fam_radius || !p->fam_status || !p->fam_dz || !ord || fiv_order_by_frequency(ord, rs.z, n)) {
        free(ord);
        fiv_rootset_clear(&rs);
        return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for %ld roots", n);
    }
    for (long i = 0; i < n; i++) {
        p->fam_z[i] = rs.z[ord[i]];
        p->fam_radius[i] = rs.radius[ord[i]];
        p->fam_status[i] = rs.status[ord[i]];
    }
    free(ord);
    fiv_rootset_clear(&rs);
    return FIV_OK;
}

int fiv_sweep_plan_begin(fiv_sweep_plan_t *p, const fiv_model_t *m, fiv_func_t f, const fiv_sweep_opts_t *o,
                         fiv_err_t *err)
{
    memset(p, 0, sizeof *p);
    p->f = f;
    p->o = *o;
    if (o->nvary < 1 || o->nvary > FIV_SWEEP_VARY_MAX)
        return fiv_err_set(err, FIV_EINPUT, "sweep: give 1 to %d --vary parameters (got %ld)", FIV_SWEEP_VARY_MAX,
                           o->nvary);
    for (long q = 0; q < o->nvary; q++)
        for (long r = 0; r < q; r++)
            if (!strcmp(o->vary[q].name, o->vary[r].name))
                return fiv_err_set(err, FIV_EINPUT, "--vary: %s given twice (each parameter once)", o->vary[q].name);
    if (o->digits < 1 || o->trials < 0)
        return fiv_err_set(err, FIV_EINPUT, "sweep: digits must be >= 1 and trials >= 0");
    if (fiv_table_copy(&p->base.table, &m->table))
        return fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory copying the model");
    p->base.c = m->c;
    p->base.reduced_poles = m->reduced_poles;
    int rc = fiv_design_init(&p->design, o->design, o->nvary, o->samples, o->seed, err);
    if (rc) {
        fiv_sweep_plan_clear(p);
        return rc;
    }
    for (long q = 0; q < o->nvary; q++) p->centre[q] = 0.5 * (o->vary[q].lo + o->vary[q].hi);
    /* the centre model (a mode named by f.MODE must exist) and its roots */
    if ((rc = fiv_sweep_model_at(&p->centre_model, p, p->centre, err)) || (rc = centre_roots(p, err))) {
        fiv_sweep_plan_clear(p);
        return rc;
    }
    p->fingerprint = fingerprint(p);
    return FIV_OK;
}

void fiv_sweep_plan_clear(fiv_sweep_plan_t *p)
{
    fiv_table_clear(&p->base.table);
    if (p->centre_model.table.modes) fiv_model_clear(&p->centre_model);
    fiv_design_clear(&p->design);
    free(p->fam_z);
    free(p->fam_radius);
    free(p->fam_status);
    free(p->fam_dz);
    memset(p, 0, sizeof *p);
}

void fiv_sweep_params_text(char *text, const fiv_sweep_plan_t *p, long k)
{
    size_t n = 0;
    text[0] = 0;
    for (long q = 0; q < p->o.nvary; q++) {
        double v = fiv_design_value(&p->design, &p->o.vary[q], k, q);
        char buf[32];
        fiv_shortest_decimal(buf, v);
        n += (size_t)snprintf(text + n, FIV_SWEEP_PARAMS_MAX - n, ",%s", buf);
    }
}

void fiv_sweep_write_params(FILE *out, const fiv_sweep_plan_t *p, long k)
{
    char text[FIV_SWEEP_PARAMS_MAX];
    fiv_sweep_params_text(text, p, k);
    fputs(text, out);
}

void fiv_sweep_rows_header(FILE *out, const fiv_sweep_plan_t *p)
{
    fputs("family,family_distance,re,im,radius,freq_hz,growth,status,stability,digits,freq_radius", out);
    if (p->o.trials > 0) fputs(",numerical_spread,physical_scale,ratio,verdict", out);
}
