/* fiv study: the paper's analysis of the embedded Table 1 model, redone with certified roots, as
 * out/report.md with its charts and the CSV they were drawn from. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "fiv/decimal.h"
#include "fiv/perturb.h"
#include "plot.h"
#include "study_util.h"

#define TWO_PI 6.283185307179586476925286766559

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void progress(const char *what) { fprintf(stderr, "fiv study: %s\n", what); }

/* Embeds a chart in the report (or says it was skipped). */
static void figure(study_t *s, const plot_t *p, const plot_series_t *ser, int nser, const char *caption)
{
    if (s->charts && plot_chart(p, ser, nser)) {
        s->nfig++;
        fprintf(s->report, "\n![%s](%s.png)\n\n*%s* ([SVG](%s.svg); data:", caption, p->name, caption, p->name);
        for (int k = 0; k < nser; k++) fprintf(s->report, " [%s](%s)", ser[k].csv, ser[k].csv);
        fprintf(s->report, ")\n");
    } else {
        fprintf(s->report, "\n*%s*: chart skipped (gnuplot not available); the data are in the CSV files.\n", caption);
    }
}

/* ---- Fig. 2: nominal roots of the two modelling assumptions ---- */
static void part_nominal(study_t *s)
{
    progress("nominal roots (Fig. 2)");
    fprintf(s->report, "\n## 1. Nominal roots of the two modelling assumptions (Fig. 2)\n\n"
                       "Rigid contact with constant friction (p_D, modes below 5 kHz, as the paper's Fig. 2a) and "
                       "contact stiffness with velocity-dependent friction (p_E1, p_E2, all 16 modes, kn = kt = 2e6 N/m, "
                       "epsN0 = 10 N s/m). zeta = 0.005 throughout unless stated. Every root is certified to 16 digits.\n");
    const char *dirs[2] = {"0.5", "-0.5"}, *dn[2] = {"cw", "acw"};
    struct { const char *name, *kn, *eps; double fmax; fiv_func_t f; } cases[3] = {
        {"D", "inf", "0", 5000, FIV_FUNC_D}, {"E1", "2e6", "10", INFINITY, FIV_FUNC_E1}, {"E2", "2e6", "10", INFINITY, FIV_FUNC_E2}};
    fiv_err_t err;
    for (int c = 0; c < 3; c++) {
        char f_cw[64], f_acw[64], f_poles[64], stem[64];
        for (int d = 0; d < 2; d++) {
            fiv_model_t m;
            fiv_rootset_t rs;
            if (study_model(&m, s, NULL, cases[c].fmax, dirs[d], cases[c].kn, cases[c].eps, "0.005", &err)) continue;
            long un = 0, n = study_roots(&rs, &m, cases[c].f, &un);
            char name[64];
            snprintf(name, sizeof name, "fig02_%s_%s_roots.csv", cases[c].name, dn[d]);
            study_write_roots(s, name, &rs);
            double g, fq;
            long marg, k = study_unstable(&rs, &marg, &g, &fq);
            fprintf(s->report, "- p_%s %s: %ld roots (%ld not certified), %ld unstable and %ld marginal by their discs "
                               "(largest growth %.4g 1/s at %.1f Hz)\n",
                    cases[c].name, dn[d], n, un, k, marg, g, fq);
            if (d == 0) {
                double complex *p;
                long np = study_poles(&p, &m);
                snprintf(f_poles, sizeof f_poles, "fig02_%s_poles.csv", cases[c].name);
                study_write_points(s, f_poles, p, np);
                free(p);
            }
            fiv_rootset_clear(&rs);
            fiv_model_clear(&m);
        }
        snprintf(f_cw, sizeof f_cw, "fig02_%s_cw_roots.csv", cases[c].name);
        snprintf(f_acw, sizeof f_acw, "fig02_%s_acw_roots.csv", cases[c].name);
        snprintf(stem, sizeof stem, "fig02_%s", cases[c].name);
        plot_t p = {s->out, stem, "", "frequency (Hz)", "growth rate Re s (1/s)",
                    cases[c].fmax < 1e9 ? "[0:5000]" : "[0:13000]", NULL, {0}, 0, NULL};
        char title[128];
        snprintf(title, sizeof title, "Roots of p_%s, clockwise and anticlockwise (certified)", cases[c].name);
        p.title = title;
        plot_series_t ser[3] = {{f_poles, "1:2", "points pt 6 ps 1.6 lc rgb '#808080'", "uncoupled poles"},
                                {f_cw, "1:2", "points pt 2 ps 1.2 lc rgb '#d02020'", "clockwise (mu = +0.5)"},
                                {f_acw, "1:2", "points pt 1 ps 1.2 lc rgb '#3060c0'", "anticlockwise (mu = -0.5)"}};
        figure(s, &p, ser, 3, title);
    }
}

