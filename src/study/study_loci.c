/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's section 3: root loci in kn and epsN0 (Figs. 3-5), both directions, every step
 * certified, the limits checked, and where along the sweep a root is proven unstable. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli_files.h"
#include "fiv/locus.h"
#include "study_util.h"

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

/* Where along the sweep some root of positive frequency is proven unstable (growth > radius). */
typedef struct {
    long steps;              /* sweep values with an unstable root */
    double first, last;      /* their smallest and largest parameter value */
    double gmax, f_at, v_at; /* the largest growth, its frequency and parameter value */
    int at_end;              /* unstable at the sweep's last value */
} unstable_span_t;

static void unstable_span(unstable_span_t *u, const fiv_locus_t *l)
{
    memset(u, 0, sizeof *u);
    u->first = INFINITY, u->last = -INFINITY, u->gmax = -INFINITY;
    for (long k = 0; k < l->steps; k++) {
        int any = 0;
        for (long i = 0; i < l->n; i++) {
            double complex z = l->z[k * l->n + i];
            if (cimag(z) < 0 || fiv_stability_d(creal(z), l->radius[k * l->n + i]) != FIV_UNSTABLE) continue;
            any = 1;
            if (creal(z) > u->gmax) u->gmax = creal(z), u->f_at = cimag(z) / FIV_TWO_PI, u->v_at = l->value[k];
        }
        if (any) {
            u->steps++;
            u->first = fmin(u->first, l->value[k]), u->last = fmax(u->last, l->value[k]);
            if (k == l->steps - 1) u->at_end = 1;
        }
    }
}

static int file_exists(const study_t *s, const char *name)
{
    char path[4096];
    struct stat st;
    return cli_outdir_path(path, sizeof path, s->out, name) == 0 && stat(path, &st) == 0 && st.st_size > 0;
}

static void one_locus(study_t *s, const char *fig, const char *base, const char *what, double fmax, double mu,
                      const char *eps, fiv_func_t f, const char *sweep, const char *paper)
{
    fiv_err_t err;
    fiv_model_t m;
    if (study_model(&m, s, NULL, fmax, mu, s->kn, eps, &err)) return;
    fiv_sweep_t sw;
    fiv_locus_opts_t o;
    fiv_locus_opts_default(&o);
    fiv_locus_t l;
    char title[256];
    snprintf(title, sizeof title, "%s: root locus of %s, %s", fig, what, mu > 0 ? "clockwise" : "anticlockwise");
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
    fprintf(s->report, "\n### %s (%s)\n", fig, mu > 0 ? "clockwise" : "anticlockwise");
    snprintf(name, sizeof name, "%s_paths.csv", base);
    char caption[700];
    /* an epsN0 sweep's crosses are D's roots, as the paper's Fig. 5 ("both now correspond to epsN0 -> 0") */
    int eps_sweep = l.nrigid > 0;
    snprintf(caption, sizeof caption, "%s (frequency Im s / 2 pi in Hz across, growth Re s in 1/s up; circles: uncoupled "
             "poles, crosses: %s; modes below %.0f Hz)", title,
             eps_sweep ? "the roots of p_D at the same modes and contact (kn = kt as the sweep, epsN0 -> 0), as the "
                         "paper's crosses; small squares: the roots at the sweep's end, epsN0 = 1e4"
                       : "the roots at the sweep's end", fmax);
    study_embed(s, base, caption, drawn, name);
    char zoom[160];
    snprintf(zoom, sizeof zoom, "%s_zoom.png", base);
    if (drawn && file_exists(s, zoom))
        fprintf(s->report, "\nThe loci run far beyond the poles; the same chart zoomed on the poles and end points: "
                           "[%s](%s).\n", zoom, zoom);
    unstable_span_t u;
    unstable_span(&u, &l);
    long pass = 0;
    char checks[1200] = "";
    for (long k = 0; k < l.nchecks; k++) {
        char line[400];
        fiv_locus_check_describe(line, sizeof line, &l.checks[k]);
        pass += l.checks[k].pass;
        size_t n = strlen(checks);
        snprintf(checks + n, sizeof checks - n, "%s%s", k ? "; " : "", line);
    }
    fprintf(s->report, "\n%ld certified solves in %.1f s. Limit checks: %s.\n", l.solves, l.seconds, checks);
    if (u.steps)
        fprintf(s->report, "\n**Unstable along the sweep** (not in the paper's text): some root is proven unstable at %ld "
                           "of %ld sweep values, %s from %.3g to %.3g%s; the largest growth %+.4g 1/s at %.0f Hz (%s = "
                           "%.3g).\n", u.steps, l.steps, sw.name, u.first, u.last,
                u.at_end ? " (still at the sweep's end)" : "", u.gmax, u.f_at, sw.name, u.v_at);
    else
        fprintf(s->report, "\nNo root is proven unstable anywhere along the sweep (%ld values).\n", l.steps);
    fprintf(s->report, "\n**Verdict:** %ld of %ld limit checks pass; the paper (%s): %s.\n", pass, l.nchecks, paper,
            pass == l.nchecks && l.nchecks ? "reproduced" : "**not reproduced**");
    char claim[200], found[1600];
    snprintf(claim, sizeof claim, "%s limits (%s, %s)", fig, what, mu > 0 ? "clockwise" : "anticlockwise");
    snprintf(found, sizeof found, "%ld of %ld checks pass: %s", pass, l.nchecks, checks);
    study_claim(s, claim, paper, found, fiv_claim_of_checks(pass, l.nchecks));
    fiv_locus_clear(&l);
    fiv_model_clear(&m);
}

