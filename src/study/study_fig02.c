/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's Fig. 2: the nominal roots of the two modelling assumptions, certified. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_util.h"

typedef struct {
    fiv_rootset_t rs;
    long n, uncertified, unstable, marginal;
    double gmax, fmax_g;
    int ok;
} nominal_t;

static void solve_nominal(nominal_t *r, study_t *s, double fmax, double mu, const char *kn, const char *eps,
                          fiv_func_t f)
{
    memset(r, 0, sizeof *r);
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, NULL, fmax, mu, kn, eps, &err)) return;
    r->n = study_roots(&r->rs, &m, f, &r->uncertified);
    fiv_model_clear(&m);
    if (r->n < 0) return;
    r->ok = 1;
    r->unstable = study_unstable(&r->rs, &r->marginal, &r->gmax, &r->fmax_g);
}

/* Median over the positive-frequency roots of a of the relative distance to the nearest root of b. */
static double median_move(const fiv_rootset_t *a, const fiv_rootset_t *b)
{
    double d[512];
    long n = 0;
    for (long i = 0; i < a->n && n < 512; i++) {
        if (cimag(a->z[i]) <= 0) continue;
        double best = INFINITY;
        for (long j = 0; j < b->n; j++) best = fmin(best, cabs(a->z[i] - b->z[j]));
        d[n++] = best / cabs(a->z[i]);
    }
    return fiv_median(d, n);
}

