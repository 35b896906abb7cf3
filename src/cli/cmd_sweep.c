/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv sweep: a design study over uncertain parameters, every sample's roots certified (fiv/sweep.h),
 * on one process with OpenMP threads, or on MPI ranks (sweep_ranks.h) with the same bytes out. */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_files.h"
#include "cli_outdir.h"
#include "fiv/constants.h"
#include "fiv/sweep.h"
#include "interrupt.h"
#include "plot.h"
#include "sweep_ranks.h"
#include "sweep_timing.h"

typedef struct {
    cli_model_opts_t mo;
    fiv_sweep_opts_t so;
    const char *out_dir;
    int resume;
    long samples, seed, threads;
} sweep_args_t;

static void defaults(void *p)
{
    sweep_args_t *a = p;
    fiv_sweep_opts_default(&a->so);
    a->samples = a->so.samples, a->seed = (long)a->so.seed;
}

static int parse_vary(void *field, const char *v, fiv_err_t *err)
{
    fiv_sweep_opts_t *so = field;
    return cli_add_vary(so->vary, &so->nvary, FIV_SWEEP_VARY_MAX, v, err);
}

static int parse_design(void *field, const char *v, fiv_err_t *err) { return fiv_design_parse(field, v, err); }

#define A(field) offsetof(sweep_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "vary", .metavar = "NAME=LO:HI", .kind = CLI_CUSTOM, .offset = A(so), .parse = parse_vary, .repeat = 1,
     .domain = "required; NAME mu, kn, kt, epsN0, zeta or f.MODE (a factor on that mode's frequency), 1 to 8, each once",
     .help = "a parameter to sweep"},
    {.name = "samples", .metavar = "N", .kind = CLI_INT, .offset = A(samples), .lo = 1, .hi = FIV_SWEEP_SAMPLES_MAX,
     .def = "64", .help = "number of samples (grid: n^d, n points per parameter)"},
    {.name = "design", .metavar = "KIND", .kind = CLI_CUSTOM, .offset = A(so.design), .parse = parse_design,
     .def = "sobol", .domain = "grid, sobol, halton, niederreiter (GSL's quasi-random sequences) or random",
     .help = "how the samples cover the ranges"},
    {.name = "seed", .metavar = "S", .kind = CLI_INT, .offset = A(seed), .lo = 0, .hi = 2147483647L, .def = "1",
     .help = "seed of the random design and of each sample's noise trials (S + sample)"},
    {.name = "trials", .metavar = "T", .kind = CLI_INT, .offset = A(so.trials), .lo = 0, .hi = 100000, .def = "0",
     .help = "noise trials per sample (numerical against physical verdicts); 0: none"},
    {.name = "noise", .metavar = "REL", .kind = CLI_CUSTOM, .offset = A(so.noise), .parse = cli_parse_noise,
     .def = "2^-53", .domain = "in [0, 1)", .help = "relative size of the coefficient noise (2^-53: rounding to double)"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(so.digits), .lo = 1, .hi = 1000, .def = "16",
     .help = "significant digits each root is certified to"},
    {.name = "threads", .metavar = "T", .kind = CLI_INT, .offset = A(threads), .lo = 1, .hi = 256,
     .def = "OMP_NUM_THREADS if set, else every core for one process, each rank's share of the cores under mpirun",
     .help = "OpenMP threads per process"},
    {.name = "out", .metavar = "DIR", .kind = CLI_TEXT, .offset = A(out_dir), .domain = "a folder fiv may write",
     .help = "sweep.csv, families.csv, samples.csv, charts and checkpoints in DIR; without it the rows go to stdout"},
    {.name = "resume", .kind = CLI_FLAG, .offset = A(resume),
     .help = "continue the sweep in --out DIR from its checkpoints (same options)"},
    {0}};

