/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv roots ([model options] | --poly FILE): every root of a model's characteristic polynomial or of a
 * polynomial file, certified (fiv/solve.h), printed as CSV (print.c). */
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fiv/polyio.h"
#include "fiv/solve.h"

typedef struct {
    cli_model_opts_t mo;
    const char *poly;
    long digits;
    int method;     /* fiv_method_t */
    int prec;       /* 0 adaptive, 1 double */
    int goal;       /* fiv_goal_t */
    int descending, certify, positive;
    const char *region;
    int unstable;
} roots_args_t;

static void defaults(void *p)
{
    roots_args_t *a = p;
    a->digits = 16;
    a->method = FIV_METHOD_AUTO;
}

static const char *const precs[] = {"adaptive", "double", NULL};
static const char *const goals[] = {"digits", "isolate", NULL};

#define A(field) offsetof(roots_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "poly", .metavar = "FILE", .kind = CLI_TEXT, .offset = A(poly), .domain = "instead of model options",
     .help = "the polynomial: a coef file (fiv poly's format: one coefficient a line, ascending powers) or an MPSolve "
             ".pol file, its decimals exact ('-': standard input)"},
    {.name = "descending", .kind = CLI_FLAG, .offset = A(descending),
     .help = "the --poly coefficient file lists the highest power first (numpy's order)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 100000, .def = "16",
     .help = "significant digits each root is certified to (status ok)"},
    {.name = "method", .metavar = "M", .kind = CLI_CHOICE, .offset = A(method), .choices = fiv_method_names,
     .def = "auto",
     .help = "auto: the modal form for a model (the expansion where it declines), the exact coefficients for a file; "
             "aberth: the expanded coefficients; modal: the modal form, never expanded; double: the double-precision "
             "stage alone; gsl: GSL's companion-matrix roots; for double and gsl the discs are still certified"},
    {.name = "prec", .metavar = "P", .kind = CLI_CHOICE, .offset = A(prec), .choices = precs, .def = "adaptive",
     .help = "double: the double-precision stage only (as --method double), no escalation"},
    {.name = "goal", .metavar = "G", .kind = CLI_CHOICE, .offset = A(goal), .choices = goals, .def = "digits",
     .help = "digits: every root to N digits; isolate: stop once each root's disc is isolated"},
    {.name = "certify", .kind = CLI_FLAG, .offset = A(certify),
     .help = "with --method double or gsl: print fiv certify's judgement of those double results instead"},
    {.name = "positive", .kind = CLI_FLAG, .offset = A(positive),
     .help = "one root of each conjugate pair: the rows in the lower half-plane whose conjugate is proven a root of "
             "its own are left out (real coefficients only)"},
    {.name = "region", .metavar = "R", .kind = CLI_TEXT, .offset = A(region),
     .domain = "right|left|upper|lower|inside|outside|real|box:RE0,RE1,F0,F1",
     .help = "only the roots whose disc meets the region (closed): Re s >= 0, Re s <= 0, Im s >= 0, Im s <= 0, |s| <= 1, "
             "|s| >= 1, the real axis, or RE0 <= Re s <= RE1 with frequency F0 <= Im s / 2 pi <= F1 Hz; a root whose disc "
             "is proven outside is refined no further and left out (the summary counts them)"},
    {.name = "unstable", .kind = CLI_FLAG, .offset = A(unstable),
     .help = "only the roots not proven stable: --region right (the discs that meet Re s >= 0)"},
    {0}};

/* What the rows left out were, on the summary line. */
static void left_out(const roots_args_t *a, const cli_root_counts_t *k, long n)
{
    if (!k->left_out && !k->region_out) return;
    fprintf(stderr, "; %ld printed (", n - k->left_out - k->region_out);
    if (k->left_out) fprintf(stderr, "--positive: %ld conjugates left out%s", k->left_out, k->region_out ? "; " : "");
    if (k->region_out && a->unstable)
        fprintf(stderr, "--unstable: %ld left out, proven stable: their discs lie in Re s < 0", k->region_out);
    else if (k->region_out)
        fprintf(stderr, "--region %s: %ld left out, their discs proven outside it", a->region, k->region_out);
    fprintf(stderr, ")");
}

