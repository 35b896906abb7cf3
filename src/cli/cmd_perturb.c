/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv perturb: numerical against physical sensitivity, root by root (the paper's Fig. 17). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "cli_files.h"
#include "fiv/constants.h"
#include "fiv/decimal.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"

/* The rows to print, in order: by frequency, then growth, the lower member of each proven conjugate
 * pair left out when positive; NULL when out of memory. *count: how many. */
static long *row_order(const fiv_perturb_t *r, int positive, long *count)
{
    long *o = malloc(sizeof *o * (size_t)(r->n + 1));
    if (!o || fiv_order_by_frequency(o, r->nominal, r->n)) {
        free(o);
        return NULL;
    }
    long k = 0;
    for (long q = 0; q < r->n; q++) {
        double complex z = r->nominal[o[q]];
        if (!(positive && cimag(z) < 0 && fabs(cimag(z)) > r->nominal_radius[o[q]])) o[k++] = o[q]; /* else its conjugate is a row */
    }
    *count = k;
    return o;
}

/* The per-root table, rows by frequency then growth; the nominal root's disc printed as certified
 * (fiv/decimal.h). */
static int write_table(FILE *out, const fiv_perturb_t *r, int positive)
{
    long rows;
    long *ord = row_order(r, positive, &rows);
    if (!ord) return FIV_ENOMEM;
    fputs("freq_hz,growth,numerical_spread,physical_spread,table_spread,ratio,verdict,stable_certain,"
          "stable_numerical,stable_physical,stable_table,kappa,pred_numerical,pred_physical,ambiguous,"
          "digits_modal_double,digits_monomial_double,kappa_modal,re,im,radius,stability,freq_radius\n",
          out);
    int rc = FIV_OK;
    for (long q = 0; q < rows && !rc; q++) {
        long i = ord[q];
        double num = r->spread[FIV_CLOUD_NUMERICAL][i], phys = r->spread[FIV_CLOUD_PHYSICAL][i];
        int sn = fiv_perturb_stability_kept(r, FIV_CLOUD_NUMERICAL, i), sp = fiv_perturb_stability_kept(r, FIV_CLOUD_PHYSICAL, i),
            st = fiv_perturb_stability_kept(r, FIV_CLOUD_TABLE, i);
        fiv_decimal_disc_t d;
        fiv_root_status_t printed;
        rc = fiv_decimal_row_d(&d, &printed, r->nominal[i], r->nominal_radius[i], FIV_ROOT_OK, r->digits);
        if (!rc)
            fprintf(out, "%s,%s,%.3e,%.3e,%.3e,%.3e,%s,%s,%s,%s,%s,%.3e,%.3e,%.3e,%s,%.1f,%.1f,%.3e,%s,%s,%s,%s,%s\n",
                    d.freq, d.re, num, phys, r->spread[FIV_CLOUD_TABLE][i], phys > 0 ? num / phys : INFINITY,
                    fiv_verdict_name(fiv_perturb_verdict(r, i)), sn && sp && st ? "yes" : "no", sn ? "yes" : "no",
                    r->members[FIV_CLOUD_PHYSICAL] ? (sp ? "yes" : "no") : "n/a",
                    r->members[FIV_CLOUD_TABLE] ? (st ? "yes" : "no") : "n/a", r->kappa[i], r->pred_numerical[i],
                    r->pred_physical[i], r->ambiguous[i] ? "yes" : "no", r->digits_modal_double[i],
                    r->digits_monomial_double[i], r->kappa_modal[i], d.re, d.im, d.radius,
                    fiv_stability_name(d.stability), d.freq_radius);
        fiv_decimal_disc_clear(&d);
    }
    free(ord);
    return rc;
}

static void write_clouds(FILE *out, const fiv_perturb_t *r)
{
    static const char *const kind[] = {"numerical", "physical", "table"};
    fputs("kind,member,root,freq_hz,growth,certified\n", out);
    for (int k = 0; k < FIV_CLOUDS; k++)
        for (long t = 0; t < r->members[k]; t++)
            for (long i = 0; i < r->n; i++) {
                double complex z = r->cloud[k][t * r->n + i];
                fprintf(out, "%s,%ld,%ld,%.15g,%.15g,%s\n", kind[k], t, i, cimag(z) / FIV_TWO_PI, creal(z),
                        r->uncertified[k][t * r->n + i] ? "no" : "yes");
            }
}

/* gnuplot script for the full band and a zoom on each numerically limited root (at most 8). */
static void write_plot_script(FILE *g, const fiv_perturb_t *r, const char *dir)
{
    fprintf(g, "set datafile separator ','\nset key outside top center horizontal\n"
               "set xlabel 'frequency (Hz)'\nset ylabel 'growth rate Re s (1/s)'\nset grid\n");
    /* the band of oscillating roots (positive frequencies), with their clouds: a far real root would
     * otherwise flatten the picture */
    double ylo = 0, yhi = 0, fhi = 0;
    for (long i = 0; i < r->n; i++) {
        if (cimag(r->nominal[i]) <= 0) continue;
        double sp = fmax(r->spread[FIV_CLOUD_NUMERICAL][i], r->spread[FIV_CLOUD_PHYSICAL][i]);
        if (!isfinite(sp) || sp > 1e4) sp = 0;
        ylo = fmin(ylo, creal(r->nominal[i]) - sp);
        yhi = fmax(yhi, creal(r->nominal[i]) + sp);
        fhi = fmax(fhi, cimag(r->nominal[i]) / FIV_TWO_PI);
    }
    double pad = 0.08 * (yhi - ylo) + 1;
    fprintf(g, "set xrange [0:%.6g]\nset yrange [%.6g:%.6g]\n", fhi * 1.05 + 1, ylo - pad, yhi + pad);
    const char *terms[2][2] = {{"pngcairo size 1100,700", "png"}, {"svg size 1100,700", "svg"}};
    for (int tt = 0; tt < 2; tt++) {
        fprintf(g, "set terminal %s\nset output '%s/clouds.%s'\n", terms[tt][0], dir, terms[tt][1]);
        fprintf(g, "set title 'Root clouds: coefficient noise (red) against parameter variation (blue)'\n"
                   "plot '%s/clouds.csv' using (strcol(1) eq 'physical' ? $4 : 1/0):5 with points pt 7 ps 0.4 lc rgb '#3060c0' title 'physical', \\\n"
                   "     '%s/clouds.csv' using (strcol(1) eq 'numerical' ? $4 : 1/0):5 with points pt 7 ps 0.4 lc rgb '#d02020' title 'numerical (coefficient noise)', \\\n"
                   "     '%s/roots.csv' using 1:2 with points pt 6 ps 1.2 lc rgb 'black' title 'nominal (certified)'\n",
                dir, dir, dir);
    }
    int zooms = 0;
    for (long i = 0; i < r->n && zooms < 8; i++) {
        double num = r->spread[FIV_CLOUD_NUMERICAL][i], phys = r->spread[FIV_CLOUD_PHYSICAL][i];
        if (cimag(r->nominal[i]) <= 0 || fiv_perturb_verdict(r, i) == FIV_VERDICT_RESOLVED || !(num > 0)) continue;
        double w = fmax(num, phys) * 1.3, fx = cimag(r->nominal[i]) / FIV_TWO_PI, gy = creal(r->nominal[i]);
        fprintf(g, "set terminal pngcairo size 800,600\nset output '%s/zoom_%ld.png'\n", dir, i);
        fprintf(g, "set title 'Root %ld near %.1f Hz: numerical spread %.2e, physical %.2e (1/s)'\n", i, fx, num, phys);
        fprintf(g, "set xrange [%.10g:%.10g]\nset yrange [%.10g:%.10g]\n", fx - w / FIV_TWO_PI, fx + w / FIV_TWO_PI, gy - w, gy + w);
        fprintf(g, "replot\nunset xrange\nunset yrange\nset xrange [*:*]\nset yrange [*:*]\n");
        zooms++;
    }
}

typedef struct {
    const fiv_perturb_t *r;
    int positive;
} table_ctx_t;

static int w_table(FILE *f, const void *p)
{
    const table_ctx_t *x = p;
    return write_table(f, x->r, x->positive);
}
static int w_clouds(FILE *f, const void *p) { return write_clouds(f, ((const table_ctx_t *)p)->r), 0; }
static int w_script(FILE *f, const void *p) { return write_plot_script(f, ((const table_ctx_t *)p)->r, "."), 0; }

/* roots.csv, clouds.csv and clouds.gp (its paths relative to the folder), and the charts. */
static void write_out_dir(cli_outdir_t *d, const fiv_perturb_t *r, int positive)
{
    table_ctx_t x = {r, positive};
    cli_outdir_write(d, "roots.csv", w_table, &x);
    cli_outdir_write(d, "clouds.csv", w_clouds, &x);
    cli_outdir_write(d, "clouds.gp", w_script, &x);
    cli_gnuplot(d, "clouds.gp", "fiv perturb");
}

typedef struct {
    cli_model_opts_t mo;
    fiv_perturb_opts_t po;
    const char *out_dir;
    int no_physical, positive;
    long trials, samples, seed, threads, digits;
} perturb_args_t;

static void defaults(void *p)
{
    perturb_args_t *a = p;
    fiv_perturb_opts_default(&a->po);
    a->trials = a->po.trials, a->samples = a->po.samples, a->seed = (long)a->po.seed, a->digits = a->po.digits;
}

static int parse_vary(void *field, const char *v, fiv_err_t *err)
{
    fiv_perturb_opts_t *po = field;
    return cli_add_vary(po->vary, &po->nvary, (long)(sizeof po->vary / sizeof *po->vary), v, err);
}

#define A(field) offsetof(perturb_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "noise", .metavar = "REL", .kind = CLI_CUSTOM, .offset = A(po.noise), .parse = cli_parse_noise,
     .def = "2^-53", .domain = "in [0, 1)",
     .help = "each coefficient of the exact p multiplied by (1 + delta), |delta| <= REL, in the noise trials"},
    {.name = "trials", .metavar = "N", .kind = CLI_INT, .offset = A(trials), .lo = 0, .hi = 1000000, .def = "100",
     .help = "noise trials"},
    {.name = "gaussian", .kind = CLI_FLAG, .offset = A(po.gaussian), .help = "delta ~ N(0, REL) instead of uniform"},
    {.name = "seed", .metavar = "S", .kind = CLI_INT, .offset = A(seed), .lo = 0, .hi = 2147483647L, .def = "1",
     .help = "the random generator's seed (the clouds do not depend on the threads)"},
    {.name = "vary", .metavar = "NAME=LO:HI", .kind = CLI_CUSTOM, .offset = A(po), .parse = parse_vary, .repeat = 1,
     .def = "mu over +-20 %", .domain = "NAME mu, kn, kt, epsN0, zeta or f.MODE (a factor on that mode's frequency)",
     .help = "a parameter varied over LO..HI, the physical cloud"},
    {.name = "samples", .metavar = "N", .kind = CLI_INT, .offset = A(samples), .lo = 1, .hi = 100000, .def = "21",
     .help = "values of each varied parameter"},
    {.name = "random", .kind = CLI_FLAG, .offset = A(po.random_samples),
     .help = "the values drawn at random in the range instead of a grid"},
    {.name = "table-rounding", .kind = CLI_FLAG, .offset = A(po.table_rounding),
     .help = "a third cloud: a11, a12, a22 and f of every mode moved within half a unit of its last printed digit"},
    {.name = "no-physical", .kind = CLI_FLAG, .offset = A(no_physical), .help = "no physical cloud (no --vary default)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 1000, .def = "20",
     .help = "digits each perturbed solve is certified to"},
    {.name = "threads", .metavar = "T", .kind = CLI_INT, .offset = A(threads), .lo = 1, .hi = 256,
     .def = "OpenMP's default", .help = "threads for the perturbed solves"},
    {.name = "positive", .kind = CLI_FLAG, .offset = A(positive),
     .help = "one root of each conjugate pair: the rows of the lower half-plane roots whose conjugate is proven a root "
             "of its own are left out"},
    {.name = "out", .metavar = "DIR", .kind = CLI_TEXT, .offset = A(out_dir), .domain = "a folder fiv may write",
     .help = "also write roots.csv, the raw clouds clouds.csv and their chart clouds.png, .svg (gnuplot)"},
    {0}};