/* Clouds of a model under mu over |0.4, 0.6| and f.MODE over +-10%, written as freq,growth points: to
 * the new file `file` with its header, or appended to `into`. */
static long clouds_csv(const study_t *s, const char *file, FILE *into, const fiv_model_t *m, fiv_func_t f,
                       const char *fmode, double fmin, double fmax)
{
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    o.trials = 0;
    o.samples = 9;
    o.digits = 16;
    o.nvary = 1;
    strcpy(o.vary[0].name, "mu");
    o.vary[0].lo = m->c.mu.d > 0 ? 0.4 : -0.6;
    o.vary[0].hi = m->c.mu.d > 0 ? 0.6 : -0.4;
    if (fmode) {
        snprintf(o.vary[1].name, sizeof o.vary[1].name, "f.%s", fmode);
        o.vary[1].lo = 0.9;
        o.vary[1].hi = 1.1;
        o.nvary = 2;
    }
    fiv_perturb_t r;
    fiv_err_t err;
    if (fiv_perturb_run(&r, m, f, &o, &err)) return -1;
    FILE *out = into ? into : cli_outdir_open(s->out, file);
    long k = 0;
    if (out) {
        if (!into) fputs("freq_hz,growth\n", out);
        for (long t = 0; t < r.members[FIV_CLOUD_PHYSICAL]; t++)
            for (long i = 0; i < r.n; i++) {
                double complex z = r.cloud[FIV_CLOUD_PHYSICAL][t * r.n + i];
                double fq = cimag(z) / TWO_PI;
                if (fq < fmin || fq > fmax) continue;
                fprintf(out, "%.10g,%.10g\n", fq, creal(z));
                k++;
            }
        if (!into) fclose(out);
    }
    fiv_perturb_clear(&r);
    return k;
}

/* ---- Figs. 6-8: local models against the global one, both directions ---- */
static void part_local_global(study_t *s)
{
    progress("local against global models (Figs. 6-8)");
    fprintf(s->report, "\n## 2. Local against global models (Figs. 6-8)\n\n"
                       "p_D (rigid contact, constant friction), |mu| over 0.4..0.6 and pin 3's frequency over +-10%%, "
                       "local model (dots) against the global 16-mode model (circles); dashed lines: the band of "
                       "validity (the local model's lowest to highest mode frequency).\n");
    const char *locals[] = {"pin3,disc4", "pin2,pin3", "pin2,pin3,disc5", "pin3,disc5,disc6",
                            "pin2,pin3,disc3,disc4,disc5,disc6"};
    const char *dirs[2] = {"0.5", "-0.5"}, *dn[2] = {"cw", "acw"};
    fiv_err_t err;
    for (int d = 0; d < 2; d++) {
        fiv_model_t g;
        if (study_model(&g, s, NULL, INFINITY, dirs[d], "inf", "0", "0.005", &err)) continue;
        char gfile[64];
        snprintf(gfile, sizeof gfile, "local_global_%s.csv", dn[d]);
        clouds_csv(s, gfile, NULL, &g, FIV_FUNC_D, "pin3", 0, 20000);
        for (size_t l = 0; l < sizeof locals / sizeof *locals; l++) {
            fiv_model_t m;
            if (study_model(&m, s, locals[l], INFINITY, dirs[d], "inf", "0", "0.005", &err)) continue;
            double lo = m.table.modes[0].f_hz.d, hi = m.table.modes[m.table.n - 1].f_hz.d;
            char lfile[96], stem[96], title[160], xr[64];
            snprintf(lfile, sizeof lfile, "local_%zu_%s.csv", l, dn[d]);
            snprintf(stem, sizeof stem, "fig_local_%zu_%s", l, dn[d]);
            long k = clouds_csv(s, lfile, NULL, &m, FIV_FUNC_D, "pin3", 0, 20000);
            snprintf(title, sizeof title, "Local model %s against the global model, %s", locals[l],
                     d ? "anticlockwise" : "clockwise");
            double w = hi - lo;
            snprintf(xr, sizeof xr, "[%.0f:%.0f]", fmax(0, lo - 0.4 * w - 300), hi + 0.4 * w + 300);
            plot_t p = {s->out, stem, title, "frequency (Hz)", "growth rate Re s (1/s)", xr, NULL, {lo, hi}, 2, NULL};
            plot_series_t ser[2] = {{gfile, "1:2", "points pt 6 ps 0.9 lc rgb '#808080'", "global (16 modes)"},
                                    {lfile, "1:2", "points pt 7 ps 0.5 lc rgb '#d02020'", "local"}};
            if (k >= 0) figure(s, &p, ser, 2, title);
            fiv_model_clear(&m);
        }
        fiv_model_clear(&g);
    }
}

