/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv reduce: automatic mode selection at a frequency of interest (the paper's section 7), the local
 * model it gives against the global one, and the selection scanned over frequency (Fig. 20). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "cli_files.h"
#include "fiv/reduce.h"

typedef struct {
    cli_model_opts_t mo;
    fiv_reduce_opts_t ro;
    double freq, step;
    const char *scan;
    int have_freq, no_roots, validity_band;
    long digits;
    const char *out_dir;
} reduce_args_t;

static void defaults(void *p)
{
    reduce_args_t *a = p;
    fiv_reduce_opts_default(&a->ro);
    a->freq = NAN;
    a->step = NAN;
    a->digits = 16;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* "LO:HI" in Hz, 0 <= LO < HI. */
static int parse_range(double *lo, double *hi, const char *text, fiv_err_t *err)
{
    const char *colon = strchr(text, ':');
    char a[96], b[96];
    if (!colon || strchr(colon + 1, ':') || (size_t)(colon - text) >= sizeof a || strlen(colon + 1) >= sizeof b)
        return fiv_err_set(err, FIV_EINPUT, "--scan: '%s' is not LO:HI (Hz)", text);
    memcpy(a, text, (size_t)(colon - text));
    a[colon - text] = 0;
    strcpy(b, colon + 1);
    fiv_num_t x, y;
    fiv_err_t e;
    if (fiv_num_parse(&x, a, &e) || fiv_num_parse(&y, b, &e))
        return fiv_err_set(err, FIV_EINPUT, "--scan: '%s' is not LO:HI (Hz): %s", text, e.msg);
    if (!(x.d >= 0) || !(y.d > x.d))
        return fiv_err_set(err, FIV_EINPUT, "--scan: '%s': expected 0 <= LO < HI (Hz)", text);
    *lo = x.d, *hi = y.d;
    return FIV_OK;
}

static int parse_measure(void *field, const char *v, fiv_err_t *err) { return fiv_measure_parse(field, v, err); }
static const char *const validities[] = {"modes", "band", NULL};

#define A(field) offsetof(reduce_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "freq", .metavar = "HZ", .kind = CLI_REAL, .offset = A(freq), .range = CLI_NONNEG,
     .domain = ">= 0; this or --scan", .help = "the frequency of interest: the modes selected there, and the local model "
                                               "they make against the global one"},
    {.name = "scan", .metavar = "LO:HI", .kind = CLI_TEXT, .offset = A(scan), .domain = "0 <= LO < HI, Hz; this or --freq",
     .help = "the selection against the frequency of interest over LO..HI (the paper's Fig. 20)"},
    {.name = "step", .metavar = "HZ", .kind = CLI_REAL, .offset = A(step), .range = CLI_POSITIVE, .def = "25",
     .help = "with --scan: the frequencies' spacing"},
    {.name = "band", .metavar = "REL", .kind = CLI_REAL, .offset = A(ro.band), .range = CLI_FRACTION, .def = "0.1",
     .help = "the samples spread over f (1 +- REL)"},
    {.name = "top", .metavar = "K", .kind = CLI_INT, .offset = A(ro.top), .lo = 1, .hi = 1000, .def = "3",
     .help = "the most significant modes kept at each sample; the selection is their union"},
    {.name = "samples", .metavar = "N", .kind = CLI_INT, .offset = A(ro.samples), .lo = 1, .hi = 100000, .def = "21",
     .help = "sample frequencies over the band"},
    {.name = "measure", .metavar = "S", .kind = CLI_CUSTOM, .offset = A(ro.measure), .parse = parse_measure, .def = "D",
     .domain = "D, damped or E2",
     .help = "the significance: D |(a11 + mu a12) / (w_n^2 - w^2)| (eq. 15), damped with 2 i zeta w_n w (eq. 16), E2 "
             "|a22 / (w_n^2 - w^2)| (eq. 18)"},
    {.name = "no-roots", .kind = CLI_FLAG, .offset = A(no_roots),
     .help = "with --freq: the selection only, without the local model's roots against the global model's"},
    {.name = "validity", .metavar = "V", .kind = CLI_CHOICE, .offset = A(validity_band), .choices = validities,
     .def = "modes",
     .help = "the band of validity the roots are compared in: modes, the local model's lowest to highest mode "
             "frequency (the paper's); band, f (1 +- REL)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 1000, .def = "16",
     .help = "digits each root of the comparison is certified to"},
    {.name = "out", .metavar = "DIR", .kind = CLI_TEXT, .offset = A(out_dir), .domain = "a folder fiv may write",
     .help = "--freq: also ranking.csv, modes.csv and compare.csv; --scan: scan.csv, scan_marks.csv and the chart "
             "scan.png, .svg (gnuplot)"},
    {0}};

