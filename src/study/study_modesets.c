/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the mode sets sections 4.1-4.2 discuss without a figure: a single-mode model for every
 * uncoupled mode (Fig. 9 for each mode, both directions), section 4.1's step-by-step additions to pin 3
 * and disc 4 (disc 5, then disc 3, disc 6) before pin 2 brings convergence, its minimal model pin 2,
 * pin 3, disc 3, disc 4, and the kn = 4e6 variants (pin 3 with disc 5; pin 2 added to pin 3, disc 4). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/verdict.h"
#include "study_parts.h"

#define GOODISH ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL) | (1u << FIV_LOCAL_ROUGH))
#define CLOSE ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL))
#define ANY 0xffu
#define NOT_CLOSE (ANY & ~CLOSE)

/* Band of a single-mode model: where its own roots go over the grid (a single mode with contact
 * stiffness moves far from its pole at low frequency: pin 1's 20 Hz root sits near 100 Hz), widened
 * by 2 %. */
static void own_band(double *lo, double *hi, const fiv_cloud_t *c)
{
    *lo = INFINITY, *hi = 0;
    for (long q = 0; q < c->points * c->n; q++)
        if (cimag(c->z[q]) > 0) *lo = fmin(*lo, cimag(c->z[q]) / FIV_TWO_PI), *hi = fmax(*hi, cimag(c->z[q]) / FIV_TWO_PI);
    *lo *= 0.98, *hi *= 1.02;
}

typedef struct {
    long modes, close, rough, unstable_global;
    double worst;      /* largest median distance over the modes */
    const char *worst_mode;
} singles_t;

/* Every mode alone against the global model (p_D, kn = kt = s->kn), its own frequency varied +-10 %. */
static void singles(study_t *s, double mu, const char *fig, const char *stem, singles_t *out)
{
    memset(out, 0, sizeof *out);
    study_discs_t glo = {0}, loc = {0};
    fprintf(s->report, "\n### %s: every mode alone, %s\n\n| mode | band (Hz) | verdict | median distance | global roots "
                       "without a partner | global unstable points |\n|---|---|---|---|---|---|\n",
            fig, mu > 0 ? "clockwise" : "anticlockwise");
    int failed = 0;
    for (size_t j = 0; j < s->table.n && !failed && cli_outdir_ok(s->out); j++) {
        const char *nm = s->table.modes[j].name;
        fiv_grid_t g;
        study_grid(&g, s, mu, nm, 0);
        const fiv_cloud_t *gc = study_global_cloud(s, FIV_FUNC_D, mu, s->kn, "0", &g);
        fiv_model_t m;
        fiv_err_t err;
        fiv_cloud_t lc;
        if (!gc || study_model(&m, s, nm, INFINITY, mu, s->kn, "0", &err)) { failed = 1; break; }
        int rc = fiv_cloud_run(&lc, &m, FIV_FUNC_D, &g, STUDY_CLOUD_DIGITS, &err);
        fiv_model_clear(&m);
        if (rc) { failed = 1; break; }
        double lo, hi;
        own_band(&lo, &hi, &lc);
        fiv_cloud_compare_t c;
        if (fiv_cloud_compare(&c, &lc, gc, lo, hi, STUDY_GOOD, &err) == 0) {
            fiv_local_verdict_t v = fiv_cloud_verdict(&c, STUDY_GOOD);
            fiv_cloud_band_t bg;
            fiv_cloud_band(&bg, gc, lo, hi);
            out->modes++;
            out->close += (CLOSE >> v) & 1, out->rough += v == FIV_LOCAL_ROUGH;
            out->unstable_global += bg.points_unstable;
            if (!(c.local_median <= out->worst)) out->worst = c.local_median, out->worst_mode = nm;
            fprintf(s->report, "| %s | %.0f-%.0f | %s | %.2g %% | %ld of %ld | %ld |\n", nm, lo, hi,
                    fiv_local_verdict_name(v), 100 * c.local_median, c.global_unpartnered, c.global_roots,
                    bg.points_unstable);
        }
        if (study_discs_add(&loc, &lc, lo, hi) || study_discs_add(&glo, gc, lo, hi)) failed = 1;
        fiv_cloud_clear(&lc);
    }
    if (!failed && out->modes) {
        char title[200], caption[600];
        snprintf(title, sizeof title, "%s: every single-mode model against the global model, %s", fig,
                 mu > 0 ? "clockwise" : "anticlockwise");
        snprintf(caption, sizeof caption, "%s (p_D, kn = kt = %s N/m, constant friction): each mode alone (dots), its own "
                 "frequency varied by +-10 %% (%ld values) with |mu| = %g, over the global model's roots (circles) on "
                 "the same values, each kept to the band its single-mode roots span; black triangles: proven unstable "
                 "(the paper's Fig. 9 shows pin 3 alone)", title, s->kn, s->samples, s->mu);
        study_discs_chart(s, stem, &glo, &loc, 0, s->table.modes[s->table.n - 1].f_hz.d * 1.1, title, caption,
                          "global", "single modes", STUDY_CLOUD_DIGITS);
    }
    study_discs_free(&glo), study_discs_free(&loc);
}