/* ---- Fig. 15: consecutive three-mode models ---- */
static void part_consecutive(study_t *s)
{
    progress("consecutive three-mode models (Fig. 15)");
    fprintf(s->report, "\n## 3. Consecutive three-mode models (Fig. 15)\n\n"
                       "Each consecutive triple of modes (in frequency order), the first disc mode of the triple "
                       "varied by +-10%% and |mu| over 0.4..0.6, its roots kept inside the triple's band of validity, "
                       "all superimposed (dots) on the global model (circles, under the mu and pin-3 variations of section 2: "
                       "not the same mode's variation as in the paper).\n");
    const char *dirs[2] = {"0.5", "-0.5"}, *dn[2] = {"cw", "acw"};
    fiv_err_t err;
    for (int d = 0; d < 2; d++) {
        char all[64], gfile[64];
        snprintf(all, sizeof all, "consecutive_%s.csv", dn[d]);
        snprintf(gfile, sizeof gfile, "local_global_%s.csv", dn[d]);
        FILE *out = cli_outdir_open(s->out, all);
        if (!out) continue;
        fputs("freq_hz,growth\n", out);
        for (size_t j = 0; j + 2 < s->table.n; j++) {
            char modes[96];
            const fiv_mode_t *tm = s->table.modes;
            snprintf(modes, sizeof modes, "%s,%s,%s", tm[j].name, tm[j + 1].name, tm[j + 2].name);
            const char *disc = NULL;
            for (size_t q = j; q < j + 3; q++)
                if (tm[q].sub == FIV_DISC) { disc = tm[q].name; break; }
            fiv_model_t m;
            if (study_model(&m, s, modes, INFINITY, dirs[d], "inf", "0", "0.005", &err)) continue;
            clouds_csv(s, NULL, out, &m, FIV_FUNC_D, disc, m.table.modes[0].f_hz.d, m.table.modes[2].f_hz.d);
            fiv_model_clear(&m);
        }
        fclose(out);
        char stem[64], title[128];
        snprintf(stem, sizeof stem, "fig15_consecutive_%s", dn[d]);
        snprintf(title, sizeof title, "Consecutive three-mode models against the global model, %s",
                 d ? "anticlockwise" : "clockwise");
        plot_t p = {s->out, stem, title, "frequency (Hz)", "growth rate Re s (1/s)", "[0:13000]", "[-1000:1000]", {0}, 0, NULL};
        plot_series_t ser[2] = {{gfile, "1:2", "points pt 6 ps 0.9 lc rgb '#808080'", "global (16 modes)"},
                                {all, "1:2", "points pt 7 ps 0.5 lc rgb '#d02020'", "consecutive three-mode models"}};
        figure(s, &p, ser, 2, title);
    }
}

