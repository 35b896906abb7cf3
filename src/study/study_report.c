/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: the report around the parts: its header (which model, which settings, which of the paper's
 * checks apply), the parts in order, the claims table with its verdict counts, and the time taken. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_parts.h"

static void header(study_t *s, FILE *out)
{
    long own = 0;
    for (size_t j = 0; j < s->table.n; j++) own += s->table.modes[j].has_zeta != 0;
    char own_zeta[160];
    if (own) snprintf(own_zeta, sizeof own_zeta, "Modal damping: the table's own zeta column for %ld of its %zu modes; "
                      "for the rest uniform", own, s->table.n);
    else snprintf(own_zeta, sizeof own_zeta, "Uniform modal damping");
    fprintf(out, "# fiv study: Butlin & Woodhouse, \"Friction-induced vibration: should low-order models be "
                       "believed?\", with certified roots\n\n");
    fprintf(out, "Model: %zu modes (%.0f Hz .. %.0f Hz) from %s%s. s = i omega; growth = Re s (1/s, > 0 unstable), "
                       "frequency = Im s / 2 pi (Hz); mu > 0 clockwise, < 0 anticlockwise, nominal |mu| = %g. %s "
                       "zeta = %s (the paper gives none). Finite contact: kn = kt = %s N/m; velocity-"
                       "dependent friction: epsN0 = %s N s/m. Every root is certified: an inclusion disc proven to hold "
                       "exactly that root of the exact model; a root is *unstable* only when its whole disc lies in "
                       "Re s > 0, *stable* when it lies in Re s < 0, otherwise *marginal*. Parameter clouds: %ld values "
                       "per varied parameter.%s\n",
            s->table.n, s->table.modes[0].f_hz.d, s->table.modes[s->table.n - 1].f_hz.d, s->source,
            s->paper_table ? " (Table 1 of the paper)" : "", s->mu, own_zeta, s->zeta, s->kn, s->eps, s->samples,
            s->charts ? "" : " gnuplot was not found: charts skipped.");
    if (!s->paper_table)
        fprintf(out, "\n**Not Table 1.** The checks that name Table 1's modes (Figs. 6-14, section 6) and the "
                           "paper's mode selections do not apply and are marked *not applicable*; the generic parts (Fig. "
                           "2, the loci, consecutive triples, Fig. 17 and the central question, the reduction at 1, 3 and "
                           "11 kHz, Fig. 20) run on this model.\n");
    if (s->paper_table && (s->mu != 0.5 || strcmp(s->kn, "2e6") || strcmp(s->eps, "10") || strcmp(s->zeta, "0.005")))
        fprintf(out, "\n**Settings differ from the paper's** (|mu| 0.5, kn = kt = 2e6, epsN0 = 10; zeta 0.005 is "
                           "fiv's default): the verdicts against the paper are for these settings.\n");
    fprintf(out, "\nContents: [1. Fig. 2](#nominal); [2. Figs. 3-5](#loci); [3. Figs. 6-14](#local); [4. Figs. 15-16]"
                 "(#consecutive); [5. Fig. 17 and the central question](#central); [5b. the double pipeline](#pipeline); "
                 "[6. Figs. 18-21](#reduction); [7. fiv's own checks](#own); [8. damping](#damping); [the claims "
                 "table](#claims).\n");
    fprintf(out, "\nWhat the paper discusses without a figure: [E2's loci and reduced models](#e2); [eq. 16](#eq16); "
                 "[mode sets of sections 4.1-4.2](#modesets); [kn and epsN0 at high frequency](#highfreq); [Table 1's "
                 "disc rows as doublets](#doublets).\n");
}

/* The claims' line of the answer: the counts, and the claims not reproduced by name. */
static void answer_predictions(study_t *s, const long *count)
{
    char names[600] = "";
    for (long k = 0; k < s->nclaims; k++) {
        if (s->claims[k].v != STUDY_NOT) continue;
        const char *t = s->claims[k].text + 2, *e = strpbrk(t, ":|"); /* the claim's figure or section */
        size_t l = strlen(names);
        if (e && l + 8 < sizeof names)
            snprintf(names + l, sizeof names - l, "%s%.*s", l ? "; " : "", (int)(e - t), t);
    }
    study_answer(s, STUDY_ANSWER_PREDICTIONS, "The paper's predictions: of %ld claims, %ld reproduced, %ld partly, %ld "
                 "not reproduced (%s) ([claims](#claims)).", s->nclaims, count[STUDY_REPRODUCED], count[STUDY_PARTLY],
                 count[STUDY_NOT], names[0] ? names : "none");
}

