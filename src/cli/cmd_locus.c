/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv locus: root loci as one contact parameter sweeps a range, by certified continuation, with the
 * paper's limits checked (section 3, Figs. 3-5). */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_files.h"
#include "fiv/locus.h"
#include "fiv/params.h"

typedef struct {
    const fiv_locus_t *l;
    double fmax;
    char title[512];
} locus_ctx_t;

static int w_csv(FILE *f, const void *p) { return fiv_locus_write_csv(f, ((const locus_ctx_t *)p)->l); }
static int w_paths(FILE *f, const void *p) { return fiv_locus_write_paths(f, ((const locus_ctx_t *)p)->l), 0; }
static int w_points(FILE *f, const void *p) { return fiv_locus_write_points(f, ((const locus_ctx_t *)p)->l), 0; }
static int w_checks(FILE *f, const void *p) { return fiv_locus_write_checks(f, ((const locus_ctx_t *)p)->l), 0; }
static int w_gp(FILE *f, const void *p)
{
    const locus_ctx_t *x = p;
    fiv_locus_write_gnuplot(f, x->l, x->fmax, ".", "locus", x->title); /* paths relative to the folder */
    return 0;
}

/* The files and the chart; 1 when the chart was drawn. */
static int write_dir(cli_outdir_t *d, const locus_ctx_t *x)
{
    static const char *const names[] = {"locus.csv", "locus_paths.csv", "locus_points.csv", "locus_checks.csv", "locus.gp"};
    int (*const writers[])(FILE *, const void *) = {w_csv, w_paths, w_points, w_checks, w_gp};
    for (int k = 0; k < 5; k++) cli_outdir_write(d, names[k], writers[k], x);
    return cli_gnuplot(d, "locus.gp", "fiv locus");
}

typedef struct {
    cli_model_opts_t mo;
    const char *sweep, *out_dir;
    long digits, max_splits;
    double plot_fmax;
    int no_checks;
} locus_args_t;

static void defaults(void *p)
{
    locus_args_t *a = p;
    fiv_locus_opts_t lo;
    fiv_locus_opts_default(&lo);
    a->digits = lo.digits;
    a->max_splits = lo.max_splits;
}

#define A(field) offsetof(locus_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "sweep", .metavar = "NAME=LO:HI[:N]", .kind = CLI_TEXT, .offset = A(sweep),
     .domain = "required; NAME kn, kt, epsN0 (log-spaced), mu, zeta or f.MODE (evenly); N 2..100000",
     .help = "the parameter swept and its range, N values with both ends (default 10 a decade + 1, or 21)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 1000, .def = "16",
     .help = "digits each root is certified to"},
    {.name = "max-splits", .metavar = "K", .kind = CLI_INT, .offset = A(max_splits), .lo = 0, .hi = 30, .def = "10",
     .help = "times a step may be halved so that every root keeps its identity (2^K substeps at most)"},
    {.name = "no-checks", .kind = CLI_FLAG, .offset = A(no_checks),
     .help = "skip the limit checks of the paper's section 3 (kn -> 0, kn -> inf, kt -> inf, epsN0 -> 0 and inf)"},
    {.name = "plot-fmax", .metavar = "HZ", .kind = CLI_REAL, .offset = A(plot_fmax), .range = CLI_POSITIVE,
     .def = "1.1 times the highest mode", .help = "the chart's highest frequency"},
    {.name = "out", .metavar = "DIR", .kind = CLI_TEXT, .offset = A(out_dir), .domain = "a folder fiv may write",
     .help = "also write locus.csv, locus_paths.csv, locus_points.csv, locus_checks.csv and the chart locus.png, .svg "
             "(gnuplot)"},
    {0}};

static const char *unit(const char *name)
{
    const fiv_param_t *p = fiv_param_find(name);
    return p ? p->unit : "";
}

