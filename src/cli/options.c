/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model options of doc/model.md (every subcommand that builds a model): their table, the model they
 * build, and the lines that describe it. The contact parameters come from the library's table
 * (fiv/params.h), so a parameter added there is an option here, in the help and in the description. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "cli.h"
#include "fiv/params.h"

void cli_model_opts_default(cli_model_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->fmin = -INFINITY;
    o->fmax = INFINITY;
    fiv_contact_default(&o->c);
    o->f = FIV_FUNC_D;
}

static int parse_modes(void *field, const char *v, fiv_err_t *err)
{
    if (!*v) return fiv_err_set(err, FIV_EINPUT, "empty list (name modes such as pin2,disc5, or omit --modes)");
    *(const char **)field = v;
    return FIV_OK;
}

static int parse_function(void *field, const char *v, fiv_err_t *err) { return fiv_func_parse(field, v, err); }

#define MO(field) offsetof(cli_model_opts_t, field)
const cli_opt_t cli_model_options[] = {
    {.name = "model", .metavar = "FILE", .kind = CLI_TEXT, .offset = MO(model_path),
     .help = "modal table, CSV as data/butlin_woodhouse_table1.csv (subsystem,mode,freq_hz,a11,a12,a22[,zeta]); "
             "'-' reads standard input",
     .def = "Table 1 of the paper, compiled in", .domain = "a file"},
    {.name = "modes", .metavar = "LIST", .kind = CLI_CUSTOM, .offset = MO(modes), .parse = parse_modes,
     .help = "keep only these modes, e.g. pin2,pin3,disc5", .def = "all", .domain = "mode names, comma separated"},
    {.name = "fmin", .metavar = "HZ", .kind = CLI_REAL, .offset = MO(fmin), .help = "keep the modes at or above HZ",
     .def = "none"},
    {.name = "fmax", .metavar = "HZ", .kind = CLI_REAL, .offset = MO(fmax), .help = "keep the modes at or below HZ",
     .def = "none"},
    {.name = "function", .metavar = "F", .kind = CLI_CUSTOM, .offset = MO(f), .parse = parse_function,
     .help = "the characteristic function: D (rigid contact, constant friction), E1 or E2 (contact stiffness and "
             "velocity-dependent friction); p_D = D P, p_E1 = E1 P^2, p_E2 = E2 P",
     .def = "D", .domain = "D, E1 or E2"},
    {.name = "reduced-poles", .kind = CLI_FLAG, .offset = MO(reduced_poles),
     .help = "p_E1 without the exact factors of rank-one modes (a11 a22 = a12^2): a single such mode gives degree 3"},
    {0}};

const char *cli_table_name(const cli_model_opts_t *o)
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
                        cli_table_name(o), t->modes[i].line, t->modes[i].name, why);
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
    fiv_contact_t c = o->c;
    for (size_t k = 0; k < fiv_param_count; k++) { /* kt defaults to kn (doc/model.md) */
        const fiv_param_t *p = &fiv_param_table[k];
        if (p->follows && !(o->given & (1u << k)))
            *fiv_param_num(p, &c) = *fiv_param_num(fiv_param_find(p->follows), &c);
    }
    rc = fiv_model_init(m, &sel, &c, err);
    if (rc && sel.n > FIV_MODES_MAX) { /* the file's name in the message */
        char why[sizeof err->msg];
        snprintf(why, sizeof why, "%s", err->msg);
        fiv_err_set(err, rc, "%s: %s", cli_table_name(o), why);
    }
    if (!rc) m->reduced_poles = o->reduced_poles;
    fiv_table_clear(&sel);
    return rc;
}

void cli_model_describe(FILE *out, const char *prefix, const fiv_model_t *m, const cli_model_opts_t *o)
{
    fprintf(out, "%smodel: %s, %zu %s:", prefix, cli_table_name(o), m->table.n, cli_plural((long)m->table.n, "mode", "modes"));
    int own_zeta = 0;
    for (size_t j = 0; j < m->table.n; j++) {
        fprintf(out, "%s%s", j ? "," : " ", m->table.modes[j].name);
        own_zeta |= m->table.modes[j].has_zeta;
    }
    fprintf(out, "\n%sfunction %s", prefix, fiv_func_name(o->f));
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        const fiv_num_t *x = fiv_param_num_const(p, &m->c);
        if (!x) continue;
        fprintf(out, "; %s = %s%s%s", p->name, x->text, *p->unit ? " " : "", p->unit);
        if (!strcmp(p->name, "mu")) fprintf(out, " (%s)", x->d >= 0 ? "clockwise" : "anticlockwise");
        if (!strcmp(p->name, "zeta"))
            fprintf(out, " (uniform%s)", own_zeta ? "; the table's zeta column overrides it where given" : "");
    }
    fputc('\n', out);
}

int cli_parse_noise(void *field, const char *v, fiv_err_t *err)
{
    fiv_num_t n;
    if (fiv_num_parse(&n, v, err) || !(n.d >= 0 && n.d < 1))
        return fiv_err_set(err, FIV_EINPUT, "--noise: '%.40s' is not a relative size in [0, 1)", v);
    *(double *)field = n.d;
    return FIV_OK;
}

int cli_add_vary(fiv_vary_t *vary, long *n, long max, const char *v, fiv_err_t *err)
{
    if (*n >= max) return fiv_err_set(err, FIV_EINPUT, "--vary: at most %ld parameters", max);
    if (fiv_vary_parse(&vary[*n], v, err)) return FIV_EINPUT;
    ++*n;
    return FIV_OK;
}
