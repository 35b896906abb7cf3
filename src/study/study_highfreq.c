/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: finite contact stiffness and velocity-dependent friction at high frequency. Section 7's
 * reduction with kn and epsN0 ("For higher frequencies the local model gives more robust predictions
 * than the global model"), eq. 15's selections at 1 and 11 kHz against the global p_E1, their clouds'
 * movement compared; and section 3's wider-band epsN0 locus ("except in the region near 10 kHz where
 * numerical sensitivity is a limiting factor"), all modes, every step certified. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/reduce.h"
#include "fiv/verdict.h"
#include "study_parts.h"

#define CLOSE ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL))
#define ANY 0xffu

/* How far the roots of [lo, hi] move over the grid (1/s): the local model's cloud and the global one's;
 * with a stem, both clouds' band on one chart. */
static void moves(study_t *s, const study_local_case_t *c, double lo, double hi, double *local, double *global,
                  const char *stem)
{
    *local = *global = NAN;
    fiv_grid_t g;
    study_grid(&g, s, c->mu, c->vary, c->mu_too);
    const fiv_cloud_t *gc = study_global_cloud(s, c->f, c->mu, c->kn, c->eps, &g);
    if (gc) *global = fiv_cloud_move(gc, gc->points / 2, lo, hi);
    fiv_model_t m;
    fiv_err_t err;
    fiv_cloud_t lc;
    if (study_model(&m, s, c->modes, INFINITY, c->mu, c->kn, c->eps, &err)) return;
    if (!fiv_cloud_run(&lc, &m, c->f, &g, STUDY_CLOUD_DIGITS, &err)) {
        *local = fiv_cloud_move(&lc, lc.points / 2, lo, hi);
        study_discs_t gd = {0}, ld = {0};
        if (stem && gc && !study_discs_add(&gd, gc, lo, hi) && !study_discs_add(&ld, &lc, lo, hi)) {
            char title[200], caption[600];
            snprintf(title, sizeof title, "%s: how far the roots move, local %s against global", c->fig, c->modes);
            snprintf(caption, sizeof caption, "%s (p_E1, kn = kt = %s N/m, epsN0 = %s N s/m, %s): the roots in the band "
                     "%.0f-%.0f Hz of the local model (dots) and of the global model (circles) as |mu| goes over "
                     "0.4..0.6 (%ld values); black triangles: proven unstable", title, c->kn, c->eps,
                     c->mu > 0 ? "clockwise" : "anticlockwise", lo, hi, s->samples);
            study_discs_chart(s, stem, &gd, &ld, lo, hi, title, caption, "global", "local", STUDY_CLOUD_DIGITS);
        }
        study_discs_free(&gd), study_discs_free(&ld);
        fiv_cloud_clear(&lc);
    }
    fiv_model_clear(&m);
}

static void reduction(study_t *s)
{
    fprintf(s->report, "\n### Section 7: the reduction with kn = kt = %s N/m and epsN0 = %s N s/m (p_E1)\n\nEq. 15's "
                       "selections (they do not depend on kn or epsN0), |mu| varied over 0.4..0.6 alone (%ld values: no mode "
                       "frequency moves, so a root's movement is the coupling's sensitivity, not a pole's shift).\n", s->kn, s->eps,
            s->samples);
    const study_local_case_t cases[] = {
        {"Section 7 (kn, epsN0, 1 kHz)", "highfreq_1000_cw", "pin2,pin3,disc2,disc3", s->mu, FIV_FUNC_E1, s->kn, s->eps,
         NULL, 1, "section 7: \"The low frequency local models continue to provide excellent approximations to the "
         "global model predictions\"", CLOSE, STUDY_EXPECT_ANY, 0, 0},
        {"Section 7 (kn, epsN0, 11 kHz)", "highfreq_11000_cw", "pin3,pin4,disc8,disc10,disc11,disc12", s->mu, FIV_FUNC_E1,
         s->kn, s->eps, NULL, 1, "section 7: \"For higher frequencies the local model gives more robust predictions "
         "than the global model\"", ANY, STUDY_EXPECT_ANY, 1, 0},
        {"Section 7 (kn, epsN0, 11 kHz, anticlockwise)", "highfreq_11000_acw", "pin2,pin4,disc8,disc10,disc11,disc12",
         -s->mu, FIV_FUNC_E1, s->kn, s->eps, NULL, 1, "section 7: \"For higher frequencies the local model gives "
         "more robust predictions than the global model\"", ANY, STUDY_EXPECT_ANY, 1, 0}};
    double ratio[3] = {NAN, NAN, NAN};
    char rows[3][200];
    for (int k = 0; k < 3 && cli_outdir_ok(s->out); k++) {
        study_local_result_t r;
        study_local_case(s, &cases[k], &r);
        rows[k][0] = 0;
        if (!r.ok) continue;
        double ml, mg;
        char stem[64];
        snprintf(stem, sizeof stem, "%s_moves", cases[k].stem);
        if (k) fprintf(s->report, "\n### %s: %s\n", cases[k].fig, cases[k].modes);
        moves(s, &cases[k], r.lo, r.hi, &ml, &mg, k ? stem : NULL); /* 1 kHz: its agreement chart above */
        ratio[k] = mg / ml;
        snprintf(rows[k], sizeof rows[k], "%s: the band's roots move up to %.4g 1/s (global) and %.4g 1/s (local), ratio "
                 "%.3g", cases[k].fig, mg, ml, ratio[k]);
        fprintf(s->report, "\nOver the grid %s.\n", rows[k]);
        if (k) { /* the 11 kHz selections: judged by how far their roots move, not by agreement */
            char text[2000];
            study_compare_text(text, sizeof text, &r);
            fprintf(s->report, "\n%s\n", text);
        }
    }
    char found[700];
    snprintf(found, sizeof found, "%s; %s", rows[1], rows[2]);
    /* more robust: the global cloud moves FIV_CLAIM_GREATER times as far as the local one, both directions */
    fiv_claim_t v1 = fiv_claim_of_ratio(ratio[1]), v2 = fiv_claim_of_ratio(ratio[2]);
    study_claim_table1(s, "Section 7: with kn and epsN0 the 11 kHz local model is more robust than the global one",
                       "section 7: \"For higher frequencies the local model gives more robust predictions than the global "
                       "model\"", found, v1 > v2 ? v1 : v2);
}

/* Rows of the locus CSV (fiv_locus_write_csv: NAME,root,re,im,radius,status,freq_hz,...) between lo and hi
 * Hz, and how many of them are not ok; -1 when the file cannot be read. */
static long read_back(const study_t *s, const char *name, double lo, double hi, long *not_ok)
{
    char path[4096], line[1024];
    *not_ok = 0;
    if (cli_outdir_path(path, sizeof path, s->out, name)) return -1;
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    long rows = 0;
    if (!fgets(line, sizeof line, f)) rows = -1;
    while (rows >= 0 && fgets(line, sizeof line, f)) {
        char *fld[8] = {0}, *p = line;
        for (int k = 0; k < 8 && p; k++) fld[k] = p, p = strchr(p, ','), p = p ? (*p = 0, p + 1) : NULL;
        if (!fld[6]) continue;
        double fq = strtod(fld[6], NULL);
        if (fq < lo || fq > hi) continue;
        rows++;
        *not_ok += strcmp(fld[5], "ok") != 0;
    }
    fclose(f);
    return rows;
}

static void wide_locus(study_t *s)
{
    fprintf(s->report, "\n### Section 3: the epsN0 locus over the whole band (all %zu modes, p_E1, kn = kt = %s N/m)\n",
            s->table.n, s->kn);
    study_locus(s, "Section 3 (wider band)", "wide_locus_eps_E1_cw", "p_E1 in epsN0 (1e-4..1e4 N s/m), all modes",
                INFINITY, s->mu, s->eps, FIV_FUNC_E1, "epsN0=1e-4:1e4:41",
                "section 3: \"Higher bandwidths have also been tested and convergence can be demonstrated in each case\"");
    long not_ok, rows = read_back(s, "wide_locus_eps_E1_cw.csv", 9000, 11000, &not_ok);
    if (rows < 0) return;
    char found[300];
    snprintf(found, sizeof found, "%ld locus points between 9 and 11 kHz, %ld of them not certified to 16 digits", rows,
             not_ok);
    fprintf(s->report, "\nNear 10 kHz: %s.\n", found);
    /* the paper's limit is reproduced when the points fail; a model without roots there has nothing to say */
    study_claim(s, "Section 3: the wider-band epsN0 locus fails near 10 kHz", "section 3: \"except in the region near 10 "
                "kHz where numerical sensitivity is a limiting factor\"", found,
                rows ? fiv_claim_of_share(not_ok, rows) : STUDY_NA);
}

void study_part_highfreq(study_t *s)
{
    study_progress("kn and epsN0 at high frequency");
    fprintf(s->report, "\n<a id=\"highfreq\"></a>\n\n## Contact stiffness and velocity-dependent friction at high frequency (sections 3 and 7)\n");
    if (s->paper_table) reduction(s);
    else study_claim(s, "Section 7: the reduction with kn and epsN0", "section 7", "the model is not Table 1", STUDY_NA);
    wide_locus(s);
}