static int run(void *p)
{
    locus_args_t *a = p;
    fiv_locus_opts_t lo;
    fiv_locus_opts_default(&lo);
    lo.checks = !a->no_checks;
    lo.digits = a->digits;
    lo.max_splits = (int)a->max_splits;
    fiv_sweep_t sw;
    double fmax_plot = a->plot_fmax;
    fiv_err_t err;
    fiv_model_t m;
    if (!a->sweep) {
        fiv_err_set(&err, FIV_EINPUT, "--sweep NAME=LO:HI[:N] is required (NAME kn, kt, epsN0, mu, zeta or f.MODE)");
        goto bad;
    }
    if (fiv_sweep_parse(&sw, a->sweep, &err)) goto bad;
    const char *name = sw.name;
    const fiv_param_t *param = fiv_param_find(name);
    /* kt follows kn (CLI.md: kt defaults to kn) unless --kt fixes it */
    const fiv_param_t *follower = fiv_param_follower(name);
    lo.tie_kt = follower && !(a->mo.given & (1u << (follower - fiv_param_table)));
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (a->out_dir && cli_outdir_begin(&od, a->out_dir, &err)) goto bad;
    if (cli_model_build(&m, &a->mo, &err)) goto bad;
    if (!(fmax_plot > 0)) {
        fmax_plot = 0;
        for (size_t j = 0; j < m.table.n; j++) fmax_plot = fmax(fmax_plot, m.table.modes[j].f_hz.d);
        fmax_plot *= 1.1;
    }
    if (!fiv_param_affects(param, a->mo.f, lo.tie_kt))
        fprintf(stderr, "fiv locus: note: %s does not depend on %s: every value gives the same roots\n",
                fiv_func_name(a->mo.f), name);
    cli_progress_t pg;
    cli_progress_counted(&pg, "fiv locus", "values", sw.steps);
    lo.progress = cli_progress_callback;
    lo.progress_ctx = &pg;
    fiv_locus_t l;
    int rc = fiv_locus_run(&l, &m, a->mo.f, &sw, &lo, &err);
    cli_progress_stop(&pg);
    if (rc) {
        fiv_model_clear(&m);
        goto bad;
    }
    long failed = 0;
    for (long c = 0; c < l.nchecks; c++) failed += !l.checks[c].pass;
    char tie[160] = "";
    if (follower)
        snprintf(tie, sizeof tie, "; %s", l.tie_kt ? "kt = kn at every value (no --kt given)" : "kt fixed by --kt");
    locus_ctx_t ctx = {&l, fmax_plot, ""};
    /* the direction is mu's sign: when mu itself is swept the model's own mu is not the chart's */
    char dir[128];
    if (!strcmp(name, "mu"))
        snprintf(dir, sizeof dir, "%s", sw.lo >= 0 ? "clockwise" : sw.hi <= 0 ? "anticlockwise"
                                                                     : "anticlockwise (mu < 0) to clockwise (mu > 0)");
    else snprintf(dir, sizeof dir, "%s (mu = %s)", m.c.mu.d >= 0 ? "clockwise" : "anticlockwise", m.c.mu.text);
    snprintf(ctx.title, sizeof ctx.title, "Root loci of %s as %s goes %g to %g%s%s%s, %s", fiv_func_name(a->mo.f), name,
             sw.lo, sw.hi, *unit(name) ? " " : "", unit(name), l.tie_kt ? " (kt = kn)" : "", dir);
    int charts = a->out_dir ? write_dir(&od, &ctx) : 0;
    cli_out_t out;
    cli_out_open(&out);
    if (fiv_locus_write_csv(out.f, &l)) out.error = ENOMEM;
    if (cli_finish(&out, a->out_dir ? &od : NULL, &err)) {
        fiv_locus_clear(&l);
        fiv_model_clear(&m);
        goto bad;
    }
    /* after the output: a failure to write it is one line */
    fprintf(stderr, "fiv locus: %s = %.10g..%.10g%s%s, %ld %s values%s\n", name, sw.lo, sw.hi, *unit(name) ? " " : "",
            unit(name), sw.steps, sw.log ? "log-spaced" : "evenly spaced", tie);
    cli_model_describe(stderr, "fiv locus: ", &m, &a->mo);
    char line[1024];
    for (long c = 0; c < l.nchecks; c++) {
        fiv_locus_check_describe(line, sizeof line, &l.checks[c]);
        fprintf(stderr, "fiv locus: check: %s\n", line);
    }
    fprintf(stderr,
            "fiv locus: %ld values x %ld %s of p_%s, %ld certified %s from the previous value's roots (%ld extra "
            "%s), %ld ambiguous %s (where a root could not be followed: after %d halvings of the step some root "
            "still moved more than a third of the way to another, a branch point or a near-collision; the roots there "
            "are certified, only which path is which is unsure), %ld of %ld roots uncertified (%ld digits asked), %ld of %ld %s failed%s%s; %.2f s\n",
            l.steps, l.n, cli_plural(l.n, "root", "roots"), fiv_func_name(a->mo.f), l.solves,
            cli_plural(l.solves, "solve", "solves"), l.solves - l.steps, cli_plural(l.solves - l.steps, "substep", "substeps"),
            l.ambiguous, cli_plural(l.ambiguous, "step", "steps"), lo.max_splits, l.uncertified, l.steps * l.n, lo.digits, failed, l.nchecks,
            cli_plural(l.nchecks, "check", "checks"), a->out_dir ? (charts ? "; chart in " : "; data in ") : "",
            a->out_dir ? a->out_dir : "", l.seconds);
    /* ambiguous steps (branch points) are reported, not failures: the roots themselves are certified */
    int status = l.uncertified || failed ? EXIT_UNCERTIFIED : EXIT_CERTIFIED;
    fiv_locus_clear(&l);
    fiv_model_clear(&m);
    return status;
bad:
    fprintf(stderr, "fiv locus: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_locus = {
    .name = "locus",
    .summary = "root loci as --sweep NAME=LO:HI[:N] varies a parameter, every step certified, with the paper's limit "
               "checks",
    .usage = "[model options] --sweep NAME=LO:HI[:N] [options]",
    .about = "Root loci by continuation as one parameter sweeps a range, every step certified (a step is halved where a "
             "root would lose its identity), with the limits of the paper's section 3 checked. CSV on standard output: "
             "NAME,root,re,im,radius,status,freq_hz,growth,stability,freq_radius, rows by value, then frequency and "
             "growth (root: the continued root's index); the sweep, the model and the checks on standard error.",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(locus_args_t),
    .defaults = defaults,
    .run = run,
};
