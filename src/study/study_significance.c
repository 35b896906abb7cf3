/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: the damped significance measure (eq. 16) against eq. 15, which the paper says "results in
 * negligible differences": the automatic selection (top 3 over +-10 %) at every frequency of interest
 * of Fig. 20's scan with each measure, both directions, at several uniform dampings (eq. 16 depends on
 * zeta; eq. 15 does not). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/reduce.h"
#include "fiv/verdict.h"
#include "study_parts.h"

#define SCAN_STEP_HZ 25.0

/* Frequencies of the scan 0..fmax (every SCAN_STEP_HZ) where eq. 16's selection differs from eq. 15's,
 * and per frequency how many modes differ (diff[k], malloc'd; NULL on failure). */
static long differing(study_t *s, double mu, const char *zeta, long **diff, long *n_freq, double **f_hz)
{
    *diff = NULL, *f_hz = NULL, *n_freq = 0;
    char saved[FIV_NUM_TEXT_MAX];
    snprintf(saved, sizeof saved, "%s", s->zeta);
    snprintf(s->zeta, sizeof s->zeta, "%s", zeta);
    fiv_model_t g;
    fiv_err_t err;
    int rc = study_model(&g, s, NULL, INFINITY, mu, "inf", "0", &err);
    snprintf(s->zeta, sizeof s->zeta, "%s", saved);
    if (rc) return -1;
    fiv_scan_t sc[2];
    fiv_reduce_opts_t o;
    long count = -1;
    double top = s->table.modes[s->table.n - 1].f_hz.d * 1.1;
    fiv_reduce_opts_default(&o);
    if (!fiv_reduce_scan(&sc[0], &g, 0, top, SCAN_STEP_HZ, &o, &err)) {
        o.measure = FIV_MEASURE_DAMPED;
        if (!fiv_reduce_scan(&sc[1], &g, 0, top, SCAN_STEP_HZ, &o, &err)) {
            *diff = malloc(sizeof **diff * (size_t)(sc[0].n_freq + 1));
            *f_hz = malloc(sizeof **f_hz * (size_t)(sc[0].n_freq + 1));
            if (*diff && *f_hz) {
                count = 0, *n_freq = sc[0].n_freq;
                for (long k = 0; k < sc[0].n_freq; k++) {
                    long d = 0;
                    for (long j = 0; j < sc[0].n_modes; j++)
                        d += sc[0].selected[k * sc[0].n_modes + j] != sc[1].selected[k * sc[0].n_modes + j];
                    (*diff)[k] = d, (*f_hz)[k] = sc[0].f_hz[k];
                    count += d > 0;
                }
            } else free(*diff), free(*f_hz), *diff = NULL, *f_hz = NULL;
            fiv_scan_clear(&sc[1]);
        }
        fiv_scan_clear(&sc[0]);
    }
    fiv_model_clear(&g);
    return count;
}

