/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, section 5b: the paper's double pipeline rebuilt (double_pipeline.h) and run on the cases of
 * Fig. 17 and Fig. 21b; which of its roots are wrong against the certified roots of the exact model,
 * whether it reports the instabilities the paper saw near 11.5 kHz, and for each what the exact model
 * says and under which damping. Also the damping over which the 3 kHz anticlockwise instability holds. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_util.h"

typedef struct {
    const char *name, *kn;
    double mu;
    int damping; /* run the boundary call (Fig. 17's model has it in section 5 already) */
    const char *zeta; /* the damping of this run (NULL: the study's) */
} pipeline_case_t;

/* What the boundary call says of the root nearest f_hz (certified stability now: unstable_now): where
 * its stability changes in the damping range, or that it does not. */
static void damping_text(char *buf, size_t size, const study_crossings_t *zc, double f_hz, double hz_tol,
                         int unstable_now)
{
    long k = study_crossing_near(zc, f_hz);
    if (!zc->ok) snprintf(buf, size, "the damping range not computed");
    else if (k < 0 || fabs(fabs(cimag(zc->z[k])) / FIV_TWO_PI - f_hz) > hz_tol)
        snprintf(buf, size, "%s at every zeta in [%.3g, %g]", unstable_now ? "unstable" : "stable", zc->lo_used,
                 zc->hi_used);
    else
        snprintf(buf, size, "%s for zeta < %.4g, %s above (certified bracket %.6g..%.6g)",
                 zc->unstable_below[k] ? "unstable" : "stable", zc->hi[k], zc->unstable_below[k] ? "stable" : "unstable",
                 zc->lo[k], zc->hi[k]);
}

/* One case: the pipeline's roots against the certified ones: *wrong of them (-1 when not run), the
 * pipeline's unstable roots in 11-12 kHz, and what the exact model says there (exact115). */
