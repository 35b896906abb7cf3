/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's Fig. 17 and its central question, root by root: the global p_E1's coefficients
 * perturbed at the limit of double precision against the paper's parameter perturbations, every
 * perturbed polynomial solved to certified accuracy, so numerical and physical sensitivity come apart. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"
#include "fiv/perturb.h"
#include "study_util.h"

static int perturb(fiv_perturb_t *r, const fiv_model_t *m, double noise, long trials, const char *mode, double mu,
                   fiv_err_t *err)
{
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    o.noise = noise;
    o.trials = trials;
    o.samples = 11;
    if (mode) {
        strcpy(o.vary[0].name, "mu");
        o.vary[0].lo = mu > 0 ? 0.8 * mu : 1.2 * mu;
        o.vary[0].hi = mu > 0 ? 1.2 * mu : 0.8 * mu;
        o.nvary = 1;
        if (mode[0]) {
            snprintf(o.vary[1].name, sizeof o.vary[1].name, "f.%s", mode);
            o.vary[1].lo = 0.9, o.vary[1].hi = 1.1;
            o.nvary = 2;
        }
    }
    return fiv_perturb_run(r, m, FIV_FUNC_E1, &o, err);
}

static int write_clouds(const study_t *s, const char *name, const fiv_perturb_t *r, int k)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return -1;
    fputs("freq_hz,growth\n", f);
    for (long t = 0; t < r->members[k]; t++)
        for (long i = 0; i < r->n; i++) {
            double complex z = r->cloud[k][t * r->n + i];
            if (cimag(z) >= 0) fprintf(f, "%.10g,%.10g\n", cimag(z) / FIV_TWO_PI, creal(z));
        }
    return fclose(f);
}

/* The Fig. 16 clouds' points of positive frequency, as Fig. 17's blue cloud. */
static int write_fig16_points(study_t *s, const char *name)
{
    const fiv_cloud_t *c[FIV_MODES_MAX];
    long nc = study_fig16_clouds(s, c, FIV_MODES_MAX);
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return -1;
    fputs("freq_hz,growth\n", f);
    for (long q = 0; q < nc; q++)
        for (long k = 0; k < c[q]->points * c[q]->n; k++)
            if (cimag(c[q]->z[k]) >= 0) fprintf(f, "%.10g,%.10g\n", cimag(c[q]->z[k]) / FIV_TWO_PI, creal(c[q]->z[k]));
    return fclose(f);
}

static void band_of(double *band, const double complex *z, long n)
{
    for (long i = 0; i < n; i++) band[i] = study_band_hz(z, n, i);
}

static void chart(study_t *s, const fiv_perturb_t *r, const char *rf)
{
    study_pts_t pts[2];
    for (int k = 0; k < 2; k++) study_pts_of(&pts[k], r->cloud[k], r->members[k] * r->n);
    study_range_t rg;
    study_range(&rg, pts, 1, 0, s->table.modes[s->table.n - 1].f_hz.d * 1.1, 1);
    for (int k = 0; k < 2; k++) study_pts_free(&pts[k]);
    char caption[400];
    snprintf(caption, sizeof caption, "Fig. 17: p_E1 clockwise, coefficients x (1 + delta), |delta| <= 2^-53, 100 times "
             "(red) against the paper's Fig. 16 parameter clouds (blue: each consecutive triple's first disc mode over "
             "+-10 %%); circles: the certified nominal roots");
    plot_t p = {.out = s->out, .name = "fig17", .title = "Fig. 17: 2^-53 coefficient noise (red) against Fig. 16's parameter clouds (blue), p_E1 clockwise",
                .xlabel = "frequency Im s / 2 pi (Hz)", .ylabel = "growth rate Re s (1/s)"};
    plot_series_t ser[3] = {{"fig17_physical.csv", "1:2", "points pt 7 ps 0.4 lc rgb '#3060c0'", "Fig. 16 clouds"},
                            {"fig17_numerical.csv", "1:2", "points pt 7 ps 0.4 lc rgb '#d02020'", "numerical (2^-53)"},
                            {rf, "1:2", "points pt 6 ps 1.3 lc rgb 'black'", "nominal (certified)"}};
    study_figure(s, &p, ser, 3, caption, &rg);
}

