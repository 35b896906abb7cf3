/* Shared pieces of the fiv program: option parsing, the model options of CLI.md, output. */
#ifndef FIV_CLI_H
#define FIV_CLI_H

#include <stdio.h>
#include "fiv/model.h"
#include "fiv/roots.h"

/* Exit statuses of CLI.md. 2 also when output could not be written (a full disk, a closed stdout, out
 * of memory): nothing was, or a message says what; a signal ends a run with 128 + signal. */
enum { EXIT_CERTIFIED = 0, EXIT_UNCERTIFIED = 1, EXIT_BAD_INPUT = 2 };

/* Models larger than this are refused (E1's degree is 4N + 1; the solver's work grows as its square). */
#define CLI_MODES_MAX 2500
/* Models above this degree are solved in their modal form by default (fiv roots --method auto, and
 * fiv certify's exact model). In bench/RESULTS.md (synthetic p_E1) the expanded solver is faster at
 * degree 65 and 129 (8.6 and 75 ms against 22 and 130), the modal one from 257 (0.40 s against 1.2 s;
 * 1.7 s against 10 s at 513): the precision the expansion needs grows with the degree. */
#define CLI_AUTO_MODAL_DEGREE 192

/* The model options every model-building subcommand takes. */
typedef struct {
    const char *model_path;  /* NULL: the compiled-in Table 1 */
    const char *modes;
    double fmin, fmax;
    fiv_contact_t c;
    int kt_given;
    int reduced_poles;
    fiv_func_t f;
} cli_model_opts_t;

void cli_model_opts_default(cli_model_opts_t *o);
/* If argv[*i] is a model option, consumes it (and its value) and returns 1; 0 if not a model option;
 * -1 on a bad value (message in err). */
int cli_model_opt(cli_model_opts_t *o, int argc, char **argv, int *i, fiv_err_t *err);
int cli_model_build(fiv_model_t *m, const cli_model_opts_t *o, fiv_err_t *err);
/* "modes: pin1,disc1,...; mu = ..." for headers. */
void cli_model_describe(FILE *out, const char *prefix, const fiv_model_t *m, const cli_model_opts_t *o);

/* The value of option argv[*i] (argv[*i + 1]), or NULL with a message when missing. */
const char *cli_value(int argc, char **argv, int *i, fiv_err_t *err);
int cli_parse_long(long *out, const char *opt, const char *text, long lo, long hi, fiv_err_t *err);

/* Writes the CSV of roots (CLI.md columns first; with a model, also cond_modal, the modal form's own
 * condition number; then stability, on_axis, freq_radius): every row's disc as printed holds its
 * roots (fiv/decimal.h). Roots in the file's variable t = s / 2^var_log2 are rescaled here. When the
 * polynomial is axis-symmetric, the roots on the imaginary axis are proven there first (stability.h).
 * Returns FIV_OK or FIV_ENOMEM (nothing written); *exit_status the status the results call for. */
#include "fiv/modal.h"
typedef struct {
    long digits;                 /* digits asked */
    long var_log2;
    const fiv_modal_d_t *modal;  /* NULL: no cond_modal column */
    int double_centres;          /* a double method's approximations: printed with the full double */
    int axis_symmetric;          /* p(-s) = +-p(s) with real coefficients */
} cli_print_opts_t;
typedef struct {
    long ok, cluster, uncertified;   /* statuses as printed */
    long unstable, marginal, stable; /* stability of the printed discs */
    long on_axis;                    /* roots proven on the imaginary axis */
} cli_root_counts_t;
int cli_print_roots(FILE *out, fiv_roots_t *r, const cli_print_opts_t *o, cli_root_counts_t *counts,
                    int *exit_status);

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

int cmd_poly(int argc, char **argv);
int cmd_roots(int argc, char **argv);
int cmd_certify(int argc, char **argv);

/* fiv certify's work on values already read, against a file's polynomial q or the model m (p_f), one
 * of them NULL: prints the certify CSV and summary; returns the exit status, with *rc the library
 * status (non-zero: err says why, nothing printed). */
#include "fiv/certify.h"
#include "fiv/qpoly.h"
#include "fiv/rootsfile.h"
int cli_certify_given(const fiv_given_roots_t *g, const fiv_qpoly_t *q, const fiv_model_t *m, fiv_func_t f,
                      const fiv_cert_opts_t *co, fiv_err_t *err, int *rc);
/* One warning line on out when a file's variable is scaled (t = s / 2^M, M != 0) and the given values
 * look like roots in t, not s: more of them lie near a root once multiplied by 2^M than as given. */
void cli_certify_scaled_hint(FILE *out, const fiv_cert_t *c, const fiv_given_roots_t *g, long var_log2);
int cmd_perturb(int argc, char **argv);
int cmd_reduce(int argc, char **argv);
int cmd_locus(int argc, char **argv);
int cmd_study(int argc, char **argv);
int cmd_sweep(int argc, char **argv);

#endif