static void one_case(study_t *s, const pipeline_case_t *c, long *wrong, long *unstable_115, long *false_115,
                     char *exact115, size_t size)
{
    *wrong = -1, *unstable_115 = *false_115 = 0, exact115[0] = 0;
    fiv_model_t m;
    fiv_err_t err;
    char saved[FIV_NUM_TEXT_MAX];
    snprintf(saved, sizeof saved, "%s", s->zeta);
    if (c->zeta) snprintf(s->zeta, sizeof s->zeta, "%s", c->zeta);
    int bad = study_model(&m, s, NULL, INFINITY, c->mu, c->kn, s->eps, &err);
    const char *zeta_text = c->zeta ? c->zeta : saved;
    snprintf(s->zeta, sizeof s->zeta, "%s", saved);
    if (bad) return;
    fiv_rootset_t rs;
    if (study_roots(&rs, &m, FIV_FUNC_E1, NULL) < 0) {
        fiv_model_clear(&m);
        return;
    }
    double *band = malloc(sizeof(double) * (size_t)(rs.n + 1));
    for (long i = 0; band && i < rs.n; i++) band[i] = study_band_hz(rs.z, rs.n, i);
    fiv_double_pipeline_t dp;
    if (!band || fiv_double_pipeline_run(&dp, &m, FIV_FUNC_E1, rs.z, rs.radius, band, rs.n, &err)) {
        fprintf(s->report, "\n%s: the double pipeline failed (%s).\n", c->name, band ? err.msg : "out of memory");
        free(band), fiv_rootset_clear(&rs), fiv_model_clear(&m);
        return;
    }
    study_crossings_t zc;
    memset(&zc, 0, sizeof zc);
    if (c->damping) study_zeta_crossings_of(&zc, &m, FIV_FUNC_E1);
    long upper = 0, wrong_up = 0, stab_wrong = 0;
    fprintf(s->report, "\n**%s** (p_E1, kn = kt = %s, epsN0 = %s, %s, zeta %s): %ld roots from the pipeline, %ld "
                       "certified.\n\n| frequency (Hz) | certified growth (1/s) | pipeline growth (1/s) | pipeline error "
                       "(1/s) | wrong because |\n|---|---|---|---|---|\n", c->name, c->kn, s->eps,
            c->mu > 0 ? "clockwise" : "anticlockwise", zeta_text, dp.n, rs.n);
    for (long i = 0; i < rs.n; i++) {
        if (cimag(rs.z[i]) < 0) continue;
        upper++;
        if (!dp.wrong[i]) continue;
        wrong_up++;
        double complex w = dp.z[dp.match[i]];
        int flips = (creal(w) > 0) != (creal(rs.z[i]) > 0);
        stab_wrong += flips;
        fprintf(s->report, "| %.2f | %.4g | %.4g | %.3g | %s |\n", cimag(rs.z[i]) / FIV_TWO_PI, creal(rs.z[i]), creal(w),
                dp.error[i], flips ? "the wrong stability" : "error large against the margin or the band");
    }
    *wrong = wrong_up;
    double best = -INFINITY, best_hz = NAN;
    for (long i = 0; i < rs.n; i++) { /* the pipeline's unstable roots near 11.5 kHz, and which are false */
        if (dp.match[i] < 0) continue;
        double complex w = dp.z[dp.match[i]];
        double f = cimag(w) / FIV_TWO_PI;
        if (f < 11000 || f > 12000 || !(creal(w) > 0)) continue;
        (*unstable_115)++;
        *false_115 += fiv_stability_d(creal(rs.z[i]), rs.radius[i]) != FIV_UNSTABLE;
    }
    for (long i = 0; i < rs.n; i++) {
        double f = cimag(rs.z[i]) / FIV_TWO_PI;
        if (f >= 11000 && f <= 12000 && creal(rs.z[i]) > best) best = creal(rs.z[i]), best_hz = f;
    }
    char dz[200] = "where its roots change stability with zeta: section 5's table";
    if (c->zeta) snprintf(dz, sizeof dz, "at zeta %s (over the damping: the run above)", c->zeta);
    if (c->damping) damping_text(dz, sizeof dz, &zc, best_hz, 5, best > 0);
    snprintf(exact115, size, "the exact model's least damped root in 11-12 kHz: %+.4g 1/s at %.2f Hz, %s", best,
             best_hz, dz);
    fprintf(s->report, "\n%ld of %ld roots (positive frequency) wrong by the rule of section 5 (%ld with the wrong "
                       "stability); the pipeline reports %ld unstable roots in 11-12 kHz (%ld of them stable in the exact "
                       "model); %s.\n", wrong_up, upper, stab_wrong, *unstable_115, *false_115, exact115);
    study_crossings_clear(&zc);
    fiv_double_pipeline_clear(&dp);
    free(band), fiv_rootset_clear(&rs), fiv_model_clear(&m);
}

/* The 3 kHz anticlockwise instability of the global p_D (Figs. 6-8's cloud): at its most unstable grid
 * point, the damping below which it holds. */
