/* fiv study [model options] [--samples N] [--out DIR]: the paper's study of a modal table (Table 1 by
 * default) with certified roots, as DIR/report.md with its charts and the CSV they were drawn from.
 * This file only reads the options; the study itself is study_run (study_report.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "study_util.h"

typedef struct {
    const char *dir;
    cli_model_opts_t mo;
    int table_changed;        /* --model, --modes, --fmin or --fmax */
    const char *kn, *eps;     /* as given, or NULL */
    long samples;
} study_opts_t;

static int parse(study_opts_t *o, int argc, char **argv, fiv_err_t *err)
{
    memset(o, 0, sizeof *o);
    o->dir = "out";
    o->samples = 11;
    cli_model_opts_default(&o->mo);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        if (!strcmp(a, "--out")) {
            if (!(v = cli_value(argc, argv, &i, err))) return FIV_EINPUT;
            o->dir = v;
            continue;
        }
        if (!strcmp(a, "--samples")) {
            if (!(v = cli_value(argc, argv, &i, err)) || cli_parse_long(&o->samples, "--samples", v, 2, 101, err))
                return FIV_EINPUT;
            continue;
        }
        if (!strcmp(a, "--kt") || !strcmp(a, "--function"))
            return fiv_err_set(err, FIV_EINPUT, "%s: not a study option (the study sets kt = kn and uses D, E1 and E2 "
                               "figure by figure)", a);
        int at = i, rc = cli_model_opt(&o->mo, argc, argv, &i, err);
        if (rc < 0) return FIV_EINPUT;
        if (rc == 0) return fiv_err_set(err, FIV_EINPUT, "unknown option '%s'", a);
        if (!strcmp(a, "--model") || !strcmp(a, "--modes") || !strcmp(a, "--fmin") || !strcmp(a, "--fmax"))
            o->table_changed = 1;
        if (!strcmp(a, "--kn")) o->kn = argv[at + 1];
        if (!strcmp(a, "--epsN0")) o->eps = argv[at + 1];
    }
    if (o->mo.c.kn.is_inf && o->kn)
        return fiv_err_set(err, FIV_EINPUT, "--kn: the study needs a finite contact stiffness (it adds rigid contact "
                           "itself)");
    if (o->eps && o->mo.c.epsN0.d == 0)
        return fiv_err_set(err, FIV_EINPUT, "--epsN0: the study needs epsN0 > 0 (it adds constant friction itself)");
    if (o->mo.c.mu.d == 0) return fiv_err_set(err, FIV_EINPUT, "--mu: must not be 0 (the study varies |mu| by +-20 %%)");
    return FIV_OK;
}

int cmd_study(int argc, char **argv)
{
    fiv_err_t err;
    study_opts_t o;
    study_t *s = calloc(1, sizeof *s); /* large (the claims table): not on the stack */
    if (!s) {
        fiv_err_set(&err, FIV_ENOMEM, "out of memory");
        goto bad;
    }
    if (parse(&o, argc, argv, &err)) goto bad;
    fiv_model_t m;
    if (cli_model_build(&m, &o.mo, &err)) goto bad;
    int rc = fiv_table_copy(&s->table, &m.table);
    fiv_model_clear(&m);
    if (rc) {
        fiv_err_set(&err, FIV_ENOMEM, "out of memory");
        goto bad;
    }
    s->paper_table = !o.table_changed;
    s->source = o.mo.model_path ? o.mo.model_path : "data/butlin_woodhouse_table1.csv (compiled in)";
    snprintf(s->zeta, sizeof s->zeta, "%s", o.mo.c.zeta.text);
    s->mu = fabs(o.mo.c.mu.d);
    snprintf(s->kn, sizeof s->kn, "%s", o.kn ? o.mo.c.kn.text : "2e6");
    snprintf(s->eps, sizeof s->eps, "%s", o.eps ? o.mo.c.epsN0.text : "10");
    s->reduced_poles = o.mo.reduced_poles;
    s->samples = o.samples;
    cli_outdir_t od;
    if (cli_outdir_begin(&od, o.dir, &err)) {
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