void study_part_significance(study_t *s)
{
    study_progress("the damped significance measure (eq. 16)");
    fprintf(s->report, "\n<a id=\"eq16\"></a>\n\n## The damped significance measure (eq. 16, section 7)\n\nEq. 16 puts the damping into eq. "
                       "15's denominator, |(a11 + mu a12) / (w_n^2 + 2 i zeta_n w_n w_c - w_c^2)|. The selection (top 3 "
                       "over +-10 %%, 21 samples) with each measure at every %.0f Hz of the band, both directions, at "
                       "uniform zeta (eq. 15 does not depend on it):\n\n| zeta | frequencies | clockwise: selection "
                       "differs | anticlockwise: selection differs |\n|---|---|---|---|\n", SCAN_STEP_HZ);
    const char *zetas[] = {"0.005", "0.01", "0.02", "0.05"};
    enum { NZ = 4 };
    long differ[NZ][2], nf = 0;
    FILE *f = cli_outdir_open(s->out, "eq16_differences.csv");
    if (f) fputs("freq_hz,zeta,direction,modes_differing\n", f);
    int study_zeta_listed = 0;
    for (int z = 0; z < NZ; z++) {
        study_zeta_listed |= !strcmp(zetas[z], s->zeta);
        for (int d = 0; d < 2; d++) {
            long *diff, n;
            double *fh;
            differ[z][d] = differing(s, d ? -s->mu : s->mu, zetas[z], &diff, &n, &fh);
            nf = n;
            for (long k = 0; f && diff && k < n; k++)
                fprintf(f, "%.6g,%s,%s,%ld\n", fh[k], zetas[z], d ? "anticlockwise" : "clockwise", diff[k]);
            free(diff), free(fh);
        }
        fprintf(s->report, "| %s | %ld | %ld | %ld |\n", zetas[z], nf, differ[z][0], differ[z][1]);
    }
    if (f && fclose(f)) cli_outdir_fail(s->out, "eq16_differences.csv", errno);
    plot_t p = {.out = s->out, .name = "eq16_differences", .title = "Section 7, eq. 16: damped against undamped "
                "significance", .xlabel = "frequency of interest (Hz)", .ylabel = "modes selected by one measure only",
                .yrange = "[-0.2:4]"};
    plot_series_t ser[4] = {
        {"eq16_differences.csv", "1:(strcol(2) eq \"0.005\" && strcol(3) eq \"clockwise\" ? $4 : 1/0)",
         "points pt 7 ps 0.6 lc rgb '#d02020'", "zeta 0.005 clockwise"},
        {"eq16_differences.csv", "1:(strcol(2) eq \"0.005\" && strcol(3) eq \"anticlockwise\" ? $4 + 0.1 : 1/0)",
         "points pt 6 ps 0.6 lc rgb '#2040c0'", "zeta 0.005 anticlockwise (+0.1)"},
        {"eq16_differences.csv", "1:(strcol(2) eq \"0.05\" && strcol(3) eq \"clockwise\" ? $4 + 0.2 : 1/0)",
         "points pt 5 ps 0.5 lc rgb '#808080'", "zeta 0.05 clockwise (+0.2)"},
        {"eq16_differences.csv", "1:(strcol(2) eq \"0.05\" && strcol(3) eq \"anticlockwise\" ? $4 + 0.3 : 1/0)",
         "points pt 4 ps 0.5 lc rgb 'black'", "zeta 0.05 anticlockwise (+0.3)"}};
    study_figure(s, &p, ser, 4, "Section 7, eq. 16 against eq. 15: how many modes one measure selects and the other "
                 "does not, at each frequency of interest (0 where the selections are the same; the series offset by "
                 "0.1 to be told apart)", NULL);
    /* the claim at the study's damping when it is listed, else at 0.005; the range of zeta where it holds */
    int zs = 0;
    for (int z = 0; z < NZ; z++)
        if (!strcmp(zetas[z], s->zeta)) zs = z;
    long same = 2 * nf - differ[zs][0] - differ[zs][1];
    const char *holds_to = NULL;
    for (int z = 0; z < NZ; z++) { /* the dampings, ascending, up to the first where the rule fails */
        if (fiv_claim_of_share(2 * nf - differ[z][0] - differ[z][1], 2 * nf) != FIV_CLAIM_REPRODUCED) break;
        holds_to = zetas[z];
    }
    char found[500];
    snprintf(found, sizeof found, "at zeta = %s eq. 16 selects the same modes as eq. 15 at %ld of %ld (frequency, "
             "direction) pairs; %s%s", zetas[zs], same, 2 * nf, holds_to ? "the share rule (reproduced) holds for every zeta tried up to " : "it holds "
             "at none of the dampings tried", holds_to ? holds_to : "");
    fprintf(s->report, "\n**Verdict (eq. 16):** %s%s.\n", found,
            study_zeta_listed ? "" : " (the study's own damping is not in the list: the row of 0.005 is judged)");
    study_claim(s, "Eq. 16: the damped significance measure makes negligible differences", "section 7: \"which results in "
                "negligible differences so the first measure is used for the following tests to retain simplicity\"",
                found, fiv_claim_of_share(same, 2 * nf));
}