static void three_khz(study_t *s)
{
    if (!study_has_modes(s, "pin3")) return;
    fiv_grid_t g;
    study_grid(&g, s, -s->mu, "pin3", 1);
    const fiv_cloud_t *c = study_global_cloud(s, FIV_FUNC_D, -s->mu, "inf", "0", &g);
    if (!c) return;
    long at = -1;
    double best = 0, best_hz = NAN;
    for (long q = 0; q < c->points * c->n; q++) {
        double f = cimag(c->z[q]) / FIV_TWO_PI;
        if (f >= 2500 && f <= 4000 && fiv_stability_d(creal(c->z[q]), c->radius[q]) == FIV_UNSTABLE && creal(c->z[q]) > best)
            best = creal(c->z[q]), best_hz = f, at = q / c->n;
    }
    fiv_cloud_band_t b;
    fiv_cloud_band(&b, c, 2500, 4000);
    if (at < 0) {
        study_answer(s, STUDY_ANSWER_3K, "The 3 kHz anticlockwise instability (p_D, |mu| 0.4..0.6 x pin 3 +-10 %%): no "
                     "grid point unstable at zeta %s ([3](#local)).", s->zeta);
        return;
    }
    fiv_model_t m, next;
    fiv_err_t err;
    if (study_model(&m, s, NULL, INFINITY, -s->mu, "inf", "0", &err)) return;
    int ok = 1;
    for (long a = 0; ok && a < g.naxes; a++) {
        ok = fiv_model_vary(&next, &m, g.axis[a].name, c->value[at * g.naxes + a], &err) == FIV_OK;
        fiv_model_clear(&m);
        if (ok) m = next;
    }
    if (!ok) return;
    study_crossings_t zc;
    study_zeta_crossings_of(&zc, &m, FIV_FUNC_D);
    fiv_model_clear(&m);
    char dz[200];
    damping_text(dz, sizeof dz, &zc, best_hz, 50, 1);
    fprintf(s->report, "\n**The 3 kHz anticlockwise instability over the damping:** the global p_D (rigid, constant "
                       "friction) is proven unstable at %ld of %ld grid points of |mu| 0.4..0.6 x pin 3 +-10 %% at zeta %s; "
                       "at the most unstable one (%s = %.4g, %s = %.4g: %+.4g 1/s at %.0f Hz) the root is %s.\n",
            b.points_unstable, c->points, s->zeta, g.axis[0].name, c->value[at * g.naxes], g.axis[1].name,
            c->value[at * g.naxes + 1], best, best_hz, dz);
    study_answer(s, STUDY_ANSWER_3K, "The 3 kHz anticlockwise instability (p_D, rigid, as |mu| and pin 3 vary): proven at "
                 "%ld of %ld grid points at zeta %s, up to %+.4g 1/s at %.0f Hz; at that grid point (%s = %.4g, %s = %.4g) the "
                 "root is %s ([5b](#pipeline)).", b.points_unstable, c->points, s->zeta, best, best_hz, g.axis[0].name,
                 c->value[at * g.naxes], g.axis[1].name, c->value[at * g.naxes + 1], dz);
    study_crossings_clear(&zc);
}

void study_part_pipeline(study_t *s)
{
    study_progress("the double pipeline rebuilt");
    fprintf(s->report, "\n<a id=\"pipeline\"></a>\n\n## 5b. The paper's double pipeline, rebuilt\n\nAs closely as the "
                       "paper's text allows: the characteristic polynomial's coefficients expanded in double arithmetic "
                       "(every operation rounded to 53 bits), its roots as the eigenvalues of the companion matrix (GSL's "
                       "balanced QR), run on the cases of Fig. 17 and Fig. 21b and compared, root by root, with the "
                       "certified roots of the exact model (one-to-one, closest pairs first). A pipeline root is wrong "
                       "when its stability differs from its certified partner's, or its distance to the partner's disc "
                       "reaches %.0f %% of the margin |growth| or %.0f %% of the band (section 5's rule). The damping over "
                       "which each answer holds: the boundary call over zeta in [0, %g].\n",
            100 * FIV_ROOT_MARGIN_SHARE, 100 * FIV_ROOT_BAND_SHARE, STUDY_ZETA_MAX);
    const pipeline_case_t cases[3] = {{"Fig. 17", s->kn, s->mu, 0, NULL}, {"Fig. 21b", "inf", -s->mu, 1, NULL},
                                      {"Fig. 21b undamped", "inf", -s->mu, 0, "0"}};
    long wrong[3], u115[3], f115[3];
    char exact[3][300];
    for (int k = 0; k < 3; k++) one_case(s, &cases[k], &wrong[k], &u115[k], &f115[k], exact[k], sizeof exact[k]);
    snprintf(s->damping_115, sizeof s->damping_115, "%s", exact[1]);
    if (wrong[0] >= 0 && wrong[1] >= 0) {
        study_answer(s, STUDY_ANSWER_PIPELINE, "The paper's double pipeline, rebuilt (double expansion, companion "
                     "eigenvalues, zeta %s): %ld wrong roots on Fig. 17's case, %ld on Fig. 21b's ([5b](#pipeline)).",
                     s->zeta, wrong[0], wrong[1]);
        study_answer(s, STUDY_ANSWER_115, "The 11.5 kHz instability of Fig. 21b: the rebuilt double pipeline reports %ld "
                     "unstable roots in 11-12 kHz at zeta %s, %ld undamped (%ld of them stable in the exact model); %s "
                     "([5b](#pipeline)).", u115[1], s->zeta, u115[2], f115[2], exact[1]);
    }
    three_khz(s);
}