/* How far a cloud's roots in the band move over the grid, 1/s (0 when the band holds none). */
static double cloud_move(study_t *s, const char *modes, double mu, const char *kn, double lo, double hi)
{
    fiv_grid_t g;
    study_grid(&g, s, mu, "pin3", 1);
    if (!modes) {
        const fiv_cloud_t *gc = study_global_cloud(s, FIV_FUNC_D, mu, kn, "0", &g);
        return gc ? fiv_cloud_move(gc, gc->points / 2, lo, hi) : NAN;
    }
    fiv_model_t m;
    fiv_err_t err;
    fiv_cloud_t c;
    if (study_model(&m, s, modes, INFINITY, mu, kn, "0", &err)) return NAN;
    int rc = fiv_cloud_run(&c, &m, FIV_FUNC_D, &g, STUDY_CLOUD_DIGITS, &err);
    fiv_model_clear(&m);
    if (rc) return NAN;
    double move = fiv_cloud_move(&c, c.points / 2, lo, hi);
    fiv_cloud_clear(&c);
    return move;
}

/* Section 4.1: pin 3 and disc 4 (Fig. 6), then disc 5, disc 3, disc 6 added one by one, then pin 2
 * (Fig. 7a): how the anticlockwise local model's sensitivity compares with the global model's. */
