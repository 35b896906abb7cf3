/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model entry points of fiv/plain.h: a modal table held by a handle, and each call's model options
 * (texts, as the program's options are) built into a model the way the program builds one, then the
 * library call of fiv roots, certify, poly or perturb. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/charpoly.h"
#include "fiv/params.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "plain_internal.h"

struct fiv_plain_model {
    fiv_table_t table;
};

static int model_new(fiv_plain_model_t **out, const char *path, fiv_err_t *err)
{
    *out = NULL;
    fiv_plain_model_t *m = malloc(sizeof *m);
    if (!m) return fiv_err_set(err, FIV_ENOMEM, "out of memory for a model");
    int rc = path ? fiv_table_read(&m->table, path, err) : fiv_table_default(&m->table, err);
    if (rc) {
        free(m);
        return rc;
    }
    *out = m;
    return FIV_OK;
}

int fiv_plain_model_new_paper(fiv_plain_model_t **out, fiv_err_t *err) { return model_new(out, NULL, err); }

int fiv_plain_model_new_csv(fiv_plain_model_t **out, const char *path, fiv_err_t *err)
{
    if (!path) {
        *out = NULL;
        return fiv_err_set(err, FIV_EINPUT, "no path given");
    }
    return model_new(out, path, err);
}

void fiv_plain_model_free(fiv_plain_model_t *m)
{
    if (!m) return;
    fiv_table_clear(&m->table);
    free(m);
}

long fiv_plain_model_modes(const fiv_plain_model_t *m) { return (long)m->table.n; }

const char *fiv_plain_model_mode_name(const fiv_plain_model_t *m, long i)
{
    return i >= 0 && (size_t)i < m->table.n ? m->table.modes[i].name : NULL;
}

double fiv_plain_model_mode_freq(const fiv_plain_model_t *m, long i)
{
    return i >= 0 && (size_t)i < m->table.n ? m->table.modes[i].f_hz.d : NAN;
}

void fiv_plain_model_args_default(fiv_plain_model_args_t *a)
{
    memset(a, 0, sizeof *a);
    a->function = "E1";
    a->fmin = -INFINITY;
    a->fmax = INFINITY;
}

/* The text given for parameter p (NULL when not given). */
static const char *param_text(const fiv_plain_model_args_t *a, const fiv_param_t *p)
{
    const char *name[] = {"mu", "kn", "kt", "epsN0", "zeta"};
    const char *text[] = {a->mu, a->kn, a->kt, a->epsN0, a->zeta};
    for (size_t k = 0; k < sizeof name / sizeof *name; k++)
        if (!strcmp(p->name, name[k])) return text[k];
    return NULL;
}

/* The contact of the program's model options: the defaults, the texts given read as --mu ... read them
 * (inf where the parameter allows rigid contact), a follower (kt) set to its leader (kn) unless given. */
static int contact_of(fiv_contact_t *c, const fiv_plain_model_args_t *a, fiv_err_t *err)
{
    fiv_contact_default(c);
    unsigned given = 0;
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        const char *text = param_text(a, p);
        fiv_num_t *x = fiv_param_num(p, c);
        if (!text || !x) continue;
        fiv_err_t e;
        int rc = p->rigid_inf ? fiv_num_parse_or_inf(x, text, &e) : fiv_num_parse(x, text, &e);
        if (rc) return fiv_err_set(err, rc, "%s: %s", p->name, e.msg);
        if ((rc = fiv_param_check(p, x, err))) return rc;
        given |= 1u << k;
    }
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        if (p->follows && !(given & (1u << k))) *fiv_param_num(p, c) = *fiv_param_num(fiv_param_find(p->follows), c);
    }
    return FIV_OK;
}

int fiv_plain_model_of(fiv_model_t *out, fiv_func_t *f, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                       fiv_err_t *err)
{
    fiv_plain_model_args_t def;
    if (!a) fiv_plain_model_args_default(&def), a = &def;
    fiv_contact_t c;
    int rc = fiv_func_parse(f, a->function ? a->function : "E1", err);
    if (!rc) rc = contact_of(&c, a, err);
    if (!rc && (isnan(a->fmin) || isnan(a->fmax))) rc = fiv_err_set(err, FIV_EINPUT, "fmin, fmax: not a number");
    if (!rc && a->modes && !*a->modes) /* as --modes '': an empty list is a mistake, not "all" */
        rc = fiv_err_set(err, FIV_EINPUT, "modes: empty list (name modes such as pin2,disc5, or give none for all)");
    if (rc) return rc;
    fiv_table_t sel;
    if ((rc = fiv_table_select(&sel, &m->table, a->modes, a->fmin, a->fmax, err))) return rc;
    rc = fiv_model_init(out, &sel, &c, err);
    if (!rc) out->reduced_poles = a->reduced_poles != 0;
    fiv_table_clear(&sel);
    return rc;
}