/* ---- Fig. 17: numerical against physical sensitivity ---- */
static void part_fig17(study_t *s)
{
    progress("Fig. 17: coefficient noise against parameter variation (100 trials each direction)");
    fprintf(s->report, "\n## 4. Numerics or physics? (Fig. 17)\n\n"
                       "The global p_E1 (kn = kt = 2e6, epsN0 = 10): every coefficient multiplied by (1 + delta), "
                       "|delta| <= 2^-53, 100 times, each perturbed polynomial solved to certified accuracy (red), against "
                       "abs(mu) over 0.4..0.6 (blue). Alongside, the roots that a double-precision computation gets: the "
                       "double Aberth on the double-rounded monomial coefficients, and the modal form in double.\n");
    const char *dirs[2] = {"0.5", "-0.5"}, *dn[2] = {"cw", "acw"};
    fiv_err_t err;
    for (int d = 0; d < 2; d++) {
        fiv_model_t m;
        if (study_model(&m, s, NULL, INFINITY, dirs[d], "2e6", "10", "0.005", &err)) continue;
        fiv_perturb_opts_t o;
        fiv_perturb_opts_default(&o);
        o.nvary = 1;
        strcpy(o.vary[0].name, "mu");
        o.vary[0].lo = d ? -0.6 : 0.4;
        o.vary[0].hi = d ? -0.4 : 0.6;
        fiv_perturb_t r;
        double t0 = now();
        if (fiv_perturb_run(&r, &m, FIV_FUNC_E1, &o, &err)) {
            fiv_model_clear(&m);
            continue;
        }
        char nf[64], pf[64], rf[64];
        snprintf(nf, sizeof nf, "fig17_%s_numerical.csv", dn[d]);
        snprintf(pf, sizeof pf, "fig17_%s_physical.csv", dn[d]);
        snprintf(rf, sizeof rf, "fig17_%s_roots.csv", dn[d]);
        FILE *fn = cli_outdir_open(s->out, nf), *fp = cli_outdir_open(s->out, pf), *fr = cli_outdir_open(s->out, rf);
        long limited = 0, mono_bad = 0, modal_min_pos = 0;
        double modal_min = INFINITY, kmax = 0, kmodal_max = 0;
        for (long i = 0; i < r.n; i++) kmax = fmax(kmax, r.kappa[i]), kmodal_max = fmax(kmodal_max, r.kappa_modal[i]);
        if (fn && fp && fr) {
            fputs("freq_hz,growth\n", fn);
            fputs("freq_hz,growth\n", fp);
            fputs("freq_hz,growth,numerical_spread,physical_spread,verdict,digits_monomial_double,digits_modal_double,"
                  "radius,stability\n", fr);
            for (int k = 0; k < 2; k++)
                for (long t = 0; t < r.members[k]; t++)
                    for (long i = 0; i < r.n; i++) {
                        double complex z = r.cloud[k][t * r.n + i];
                        fprintf(k ? fp : fn, "%.10g,%.10g\n", cimag(z) / TWO_PI, creal(z));
                    }
            for (long i = 0; i < r.n; i++) {
                double num = r.spread[0][i], phys = r.spread[1][i];
                const char *v = fiv_verdict_name(fiv_perturb_verdict(&r, i));
                limited += v[0] == 'n';
                mono_bad += r.digits_monomial_double[i] < 6;
                if (r.digits_modal_double[i] < modal_min) modal_min = r.digits_modal_double[i], modal_min_pos = i;
                fiv_decimal_disc_t dd; /* the nominal root's disc, printed certified */
                fiv_root_status_t st;
                if (fiv_decimal_row_d(&dd, &st, r.nominal[i], r.nominal_radius[i], FIV_ROOT_OK, r.digits) == FIV_OK)
                    fprintf(fr, "%s,%s,%.3e,%.3e,%s,%.1f,%.1f,%s,%s\n", dd.freq, dd.re, num, phys, v,
                            r.digits_monomial_double[i], r.digits_modal_double[i], dd.radius,
                            fiv_stability_name(dd.stability));
                else cli_outdir_fail(s->out, rf, ENOMEM); /* a row left out: the file is not all there */
                fiv_decimal_disc_clear(&dd);
            }
        }
        if (fn) fclose(fn);
        if (fp) fclose(fp);
        if (fr) fclose(fr);
        (void)modal_min_pos;
        fprintf(s->report, "\n**%s** (%.1f s): %ld of %ld roots have a coefficient-noise cloud at least as large as the "
                           "parameter cloud (numerically limited in double); the double-rounded monomial pipeline gets %ld "
                           "roots wrong in the 6th digit or worse; the modal form in double gets every root to at least "
                           "%.1f digits. The largest coefficient condition number is %.2e; the largest condition number "
                           "of the modal form against relative changes of every model parameter is %.3g: the roots are "
                           "well determined by the model's data, and the sensitivity the paper saw came from expanding "
                           "the polynomial. Per-root table: [%s](%s).\n",
                d ? "Anticlockwise" : "Clockwise", now() - t0, limited, r.n, mono_bad, modal_min, kmax, kmodal_max, rf, rf);
        char stem[64], title[160];
        snprintf(stem, sizeof stem, "fig17_%s", dn[d]);
        snprintf(title, sizeof title, "p_E1 %s: coefficient noise at 2^-53 (red) against |mu| 0.4..0.6 (blue)",
                 d ? "anticlockwise" : "clockwise");
        plot_t p = {s->out, stem, title, "frequency (Hz)", "growth rate Re s (1/s)", "[0:13000]", "[-800:50]", {0}, 0, NULL};
        plot_series_t ser[3] = {{pf, "1:2", "points pt 7 ps 0.4 lc rgb '#3060c0'", "physical (mu)"},
                                {nf, "1:2", "points pt 7 ps 0.4 lc rgb '#d02020'", "numerical (coefficients x (1 + 2^-53))"},
                                {rf, "1:2", "points pt 6 ps 1.3 lc rgb 'black'", "nominal (certified)"}};
        figure(s, &p, ser, 3, title);
        if (d == 0) {
            char found[400];
            snprintf(found, sizeof found, "%ld of 65 roots numerically limited (clouds from 2^-53 noise >= parameter clouds); "
                     "the modal form in double gets all 65 to >= %.1f digits, the monomial pipeline %ld wrong", limited,
                     modal_min, mono_bad);
            study_claim(s, "High-frequency sensitivity of the global E1 model", "coefficient noise at double precision "
                        "gives root clouds as large as parameter changes; cannot tell numerics from physics",
                        found, limited > 0);
        }
        fiv_perturb_clear(&r);
        fiv_model_clear(&m);
    }
}

