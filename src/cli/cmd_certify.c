/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv certify (--poly FILE | [model options]) --roots FILE: another program's roots judged against
 * certified roots (certify.h), both of the polynomial as that program saw it and of the exact model.
 * CSV columns: re,im (the value as given; for a missing root, the root), radius (certified disc around
 * it), correct_digits, status (ok, cluster, wrong, missing), isolated, true_re, true_im, true_radius (the
 * matched root of the polynomial as given), correct_digits_exact_model, dominant_error (solver or
 * representation), solver_error, representation_error (relative), disc_from (given_set: the given
 * values' own inclusion discs; true_root: reaching the true root), line (of the roots file; 0 for a
 * missing root). Rows: the given values in file order, then the missing roots. */
#include <stddef.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fiv/polyio.h"

typedef struct {
    cli_model_opts_t mo;
    const char *poly, *roots;
    int descending;
    long digits, ok_digits;
} certify_args_t;

static void defaults(void *p)
{
    certify_args_t *a = p;
    fiv_cert_opts_t co;
    fiv_cert_opts_default(&co);
    a->digits = co.max_digits;
    a->ok_digits = 0; /* not given: the library's default, at most --digits */
}

#define A(field) offsetof(certify_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "roots", .metavar = "FILE", .kind = CLI_TEXT, .offset = A(roots), .domain = "required",
     .help = "the roots to judge: re im or re,im lines, a fiv roots CSV, MPSolve's output or .res, Python's or numpy's "
             "complex repr or printed arrays, Octave's a + bi ('-': standard input)"},
    {.name = "poly", .metavar = "FILE", .kind = CLI_TEXT, .offset = A(poly), .domain = "instead of model options",
     .help = "the polynomial as given: a coef file (fiv poly's format) or an MPSolve .pol file ('-': standard input); "
             "without it, the model's coefficients rounded to double, and the exact model"},
    {.name = "descending", .kind = CLI_FLAG, .offset = A(descending),
     .help = "the --poly coefficient file lists the highest power first (numpy's order)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 100000, .def = "17",
     .help = "the most correct digits reported (the true roots are certified to N + 5)"},
    {.name = "ok-digits", .metavar = "K", .kind = CLI_INT, .offset = A(ok_digits), .lo = 1, .hi = 100000,
     .def = "6, at most N", .help = "the correct digits a value needs, against both polynomials, to be ok"},
    {0}};

static int run(void *p)
{
    certify_args_t *a = p;
    fiv_err_t err;
    fiv_cert_opts_t co;
    fiv_cert_opts_default(&co);
    co.max_digits = a->digits;
    int rc = FIV_EINPUT;
    if (a->poly && a->mo.any) fiv_err_set(&err, FIV_EINPUT, "--poly cannot be combined with model options");
    else if (a->descending && !a->poly)
        fiv_err_set(&err, FIV_EINPUT, "--descending gives the order of a --poly coefficient file: there is no --poly");
    else if (a->ok_digits > co.max_digits)
        fiv_err_set(&err, FIV_EINPUT, "--ok-digits: %ld is more than the %ld digits judged (--digits)", a->ok_digits,
                    co.max_digits);
    else if (!a->roots) fiv_err_set(&err, FIV_EINPUT, "--roots FILE is required (the roots to certify)");
    else if (!strcmp(a->roots, "-") && (a->poly ? a->poly : a->mo.model_path) &&
             !strcmp(a->poly ? a->poly : a->mo.model_path, "-"))
        fiv_err_set(&err, FIV_EINPUT, "--roots - and %s -: standard input can be read by one of them only",
                    a->poly ? "--poly" : "--model");
    else rc = FIV_OK;
    if (rc) goto bad;
    co.ok_digits = a->ok_digits ? a->ok_digits : co.ok_digits < co.max_digits ? co.ok_digits : co.max_digits;

    clock_t t0 = clock();
    fiv_given_roots_t g;
    if ((rc = fiv_given_roots_read(&g, a->roots, &err))) goto bad;
    fiv_qpoly_t q;
    fiv_model_t m;
    fiv_cert_t c;
    int status = EXIT_BAD_INPUT;
    long var_log2 = 0;
    cli_progress_t pg;
    cli_progress_start(&pg, "fiv certify", "certifying");
    if (a->poly) {
        if (!(rc = fiv_poly_read_order(&q, a->poly, a->descending ? FIV_POLY_DESCENDING : FIV_POLY_ASCENDING, &err))) {
            var_log2 = q.var_log2;
            rc = fiv_certify_of_qpoly(&c, &q, g.z, g.n, &co, &err);
            fiv_qpoly_clear(&q);
        }
    } else if (!(rc = cli_model_build(&m, &a->mo, &err))) {
        rc = fiv_certify_of_model(&c, &m, a->mo.f, g.z, g.n, &co, &err);
        fiv_model_clear(&m);
    }
    cli_progress_stop(&pg);
    if (!rc) {
        rc = cli_certify_print(&c, &g, var_log2, &co, (double)(clock() - t0) / CLOCKS_PER_SEC, &err, &status);
        if (!rc && a->poly) cli_certify_order_hint(stderr, &c, &g, a->descending);
        fiv_cert_clear(&c);
    }
    fiv_given_roots_clear(&g);
    if (rc) goto bad;
    return status;
bad:
    fprintf(stderr, "fiv certify: %s\n", err.msg);
    return rc == FIV_ENUM ? EXIT_UNCERTIFIED : EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_certify = {
    .name = "certify",
    .summary = "judge another program's roots (--roots FILE): certified discs, correct digits, ok, cluster, wrong "
               "or missing",
    .usage = "(--poly FILE | [model options]) --roots FILE [options]",
    .about = "Judges approximate roots from any program against certified roots, both of the polynomial as that program "
             "saw it (a file's exact decimals; from a model, its coefficients rounded to double as fiv poly --prec "
             "double writes them) and of the exact model. Each value is matched to a true root of its own, closest "
             "pairs first; wrong: left without a root or fewer than K correct digits; missing: a root no value was "
             "matched to. CSV on standard output: re,im,radius,correct_digits,status,isolated,true_re,true_im,"
             "true_radius,correct_digits_exact_model,dominant_error,solver_error,representation_error,disc_from,line. "
             "Exit status 0 when every row is ok, 1 otherwise.",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(certify_args_t),
    .defaults = defaults,
    .run = run,
};
