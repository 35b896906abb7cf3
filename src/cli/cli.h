/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared pieces of the fiv program: the model options of CLI.md, the roots CSV, checked output. */
#ifndef FIV_CLI_H
#define FIV_CLI_H

#include <stdio.h>
#include "fiv/model.h"
#include "fiv/roots.h"

/* Exit statuses of CLI.md. 2 also when output could not be written (a full disk, a closed stdout, out
 * of memory): nothing was, or a message says what; a signal ends a run with 128 + signal. */
enum { EXIT_CERTIFIED = 0, EXIT_UNCERTIFIED = 1, EXIT_BAD_INPUT = 2 };

/* The model options every model-building subcommand takes (optable.h reads them: cli_model_options and
 * the contact parameters of fiv/params.h). A subcommand's arguments begin with this struct. */
typedef struct {
    const char *model_path;  /* NULL: the compiled-in Table 1 */
    const char *modes;
    double fmin, fmax;
    fiv_contact_t c;
    unsigned given;          /* bit k: the contact parameter fiv_param_table[k] was given */
    int any;                 /* some model option was given */
    int reduced_poles;
    fiv_func_t f;
} cli_model_opts_t;

void cli_model_opts_default(cli_model_opts_t *o);
/* The model: the table read and selected, a parameter left out following the one it follows (kt = kn). */
int cli_model_build(fiv_model_t *m, const cli_model_opts_t *o, fiv_err_t *err);
/* "model: TABLE, N modes: pin1,...", then "function D; mu = 0.5 (...); ..." for headers and summaries. */
void cli_model_describe(FILE *out, const char *prefix, const fiv_model_t *m, const cli_model_opts_t *o);
/* The name of the model's table as messages give it. */
const char *cli_table_name(const cli_model_opts_t *o);

/* Strict readers of option values, naming the option (opt) in any message. */
int cli_parse_long(long *out, const char *opt, const char *text, long lo, long hi, fiv_err_t *err);
#include "optable.h"
int cli_parse_real(double *out, const char *opt, const char *text, cli_range_t range, fiv_err_t *err);
const char *cli_range_name(cli_range_t r); /* "> 0", "in [0, 1)" */
/* CLI_CUSTOM readers shared by subcommands: --noise REL (a double in [0, 1)), and one more --vary
 * NAME=LO:HI into vary[*n] (at most max). */
#include "fiv/params.h"
int cli_parse_noise(void *field, const char *v, fiv_err_t *err);
int cli_add_vary(fiv_vary_t *vary, long *n, long max, const char *v, fiv_err_t *err);

/* Writes the CSV of roots to standard output (CLI.md columns first; from a model, also cond_modal, the
 * modal form's own condition number; then stability, on_axis, freq_radius), sorted by the printed
 * frequency, then growth: every row's disc as printed holds its roots (fiv/decimal.h). Returns FIV_OK,
 * or the failure in err (nothing written); *exit_status the status the results call for, counts what
 * was printed. */
typedef struct {
    long digits;                 /* digits asked */
    const fiv_model_t *model;    /* NULL: no cond_modal column */
    fiv_func_t f;
    int double_centres;          /* a double method's approximations: printed with the full double */
    int positive;                /* leave out the lower member of each pair proven conjugate */
    const char *on_axis;         /* NULL, or [n]: the root is proven on the imaginary axis */
} cli_print_opts_t;
typedef struct {
    long ok, cluster, uncertified;   /* statuses as printed */
    long unstable, marginal, stable; /* stability of the printed discs */
    long left_out;                   /* rows --positive left out */
} cli_root_counts_t;
int cli_print_roots(const fiv_roots_t *r, const cli_print_opts_t *o, cli_root_counts_t *counts, int *exit_status,
                    fiv_err_t *err);

/* Standard output held in memory until the command has succeeded, so that a failure leaves no partial
 * output (cli_files.c). Out of memory for it ends the run (interrupt.h). */
typedef struct {
    char *buf;
    size_t len;
    FILE *f;
    int error; /* set (an errno value) when what was written into f is not all there: commit refuses */
} cli_out_t;
void cli_out_open(cli_out_t *o);
/* Writes it to standard output and frees it. A failed write is one message in err ("standard output:"
 * and the OS error; FIV_EINPUT, exit 2), with a regular file cut back to where it ended before. */
int cli_out_commit(cli_out_t *o, fiv_err_t *err);
void cli_out_discard(cli_out_t *o);

/* What fiv certify prints of a judgement (certify_print.c): the CSV on standard output, the summary and
 * the scaled-variable hint on stderr; *status the exit status. FIV_OK, or the failure in err. */
#include "fiv/certify.h"
#include "fiv/rootsfile.h"
int cli_certify_print(const fiv_cert_t *c, const fiv_given_roots_t *g, long var_log2, const fiv_cert_opts_t *co,
                      double secs, fiv_err_t *err, int *status);
/* One warning line on out when a file's variable is scaled (t = s / 2^M, M != 0) and the given values
 * look like roots in t, not s: more of them lie near a root once multiplied by 2^M than as given. */
void cli_certify_scaled_hint(FILE *out, const fiv_cert_t *c, const fiv_given_roots_t *g, long var_log2);

/* The subcommands (optable.h), each in its cmd_NAME.c. */
extern const cli_command_t cli_cmd_poly, cli_cmd_roots, cli_cmd_certify, cli_cmd_perturb, cli_cmd_reduce, cli_cmd_locus,
    cli_cmd_study, cli_cmd_sweep, cli_cmd_boundary;
/* fiv sweep takes argv: it reads it with its table (cli_parse) once MPI has started. */
int cmd_sweep(int argc, char **argv);

#include "progress.h"

#endif
