/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study, the paper's sections 6 and 7: automatic mode reduction (Figs. 18-21), the selection against
 * frequency (Fig. 20), the 11 kHz model with each mode removed or added (Fig. 19's text), two-mode
 * selections (the conclusion) and models kept by amplitude (section 6), all as clouds against the
 * global model with verdicts from the discs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_files.h"
#include "fiv/reduce.h"
#include "study_util.h"

#define CLOSE ((1u << FIV_LOCAL_AGREES) | (1u << FIV_LOCAL_PARTIAL))
#define GOODISH (CLOSE | (1u << FIV_LOCAL_ROUGH))
#define ANY 0xffu /* every verdict */

/* The selection of eq. 15 at f_hz for friction mu (top modes at each sample): names in the paper's order. */
/* The eq. 15 selection at f_hz: the top modes at each of `samples` frequencies over +-10 % (0: the
 * default 21; 1: f_hz alone), their union. */
static int select_modes(char *names, size_t size, study_t *s, double f_hz, double mu, long top, long samples)
{
    fiv_model_t g;
    fiv_err_t err;
    if (study_model(&g, s, NULL, INFINITY, mu, "inf", "0", &err)) return -1;
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    o.top = top;
    if (samples > 0) o.samples = samples;
    fiv_selection_t sel;
    int rc = fiv_reduce_select(&sel, &g, f_hz, &o, &err);
    if (!rc) {
        fiv_selection_names(names, size, &sel, &g, FIV_ORDER_PAPER);
        fiv_selection_clear(&sel);
    }
    fiv_model_clear(&g);
    return rc;
}

/* The mode of the selection nearest f_hz (varied with mu in the cloud). */
static const char *nearest_mode(const study_t *s, const char *list, double f_hz)
{
    const char *best = NULL;
    double d = INFINITY;
    for (size_t j = 0; j < s->table.n; j++) {
        const char *nm = s->table.modes[j].name, *p = strstr(list, nm);
        size_t l = strlen(nm);
        if (!p || (p != list && p[-1] != ',') || (p[l] && p[l] != ',')) continue;
        if (fabs(s->table.modes[j].f_hz.d - f_hz) < d) d = fabs(s->table.modes[j].f_hz.d - f_hz), best = nm;
    }
    return best;
}

typedef struct {
    double f_hz, mu;
    const char *paper_sel;   /* the paper's selection, NULL when it names none */
    const char *paper_sel_words; /* the paper's sentence naming it */
    fiv_func_t f;
    const char *eps;
    const char *fig, *stem, *vary, *paper;
    unsigned expect;
    int expect_unstable;
    double at_hz;            /* the frequency the paper names for the instability (0: none) */
} reduction_case_t;

static void one_reduction(study_t *s, const reduction_case_t *rc, study_local_result_t *res, char *sel, size_t size)
{
    memset(res, 0, sizeof *res);
    if (select_modes(sel, size, s, rc->f_hz, rc->mu, 3, 0)) return;
    const char *dir = rc->mu > 0 ? "clockwise" : "anticlockwise";
    fprintf(s->report, "\n%.0f Hz %s: `selected: %s`%s%s%s.\n", rc->f_hz, dir, sel, rc->paper_sel ? " (the paper: " : "",
            rc->paper_sel ? rc->paper_sel : "", rc->paper_sel ? ")" : "");
    if (rc->paper_sel) {
        char claim[160], found[1800];
        snprintf(claim, sizeof claim, "Automatic selection at %.0f Hz, %s (eq. 15, 21 samples over +-10 %%, top 3)",
                 rc->f_hz, dir);
        snprintf(found, sizeof found, "selected: %s", sel);
        char paper[400];
        snprintf(paper, sizeof paper, "section 7: \"%s\"", rc->paper_sel_words);
        study_claim(s, claim, paper, found, fiv_claim_of_checks(!strcmp(found, rc->paper_sel), 1));
    }
    const char *vary = rc->vary && study_has_modes(s, rc->vary) ? rc->vary : nearest_mode(s, sel, rc->f_hz);
    study_local_case_t c = {rc->fig, rc->stem, sel, rc->mu, rc->f, "inf", rc->eps, vary, 1, rc->paper, rc->expect,
                            rc->expect_unstable, 0, rc->at_hz};
    study_local_case(s, &c, res);
}

/* Scores a variant of a local model against the global one on the same grid: the local roots' median
 * distance, and the grid points where the two disagree on instability in the band. */
typedef struct {
    double median;
    long disagree;
    int ok;
} score_t;

static score_t score(study_t *s, const char *modes, double mu, const char *vary)
{
    study_local_case_t c = {"", "", modes, mu, FIV_FUNC_D, "inf", "0", vary, 1, "", ANY, STUDY_EXPECT_ANY, 1, 0};
    study_local_result_t r;
    study_local_case(s, &c, &r);
    score_t sc = {r.cmp.local_median, r.cmp.points_global_only + r.cmp.points_local_only, r.ok};
    return sc;
}

static int worse(score_t v, score_t base)
{
    return v.disagree > base.disagree || v.median > 1.2 * base.median || isnan(v.median);
}

/* Fig. 19's text: each selected mode removed, each other mode added. */
static void leave_one_out(study_t *s, const char *sel, double mu, const char *vary)
{
    score_t base = score(s, sel, mu, vary);
    if (!base.ok) return;
    fprintf(s->report, "\nThe 11 kHz model with one mode removed or added (same grid; median distance of the local roots "
                       "to the global ones, and grid points where the two disagree on instability in the band):\n\n"
                       "| model | median distance | instability disagreements |\n|---|---|---|\n| as selected | %.2g %% | "
                       "%ld |\n", 100 * base.median, base.disagree);
    long removed = 0, removed_worse = 0, added = 0, added_better = 0;
    int pin3_worse = 0;
    double best_added = INFINITY, least_removed = INFINITY;
    for (size_t j = 0; j < s->table.n && cli_outdir_ok(s->out); j++) {
        const char *nm = s->table.modes[j].name, *p = strstr(sel, nm);
        size_t l = strlen(nm);
        int in = p && (p == sel || p[-1] == ',') && (!p[l] || p[l] == ',');
        char list[1200] = "";
        if (in) { /* the selection without it */
            const char *q = sel;
            while (*q) {
                const char *e = strchr(q, ',');
                size_t len = e ? (size_t)(e - q) : strlen(q);
                if (!(len == l && !strncmp(q, nm, l)))
                    snprintf(list + strlen(list), sizeof list - strlen(list), "%s%.*s", list[0] ? "," : "", (int)len, q);
                q += len + (e != NULL);
            }
        } else snprintf(list, sizeof list, "%s,%s", sel, nm);
        const char *v = vary && strcmp(vary, nm) ? vary : NULL;
        if (in && vary && !strcmp(vary, nm)) v = nearest_mode(s, list, 11000);
        score_t sc = score(s, list, mu, v);
        if (!sc.ok) continue;
        fprintf(s->report, "| %s %s | %.2g %% | %ld |\n", in ? "without" : "with", nm, 100 * sc.median, sc.disagree);
        if (in) {
            removed++, removed_worse += worse(sc, base);
            least_removed = fmin(least_removed, sc.median - base.median);
            if (!strcmp(nm, "pin3")) pin3_worse = worse(sc, base);
        } else {
            added++, added_better += sc.median < base.median && sc.disagree <= base.disagree;
            best_added = fmin(best_added, sc.median - base.median);
        }
    }
    char found[500];
    snprintf(found, sizeof found, "removing a selected mode worsens the agreement for %ld of %ld (pin 3: %s); adding one "
             "of the other modes improves it for %ld of %ld, by at most %.2g points of median distance against at least "
             "%+.2g for a removal", removed_worse, removed, pin3_worse ? "worse" : "not worse", added_better, added,
             100 * -best_added, 100 * least_removed);
    fprintf(s->report, "\n**Verdict (Fig. 19's text):** %s.\n", found);
    study_claim_table1(s, "Fig. 19: pin 3 is essential at 11 kHz; removing a selected mode is worse than adding one helps",
                "section 7: \"only upon inclusion of the third pin mode ... is reasonable agreement achieved ... inclusion "
                "of any one of the neglected modes only improves the local model predictions slightly, but exclusion of "
                "any one of the selected modes more significantly worsens agreement\"", found,
                fiv_claim_of_checks((pin3_worse != 0) + (removed_worse == removed), 2));
}

/* Fig. 20: the selection against frequency; how often a mode is kept. */
static void scan_chart(study_t *s, double mu, const char *base, const char *title, const char *persistent)
{
    fiv_err_t err;
    fiv_model_t g;
    if (study_model(&g, s, NULL, INFINITY, mu, "inf", "0", &err)) return;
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
        char caption[300];
        snprintf(caption, sizeof caption, "%s: frequency of interest (Hz) across, the modes (by frequency) up; a mark where "
                 "the mode is selected", title);
        snprintf(name, sizeof name, "%s.csv", base);
        study_embed(s, base, caption, drawn, name);
        long j = -1;
        for (size_t q = 0; q < g.table.n; q++)
            if (!strcmp(g.table.modes[q].name, persistent)) j = (long)q;
        if (j >= 0) {
            long kept = 0;
            for (long k = 0; k < sc.n_freq; k++) kept += sc.selected[k * sc.n_modes + j];
            char found[300], claim[160];
            snprintf(found, sizeof found, "%s is selected at %ld of %ld frequencies of interest (0-15 kHz, every 25 Hz): "
                     "%.0f %%", persistent, kept, sc.n_freq, 100.0 * (double)kept / (double)sc.n_freq);
            fprintf(s->report, "\n%s.\n", found);
            snprintf(claim, sizeof claim, "Fig. 20%s: %s persists across the frequency range, %s", mu > 0 ? "a" : "b",
                     persistent, mu > 0 ? "clockwise" : "anticlockwise");
            study_claim_table1(s, claim, "section 7: \"the importance of the third pin mode for clockwise predictions and the "
                        "second pin mode for anticlockwise predictions becomes very clear: their significance persists "
                        "across almost the whole frequency range considered\"", found,
                        fiv_claim_of_share(kept, sc.n_freq));
        }
        fiv_scan_clear(&sc);
    }
    fiv_model_clear(&g);
}

