/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study [model options] [--samples N] [--out DIR]: the paper's study of a modal table (Table 1 by
 * default) with certified roots, as DIR/report.md with its charts and the CSV they were drawn from.
 * This file is its options (their table) and what it hands to the study itself, study_run (study_report.c). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fiv/params.h"
#include "study_util.h"

typedef struct {
    cli_model_opts_t mo;
    const char *dir;
    long samples;
} study_args_t;

static void defaults(void *p)
{
    study_args_t *a = p;
    a->dir = "out";
    a->samples = 11;
}

#define A(field) offsetof(study_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "samples", .metavar = "N", .kind = CLI_INT, .offset = A(samples), .lo = 2, .hi = 101, .def = "11",
     .help = "values per axis of each parameter cloud (|mu| and one mode's frequency on an N x N grid)"},
    {.name = "out", .metavar = "DIR", .kind = CLI_TEXT, .offset = A(dir), .def = "out", .domain = "a folder fiv may write",
     .help = "the report's folder: report.md, its charts and the CSV they were drawn from"},
    {0}};

/* Whether contact parameter name was given. */
static int given(const cli_model_opts_t *mo, const char *name)
{
    return (mo->given >> (fiv_param_find(name) - fiv_param_table)) & 1u;
}

/* What the study needs of the options besides their own domains. */
static int check(const study_args_t *a, fiv_err_t *err)
{
    if (given(&a->mo, "kn") && a->mo.c.kn.is_inf)
        return fiv_err_set(err, FIV_EINPUT, "--kn: the study needs a finite contact stiffness (it adds rigid contact "
                           "itself)");
    if (given(&a->mo, "epsN0") && a->mo.c.epsN0.d == 0)
        return fiv_err_set(err, FIV_EINPUT, "--epsN0: the study needs epsN0 > 0 (it adds constant friction itself)");
    if (a->mo.c.mu.d == 0) return fiv_err_set(err, FIV_EINPUT, "--mu: must not be 0 (the study varies |mu| by +-20 %%)");
    return FIV_OK;
}

static int run(void *p)
{
    const study_args_t *o = p;
    fiv_err_t err;
    study_t *s = calloc(1, sizeof *s); /* large (the claims table): not on the stack */
    if (!s) {
        fiv_err_set(&err, FIV_ENOMEM, "out of memory");
        goto bad;
    }
    if (check(o, &err)) goto bad;
    fiv_model_t m;
    if (cli_model_build(&m, &o->mo, &err)) goto bad;
    int rc = fiv_table_copy(&s->table, &m.table);
    fiv_model_clear(&m);
    if (rc) {
        fiv_err_set(&err, FIV_ENOMEM, "out of memory");
        goto bad;
    }
    s->paper_table = !o->mo.model_path && !o->mo.modes && !isfinite(o->mo.fmin) && !isfinite(o->mo.fmax);
    s->source = o->mo.model_path ? o->mo.model_path : "data/butlin_woodhouse_table1.csv (compiled in)";
    snprintf(s->zeta, sizeof s->zeta, "%s", o->mo.c.zeta.text);
    s->mu = fabs(o->mo.c.mu.d);
    snprintf(s->kn, sizeof s->kn, "%s", given(&o->mo, "kn") ? o->mo.c.kn.text : "2e6");
    snprintf(s->eps, sizeof s->eps, "%s", given(&o->mo, "epsN0") ? o->mo.c.epsN0.text : "10");
    s->reduced_poles = o->mo.reduced_poles;
    s->samples = o->samples;
    cli_outdir_t od;
    if (cli_outdir_begin(&od, o->dir, &err)) {
        fiv_table_clear(&s->table);
        goto bad;
    }
    s->out = &od;
    rc = study_run(s, &err);
    study_cache_clear(s);
    fiv_table_clear(&s->table);
    if (rc) {
        cli_outdir_abort(&od);
        goto bad;
    }
    if (cli_outdir_commit(&od, &err)) goto bad;
    fprintf(stderr, "fiv study: wrote %s/report.md with %ld charts and %ld claims\n", od.final, s->nfig, s->nclaims);
    free(s);
    return EXIT_CERTIFIED;
bad:
    free(s);
    fprintf(stderr, "fiv study: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

static const char *const refused[] = {"kt", "function", NULL};
static const cli_model_default_t study_defaults[] = {
    {"kn", "2e6; finite here, rigid contact is studied beside it"},
    {"epsN0", "10; > 0 here, constant friction is studied beside it"},
    {NULL, NULL}};

const cli_command_t cli_cmd_study = {
    .name = "study",
    .summary = "the paper's study, figure by figure (Table 1, or --model) as out/report.md with charts",
    .usage = "[model options] [--samples N] [--out DIR]",
    .about = "Redoes Butlin and Woodhouse's study with certified roots, figure by figure and claim by claim: nominal "
             "roots, local against global models, consecutive three-mode models, numerical against physical "
             "sensitivity (Fig. 17), the unknown damping, root loci and mode reduction, each figure with a verdict "
             "computed from certified discs, as report.md with its charts and the CSV they were drawn from. The model "
             "options give it another modal table (then the report says which of the paper's mode-by-mode checks do "
             "not apply), the damping, the nominal |mu| (both directions are always studied) and the finite contact "
             "(kt = kn; by default kn = 2e6 N/m and epsN0 = 10 N s/m, studied beside rigid contact and constant "
             "friction).",
    .opts = opts,
    .model = 1,
    .model_refused = refused,
    .model_refused_why = "the study sets kt = kn and uses D, E1 and E2 figure by figure",
    .model_defaults = study_defaults,
    .args_size = sizeof(study_args_t),
    .defaults = defaults,
    .run = run,
};
