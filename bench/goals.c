/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The goals tables of RESULTS.md (report.h): issue 14's (certified at floating-point speed), issue 15's
 * (MPSolve's own suite) and the earlier goals still measured. Each row: the figure this run measured,
 * the goal, and whether it was met; a goal whose rows did not run says "not measured". */
#include <math.h>
#include <string.h>

#include "report.h"

/* The last full run before issue 15 (commit f54aae2): fiv/MPSolve on E1_cw, E1_acw at 16 digits. */
#define E1_RATIO_BEFORE 0.49

typedef struct {
    char txt[1200]; /* the measured figures, "; " between polynomials */
    size_t k;
    int measured, ok;
} goal_t;

static void goal_init(goal_t *g)
{
    memset(g, 0, sizeof *g);
    g->ok = 1;
}

static void goal_add(goal_t *g, const char *s)
{
    if (g->k < sizeof g->txt - 1) g->k += (size_t)snprintf(g->txt + g->k, sizeof g->txt - g->k, "%s%s", g->k ? "; " : "", s);
}

static void goal_row(FILE *md, const char *what, const goal_t *g, const char *target)
{
    fprintf(md, "| %s | %s | %s | %s |\n", what, g->measured ? g->txt : "not measured in this run", target,
            !g->measured ? "not measured" : g->ok ? "yes" : "**no**");
}

/* num / den on polynomial pi (medians), with the range the spreads allow, into g; ok when num certified
 * every root and the ratio is at most goal. */
static void ratio_goal(goal_t *g, const bench_set_t *set, long pi, const bench_row_t *num, const bench_row_t *den,
                       double goal)
{
    char s[400], a[32], b[32], c[32], d[32], e[32], st[300];
    if (!num) return;
    g->measured = 1;
    if (num->status != RUN_OK) {
        snprintf(s, sizeof s, "%s: %s did not finish (%.100s)", set->p[pi].name, num->s.label, bench_status_text(st, num));
        g->ok = 0;
    } else if (den && den->status == RUN_TIMEOUT) { /* the ratio is below fiv's time over the peer's limit */
        double bound = num->t_med / den->limit;
        snprintf(s, sizeof s, "%s: **< %s** (%s %s ms; %s gave no result within its %.0f s limit)", set->p[pi].name,
                 bench_fmt_ratio(a, bound), num->s.label, bench_fmt_ms(b, num->t_med), den->s.label, den->limit);
        if (!(bound <= goal)) g->ok = 0;
    } else if (!den || den->status != RUN_OK) {
        snprintf(s, sizeof s, "%s: %s %s ms; %s: %.200s", set->p[pi].name, num->s.label, bench_fmt_ms(a, num->t_med),
                 den ? den->s.label : "the peer", den ? bench_status_text(st, den) : "not run");
        g->ok = 0; /* no ratio: not shown to be met */
    } else {
        double x = num->t_med / den->t_med;
        snprintf(s, sizeof s, "%s: **%s** (%s–%s; %s %s ms / %s %s ms)%s", set->p[pi].name, bench_fmt_ratio(a, x),
                 bench_fmt_ratio(b, num->t_min / den->t_max), bench_fmt_ratio(c, num->t_max / den->t_min), num->s.label,
                 bench_fmt_ms(d, num->t_med), den->s.label, bench_fmt_ms(e, den->t_med),
                 num->s.certifying && !num->all_claimed ? ", **not every root certified**" : "");
        if (!(x <= goal) || (num->s.certifying && !num->all_claimed)) g->ok = 0;
    }
    goal_add(g, s);
}

/* MPSolve's fastest at 16 digits on pi, the one that claimed every root if any did. */
static const bench_row_t *mps16(const bench_results_t *res, long pi) { return bench_peer_best(res, pi, "mpsolve", 16); }

static void issue14(FILE *md, const bench_results_t *res, const bench_set_t *set, const bench_series_t *S, long ns)
{
    char s[600], a[32], b[32], c[32], d[32], st[300];
    goal_t g;
    fprintf(md, "### Issue 14's goals: certified at floating-point speed\n\n| goal | measured (medians; range: fastest "
                "over slowest run and the reverse) | goal | met |\n|---|---|---|---|\n");
    goal_init(&g);
    for (long pi = 0; pi < set->n; pi++)
        if (!strncmp(set->p[pi].name, "E1_", 3) && !strcmp(set->p[pi].family, "paper"))
            ratio_goal(&g, set, pi, bench_find_row(res, pi, "fiv modal 16d"), mps16(res, pi), 0.1);
    goal_row(md, "Certified 16-digit roots of the paper's E1 from the model (fiv modal 16d) against MPSolve's fastest", &g,
             "≤ 0.1");

    goal_init(&g);
    long s128 = bench_poly_index(set, "synth128_E1");
    if (s128 >= 0)
        ratio_goal(&g, set, s128, bench_find_row(res, s128, "fiv modal 16d"), bench_find_row(res, s128, "mpsolve s 16d"), 0.1);
    goal_row(md, "The synthetic 128-mode E1 (degree 513) from its model (fiv modal 16d) against MPSolve secsolve", &g, "≤ 0.1");

    goal_init(&g);
    long s500 = bench_poly_index(set, "synth500_E1");
    const bench_row_t *m500 = s500 >= 0 ? bench_find_row(res, s500, "fiv modal 16d") : NULL;
    if (m500) {
        g.measured = 1;
        if (m500->status != RUN_OK) {
            snprintf(s, sizeof s, "fiv modal 16d did not finish (%.200s)", bench_status_text(st, m500));
            g.ok = 0;
        } else {
            snprintf(s, sizeof s, "%ld of %ld roots certified to 16 digits in **%.2f s** (%.2f–%.2f s, %ld runs; CPU %.2f s, "
                                  "%s)", m500->acc.claimed, set->p[s500].degree, m500->t_med, m500->t_min, m500->t_max,
                     m500->reps, m500->cpu_med, m500->info);
            g.ok = m500->all_claimed && m500->t_med < 2.0;
        }
        goal_add(&g, s);
        const bench_row_t *ms = bench_find_row(res, s500, "mpsolve s 16d");
        if (!ms) snprintf(s, sizeof s, "MPSolve not run in this run (quick: MPSolve above degree 513 takes minutes)");
        else if (ms->status == RUN_OK)
            snprintf(s, sizeof s, "beside it MPSolve secsolve: %.1f s (%ld run%s, %ld of %ld roots claimed; fiv/MPSolve %s)",
                     ms->t_med, ms->reps, ms->reps == 1 ? "" : "s", ms->acc.claimed, set->p[s500].degree,
                     m500->status == RUN_OK ? bench_fmt_ratio(a, m500->t_med / ms->t_med) : "n/a");
        else snprintf(s, sizeof s, "beside it MPSolve secsolve: %.200s", bench_status_text(st, ms));
        goal_add(&g, s);
    }
    goal_row(md, "A synthetic 500-mode model (degree 2001): every root certified to 16 digits (fiv modal 16d), MPSolve's "
                 "time beside it", &g, "< 2 s, every root");

    goal_init(&g);
    for (long pi = 0; pi < set->n; pi++) {
        if (set->p[pi].degree != 65) continue;
        const bench_row_t *d = bench_find_row(res, pi, "fiv double");
        ratio_goal(&g, set, pi, d, bench_find_row(res, pi, "gsl companion"), 1.0);
        if (d && d->status == RUN_OK && d->acc.with_radius < set->p[pi].degree) {
            snprintf(s, sizeof s, "%s: fiv double gave discs for only %ld of %ld roots", set->p[pi].name, d->acc.with_radius,
                     set->p[pi].degree);
            goal_add(&g, s);
            g.ok = 0;
        }
    }
    goal_row(md, "`fiv roots --method double` with its certified discs (fiv double) against GSL's companion solve at degree 65",
             &g, "≤ 1.0");

    goal_init(&g);
    for (long pi = 0; pi < set->n; pi++) {
        const bench_row_t *p = bench_find_row(res, pi, "fiv perturb 100");
        if (!p) continue;
        g.measured = 1;
        if (p->status != RUN_OK) {
            snprintf(s, sizeof s, "%s: did not finish (%.200s)", set->p[pi].name, bench_status_text(st, p));
            g.ok = 0;
        } else {
            snprintf(s, sizeof s, "%s: **%s ms** (%s–%s ms, CPU %s ms; %s)", set->p[pi].name, bench_fmt_ms(a, p->t_med),
                     bench_fmt_ms(b, p->t_min), bench_fmt_ms(c, p->t_max), bench_fmt_ms(d, p->cpu_med), p->info);
            if (!(p->t_med <= 0.1)) g.ok = 0;
        }
        goal_add(&g, s);
    }
    goal_row(md, "`fiv perturb` with 100 noise trials and 21 samples on E1 (median wall time)", &g, "≤ 0.1 s");

    goal_init(&g);
    const bench_series_t *m = bench_series_of(S, ns, "fiv modal 16d");
    if (m && m->n >= 2) {
        g.measured = 1;
        size_t k = (size_t)snprintf(s, sizeof s, "slope **%.3f** over degrees ", m->slope);
        for (long j = 0; j < m->n && k < sizeof s - 16; j++)
            k += (size_t)snprintf(s + k, sizeof s - k, "%s%.0f", j ? ", " : "", m->x[j]);
        double lo = m->x[0], hi = m->x[m->n - 1];
        if (lo > 65 || hi < 2001) {
            snprintf(s + k, sizeof s - k, " (not the whole range 65..2001)");
            g.ok = 0;
        }
        g.ok = g.ok && m->slope <= 2.1;
        goal_add(&g, s);
    }
    goal_row(md, "fiv modal's time against degree, 65 to 2001 (synthetic p_E1 of 16 to 500 modes; least-squares slope of log t "
                 "on log n)", &g, "≤ 2.1");

    goal_init(&g);
    long rows = 0, outside = 0, false_claims = 0;
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (strcmp(r->s.family, "fiv") || r->status != RUN_OK) continue;
        rows++;
        outside += r->acc.outside;
        false_claims += r->acc.false_claims;
    }
    if (rows) {
        g.measured = 1;
        g.ok = outside == 0 && false_claims == 0;
        snprintf(s, sizeof s, "over %ld fiv rows (every setting, every polynomial): %ld reference roots outside fiv's discs, "
                              "%ld roots claimed to the digits asked but wrong", rows, outside, false_claims);
        goal_add(&g, s);
    }
    goal_row(md, "Every certificate as strong as before: the held-out references find no root outside its disc and no wrong "
                 "digit", &g, "0 and 0");
    fprintf(md, "\n");
}

