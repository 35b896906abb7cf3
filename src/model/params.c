/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model's named parameters (params.h): the table, setting and reading them by name, and the
 * --vary and --sweep strings. */
#include "fiv/params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fiv/num.h"

#define ALL_FUNCS ((1u << FIV_FUNC_D) | (1u << FIV_FUNC_E1) | (1u << FIV_FUNC_E2))
#define CONTACT(field) ((long)offsetof(fiv_contact_t, field))

/* D = S11 + mu S12 + 1/kn; E1 = D + s epsN0 [(S11 + 1/kn)(S22 + 1/kt) - S12^2]; E2 = 1 + s epsN0 (S22 + 1/kt)
 * (doc/model.md): which function each parameter enters. zeta and the mode frequencies enter every den_j. */
const fiv_param_t fiv_param_table[] = {
    {"mu", "friction coefficient: > 0 clockwise, < 0 anticlockwise", "", "0.5", FIV_DOMAIN_FINITE, 0, 0,
     (1u << FIV_FUNC_D) | (1u << FIV_FUNC_E1), NULL, CONTACT(mu)},
    {"kn", "normal contact stiffness", "N/m", "inf", FIV_DOMAIN_POSITIVE, 1, 1,
     (1u << FIV_FUNC_D) | (1u << FIV_FUNC_E1), NULL, CONTACT(kn)},
    {"kt", "tangential contact stiffness", "N/m", "inf", FIV_DOMAIN_POSITIVE, 1, 1,
     (1u << FIV_FUNC_E1) | (1u << FIV_FUNC_E2), "kn", CONTACT(kt)},
    {"epsN0", "velocity gradient of friction times preload", "N s/m", "0", FIV_DOMAIN_NONNEG, 0, 1,
     (1u << FIV_FUNC_E1) | (1u << FIV_FUNC_E2), NULL, CONTACT(epsN0)},
    {"zeta", "uniform modal damping factor (a table's zeta column overrides it)", "", "0.005", FIV_DOMAIN_NONNEG, 0,
     0, ALL_FUNCS, NULL, CONTACT(zeta)},
    {"f.MODE", "a factor on mode MODE's natural frequency", "", NULL, FIV_DOMAIN_POSITIVE, 0, 0, ALL_FUNCS, NULL, -1},
};
const size_t fiv_param_count = sizeof fiv_param_table / sizeof *fiv_param_table;

/* The f.MODE row, which names one mode. */
static int is_mode_factor(const fiv_param_t *p) { return p->offset < 0; }

const fiv_param_t *fiv_param_find(const char *name)
{
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        if (is_mode_factor(p) ? !strncmp(name, "f.", 2) && name[2] : !strcmp(name, p->name)) return p;
    }
    return NULL;
}

const char *fiv_param_names(char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t k = 0; k < fiv_param_count && len < size; k++) {
        const char *sep = k == 0 ? "" : k + 1 == fiv_param_count ? " or " : ", ";
        int n = snprintf(buf + len, size - len, "%s%s", sep, fiv_param_table[k].name);
        if (n < 0) break;
        len += (size_t)n;
    }
    return buf;
}

fiv_num_t *fiv_param_num(const fiv_param_t *p, fiv_contact_t *c)
{
    return is_mode_factor(p) ? NULL : (fiv_num_t *)((char *)c + p->offset);
}

const fiv_num_t *fiv_param_num_const(const fiv_param_t *p, const fiv_contact_t *c)
{
    return is_mode_factor(p) ? NULL : (const fiv_num_t *)((const char *)c + p->offset);
}

const fiv_param_t *fiv_param_follower(const char *name)
{
    for (size_t k = 0; k < fiv_param_count; k++)
        if (fiv_param_table[k].follows && !strcmp(fiv_param_table[k].follows, name)) return &fiv_param_table[k];
    return NULL;
}

int fiv_param_affects(const fiv_param_t *p, fiv_func_t f, int tie)
{
    const fiv_param_t *follower = fiv_param_follower(p->name);
    return (p->funcs & (1u << f)) || (tie && follower && (follower->funcs & (1u << f)));
}

