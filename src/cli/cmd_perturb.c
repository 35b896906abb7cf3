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

static const char *verdict(double num, double phys, int have_phys)
{
    if (!have_phys) return "no-physical-cloud";
    if (!(phys > 0)) return "numerically-limited";
    double r = num / phys;
    return r < 0.1 ? "resolved" : r < 1 ? "marginal" : "numerically-limited";
}

/* Does every member of cloud k keep root i's proven stability (each member's disc classified as the
 * nominal root's, which is not marginal; fiv/stability.h)? */
static int stability_kept(const fiv_perturb_t *r, int k, long i)
{
    fiv_stability_t s0 = fiv_stability_d(creal(r->nominal[i]), r->nominal_radius[i]);
    if (s0 == FIV_MARGINAL) return 0;
    for (long t = 0; t < r->members[k]; t++) {
        long q = t * r->n + i;
        if (fiv_stability_d(creal(r->cloud[k][q]), r->cloud_radius[k][q]) != s0) return 0;
    }
    return 1;
}

/* The per-root table; the nominal root's disc printed as certified (fiv/decimal.h). */
static int write_table(FILE *out, const fiv_perturb_t *r, int have_phys)
{
    fputs("freq_hz,growth,numerical_spread,physical_spread,table_spread,ratio,verdict,stable_certain,"
          "stable_numerical,stable_physical,stable_table,kappa,pred_numerical,pred_physical,ambiguous,"
          "digits_modal_double,digits_monomial_double,kappa_modal,re,im,radius,stability,freq_radius\n",
          out);
    for (long i = 0; i < r->n; i++) {
        double num = r->spread[FIV_CLOUD_NUMERICAL][i], phys = r->spread[FIV_CLOUD_PHYSICAL][i];
        int sn = stability_kept(r, FIV_CLOUD_NUMERICAL, i), sp = stability_kept(r, FIV_CLOUD_PHYSICAL, i),
            st = stability_kept(r, FIV_CLOUD_TABLE, i);
        fiv_decimal_disc_t d;
        fiv_root_status_t printed;
        int rc = fiv_decimal_row_d(&d, &printed, r->nominal[i], r->nominal_radius[i], FIV_ROOT_OK, r->digits);
        if (!rc)
            fprintf(out, "%s,%s,%.3e,%.3e,%.3e,%.3e,%s,%s,%s,%s,%s,%.3e,%.3e,%.3e,%s,%.1f,%.1f,%.3e,%s,%s,%s,%s,%s\n",
                    d.freq, d.re, num, phys, r->spread[FIV_CLOUD_TABLE][i], phys > 0 ? num / phys : INFINITY,
                    verdict(num, phys, have_phys), sn && sp && st ? "yes" : "no", sn ? "yes" : "no",
                    r->members[FIV_CLOUD_PHYSICAL] ? (sp ? "yes" : "no") : "n/a",
                    r->members[FIV_CLOUD_TABLE] ? (st ? "yes" : "no") : "n/a", r->kappa[i], r->pred_numerical[i],
                    r->pred_physical[i], r->ambiguous[i] ? "yes" : "no", r->digits_modal_double[i],
                    r->digits_monomial_double[i], r->kappa_modal[i], d.re, d.im, d.radius,
                    fiv_stability_name(d.stability), d.freq_radius);
        fiv_decimal_disc_clear(&d);
        if (rc) return rc;
    }
    return FIV_OK;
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
        if (cimag(r->nominal[i]) <= 0 || !(num >= 0.1 * phys) || !(num > 0)) continue;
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
    int have_phys;
} table_ctx_t;

static int w_table(FILE *f, const void *p)
{
    const table_ctx_t *x = p;
    return write_table(f, x->r, x->have_phys);
}
static int w_clouds(FILE *f, const void *p) { return write_clouds(f, ((const table_ctx_t *)p)->r), 0; }
static int w_script(FILE *f, const void *p) { return write_plot_script(f, ((const table_ctx_t *)p)->r, "."), 0; }

/* roots.csv, clouds.csv and clouds.gp (its paths relative to the folder), and the charts. */
static void write_out_dir(cli_outdir_t *d, const fiv_perturb_t *r, int have_phys)
{
    table_ctx_t x = {r, have_phys};
    cli_outdir_write(d, "roots.csv", w_table, &x);
    cli_outdir_write(d, "clouds.csv", w_clouds, &x);
    cli_outdir_write(d, "clouds.gp", w_script, &x);
    cli_gnuplot(d, "clouds.gp", "fiv perturb");
}

