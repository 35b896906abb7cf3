/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The help of the program and of each subcommand, from the option tables (optable.h); --help-all is
 * the text help2man turns into the man page fiv(1). */
#include <gmp.h>
#include <gsl/gsl_version.h>
#include <mpc.h>
#include <mpfr.h>
#include <string.h>

#include "cli.h"
#include "fiv/params.h"
#include "fiv/version.h"

enum { WIDTH = 100, COLUMN = 28 };

/* text from column `at` on, words wrapped at WIDTH, continuation lines at column indent. */
static void wrapped(FILE *out, const char *text, int at, int indent)
{
    int col = at;
    const char *p = text;
    while (*p) {
        while (*p == ' ') p++;
        size_t w = strcspn(p, " \n");
        if (col > indent && col + 1 + (int)w > WIDTH) {
            fprintf(out, "\n%*s", indent, "");
            col = indent;
        } else if (col > indent) {
            fputc(' ', out);
            col++;
        }
        fprintf(out, "%.*s", (int)w, p);
        col += (int)w;
        p += w;
        if (*p == '\n') { /* a paragraph break */
            fprintf(out, "\n%*s", indent, "");
            col = indent;
            p++;
        }
    }
    fputc('\n', out);
}

/* "  -h, --help" or "      --NAME=VALUE" and the description from COLUMN on. */
static void option_line(FILE *out, const char *shortname, const char *name, const char *metavar, const char *desc)
{
    char left[96];
    int n = snprintf(left, sizeof left, "  %s%s--%s%s%s", shortname ? shortname : "    ", shortname ? ", " : "", name,
                     metavar ? "=" : "", metavar ? metavar : "");
    if (n >= COLUMN - 1) {
        fprintf(out, "%s\n%*s", left, COLUMN, "");
        wrapped(out, desc, COLUMN, COLUMN);
    } else {
        fprintf(out, "%-*s", COLUMN, left);
        wrapped(out, desc, COLUMN, COLUMN);
    }
}

/* "HELP (DOMAIN; default DEF)" for an option of a table. */
static void describe_opt(char *buf, size_t size, const cli_opt_t *o)
{
    char domain[256] = "";
    switch (o->kind) {
    case CLI_FLAG: break;
    case CLI_INT: snprintf(domain, sizeof domain, "%ld..%ld", o->lo, o->hi); break;
    case CLI_REAL: snprintf(domain, sizeof domain, "%s", cli_range_name(o->range)); break;
    case CLI_CHOICE:
        for (int k = 0; o->choices[k]; k++) {
            size_t len = strlen(domain);
            snprintf(domain + len, sizeof domain - len, "%s%s", k == 0 ? "" : o->choices[k + 1] ? ", " : " or ",
                     o->choices[k]);
        }
        break;
    case CLI_TEXT:
    case CLI_CUSTOM: snprintf(domain, sizeof domain, "%s", o->domain ? o->domain : ""); break;
    }
    const char *sep = *domain && o->def ? "; " : "";
    if (*domain || o->def)
        snprintf(buf, size, "%s (%s%s%s%s)%s", o->help, domain, sep, o->def ? "default " : "", o->def ? o->def : "",
                 o->repeat ? "; may be given more than once" : "");
    else snprintf(buf, size, "%s%s", o->help, o->repeat ? " (may be given more than once)" : "");
}

static void options_of(FILE *out, const cli_opt_t *t)
{
    char desc[1024];
    for (size_t k = 0; t[k].name; k++) {
        describe_opt(desc, sizeof desc, &t[k]);
        option_line(out, NULL, t[k].name, t[k].metavar, desc);
    }
}

/* c's own default of model option name, or NULL (the option's). */
static const char *own_default(const cli_command_t *c, const char *name)
{
    for (size_t k = 0; c && c->model_defaults && c->model_defaults[k].name; k++)
        if (!strcmp(c->model_defaults[k].name, name)) return c->model_defaults[k].def;
    return NULL;
}

/* The model options c takes, with c's defaults (c NULL: every model option, with its own). */
static void model_options_list(FILE *out, const cli_command_t *c)
{
    char desc[1024];
    for (size_t k = 0; cli_model_options[k].name; k++) {
        cli_opt_t o = cli_model_options[k];
        if (c && !cli_model_option_taken(c, o.name, strlen(o.name))) continue;
        if (own_default(c, o.name)) o.def = own_default(c, o.name);
        describe_opt(desc, sizeof desc, &o);
        option_line(out, NULL, o.name, o.metavar, desc);
    }
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_param_t *p = &fiv_param_table[k];
        if (p->offset < 0) continue; /* f.MODE: a name for --vary and --sweep, not an option */
        if (c && !cli_model_option_taken(c, p->name, strlen(p->name))) continue;
        char def[128];
        if (own_default(c, p->name)) snprintf(def, sizeof def, "%s", own_default(c, p->name));
        else if (p->follows) snprintf(def, sizeof def, "the value of --%s", p->follows);
        else snprintf(def, sizeof def, "%s", p->default_text);
        snprintf(desc, sizeof desc, "%s%s%s (%s; default %s)", p->meaning, *p->unit ? ", " : "", p->unit,
                 fiv_param_domain_text(p), def);
        option_line(out, NULL, p->name, "X", desc);
    }
}

