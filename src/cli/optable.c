/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The option parser of every subcommand (optable.h): its own table, then the model options, then the
 * contact parameters of the library's table (fiv/params.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fiv/num.h"
#include "fiv/params.h"
#include "optable.h"

const char *cli_plural(long n, const char *one, const char *many) { return n == 1 ? one : many; }

int cli_parse_long(long *out, const char *opt, const char *text, long lo, long hi, fiv_err_t *err)
{
    char *end;
    errno = 0;
    /* strict like the numbers: an optional sign then digits, no blanks (strtol skips leading ones) */
    const char *d = text + (text[0] == '-' || text[0] == '+');
    if (*d < '0' || *d > '9') return fiv_err_set(err, FIV_EINPUT, "%s: '%.40s' is not an integer", opt, text);
    long v = strtol(text, &end, 10);
    if (*end) return fiv_err_set(err, FIV_EINPUT, "%s: '%.40s' is not an integer", opt, text);
    if (errno == ERANGE) return fiv_err_set(err, FIV_EINPUT, "%s: %.40s is out of range [%ld, %ld]", opt, text, lo, hi);
    if (v < lo || v > hi) return fiv_err_set(err, FIV_EINPUT, "%s: %ld is out of range [%ld, %ld]", opt, v, lo, hi);
    *out = v;
    return FIV_OK;
}

static const char *const range_text[] = {"finite", "> 0", ">= 0", "in [0, 1)"};

int cli_parse_real(double *out, const char *opt, const char *text, cli_range_t range, fiv_err_t *err)
{
    fiv_num_t x;
    fiv_err_t e;
    if (fiv_num_parse(&x, text, &e)) return fiv_err_set(err, FIV_EINPUT, "%s: %s", opt, e.msg);
    int ok = range == CLI_POSITIVE ? x.d > 0 : range == CLI_NONNEG ? x.d >= 0 : range == CLI_FRACTION ? x.d >= 0 && x.d < 1 : 1;
    if (!ok) return fiv_err_set(err, FIV_EINPUT, "%s: %s is not %s", opt, x.text, range_text[range]);
    *out = x.d;
    return FIV_OK;
}

const char *cli_range_name(cli_range_t r) { return range_text[r]; }

/* The value of option o ("--NAME", for messages) read into its field. */
static int set_value(const cli_opt_t *o, const char *opt, void *field, const char *v, fiv_err_t *err)
{
    switch (o->kind) {
    case CLI_FLAG: *(int *)field = 1; return FIV_OK;
    case CLI_INT: return cli_parse_long(field, opt, v, o->lo, o->hi, err);
    case CLI_REAL: return cli_parse_real(field, opt, v, o->range, err);
    case CLI_TEXT: *(const char **)field = v; return FIV_OK;
    case CLI_CUSTOM: {
        fiv_err_t e;
        if (!o->parse(field, v, &e)) return FIV_OK;
        /* the library's messages already name the option ("--vary: ..."); the others get its name */
        if (!strncmp(e.msg, opt, strlen(opt)) && e.msg[strlen(opt)] == ':') *err = e;
        else fiv_err_set(err, FIV_EINPUT, "%s: %s", opt, e.msg);
        return FIV_EINPUT;
    }
    case CLI_CHOICE:
        for (int k = 0; o->choices[k]; k++)
            if (!strcmp(v, o->choices[k])) {
                *(int *)field = k;
                return FIV_OK;
            }
        {
            char list[256] = "";
            for (int k = 0; o->choices[k]; k++) {
                size_t len = strlen(list);
                snprintf(list + len, sizeof list - len, "%s%s", k == 0 ? "" : o->choices[k + 1] ? ", " : " or ",
                         o->choices[k]);
            }
            return fiv_err_set(err, FIV_EINPUT, "%s: unknown '%.40s' (expected %s)", opt, v, list);
        }
    }
    return FIV_EINPUT;
}

/* Where an option name is found: the subcommand's table, the model options, or a contact parameter. */
typedef struct {
    const cli_opt_t *opt;        /* NULL for a contact parameter */
    const fiv_param_t *param;
    size_t slot;                 /* its counter for "given twice" */
} found_t;

static size_t table_len(const cli_opt_t *t)
{
    size_t n = 0;
    while (t[n].name) n++;
    return n;
}

int cli_model_option_taken(const cli_command_t *c, const char *name, size_t len)
{
    for (size_t k = 0; c->model_refused && c->model_refused[k]; k++)
        if (strlen(c->model_refused[k]) == len && !strncmp(c->model_refused[k], name, len)) return 0;
    return 1;
}