int cmd_perturb(int argc, char **argv)
{
    cli_model_opts_t mo;
    cli_model_opts_default(&mo);
    fiv_perturb_opts_t po;
    fiv_perturb_opts_default(&po);
    fiv_err_t err;
    const char *out_dir = NULL;
    int no_physical = 0;
    for (int i = 1; i < argc; i++) {
        int r = cli_model_opt(&mo, argc, argv, &i, &err);
        if (r < 0) goto bad;
        if (r > 0) continue;
        const char *v;
        long x;
        if (!strcmp(argv[i], "--gaussian")) po.gaussian = 1;
        else if (!strcmp(argv[i], "--table-rounding")) po.table_rounding = 1;
        else if (!strcmp(argv[i], "--random")) po.random_samples = 1;
        else if (!strcmp(argv[i], "--no-physical")) no_physical = 1;
        else if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
        else if (!strcmp(argv[i - 1], "--noise")) {
            fiv_num_t n;
            if (fiv_num_parse(&n, v, &err) || !(n.d >= 0 && n.d < 1)) {
                fiv_err_set(&err, FIV_EINPUT, "--noise: '%s' is not a relative size in [0, 1)", v);
                goto bad;
            }
            po.noise = n.d;
        } else if (!strcmp(argv[i - 1], "--trials")) {
            if (cli_parse_long(&x, "--trials", v, 0, 1000000, &err)) goto bad;
            po.trials = x;
        } else if (!strcmp(argv[i - 1], "--samples")) {
            if (cli_parse_long(&x, "--samples", v, 1, 100000, &err)) goto bad;
            po.samples = x;
        } else if (!strcmp(argv[i - 1], "--seed")) {
            if (cli_parse_long(&x, "--seed", v, 0, 2147483647L, &err)) goto bad;
            po.seed = (unsigned long)x;
        } else if (!strcmp(argv[i - 1], "--threads")) {
            if (cli_parse_long(&x, "--threads", v, 1, 256, &err)) goto bad;
            po.threads = (int)x;
        } else if (!strcmp(argv[i - 1], "--digits")) {
            if (cli_parse_long(&x, "--digits", v, 1, 1000, &err)) goto bad;
            po.digits = x;
        } else if (!strcmp(argv[i - 1], "--vary")) {
            if (po.nvary >= 8) {
                fiv_err_set(&err, FIV_EINPUT, "--vary: at most 8 parameters");
                goto bad;
            }
            if (fiv_vary_parse(&po.vary[po.nvary], v, &err)) goto bad;
            po.nvary++;
        } else if (!strcmp(argv[i - 1], "--out")) {
            out_dir = v;
        } else {
            fiv_err_set(&err, FIV_EINPUT, "perturb: unknown option '%s'", argv[i - 1]);
            goto bad;
        }
    }
    cli_outdir_t od; /* taken first: a second run into the folder is refused before it computes */
    if (out_dir && cli_outdir_begin(&od, out_dir, &err)) goto bad;
    fiv_model_t m;
    if (cli_model_build(&m, &mo, &err)) goto bad;
    if (po.nvary == 0 && !no_physical) { /* the paper's range: |mu| from 0.4 to 0.6 around 0.5 */
        strcpy(po.vary[0].name, "mu");
        double a = 0.8 * m.c.mu.d, b = 1.2 * m.c.mu.d;
        po.vary[0].lo = fmin(a, b);
        po.vary[0].hi = fmax(a, b);
        po.nvary = 1;
    }
    clock_t t0 = clock();
    struct timespec w0, w1;
    clock_gettime(CLOCK_MONOTONIC, &w0);
    fiv_perturb_t r;
    int rc = fiv_perturb_run(&r, &m, mo.f, &po, &err);
    clock_gettime(CLOCK_MONOTONIC, &w1);
    if (rc) {
        fiv_model_clear(&m);
        goto bad;
    }
    if (out_dir) write_out_dir(&od, &r, po.nvary > 0);
    cli_out_t out;
    cli_out_open(&out);
    if (write_table(out.f, &r, po.nvary > 0)) {
        cli_out_discard(&out);
        fiv_err_set(&err, FIV_ENOMEM, "out of memory writing %ld roots", r.n);
        fiv_perturb_clear(&r);
        fiv_model_clear(&m);
        goto bad;
    }
    if (cli_finish(&out, out_dir ? &od : NULL, &err)) {
        fiv_perturb_clear(&r);
        fiv_model_clear(&m);
        goto bad;
    }
    long limited = 0, cls[3] = {0, 0, 0};
    for (long i = 0; i < r.n; i++) {
        limited += !strcmp(verdict(r.spread[0][i], r.spread[1][i], po.nvary > 0), "numerically-limited");
        cls[fiv_stability_d(creal(r.nominal[i]), r.nominal_radius[i])]++;
    }
    fprintf(stderr, "fiv perturb: %ld roots of p_%s; %ld noise trials (rel %.3g%s), %ld physical samples",
            r.n, fiv_func_name(mo.f), r.members[0], po.noise, po.gaussian ? ", gaussian" : "", r.members[1]);
    for (long k = 0; k < po.nvary; k++) fprintf(stderr, " %s=%g:%g", po.vary[k].name, po.vary[k].lo, po.vary[k].hi);
    fprintf(stderr, ", %ld table-rounding samples; nominal roots %ld unstable, %ld marginal, %ld stable (from their "
                    "discs); %ld roots numerically limited in double; %.2f s wall, %.2f s cpu\n",
            r.members[2], cls[FIV_UNSTABLE], cls[FIV_MARGINAL], cls[FIV_STABLE], limited, (double)(w1.tv_sec - w0.tv_sec) + 1e-9 * (double)(w1.tv_nsec - w0.tv_nsec),
            (double)(clock() - t0) / CLOCKS_PER_SEC);
    fiv_perturb_clear(&r);
    fiv_model_clear(&m);
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv perturb: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}