/* The options that depend on each other. */
static int check_args(reduce_args_t *a, double *lo, double *hi, fiv_err_t *err)
{
    a->have_freq = !isnan(a->freq);
    if (a->have_freq == !!a->scan) return fiv_err_set(err, FIV_EINPUT, "give exactly one of --freq HZ and --scan LO:HI");
    if (!isnan(a->step) && !a->scan) return fiv_err_set(err, FIV_EINPUT, "--step: only with --scan");
    if (isnan(a->step)) a->step = 25;
    if (a->scan && parse_range(lo, hi, a->scan, err)) return FIV_EINPUT;
    if (a->scan && floor((*hi - *lo) / a->step + 1e-9) + 1 > 1e6)
        return fiv_err_set(err, FIV_EINPUT, "--scan: more than 1000000 frequencies at --step %g", a->step);
    return FIV_OK;
}

static const char *direction(const fiv_model_t *m) { return m->c.mu.d >= 0 ? "clockwise" : "anticlockwise"; }

/* ---- --freq ---- */

typedef struct {
    const fiv_selection_t *s;
    const fiv_model_t *m;
    const fiv_compare_t *c;
} freq_ctx_t;

static int w_ranking(FILE *f, const void *p)
{
    const freq_ctx_t *x = p;
    fiv_selection_write_ranking(f, x->s, x->m);
    return 0;
}
static int w_modes(FILE *f, const void *p)
{
    const freq_ctx_t *x = p;
    fiv_selection_write_modes(f, x->s, x->m);
    return 0;
}
static int w_compare(FILE *f, const void *p) { return fiv_compare_write(f, ((const freq_ctx_t *)p)->c); }

/* Largest distance from a root in the band to the nearest root of the other model. */
static double worst_distance(const fiv_compare_t *c, long *in_local, long *in_global)
{
    double worst = 0;
    *in_local = *in_global = 0;
    for (long i = 0; i < c->local.n; i++)
        if (fiv_compare_in_band(c, c->local.z[i])) {
            (*in_local)++;
            if (c->local_nearest[i] >= 0) worst = fmax(worst, cabs(c->local.z[i] - c->global.z[c->local_nearest[i]]));
        }
    for (long i = 0; i < c->global.n; i++)
        if (fiv_compare_in_band(c, c->global.z[i])) {
            (*in_global)++;
            if (c->global_nearest[i] >= 0) worst = fmax(worst, cabs(c->global.z[i] - c->local.z[c->global_nearest[i]]));
        }
    return worst;
}