int fiv_plain_model_roots(fiv_plain_roots_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                          const fiv_plain_opts_t *o, fiv_err_t *err)
{
    *out = NULL;
    fiv_roots_opts_t ro;
    fiv_method_t method;
    fiv_model_t md;
    fiv_func_t f;
    fiv_region_t region;
    int has_region, rc = fiv_plain_engine_opts(&ro, &method, &region, &has_region, o, err);
    if (rc || (rc = fiv_plain_model_of(&md, &f, m, a, err))) return rc;
    fiv_solution_t s;
    if (!(rc = fiv_solve_model(&s, &md, f, method, &ro, err))) {
        rc = fiv_plain_roots_of(out, &s, ro.digits, has_region ? &region : NULL, err);
        fiv_solution_clear(&s);
    }
    fiv_model_clear(&md);
    return rc;
}

int fiv_plain_model_certify(fiv_plain_cert_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                            const double *re, const double *im, long n, const volatile int *cancel, fiv_err_t *err)
{
    *out = NULL;
    fiv_model_t md;
    fiv_func_t f;
    mpc_t *z;
    int rc = fiv_plain_model_of(&md, &f, m, a, err);
    if (rc) return rc;
    if (!(rc = fiv_plain_values(&z, re, im, n, err))) {
        fiv_cert_opts_t co;
        fiv_cert_opts_default(&co);
        co.cancel = cancel;
        fiv_cert_t c;
        if (!(rc = fiv_certify_of_model(&c, &md, f, z, n, &co, err))) {
            rc = fiv_plain_cert_of(out, &c, err);
            fiv_cert_clear(&c);
        }
        fiv_plain_values_free(z, n);
    }
    fiv_model_clear(&md);
    return rc;
}

/* ---- poly ---- */

void fiv_plain_coefs_free(fiv_plain_coefs_t *c)
{
    if (!c) return;
    for (long k = 0; c->coef && k <= c->degree; k++) free(c->coef[k]);
    free(c->coef);
    free(c);
}

/* Coefficient k as fiv poly writes it: every digit prec bits hold, "0" for zero. */
static char *coef_text(const mpfr_t x, size_t digits)
{
    char *t = NULL;
    if (mpfr_zero_p(x)) return strdup("0");
    return mpfr_asprintf(&t, "%.*Re", (int)digits - 1, x) < 0 ? NULL : t;
}

int fiv_plain_model_poly(fiv_plain_coefs_t **out, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                         long prec, fiv_err_t *err)
{
    *out = NULL;
    if (prec < 64 || prec > 65536) return fiv_err_set(err, FIV_EINPUT, "prec: %ld bits is outside 64..65536", prec);
    fiv_model_t md;
    fiv_func_t f;
    int rc = fiv_plain_model_of(&md, &f, m, a, err);
    if (rc) return rc;
    fiv_mpoly_t p;
    rc = fiv_charpoly_mp(&p, &md, f, (mpfr_prec_t)prec, NULL, err);
    fiv_model_clear(&md);
    if (rc) return rc;
    fiv_plain_coefs_t *c = calloc(1, sizeof *c);
    if (c) c->coef = calloc((size_t)p.degree + 1, sizeof(char *));
    rc = c && c->coef ? FIV_OK : FIV_ENOMEM;
    size_t digits = mpfr_get_str_ndigits(10, (mpfr_prec_t)prec);
    for (long k = 0; !rc && k <= p.degree; k++) {
        c->degree = k;
        if (!(c->coef[k] = coef_text(p.c[k], digits))) rc = FIV_ENOMEM;
    }
    if (!rc) c->degree = p.degree, c->prec = prec;
    fiv_mpoly_clear(&p);
    if (rc) {
        fiv_plain_coefs_free(c);
        return fiv_err_set(err, rc, "out of memory writing the coefficients");
    }
    *out = c;
    return FIV_OK;
}