void study_part_loci(study_t *s)
{
    study_progress("root loci (Figs. 3-5)");
    fprintf(s->report, "\n<a id=\"loci\"></a>\n\n## 2. Root loci (Figs. 3-5, section 3)\n\nEach step starts from the previous roots and is "
                       "certified (16 digits); modes below 5 kHz, as the paper's Fig. 3; kt follows kn; the limits of "
                       "section 3 solved afresh at the extreme values and matched root by root.\n");
    for (int d = 0; d < 2 && cli_outdir_ok(s->out); d++) {
        double mu = d ? -s->mu : s->mu;
        const char *dn = d ? "acw" : "cw", *ab = d ? "b" : "a";
        char fig[32], base[64];
        snprintf(fig, sizeof fig, "Fig. 3%s", ab);
        snprintf(base, sizeof base, "fig03%s_locus_kn_%s", ab, dn);
        one_locus(s, fig, base, "p_D in kn (1e2..1e10 N/m)", 5000, mu, "0", FIV_FUNC_D, "kn=1e2:1e10",
                  "section 3 / Fig. 3: as kn goes from 0 to infinity the roots move from the uncoupled poles to the zeros "
                  "of D with 1/kn = 0, two vanishing along the asymptote of eq. 13; \"Numerical tests confirm each "
                  "expectation\"");
        snprintf(fig, sizeof fig, "Fig. 4%s", ab);
        snprintf(base, sizeof base, "fig04%s_locus_kn_E1_%s", ab, dn);
        one_locus(s, fig, base, "p_E1 in kn (1e2..1e10 N/m, epsN0 = 10)", 5000, mu, s->eps, FIV_FUNC_E1, "kn=1e2:1e10",
                  "section 3 / Fig. 4: kn -> 0 to the uncoupled poles (two segments from each) and a root at the origin; "
                  "kn -> infinity to the roots without contact stiffness, three roots vanishing");
        snprintf(fig, sizeof fig, "Fig. 5%s", ab);
        snprintf(base, sizeof base, "fig05%s_locus_eps_E1_%s", ab, dn);
        one_locus(s, fig, base, "p_E1 in epsN0 (1e-4..1e4 N s/m, kn = kt = 2e6)", 5000, mu, s->eps, FIV_FUNC_E1,
                  "epsN0=1e-4:1e4", "section 3 / Fig. 5: epsN0 -> 0: half the roots to the zeros of D, half to the "
                  "uncoupled poles, one to infinity; epsN0 -> infinity: the zeros of s det(G + H) (eq. 14)");
    }
}

/* The same locus for the parts beyond the paper's figures (study_parts.h). */
void study_locus(study_t *s, const char *fig, const char *base, const char *what, double fmax, double mu,
                 const char *eps, fiv_func_t f, const char *sweep, const char *paper)
{
    one_locus(s, fig, base, what, fmax, mu, eps, f, sweep, paper);
}