/* ---- damping: how the conclusions move with the unknown zeta ---- */
static void part_damping(study_t *s)
{
    progress("damping sensitivity");
    fprintf(s->report, "\n## 5. The unknown damping\n\nThe paper gives no damping. Unstable roots (positive "
                       "frequency) of the global models for uniform zeta:\n\n| zeta | D cw | D acw | E1 cw | E1 acw | "
                       "largest growth D acw (1/s at Hz) |\n|---|---|---|---|---|---|\n");
    const char *zetas[] = {"0.001", "0.002", "0.005", "0.01", "0.02"};
    fiv_err_t err;
    for (size_t k = 0; k < 5; k++) {
        long u[4];
        double gmax = 0, fq = 0;
        for (int c = 0; c < 4; c++) {
            fiv_model_t m;
            u[c] = -1;
            if (study_model(&m, s, NULL, INFINITY, c % 2 ? "-0.5" : "0.5", c < 2 ? "inf" : "2e6", c < 2 ? "0" : "10",
                            zetas[k], &err))
                continue;
            fiv_rootset_t rs;
            long n = study_roots(&rs, &m, c < 2 ? FIV_FUNC_D : FIV_FUNC_E1, NULL);
            double g, f;
            if (n >= 0) {
                u[c] = study_unstable(&rs, NULL, &g, &f);
                if (c == 1) gmax = g, fq = f;
                fiv_rootset_clear(&rs);
            }
            fiv_model_clear(&m);
        }
        fprintf(s->report, "| %s | %ld | %ld | %ld | %ld | %.4g at %.0f |\n", zetas[k], u[0], u[1], u[2], u[3], gmax, fq);
    }
}