/* The counts the verdict and the claims read from the rows. */
typedef struct {
    long count[FIV_ROOT_ROBUST + 1], above, above_alike, above_blurred, fo_alike, fo_n, big_exceeds, small_exceeds;
    double worst_err, worst_err_hz, worst_err_digits, kmax, kmodal_max, grow_median, fo_median;
    char blurred[1200];
} tally_t;

static void tally(tally_t *t, const study_central_t *cq, const fiv_perturb_t *r, const fiv_perturb_t *big)
{
    memset(t, 0, sizeof *t);
    double *fo = malloc(sizeof(double) * (size_t)(cq->n + 1)), *gr = malloc(sizeof(double) * (size_t)(cq->n + 1));
    long ngr = 0;
    for (long q = 0; q < cq->n; q++) {
        const study_central_row_t *w = &cq->row[q];
        long i = w->i;
        double hz = cimag(w->z) / FIV_TWO_PI;
        t->count[w->verdict]++;
        t->kmax = fmax(t->kmax, w->kappa), t->kmodal_max = fmax(t->kmodal_max, w->kappa_modal);
        if (w->verdict == FIV_ROOT_BLURRED) {
            size_t l = strlen(t->blurred);
            snprintf(t->blurred + l, sizeof t->blurred - l, "%s%.0f", l ? ", " : "", hz);
        }
        if (w->facts.pipeline > t->worst_err)
            t->worst_err = w->facts.pipeline, t->worst_err_hz = hz, t->worst_err_digits = log10(cabs(w->z) / w->facts.pipeline);
        if (hz > 8000) { /* the paper's "Above this frequency" */
            t->above++;
            t->above_alike += w->facts.numerical >= FIV_PERTURB_RESOLVED * w->facts.physical;
            t->above_blurred += w->verdict == FIV_ROOT_BLURRED;
        }
        if (fo && r->pred_physical[i] > 0) {
            double qq = r->pred_numerical[i] / r->pred_physical[i];
            fo[t->fo_n++] = qq, t->fo_alike += qq >= 0.1 && qq <= 10;
        }
        if (big && gr) {
            t->small_exceeds += w->facts.numerical >= w->facts.physical;
            t->big_exceeds += big->spread[FIV_CLOUD_NUMERICAL][i] >= w->facts.physical;
            if (w->facts.numerical > 0) gr[ngr++] = big->spread[FIV_CLOUD_NUMERICAL][i] / w->facts.numerical;
        }
    }
    t->fo_median = fo ? fiv_median(fo, t->fo_n) : NAN;
    t->grow_median = gr ? fiv_median(gr, ngr) : NAN;
    free(fo), free(gr);
}

