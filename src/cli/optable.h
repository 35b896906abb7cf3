/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The program's options, one table per subcommand: the parser (--opt value and --opt=value, each option
 * once unless it repeats, one message shape for every refusal), and the help of the program and of each
 * subcommand, generated from the same tables (and the man page fiv(1) from that help, by help2man).
 *
 * Messages: "fiv CMD: --OPT: what is wrong" on one line, e.g.
 *   fiv roots: --bogus: unknown option (fiv roots --help lists the options)
 *   fiv roots: --digits: missing value (expected N)
 *   fiv roots: --poly: given twice (give each option once) */
#ifndef FIV_CLI_OPTABLE_H
#define FIV_CLI_OPTABLE_H

#include <stddef.h>
#include <stdio.h>
#include "fiv/error.h"

typedef enum {
    CLI_FLAG,   /* no value: the int at offset becomes 1 */
    CLI_INT,    /* a long in [lo, hi], strict digits */
    CLI_REAL,   /* a double, a strict decimal (num.h) in range */
    CLI_TEXT,   /* a const char * as given */
    CLI_CHOICE, /* an int: the index of the value in choices */
    CLI_CUSTOM  /* parse(field, value, err) */
} cli_kind_t;

typedef enum {
    CLI_ANY = 0,     /* finite */
    CLI_POSITIVE,    /* > 0 */
    CLI_NONNEG,      /* >= 0 */
    CLI_FRACTION     /* in [0, 1) */
} cli_range_t;

typedef struct {
    const char *name;           /* without the leading "--" */
    const char *metavar;        /* the value as help names it ("N", "FILE"); NULL for a flag */
    cli_kind_t kind;
    size_t offset;              /* of the value in the subcommand's arguments */
    const char *help;           /* what the option does */
    const char *def;            /* its default as help prints it; NULL: none */
    long lo, hi;                /* CLI_INT */
    cli_range_t range;          /* CLI_REAL */
    const char *const *choices; /* CLI_CHOICE: NULL-terminated */
    int (*parse)(void *field, const char *value, fiv_err_t *err); /* CLI_CUSTOM */
    const char *domain;         /* CLI_CUSTOM, CLI_TEXT: the values it takes, as help says them */
    int repeat;                 /* may be given more than once */
} cli_opt_t;

/* A model option's default as one subcommand has it (fiv study's finite contact), for its help. */
typedef struct {
    const char *name, *def;
} cli_model_default_t;

/* A subcommand. Its arguments are a struct of args_size bytes; when it takes the model options (model),
 * that struct begins with a cli_model_opts_t (cli.h). */
typedef struct {
    const char *name;
    const char *summary;        /* one line for fiv --help */
    const char *usage;          /* after "fiv NAME " */
    const char *about;          /* paragraphs of the subcommand's help ('\n' between them) */
    const cli_opt_t *opts;      /* its own options, ended by an entry whose name is NULL */
    int model;                  /* takes the model options */
    const char *const *model_refused; /* NULL, or the model options it does not take (NULL-terminated): */
    const char *model_refused_why;    /* refused with this reason, and left out of its help */
    const cli_model_default_t *model_defaults; /* NULL, or its own defaults of model options (name NULL ends) */
    size_t args_size;
    void (*defaults)(void *args); /* the defaults besides zero and the model options'; NULL: none */
    int (*run)(void *args);     /* the exit status (doc/output.md) */
    /* instead of run: a subcommand given the options after its name, which reads them itself (fiv sweep,
     * with cli_parse once MPI has started) */
    int (*run_argv)(int argc, char **argv);
} cli_command_t;

/* The subcommands, in the order fiv --help lists them. */
extern const cli_command_t *const cli_commands[];
extern const size_t cli_command_count;
const cli_command_t *cli_command_find(const char *name);

/* The model options (every subcommand that builds a model): their table, and the contact parameters
 * of the library's table (fiv/params.h) after it. */
extern const cli_opt_t cli_model_options[];

/* Whether c takes the model option NAME (the first len characters of name): not one it refuses. */
int cli_model_option_taken(const cli_command_t *c, const char *name, size_t len);

/* Reads argv[1..argc) into args (already given its defaults). Returns FIV_OK, CLI_PARSE_HELP when
 * -h or --help was given (nothing else is checked then), or FIV_EINPUT with the message in err. */
enum { CLI_PARSE_HELP = -100 };
int cli_parse(const cli_command_t *c, int argc, char **argv, void *args, fiv_err_t *err);

/* Help: the program's (the subcommands and the global options), a subcommand's (its usage, what it
 * does, every option with its domain and default), and all of it at once (--help-all, the man page's
 * text). */
void cli_help_program(FILE *out);
void cli_help_command(FILE *out, const cli_command_t *c);
void cli_help_all(FILE *out);
/* "fiv 0.1.0" and the libraries' versions. */
void cli_version(FILE *out);

/* The noun for a count: one when n is 1, else many ("%ld %s", n, cli_plural(n, "mode", "modes")). */
const char *cli_plural(long n, const char *one, const char *many);

#endif