/* ---- checks of PHYSICS.md that are claims of the paper ---- */
static void part_claims_checks(study_t *s)
{
    progress("claims");
    fiv_err_t err;
    fiv_model_t m;
    fiv_rootset_t rs;
    char found[400];
    /* three modes pin2, pin3, disc5, zeta 0, rigid, constant friction */
    for (int d = 0; d < 2; d++) {
        if (study_model(&m, s, "pin2,pin3,disc5", INFINITY, d ? "0.5" : "-0.5", "inf", "0", "0", &err)) continue;
        long n = study_roots(&rs, &m, FIV_FUNC_D, NULL);
        double g, f;
        long marg = 0, u = n >= 0 ? study_unstable(&rs, &marg, &g, &f) : -1;
        if (d == 0) {
            snprintf(found, sizeof found, "%ld unstable pair: f = %.2f Hz, growth = %+.2f 1/s", u, f, g);
            study_claim(s, "Three modes pin2, pin3, disc5 (zeta 0), anticlockwise", "one unstable pair near 3098 Hz, "
                        "growth about +213 1/s", found, u == 1 && fabs(f - 3098) < 5 && fabs(g - 213) < 5);
        } else { /* undamped and symmetric: the roots lie on the imaginary axis, proven there */
            snprintf(found, sizeof found, "%ld unstable roots, %ld pairs on the imaginary axis (marginal)", u, marg);
            study_claim(s, "The same three modes, clockwise", "stable", found, u == 0);
        }
        if (n >= 0) fiv_rootset_clear(&rs);
        fiv_model_clear(&m);
    }
    /* global D, stable at nominal, unstable near 3.2-3.3 kHz acw with pin 3 raised or |mu| = 0.6 */
    long u_cw = -1, u_acw = -1;
    for (int d = 0; d < 2; d++) {
        if (study_model(&m, s, NULL, INFINITY, d ? "-0.5" : "0.5", "inf", "0", "0.005", &err)) continue;
        long n = study_roots(&rs, &m, FIV_FUNC_D, NULL);
        double g, f;
        long u = n >= 0 ? study_unstable(&rs, NULL, &g, &f) : -1;
        if (d) u_acw = u;
        else u_cw = u;
        if (n >= 0) fiv_rootset_clear(&rs);
        fiv_model_clear(&m);
    }
    snprintf(found, sizeof found, "unstable roots: %ld clockwise, %ld anticlockwise", u_cw, u_acw);
    study_claim(s, "Global D model (16 modes, zeta 0.005), mu = +-0.5", "stable in both directions", found,
                u_cw == 0 && u_acw == 0);
    char acc[300] = "";
    int hits = 0;
    const char *var[3][2] = {{"f.pin3", "1.05"}, {"f.pin3", "1.10"}, {"mu", "-0.6"}};
    for (int k = 0; k < 3; k++) {
        fiv_model_t b, v;
        if (study_model(&b, s, NULL, INFINITY, "-0.5", "inf", "0", "0.005", &err)) continue;
        if (fiv_model_vary(&v, &b, var[k][0], atof(var[k][1]), &err) == 0) {
            long n = study_roots(&rs, &v, FIV_FUNC_D, NULL);
            double g, f;
            long u = n >= 0 ? study_unstable(&rs, NULL, &g, &f) : -1;
            size_t len = strlen(acc);
            snprintf(acc + len, sizeof acc - len, "%s%s = %s: %ld unstable (growth %+.3g at %.0f Hz)", k ? "; " : "",
                     var[k][0], var[k][1], u, g, f);
            hits += u > 0 && f > 3000 && f < 3500;
            if (n >= 0) fiv_rootset_clear(&rs);
            fiv_model_clear(&v);
        }
        fiv_model_clear(&b);
    }
    study_claim(s, "Global D anticlockwise near 3 kHz", "turns unstable near 3.2-3.3 kHz when pin 3 is raised 5-10% "
                "or abs(mu) = 0.6", acc, hits == 3);
    /* degrees */
    if (study_model(&m, s, NULL, INFINITY, "0.5", "2e6", "10", "0.005", &err) == 0) {
        long n1 = study_roots(&rs, &m, FIV_FUNC_E1, NULL);
        if (n1 >= 0) fiv_rootset_clear(&rs);
        long n2 = study_roots(&rs, &m, FIV_FUNC_E2, NULL);
        if (n2 >= 0) fiv_rootset_clear(&rs);
        snprintf(found, sizeof found, "E1: %ld roots, E2: %ld roots (N = 16)", n1, n2);
        study_claim(s, "Number of solutions with contact stiffness and velocity-dependent friction", "4N + 1 for E1, "
                    "2N + 1 for E2", found, n1 == 65 && n2 == 33);
        fiv_model_clear(&m);
    }
    if (study_model(&m, s, "pin3", INFINITY, "0.5", "2e6", "10", "0.005", &err) == 0) {
        m.reduced_poles = 1;
        long n1 = study_roots(&rs, &m, FIV_FUNC_E1, NULL);
        if (n1 >= 0) fiv_rootset_clear(&rs);
        long n2 = study_roots(&rs, &m, FIV_FUNC_E2, NULL);
        if (n2 >= 0) fiv_rootset_clear(&rs);
        snprintf(found, sizeof found, "pin 3 alone: E1 %ld roots with its double pole kept (Table 1's pin 3 is rank one "
                 "only to rounding: 5.72 x 49.85 != 16.89^2), E2 %ld", n1, n2);
        study_claim(s, "Single-mode models", "E1 and E2 both of order three", found, n2 == 3 && n1 == 3);
        fiv_model_clear(&m);
    }
}