static void steps(study_t *s)
{
    const char *sets[] = {"pin3,disc4", "pin3,disc4,disc5", "pin3,disc3,disc4,disc5", "pin3,disc3,disc4,disc5,disc6",
                          "pin2,pin3,disc3,disc4,disc5,disc6"};
    const char *paper_acw = "section 4.1: \"the anticlockwise local predictions are completely different, and much more "
                            "sensitive than the global predictions. The results continue to follow this pattern when the "
                            "third and sixth disc modes are successively added\"";
    const study_local_case_t cases[] = {
        {"Section 4.1, + disc 5 (clockwise)", "sec41_disc5_cw", sets[1], s->mu, FIV_FUNC_D, "inf", "0", "pin3", 1,
         "section 4.1: \"Including the fifth disc mode forms a cluster of three modes centred on the third pin mode ... "
         "As for the two-mode case the local predictions for the clockwise direction are stable and approximate the "
         "global predictions rather well (not shown)\"", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.1, + disc 5", "sec41_disc5_acw", sets[1], -s->mu, FIV_FUNC_D, "inf", "0", "pin3", 1, paper_acw,
         NOT_CLOSE, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.1, + disc 5, disc 3", "sec41_disc3_acw", sets[2], -s->mu, FIV_FUNC_D, "inf", "0", "pin3", 1, paper_acw,
         NOT_CLOSE, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.1, + disc 5, disc 3, disc 6", "sec41_disc6_acw", sets[3], -s->mu, FIV_FUNC_D, "inf", "0", "pin3", 1,
         paper_acw, NOT_CLOSE, STUDY_EXPECT_ANY, 0, 0},
    };
    fprintf(s->report, "\n### Section 4.1 step by step: pin 3 and disc 4, then disc 5, disc 3, disc 6, then pin 2 (p_D, "
                       "rigid contact, constant friction)\n");
    study_local_result_t res[4];
    for (int k = 0; k < 4 && cli_outdir_ok(s->out); k++) study_local_case(s, &cases[k], &res[k]);
    /* the sensitivity along the steps, anticlockwise: how far the roots of the band move over the grid */
    fprintf(s->report, "\nSensitivity along the steps, anticlockwise: the largest distance (1/s) a root of the band "
                       "moves from the nominal roots over the grid, local against global (same band, %s):\n\n| local "
                       "model | band (Hz) | local | global | ratio |\n|---|---|---|---|---|\n",
            "the local model's lowest to highest mode, pin 3 +-10 %");
    double ratio[5];
    long more_sensitive = 0;
    for (int k = 0; k < 5; k++) {
        double lo = INFINITY, hi = 0;
        for (size_t j = 0; j < s->table.n; j++) {
            const fiv_mode_t *md = &s->table.modes[j];
            char key[sizeof md->name + 2];
            snprintf(key, sizeof key, ",%s,", md->name);
            char list[96];
            snprintf(list, sizeof list, ",%s,", sets[k]);
            if (!strstr(list, key)) continue;
            double f = md->f_hz.d, w = strcmp(md->name, "pin3") ? 0 : 0.1;
            lo = fmin(lo, f * (1 - w)), hi = fmax(hi, f * (1 + w));
        }
        double ml = cloud_move(s, sets[k], -s->mu, "inf", lo, hi), mg = cloud_move(s, NULL, -s->mu, "inf", lo, hi);
        ratio[k] = ml / mg;
        if (k >= 1 && k <= 3) more_sensitive += fiv_claim_of_ratio(ratio[k]) == FIV_CLAIM_REPRODUCED;
        fprintf(s->report, "| %s | %.0f-%.0f | %.4g | %.4g | %.3g |\n", sets[k], lo, hi, ml, mg, ratio[k]);
    }
    char found[600];
    snprintf(found, sizeof found, "local over global movement of the band's roots: %.3g (pin 3, disc 4), %.3g (+ disc 5), "
             "%.3g (+ disc 3), %.3g (+ disc 6), %.3g (+ pin 2, Fig. 7a); %ld of the 3 steps before pin 2 at or above %g; "
             "verdicts of the three steps: %s, %s, %s", ratio[0], ratio[1], ratio[2], ratio[3], ratio[4], more_sensitive, FIV_CLAIM_GREATER,
             res[1].ok ? fiv_local_verdict_name(res[1].verdict) : "failed",
             res[2].ok ? fiv_local_verdict_name(res[2].verdict) : "failed",
             res[3].ok ? fiv_local_verdict_name(res[3].verdict) : "failed");
    fprintf(s->report, "\n**Verdict (section 4.1's steps):** %s.\n", found);
    /* checks: each step before pin 2 FIV_CLAIM_GREATER times as sensitive as the global model (the ratio
     * rule), and the pin 2 step not */
    long passed = 0;
    for (int k = 1; k <= 3; k++) passed += fiv_claim_of_ratio(ratio[k]) == FIV_CLAIM_REPRODUCED;
    passed += fiv_claim_of_ratio(ratio[4]) != FIV_CLAIM_REPRODUCED;
    study_claim_table1(s, "Section 4.1: adding disc 5, disc 3, disc 6 leaves the anticlockwise model too sensitive; pin 2 "
                       "brings convergence", "section 4.1: \"much more sensitive than the global predictions. The results "
                       "continue to follow this pattern when the third and sixth disc modes are successively added. Only "
                       "upon inclusion of the second pin mode is convergence reached for the anticlockwise predictions\"",
                       found, fiv_claim_of_checks(passed, 4));
}