static void issue15(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    char s[900], a[32], st[300];
    bench_suite_t su[2];
    int have[2];
    static const long levels[2] = {16, 100};
    for (int l = 0; l < 2; l++) have[l] = bench_suite_summary(&su[l], res, set, levels[l]) == 0;
    fprintf(md, "### Issue 15's goals: ahead of MPSolve on its own suite\n\n| goal | measured | goal | met |\n|---|---|---|---|\n");
    goal_t g;
    goal_init(&g);
    for (int l = 0; l < 2; l++) {
        if (!have[l]) continue;
        g.measured = 1;
        snprintf(s, sizeof s, "%ld digits: every root certified on %ld of %ld%s%s", levels[l], su[l].polys - su[l].not_all_claimed,
                 su[l].polys, su[l].not_all_claimed ? "; not on: " : "", su[l].unclaimed);
        g.ok = g.ok && su[l].not_all_claimed == 0;
        goal_add(&g, s);
    }
    goal_row(md, "Every polynomial of MPSolve's suite: every root certified to the digits (fiv's claimed column all ticks)", &g,
             "all");
    goal_init(&g);
    for (int l = 0; l < 2; l++) {
        if (!have[l]) continue;
        g.measured = 1;
        snprintf(s, sizeof s, "%ld digits: %ld outside, %ld claimed but wrong", levels[l], su[l].outside, su[l].false_claims);
        g.ok = g.ok && su[l].outside == 0 && su[l].false_claims == 0;
        goal_add(&g, s);
    }
    goal_row(md, "No reference root outside fiv's disc on the suite", &g, "0");
    for (int l = 0; l < 2; l++) {
        goal_init(&g);
        if (have[l]) {
            g.measured = 1;
            snprintf(s, sizeof s, "fiv not faster on **%ld** of %ld%s%s", su[l].not_faster, su[l].polys,
                     su[l].not_faster ? ": " : "", su[l].slower);
            g.ok = su[l].not_faster == 0;
            goal_add(&g, s);
        }
        snprintf(s, sizeof s, "fiv's certified time ≤ MPSolve's fastest on every polynomial, %ld digits", levels[l]);
        goal_row(md, s, &g, "0 not faster");
        goal_init(&g);
        if (have[l]) {
            g.measured = 1;
            snprintf(s, sizeof s, "**%s** over %ld polynomials%s", bench_fmt_ratio(a, su[l].geomean), su[l].compared,
                     su[l].mps_failed ? " (not counted: those where MPSolve finished with neither algorithm)" : "");
            g.ok = su[l].geomean <= 0.5;
            goal_add(&g, s);
        }
        snprintf(s, sizeof s, "Geometric mean of fiv / MPSolve's fastest over the suite, %ld digits", levels[l]);
        goal_row(md, s, &g, "≤ 0.5");
    }
    /* MPSolve's failures on this machine: fiv right, well under a second */
    goal_init(&g);
    static const char *const hostile[] = {"issue3_cubic", "issue3_quadratic", "D_inf_cw"};
    for (int h = 0; h < 3; h++) {
        const bench_row_t *r = bench_row_named(res, set, hostile[h], "fiv aberth 16d");
        if (!r) continue;
        g.measured = 1;
        long n = set->p[r->poly].degree;
        if (r->status != RUN_OK) {
            snprintf(s, sizeof s, "%s: %.200s", hostile[h], bench_status_text(st, r));
            g.ok = 0;
        } else {
            snprintf(s, sizeof s, "%s: %s ms, %ld of %ld certified, %ld wrong", hostile[h], bench_fmt_ms(a, r->t_med),
                     r->acc.claimed, n, r->acc.n_wrong);
            g.ok = g.ok && r->all_claimed && r->acc.n_wrong == 0 && r->t_med < 0.1;
        }
        goal_add(&g, s);
    }
    goal_row(md, "MPSolve's failures on this machine (issue 3's cubic and quadratic, its SIGFPE on D_inf_cw.pol) solved right "
                 "in well under a second (fiv aberth 16d)", &g, "every root, < 0.1 s");
    goal_init(&g);
    for (long pi = 0; pi < set->n; pi++) {
        if (strncmp(set->p[pi].name, "E1_", 3) || strcmp(set->p[pi].family, "paper")) continue;
        bench_ratio_t q;
        bench_ratios(&q, res, pi, 16);
        ratio_goal(&g, set, pi, q.fiv, q.mps, E1_RATIO_BEFORE);
    }
    goal_row(md, "The paper's polynomials lose nothing: fiv's fastest certified on E1 against MPSolve's fastest, 16 digits", &g,
             "≤ 0.49 (before issue 15)");
    fprintf(md, "\n");
}