/* 1 when found, 0 when not an option, REFUSED when a model option c does not take. */
enum { REFUSED = 2 };
static int find(found_t *f, const cli_command_t *c, const char *name, size_t len)
{
    size_t own = table_len(c->opts), model = table_len(cli_model_options);
    for (size_t k = 0; k < own; k++)
        if (strlen(c->opts[k].name) == len && !strncmp(c->opts[k].name, name, len)) {
            *f = (found_t){&c->opts[k], NULL, k};
            return 1;
        }
    if (!c->model) return 0;
    if (!cli_model_option_taken(c, name, len)) return REFUSED;
    for (size_t k = 0; k < model; k++)
        if (strlen(cli_model_options[k].name) == len && !strncmp(cli_model_options[k].name, name, len)) {
            *f = (found_t){&cli_model_options[k], NULL, own + k};
            return 1;
        }
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        if (p->offset >= 0 && strlen(p->name) == len && !strncmp(p->name, name, len)) {
            *f = (found_t){NULL, p, own + model + k};
            return 1;
        }
    }
    return 0;
}

/* A contact parameter's value (inf where the parameter allows rigid contact); the model is checked
 * when it is built (fiv_model_init, with the same table). */
static int set_param(cli_model_opts_t *mo, const fiv_param_t *p, const char *opt, const char *v, fiv_err_t *err)
{
    fiv_err_t e;
    fiv_num_t *x = fiv_param_num(p, &mo->c);
    int rc = p->rigid_inf ? fiv_num_parse_or_inf(x, v, &e) : fiv_num_parse(x, v, &e);
    if (rc) return fiv_err_set(err, FIV_EINPUT, "%s: %s", opt, e.msg);
    mo->given |= 1u << (p - fiv_param_table);
    return FIV_OK;
}

enum { MAX_SLOTS = 128 };

/* Reads the option at argv[*i] (and its value) for c: FIV_OK or FIV_EINPUT (err says why).
 * count: how often each option was seen. */
static int parse_one(const cli_command_t *c, int argc, char **argv, int *i, void *args, unsigned char *count,
                     fiv_err_t *err)
{
    const char *a = argv[*i];
    if (strncmp(a, "--", 2) || !a[2])
        return fiv_err_set(err, FIV_EINPUT, "'%.60s': not an option (options start with --; fiv %s --help lists them)", a,
                           c->name);
    const char *name = a + 2, *eq = strchr(name, '=');
    size_t len = eq ? (size_t)(eq - name) : strlen(name);
    char opt[72];
    snprintf(opt, sizeof opt, "--%.*s", (int)(len < 60 ? len : 60), name);
    found_t f;
    int found = find(&f, c, name, len);
    if (found == REFUSED)
        return fiv_err_set(err, FIV_EINPUT, "%s: not a fiv %s option (%s)", opt, c->name, c->model_refused_why);
    if (!found) return fiv_err_set(err, FIV_EINPUT, "%s: unknown option (fiv %s --help lists the options)", opt, c->name);
    int flag = f.opt && f.opt->kind == CLI_FLAG, repeat = f.opt && f.opt->repeat;
    if (f.slot < MAX_SLOTS && count[f.slot]++ && !repeat)
        return fiv_err_set(err, FIV_EINPUT, "%s: given twice (give each option once)", opt);
    const char *v = NULL;
    if (flag && eq) return fiv_err_set(err, FIV_EINPUT, "%s: takes no value", opt);
    if (!flag) {
        if (eq) v = eq + 1;
        else if (*i + 1 < argc) v = argv[++*i];
        else return fiv_err_set(err, FIV_EINPUT, "%s: missing value (expected %s)", opt, f.opt ? f.opt->metavar : "X");
    }
    cli_model_opts_t *mo = args;
    int model = f.slot >= table_len(c->opts);
    int rc = f.param ? set_param(mo, f.param, opt, v, err)
                     : set_value(f.opt, opt, (char *)(model ? (void *)mo : args) + f.opt->offset, v, err);
    if (!rc && model) mo->any = 1;
    return rc;
}

int cli_parse(const cli_command_t *c, int argc, char **argv, void *args, fiv_err_t *err)
{
    unsigned char count[MAX_SLOTS] = {0};
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) return CLI_PARSE_HELP;
        int rc = parse_one(c, argc, argv, &i, args, count, err);
        if (rc) return FIV_EINPUT;
    }
    return FIV_OK;
}