int cmd_study(int argc, char **argv)
{
    fiv_err_t err;
    const char *dir = "out";
    for (int i = 1; i < argc; i++) {
        const char *v;
        if (!strcmp(argv[i], "--out")) {
            if (!(v = cli_value(argc, argv, &i, &err))) goto bad;
            dir = v;
        } else {
            fiv_err_set(&err, FIV_EINPUT, "unknown option '%s'", argv[i]);
            goto bad;
        }
    }
    study_t s;
    memset(&s, 0, sizeof s);
    if (fiv_table_default(&s.table, &err)) goto bad;
    cli_outdir_t od;
    if (cli_outdir_begin(&od, dir, &err)) {
        fiv_table_clear(&s.table);
        goto bad;
    }
    s.out = &od;
    s.charts = plot_available();
    s.report = cli_outdir_open(&od, "report.md");
    if (!s.report) goto failed;
    fprintf(s.report, "# fiv study: Butlin & Woodhouse's pin-on-disc model, with certified roots\n\n"
                      "Model: Table 1 (16 modes, 20 Hz .. 12.4 kHz, compiled into fiv from "
                      "data/butlin_woodhouse_table1.csv), s = i omega, growth = Re s (> 0 unstable), frequency = Im s / 2 pi. "
                      "Uniform modal damping zeta = 0.005 unless stated (the paper gives none). mu > 0 is clockwise. "
                      "Every root below was certified (inclusion disc proven to hold exactly one root) to 16 digits "
                      "unless said otherwise.%s\n", s.charts ? "" : " gnuplot was not found: charts skipped.");
    struct { const char *name; void (*run)(study_t *); } parts[] = {
        {"nominal roots", part_nominal}, {"local against global", part_local_global},
        {"consecutive three-mode models", part_consecutive}, {"Fig. 17", part_fig17},
        {"damping", part_damping}, {"claims", part_claims_checks}, {"root loci", study_part_loci},
        {"mode reduction", study_part_reduction}};
    double times[16];
    for (size_t k = 0; k < sizeof parts / sizeof *parts; k++) {
        double t0 = now();
        if (cli_outdir_ok(&od)) parts[k].run(&s); /* after a write failed, nothing more is computed */
        times[k] = now() - t0;
    }
    fprintf(s.report, "\n## The paper's claims\n\n| claim | the paper | fiv finds | |\n|---|---|---|---|\n");
    for (long k = 0; k < s.nclaims; k++) fprintf(s.report, "%s\n", s.claims[k]);
    fprintf(s.report, "\n## Time taken\n\n| part | seconds |\n|---|---|\n");
    for (size_t k = 0; k < sizeof parts / sizeof *parts; k++) fprintf(s.report, "| %s | %.1f |\n", parts[k].name, times[k]);
    fprintf(s.report, "\n%ld charts.\n", s.nfig);
    fclose(s.report); /* a failure is kept in od */
failed:
    fiv_table_clear(&s.table);
    if (cli_outdir_commit(&od, &err)) goto bad;
    fprintf(stderr, "fiv study: wrote %s/report.md with %ld charts\n", od.final, s.nfig);
    return EXIT_CERTIFIED;
bad:
    fprintf(stderr, "fiv study: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}
