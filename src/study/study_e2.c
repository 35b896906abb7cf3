/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: E2 (eq. 7), which the paper discusses and does not show: its root loci in epsN0 and kt
 * (section 3), and its reduced models (section 7: eq. 18's measure, and eq. 15's, which the paper used
 * for E1 and E2 alike), at frequencies of interest across the band and as clouds at Fig. 21's two
 * frequencies. E2 = 1 + s epsN0 (S22 + 1/kt) does not depend on mu: one direction is enough for its
 * roots (eq. 15's selection does depend on it). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/reduce.h"
#include "fiv/verdict.h"
#include "study_parts.h"

#define ANY 0xffu
#define CLOSE ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL))

static void loci(study_t *s)
{
    fprintf(s->report, "\n### E2's root loci (section 3)\n\nModes below 5 kHz, as Figs. 3-5; E2 does not depend on mu "
                       "(clockwise shown).\n");
    study_locus(s, "Section 3 (E2, epsN0)", "e2_locus_eps", "p_E2 in epsN0 (1e-4..1e4 N s/m, kt = 2e6)", 5000, s->mu,
                s->eps, FIV_FUNC_E2, "epsN0=1e-4:1e4:41",
                "section 3: \"the root loci in each case begin or end at the uncoupled poles\"; in epsN0 the other extreme "
                "is the roots of G22 + H22 + 1/kt");
    study_locus(s, "Section 3 (E2, kt)", "e2_locus_kt", "p_E2 in kt (1e2..1e10 N/m, epsN0 = 10)", 5000, s->mu, s->eps,
                FIV_FUNC_E2, "kt=1e2:1e10:41",
                "section 3: \"when varying k_t the other extreme is at the roots of E2 in the absence of k_t\"");
}

/* One reduced E2 model at f_hz, selected by meas (friction mu for eq. 15), against the global roots g,
 * nominal parameters; the comparison of its band's roots both ways (study_cloud.h on one point). */
static int reduced_at(study_t *s, const fiv_model_t *global, const fiv_rootset_t *g, double f_hz, fiv_measure_t meas,
                      fiv_cloud_compare_t *cmp, char *names, size_t size, double *lo, double *hi)
{
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    o.measure = meas;
    fiv_selection_t sel;
    fiv_err_t err;
    if (fiv_reduce_select(&sel, global, f_hz, &o, &err)) return -1;
    fiv_selection_names(names, size, &sel, global, FIV_ORDER_PAPER);
    fiv_selection_span(lo, hi, &sel, global);
    fiv_model_t local;
    int rc = fiv_selection_model(&local, global, &sel, &err);
    fiv_selection_clear(&sel);
    if (rc) return rc;
    fiv_rootset_t r;
    if (study_roots(&r, &local, FIV_FUNC_E2, NULL) < 0) rc = -1;
    fiv_model_clear(&local);
    if (rc) return rc;
    fiv_cloud_t lc = {.points = 1, .n = r.n, .z = r.z, .radius = r.radius, .status = r.status};
    fiv_cloud_t gc = {.points = 1, .n = g->n, .z = g->z, .radius = g->radius, .status = g->status};
    rc = fiv_cloud_compare(cmp, &lc, &gc, *lo, *hi, STUDY_GOOD, &err);
    fiv_rootset_clear(&r);
    (void)s;
    return rc;
}

/* E2's reduced models at frequencies of interest over the band, both measures; how many of the
 * comparisons agree (to STUDY_GOOD) in *agree of *done, and the global roots of the bands left without a
 * local partner in *unpartnered of *band_roots. */
static void scan(study_t *s, long *agree, long *done, long *unpartnered, long *band_roots)
{
    *agree = *done = *unpartnered = *band_roots = 0;
    fiv_model_t global;
    fiv_err_t err;
    fiv_rootset_t g;
    if (study_model(&global, s, NULL, INFINITY, s->mu, "inf", s->eps, &err)) return;
    if (study_roots(&g, &global, FIV_FUNC_E2, NULL) < 0) {
        fiv_model_clear(&global);
        return;
    }
    FILE *f = cli_outdir_open(s->out, "e2_reduced_scan.csv");
    if (f) fputs("freq_hz,measure,selected,band_lo_hz,band_hi_hz,local_roots,local_median,global_roots,"
                 "global_unpartnered,verdict\n", f);
    fprintf(s->report, "\nAt each frequency of interest the reduced E2 (rigid contact, epsN0 = %s N s/m; eq. 15 with "
                       "mu = +%g) against the global E2, nominal parameters, roots in the band of the selected modes "
                       "(lowest to highest): the local roots' median distance to their nearest global root and the "
                       "global roots of the band left without a local partner within %.0f %%.\n\n| f (Hz) | eq. 18 "
                       "selection | median | unpartnered | eq. 15 selection | median | unpartnered |\n|---|---|---|---|"
                       "---|---|---|\n", s->eps, s->mu, 100 * STUDY_GOOD);
    double top = s->table.modes[s->table.n - 1].f_hz.d;
    for (double fq = 1000; fq <= top * 1.05 && cli_outdir_ok(s->out); fq += 1000) {
        fprintf(s->report, "| %.0f ", fq);
        for (int q = 0; q < 2; q++) {
            fiv_measure_t meas = q ? FIV_MEASURE_D : FIV_MEASURE_E2;
            fiv_cloud_compare_t c;
            char names[256];
            double lo, hi;
            if (reduced_at(s, &global, &g, fq, meas, &c, names, sizeof names, &lo, &hi)) {
                fprintf(s->report, "| failed | | ");
                continue;
            }
            fiv_local_verdict_t v = fiv_cloud_verdict(&c, STUDY_GOOD);
            (*done)++, *agree += (CLOSE >> v) & 1;
            *unpartnered += c.global_unpartnered, *band_roots += c.global_roots;
            fprintf(s->report, "| %s | %.2g %% | %ld of %ld ", names, 100 * c.local_median, c.global_unpartnered,
                    c.global_roots);
            for (char *c2 = names; *c2; c2++) *c2 = *c2 == ',' ? ';' : *c2; /* one CSV field */
            if (f)
                fprintf(f, "%.0f,%s,%s,%.6g,%.6g,%ld,%.6g,%ld,%ld,%s\n", fq, fiv_measure_name(meas), names, lo, hi,
                        c.local_roots, c.local_median, c.global_roots, c.global_unpartnered, fiv_local_verdict_name(v));
        }
        fprintf(s->report, "|\n");
    }
    if (f && fclose(f)) cli_outdir_fail(s->out, "e2_reduced_scan.csv", errno);
    fiv_rootset_clear(&g);
    fiv_model_clear(&global);
    plot_t p = {.out = s->out, .name = "e2_reduced_scan", .title = "Section 7: reduced E2 models against the global E2",
                .xlabel = "frequency of interest (Hz)", .ylabel = "median distance, local roots to global (%)",
                .extra = "set logscale y; set format y '%g'"};
    plot_series_t ser[2] = {{"e2_reduced_scan.csv", "1:(strcol(2) eq \"E2\" && $7 > 0 ? 100 * $7 : 1/0)",
                             "linespoints pt 7 lc rgb '#d02020'", "eq. 18 selection"},
                            {"e2_reduced_scan.csv", "1:(strcol(2) eq \"D\" && $7 > 0 ? 100 * $7 : 1/0)",
                             "linespoints pt 6 lc rgb '#2040c0'", "eq. 15 selection"}};
    study_figure(s, &p, ser, 2, "Section 7: reduced E2 models (rigid contact, epsN0 = 10 N s/m) against the global E2 at "
                 "each frequency of interest: the local roots' median relative distance to their nearest global root, "
                 "eq. 18's selection and eq. 15's (the paper shows no figure for E2; a zero distance is off the log "
                 "scale)", NULL);
}

void study_part_e2(study_t *s)
{
    study_progress("E2: loci and reduced models");
    fprintf(s->report, "\n<a id=\"e2\"></a>\n\n## E2: root loci and reduced models (sections 3 and 7, no figure in the paper)\n");
    loci(s);
    fprintf(s->report, "\n### E2's reduced models (section 7, eq. 18)\n");
    long agree, done, unpartnered, band_roots;
    scan(s, &agree, &done, &unpartnered, &band_roots);
    char found[400];
    snprintf(found, sizeof found, "%ld of %ld reduced E2 models (eq. 18 and eq. 15 selections at every 1 kHz of the "
             "band) have their roots within %.0f %% of the global E2's (median); %ld of the %ld global roots in their "
             "bands have no local root that near (the bands span modes the models leave out)", agree, done,
             100 * STUDY_GOOD, unpartnered, band_roots);
    fprintf(s->report, "\n**Verdict (E2's reduced models):** %s.\n", found);
    study_claim(s, "Reduced E2 models at every frequency", "section 7: \"The results for E2 are not shown, but give very "
                "good agreement for all frequencies tested\"", found, fiv_claim_of_share(agree, done));
    if (!s->paper_table) return;
    const study_local_case_t cases[] = {
        {"Section 7 (E2, 1 kHz)", "e2_reduced_1000_cw", "pin2,pin3,disc2,disc3", s->mu, FIV_FUNC_E2, "inf", s->eps,
         "disc3", 0, "section 7: E2 with the modes of Fig. 21a: \"give very good agreement for all frequencies tested\"",
         CLOSE, STUDY_EXPECT_ANY, 0, 0},
        {"Section 7 (E2, 11 kHz)", "e2_reduced_11000_acw", "pin2,pin4,disc8,disc10,disc11,disc12", -s->mu, FIV_FUNC_E2,
         "inf", s->eps, "pin4", 0,
         "section 7: E2 with the modes of Fig. 21b: \"give very good agreement for all frequencies tested\"", CLOSE,
         STUDY_EXPECT_ANY, 0, 0}};
    fprintf(s->report, "\nAs clouds, with Fig. 21's modes (eq. 15's selections), the mode nearest the frequency of "
                       "interest varied by +-10 %% (E2 does not depend on mu):\n");
    study_local_result_t res;
    for (int k = 0; k < 2 && cli_outdir_ok(s->out); k++) study_local_case(s, &cases[k], &res);
}