static void minimal_and_kn4(study_t *s)
{
    const char *kn4 = "4e6";
    const char *minimal = "section 4.1: \"The minimal model to give a reasonable local approximation to the global system "
                          "(over a bandwidth of validity that includes the third pin mode) turns out to require the second "
                          "and third pin modes with the third and fourth disc modes (not shown)\"";
    const study_local_case_t cases[] = {
        {"Section 4.1 minimal model (clockwise)", "sec41_minimal_cw", "pin2,pin3,disc3,disc4", s->mu, FIV_FUNC_D, "inf",
         "0", "pin3", 1, minimal, GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.1 minimal model", "sec41_minimal_acw", "pin2,pin3,disc3,disc4", -s->mu, FIV_FUNC_D, "inf", "0", "pin3",
         1, minimal, GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.2, kn = 4e6: pin 3 and disc 5", "sec42_kn4_pin3_disc5_acw", "pin3,disc5", -s->mu, FIV_FUNC_D, kn4, "0",
         "pin3", 1, "section 4.2: \"Inclusion of the fifth disc mode also results in reasonable agreement\" (where the "
         "instability lies: the row on pin 3 + disc 5's band)", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Section 4.2, kn = 4e6: pin 2 added to pin 3 and disc 4", "sec42_kn4_pin2_acw", "pin2,pin3,disc4", -s->mu,
         FIV_FUNC_D, kn4, "0", "pin3", 1, "section 4.2: \"the second pin mode was extremely important and if included in "
         "this model, it also improves the predictions enormously\"", CLOSE, STUDY_EXPECT_CAPTURED, 0, 0},
    };
    fprintf(s->report, "\n### Section 4.1's minimal model and section 4.2's kn = 4e6 variants (p_D)\n");
    study_local_result_t res[4];
    for (int k = 0; k < 4 && cli_outdir_ok(s->out); k++) study_local_case(s, &cases[k], &res[k]);
    if (res[2].ok) { /* where the kn = 4e6 global instability lies against pin 3 + disc 5's band */
        char found[400];
        snprintf(found, sizeof found, "band %.0f-%.0f Hz: the global model proven unstable at %ld grid points in it and "
                 "%ld roots outside it (up to %+.4g 1/s at %.0f Hz); local verdict: %s", res[2].lo, res[2].hi,
                 res[2].global.points_unstable, res[2].global_outside.unstable, res[2].global_outside.max_growth,
                 res[2].global_outside.max_growth_hz, fiv_local_verdict_name(res[2].verdict));
        long passed = (res[2].global.points_unstable == 0) + (res[2].global_outside.unstable > 0);
        study_claim_table1(s, "Section 4.2, kn = 4e6: the instability lies outside pin 3 + disc 5's band",
                           "section 4.2: \"the bandwidth of validity does not include the instability\"", found,
                           fiv_claim_of_checks(passed, 2));
    }
}

void study_part_modesets(study_t *s)
{
    study_progress("mode sets (sections 4.1-4.2)");
    fprintf(s->report, "\n<a id=\"modesets\"></a>\n\n## Mode sets the paper discusses without a figure (sections 4.1-4.2)\n\nAs section 3: "
                       "clouds over the paper's grid, every root certified (%d digits), a root unstable only when its "
                       "disc lies in Re s > 0.\n", STUDY_CLOUD_DIGITS);
    if (!s->paper_table) {
        fprintf(s->report, "\nNot applicable: these models name Table 1's modes.\n");
        study_claim(s, "Sections 4.1-4.2: mode sets without a figure", "sections 4.1-4.2", "the model is not Table 1",
                    STUDY_NA);
        return;
    }
    singles_t sg[2];
    for (int d = 0; d < 2 && cli_outdir_ok(s->out); d++)
        singles(s, d ? -s->mu : s->mu, d ? "Fig. 9 for every mode (b)" : "Fig. 9 for every mode (a)",
                d ? "fig09_all_modes_acw" : "fig09_all_modes_cw", &sg[d]);
    char found[500];
    snprintf(found, sizeof found, "within 2 %% (median distance) for %ld + %ld of %ld + %ld modes, roughly (within 10 %%) "
             "for %ld + %ld more (clockwise + anticlockwise); worst %s %.2g %% and %s %.2g %%; the global model proven "
             "unstable at %ld + %ld (mode, grid point) pairs in the single modes' bands", sg[0].close, sg[1].close,
             sg[0].modes, sg[1].modes, sg[0].rough, sg[1].rough, sg[0].worst_mode ? sg[0].worst_mode : "-",
             100 * sg[0].worst, sg[1].worst_mode ? sg[1].worst_mode : "-", 100 * sg[1].worst, sg[0].unstable_global,
             sg[1].unstable_global);
    fprintf(s->report, "\n**Verdict (every single-mode model):** %s.\n", found);
    long good = sg[0].close + sg[1].close, all = sg[0].modes + sg[1].modes;
    study_claim(s, "Single-mode models for every mode (kn = 2e6, p_D), both directions", "section 4.2: \"predictions using "
                "the single-mode model for each uncoupled mode in both directions are consistently good approximations "
                "of the corresponding roots of the global prediction\"", found,
                fiv_claim_of_share(good, all));
    steps(s);
    minimal_and_kn4(s);
}