void study_part_nominal(study_t *s)
{
    study_progress("nominal roots (Fig. 2)");
    double fmax = 5000;
    if (s->table.n == 0 || s->table.modes[0].f_hz.d > fmax) fmax = INFINITY;
    fprintf(s->report, "\n<a id=\"nominal\"></a>\n\n## 1. Nominal roots of the two modelling assumptions (Fig. 2)\n\n"
                       "Modes below %s, as the paper's Fig. 2: (a) rigid contact and constant friction (p_D); (b) kn = kt "
                       "= %s N/m and epsN0 = %s N s/m (p_E1 and p_E2). Every root certified to 16 digits; stability "
                       "read from each disc.\n\n", isinf(fmax) ? "any frequency" : "5 kHz", s->kn, s->eps);
    nominal_t r[3][2];
    const char *names[3] = {"D", "E1", "E2"};
    fiv_func_t fs[3] = {FIV_FUNC_D, FIV_FUNC_E1, FIV_FUNC_E2};
    for (int c = 0; c < 3; c++)
        for (int d = 0; d < 2; d++) {
            solve_nominal(&r[c][d], s, fmax, d ? -s->mu : s->mu, c ? s->kn : "inf", c ? s->eps : "0", fs[c]);
            if (!r[c][d].ok) continue;
            char ga[64];
            fprintf(s->report, "- p_%s %s: %ld roots (%ld not certified), %ld proven unstable, %ld marginal "
                               "(largest growth: %s)\n", names[c], d ? "anticlockwise" : "clockwise", r[c][d].n,
                    r[c][d].uncertified, r[c][d].unstable, r[c][d].marginal,
                    study_growth_at(ga, sizeof ga, r[c][d].gmax, r[c][d].fmax_g));
            char name[64];
            snprintf(name, sizeof name, "fig02_%s_%s_roots.csv", names[c], d ? "acw" : "cw");
            study_write_roots(s, name, &r[c][d].rs);
        }
    fiv_model_t m;
    fiv_err_t err;
    double complex *poles = NULL;
    long np = 0;
    if (study_model(&m, s, NULL, fmax, s->mu, "inf", "0", &err) == 0) {
        np = study_poles(&poles, &m);
        fiv_model_clear(&m);
        long up = 0; /* the upper half-plane: the conjugates carry nothing new */
        for (long i = 0; i < np; i++)
            if (cimag(poles[i]) >= 0) poles[up++] = poles[i];
        np = up;
        if (np > 0) study_write_points(s, "fig02_poles.csv", poles, np);
    }
    /* the two panels */
    for (int panel = 0; panel < 2 && cli_outdir_ok(s->out); panel++) {
        study_pts_t pts[5];
        int np_sets = 0;
        plot_series_t ser[5];
        char csv[4][64], lab[4][64];
        int ns = 0;
        for (int c = panel ? 1 : 0; c <= (panel ? 2 : 0); c++)
            for (int d = 0; d < 2; d++) {
                if (!r[c][d].ok) continue;
                study_pts_of(&pts[np_sets++], r[c][d].rs.z, r[c][d].rs.n);
                snprintf(csv[ns], sizeof csv[0], "fig02_%s_%s_roots.csv", names[c], d ? "acw" : "cw");
                snprintf(lab[ns], sizeof lab[0], "p_%s %s", names[c], d ? "anticlockwise" : "clockwise");
                static const char *styles[4] = {"points pt 2 ps 1.2 lc rgb '#d02020'", "points pt 1 ps 1.2 lc rgb '#3060c0'",
                                                "points pt 4 ps 1.0 lc rgb '#e08000'", "points pt 12 ps 1.0 lc rgb '#20a040'"};
                ser[ns] = (plot_series_t){csv[ns], "($1 >= 0 ? $1 : 1/0):2", styles[ns], lab[ns]}; /* upper half */
                ns++;
            }
        if (np > 0) ser[ns++] = (plot_series_t){"fig02_poles.csv", "1:2", "points pt 6 ps 1.6 lc rgb '#808080'",
                                                "uncoupled poles"};
        study_range_t rg;
        study_range(&rg, pts, np_sets, 0, isinf(fmax) ? s->table.modes[s->table.n - 1].f_hz.d * 1.1 : fmax, 1);
        char title[400];
        snprintf(title, sizeof title, panel ? "Fig. 2b: roots of p_E1 and p_E2, kn = kt = %s N/m, epsN0 = %s N s/m"
                                            : "Fig. 2a: roots of p_D, rigid contact, constant friction%s",
                 panel ? s->kn : "", s->eps);
        plot_t p = {.out = s->out, .name = panel ? "fig02b" : "fig02a", .title = title,
                    .xlabel = "frequency Im s / 2 pi (Hz)", .ylabel = "growth rate Re s (1/s)"};
        study_figure(s, &p, ser, ns, title, &rg);
        for (int k = 0; k < np_sets; k++) study_pts_free(&pts[k]);
    }
    free(poles);
    /* the paper: the extra ingredients have a significant effect */
    if (r[0][0].ok && r[1][0].ok && r[0][0].n > 0) {
        double mv = median_move(&r[0][0].rs, &r[1][0].rs);
        char found[400];
        snprintf(found, sizeof found, "p_D's roots (clockwise) move by a median %.2g %% to the nearest root of p_E1 (a "
                 "significant effect here: more than 1 %%); p_E1 has %ld roots where p_D has %ld; proven unstable: %ld (D), %ld (E1), %ld (E2)", 100 * mv, r[1][0].n,
                 r[0][0].n, r[0][0].unstable, r[1][0].unstable, r[2][0].ok ? r[2][0].unstable : -1);
        fprintf(s->report, "\n**Verdict (Fig. 2):** %s. The paper (section 3): \"the inclusion of these extra model "
                           "ingredients has a significant effect\".\n", found);
        study_claim(s, "Fig. 2: contact stiffness and velocity-dependent friction change the nominal roots",
                    "section 3: \"the inclusion of these extra model ingredients has a significant effect which needs to "
                    "be understood\"", found, fiv_claim_of_checks(mv > 0.01, 1));
    }
    for (int c = 0; c < 3; c++)
        for (int d = 0; d < 2; d++)
            if (r[c][d].ok) fiv_rootset_clear(&r[c][d].rs);
}