static void claims(study_t *s, const tally_t *t, long phys, int have_big, const char *mode)
{
    char found[1400];
    snprintf(found, sizeof found, "above 8 kHz, %ld of %ld roots have a 2^-53 cloud at least %.0f %% of the Fig. 16 "
             "parameter cloud (rule: a share of %.0f %% reproduces, %.0f %% partly)", t->above_alike, t->above,
             100 * FIV_PERTURB_RESOLVED, 100 * FIV_CLAIM_SHARE_REPRODUCED, 100 * FIV_CLAIM_SHARE_PARTLY);
    study_claim(s, "Fig. 17: coefficient noise at double precision moves the high-frequency roots as much as the "
                "parameter changes of Fig. 16", "section 5: \"the very small polynomial perturbations should have an "
                "effect on the predictions that is similar in magnitude to much larger parameter perturbations\"", found,
                fiv_claim_of_share(t->above_alike, t->above));
    snprintf(found, sizeof found, "above 8 kHz, %ld of %ld certified roots are blurred by double precision (verdict "
             "rule of section 5); the modal form's condition numbers are at most %.3g against %.2e for the "
             "coefficients", t->above_blurred, t->above, t->kmodal_max, t->kmax);
    study_claim(s, "Fig. 17: the high-frequency uncertainty is numerical", "section 5: \"One possibility is that this "
                "uncertainty is a purely numerical artefact\"", found, fiv_claim_of_share(t->above_blurred, t->above));
    if (have_big) {
        snprintf(found, sizeof found, "64 times larger noise (2^-47, 30 trials) makes the noise clouds a median %.3g times "
                 "larger; roots whose noise cloud reaches the Fig. 16 cloud: %ld of %ld at 2^-53, %ld at 2^-47 (two "
                 "checks: the clouds grow at least 8 times, more roots reach the parameter cloud)",
                 t->grow_median, t->small_exceeds, phys, t->big_exceeds);
        study_claim(s, "Fig. 17: larger coefficient noise, larger spread", "section 5: \"increasing the amplitude of the "
                    "random coefficient perturbations significantly increased the resulting uncertainties beyond that of "
                    "the parametric uncertainties\"", found,
                    fiv_claim_of_checks((t->grow_median > 8) + (t->big_exceeds > t->small_exceeds), 2));
    }
    snprintf(found, sizeof found, "for %ld of the %ld roots the first-order predictions kappa 2^-53 |s| (coefficients) "
             "and sum |ds/dtheta| dtheta (mu%s) are within a factor of 10 of each other; median ratio %.3g",
             t->fo_alike, t->fo_n, mode[0] ? ", pin 3" : "", t->fo_median);
    study_claim(s, "Fig. 17: first-order analysis gives similar magnitudes for both perturbation types", "section 5: \"A "
                "first-order perturbation analysis ... also results in prediction uncertainties of a similar order of "
                "magnitude for both perturbation types\"", found, fiv_claim_of_share(t->fo_alike, t->fo_n));
}

