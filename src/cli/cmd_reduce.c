/* fiv reduce: automatic mode selection at a frequency of interest (the paper's section 7), the local
 * model it gives against the global one, and the selection scanned over frequency (Fig. 20). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "cli_files.h"
#include "fiv/reduce.h"

typedef struct {
    cli_model_opts_t mo;
    fiv_reduce_opts_t ro;
    double freq, lo, hi, step;
    int have_freq, have_scan, no_roots, validity_band;
    long digits;
    const char *out_dir;
} reduce_args_t;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int parse_number(double *x, const char *opt, const char *text, fiv_err_t *err)
{
    fiv_num_t n;
    fiv_err_t e;
    if (fiv_num_parse(&n, text, &e)) return fiv_err_set(err, FIV_EINPUT, "%s: %s", opt, e.msg);
    *x = n.d;
    return FIV_OK;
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

static int parse_args(reduce_args_t *a, int argc, char **argv, fiv_err_t *err)
{
    memset(a, 0, sizeof *a);
    cli_model_opts_default(&a->mo);
    fiv_reduce_opts_default(&a->ro);
    a->step = 25;
    a->digits = 16;
    int step_given = 0;
    for (int i = 1; i < argc; i++) {
        int r = cli_model_opt(&a->mo, argc, argv, &i, err);
        if (r < 0) return FIV_EINPUT;
        if (r > 0) continue;
        const char *opt = argv[i], *v;
        if (!strcmp(opt, "--no-roots")) {
            a->no_roots = 1;
            continue;
        }
        if (!(v = cli_value(argc, argv, &i, err))) return FIV_EINPUT;
        int rc = FIV_OK;
        if (!strcmp(opt, "--freq")) {
            rc = parse_number(&a->freq, opt, v, err);
            if (!rc && !(a->freq >= 0))
                rc = fiv_err_set(err, FIV_EINPUT, "--freq: %s Hz is negative (expected a frequency >= 0)", v);
            a->have_freq = 1;
        } else if (!strcmp(opt, "--band")) {
            rc = parse_number(&a->ro.band, opt, v, err);
            if (!rc && !(a->ro.band >= 0 && a->ro.band < 1))
                rc = fiv_err_set(err, FIV_EINPUT, "--band: %s is not a relative half-width in [0, 1)", v);
        } else if (!strcmp(opt, "--top")) rc = cli_parse_long(&a->ro.top, opt, v, 1, 1000, err);
        else if (!strcmp(opt, "--samples")) rc = cli_parse_long(&a->ro.samples, opt, v, 1, 100000, err);
        else if (!strcmp(opt, "--measure")) rc = fiv_measure_parse(&a->ro.measure, v, err);
        else if (!strcmp(opt, "--scan")) rc = parse_range(&a->lo, &a->hi, v, err), a->have_scan = 1;
        else if (!strcmp(opt, "--step")) {
            rc = parse_number(&a->step, opt, v, err);
            if (!rc && !(a->step > 0)) rc = fiv_err_set(err, FIV_EINPUT, "--step: %s Hz, expected > 0", v);
            step_given = 1;
        } else if (!strcmp(opt, "--digits")) rc = cli_parse_long(&a->digits, opt, v, 1, 1000, err);
        else if (!strcmp(opt, "--validity")) {
            if (!strcmp(v, "band")) a->validity_band = 1;
            else if (strcmp(v, "modes"))
                rc = fiv_err_set(err, FIV_EINPUT, "--validity: unknown '%s' (expected modes or band)", v);
        } else if (!strcmp(opt, "--out")) a->out_dir = v;
        else rc = fiv_err_set(err, FIV_EINPUT, "unknown option '%s'", opt);
        if (rc) return rc;
    }
    if (a->have_freq == a->have_scan)
        return fiv_err_set(err, FIV_EINPUT, "give exactly one of --freq HZ and --scan LO:HI");
    if (step_given && !a->have_scan) return fiv_err_set(err, FIV_EINPUT, "--step: only with --scan");
    if (a->have_scan && floor((a->hi - a->lo) / a->step + 1e-9) + 1 > 1e6)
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
        rc = fiv_reduce_compare(&c, m, &local, a->mo.f, lo, hi, a->digits, err);
        fiv_model_clear(&local);
        if (rc) goto done_sel;
    }
    freq_ctx_t ctx = {&s, m, &c};
    if (od) {
        cli_outdir_write(od, "ranking.csv", w_ranking, &ctx);
        cli_outdir_write(od, "modes.csv", w_modes, &ctx);
        if (!a->no_roots) cli_outdir_write(od, "compare.csv", w_compare, &ctx);
    }
    cli_out_t out;
    cli_out_open(&out);
    fprintf(out.f, "# fiv reduce: frequency of interest %.10g Hz, %s\n", a->freq, direction(m));
    cli_model_describe(out.f, "# ", m, &a->mo);
    fprintf(out.f, "# significance %s S = %s, w = 2 pi f in rad/s; %ld samples evenly over %.10g..%.10g Hz "
                   "(%.10g Hz (1 +- %g)); top %ld at each sample; selected = their union\n",
            fiv_measure_name(a->ro.measure), fiv_measure_formula(a->ro.measure), s.samples, s.sample_hz[0],
            s.sample_hz[s.samples - 1], a->freq, a->ro.band, s.top);
    fiv_selection_write_ranking(out.f, &s, m);
    fprintf(out.f, "selected: %s\n# selected, in frequency order: %s\n\n", names, by_freq);
    fiv_selection_write_modes(out.f, &s, m);
    long unc = 0, in_l = 0, in_g = 0;
    double worst = 0;
    if (!a->no_roots) {
        unc = fiv_rootset_uncertified(&c.local) + fiv_rootset_uncertified(&c.global);
        worst = worst_distance(&c, &in_l, &in_g);
        fprintf(out.f, "\n# local model (%s: %ld modes) against the global model (%zu modes), function %s, "
                       "certified roots (Aberth on the exact expansion) to %ld digits\n",
                names, s.n_selected, m->table.n, fiv_func_name(a->mo.f), a->digits);
        fprintf(out.f, "# band of validity %.10g..%.10g Hz: %s; roots in it: local %ld, global %ld; largest "
                       "distance to the other model's nearest root %.6g 1/s; %ld roots uncertified\n",
                lo, hi,
                a->validity_band ? "the band around the frequency of interest (--validity band)"
                                 : "the local model's lowest to highest mode frequency (the paper's, section 4.1)",
                in_l, in_g, worst, unc);
        if (fiv_compare_write(out.f, &c)) out.error = ENOMEM;
    }
    if ((rc = cli_finish(&out, od, err))) goto done;
    fprintf(stderr, "fiv reduce: %.10g Hz %s (mu = %s): selected %s (%ld of %zu modes)", a->freq, direction(m),
            m->c.mu.text, names, s.n_selected, m->table.n);
    if (!a->no_roots)
        fprintf(stderr, "; band %.6g..%.6g Hz: %ld local, %ld global roots, largest distance %.4g 1/s; %ld uncertified",
                lo, hi, in_l, in_g, worst, unc);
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

static int run_scan(const reduce_args_t *a, const fiv_model_t *m, cli_outdir_t *od, fiv_err_t *err)
{
    double t0 = now();
    fiv_scan_t sc;
    int rc = fiv_reduce_scan(&sc, m, a->lo, a->hi, a->step, &a->ro, err);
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
    fprintf(out.f, "# fiv reduce --scan %.10g:%.10g Hz, step %.10g Hz, %s\n", a->lo, a->hi, a->step, direction(m));
    cli_model_describe(out.f, "# ", m, &a->mo);
    fprintf(out.f, "# significance %s S = %s; %ld samples over f (1 +- %g); top %ld at each; selected = union\n",
            fiv_measure_name(a->ro.measure), fiv_measure_formula(a->ro.measure), a->ro.samples, a->ro.band, a->ro.top);
    fiv_scan_write_csv(out.f, &sc, m);
    if ((rc = cli_finish(&out, od, err))) {
        fiv_scan_clear(&sc);
        return rc;
    }
    fprintf(stderr, "fiv reduce: scan of %ld frequencies, %s%s%s; %.3f s\n", sc.n_freq, direction(m),
            a->out_dir ? (charts ? "; chart " : "; data in ") : "", a->out_dir ? a->out_dir : "", now() - t0);
    if (a->out_dir && charts) fprintf(stderr, "fiv reduce: wrote %s/scan.png and %s/scan.svg\n", a->out_dir, a->out_dir);
    fiv_scan_clear(&sc);
    return FIV_OK;
}

int cmd_reduce(int argc, char **argv)
{
    reduce_args_t a;
    fiv_err_t err;
    fiv_model_t m;
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (parse_args(&a, argc, argv, &err) || (a.out_dir && cli_outdir_begin(&od, a.out_dir, &err)) ||
        cli_model_build(&m, &a.mo, &err))
        goto bad;
    cli_outdir_t *d = a.out_dir ? &od : NULL;
    int rc = a.have_scan ? run_scan(&a, &m, d, &err) : run_freq(&a, &m, d, &err);
    fiv_model_clear(&m);
    if (rc == -1) return EXIT_UNCERTIFIED;
    if (rc) goto bad;
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv reduce: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}