/* The conclusion: selections of two modes against those of three. */
static void two_modes(study_t *s, const reduction_case_t *cases, const study_local_result_t *three, int n)
{
    fprintf(s->report, "\nTwo-mode models (the conclusion's warning): the two most significant modes (eq. 15) at the "
                       "frequency of interest alone, against the three-mode selection above:\n\n| case | two modes | "
                       "verdict | with the selection |\n|---|---|---|---|\n");
    long worse_n = 0, done = 0;
    for (int k = 0; k < n && cli_outdir_ok(s->out); k++) {
        if (cases[k].f != FIV_FUNC_D || !three[k].ok) continue;
        char sel[256];
        if (select_modes(sel, sizeof sel, s, cases[k].f_hz, cases[k].mu, 2, 1)) continue; /* two modes exactly */
        const char *vary = cases[k].vary && study_has_modes(s, cases[k].vary) ? cases[k].vary : nearest_mode(s, sel, cases[k].f_hz);
        study_local_case_t c = {"", "", sel, cases[k].mu, FIV_FUNC_D, "inf", "0", vary, 1, "", ANY, STUDY_EXPECT_ANY, 1, 0};
        study_local_result_t r;
        study_local_case(s, &c, &r);
        if (!r.ok) continue;
        done++;
        int w = (r.verdict > three[k].verdict && r.verdict != FIV_LOCAL_EMPTY) || r.verdict == FIV_LOCAL_EMPTY ||
                r.cmp.points_global_only > three[k].cmp.points_global_only;
        worse_n += w;
        fprintf(s->report, "| %.0f Hz %s | %s | %s | %s |\n", cases[k].f_hz, cases[k].mu > 0 ? "cw" : "acw", sel,
                fiv_local_verdict_name(r.verdict), fiv_local_verdict_name(three[k].verdict));
    }
    char found[300];
    snprintf(found, sizeof found, "two-mode models (the two most significant modes at the frequency of interest) do worse "
             "than the selection in %ld of %ld cases (a worse verdict, or more missed unstable grid points); rule: a "
             "share of %.0f %% reproduces \"often\", %.0f %% partly", worse_n, done, 100 * FIV_CLAIM_SHARE_REPRODUCED,
             100 * FIV_CLAIM_SHARE_PARTLY);
    fprintf(s->report, "\n**Verdict:** %s.\n", found);
    study_claim(s, "Conclusion: two-mode models are unreliable", "section 8: \"Using two modes often resulted in unreliable "
                "predictions\"; section 7: \"Choosing to keep just one or two of the most significant modes ... often "
                "missed instabilities and sensitivities\"", found,
                fiv_claim_of_share(worse_n, done));
}

