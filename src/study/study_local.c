/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, sections 4.1-4.3 of the paper: local models chosen by hand against the global model
 * (Figs. 6-14), each as a cloud over the paper's joint grid, with a verdict computed from the discs. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study_util.h"

#define GOODISH ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL) | (1u << FIV_LOCAL_ROUGH))
#define CLOSE ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL))
#define BAD                                                                                                \
    ((1u << FIV_LOCAL_POOR) | (1u << FIV_LOCAL_MISSES) | (1u << FIV_LOCAL_FALSE_ALARM) | (1u << FIV_LOCAL_EMPTY) | \
     (1u << FIV_LOCAL_OVERPREDICTS))
#define OVER (1u << FIV_LOCAL_OVERPREDICTS)
#define NOT_CLOSE ((1u << FIV_LOCAL_ROUGH) | BAD)
#define ANY (GOODISH | BAD)

/* kn and epsN0 of a case: "inf"/"0", or the study's finite contact (s->kn, s->eps), or "4e6". */
#define RIGID "inf", "0"

void study_part_local(study_t *s)
{
    study_progress("local against global models (Figs. 6-14)");
    fprintf(s->report, "\n<a id=\"local\"></a>\n\n## 3. Local models against the global model (Figs. 6-14, sections 4.1-4.3)\n\n"
                       "Each figure is a cloud, as the paper's: |mu| over 0.4..0.6 and the natural frequency of one "
                       "mode (pin 3 unless stated) over +-10 %%, varied together on a %ld x %ld grid, the local and the "
                       "global model on the same grid. Every root is certified (%d digits); a root counts as unstable "
                       "only when its disc lies in Re s > 0. A local root agrees with the global model when its "
                       "nearest global root (same grid point) is within %.0f %% of it; the band of validity is the local "
                       "model's lowest to highest mode frequency, widened by the varied mode's +-10 %%.\n",
            s->samples, s->samples, STUDY_CLOUD_DIGITS, 100 * STUDY_GOOD);
    if (!s->paper_table) {
        fprintf(s->report, "\nNot applicable: these figures name Table 1's modes (pin 2, pin 3, disc 3-6); the model "
                           "given is not Table 1 as printed.\n");
        study_claim(s, "Figs. 6-14: hand-picked local models", "sections 4.1-4.3", "the model is not Table 1", STUDY_NA);
        return;
    }
    const char *kn4 = "4e6";
    const study_local_case_t cases[] = {
        {"Fig. 6a", "fig06a", "pin3,disc4", s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"the stable prediction in (a) is rather well approximated with similar trends in the root "
         "locations as the parameters vary\"", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 6b", "fig06b", "pin3,disc4", -s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"The local predictions in (b) are poor approximations of the global prediction ... Instability "
         "in this case is predicted outside this bandwidth\"", BAD, STUDY_EXPECT_OUTSIDE, 0, 0},
        {"Fig. 7a", "fig07a", "pin2,pin3,disc3,disc4,disc5,disc6", -s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"this six-mode local prediction compared with the global model ... there is now excellent "
         "agreement\" (anticlockwise)", CLOSE, STUDY_EXPECT_CAPTURED, 0, 0},
        {"Fig. 7b", "fig07b", "pin2,pin3", -s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"the two-mode local predictions using just the second and third pin modes. There is still a "
         "surprisingly good level of agreement\"", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 8a", "fig08a", "pin2,pin3,disc5", -s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"to make an approximate prediction of the instability near 3.5 kHz in the anticlockwise "
         "direction the minimal model requires the second and third pin modes with the fifth disc mode\"",
         GOODISH | (1u << FIV_LOCAL_POOR) | OVER, STUDY_EXPECT_CAPTURED, 0, 0},
        {"Fig. 8b", "fig08b", "pin3,disc5,disc6", -s->mu, FIV_FUNC_D, RIGID, "pin3", 1,
         "section 4.1: \"A model that includes the third pin mode with the fifth and sixth disc modes is a much "
         "poorer approximation\"", NOT_CLOSE, STUDY_EXPECT_MISSED, 0, 0},
        {"Fig. 9a", "fig09a", "pin3", s->mu, FIV_FUNC_D, s->kn, "0", "pin3", 1,
         "section 4.2: single mode, kn = 2e6: \"The agreement is surprisingly good ... there is no instability or region "
         "of high sensitivity predicted by either the global or local models\"", GOODISH, STUDY_EXPECT_NONE, 0, 0},
        {"Fig. 9b", "fig09b", "pin3", -s->mu, FIV_FUNC_D, s->kn, "0", "pin3", 1,
         "section 4.2 (as Fig. 9a, anticlockwise)", GOODISH, STUDY_EXPECT_NONE, 0, 0},
        {"Fig. 10a", "fig10a", "pin3", s->mu, FIV_FUNC_D, kn4, "0", "pin3", 1,
         "section 4.2: kn = 4e6, \"the clockwise prediction is still a good approximation\"", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 10b", "fig10b", "pin3", -s->mu, FIV_FUNC_D, kn4, "0", "pin3", 1,
         "section 4.2: kn = 4e6, \"the anticlockwise predictions are beginning to diverge. This seems to be due to the "
         "instability predicted in the global model\" (where the global instability lies: the section 4.2 row)", NOT_CLOSE | (1u << FIV_LOCAL_PARTIAL), STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 11a", "fig11a", "pin3,disc4", s->mu, FIV_FUNC_D, kn4, "0", "pin3", 1,
         "section 4.2: kn = 4e6, pin 3 and disc 4 (clockwise: not discussed)", ANY, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 11b", "fig11b", "pin3,disc4", -s->mu, FIV_FUNC_D, kn4, "0", "pin3", 1,
         "section 4.2: \"the model improves by simply including the nearest mode: in this case the fourth disc mode "
         "... the instability is only just predicted and the sensitivity is underestimated\"", ANY,
         STUDY_EXPECT_CAPTURED, 0, 0},
        {"Fig. 12a", "fig12a", "pin2,pin3,disc5", s->mu, FIV_FUNC_E1, "inf", s->eps, "pin3", 1,
         "section 4.3: rigid contact, epsN0 = 10: \"The discrepancies in the clockwise direction in (a) converge towards "
         "the global predictions if the third and fourth disc modes are also included\"", NOT_CLOSE | (1u << FIV_LOCAL_PARTIAL),
         STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 12b", "fig12b", "pin2,pin3,disc5", -s->mu, FIV_FUNC_E1, "inf", s->eps, "pin3", 1,
         "section 4.3: \"anticlockwise predictions only converging when the second pin mode is included ... similar to "
         "... Fig. 8(a)\"", GOODISH | (1u << FIV_LOCAL_POOR) | OVER, STUDY_EXPECT_CAPTURED, 0, 0},
        {"Fig. 13a", "fig13a", "pin3", s->mu, FIV_FUNC_E1, s->kn, s->eps, "pin3", 1,
         "section 4.3: kn = 2e6, epsN0 = 10, pin 3 alone: \"The single-mode approximation in this case is reasonable in "
         "both directions\"", GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 13b", "fig13b", "pin3", -s->mu, FIV_FUNC_E1, s->kn, s->eps, "pin3", 1, "section 4.3 (as Fig. 13a, anticlockwise)",
         GOODISH, STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 14a", "fig14a", "disc3,disc4", s->mu, FIV_FUNC_E1, s->kn, s->eps, "disc3", 1,
         "section 4.3: \"Two-mode models using pairs of poles can often provide reasonable local approximations ... but "
         "... frequently miss features of the global predictions within the intended bandwidth of validity\" (disc 3 "
         "varied by 10 %; direction not stated, clockwise here)", NOT_CLOSE | (1u << FIV_LOCAL_PARTIAL), STUDY_EXPECT_ANY, 0, 0},
        {"Fig. 14b", "fig14b", "pin2,disc3,disc4", s->mu, FIV_FUNC_E1, s->kn, s->eps, "disc3", 1,
         "section 4.3: \"these can sometimes be strongly affected by a nearby third mode\" (pin 2 added to Fig. 14a)", ANY,
         STUDY_EXPECT_ANY, 0, 0},
    };
    study_local_result_t res[sizeof cases / sizeof *cases];
    for (size_t k = 0; k < sizeof cases / sizeof *cases && cli_outdir_ok(s->out); k++) {
        if (k == 0) fprintf(s->report, "\n### Section 4.1: rigid contact, constant friction (p_D)\n");
        if (k == 6) fprintf(s->report, "\n### Section 4.2: contact stiffness (p_D, kn = kt)\n");
        if (k == 12) fprintf(s->report, "\n### Section 4.3: velocity-dependent friction (p_E1)\n");
        study_local_case(s, &cases[k], &res[k]);
    }
    /* section 4.2's threshold: single-mode agreement degrades as kn rises from 2e6 to 4e6 (anticlockwise) */
    if (res[7].ok && res[9].ok) {
        long unstable[2] = {0, 0}; /* the global clouds' unstable grid points at any frequency */
        double at_hz[2] = {NAN, NAN};
        const char *kns[2] = {s->kn, kn4};
        for (int q = 0; q < 2; q++) {
            fiv_grid_t g;
            study_grid(&g, s, -s->mu, "pin3", 1);
            const fiv_cloud_t *c = study_global_cloud(s, FIV_FUNC_D, -s->mu, kns[q], "0", &g);
            fiv_cloud_band_t b;
            if (c) fiv_cloud_band(&b, c, 0, INFINITY), unstable[q] = b.points_unstable, at_hz[q] = b.max_growth_hz;
        }
        char found[500];
        snprintf(found, sizeof found, "pin 3 alone, anticlockwise: local median distance %.2g %% at kn = %s, %.2g %% at "
                 "kn = 4e6 (verdicts: %s, %s); the global model proven unstable at %ld of %ld grid points at %s, at %ld "
                 "at 4e6 (largest growth at %.0f Hz; pin 3's band %.0f-%.0f Hz)", 100 * res[7].cmp.local_median, s->kn,
                 100 * res[9].cmp.local_median, fiv_local_verdict_name(res[7].verdict),
                 fiv_local_verdict_name(res[9].verdict), unstable[0], res[7].cmp.points, s->kn, unstable[1],
                 unstable[1] ? at_hz[1] : NAN, res[9].lo, res[9].hi);
        int diverges = res[9].cmp.local_median > res[7].cmp.local_median && res[9].verdict > res[7].verdict;
        study_claim(s, "Section 4.2: single-mode models diverge as kn rises to 4e6", "section 4.2 / Figs. 9-10: \"the "
                    "predictions diverge for higher values of the contact stiffness ... This seems to be due to the "
                    "instability predicted in the global model\"; section 5: \"kn ~ 4e6 seemed to mark the threshold\"",
                    found, fiv_claim_of_checks(diverges + (unstable[1] > unstable[0]), 2));
    }
    /* Fig. 14: a nearby third mode changes a two-mode model */
    if (res[16].ok && res[17].ok) {
        char found[300];
        snprintf(found, sizeof found, "disc 3, 4: median local distance %.2g %%, %ld global roots unpartnered; with pin 2: "
                 "%.2g %%, %ld", 100 * res[16].cmp.local_median, res[16].cmp.global_unpartnered,
                 100 * res[17].cmp.local_median, res[17].cmp.global_unpartnered);
        double a = res[16].cmp.local_median, b = res[17].cmp.local_median;
        int changed = fabs(a - b) > 0.5 * fmax(a, b) || res[16].verdict != res[17].verdict;
        study_claim(s, "Fig. 14: a third mode changes a two-mode model", "section 4.3: \"strongly affected by a nearby "
                    "third mode\"", found, fiv_claim_of_checks(changed != 0, 1));
    }
}
