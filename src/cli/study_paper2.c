/* fiv study, second half: root loci (Figs. 3-5) and automatic mode reduction (Figs. 18-21). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_files.h"
#include "fiv/locus.h"
#include "fiv/reduce.h"
#include "fiv/stability.h"
#include "study_util.h"

#define TWO_PI 6.283185307179586476925286766559

/* Writes NAME in the folder with one of the library's writers (a failure is kept in the folder). */
#define WRITE(out, name, fn, obj)                                                                           \
    do {                                                                                                  \
        FILE *f_ = cli_outdir_open(out, name);                                                            \
        if (f_) fn(f_, obj), fclose(f_);                                                                  \
    } while (0)
/* The same with a writer that can run out of memory (it returns non-zero: the file is not all there). */
#define WRITE_CHECKED(out, name, fn, obj)                                                                   \
    do {                                                                                                  \
        FILE *f_ = cli_outdir_open(out, name);                                                            \
        if (f_ && fn(f_, obj)) cli_outdir_fail(out, name, ENOMEM);                                        \
        if (f_) fclose(f_);                                                                               \
    } while (0)

static void embed(study_t *s, const char *base, const char *caption, int drawn, const char *data)
{
    if (drawn) {
        s->nfig++;
        fprintf(s->report, "\n![%s](%s.png)\n\n*%s* ([SVG](%s.svg); data: [%s](%s))\n", caption, base, caption, base,
                data, data);
    } else {
        fprintf(s->report, "\n*%s*: chart skipped (gnuplot not available); data: [%s](%s)\n", caption, data, data);
    }
}

static void one_locus(study_t *s, const char *base, const char *title, const char *modes, double fmax, const char *mu,
                      const char *kn, const char *eps, fiv_func_t f, const char *sweep)
{
    fiv_err_t err;
    fiv_model_t m;
    if (study_model(&m, s, modes, fmax, mu, kn, eps, "0.005", &err)) return;
    fiv_sweep_t sw;
    fiv_locus_opts_t o;
    fiv_locus_opts_default(&o);
    fiv_locus_t l;
    if (fiv_sweep_parse(&sw, sweep, &err) || fiv_locus_run(&l, &m, f, &sw, &o, &err)) {
        fprintf(s->report, "\n*%s*: the sweep failed: %s\n", title, err.msg);
        fiv_model_clear(&m);
        return;
    }
    char name[128], gp[128];
    snprintf(name, sizeof name, "%s.csv", base);
    WRITE_CHECKED(s->out, name, fiv_locus_write_csv, &l);
    snprintf(name, sizeof name, "%s_paths.csv", base);
    WRITE(s->out, name, fiv_locus_write_paths, &l);
    snprintf(name, sizeof name, "%s_points.csv", base);
    WRITE(s->out, name, fiv_locus_write_points, &l);
    snprintf(name, sizeof name, "%s_checks.csv", base);
    WRITE(s->out, name, fiv_locus_write_checks, &l);
    snprintf(gp, sizeof gp, "%s.gp", base);
    FILE *g = cli_outdir_open(s->out, gp);
    int drawn = 0;
    if (g) { /* paths relative to the folder */
        fiv_locus_write_gnuplot(g, &l, fmax < 1e9 ? fmax : 13000, ".", base, title);
        drawn = !fclose(g) && s->charts && cli_gnuplot(s->out, gp, "fiv study");
    }
    snprintf(name, sizeof name, "%s_paths.csv", base);
    embed(s, base, title, drawn, name);
    fprintf(s->report, "\n%ld certified solves in %.1f s.", l.solves, l.seconds);
    for (long k = 0; k < l.nchecks; k++) {
        char line[400];
        fiv_locus_check_describe(line, sizeof line, &l.checks[k]);
        fprintf(s->report, " Check: %s.", line);
        char claim[160];
        snprintf(claim, sizeof claim, "Locus limit (%s, %s)", title, l.checks[k].what);
        study_claim(s, claim, "PHYSICS.md / paper section 3 limit", line, l.checks[k].pass);
    }
    fputs("\n", s->report);
    fiv_locus_clear(&l);
    fiv_model_clear(&m);
}

void study_part_loci(study_t *s)
{
    fprintf(stderr, "fiv study: root loci (Figs. 3-5)\n");
    fprintf(s->report, "\n## 6. Root loci (Figs. 3-5)\n\nEach step starts from the previous roots and is certified; "
                       "circles: uncoupled poles, crosses: the roots at the end of the sweep. Modes below 5 kHz, "
                       "as the paper's Fig. 3. kt follows kn.\n");
    one_locus(s, "fig03_locus_kn_cw", "Root locus of p_D in kn (1e2..1e10 N/m), clockwise", NULL, 5000, "0.5", "2e6", "0",
              FIV_FUNC_D, "kn=1e2:1e10");
    one_locus(s, "fig03_locus_kn_acw", "Root locus of p_D in kn (1e2..1e10 N/m), anticlockwise", NULL, 5000, "-0.5", "2e6",
              "0", FIV_FUNC_D, "kn=1e2:1e10");
    one_locus(s, "fig04_locus_kn_E1_cw", "Root locus of p_E1 in kn (1e2..1e10 N/m, epsN0 = 10), clockwise", NULL, 5000,
              "0.5", "2e6", "10", FIV_FUNC_E1, "kn=1e2:1e10");
    one_locus(s, "fig05_locus_eps_E1_cw", "Root locus of p_E1 in epsN0 (1e-4..1e4 N s/m, kn = kt = 2e6), clockwise",
              NULL, 5000, "0.5", "2e6", "10", FIV_FUNC_E1, "epsN0=1e-4:1e4");
}