static void summary(const fiv_solution_t *s, const roots_args_t *a, const cli_root_counts_t *k, double secs)
{
    long n = s->roots.n;
    fprintf(stderr, "fiv roots: %ld %s of %s (method %s", n, cli_plural(n, "root", "roots"), s->what,
            fiv_method_names[s->method]);
    if (a->method == FIV_METHOD_AUTO) fprintf(stderr, ", %s", s->why);
    fprintf(stderr, "); %ld ok, %ld cluster, %ld uncertified at %ld %s; %ld unstable, %ld marginal, %ld stable "
                    "(from the printed discs",
            k->ok, k->cluster, k->uncertified, a->digits, cli_plural(a->digits, "digit", "digits"), k->unstable, k->marginal,
            k->stable);
    if (s->axis_symmetric) fprintf(stderr, "; %ld proven on the imaginary axis, p(-s) = +-p(s)", s->on_axis_count);
    if (s->gsl_underflowed)
        fprintf(stderr, "; %ld of GSL's scaled coefficients underflowed to 0 in double", s->gsl_underflowed);
    fprintf(stderr, ")");
    left_out(a, k, n);
    fprintf(stderr, "; precision up to %ld bits%s; %.3f s\n", (long)s->roots.prec_max,
            s->method == FIV_METHOD_DOUBLE ? " (double-precision roots; their discs certified)" : "", secs);
}

/* fiv certify's judgement of the double results, as given and for the exact model. */
static int judge(const fiv_solution_t *s, const fiv_qpoly_t *q, const fiv_model_t *m, fiv_func_t f, clock_t t0,
                 fiv_err_t *err, int *status)
{
    fiv_given_roots_t g = {s->n_approx, s->approx, NULL};
    long *lines = calloc((size_t)(s->n_approx > 0 ? s->n_approx : 1), sizeof(long));
    if (!lines) return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld roots", s->n_approx);
    g.line = lines; /* no file: every value's line is 0 */
    fiv_cert_opts_t co;
    fiv_cert_opts_default(&co);
    fiv_cert_t c;
    int rc = q ? fiv_certify_of_qpoly(&c, q, g.z, g.n, &co, err) : fiv_certify_of_model(&c, m, f, g.z, g.n, &co, err);
    if (!rc) {
        rc = cli_certify_print(&c, &g, q ? q->var_log2 : 0, &co, (double)(clock() - t0) / CLOCKS_PER_SEC, err, status);
        fiv_cert_clear(&c);
    }
    free(lines);
    return rc;
}