/* Section 6: the three largest-amplitude modes of 1-5 kHz (|a11|: D has no tangential term) near 3 kHz. */
static void by_amplitude(study_t *s, const study_local_result_t *auto_acw)
{
    const fiv_mode_t *best[3] = {NULL, NULL, NULL};
    for (size_t j = 0; j < s->table.n; j++) {
        const fiv_mode_t *md = &s->table.modes[j];
        if (md->f_hz.d < 1000 || md->f_hz.d > 5000) continue;
        for (int k = 0; k < 3; k++)
            if (!best[k] || fabs(md->a11.d) > fabs(best[k]->a11.d)) {
                for (int q = 2; q > k; q--) best[q] = best[q - 1];
                best[k] = md;
                break;
            }
    }
    if (!best[2]) return;
    char list[128];
    snprintf(list, sizeof list, "%s,%s,%s", best[0]->name, best[1]->name, best[2]->name);
    const char *vary = study_has_modes(s, "pin3") ? "pin3" : best[0]->name;
    study_local_case_t c = {"Section 6", "section6_amplitude_acw", list, -s->mu, FIV_FUNC_D, "inf", "0", vary, 1,
                            "section 6: \"cases where the global model predicted instability or sensitivity (or both) "
                            "were often missed entirely\"", ANY, STUDY_EXPECT_MISSED, 0, 0};
    fprintf(s->report, "\n### Section 6: the three largest-amplitude modes of 1-5 kHz (|a11|), anticlockwise\n");
    study_local_result_t r;
    study_local_case(s, &c, &r);
    if (r.ok && auto_acw->ok)
        fprintf(s->report, "\nThe automatic selection at 3 kHz anticlockwise is unstable at %ld of the global model's %ld "
                           "unstable grid points; the amplitude-chosen %s at %ld.\n", auto_acw->cmp.points_both_unstable,
                auto_acw->global.points_unstable, list, r.cmp.points_both_unstable);
}

