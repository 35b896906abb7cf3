/* fiv locus: root loci as one contact parameter sweeps a range, by certified continuation, with the
 * paper's limits checked (section 3, Figs. 3-5). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_files.h"
#include "fiv/locus.h"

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

static const char *unit(const char *name)
{
    return !strcmp(name, "mu") ? "" : !strcmp(name, "epsN0") ? " N s/m" : " N/m";
}

int cmd_locus(int argc, char **argv)
{
    cli_model_opts_t mo;
    cli_model_opts_default(&mo);
    fiv_locus_opts_t lo;
    fiv_locus_opts_default(&lo);
    fiv_sweep_t sw;
    int have_sweep = 0;
    double fmax_plot = NAN;
    const char *out_dir = NULL;
    fiv_err_t err;
    fiv_model_t m;
    for (int i = 1; i < argc; i++) {
        int r = cli_model_opt(&mo, argc, argv, &i, &err);
        if (r < 0) goto bad;
        if (r > 0) continue;
        const char *opt = argv[i], *v;
        long x;
        if (!strcmp(opt, "--no-checks")) {
            lo.checks = 0;
            continue;
        }
        if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
        if (!strcmp(opt, "--sweep")) { /* given twice: refused before this (main.c) */
            if (fiv_sweep_parse(&sw, v, &err)) goto bad;
            have_sweep = 1;
        } else if (!strcmp(opt, "--digits")) {
            if (cli_parse_long(&x, opt, v, 1, 1000, &err)) goto bad;
            lo.digits = x;
        } else if (!strcmp(opt, "--max-splits")) {
            if (cli_parse_long(&x, opt, v, 0, 30, &err)) goto bad;
            lo.max_splits = (int)x;
        } else if (!strcmp(opt, "--plot-fmax")) {
            fiv_num_t n;
            fiv_err_t e;
            if (fiv_num_parse(&n, v, &e) || !(n.d > 0)) {
                fiv_err_set(&err, FIV_EINPUT, "--plot-fmax: '%s' is not a frequency > 0 (Hz)", v);
                goto bad;
            }
            fmax_plot = n.d;
        } else if (!strcmp(opt, "--out")) out_dir = v;
        else {
            fiv_err_set(&err, FIV_EINPUT, "unknown option '%s'", opt);
            goto bad;
        }
    }
    if (!have_sweep) {
        fiv_err_set(&err, FIV_EINPUT, "--sweep NAME=LO:HI[:N] is required (NAME kn, kt, epsN0 or mu)");
        goto bad;
    }
    /* kt follows kn (CLI.md: kt defaults to kn) unless --kt fixes it */
    lo.tie_kt = !mo.kt_given;
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (out_dir && cli_outdir_begin(&od, out_dir, &err)) goto bad;
    if (cli_model_build(&m, &mo, &err)) goto bad;
    if (!(fmax_plot > 0)) {
        fmax_plot = 0;
        for (size_t j = 0; j < m.table.n; j++) fmax_plot = fmax(fmax_plot, m.table.modes[j].f_hz.d);
        fmax_plot *= 1.1;
    }
    const char *name = sw.name;
    int depends = !((mo.f == FIV_FUNC_D && (!strcmp(name, "kt") || !strcmp(name, "epsN0"))) ||
                    (mo.f == FIV_FUNC_E2 && (!strcmp(name, "mu") || (!strcmp(name, "kn") && !lo.tie_kt))));
    if (!depends)
        fprintf(stderr, "fiv locus: note: %s does not depend on %s: every value gives the same roots\n",
                fiv_func_name(mo.f), name);
    fiv_locus_t l;
    if (fiv_locus_run(&l, &m, mo.f, &sw, &lo, &err)) {
        fiv_model_clear(&m);
        goto bad;
    }
    long failed = 0;
    for (long c = 0; c < l.nchecks; c++) failed += !l.checks[c].pass;
    char tie[160] = "";
    if (!strcmp(name, "kn"))
        snprintf(tie, sizeof tie, "; %s", l.tie_kt ? "kt = kn at every value (no --kt given)" : "kt fixed by --kt");
    locus_ctx_t ctx = {&l, fmax_plot, ""};
    snprintf(ctx.title, sizeof ctx.title, "Root loci of %s as %s goes %g to %g%s%s, %s (mu = %s)", fiv_func_name(mo.f),
             name, sw.lo, sw.hi, unit(name), l.tie_kt ? " (kt = kn)" : "", m.c.mu.d >= 0 ? "clockwise" : "anticlockwise",
             m.c.mu.text);
    int charts = out_dir ? write_dir(&od, &ctx) : 0;
    cli_out_t out;
    cli_out_open(&out);
    fprintf(out.f, "# fiv locus: %s = %.10g..%.10g%s, %ld %s values%s\n", name, sw.lo, sw.hi, unit(name), sw.steps,
            sw.log ? "log-spaced" : "evenly spaced", tie);
    cli_model_describe(out.f, "# ", &m, &mo);
    fprintf(out.f, "# continuation: each value started from the previous roots; %ld certified solves (%ld extra "
                   "substeps), %ld steps still ambiguous; %ld of %ld roots uncertified (%ld digits asked)\n",
            l.solves, l.solves - l.steps, l.ambiguous, l.uncertified, l.steps * l.n, lo.digits);
    char line[1024];
    for (long c = 0; c < l.nchecks; c++) {
        fiv_locus_check_describe(line, sizeof line, &l.checks[c]);
        fprintf(out.f, "# check: %s\n", line);
    }
    if (fiv_locus_write_csv(out.f, &l)) out.error = ENOMEM;
    if (cli_finish(&out, out_dir ? &od : NULL, &err)) {
        fiv_locus_clear(&l);
        fiv_model_clear(&m);
        goto bad;
    }
    for (long c = 0; c < l.nchecks; c++) { /* after the output: a failure to write it is one line */
        fiv_locus_check_describe(line, sizeof line, &l.checks[c]);
        fprintf(stderr, "fiv locus: check: %s\n", line);
    }
    fprintf(stderr,
            "fiv locus: %ld values x %ld roots of p_%s, %ld solves, %ld ambiguous steps, %ld uncertified, "
            "%ld of %ld checks failed%s%s; %.2f s\n",
            l.steps, l.n, fiv_func_name(mo.f), l.solves, l.ambiguous, l.uncertified, failed, l.nchecks,
            out_dir ? (charts ? "; chart in " : "; data in ") : "", out_dir ? out_dir : "", l.seconds);
    /* ambiguous steps (branch points) are reported, not failures: the roots themselves are certified */
    int status = l.uncertified || failed ? EXIT_UNCERTIFIED : EXIT_CERTIFIED;
    fiv_locus_clear(&l);
    fiv_model_clear(&m);
    return status;
bad:
    fprintf(stderr, "fiv locus: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}