static int run(void *p)
{
    roots_args_t *a = p;
    fiv_err_t err;
    int rc = FIV_EINPUT;
    fiv_method_t method = a->method;
    if (a->prec && (method == FIV_METHOD_ABERTH || method == FIV_METHOD_AUTO)) method = FIV_METHOD_DOUBLE;
    if (a->poly && a->mo.any) fiv_err_set(&err, FIV_EINPUT, "--poly cannot be combined with model options");
    else if (a->descending && !a->poly)
        fiv_err_set(&err, FIV_EINPUT, "--descending gives the order of a --poly coefficient file: there is no --poly");
    else if (a->poly && method == FIV_METHOD_MODAL)
        fiv_err_set(&err, FIV_EINPUT, "--method modal evaluates a model's modal form: it takes model options, not --poly");
    else if (a->certify && method != FIV_METHOD_DOUBLE && method != FIV_METHOD_GSL)
        fiv_err_set(&err, FIV_EINPUT, "--certify judges double-precision results: use it with --method double or gsl");
    else if (a->certify && a->positive)
        fiv_err_set(&err, FIV_EINPUT, "--positive chooses rows of the roots table: --certify prints another table");
    else if (a->unstable && a->region)
        fiv_err_set(&err, FIV_EINPUT, "--unstable is --region right: give one of them");
    else if (a->certify && (a->region || a->unstable))
        fiv_err_set(&err, FIV_EINPUT, "--%s chooses rows of the roots table: --certify prints another table",
                    a->region ? "region" : "unstable");
    else rc = FIV_OK;
    fiv_region_t region;
    if (!rc && (a->region || a->unstable)) rc = fiv_region_parse(&region, a->unstable ? "right" : a->region, &err);
    if (rc) goto bad;
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    ro.digits = a->digits;
    ro.goal = a->goal;
    ro.want_cond = 1;
    ro.double_only = method == FIV_METHOD_DOUBLE;
    if (a->region || a->unstable) fiv_region_opts(&ro, &region);
    if (a->digits > fiv_roots_digits_within_cap(&ro))
        fprintf(stderr, "fiv roots: --digits %ld needs more than the precision cap of %ld bits (about %ld digits): "
                        "roots that cannot reach it are reported uncertified\n",
                a->digits, (long)fiv_roots_prec_cap(&ro, 1), fiv_roots_digits_within_cap(&ro));

    clock_t t0 = clock();
    fiv_model_t m;
    fiv_qpoly_t q;
    fiv_solution_t s;
    cli_progress_t pg;
    if (a->poly) rc = fiv_poly_read_order(&q, a->poly, a->descending ? FIV_POLY_DESCENDING : FIV_POLY_ASCENDING, &err);
    else rc = cli_model_build(&m, &a->mo, &err);
    if (rc) goto bad;
    if (a->positive && a->poly && q.is_complex) {
        fiv_qpoly_clear(&q);
        rc = fiv_err_set(&err, FIV_EINPUT, "--positive: %s has complex coefficients: its roots come in no conjugate pairs",
                         a->poly);
        goto bad;
    }
    cli_progress_start(&pg, "fiv roots", "solving");
    rc = a->poly ? fiv_solve_qpoly(&s, &q, method, &ro, &err) : fiv_solve_model(&s, &m, a->mo.f, method, &ro, &err);
    cli_progress_stop(&pg);
    int status = EXIT_BAD_INPUT;
    if (rc && method == FIV_METHOD_GSL) { /* the method named in the message */
        char why[sizeof err.msg];
        snprintf(why, sizeof why, "%s", err.msg);
        fiv_err_set(&err, rc, "--method gsl: %s", why);
    }
    if (!rc && a->certify) {
        rc = judge(&s, a->poly ? &q : NULL, a->poly ? NULL : &m, a->mo.f, t0, &err, &status);
    } else if (!rc) {
        cli_print_opts_t po = {a->digits, a->poly ? NULL : &m, a->mo.f,
                               method == FIV_METHOD_DOUBLE || method == FIV_METHOD_GSL, a->positive, s.on_axis,
                               a->region || a->unstable ? &region : NULL};
        cli_root_counts_t k;
        if (!(rc = cli_print_roots(&s.roots, &po, &k, &status, &err)))
            summary(&s, a, &k, (double)(clock() - t0) / CLOCKS_PER_SEC);
    }
    fiv_solution_clear(&s); /* emptied already when the solve failed */
    if (a->poly) fiv_qpoly_clear(&q);
    else fiv_model_clear(&m);
    if (rc) goto bad;
    return status;
bad:
    fprintf(stderr, "fiv roots: %s\n", err.msg);
    return rc == FIV_ENUM ? EXIT_UNCERTIFIED : EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_roots = {
    .name = "roots",
    .summary = "all roots, each with a certified inclusion radius (CSV), and how many are unstable",
    .usage = "([model options] | --poly FILE) [options]",
    .about = "Every root of the model's characteristic polynomial p_D, p_E1 or p_E2, or of a polynomial file, as CSV "
             "on standard output: re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real (then cond_modal "
             "from a model) and stability,on_axis,freq_radius,count_by, sorted by frequency, then growth. Each row is true as "
             "printed: the disc centred on the decimal re, im with the decimal radius holds the root. status ok "
             "(certified to N digits), cluster (isolated only as a group) or uncertified; stability unstable "
             "(growth > radius), stable (growth < -radius) or marginal, read from the printed disc; count_by how cluster_size "
             "was established: isolated (one disc, one root), component (a cluster's count: its discs' connected "
             "component), component_after_restart (its discs' centres placed by a cluster restart) or none. A summary line on "
             "standard error counts them.",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(roots_args_t),
    .defaults = defaults,
    .run = run,
};