static void answer(study_t *s, FILE *out)
{
    fprintf(out, "\n## The answer\n\n");
    for (int k = 0; k < STUDY_ANSWERS; k++)
        if (s->answer[k][0]) fprintf(out, "- %s\n", s->answer[k]);
}

int study_run(study_t *s, fiv_err_t *err)
{
    s->charts = plot_available();
    FILE *file = cli_outdir_open(s->out, "report.md");
    if (!file) return FIV_OK; /* the failure is kept in the folder: commit says it */
    /* the parts write into memory: "The answer", their summary, goes first and is known last */
    char *body = NULL;
    size_t len = 0;
    s->report = open_memstream(&body, &len);
    if (!s->report) {
        cli_outdir_fail(s->out, "report.md", errno);
        fclose(file);
        return FIV_OK;
    }
    struct {
        const char *name;
        void (*run)(study_t *);
    } parts[] = {{"Fig. 2", study_part_nominal},           {"Figs. 3-5", study_part_loci},
                 {"Figs. 6-14", study_part_local},         {"Figs. 15-16", study_part_consecutive},
                 {"Fig. 17", study_part_numerics},         {"double pipeline", study_part_pipeline},
                 {"Figs. 18-21", study_part_reduction},
                 {"checks and damping", study_part_checks},
                 {"E2", study_part_e2},                   {"eq. 16", study_part_significance},
                 {"mode sets", study_part_modesets},       {"kn and epsN0 at high frequency", study_part_highfreq},
                 {"doublets", study_part_doublets}};
    double times[sizeof parts / sizeof *parts];
    size_t np = sizeof parts / sizeof *parts;
    for (size_t k = 0; k < np; k++) {
        double t0 = study_now();
        if (cli_outdir_ok(s->out)) parts[k].run(s); /* after a write failed, nothing more is computed */
        times[k] = study_now() - t0;
    }
    long count[4] = {0, 0, 0, 0};
    for (long k = 0; k < s->nclaims; k++) count[s->claims[k].v]++;
    fprintf(s->report, "\n<a id=\"claims\"></a>\n\n## The paper's claims\n\nEach row: the paper's own statement (section, figure), what fiv finds "
                       "with certified roots, and the verdict computed from those numbers. %ld claims: %ld reproduced, "
                       "%ld partly, %ld not reproduced, %ld not applicable.\n\n", s->nclaims, count[STUDY_REPRODUCED], count[STUDY_PARTLY],
            count[STUDY_NOT], count[STUDY_NA]);
    fprintf(s->report, "Rules (verdict.h): a claim of separate checks is reproduced when all pass, partly when at least "
                       "%.0f %% do; a claim of how often is reproduced at a share of %.0f %%, partly at %.0f %%; \"greater\" "
                       "is reproduced at a ratio of %g, partly above 1; a local model's claim is not reproduced when its "
                       "instability is not as the paper says (a missed instability needs the global model unstable at "
                       "%.0f %% of the grid points, near the frequency named within %.0f %%), partly when the agreement "
                       "word does not fit, when more than %.0f %% of its unstable points are its own, when it misses an "
                       "instability within %.0f %% outside its band, or when the nominal point differs.\n\n",
            100 * FIV_CLAIM_PARTLY_SHARE, 100 * FIV_CLAIM_SHARE_REPRODUCED, 100 * FIV_CLAIM_SHARE_PARTLY,
            FIV_CLAIM_GREATER, 100 * FIV_CLAIM_MIN_UNSTABLE_SHARE, 100 * FIV_CLAIM_AT_HZ, 100 * FIV_CLAIM_FALSE_SHARE,
            100 * FIV_CLAIM_NEAR_BAND);
    fprintf(s->report, "| claim | the paper | fiv finds | verdict |\n|---|---|---|---|\n");
    for (long k = 0; k < s->nclaims; k++) fprintf(s->report, "%s\n", s->claims[k].text);
    fprintf(s->report, "\n## Time taken\n\n| part | seconds |\n|---|---|\n");
    for (size_t k = 0; k < np; k++) fprintf(s->report, "| %s | %.1f |\n", parts[k].name, times[k]);
    fprintf(s->report, "\n%ld charts.\n", s->nfig);
    answer_predictions(s, count);
    if (fclose(s->report)) cli_outdir_fail(s->out, "report.md", errno);
    s->report = NULL;
    header(s, file);
    answer(s, file);
    if (body && fwrite(body, 1, len, file) != len) cli_outdir_fail(s->out, "report.md", errno);
    free(body);
    fclose(file); /* a failure is kept in the folder */
    (void)err;
    return FIV_OK;
}