static int value_in_domain(const fiv_param_t *p, double x)
{
    switch (p->domain) {
    case FIV_DOMAIN_POSITIVE: return x > 0 && x < INFINITY;
    case FIV_DOMAIN_NONNEG: return x >= 0 && x < INFINITY;
    case FIV_DOMAIN_FINITE: return isfinite(x);
    }
    return 0;
}

int fiv_param_check(const fiv_param_t *p, const fiv_num_t *x, fiv_err_t *err)
{
    if (x->is_inf ? p->rigid_inf : value_in_domain(p, x->d)) return FIV_OK;
    static const char *const must[] = {"a finite number", "finite and >= 0", "positive"};
    return fiv_err_set(err, FIV_EINPUT, "--%s: must be %s%s, got '%s'", p->name, must[p->domain],
                       p->rigid_inf ? " (or inf for rigid)" : "", x->text);
}

const char *fiv_param_domain_text(const fiv_param_t *p)
{
    switch (p->domain) {
    case FIV_DOMAIN_POSITIVE: return p->rigid_inf ? "> 0, or inf for rigid" : "> 0";
    case FIV_DOMAIN_NONNEG: return "finite, >= 0";
    case FIV_DOMAIN_FINITE: return "finite";
    }
    return "";
}

/* Splits "NAME=A:B[:C]" after the '=' into at most max parts of at most FIV_NUM_TEXT_MAX-1 bytes.
 * Returns the number of parts, or -1 when there are more than max or one is too long. */
static int split_values(const char *p, char part[][FIV_NUM_TEXT_MAX], int max)
{
    int n = 0;
    for (;;) {
        const char *c = strchr(p, ':');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        if (n == max || len >= FIV_NUM_TEXT_MAX) return -1;
        memcpy(part[n], p, len);
        part[n++][len] = '\0';
        if (!c) return n;
        p = c + 1;
    }
}

/* part as a strict finite decimal into *x; on failure a message naming the option and text. */
static int read_bound(double *x, const char *part, const char *opt, const char *text, fiv_err_t *err)
{
    fiv_num_t v;
    fiv_err_t e;
    if (fiv_num_parse(&v, part, &e))
        return fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': %s", opt, text, e.msg);
    *x = v.d;
    return FIV_OK;
}

/* NAME as a parameter of the table, its text up to '=' copied into name[size]; a message for opt. */
static const fiv_param_t *read_name(char *name, size_t size, const char *text, const char *eq, const char *opt,
                                    fiv_err_t *err)
{
    size_t len = (size_t)(eq - text);
    if (len >= size) {
        fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': parameter name longer than %zu characters", opt, text, size - 1);
        return NULL;
    }
    memcpy(name, text, len);
    name[len] = '\0';
    const fiv_param_t *p = fiv_param_find(name);
    if (!p) {
        char names[256];
        fiv_err_set(err, FIV_EINPUT, "%s: unknown parameter '%s' (%s)", opt, name, fiv_param_names(names, sizeof names));
    }
    return p;
}

/* A bound outside the parameter's domain, said as "--vary: 'TEXT': kn must stay > 0". */
static int check_bounds(const fiv_param_t *p, double lo, double hi, const char *opt, const char *text, fiv_err_t *err)
{
    if (value_in_domain(p, lo) && value_in_domain(p, hi)) return FIV_OK;
    const char *what = is_mode_factor(p) ? "a frequency factor" : p->name;
    switch (p->domain) {
    case FIV_DOMAIN_POSITIVE: return fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': %s must stay > 0", opt, text, what);
    case FIV_DOMAIN_NONNEG: return fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': %s must stay >= 0", opt, text, what);
    case FIV_DOMAIN_FINITE: break;
    }
    return fiv_err_set(err, FIV_EINPUT, "%s: '%.100s': %s must stay finite", opt, text, what);
}