static int run_freq(const reduce_args_t *a, const fiv_model_t *m, cli_outdir_t *od, fiv_err_t *err)
{
    double t0 = now();
    fiv_selection_t s;
    int rc = fiv_reduce_select(&s, m, a->freq, &a->ro, err);
    if (rc) return rc;
    char names[4096], by_freq[4096];
    fiv_selection_names(names, sizeof names, &s, m, FIV_ORDER_PAPER);
    fiv_selection_names(by_freq, sizeof by_freq, &s, m, FIV_ORDER_FREQ);
    fiv_compare_t c;
    memset(&c, 0, sizeof c);
    fiv_model_t local;
    double lo = 0, hi = 0;
    if (!a->no_roots) {
        if ((rc = fiv_selection_model(&local, m, &s, err))) goto done_sel;
        if (a->validity_band) lo = a->freq * (1 - a->ro.band), hi = a->freq * (1 + a->ro.band);
        else fiv_selection_span(&lo, &hi, &s, m);
        cli_progress_t pg;
        cli_progress_start(&pg, "fiv reduce", "solving the local and the global model");
        rc = fiv_reduce_compare(&c, m, &local, a->mo.f, lo, hi, a->digits, err);
        cli_progress_stop(&pg);
        fiv_model_clear(&local);
        if (rc) goto done_sel;
    }
    freq_ctx_t ctx = {&s, m, &c};
    if (od) {
        cli_outdir_write(od, "ranking.csv", w_ranking, &ctx);
        cli_outdir_write(od, "modes.csv", w_modes, &ctx);
        if (!a->no_roots) cli_outdir_write(od, "compare.csv", w_compare, &ctx);
    }
    cli_out_t out; /* one table on standard output: the modes and whether each was selected */
    cli_out_open(&out);
    fiv_selection_write_modes(out.f, &s, m);
    long unc = 0, in_l = 0, in_g = 0;
    double worst = 0;
    if (!a->no_roots) {
        unc = fiv_rootset_uncertified(&c.local) + fiv_rootset_uncertified(&c.global);
        worst = worst_distance(&c, &in_l, &in_g);
    }
    if ((rc = cli_finish(&out, od, err))) goto done;
    fprintf(stderr, "fiv reduce: frequency of interest %.10g Hz, %s (mu = %s)\n", a->freq, direction(m), m->c.mu.text);
    cli_model_describe(stderr, "fiv reduce: ", m, &a->mo);
    fprintf(stderr, "fiv reduce: significance %s S = %s, w = 2 pi f in rad/s; %ld %s evenly over %.10g..%.10g Hz "
                    "(%.10g Hz (1 +- %g)); top %ld at each sample; selected = their union\n",
            fiv_measure_name(a->ro.measure), fiv_measure_formula(a->ro.measure), s.samples,
            cli_plural(s.samples, "sample", "samples"), s.sample_hz[0], s.sample_hz[s.samples - 1], a->freq, a->ro.band,
            s.top);
    fprintf(stderr, "fiv reduce: selected: %s (%ld of %zu %s; in frequency order %s)", names, s.n_selected, m->table.n,
            cli_plural((long)m->table.n, "mode", "modes"), by_freq);
    if (!a->no_roots)
        fprintf(stderr, "; local against global model (%s, certified to %ld digits) in the band of validity %.6g..%.6g "
                        "Hz (%s): %ld local, %ld global %s, largest distance to the other model's nearest root %.4g "
                        "1/s; %ld uncertified",
                fiv_func_name(a->mo.f), a->digits, lo, hi,
                a->validity_band ? "--validity band" : "the local model's lowest to highest mode frequency", in_l, in_g,
                cli_plural(in_g, "root", "roots"), worst, unc);
    fprintf(stderr, "; %.3f s\n", now() - t0);
    rc = unc ? -1 : FIV_OK; /* computed, some roots not certified: exit 1 */
done:
    if (!a->no_roots) fiv_compare_clear(&c);
done_sel:
    fiv_selection_clear(&s);
    return rc;
}

/* ---- --scan ---- */

typedef struct {
    const fiv_scan_t *sc;
    const fiv_model_t *m;
    char title[512];
} scan_ctx_t;

static int w_scan(FILE *f, const void *p)
{
    const scan_ctx_t *x = p;
    fiv_scan_write_csv(f, x->sc, x->m);
    return 0;
}
static int w_marks(FILE *f, const void *p)
{
    const scan_ctx_t *x = p;
    fiv_scan_write_marks(f, x->sc, x->m);
    return 0;
}
static int w_gp(FILE *f, const void *p)
{
    const scan_ctx_t *x = p;
    fiv_scan_write_gnuplot(f, x->sc, x->m, ".", "scan", x->title); /* paths relative to the folder */
    return 0;
}