void study_part_numerics(study_t *s)
{
    study_progress("Fig. 17: coefficient noise against parameter variation");
    const char *mode = study_has_modes(s, "pin3") ? "pin3" : "";
    fprintf(s->report, "\n<a id=\"central\"></a>\n\n## 5. Numerics or physics? (Fig. 17, section 5) and the central question root by root\n\n"
                       "The global p_E1 (kn = kt = %s N/m, epsN0 = %s N s/m, clockwise: the paper shows clockwise only): "
                       "every coefficient of the exact polynomial multiplied by (1 + delta), |delta| <= 2^-53, 100 times, "
                       "each perturbed polynomial solved to certified accuracy (red), against the paper's own Fig. 16 "
                       "parameter clouds (blue: each consecutive triple's first disc mode over +-10 %%, section 4). The "
                       "paper's double pipeline rebuilt (coefficients expanded in double, roots as companion-matrix "
                       "eigenvalues: section 5b) gives each root's double pipeline error.\n", s->kn, s->eps);
    fiv_model_t m;
    fiv_err_t err;
    if (study_model(&m, s, NULL, INFINITY, s->mu, s->kn, s->eps, &err)) return;
    fiv_perturb_t r, big;
    double t0 = study_now();
    if (perturb(&r, &m, 0x1p-53, 100, mode, s->mu, &err)) {
        fprintf(s->report, "\n*The perturbation run failed: %s.*\n", err.msg);
        fiv_model_clear(&m);
        return;
    }
    int have_big = perturb(&big, &m, 0x1p-47, 30, NULL, s->mu, &err) == 0;
    double *band = malloc(sizeof(double) * (size_t)(r.n + 1));
    fiv_double_pipeline_t dp;
    int have_dp = band != NULL;
    if (band) band_of(band, r.nominal, r.n);
    if (have_dp && fiv_double_pipeline_run(&dp, &m, FIV_FUNC_E1, r.nominal, r.nominal_radius, band, r.n, &err)) {
        fprintf(s->report, "\n*The double pipeline failed: %s.*\n", err.msg);
        have_dp = 0;
    }
    study_crossings_t zc;
    study_zeta_crossings(s, &zc, FIV_FUNC_E1, s->mu, s->kn, s->eps);
    double secs = study_now() - t0;
    write_clouds(s, "fig17_numerical.csv", &r, FIV_CLOUD_NUMERICAL);
    write_fig16_points(s, "fig17_physical.csv");
    study_central_t cq;
    const char *rf = "central_question.csv";
    if (study_central_rows(s, &cq, &m, &r, have_dp ? &dp : NULL, &zc)) cli_outdir_fail(s->out, rf, ENOMEM);
    else study_central_write(s, &cq, rf);
    fprintf(s->report, "\nData: [%s](%s) (%.1f s for the runs).\n", rf, rf, secs);
    chart(s, &r, rf);
    tally_t t;
    tally(&t, &cq, &r, have_big ? &big : NULL);
    fprintf(s->report, "\n**Verdict (Fig. 17 and the central question):** of %ld physical roots (conjugates once), every "
                       "one a certified root of the exact model: %ld %s, %ld %s (at %s Hz), %ld %s, %ld %s, %ld %s. No "
                       "2^-53 trial changes a root's certified stability%s. The double pipeline's worst error: %.3g 1/s at "
                       "%.0f Hz (%.1f correct digits); the modal form's condition numbers are at most %.3g, against %.2e "
                       "for the coefficients: what is numerical is the expanded double polynomial's error, not the "
                       "roots.\n",
            cq.n, t.count[FIV_ROOT_POLE_FACTOR], fiv_root_verdict_name(FIV_ROOT_POLE_FACTOR), t.count[FIV_ROOT_BLURRED],
            fiv_root_verdict_name(FIV_ROOT_BLURRED), t.blurred[0] ? t.blurred : "none", t.count[FIV_ROOT_FLIPS],
            fiv_root_verdict_name(FIV_ROOT_FLIPS), t.count[FIV_ROOT_PHYSICAL], fiv_root_verdict_name(FIV_ROOT_PHYSICAL),
            t.count[FIV_ROOT_ROBUST], fiv_root_verdict_name(FIV_ROOT_ROBUST),
            t.count[FIV_ROOT_FLIPS] ? " except those so marked" : "", t.worst_err, t.worst_err_hz, t.worst_err_digits,
            t.kmodal_max, t.kmax);
    if (zc.ok) { /* the verdicts above are at the study's zeta; the stability they rest on, over the damping */
        double top = 0;
        for (long k = 0; k < zc.n; k++) top = fmax(top, zc.hi[k]);
        fprintf(s->report, "\n**Over the damping (Fig. 17's model):** the verdicts above are at zeta = %s. Every root of "
                           "this p_E1 is stable for zeta in [%.4g, %g]; %ld roots turn unstable below (their brackets: the "
                           "zeta column; the lowest zeta judged is %.3g, where the undamped poles' discs meet the axis). "
                           "The margins |growth| grow with zeta, so at larger zeta fewer roots are blurred, at smaller more.\n",
                s->zeta, zc.n ? top : zc.lo_used, zc.hi_used, zc.n, zc.lo_used);
    }
    study_answer(s, STUDY_ANSWER_DOUBLE, "Double precision: of %ld roots of p_E1 (clockwise, zeta %s), %ld are blurred "
                 "by the double pipeline (worst %.3g 1/s at %.0f Hz, %.1f correct digits), %ld change stability under "
                 "2^-53 rounding; none is an artefact: every one is a certified root of the exact model ([5](#central)).",
                 cq.n, s->zeta, t.count[FIV_ROOT_BLURRED], t.worst_err, t.worst_err_hz, t.worst_err_digits,
                 t.count[FIV_ROOT_FLIPS]);
    claims(s, &t, cq.n, have_big, mode);
    study_central_clear(&cq);
    study_crossings_clear(&zc);
    if (have_dp) fiv_double_pipeline_clear(&dp);
    free(band);
    if (have_big) fiv_perturb_clear(&big);
    fiv_perturb_clear(&r);
    fiv_model_clear(&m);
}
