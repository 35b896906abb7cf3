/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: the report around the parts: its header (which model, which settings, which of the paper's
 * checks apply), the parts in order, the claims table with its verdict counts, and the time taken. */
#include <math.h>
#include <string.h>

#include "study_parts.h"

static void header(study_t *s)
{
    fprintf(s->report, "# fiv study: Butlin & Woodhouse, \"Friction-induced vibration: should low-order models be "
                       "believed?\", with certified roots\n\n");
    fprintf(s->report, "Model: %zu modes (%.0f Hz .. %.0f Hz) from %s%s. s = i omega; growth = Re s (1/s, > 0 unstable), "
                       "frequency = Im s / 2 pi (Hz); mu > 0 clockwise, < 0 anticlockwise, nominal |mu| = %g. Uniform "
                       "modal damping zeta = %s (the paper gives none). Finite contact: kn = kt = %s N/m; velocity-"
                       "dependent friction: epsN0 = %s N s/m. Every root is certified: an inclusion disc proven to hold "
                       "exactly that root of the exact model; a root is *unstable* only when its whole disc lies in "
                       "Re s > 0, *stable* when it lies in Re s < 0, otherwise *marginal*. Parameter clouds: %ld values "
                       "per varied parameter.%s\n",
            s->table.n, s->table.modes[0].f_hz.d, s->table.modes[s->table.n - 1].f_hz.d, s->source,
            s->paper_table ? " (Table 1 of the paper)" : "", s->mu, s->zeta, s->kn, s->eps, s->samples,
            s->charts ? "" : " gnuplot was not found: charts skipped.");
    if (!s->paper_table)
        fprintf(s->report, "\n**Not Table 1.** The checks that name Table 1's modes (Figs. 6-14, section 6) and the "
                           "paper's mode selections do not apply and are marked *not applicable*; the generic parts (Fig. "
                           "2, the loci, consecutive triples, Fig. 17 and the central question, the reduction at 1, 3 and "
                           "11 kHz, Fig. 20) run on this model.\n");
    if (s->paper_table && (s->mu != 0.5 || strcmp(s->kn, "2e6") || strcmp(s->eps, "10") || strcmp(s->zeta, "0.005")))
        fprintf(s->report, "\n**Settings differ from the paper's** (|mu| 0.5, kn = kt = 2e6, epsN0 = 10; zeta 0.005 is "
                           "fiv's default): the verdicts against the paper are for these settings.\n");
    fprintf(s->report, "\nContents: 1. Fig. 2; 2. Figs. 3-5; 3. Figs. 6-14; 4. Figs. 15-16; 5. Fig. 17 and the central "
                       "question; 6. Figs. 18-21; 7. damping; the claims table.\n");
}

int study_run(study_t *s, fiv_err_t *err)
{
    s->charts = plot_available();
    s->report = cli_outdir_open(s->out, "report.md");
    if (!s->report) return FIV_OK; /* the failure is kept in the folder: commit says it */
    header(s);
    struct {
        const char *name;
        void (*run)(study_t *);
    } parts[] = {{"Fig. 2", study_part_nominal},           {"Figs. 3-5", study_part_loci},
                 {"Figs. 6-14", study_part_local},         {"Figs. 15-16", study_part_consecutive},
                 {"Fig. 17", study_part_numerics},         {"Figs. 18-21", study_part_reduction},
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
    fprintf(s->report, "\n## The paper's claims\n\nEach row: the paper's own statement (section, figure), what fiv finds "
                       "with certified roots, and the verdict computed from those numbers. %ld claims: %ld reproduced, "
                       "%ld partly, %ld not reproduced, %ld not applicable.\n\n| claim | the paper | fiv finds | verdict "
                       "|\n|---|---|---|---|\n", s->nclaims, count[STUDY_REPRODUCED], count[STUDY_PARTLY],
            count[STUDY_NOT], count[STUDY_NA]);
    for (long k = 0; k < s->nclaims; k++) fprintf(s->report, "%s\n", s->claims[k].text);
    fprintf(s->report, "\n## Time taken\n\n| part | seconds |\n|---|---|\n");
    for (size_t k = 0; k < np; k++) fprintf(s->report, "| %s | %.1f |\n", parts[k].name, times[k]);
    fprintf(s->report, "\n%ld charts.\n", s->nfig);
    fclose(s->report); /* a failure is kept in the folder */
    (void)err;
    return FIV_OK;
}