/* The reduction at one frequency: the selection, and the local model against the global one. */
static void one_reduction(study_t *s, double f_hz, const char *mu, const char *paper_sel)
{
    fiv_err_t err;
    fiv_model_t g, local;
    if (study_model(&g, s, NULL, INFINITY, mu, "inf", "0", "0.005", &err)) return;
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    fiv_selection_t sel;
    if (fiv_reduce_select(&sel, &g, f_hz, &o, &err)) {
        fiv_model_clear(&g);
        return;
    }
    char names[256];
    fiv_selection_names(names, sizeof names, &sel, &g, FIV_ORDER_PAPER);
    const char *dir = atof(mu) > 0 ? "clockwise" : "anticlockwise";
    fprintf(s->report, "- %.0f Hz %s: `selected: %s`", f_hz, dir, names);
    char claim[128], found[300];
    snprintf(claim, sizeof claim, "Automatic reduction at %.0f Hz, %s (eq. 15, 21 samples over +-10%%)", f_hz, dir);
    snprintf(found, sizeof found, "selected: %s", names);
    study_claim(s, claim, paper_sel, found, strcmp(found, paper_sel) == 0);
    double lo, hi;
    fiv_selection_span(&lo, &hi, &sel, &g);
    fiv_compare_t c;
    if (fiv_selection_model(&local, &g, &sel, &err) == 0) {
        if (fiv_reduce_compare(&c, &g, &local, FIV_FUNC_D, lo, hi, 16, &err) == 0) {
            char name[96];
            snprintf(name, sizeof name, "reduce_%.0f_%s.csv", f_hz, atof(mu) > 0 ? "cw" : "acw");
            WRITE_CHECKED(s->out, name, fiv_compare_write, &c);
            long same = 0, in = 0;
            double worst = 0;
            for (long i = 0; i < c.local.n; i++) {
                if (c.local_nearest[i] < 0 || cimag(c.local.z[i]) <= 0) continue;
                long j = c.local_nearest[i];
                double complex zg = c.global.z[j];
                in++; /* the same stability, proven by both discs */
                same += fiv_stability_same(fiv_stability_d(creal(c.local.z[i]), c.local.radius[i]),
                                           fiv_stability_d(creal(zg), c.global.radius[j])) == 1;
                worst = fmax(worst, cabs(c.local.z[i] - zg) / cabs(zg));
            }
            fprintf(s->report, "; band of validity %.0f..%.0f Hz: %ld local roots there, %ld proven of the global root's "
                               "stability, worst relative distance to the nearest global root %.2e ([%s](%s))\n",
                    lo, hi, in, same, worst, name, name);
            fiv_compare_clear(&c);
        }
        fiv_model_clear(&local);
    }
    fiv_selection_clear(&sel);
    fiv_model_clear(&g);
}

static void scan_chart(study_t *s, const char *mu, const char *base, const char *title)
{
    fiv_err_t err;
    fiv_model_t g;
    if (study_model(&g, s, NULL, INFINITY, mu, "inf", "0", "0.005", &err)) return;
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    fiv_scan_t sc;
    if (fiv_reduce_scan(&sc, &g, 0, 15000, 25, &o, &err) == 0) {
        char name[128], gp[128];
        snprintf(name, sizeof name, "%s.csv", base);
        FILE *f = cli_outdir_open(s->out, name);
        if (f) fiv_scan_write_csv(f, &sc, &g), fclose(f);
        snprintf(name, sizeof name, "%s_marks.csv", base);
        f = cli_outdir_open(s->out, name);
        if (f) fiv_scan_write_marks(f, &sc, &g), fclose(f);
        snprintf(gp, sizeof gp, "%s.gp", base);
        f = cli_outdir_open(s->out, gp);
        int drawn = 0;
        if (f) { /* paths relative to the folder */
            fiv_scan_write_gnuplot(f, &sc, &g, ".", base, title);
            drawn = !fclose(f) && s->charts && cli_gnuplot(s->out, gp, "fiv study");
        }
        snprintf(name, sizeof name, "%s.csv", base);
        embed(s, base, title, drawn, name);
        fiv_scan_clear(&sc);
    }
    fiv_model_clear(&g);
}

void study_part_reduction(study_t *s)
{
    fprintf(stderr, "fiv study: automatic mode reduction (Figs. 18-21)\n");
    fprintf(s->report, "\n## 7. Automatic mode reduction (Figs. 18-21)\n\nSignificance S_D = |(a11 + mu a12) / "
                       "(w_n^2 - w_c^2)| (eq. 15) at 21 frequencies over w_c (1 +- 0.1), the top three at each, their "
                       "union; rigid contact, constant friction. The local model's certified roots against the global "
                       "model's inside the band of validity:\n\n");
    one_reduction(s, 3000, "-0.5", "selected: pin2,pin3,disc4,disc5");
    one_reduction(s, 3000, "0.5", "selected: pin3,disc4,disc5");
    one_reduction(s, 1000, "0.5", "selected: pin2,pin3,disc2,disc3");
    one_reduction(s, 11000, "0.5", "selected: pin3,pin4,disc8,disc10,disc11,disc12");
    scan_chart(s, "0.5", "fig20_scan_cw", "Selected modes against the frequency of interest, clockwise (Fig. 20a)");
    scan_chart(s, "-0.5", "fig20_scan_acw", "Selected modes against the frequency of interest, anticlockwise (Fig. 20b)");
}
