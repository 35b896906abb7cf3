/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of the perturbation harness (perturb.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/perturb.h"
#include "testutil.h"
#ifdef _OPENMP
#include <omp.h>
#endif

/* Property: the numerical clouds agree with the first-order prediction kappa REL |z| within a factor of
 * 10 for every root whose cloud stays in the linear regime (prediction below 1e-3 |z|), on the paper's E1. */
static void clouds_match_condition(fiv_test_t *t, const fiv_perturb_t *r)
{
    long bad = 0, checked = 0;
    for (long i = 0; i < r->n; i++) {
        double pred = r->pred_numerical[i], got = r->spread[FIV_CLOUD_NUMERICAL][i];
        if (!(pred < 1e-3 * cabs(r->nominal[i])) || pred == 0) continue;
        checked++;
        if (!(got <= 10 * pred && got >= pred / 10)) {
            bad++;
            fprintf(stderr, "root %ld: spread %.3e predicted %.3e\n", i, got, pred);
        }
    }
    FIV_CHECK(t, checked > 40 && bad == 0, "%ld of %ld roots outside a factor 10 of kappa REL |z|", bad, checked);
}

/* Property: a small parameter range moves each root by |dz/dtheta| times the range (first order), so
 * the physical spread of mu = 0.5 +- 1e-7 matches the prediction to 1%, root by root. */
static void derivative_matches_solves(fiv_test_t *t, const fiv_perturb_t *r)
{
    long bad = 0;
    for (long i = 0; i < r->n; i++) {
        double pred = r->pred_physical[i], got = r->spread[FIV_CLOUD_PHYSICAL][i];
        if (pred < 1e-12 * cabs(r->nominal[i])) continue; /* roots mu does not move (exact pole factors) */
        if (fabs(got - pred) > 0.01 * pred) {
            bad++;
            fprintf(stderr, "root %ld: physical spread %.6e, |dz/dmu| dmu %.6e\n", i, got, pred);
        }
    }
    FIV_CHECK(t, bad == 0, "%ld roots where dz/dtheta disagrees with the exact solves", bad);
}

/* Property: the verdict is read from the two spreads with the thresholds perturb.h states, the ratio
 * N/P against FIV_PERTURB_RESOLVED and 1, on both sides of each boundary; no physical cloud and a zero
 * physical spread are said as such. */
static void verdict_thresholds(fiv_test_t *t)
{
    double num[] = {0.0999, 0.1, 0.999, 1.0, 5.0, 1.0}, phys[] = {1, 1, 1, 1, 1, 0};
    fiv_verdict_t want[] = {FIV_VERDICT_RESOLVED, FIV_VERDICT_MARGINAL, FIV_VERDICT_MARGINAL,
                                    FIV_VERDICT_LIMITED,  FIV_VERDICT_LIMITED,  FIV_VERDICT_LIMITED};
    fiv_perturb_t r;
    memset(&r, 0, sizeof r);
    r.n = 6;
    r.spread[FIV_CLOUD_NUMERICAL] = num;
    r.spread[FIV_CLOUD_PHYSICAL] = phys;
    r.members[FIV_CLOUD_PHYSICAL] = 1;
    for (long i = 0; i < r.n; i++)
        FIV_CHECK(t, fiv_perturb_verdict(&r, i) == want[i], "spreads %g, %g: %s", num[i], phys[i],
                  fiv_verdict_name(fiv_perturb_verdict(&r, i)));
    r.members[FIV_CLOUD_PHYSICAL] = 0;
    FIV_CHECK(t, fiv_perturb_verdict(&r, 0) == FIV_VERDICT_NONE, "no physical cloud: %s",
              fiv_verdict_name(fiv_perturb_verdict(&r, 0)));
    FIV_CHECK(t, !strcmp(fiv_verdict_name(FIV_VERDICT_LIMITED), "numerically-limited"), "name %s",
              fiv_verdict_name(FIV_VERDICT_LIMITED));
}

typedef struct {
    long calls, last, total, backwards;
} progress_seen_t;

static void on_progress(void *ctx, long done, long total)
{
    progress_seen_t *p = ctx;
    p->backwards += done < p->last;
    p->calls++, p->last = done, p->total = total;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_perturb");
    verdict_thresholds(&t);
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    fiv_perturb_opts_t o;
    fiv_perturb_opts_default(&o);
    o.trials = 24;
    o.nvary = 1;
    fiv_vary_parse(&o.vary[0], "mu=0.4999999:0.5000001", NULL);
    o.samples = 3;
    fiv_perturb_t r1, r2;
    fiv_err_t err;
    o.threads = 1;
    progress_seen_t seen = {0, 0, 0, 0};
    o.progress = on_progress;
    o.progress_ctx = &seen;
#ifdef _OPENMP
    omp_set_num_threads(3);
#endif
    int rc1 = fiv_perturb_run(&r1, &m, FIV_FUNC_E1, &o, &err);
    /* Property: progress is the caller's callback, once per perturbed solve, counting up to all of them */
    FIV_CHECK(&t, seen.calls == 27 && seen.last == 27 && seen.total == 27 && !seen.backwards,
              "progress: %ld calls, last %ld of %ld, %ld backwards", seen.calls, seen.last, seen.total, seen.backwards);
#ifdef _OPENMP
    /* Property: threads are this call's option, not state left in the process */
    FIV_CHECK(&t, omp_get_max_threads() == 3, "fiv_perturb_run with 1 thread left OpenMP at %d threads",
              omp_get_max_threads());
#endif
    o.progress = NULL;
    o.threads = 2;
    int rc2 = fiv_perturb_run(&r2, &m, FIV_FUNC_E1, &o, &err);
    FIV_CHECK(&t, rc1 == 0 && rc2 == 0, "perturb failed: %s", err.msg);
    if (rc1 == 0 && rc2 == 0) {
        /* Property: the same seed gives the same clouds, bit for bit, on 1 and on 2 threads. */
        int same = r1.n == r2.n;
        for (int k = 0; k < FIV_CLOUDS && same; k++)
            same = r1.members[k] == r2.members[k] &&
                   !memcmp(r1.cloud[k], r2.cloud[k], sizeof(double complex) * (size_t)(r1.members[k] * r1.n));
        FIV_CHECK(&t, same, "clouds differ between 1 and 2 threads%s", "");
        clouds_match_condition(&t, &r1);
        derivative_matches_solves(&t, &r1);
        fiv_perturb_clear(&r1);
        fiv_perturb_clear(&r2);
    }
    /* Property: a well-conditioned model (three modes, D) shows clouds at the rounding level only. */
    fiv_model_t m3;
    fiv_test_table1_model(&m3, "-0.5", "inf", "0", "0.005");
    fiv_table_t sel;
    fiv_table_select(&sel, &m3.table, "pin2,pin3,disc5", -INFINITY, INFINITY, &err);
    fiv_model_t small;
    fiv_model_init(&small, &sel, &m3.c, &err);
    o.nvary = 0;
    if (fiv_perturb_run(&r1, &small, FIV_FUNC_D, &o, &err) == 0) {
        double worst = 0;
        for (long i = 0; i < r1.n; i++) worst = fmax(worst, r1.spread[0][i] / cabs(r1.nominal[i]));
        FIV_CHECK(&t, worst < 1e-14, "well-conditioned model: relative cloud %.3e", worst);
        fiv_perturb_clear(&r1);
    }
    /* Bad --vary specifications are refused with a message. */
    fiv_vary_t v;
    FIV_CHECK(&t, fiv_vary_parse(&v, "mu=0.6:0.4", &err) == FIV_EINPUT, "reversed range accepted%s", "");
    FIV_CHECK(&t, fiv_vary_parse(&v, "speed=1:2", &err) == FIV_EINPUT, "unknown parameter accepted%s", "");
    FIV_CHECK(&t, fiv_vary_parse(&v, "mu", &err) == FIV_EINPUT, "missing range accepted%s", "");
    fiv_table_clear(&sel);
    fiv_model_clear(&small);
    fiv_model_clear(&m3);
    fiv_model_clear(&m);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