/* "  Not taken: --kt, --function (why)" for a subcommand that refuses some model options. */
static void model_refused(FILE *out, const cli_command_t *c)
{
    if (!c->model_refused) return;
    char line[512] = "Not taken:";
    for (size_t k = 0; c->model_refused[k]; k++) {
        size_t len = strlen(line);
        snprintf(line + len, sizeof line - len, "%s --%s", k ? "," : "", c->model_refused[k]);
    }
    size_t len = strlen(line);
    snprintf(line + len, sizeof line - len, " (%s)", c->model_refused_why);
    fputs("  ", out);
    wrapped(out, line, 2, 4);
}

static void model_options(FILE *out, const cli_command_t *c)
{
    fputs("\nModel options:\n", out);
    model_options_list(out, c);
    model_refused(out, c);
}

void cli_help_command(FILE *out, const cli_command_t *c)
{
    fprintf(out, "Usage: fiv %s %s\n\n", c->name, c->usage);
    wrapped(out, c->about, 0, 0);
    fputs("\nOptions:\n", out);
    options_of(out, c->opts);
    option_line(out, "-h", "help", NULL, "this help");
    if (c->model) model_options(out, c);
}

static void commands_list(FILE *out)
{
    fputs("\nCommands:\n", out);
    for (size_t k = 0; k < cli_command_count; k++) {
        fprintf(out, "  %-10s", cli_commands[k]->name);
        wrapped(out, cli_commands[k]->summary, 12, 12);
    }
}

/* The program's usage, description, commands and options. */
static void program_head(FILE *out)
{
    fputs("Usage: fiv COMMAND [options]\n"
          "  or:  fiv COMMAND --help\n"
          "  or:  fiv --help-all | --version\n",
          out);
    wrapped(out,
            "Certified roots of the characteristic polynomials of friction-coupled systems (brake squeal, "
            "pin-on-disc rigs; Butlin and Woodhouse's modal model): every printed root carries a certified "
            "inclusion radius, and a root that cannot be certified says so. Results are CSV on standard output, "
            "a summary on standard error; --out DIR folders hold the other tables and the charts.",
            0, 0);
    commands_list(out);
    fputs("\nOptions:\n", out);
    option_line(out, "-h", "help", NULL, "this help; fiv COMMAND --help lists a command's options");
    option_line(out, NULL, "help-all", NULL, "this help and every command's (the text of the man page fiv(1))");
    option_line(out, NULL, "version", NULL,
                "the versions of fiv and of the libraries it was built with, and the optional parts built in");
}

static void exit_statuses(FILE *out)
{
    fputs("\nExit status:\n"
          "  0         everything asked for was computed and certified\n"
          "  1         computed, but some results are not certified (they are flagged in the output)\n"
          "  2         bad input or usage (one line on stderr naming the file, line and problem; no partial\n"
          "            output), or output that could not be written\n"
          "  128+N     stopped by signal N (one line saying what was and was not written)\n",
          out);
}

void cli_help_program(FILE *out)
{
    program_head(out);
    exit_statuses(out);
}

/* Every subcommand under a heading of its own, its text indented (help2man makes each a section), the
 * model options once, then the exit statuses last (the man page's EXIT STATUS section: cmake/man_page.cmake). */
void cli_help_all(FILE *out)
{
    program_head(out);
    char models[256] = "";
    for (size_t k = 0; k < cli_command_count; k++) {
        const cli_command_t *c = cli_commands[k];
        fprintf(out, "\nCommand fiv %s %s:\n  ", c->name, c->usage);
        wrapped(out, c->about, 2, 2);
        options_of(out, c->opts);
        if (c->model) model_refused(out, c);
        if (c->model) {
            size_t len = strlen(models);
            snprintf(models + len, sizeof models - len, "%s%s", len ? ", " : "", c->name);
        }
    }
    fprintf(out, "\nModel options (%s):\n", models);
    model_options_list(out, NULL);
    exit_statuses(out);
}

void cli_version(FILE *out)
{
    fprintf(out, "fiv %s (libfiv %s)\n", FIV_VERSION_STRING, fiv_version());
    fprintf(out, "built with GMP %s, MPFR %s, MPC %s, GSL %s\n", gmp_version, mpfr_get_version(), mpc_get_version(),
            GSL_VERSION);
    /* the optional parts, as CMake found and built them (CMakeLists.txt's FIV_PART_*) */
    fprintf(out, "optional parts: OpenMP %s, MPI %s, Python module %s\n",
#ifdef FIV_PART_OPENMP
            "yes (" FIV_PART_OPENMP ")",
#else
            "no",
#endif
#ifdef FIV_PART_MPI
            "yes (" FIV_PART_MPI ", mpirun -n P fiv sweep)",
#else
            "no (cmake -DFIV_MPI=ON)",
#endif
#ifdef FIV_PART_PYTHON
            "yes");
#else
            "no");
#endif
}
