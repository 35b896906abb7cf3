#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_model_opts_default(cli_model_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->fmin = -INFINITY;
    o->fmax = INFINITY;
    fiv_contact_default(&o->c);
    o->f = FIV_FUNC_D;
}

const char *cli_value(int argc, char **argv, int *i, fiv_err_t *err)
{
    if (*i + 1 >= argc) {
        fiv_err_set(err, FIV_EINPUT, "%s: missing value", argv[*i]);
        return NULL;
    }
    (*i)++;
    return argv[*i];
}

int cli_parse_long(long *out, const char *opt, const char *text, long lo, long hi, fiv_err_t *err)
{
    char *end;
    errno = 0;
    /* strict like the numbers: an optional sign then digits, no blanks (strtol skips leading ones) */
    const char *d = text + (text[0] == '-' || text[0] == '+');
    if (*d < '0' || *d > '9') return fiv_err_set(err, FIV_EINPUT, "%s: '%.40s' is not an integer", opt, text);
    long v = strtol(text, &end, 10);
    if (*end) return fiv_err_set(err, FIV_EINPUT, "%s: '%.40s' is not an integer", opt, text);
    if (errno == ERANGE) return fiv_err_set(err, FIV_EINPUT, "%s: %s is out of range [%ld, %ld]", opt, text, lo, hi);
    if (v < lo || v > hi) return fiv_err_set(err, FIV_EINPUT, "%s: %ld is out of range [%ld, %ld]", opt, v, lo, hi);
    *out = v;
    return FIV_OK;
}

/* Parses a number option, naming the option in any message. */
static int num_opt(fiv_num_t *x, const char *opt, const char *text, int allow_inf, fiv_err_t *err)
{
    fiv_err_t e;
    int rc = allow_inf ? fiv_num_parse_or_inf(x, text, &e) : fiv_num_parse(x, text, &e);
    if (rc) return fiv_err_set(err, FIV_EINPUT, "%s: %s", opt, e.msg);
    return FIV_OK;
}

int cli_model_opt(cli_model_opts_t *o, int argc, char **argv, int *i, fiv_err_t *err)
{
    const char *opt = argv[*i];
    if (!strcmp(opt, "--reduced-poles")) {
        o->reduced_poles = 1;
        return 1;
    }
    static const char *const names[] = {"--model", "--modes", "--fmin", "--fmax", "--mu", "--kn",
                                        "--kt", "--epsN0", "--zeta", "--function"};
    size_t k, count = sizeof names / sizeof *names;
    for (k = 0; k < count; k++)
        if (!strcmp(opt, names[k])) break;
    if (k == count) return 0;
    const char *v = cli_value(argc, argv, i, err);
    if (!v) return -1;
    fiv_num_t x;
    int rc = FIV_OK;
    switch (k) {
    case 0: o->model_path = v; break;
    case 1:
        if (!*v) rc = fiv_err_set(err, FIV_EINPUT, "--modes: empty list (name modes such as pin2,disc5, or omit --modes)");
        o->modes = v;
        break;
    case 2: case 3:
        rc = num_opt(&x, opt, v, 0, err);
        if (!rc) *(k == 2 ? &o->fmin : &o->fmax) = x.d;
        break;
    case 4: rc = num_opt(&o->c.mu, opt, v, 0, err); break;
    case 5: rc = num_opt(&o->c.kn, opt, v, 1, err); break;
    case 6: rc = num_opt(&o->c.kt, opt, v, 1, err), o->kt_given = 1; break;
    case 7: rc = num_opt(&o->c.epsN0, opt, v, 0, err); break;
    case 8: rc = num_opt(&o->c.zeta, opt, v, 0, err); break;
    case 9: rc = fiv_func_parse(&o->f, v, err); break;
    }
    return rc ? -1 : 1;
}

/* The table's name as messages give it. */
static const char *table_name(const cli_model_opts_t *o)
{
    if (!o->model_path) return fiv_table1_name;
    return strcmp(o->model_path, "-") ? o->model_path : "<stdin>";
}

/* One warning line for each row of the table that no mode can have (fiv_mode_impossible). */
static void warn_impossible(const fiv_table_t *t, const cli_model_opts_t *o)
{
    char why[256];
    for (size_t i = 0; i < t->n; i++)
        if (fiv_mode_impossible(&t->modes[i], why, sizeof why)) {
            fiv_err_t e; /* one line whatever the file's name holds */
            fiv_err_set(&e, 0, "fiv: warning: %s:%zu: mode %s: physically impossible modal products: %s",
                        table_name(o), t->modes[i].line, t->modes[i].name, why);
            fprintf(stderr, "%s\n", e.msg);
        }
}

int cli_model_build(fiv_model_t *m, const cli_model_opts_t *o, fiv_err_t *err)
{
    fiv_table_t all, sel;
    int rc = o->model_path ? fiv_table_read(&all, o->model_path, err) : fiv_table_default(&all, err);
    if (rc) return rc;
    warn_impossible(&all, o);
    rc = fiv_table_select(&sel, &all, o->modes, o->fmin, o->fmax, err);
    fiv_table_clear(&all);
    if (rc) return rc;
    if (sel.n > CLI_MODES_MAX) { /* E1 of N modes has degree 4N + 1: bounded, and said so */
        fiv_err_set(err, FIV_EINPUT, "%s: %zu modes selected; at most %d (use --modes, --fmin, --fmax)",
                    table_name(o), sel.n, CLI_MODES_MAX);
        fiv_table_clear(&sel);
        return FIV_EINPUT;
    }
    fiv_contact_t c = o->c;
    if (!o->kt_given) c.kt = c.kn; /* kt defaults to kn (CLI.md) */
    rc = fiv_model_init(m, &sel, &c, err);
    if (!rc) m->reduced_poles = o->reduced_poles;
    fiv_table_clear(&sel);
    return rc;
}

void cli_model_describe(FILE *out, const char *prefix, const fiv_model_t *m, const cli_model_opts_t *o)
{
    fprintf(out, "%smodel: %s, %zu modes:", prefix, table_name(o), m->table.n);
    int own_zeta = 0;
    for (size_t j = 0; j < m->table.n; j++) {
        fprintf(out, "%s%s", j ? "," : " ", m->table.modes[j].name);
        own_zeta |= m->table.modes[j].has_zeta;
    }
    fprintf(out, "\n%sfunction %s; mu = %s (%s); kn = %s N/m; kt = %s N/m; epsN0 = %s N s/m; "
                 "zeta = %s (uniform%s)\n",
            prefix, fiv_func_name(o->f), m->c.mu.text, m->c.mu.d >= 0 ? "clockwise" : "anticlockwise",
            m->c.kn.text, m->c.kt.text, m->c.epsN0.text, m->c.zeta.text,
            own_zeta ? "; the table's zeta column overrides it where given" : "");
}