static int run_scan(const reduce_args_t *a, double lo, double hi, const fiv_model_t *m, cli_outdir_t *od,
                    fiv_err_t *err)
{
    double t0 = now();
    fiv_scan_t sc;
    int rc = fiv_reduce_scan(&sc, m, lo, hi, a->step, &a->ro, err);
    if (rc) return rc;
    scan_ctx_t ctx = {&sc, m, ""};
    snprintf(ctx.title, sizeof ctx.title,
             "Selected modes against frequency of interest, %s (mu = %s): top %ld of S_%s at %ld samples over +-%g%%",
             direction(m), m->c.mu.text, a->ro.top, fiv_measure_name(a->ro.measure), a->ro.samples, 100 * a->ro.band);
    int charts = 0;
    if (od) {
        cli_outdir_write(od, "scan.csv", w_scan, &ctx);
        cli_outdir_write(od, "scan_marks.csv", w_marks, &ctx);
        cli_outdir_write(od, "scan.gp", w_gp, &ctx);
        charts = cli_gnuplot(od, "scan.gp", "fiv reduce");
    }
    cli_out_t out;
    cli_out_open(&out);
    fiv_scan_write_csv(out.f, &sc, m);
    if ((rc = cli_finish(&out, od, err))) {
        fiv_scan_clear(&sc);
        return rc;
    }
    cli_model_describe(stderr, "fiv reduce: ", m, &a->mo);
    fprintf(stderr, "fiv reduce: scan of %ld %s %.10g..%.10g Hz, step %.10g Hz, %s; significance %s S = %s, %ld %s over "
                    "f (1 +- %g), top %ld at each, selected = their union%s%s; %.3f s\n",
            sc.n_freq, cli_plural(sc.n_freq, "frequency", "frequencies"), lo, hi, a->step, direction(m),
            fiv_measure_name(a->ro.measure), fiv_measure_formula(a->ro.measure), a->ro.samples,
            cli_plural(a->ro.samples, "sample", "samples"), a->ro.band, a->ro.top,
            a->out_dir ? (charts ? "; chart " : "; data in ") : "", a->out_dir ? a->out_dir : "", now() - t0);
    if (a->out_dir && charts) fprintf(stderr, "fiv reduce: wrote %s/scan.png and %s/scan.svg\n", a->out_dir, a->out_dir);
    fiv_scan_clear(&sc);
    return FIV_OK;
}

static int run(void *p)
{
    reduce_args_t *a = p;
    fiv_err_t err;
    fiv_model_t m;
    double lo = 0, hi = 0;
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (check_args(a, &lo, &hi, &err) || (a->out_dir && cli_outdir_begin(&od, a->out_dir, &err)) ||
        cli_model_build(&m, &a->mo, &err))
        goto bad;
    cli_outdir_t *d = a->out_dir ? &od : NULL;
    int rc = a->scan ? run_scan(a, lo, hi, &m, d, &err) : run_freq(a, &m, d, &err);
    fiv_model_clear(&m);
    if (rc == -1) return EXIT_UNCERTIFIED;
    if (rc) goto bad;
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv reduce: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_reduce = {
    .name = "reduce",
    .summary = "automatic mode selection at --freq HZ (the local model against the global one), or over --scan LO:HI",
    .usage = "[model options] (--freq HZ | --scan LO:HI) [options]",
    .about = "The significance of every mode over the band around a frequency of interest (the paper's eqs. 15, 16, "
             "18), the union of the top modes at each sample selected, and the local model they make compared with "
             "the global one by their certified roots in the band of validity. --freq: CSV on standard output, one "
             "row per mode: mode,mode_freq_hz,selected,times_in_top,max_significance,significance_at_freq; the "
             "selection (as --modes spells it) and the comparison on standard error; --out DIR adds ranking.csv "
             "(sample,sample_hz,rank,mode,mode_freq_hz,significance) and compare.csv (the roots of both models in the "
             "band, each with its nearest in the other). --scan: CSV freq_hz,n_selected,selected (Fig. 20).",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(reduce_args_t),
    .defaults = defaults,
    .run = run,
};