void study_part_reduction(study_t *s)
{
    study_progress("automatic mode reduction (Figs. 18-21)");
    fprintf(s->report, "\n<a id=\"reduction\"></a>\n\n## 6. Automatic mode reduction (Figs. 18-21, sections 6-7)\n\nSignificance S_D = |(a11 + mu "
                       "a12) / (w_n^2 - w_c^2)| (eq. 15) at 21 frequencies over w_c (1 +- 0.1), the top three at each, "
                       "their union. Each local model against the global one as a cloud (mu with the mode named varied "
                       "together), as in section 3.\n");
    const reduction_case_t cases[] = {
        {3000, -s->mu, "selected: pin2,pin3,disc4,disc5",
         "The automatically selected modes were pin modes 2 and 3, and disc modes 4 and 5", FIV_FUNC_D, "0", "Fig. 18a", "fig18a", "pin3",
         "section 7 / Fig. 18a: \"The mode selection procedure has identified the importance of the second pin mode and "
         "the agreement is very good, capturing both the instability and sensitivity\"", CLOSE, STUDY_EXPECT_CAPTURED, 0},
        {3000, s->mu, "selected: pin3,disc4,disc5",
         "For the disc rotating clockwise, the modes chosen are pin mode 3 and disc modes 4 and 5", FIV_FUNC_D, "0", "3 kHz clockwise", "reduce_3000_cw", "pin3",
         "section 7: \"For the disc rotating clockwise ... the agreement is similarly good (not shown)\"", CLOSE,
         STUDY_EXPECT_ANY, 0},
        {1000, s->mu, "selected: pin2,pin3,disc2,disc3",
         "the reduced-order model identified consists of pin modes 2 and 3, and disc modes 2 and 3", FIV_FUNC_D, "0", "Fig. 18b", "fig18b", "pin2",
         "section 7 / Fig. 18b: \"The local model again captures the global model prediction of instability and "
         "sensitivity\"", GOODISH, STUDY_EXPECT_CAPTURED, 0},
        {11000, s->mu, "selected: pin3,pin4,disc8,disc10,disc11,disc12",
         "pin modes 3 and 4 with disc modes 8, 10, 11 and 12 are identified", FIV_FUNC_D, "0", "Fig. 19", "fig19", "pin4",
         "section 7 / Fig. 19: \"only upon inclusion of the third pin mode ... is reasonable agreement achieved\"", GOODISH,
         STUDY_EXPECT_ANY, 0},
        {1000, s->mu, NULL, NULL, FIV_FUNC_E1, s->eps, "Fig. 21a", "fig21a", "pin2",
         "section 7 / Fig. 21a (rigid contact, epsN0 = 10): \"The low frequency local model gives excellent agreement to "
         "the global predictions\"", CLOSE, STUDY_EXPECT_ANY, 0},
        {11000, -s->mu, NULL, NULL, FIV_FUNC_E1, s->eps, "Fig. 21b", "fig21b", "pin4",
         "section 7 / Fig. 21b: \"The high frequency local model represents the case where least agreement was seen ... "
         "the sensitivity and instability near 11.5 kHz is missed by the local model, but further tests indicate that "
         "this is numerical sensitivity\"", ANY, STUDY_EXPECT_MISSED, 11500},
    };
    int n = (int)(sizeof cases / sizeof *cases);
    study_local_result_t res[6];
    char sel[6][256];
    for (int k = 0; k < n && cli_outdir_ok(s->out); k++) {
        if (!s->paper_table && cases[k].paper_sel == NULL && k > 4) break;
        reduction_case_t c = cases[k];
        if (!s->paper_table) c.paper_sel = NULL; /* the paper's selections are Table 1's */
        one_reduction(s, &c, &res[k], sel[k], sizeof sel[k]);
        if (k == 3 && res[3].ok) leave_one_out(s, sel[3], cases[3].mu, cases[3].vary);
    }
    /* Fig. 21b: is the global instability near 11.5 kHz there, certified? */
    fiv_grid_t g21;
    study_grid(&g21, s, cases[5].mu, nearest_mode(s, sel[5], cases[5].f_hz), 1);
    const fiv_cloud_t *c21 = res[5].ok ? study_global_cloud(s, FIV_FUNC_E1, cases[5].mu, "inf", s->eps, &g21) : NULL;
    if (c21) {
        char found[700];
        fiv_cloud_band_t b;
        fiv_cloud_band(&b, c21, 11000, 12000);
        snprintf(found, sizeof found, "at zeta %s the certified global p_E1 (rigid, epsN0 = %s, anticlockwise) is proven "
                 "unstable in 11-12 kHz at %ld of %ld grid points (least damped there %+.4g 1/s at %.0f Hz)", s->zeta, s->eps,
                 b.points_unstable, c21->points, b.max_growth, b.max_growth_hz);
        fiv_model_t g;
        fiv_err_t err;
        fiv_rootset_t rs;
        if (study_model(&g, s, NULL, INFINITY, -s->mu, "inf", s->eps, &err) == 0) {
            if (study_roots(&rs, &g, FIV_FUNC_E1, NULL) >= 0) {
                size_t l = strlen(found);
                snprintf(found + l, sizeof found - l, "; nominal roots in 11.4-11.7 kHz:");
                for (long i = 0; i < rs.n; i++) {
                    double f = cimag(rs.z[i]) / FIV_TWO_PI;
                    if (f < 11400 || f > 11700) continue;
                    l = strlen(found);
                    snprintf(found + l, sizeof found - l, " %.1f Hz %+.0f 1/s (%s)", f, creal(rs.z[i]),
                             fiv_stability_name(fiv_stability_d(creal(rs.z[i]), rs.radius[i])));
                }
                fiv_rootset_clear(&rs);
            }
            fiv_model_clear(&g);
        }
        if (s->damping_115[0]) { /* the conclusion depends on the unknown damping: its range, from section 5b */
            size_t l = strlen(found);
            snprintf(found + l, sizeof found - l, "; over the damping: %s", s->damping_115);
        }
        fprintf(s->report, "\n**The 11.5 kHz instability of Fig. 21b:** %s. %s\n", found,
                b.points_unstable ? "The certified global model is unstable there: the paper's instability is physical "
                                    "in this model at this damping."
                                  : "At this damping the certified global model is stable there at every "
                                    "grid point: at this damping the instability the paper saw near 11.5 kHz is not in "
                                    "the exact model; below the zeta stated the nominal model has an unstable root there.");
        study_claim_table1(s, "Fig. 21b: the 11.5 kHz instability of the global E1 model is numerical", "section 7: \"further "
                    "tests indicate that this is numerical sensitivity\"", found,
                    fiv_claim_of_checks(b.points_unstable == 0, 1));
    }
    two_modes(s, cases, res, 4);
    if (s->paper_table) by_amplitude(s, &res[0]);
    else study_claim(s, "Section 6: dropping small-amplitude modes", "section 6", "the model is not Table 1", STUDY_NA);
    fprintf(s->report, "\n### Fig. 20: the selection against the frequency of interest\n");
    scan_chart(s, s->mu, "fig20a_scan_cw", "Fig. 20a: selected modes against the frequency of interest, clockwise", "pin3");
    scan_chart(s, -s->mu, "fig20b_scan_acw", "Fig. 20b: selected modes against the frequency of interest, anticlockwise",
               "pin2");
}