const cli_command_t cli_cmd_sweep = {
    .name = "sweep",
    .summary = "a design study: --vary NAME=LO:HI... over --samples N, every sample certified (MPI-ready)",
    .usage = "[model options] --vary NAME=LO:HI... [options]",
    .about = "Every sample's roots certified; one CSV row per (sample, root) with the sample's parameters and the root's "
             "family (the centre model's root it continues); under --out also the summary per family. Under mpirun (a "
             "build with -DFIV_MPI=ON) the samples are dealt to the ranks in blocks; the output is the same bytes for "
             "any number of processes and threads.",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(sweep_args_t),
    .defaults = defaults,
    .run_argv = cmd_sweep,
};

/* The options (the table above, as every subcommand reads them), then what depends on several. */
static int parse_args(sweep_args_t *a, int argc, char **argv, fiv_err_t *err)
{
    memset(a, 0, sizeof *a);
    cli_model_opts_default(&a->mo);
    defaults(a);
    int rc = cli_parse(&cli_cmd_sweep, argc, argv, a, err);
    if (rc) return rc;
    a->so.samples = a->samples, a->so.seed = (unsigned long)a->seed;
    if (a->so.nvary == 0) return fiv_err_set(err, FIV_EINPUT, "--vary: give at least one --vary NAME=LO:HI");
    if (a->out_dir && !*a->out_dir) return fiv_err_set(err, FIV_EINPUT, "--out: empty folder name");
    if (a->resume && !a->out_dir) return fiv_err_set(err, FIV_EINPUT, "--resume: needs --out DIR (the checkpoints)");
    return FIV_OK;
}

/* Progress of rank 0's block, on a terminal only. */
typedef struct {
    const sweep_ranks_t *rk;
    long total;
    struct timespec t0;
    double last;
} progress_t;

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static void show_progress(void *ctx, long done, long todo)
{
    progress_t *p = ctx;
    double t = seconds_since(&p->t0);
    if (done < todo && t - p->last < 0.25) return;
    p->last = t;
    double rate = t > 0 ? (double)done / t : 0;
    fprintf(stderr, "\rfiv sweep: %ld of %ld samples (rank 0 of %d, %ld in all), %.3g samples/s, ETA %.0f s   ", done,
            todo, p->rk->size, p->total, rate * p->rk->size, rate > 0 ? (double)(todo - done) / rate : 0.0);
    if (done == todo) fputc('\n', stderr);
}

/* What rank 0 learns while it assembles the output. */
typedef struct {
    long samples_unstable, samples_marginal, samples_stable, roots, uncertified, failed;
} tally_t;

/* One sample's rows, its samples.csv line and its part of the summary. */
static void emit_sample(FILE *rows, FILE *samples, fiv_sweep_summary_t *sum, tally_t *t, const fiv_sweep_plan_t *p,
                        const fiv_sweep_sample_t *s)
{
    long cls[3] = {0, 0, 0}, unc = 0;
    char params[FIV_SWEEP_PARAMS_MAX]; /* once per sample: the same in each of its rows */
    fiv_sweep_params_text(params, p, s->sample);
    for (long i = 0; i < s->n; i++) {
        fprintf(rows, "%ld%s,%s\n", s->sample, params, s->roots[i].row);
        cls[s->roots[i].stability]++;
        unc += s->roots[i].uncertified;
    }
    fiv_stability_t st = cls[FIV_UNSTABLE] ? FIV_UNSTABLE : cls[FIV_MARGINAL] || s->failed ? FIV_MARGINAL : FIV_STABLE;
    fprintf(samples, "%ld%s", s->sample, params);
    fprintf(samples, ",%ld,%ld,%ld,%ld,%ld,%s,%s\n", s->n, cls[FIV_UNSTABLE], cls[FIV_MARGINAL], cls[FIV_STABLE], unc,
            s->failed ? "failed" : fiv_stability_name(st), s->failed ? "yes" : "no");
    t->samples_unstable += !s->failed && st == FIV_UNSTABLE;
    t->samples_marginal += !s->failed && st == FIV_MARGINAL;
    t->samples_stable += !s->failed && st == FIV_STABLE;
    t->roots += s->n;
    t->uncertified += unc;
    t->failed += s->failed;
    fiv_sweep_summary_add(sum, s);
}