int fiv_vary_parse(fiv_vary_t *v, const char *text, fiv_err_t *err)
{
    char names[256];
    memset(v, 0, sizeof *v);
    const char *eq = strchr(text, '=');
    if (!eq || eq == text)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s' is not NAME=LO:HI (NAME one of %s)", text,
                           fiv_param_names(names, sizeof names));
    const fiv_param_t *p = read_name(v->name, sizeof v->name, text, eq, "--vary", err);
    if (!p) return FIV_EINPUT;
    char part[3][FIV_NUM_TEXT_MAX];
    if (split_values(eq + 1, part, 2) != 2)
        return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s' is not NAME=LO:HI", text);
    int rc = read_bound(&v->lo, part[0], "--vary", text, err);
    if (!rc) rc = read_bound(&v->hi, part[1], "--vary", text, err);
    if (rc) return rc;
    if (v->hi < v->lo) return fiv_err_set(err, FIV_EINPUT, "--vary: '%.100s': LO > HI", text);
    return check_bounds(p, v->lo, v->hi, "--vary", text, err);
}

int fiv_sweep_parse(fiv_sweep_t *s, const char *text, fiv_err_t *err)
{
    char names[256];
    memset(s, 0, sizeof *s);
    const char *eq = strchr(text, '=');
    if (!eq || eq == text)
        return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s' is not NAME=LO:HI[:N] (NAME one of %s)", text,
                           fiv_param_names(names, sizeof names));
    const fiv_param_t *p = read_name(s->name, sizeof s->name, text, eq, "--sweep", err);
    if (!p) return FIV_EINPUT;
    s->log = p->sweep_log;
    char part[3][FIV_NUM_TEXT_MAX];
    int parts = split_values(eq + 1, part, 3);
    if (parts < 2) return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s' is not NAME=LO:HI[:N]", text);
    int rc = read_bound(&s->lo, part[0], "--sweep", text, err);
    if (!rc) rc = read_bound(&s->hi, part[1], "--sweep", text, err);
    if (rc) return rc;
    if (s->log && !(s->lo > 0 && s->hi > 0))
        return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': %s is swept on a log scale, its bounds must be > 0", text,
                           s->name);
    if ((rc = check_bounds(p, fmin(s->lo, s->hi), fmax(s->lo, s->hi), "--sweep", text, err))) return rc;
    if (s->lo == s->hi) return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': LO = HI, nothing to sweep", text);
    if (parts == 3) {
        const char *d = part[2];
        long n = 0;
        size_t i = 0;
        for (; d[i] >= '0' && d[i] <= '9' && n <= 100000; i++) n = 10 * n + (d[i] - '0');
        if (i == 0 || d[i] || n < 2 || n > 100000)
            return fiv_err_set(err, FIV_EINPUT, "--sweep: '%.100s': N = '%s', expected an integer in 2..100000", text, d);
        s->steps = n;
    } else if (s->log) { /* 10 values per decade */
        double n = ceil(10 * fabs(log10(s->hi / s->lo)) - 1e-9) + 1;
        s->steps = n < 11 ? 11 : n > 100000 ? 100000 : (long)n;
    } else s->steps = 21;
    return FIV_OK;
}

double fiv_sweep_value(const fiv_sweep_t *s, long k)
{
    if (k <= 0) return s->lo;
    if (k >= s->steps - 1) return s->hi;
    double t = (double)k / (double)(s->steps - 1);
    if (s->log) {
        /* In logarithms: hi / lo can overflow or underflow (1e-300 to 1e300). exp(log(lo)) is not lo
         * exactly, so the value is kept within the bounds (a monotone clamp of a monotone function). */
        double x = exp(log(s->lo) + t * (log(s->hi) - log(s->lo)));
        double a = fmin(s->lo, s->hi), b = fmax(s->lo, s->hi);
        return x < a ? a : x > b ? b : x;
    }
    double width = s->hi - s->lo;
    /* -1e308:1e308 has no finite width; the two terms then have one sign each way and grow together */
    return isfinite(width) ? s->lo + t * width : (1 - t) * s->lo + t * s->hi;
}