static int run(void *p)
{
    perturb_args_t *a = p;
    fiv_perturb_opts_t po = a->po;
    po.trials = a->trials, po.samples = a->samples, po.seed = (unsigned long)a->seed, po.digits = a->digits;
    po.threads = (int)a->threads;
    fiv_err_t err;
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (a->out_dir && cli_outdir_begin(&od, a->out_dir, &err)) goto bad;
    fiv_model_t m;
    if (cli_model_build(&m, &a->mo, &err)) goto bad;
    if (po.nvary == 0 && !a->no_physical) fiv_perturb_vary_default(&po, &m);
    clock_t t0 = clock();
    struct timespec w0, w1;
    clock_gettime(CLOCK_MONOTONIC, &w0);
    cli_progress_t pg;
    cli_progress_counted(&pg, "fiv perturb", "solves", 0);
    po.progress = cli_progress_callback;
    po.progress_ctx = &pg;
    fiv_perturb_t r;
    int rc = fiv_perturb_run(&r, &m, a->mo.f, &po, &err);
    cli_progress_stop(&pg);
    clock_gettime(CLOCK_MONOTONIC, &w1);
    if (rc) {
        fiv_model_clear(&m);
        goto bad;
    }
    if (a->out_dir) write_out_dir(&od, &r, a->positive);
    cli_out_t out;
    cli_out_open(&out);
    if (write_table(out.f, &r, a->positive)) {
        cli_out_discard(&out);
        fiv_err_set(&err, FIV_ENOMEM, "out of memory writing %ld roots", r.n);
        fiv_perturb_clear(&r);
        fiv_model_clear(&m);
        goto bad;
    }
    if (cli_finish(&out, a->out_dir ? &od : NULL, &err)) {
        fiv_perturb_clear(&r);
        fiv_model_clear(&m);
        goto bad;
    }
    long limited = 0, cls[3] = {0, 0, 0};
    for (long i = 0; i < r.n; i++) {
        limited += fiv_perturb_verdict(&r, i) == FIV_VERDICT_LIMITED;
        cls[fiv_stability_d(creal(r.nominal[i]), r.nominal_radius[i])]++;
    }
    fprintf(stderr, "fiv perturb: %ld %s of p_%s; %ld noise %s (rel %.3g%s), %ld physical %s", r.n,
            cli_plural(r.n, "root", "roots"), fiv_func_name(a->mo.f), r.members[0], cli_plural(r.members[0], "trial", "trials"),
            po.noise, po.gaussian ? ", gaussian" : "", r.members[1], cli_plural(r.members[1], "sample", "samples"));
    for (long k = 0; k < po.nvary; k++) fprintf(stderr, " %s=%g:%g", po.vary[k].name, po.vary[k].lo, po.vary[k].hi);
    fprintf(stderr, ", %ld table-rounding %s; nominal roots %ld unstable, %ld marginal, %ld stable (from their "
                    "discs); %ld %s numerically limited in double; %.2f s wall, %.2f s cpu\n",
            r.members[2], cli_plural(r.members[2], "sample", "samples"), cls[FIV_UNSTABLE], cls[FIV_MARGINAL],
            cls[FIV_STABLE], limited, cli_plural(limited, "root", "roots"),
            (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec),
            (double)(clock() - t0) / CLOCKS_PER_SEC);
    fiv_perturb_clear(&r);
    fiv_model_clear(&m);
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv perturb: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_perturb = {
    .name = "perturb",
    .summary = "clouds of every root under coefficient noise, parameter variation and table rounding: numerics or "
               "physics?",
    .usage = "[model options] [options]",
    .about = "Clouds of every root under coefficient noise (default 2^-53, 100 trials), parameter variation (default "
             "abs(mu) over +-20 %) and table rounding, every perturbed polynomial solved to certified accuracy: the paper's "
             "Fig. 17. CSV on standard output, one row per root by frequency then growth: freq_hz,growth,"
             "numerical_spread,physical_spread,table_spread,ratio,verdict,stable_certain,stable_numerical,"
             "stable_physical,stable_table,kappa,pred_numerical,pred_physical,ambiguous,digits_modal_double,"
             "digits_monomial_double,kappa_modal,re,im,radius,stability,freq_radius. verdict: resolved (noise spread "
             "under a tenth of the physical), marginal (under it), numerically-limited (at least it).",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(perturb_args_t),
    .defaults = defaults,
    .run = run,
};