static void params_header(FILE *f, const fiv_sweep_plan_t *p)
{
    fputs("sample", f);
    for (long q = 0; q < p->o.nvary; q++) fprintf(f, ",%s", p->o.vary[q].name);
}

typedef struct {
    const fiv_sweep_summary_t *sum;
    const fiv_sweep_plan_t *plan;
} families_ctx_t;

static int write_families(FILE *f, const void *ctx)
{
    const families_ctx_t *c = ctx;
    return fiv_sweep_summary_write(f, c->sum, c->plan);
}

typedef struct {
    const char *buf;
    size_t len;
} bytes_t;

static int write_bytes(FILE *f, const void *ctx)
{
    const bytes_t *b = ctx;
    fwrite(b->buf, 1, b->len, f);
    return 0; /* a failed write is the folder's to record */
}

typedef struct {
    long unstable, i;
    double growth_hi;
} rank_t;

static int cmp_rank(const void *a, const void *b)
{
    const rank_t *x = a, *y = b;
    if (x->unstable != y->unstable) return x->unstable > y->unstable ? -1 : 1;
    if (x->growth_hi != y->growth_hi) return x->growth_hi > y->growth_hi ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

/* The (at most max) families of positive frequency most often unstable, then with the largest growth. */
static long pick_families(long *pick, long max, const fiv_sweep_plan_t *p, const fiv_sweep_summary_t *sum)
{
    rank_t *r = malloc(sizeof(rank_t) * (size_t)(sum->nfam + 1));
    if (!r) return 0;
    long n = 0;
    for (long i = 0; i < sum->nfam; i++)
        if (cimag(p->fam_z[i]) > 0 && sum->fam[i].matched)
            r[n++] = (rank_t){sum->fam[i].unstable, i, sum->fam[i].growth_hi};
    qsort(r, (size_t)n, sizeof *r, cmp_rank);
    long k;
    for (k = 0; k < n && k < max; k++) pick[k] = r[k].i;
    free(r);
    return k;
}

/* The charts: the stability map over the first two parameters, growth against each parameter for the
 * families most often unstable (at most 6). */
static void draw_charts(cli_outdir_t *dir, const fiv_sweep_plan_t *p, const fiv_sweep_summary_t *sum)
{
    if (!plot_available()) {
        fprintf(stderr, "fiv sweep: gnuplot not available: charts skipped (the CSV files are there)\n");
        return;
    }
    const char *samples = "samples.csv", *rows = "sweep.csv";
    char using[3][64];
    long d = p->o.nvary, col_stab = d + 7, col_fam = d + 2, col_growth = d + 8;
    if (d >= 2) {
        static const char *const cls[3] = {"stable", "marginal", "unstable"};
        static const char *const colour[3] = {"#3060c0", "#e0a000", "#d02020"};
        plot_series_t ser[3];
        for (int c = 0; c < 3; c++) {
            snprintf(using[c], sizeof using[c], "(strcol(%ld) eq '%s' ? $2 : 1/0):3", col_stab, cls[c]);
            ser[c] = (plot_series_t){samples, using[c], NULL, cls[c]};
        }
        char style[3][64];
        for (int c = 0; c < 3; c++) {
            snprintf(style[c], sizeof style[c], "points pt 7 ps 0.8 lc rgb '%s'", colour[c]);
            ser[c].style = style[c];
        }
        plot_t pl = {dir, "stability_map", "Stability of each sample (from the certified discs)", p->o.vary[0].name,
                     p->o.vary[1].name, NULL, NULL, {0}, 0, NULL};
        plot_chart(&pl, ser, 3);
    }
    long pick[6], npick = pick_families(pick, 6, p, sum);
    for (long q = 0; q < d; q++) {
        plot_series_t ser[6];
        char us[6][96], title[6][64], name[64], xl[64];
        for (long j = 0; j < npick; j++) {
            snprintf(us[j], sizeof us[j], "($%ld == %ld ? $%ld : 1/0):%ld", col_fam, pick[j], q + 2, col_growth);
            snprintf(title[j], sizeof title[j], "family %ld (%.0f Hz)", pick[j], cimag(p->fam_z[pick[j]]) / FIV_TWO_PI);
            ser[j] = (plot_series_t){rows, us[j], "points pt 7 ps 0.6", title[j]};
        }
        snprintf(name, sizeof name, "growth_%s", p->o.vary[q].name);
        snprintf(xl, sizeof xl, "%s", p->o.vary[q].name);
        plot_t pl = {dir, name, "Growth rate of the families most often unstable", xl, "growth rate Re s (1/s)",
                     NULL, NULL, {0}, 0, NULL};
        if (npick) plot_chart(&pl, ser, (int)npick);
    }
}

/* DIR/checkpoints, kept in DIR itself (not in the private folder the outputs are built in, which a run
 * that dies loses): rank 0 makes it, holding DIR's lock, before the others look into it. */
static int make_ckpt_dir(const cli_outdir_t *od, char *ck, size_t n, fiv_err_t *err)
{
    if (cli_outdir_keep(od, err)) return FIV_EINPUT;
    if ((size_t)snprintf(ck, n, "%s/checkpoints", od->final) >= n)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: path too long", od->final);
    if (mkdir(ck, 0777) && errno != EEXIST) return fiv_err_set(err, FIV_EINPUT, "%s: cannot create: %s", ck, strerror(errno));
    return FIV_OK;
}

/* The checkpoints into the new folder too (hard links: if the commit fails, the originals are still in
 * DIR; if it succeeds, the new DIR holds them). */
static int link_checkpoints(cli_outdir_t *od, const char *ckdir, fiv_err_t *err)
{
    char to[PATH_MAX], from[PATH_MAX + 256], dest[PATH_MAX + 256];
    if (cli_outdir_path(to, sizeof to, od, "checkpoints") || mkdir(to, 0777))
        return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot create checkpoints/ in %s", od->final, od->tmp);
    DIR *d = opendir(ckdir);
    if (!d) return fiv_err_set(err, FIV_EINPUT, "%s: cannot read: %s", ckdir, strerror(errno));
    int rc = FIV_OK;
    for (struct dirent *e; !rc && (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        if ((size_t)snprintf(from, sizeof from, "%s/%s", ckdir, e->d_name) >= sizeof from ||
            (size_t)snprintf(dest, sizeof dest, "%s/%s", to, e->d_name) >= sizeof dest)
            rc = fiv_err_set(err, FIV_EINPUT, "%s: path too long", ckdir);
        else if (link(from, dest)) rc = fiv_err_set(err, FIV_EINPUT, "%s: cannot link into %s: %s", from, to, strerror(errno));
    }
    closedir(d);
    return rc;
}

/* Rank 0: every sample in order (its own block from slots, each other rank's block as the one buffer
 * of records it sends) into the rows, samples.csv and the summary. */
static int assemble(FILE *rows, FILE *samples, fiv_sweep_summary_t *sum, tally_t *t, const fiv_sweep_plan_t *p,
                    const sweep_ranks_t *rk, fiv_sweep_sample_t *slots, fiv_err_t *err)
{
    params_header(rows, p);
    fputc(',', rows);
    fiv_sweep_rows_header(rows, p);
    fputc('\n', rows);
    params_header(samples, p);
    fputs(",roots,unstable,marginal,stable,uncertified,stability,failed\n", samples);
    int rc = FIV_OK;
    for (int r = 0; r < rk->size; r++) {
        long lo, hi;
        sweep_ranks_block(p->o.samples, r, rk->size, &lo, &hi);
        if (r == 0) {
            for (long k = lo; k < hi; k++) emit_sample(rows, samples, sum, t, p, &slots[k]);
            continue;
        }
        char *buf;
        size_t len;
        if (sweep_ranks_recv(rk, r, &buf, &len)) { /* every rank's buffer is taken, so that each can finish */
            if (!rc) rc = fiv_err_set(err, FIV_ENOMEM, "sweep: the samples of rank %d not received", r);
            continue;
        }
        const char *line = buf, *end = buf + len;
        for (long k = lo; !rc && k < hi; k++) {
            const char *nl = line < end ? memchr(line, '\n', (size_t)(end - line)) : NULL;
            fiv_sweep_sample_t s;
            if (nl && fiv_sweep_record_parse(&s, line, (size_t)(nl + 1 - line), p->o.samples) == FIV_OK && s.sample == k) {
                emit_sample(rows, samples, sum, t, p, &s);
                fiv_sweep_sample_clear(&s);
                line = nl + 1;
            } else {
                rc = fiv_err_set(err, FIV_ENOMEM, "sweep: sample %ld from rank %d missing or unreadable", k, r);
            }
        }
        free(buf);
    }
    return rc;
}

/* Ranks other than 0: their block's records, in order, as one buffer (empty when it cannot be made:
 * rank 0 still receives one buffer from every rank). */
static int send_block(const sweep_ranks_t *rk, fiv_sweep_sample_t *slots, long lo, long hi, fiv_err_t *err)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    int rc = f ? FIV_OK : fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for the records of %ld samples", hi - lo);
    for (long k = lo; !rc && k < hi; k++) {
        char *line;
        size_t n;
        if (!(rc = fiv_sweep_record_format(&line, &n, &slots[k - lo], err))) {
            fwrite(line, 1, n, f);
            free(line);
        }
    }
    int bad = f && ferror(f);
    if (f && fclose(f)) bad = 1;
    if (bad && !rc)
        rc = fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for the records of %ld samples", hi - lo);
    if (rc) len = 0;
    if (sweep_ranks_send(rk, buf ? buf : "", len) && !rc)
        rc = fiv_err_set(err, FIV_ENOMEM, "sweep: cannot send the records of samples %ld to %ld", lo, hi - 1);
    free(buf);
    return rc;
}

/* --resume: how many samples every rank read back from the checkpoints (rank 0 says it); their sum, 0
 * when it could not be counted. */
static long report_reused(const sweep_ranks_t *rk, long reused, long samples, const char *ckdir)
{
    long *all = calloc((size_t)rk->size, sizeof *all);
    int ok = all != NULL;
    if (ok) all[rk->rank] = reused;
    if (sweep_ranks_max(rk, !ok) || sweep_ranks_allgather(rk, all, sizeof *all, rk->size)) ok = 0;
    long sum = 0;
    for (int r = 0; ok && r < rk->size; r++) sum += all[r];
    if (rk->rank == 0 && ok)
        fprintf(stderr, "fiv sweep: --resume: %ld of %ld samples read back from %s, %ld to compute\n", sum, samples, ckdir,
                samples - sum);
    free(all);
    return ok ? sum : 0;
}

/* reused: samples read back from the checkpoints (the rate counts those computed). */
static void summary_line(const fiv_sweep_plan_t *p, const sweep_args_t *a, const tally_t *t, const sweep_ranks_t *rk,
                         double wall, long reused)
{
    fprintf(stderr, "fiv sweep: %ld sample%s (%s", p->o.samples, p->o.samples == 1 ? "" : "s", fiv_design_name(p->o.design));
    for (long q = 0; q < p->o.nvary; q++) {
        char lo[32], hi[32];
        fiv_shortest_decimal(lo, p->o.vary[q].lo);
        fiv_shortest_decimal(hi, p->o.vary[q].hi);
        fprintf(stderr, " %s=%s:%s", p->o.vary[q].name, lo, hi);
    }
    fprintf(stderr, ") of p_%s, %ld root famil%s; samples with an unstable root %ld, marginal %ld, all stable %ld "
                    "(from the discs); %ld of %ld roots not certified; %ld failed sample%s",
            fiv_func_name(p->f), p->nfam, p->nfam == 1 ? "y" : "ies", t->samples_unstable, t->samples_marginal,
            t->samples_stable, t->uncertified, t->roots, t->failed, t->failed == 1 ? "" : "s");
    if (a->so.trials) fprintf(stderr, "; %ld noise trial%s per sample", a->so.trials, a->so.trials == 1 ? "" : "s");
    if (reused) fprintf(stderr, "; %ld read back from the checkpoints", reused);
    fprintf(stderr, "; %d process%s; %.2f s wall (files and charts included), %.3g samples/s%s\n", rk->size,
            rk->size == 1 ? "" : "es", wall, wall > 0 ? (double)(p->o.samples - reused) / wall : 0.0,
            reused ? " computed" : "");
}

/* Rank 0's files: the rows (stdout, or sweep.csv), samples.csv and families.csv in the --out folder. */
static int write_outputs(fiv_sweep_summary_t *sum, cli_outdir_t *od, const fiv_sweep_plan_t *p,
                         const sweep_ranks_t *rk, fiv_sweep_sample_t *slots, tally_t *t, sweep_timing_t *tm,
                         fiv_err_t *err)
{
    cli_out_t rows, samples;
    cli_out_open(&rows);
    cli_out_open(&samples);
    int rc = assemble(rows.f, samples.f, sum, t, p, rk, slots, err);
    if (!rc && (fflush(rows.f) || fflush(samples.f) || rows.error || samples.error))
        rc = fiv_err_set(err, FIV_ENOMEM, "sweep: out of memory for the output");
    sweep_timing_lap(tm, SWEEP_PHASE_GATHER);
    if (!rc && od) {
        bytes_t rb = {rows.buf, rows.len}, sb = {samples.buf, samples.len};
        families_ctx_t fc = {sum, p};
        cli_outdir_write(od, "sweep.csv", write_bytes, &rb);
        cli_outdir_write(od, "samples.csv", write_bytes, &sb);
        cli_outdir_write(od, "families.csv", write_families, &fc);
        cli_out_discard(&rows);
    } else if (!rc) {
        rc = cli_out_commit(&rows, err);
    } else {
        cli_out_discard(&rows);
    }
    cli_out_discard(&samples);
    return rc;
}

/* The exit status of a failure: the numerical limit (the centre model or a sample could not be solved)
 * is 1; bad input, out of memory, a failed write or transfer 2. */
static int exit_status(int rc) { return rc == FIV_ENUM ? EXIT_UNCERTIFIED : EXIT_BAD_INPUT; }

/* This rank's failure rc, one line: bad input once (rank 0; every rank sees the same), anything else
 * from the rank it happened on, naming it when there are several. */
static void report_error(const sweep_ranks_t *rk, int rc, const fiv_err_t *err)
{
    if (!rc || (rc == FIV_EINPUT && rk->rank != 0)) return;
    if (rk->size > 1 && rc != FIV_EINPUT) fprintf(stderr, "fiv sweep: rank %d: %s\n", rk->rank, err->msg);
    else fprintf(stderr, "fiv sweep: %s\n", err->msg);
}

/* OpenMP threads per rank: --threads; else OMP_NUM_THREADS when set; else, on one process, OpenMP's
 * default (every processor it may run on); on several, this machine's processors divided by the ranks
 * on it, at most the processors this rank may run on (mpirun binds each rank to one core by default,
 * and OpenMP's default would otherwise give every rank all the cores), and at least 1. */
static int rank_threads(const sweep_ranks_t *rk, int given)
{
    const char *env = getenv("OMP_NUM_THREADS");
    if (given > 0) return given;
    int mine = fiv_sweep_threads(0);
    if ((env && *env) || rk->size == 1) return mine;
    long share = sysconf(_SC_NPROCESSORS_ONLN) / (rk->local_size > 0 ? rk->local_size : 1);
    return share < 1 ? 1 : share < mine ? (int)share : mine;
}

/* The plan on every rank: each solves the centre model (one sample's work) and computes the
 * sensitivities of its block of the families, the costly part (3 modal forms at 256 bits per family and
 * parameter); the blocks are then exchanged, so that every rank holds the same bits as one process
 * alone would. Returns this rank's status; *common is the ranks' (not 0: the plan is cleared). */
static int make_plan(fiv_sweep_plan_t *plan, const sweep_args_t *a, const sweep_ranks_t *rk, int threads,
                     sweep_timing_t *tm, int *common, fiv_err_t *err)
{
    fiv_model_t m;
    int rc = cli_model_build(&m, &a->mo, err);
    if (!rc) {
        rc = fiv_sweep_plan_begin(plan, &m, a->mo.f, &a->so, err);
        fiv_model_clear(&m);
    }
    sweep_timing_lap(tm, SWEEP_PHASE_PLAN);
    if ((*common = sweep_ranks_max(rk, rc))) {
        if (!rc) fiv_sweep_plan_clear(plan);
        return rc;
    }
    long lo, hi;
    sweep_ranks_block(plan->nfam, rk->rank, rk->size, &lo, &hi);
    rc = fiv_sweep_plan_dz(plan, lo, hi, threads, err);
    if (!(*common = sweep_ranks_max(rk, rc)) &&
        sweep_ranks_allgather(rk, plan->fam_dz, sizeof(double complex) * (size_t)plan->o.nvary, plan->nfam))
        *common = rc = fiv_err_set(err, FIV_ENOMEM, "sweep: the centre roots' sensitivities not exchanged");
    if (*common) fiv_sweep_plan_clear(plan);
    sweep_timing_lap(tm, SWEEP_PHASE_DZ);
    return rc;
}

/* The whole sweep on this rank; returns the exit status. */
static int sweep_main(const sweep_ranks_t *rk, int argc, char **argv, sweep_timing_t *tm)
{
    fiv_err_t err;
    sweep_args_t a;
    int r0 = rk->rank == 0;
    int parsed = parse_args(&a, argc, argv, &err);
    if (parsed == CLI_PARSE_HELP) { /* rank 0's, through the checked standard output */
        if (!r0) return EXIT_CERTIFIED;
        cli_out_t out;
        cli_out_open(&out);
        cli_help_command(out.f, &cli_cmd_sweep);
        if (!cli_out_commit(&out, &err)) return EXIT_CERTIFIED;
    }
    if (parsed) {
        if (r0) fprintf(stderr, "fiv sweep: %s\n", err.msg);
        return EXIT_BAD_INPUT;
    }
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    cli_outdir_t od; /* rank 0's: taken first, so that a second run into DIR is refused before it computes */
    int use_od = r0 && a.out_dir, rc = FIV_OK;
    if (use_od && (rc = cli_outdir_begin(&od, a.out_dir, &err))) fprintf(stderr, "fiv sweep: %s\n", err.msg);
    if (sweep_ranks_max(rk, rc)) return EXIT_BAD_INPUT;
    int threads = rank_threads(rk, (int)a.threads);
    tm->threads = threads;
    sweep_timing_lap(tm, SWEEP_PHASE_START);
    fiv_sweep_plan_t plan;
    int common;
    rc = make_plan(&plan, &a, rk, threads, tm, &common, &err);
    if (common) {
        report_error(rk, rc, &err);
        if (use_od) cli_outdir_abort(&od);
        return exit_status(common);
    }
    long lo, hi;
    sweep_ranks_block(plan.o.samples, rk->rank, rk->size, &lo, &hi);
    fiv_sweep_sample_t *slots = malloc(sizeof *slots * (size_t)(hi - lo + 1));
    if (!slots) rc = fiv_err_set(&err, FIV_ENOMEM, "sweep: out of memory for %ld samples", hi - lo);
    for (long k = lo; slots && k < hi; k++) slots[k - lo] = (fiv_sweep_sample_t){k, 0, -1, NULL};
    /* the checkpoints: rank 0 makes their folder; every rank looks into it before any rank writes there */
    char ckdir[PATH_MAX + 16];
    fiv_sweep_ckpt_t ck = {-1, ""};
    long reused = 0, reused_all = 0; /* samples of this rank's block, and of all, read back from the checkpoints */
    int local = rc;
    if (use_od && !local) local = make_ckpt_dir(&od, ckdir, sizeof ckdir, &err);
    if (a.out_dir && !(common = sweep_ranks_max(rk, local))) {
        snprintf(ckdir, sizeof ckdir, "%s/checkpoints", a.out_dir);
        long files = fiv_sweep_ckpt_count(ckdir);
        if (files < 0) local = fiv_err_set(&err, FIV_EINPUT, "%s: cannot read: %s", ckdir, strerror(errno));
        else if (files > 0 && !a.resume)
            local = fiv_err_set(&err, FIV_EINPUT, "--out %s holds the checkpoints of a sweep: add --resume to continue it, "
                                "or choose another folder", a.out_dir);
        else if (a.resume)
            local = fiv_sweep_ckpt_load(slots, lo, hi, &reused, ckdir, &plan, &err);
        if (!(common = sweep_ranks_max(rk, local)))
            common = sweep_ranks_max(rk, local = fiv_sweep_ckpt_open(&ck, ckdir, rk->rank, &plan, &err));
        if (!common) cli_guard_kept(ck.path); /* a stop from here says what it holds */
        if (!common && a.resume) reused_all = report_reused(rk, reused, plan.o.samples, ckdir);
    }
    if (!a.out_dir) common = sweep_ranks_max(rk, local);
    sweep_timing_lap(tm, SWEEP_PHASE_CKPT);
    if (!common) {
        progress_t pg = {rk, plan.o.samples, t0, -1};
        int show = r0 && isatty(STDERR_FILENO);
        local = fiv_sweep_run_block(slots, lo, hi, &plan, threads, ck.fd >= 0 ? &ck : NULL, show ? show_progress : NULL,
                                    &pg, &err);
        if (fiv_sweep_ckpt_close(&ck, &err) && !local) local = FIV_EINPUT;
        sweep_timing_lap(tm, SWEEP_PHASE_SAMPLES);
        common = sweep_ranks_max(rk, local);
        sweep_timing_lap(tm, SWEEP_PHASE_WAIT);
    }
    tally_t t = {0, 0, 0, 0, 0, 0};
    fiv_sweep_summary_t sum = {0, NULL, 0, 0, 0, 0};
    if (!common) { /* gather: rank 0 writes, the others send */
        if (!r0) local = send_block(rk, slots, lo, hi, &err);
        else if (!(local = fiv_sweep_summary_init(&sum, &plan, &err)))
            local = write_outputs(&sum, use_od ? &od : NULL, &plan, rk, slots, &t, tm, &err);
        sweep_timing_lap(tm, r0 ? SWEEP_PHASE_WRITE : SWEEP_PHASE_GATHER);
        common = sweep_ranks_max(rk, local);
        sweep_timing_lap(tm, SWEEP_PHASE_WAIT);
    }
    if (!common && use_od) { /* the charts, the checkpoints beside the files, and the folder into place */
        draw_charts(&od, &plan, &sum);
        local = link_checkpoints(&od, ckdir, &err);
        if (!local) local = cli_outdir_commit(&od, &err);
        use_od = 0;
        sweep_timing_lap(tm, SWEEP_PHASE_WRITE);
    }
    double wall = seconds_since(&t0); /* everything: the solves, the files, the charts, the folder in place */
    if (use_od) cli_outdir_abort(&od);
    common = sweep_ranks_max(rk, local);
    int status = EXIT_CERTIFIED;
    report_error(rk, local, &err);
    if (common) status = exit_status(common);
    else if (r0) {
        summary_line(&plan, &a, &t, rk, wall, reused_all);
        status = t.uncertified || t.failed ? EXIT_UNCERTIFIED : EXIT_CERTIFIED;
    }
    fiv_sweep_summary_clear(&sum);
    status = sweep_ranks_max(rk, status);
    for (long k = lo; slots && k < hi; k++) fiv_sweep_sample_clear(&slots[k - lo]);
    free(slots);
    fiv_sweep_plan_clear(&plan);
    return status;
}

int cmd_sweep(int argc, char **argv)
{
    sweep_timing_t tm;
    sweep_timing_start(&tm);
    sweep_ranks_t rk;
    sweep_ranks_init(&rk, &argc, &argv);
    int status = sweep_main(&rk, argc, argv, &tm);
    sweep_ranks_finalize(&rk);
    sweep_timing_lap(&tm, SWEEP_PHASE_END);
    sweep_timing_report(&tm, rk.rank, rk.size);
    return status;
}