static void earlier(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    char s[400], a[32];
    fprintf(md, "### Earlier goals, still measured\n\n| goal | measured | goal | met |\n|---|---|---|---|\n");
    goal_t g;
    goal_init(&g);
    for (long pi = 0; pi < set->n; pi++) {
        if (strncmp(set->p[pi].name, "E1_", 3) || strcmp(set->p[pi].family, "paper")) continue;
        bench_ratio_t q;
        bench_ratios(&q, res, pi, 16);
        if (!q.fiv || !q.arb) continue;
        g.measured = 1;
        snprintf(s, sizeof s, "%s: %s (%s)", set->p[pi].name, bench_fmt_ratio(a, q.r_arb), q.fiv->s.label);
        g.ok = g.ok && q.r_arb <= 1.0 / 3.0;
        goal_add(&g, s);
    }
    goal_row(md, "fiv's fastest certified on E1 at least 3x faster than Arb's find+validate loop, 16 digits", &g, "≤ 0.333");
    goal_init(&g);
    static const char *const fams[] = {"paper", "synthetic", "classic"};
    for (int fi = 0; fi < 3; fi++) {
        double ku = -1;
        const char *where = "";
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->s.solver != SOLVER_FIV_DOUBLE || r->status != RUN_OK || strcmp(set->p[r->poly].family, fams[fi])) continue;
            if (!(r->acc.max_cond > 0)) continue; /* no condition numbers: a modal reference */
            if (r->acc.max_err_ku > ku) ku = r->acc.max_err_ku, where = set->p[r->poly].name;
        }
        if (ku < 0) continue;
        g.measured = 1;
        snprintf(s, sizeof s, "%s: %.3g (worst: %s)", fams[fi], ku, where);
        g.ok = g.ok && ku <= 16;
        goal_add(&g, s);
    }
    goal_row(md, "fiv double: each root's error within a small factor of kappa * 2^-53 (largest error / (kappa u), by family; "
                 "see *fiv's double Aberth* below)", &g, "≤ 16");
    fprintf(md, "\n");
}

void bench_goals(FILE *md, const bench_results_t *res, const bench_set_t *set, const bench_series_t *S, long ns)
{
    issue14(md, res, set, S, ns);
    issue15(md, res, set);
    earlier(md, res, set);
}
