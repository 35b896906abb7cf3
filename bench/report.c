/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The report (results.h): results.csv (every row), the charts (gnuplot scripts and their data under
 * charts/, drawn when gnuplot is installed, skipped with a message otherwise) and RESULTS.md, every
 * figure in it taken from this run. The ratio lines go to stdout. */
#include <complex.h>
#include <math.h>
#include <mpc.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_version.h>

#include "report.h"

#ifndef FIV_VERSION_STRING
#define FIV_VERSION_STRING "?"
#endif
#ifndef FIV_SOURCE_DIR
#define FIV_SOURCE_DIR "."
#endif
#ifndef FIV_BUILD_TYPE
#define FIV_BUILD_TYPE "?"
#endif

/* ---- machine ---- */

static void cpu_model(char *out, size_t n)
{
    snprintf(out, n, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return;
    char line[512];
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "model name", 10)) {
            char *c = strchr(line, ':');
            if (c) {
                c++;
                while (*c == ' ') c++;
                c[strcspn(c, "\n")] = 0;
                snprintf(out, n, "%s", c);
            }
            break;
        }
    fclose(f);
}

static void git_rev(char *out, size_t n)
{
    snprintf(out, n, "unknown commit");
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "git -C '%s' rev-parse --short HEAD 2>/dev/null && "
                              "git -C '%s' status --porcelain -- . ':(exclude)bench/RESULTS.md' "
                              "':(exclude)bench/results.csv' ':(exclude)bench/charts' 2>/dev/null | grep -q . && echo dirty",
             FIV_SOURCE_DIR, FIV_SOURCE_DIR); /* the run's own outputs, being rewritten, do not count */
    FILE *f = popen(cmd, "r");
    if (!f) return;
    char a[64] = "", b[64] = "";
    if (fgets(a, sizeof a, f)) a[strcspn(a, "\n")] = 0;
    if (fgets(b, sizeof b, f)) b[strcspn(b, "\n")] = 0;
    pclose(f);
    if (a[0]) snprintf(out, n, "commit %s%s", a, b[0] ? " with uncommitted changes in the work tree" : "");
}

/* ---- CSV ---- */

static void write_csv(const bench_results_t *res, const bench_set_t *set, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "fivbench: cannot write %s\n", path);
        return;
    }
    fprintf(f, "poly,family,degree,solver,method,digits,bits,status,reps,t_med_s,t_min_s,t_max_s,t_q1_s,t_q3_s,"
               "cpu_med_s,log10_max_relerr,log10_median_relerr,log10_ref_floor,wrong_1e-10,unresolved,claimed,all_claimed,"
               "false_claims,outside_own_disc,with_radius,max_err_over_kappa_u,message,info,rounds\n");
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        const bench_poly_t *p = &set->p[r->poly];
        static const char *const st[] = {"ok", "error", "timeout", "crash", "skipped"};
        char msg[300], info[BENCH_INFO_LEN];
        snprintf(msg, sizeof msg, "%s", r->msg);
        snprintf(info, sizeof info, "%s", r->info);
        for (char *c = msg; *c; c++)
            if (*c == ',' || *c == '"') *c = ';';
        for (char *c = info; *c; c++)
            if (*c == ',' || *c == '"') *c = ';';
        fprintf(f, "%s,%s,%ld,%s,%s,%ld,%ld,%s,%ld,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.3f,%.3f,%.3f,%ld,%ld,%ld,%d,%ld,%ld,%ld,%.3e,%s,%s,%d\n",
                p->name, p->family, p->degree, r->s.family, r->s.method, r->s.digits, r->s.bits, st[r->status],
                r->reps, r->t_med, r->t_min, r->t_max, r->t_q1, r->t_q3, r->cpu_med, r->acc.lmax, r->acc.lmed,
                r->acc.lfloor, r->acc.n_wrong, r->acc.n_unresolved, r->acc.claimed, r->all_claimed, r->acc.false_claims, r->acc.outside,
                r->acc.with_radius, r->acc.max_err_ku, msg, info, r->rounds);
    }
    fclose(f);
}

/* ---- RESULTS.md sections ---- */

static void row_table_header(FILE *md)
{
    fprintf(md, "| method | median ms | min–max ms | IQR ms | CPU ms | runs | max rel. error | median rel. error | "
                "roots > 1e-10 | claimed | outside own disc | note |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
}

static void row_table_line(FILE *md, const bench_row_t *r, long degree)
{
    char a[32], b[32], c[32], d[32], e[32], cpu[32], g[48], h[48], st[300];
    if (r->status != RUN_OK) {
        fprintf(md, "| %s | — | — | — | — | 0 | — | — | %ld of %ld | — | — | %s |\n", r->s.label, degree, degree,
                bench_status_text(st, r));
        return;
    }
    char claimed[40], outside[40], wrong[48];
    if (r->acc.n_unresolved) snprintf(wrong, sizeof wrong, "%ld (+%ld unresolved)", r->acc.n_wrong, r->acc.n_unresolved);
    else snprintf(wrong, sizeof wrong, "%ld", r->acc.n_wrong);
    if (!strcmp(r->s.family, "gsl")) snprintf(claimed, sizeof claimed, "none (no error bound)");
    else snprintf(claimed, sizeof claimed, "%ld/%ld", r->acc.claimed, degree);
    if (r->acc.with_radius == 0) snprintf(outside, sizeof outside, "—");
    else snprintf(outside, sizeof outside, "%ld", r->acc.outside);
    fprintf(md, "| %s | %s | %s–%s | %s–%s | %s | %ld | %s | %s | %s | %s | %s | %s |\n", r->s.label, bench_fmt_ms(a, r->t_med),
            bench_fmt_ms(b, r->t_min), bench_fmt_ms(c, r->t_max), bench_fmt_ms(d, r->t_q1), bench_fmt_ms(e, r->t_q3), bench_fmt_ms(cpu, r->cpu_med),
            r->reps, bench_fmt_err(g, &r->acc, r->acc.lmax), bench_fmt_err(h, &r->acc, r->acc.lmed), wrong, claimed, outside,
            bench_status_text(st, r));
}

/* Rows of polynomial pi at one digits level (plus the runs that ask none: double, GSL). */
static void poly_table(FILE *md, const bench_results_t *res, const bench_set_t *set, long pi, long digits, int with_fixed)
{
    row_table_header(md);
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (r->poly != pi) continue;
        int fixed = r->s.solver == SOLVER_FIV_FIXED;
        if (r->s.digits != digits && !(r->s.digits == 0 && (!fixed || with_fixed))) continue;
        row_table_line(md, r, set->p[pi].degree);
    }
    fprintf(md, "\n");
}


static void ratio_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    fprintf(md, "| polynomial | n | digits | fiv's fastest certified | ms | MPSolve's fastest | ms | fiv/MPSolve (range) | "
                "Arb | ms | fiv/Arb (range) |\n|---|---:|---:|---|---:|---|---:|---:|---|---:|---:|\n");
    static const long dl[] = {16, 32, 64};
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        for (int d = 0; d < 3; d++) {
            if (!bench_has_rows(res, pi, dl[d])) continue;
            bench_ratio_t q;
            bench_ratios(&q, res, pi, dl[d]);
            char a[32], b[32], c[32], e[32], f2[32], g[32], h[32], k[32], m[32];
            fprintf(md, "| %s | %ld | %ld | %s | %s | %s | %s | **%s** (%s–%s) | %s | %s | **%s** (%s–%s) |\n", set->p[pi].name,
                    set->p[pi].degree, dl[d], q.fiv ? q.fiv->s.label : "none certified every root",
                    q.fiv ? bench_fmt_ms(a, q.fiv->t_med) : "—", q.mps ? q.mps->s.label : "—", q.mps ? bench_fmt_ms(b, q.mps->t_med) : "—",
                    bench_fmt_ratio(c, q.r_mps), bench_fmt_ratio(e, q.lo_mps), bench_fmt_ratio(f2, q.hi_mps), q.arb ? q.arb->s.label : "—",
                    q.arb ? bench_fmt_ms(g, q.arb->t_med) : "—", bench_fmt_ratio(h, q.r_arb), bench_fmt_ratio(k, q.lo_arb),
                    bench_fmt_ratio(m, q.hi_arb));
        }
    }
    fprintf(md, "\n");
}

/* Each fiv certified method at each digits level against MPSolve's and Arb's fastest at those digits. */
static void pair_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    fprintf(md, "| polynomial | fiv method | ms | all certified | / MPSolve s | / MPSolve u | / Arb |\n"
                "|---|---|---:|---|---:|---:|---:|\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->poly != pi || strcmp(r->s.family, "fiv") || !r->s.certifying || r->status != RUN_OK) continue;
            char ls[40], lu[40], la[40], a[32], b[32], c[32], d[32];
            snprintf(ls, sizeof ls, "mpsolve s %ldd", r->s.digits);
            snprintf(lu, sizeof lu, "mpsolve u %ldd", r->s.digits);
            snprintf(la, sizeof la, "arb %ldd", r->s.digits);
            const bench_row_t *s = bench_find_row(res, pi, ls), *u = bench_find_row(res, pi, lu), *A = bench_find_row(res, pi, la);
            double xs = s && s->status == RUN_OK ? r->t_med / s->t_med : NAN;
            double xu = u && u->status == RUN_OK ? r->t_med / u->t_med : NAN;
            double xa = A && A->status == RUN_OK ? r->t_med / A->t_med : NAN;
            fprintf(md, "| %s | %s | %s | %s | %s | %s | %s |\n", set->p[pi].name, r->s.label, bench_fmt_ms(a, r->t_med),
                    r->all_claimed ? "yes" : "no", bench_fmt_ratio(b, xs), bench_fmt_ratio(c, xu), bench_fmt_ratio(d, xa));
        }
    }
    fprintf(md, "\n");
}

/* One line per polynomial of a family: the 16-digit rows of each solver in a compact cell. */
static void compact_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    static const char *const cols[] = {"fiv aberth 16d", "fiv double", "mpsolve s 16d", "mpsolve u 16d", "arb 16d", "gsl companion"};
    fprintf(md, "Each cell: median ms · max relative error · roots wrong by > 1e-10 · claimed (✓ = the solver claimed every "
                "root to 16 digits).\n\n| polynomial | n |");
    for (int c = 0; c < 6; c++) fprintf(md, " %s |", cols[c]);
    fprintf(md, "\n|---|---:|");
    for (int c = 0; c < 6; c++) fprintf(md, "---|");
    fprintf(md, "\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        fprintf(md, "| %s | %ld |", set->p[pi].name, set->p[pi].degree);
        for (int c = 0; c < 6; c++) {
            const bench_row_t *r = bench_find_row(res, pi, cols[c]);
            char a[32], e[48], st[300];
            if (!r) fprintf(md, " n/a |");
            else if (r->status != RUN_OK) {
                bench_status_text(st, r);
                st[60] = 0;
                fprintf(md, " **%s** |", st);
            } else
                fprintf(md, " %s · %s · %ld%s%s |", bench_fmt_ms(a, r->t_med), bench_fmt_err(e, &r->acc, r->acc.lmax), r->acc.n_wrong,
                        r->all_claimed ? " · ✓" : "", r->acc.outside ? " · **disc missed root**" : "");
        }
        fprintf(md, "\n");
    }
    fprintf(md, "\n");
}

/* Where each method fails, from the rows: did not finish, wrong roots, not every root certified,
 * claims broken. */
static void failures(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    /* group by label */
    char labels[128][40];
    int nl = 0;
    for (long i = 0; i < res->n && nl < 128; i++) {
        int seen = 0;
        for (int l = 0; l < nl; l++) seen |= !strcmp(labels[l], res->r[i].s.label);
        if (!seen) snprintf(labels[nl++], 40, "%s", res->r[i].s.label);
    }
    for (int l = 0; l < nl; l++) {
        int first = 1;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(r->s.label, labels[l])) continue;
            const bench_poly_t *p = &set->p[r->poly];
            char what[400] = "", e[48], st[300];
            if (r->status != RUN_OK) snprintf(what, sizeof what, "%s", bench_status_text(st, r));
            else {
                size_t k = 0;
                if (r->acc.n_wrong)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%ld/%ld roots wrong by > 1e-10 (worst %s)", r->acc.n_wrong,
                                          p->degree, bench_fmt_err(e, &r->acc, r->acc.lmax));
                if (r->acc.n_unresolved)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s%ld/%ld roots farther than 1e-10 from a reference root "
                                          "the reference could not resolve (a cluster)", k ? "; " : "",
                                          r->acc.n_unresolved, p->degree);
                if (r->s.certifying && !r->all_claimed)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%scertified only %ld/%ld to %ld digits", k ? "; " : "",
                                          r->acc.claimed, p->degree, r->s.digits);
                if (r->acc.false_claims)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s**%ld roots claimed to %ld digits but wrong**", k ? "; " : "",
                                          r->acc.false_claims, r->s.digits ? r->s.digits : 16);
                if (r->acc.outside)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s**%ld reference roots outside the solver's own discs**",
                                          k ? "; " : "", r->acc.outside);
            }
            if (!what[0]) continue;
            if (first) fprintf(md, "- **%s**: ", labels[l]);
            fprintf(md, "%s%s (n = %ld): %s", first ? "" : "; ", p->name, p->degree, what);
            first = 0;
        }
        if (!first) fprintf(md, ".\n");
    }
    fprintf(md, "\n");
}

/* ---- the report ---- */

int bench_report(const bench_results_t *res, const bench_set_t *set, const char *out_dir)
{
    char path[1200], charts[1100];
    snprintf(charts, sizeof charts, "%s/charts", out_dir);
    mkdir(out_dir, 0777);
    mkdir(charts, 0777);
    snprintf(path, sizeof path, "%s/results.csv", out_dir);
    write_csv(res, set, path);

    /* the ratio lines, read by the outside check */
    static const long dl[] = {16, 32, 64};
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "paper") && strcmp(set->p[pi].family, "synthetic")) continue;
        for (int d = 0; d < 3; d++) {
            if (!bench_has_rows(res, pi, dl[d])) continue;
            bench_ratio_t q;
            bench_ratios(&q, res, pi, dl[d]);
            char a[32], b[32];
            printf("ratio fiv/mpsolve %s %ld digits: %s\n", set->p[pi].name, dl[d], bench_fmt_ratio(a, q.r_mps));
            printf("ratio fiv/arb %s %ld digits: %s\n", set->p[pi].name, dl[d], bench_fmt_ratio(b, q.r_arb));
        }
        /* issue 14: the modal form (the model's own evaluator) against MPSolve's fastest */
        const bench_row_t *m = bench_find_row(res, pi, "fiv modal 16d"), *mp = bench_peer_best(res, pi, "mpsolve", 16);
        if (m && m->status == RUN_OK && mp) {
            char a[32];
            printf("ratio fiv modal/mpsolve %s 16 digits: %s%s\n", set->p[pi].name, bench_fmt_ratio(a, m->t_med / mp->t_med),
                   m->all_claimed ? "" : " (not every root certified)");
        }
    }
    bench_suite_t suite[2];
    int have_suite[2];
    char suite_line[2][400];
    for (int l = 0; l < 2; l++) {
        have_suite[l] = bench_suite_summary(&suite[l], res, set, l ? 100 : 16) == 0;
        if (have_suite[l]) {
            bench_suite_line(suite_line[l], sizeof suite_line[l], &suite[l]);
            printf("%s\n", suite_line[l]);
        }
    }
    fflush(stdout);

    int draw = bench_have_gnuplot();
    if (!draw) fprintf(stderr, "fivbench: gnuplot not found (Debian package gnuplot-nox): charts skipped (their data and scripts are in %s)\n", charts);
    long e1 = bench_poly_index(set, "E1_cw"), s128 = bench_poly_index(set, "synth128_E1");
    int fr_e1 = e1 >= 0 ? bench_chart_frontier(res, set, e1, charts, draw) : -1;
    int fr_s128 = s128 >= 0 ? bench_chart_frontier(res, set, s128, charts, draw) : -1;
    const char *deg_family = bench_poly_index(set, "synth16_E1") >= 0 ? "synthetic" : "paper";
    bench_series_t S[BENCH_N_SERIES];
    long ns = bench_degree_series(S, res, set, deg_family);
    int dg = bench_chart_degree(S, ns, deg_family, charts, draw);

    snprintf(path, sizeof path, "%s/RESULTS.md", out_dir);
    FILE *md = fopen(path, "w");
    if (!md) {
        fprintf(stderr, "fivbench: cannot write %s\n", path);
        return 1;
    }
    char cpu[256], rev[160], a[32], b[32], c[32];
    cpu_model(cpu, sizeof cpu);
    git_rev(rev, sizeof rev);
    const char *why;
    fprintf(md, "# Benchmarks: fiv against MPSolve, Arb and GSL\n\n"
                "*Written by `./bench/run.sh%s` (fivbench), %s to %s, %.0f s. Every figure below is from that one run on one "
                "machine; the run rewrites this file, charts and `bench/results.csv` (every row, more columns).*\n\n",
            res->quick ? " --quick" : "", res->started, res->finished, res->wall_total);
    if (res->quick)
        fprintf(md, "*This is a quick run: the paper's polynomials, and the synthetic models with only what issue 14's goals "
                    "read (fiv modal and, up to degree 513, MPSolve secsolve, at 16 digits). `./bench/run.sh` runs the whole "
                    "set.*\n\n");

    /* headline */
    bench_ratio_t q;
    memset(&q, 0, sizeof q);
    q.r_mps = q.r_arb = NAN;
    if (e1 >= 0) bench_ratios(&q, res, e1, 16);
    fprintf(md, "## Headline\n\n```\nratio fiv/mpsolve E1_cw 16 digits: %s\n", bench_fmt_ratio(a, q.r_mps));
    for (long pi = 0; pi < set->n; pi++) { /* issue 14's ratios: the modal form on the models that carry a goal */
        const char *nm = set->p[pi].name;
        if (strcmp(nm, "E1_cw") && strcmp(nm, "E1_acw") && strcmp(nm, "synth128_E1")) continue;
        const bench_row_t *m = bench_find_row(res, pi, "fiv modal 16d"), *mp = bench_peer_best(res, pi, "mpsolve", 16);
        if (!strcmp(nm, "synth128_E1")) mp = bench_find_row(res, pi, "mpsolve s 16d");
        if (m && m->status == RUN_OK && mp && mp->status == RUN_OK)
            fprintf(md, "ratio fiv modal/mpsolve%s %s 16 digits: %s%s\n", strcmp(nm, "synth128_E1") ? "" : " s", nm,
                    bench_fmt_ratio(a, m->t_med / mp->t_med), m->all_claimed ? "" : " (not every root certified)");
    }
    for (int l = 0; l < 2; l++)
        if (have_suite[l]) fprintf(md, "%s\n", suite_line[l]);
    fprintf(md, "```\n\n");
    if (q.fiv && q.mps)
        fprintf(md, "fiv's fastest method that certified every root of p_E1 (clockwise, degree 65) to 16 digits was **%s** "
                    "(median %s ms); MPSolve's fastest at 16 digits was **%s** (median %s ms). With the spreads, the ratio "
                    "lies in %.3f–%.3f (fiv's fastest run over MPSolve's slowest, and the reverse).\n\n",
                q.fiv->s.label, bench_fmt_ms(b, q.fiv->t_med), q.mps->s.label, bench_fmt_ms(c, q.mps->t_med), q.lo_mps, q.hi_mps);
    if (q.fiv && q.mps && q.mps->cpu_med > 0)
        fprintf(md, "In CPU time (all threads: MPSolve runs a thread pool; fiv threads its floating-point tiers from degree 256 and an MPFR sweep's evaluations where they are long enough) the same pair gives %.3f "
                    "(%.1f ms against %.1f ms).\n\n",
                q.fiv->cpu_med / q.mps->cpu_med, q.fiv->cpu_med * 1e3, q.mps->cpu_med * 1e3);

    bench_goals(md, res, set, S, ns);

    /* machine */
    fprintf(md, "## Machine, versions, method\n\n"
                "- Machine: %s, %ld cores, shared with other jobs during the run: load average %.2f %.2f %.2f at the start, "
                "%.2f %.2f %.2f at the end. Times are wall-clock medians; read them with that load in mind (the spreads show it). "
                "OMP_NUM_THREADS: %s (fiv's threads: the floating-point tiers from degree 256, an MPFR sweep's evaluations where they take about half a millisecond or more).\n"
                "- fiv %s (%s), built %s; MPSolve %s (run in its own process, `fivbench-mpsolve`, since libmps exports "
                "functions named like GNU MPC's; MPSolve runs a thread pool of its own, so its CPU time can exceed its wall "
                "time); %s; GSL %s; MPFR %s, GMP %s, MPC %s.\n",
            cpu, sysconf(_SC_NPROCESSORS_ONLN), res->load_start[0], res->load_start[1], res->load_start[2], res->load_end[0],
            res->load_end[1], res->load_end[2], getenv("OMP_NUM_THREADS") ? getenv("OMP_NUM_THREADS") : "unset (OpenMP's default: one per core)", FIV_VERSION_STRING, rev, FIV_BUILD_TYPE, bench_mpsolve_version(),
            bench_arb_available(&why) ? bench_arb_version() : why, GSL_VERSION, mpfr_get_version(), gmp_version,
            mpc_get_version());
    fprintf(md,
            "- **Input.** Every solver gets the same exact polynomial: rational coefficients. A model's polynomial is its faithful "
            "2048-bit expansion, taken as exact; `fiv model` and `fiv modal` start from the model itself, whose roots differ from "
            "that polynomial's by at most cond * 2^-2047 relatively. MPSolve gets the rationals "
            "(`mps_monomial_poly_set_coefficient_q`), output goal `MPS_OUTPUT_GOAL_APPROXIMATE` at the digits asked, both of its "
            "algorithms (`s` secular, its default; `u` standard MPSolve). Arb: `acb_poly_find_roots` then "
            "`_acb_poly_validate_roots` from 64 bits, precision doubled until every root is isolated and its ball gives the digits "
            "asked (capped by the rule fiv uses for its own cap: 8 d log2(10) + 64 log2(n + 2) bits, at least 4096), after exact "
            "zero roots are deflated and the variable scaled by a power of two (s = 2^M t) so that its start circle fits the "
            "roots. GSL: the same scaling, coefficients rounded to double, `gsl_poly_complex_solve`.\n"
            "- **fiv's settings.** One engine, `fiv_roots_find` (include/fiv/roots.h), as `fiv roots` calls it, behind an "
            "evaluator: the double-precision Aberth iteration, then refinement in double-double with discs certified in floating "
            "point (rigorous bounds on each evaluation's rounding and on the data's own error, radii rounded outward: the "
            "floating-point tier), and MPFR/MPC balls at adaptive precision only for the roots that still need them. The info "
            "column says how far each run went: the highest precision (53: double, 106: double-double, more: MPFR) and how many "
            "roots were certified in floating point (*fp-certified*); where roots end in clusters, how many (a cluster's count "
            "is always that of its discs' connected component) and how many of them a cluster restart placed (on a polygon "
            "around a root of a derivative of p: a multiple root). `fiv modal Nd`: the modal form, never expanded "
            "(`fiv_eval_model_init` with `FIV_EVAL_MODAL`), N digits asked. `fiv aberth Nd`: the exact polynomial's expanded "
            "coefficients (`fiv_eval_poly_init`). `fiv model Nd`: the model's faithful expansion, expanded again at each "
            "precision (`FIV_EVAL_EXPANDED`). `fiv double`: `opts.double_only`, `fiv roots --method double`: the double "
            "Aberth stage's approximations as they are, every one with its certified disc, computed inside the timed call "
            "(in floating point where the tier applies). `fiv fixed Nb`: `opts.no_fp_tier`, one MPC stage at N bits after "
            "the double stage (the MPFR path alone). `fiv perturb 100`: `fiv_perturb_run`, 100 coefficient-noise trials at "
            "2^-53 and 21 samples of mu over 0.4..0.6, each perturbed polynomial's roots certified to the digits its cloud "
            "can show (`opts.digits_each`). Timed: the evaluator's construction, the solve and the release, roots out. "
            "Condition numbers are not asked (`opts.want_cond` off: on the modal form they would cost an expansion of p); only "
            "the reference computes them. From degree 256 fiv runs one polynomial's floating-point evaluations and radii on "
            "OpenMP's default threads (2 here), and an MPFR sweep's evaluations wherever they take about half a millisecond "
            "or more (open roots x degree x limbs >= 8192), so its CPU time can exceed its wall time; its results do not "
            "depend on the thread count. Not run: fiv aberth, fiv model and Arb above degree %d (fiv aberth took 13 s at degree 513 and 130 s at "
            "1025 on this machine; Arb did not finish 513 within a minute).\n"
            "- **Time.** Each setting runs in a child process (a time limit, an address-space limit of 8 GiB, so a hang or a crash "
            "costs one row): repeated in that one process (about %.1f s of runs, 5 to 25 of them; a run longer than that is "
            "repeated only while the runs stay within %.0f s), a cheap first call discarded as a warm-up. On the paper's "
            "polynomials and the synthetic models the settings run in %d interleaved rounds (every setting once, then again, "
            "then again; the times of all pooled), so that load drifting on the shared machine falls on every solver "
            "alike; a setting whose single run takes over %.1f s runs in the first round only (*runs* counts them all; the CSV's "
            "*rounds* says how many rounds). Time limits: %.0f s a "
            "setting on the model polynomials, 30 s on the others, %.0f s on the synthetic models above degree %d. A setting "
            "is not run (its row says why) when it timed out on the same polynomial at fewer digits or on a smaller synthetic "
            "model, or when its time on the next smaller synthetic model, grown as degree^3, passes its time limit (MPSolve "
            "secsolve at degrees 513 and 2001, whose times goals read, always runs). Reported: the median, min–max and interquartile "
            "range of the wall-clock time of one complete solve (input conversion, solve, roots out), and the median CPU time.\n"
            "- **Accuracy.** Against a certified reference computed first in the same run, every root in a certified disc, at 16 "
            "digits beyond the most any setting on that polynomial asks (%s): `fiv aberth` on the expanded coefficients with "
            "condition numbers (independent of the modal form) wherever fiv aberth runs, `fiv modal` elsewhere (the synthetic "
            "models above degree %d; in a quick run all of them; no condition numbers there). Each reference root is matched to "
            "a distinct computed root (nearest pairs first); relative error |z - r| / |r|. `≤` marks an error at the "
            "reference's own resolution. *Roots > 1e-10*: relative error above 1e-10 (missing roots count). *Claimed*: roots "
            "the solver itself says are correct to the digits asked (16 for runs that ask none): fiv's status ok or cluster "
            "with the digits; MPSolve's status approximated and radius/|z| ≤ 10^-d; Arb's ball isolated with radius/|z| ≤ "
            "10^-d; GSL claims nothing. *Outside own disc*: reference roots that lie outside the disc the solver gave for them "
            "(a broken certificate: should be 0 wherever a solver gives radii). *Unresolved*: roots whose reference root could "
            "only be placed in a cluster disc wider than 1e-10 (the reference is retried at 2.5 times the digits, twice, "
            "up to 250 digits or 2.5 times its first digits, before that is accepted); they are not counted as wrong.\n\n",
            BENCH_EXPANDED_MAX_DEGREE, res->budget, res->long_budget, BENCH_ROUNDS, res->long_budget / BENCH_ROUNDS, res->timeout,
            5 * res->timeout, BENCH_EXPANDED_MAX_DEGREE,
            "40 digits at least; 116 on MPSolve's suite; 325 on the polynomials with 1024-bit fixed runs",
            BENCH_EXPANDED_MAX_DEGREE);
    if (res->n_ref_note) {
        fprintf(md, "References that did not certify every root:\n\n");
        for (int i = 0; i < res->n_ref_note; i++) fprintf(md, "- %s\n", res->ref_note[i]);
        fprintf(md, "\n");
    }

    /* the paper */
    fprintf(md, "## The paper's polynomials\n\n"
                "Table 1 of Butlin & Woodhouse (16 modes): p_D with a rigid contact (kn = inf, epsN0 = 0), p_E1 = E1 P^2 and "
                "p_E2 = E2 P with kn = kt = 2e6 N/m, epsN0 = 10 N s/m, zeta = 0.005, mu = +0.5 (`_cw`) and -0.5 (`_acw`).\n\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "paper")) continue;
        fprintf(md, "### %s (degree %ld): %s\n\n", set->p[pi].name, set->p[pi].degree, set->p[pi].desc);
        poly_table(md, res, set, pi, 16, 0);
    }
    fprintf(md, "### Ratios, best against best (same run)\n\nfiv's fastest setting that certified every root, over MPSolve's and "
                "Arb's fastest at the same digits (those that claimed every root, else the fastest that finished). "
                "Range: fiv's fastest run over the peer's slowest, to fiv's slowest over the peer's fastest.\n\n");
    ratio_table(md, res, set, "paper");
    fprintf(md, "### Pair by pair\n\nEach fiv method against each MPSolve algorithm and Arb at the same digits (ratio of medians).\n\n");
    pair_table(md, res, set, "paper");

    /* frontier */
    fprintf(md, "## Speed against accuracy\n\n");
    if (e1 >= 0) {
        if (fr_e1 == 0) fprintf(md, "![time against achieved accuracy, E1_cw](charts/frontier_E1_cw.png)\n\n");
        else fprintf(md, "*(chart skipped: gnuplot was not found; data and script in charts/frontier_E1_cw.*)*\n\n");
        fprintf(md, "Every setting on E1_cw (SVG: charts/frontier_E1_cw.svg). x: digits actually correct on the worst root; "
                    "y: median time. The grey steps are the frontier: the settings no other beats on both.\n\n");
        row_table_header(md);
        for (long i = 0; i < res->n; i++)
            if (res->r[i].poly == e1) row_table_line(md, &res->r[i], set->p[e1].degree);
        fprintf(md, "\n");
    }
    if (s128 >= 0) {
        if (fr_s128 == 0) fprintf(md, "![time against achieved accuracy, synth128_E1](charts/frontier_synth128_E1.png)\n\n");
        fprintf(md, "The same for the synthetic 128-mode p_E1 (degree %ld).\n\n", set->p[s128].degree);
    }

    /* degree */
    fprintf(md, "## Time against degree\n\n");
    if (dg == 0) fprintf(md, "![time against degree](charts/degree.png)\n\n");
    else fprintf(md, "*(chart skipped: gnuplot was not found or no data; data and script in charts/degree.*)*\n\n");
    fprintf(md, "%s polynomials, 16 digits asked (the double and GSL runs ask none). Slope: least-squares fit of log(time) "
                "on log(degree) over the points that finished.\n\n| method | degrees | slope |\n|---|---|---:|\n",
            !strcmp(deg_family, "synthetic") ? "Synthetic p_E1 (gen_modal.c: 16, 32, 64, 128, 256, 500 modes)"
                                              : "The paper's (quick run: p_D, p_E2, p_E1 of Table 1, clockwise)");
    for (long i = 0; i < ns; i++) {
        char degs[128] = "";
        size_t k = 0;
        for (long j = 0; j < S[i].n; j++) k += (size_t)snprintf(degs + k, sizeof degs - k, "%s%.0f", j ? ", " : "", S[i].x[j]);
        fprintf(md, "| %s | %s | %.2f |\n", S[i].label, degs, S[i].slope);
    }
    fprintf(md, "\n");

    /* the rest of the set */
    static const struct { const char *family, *title, *text; } sec[] = {
        {"synthetic", "Synthetic modal models",
         "p_E1 of synthetic tables made by bench/gen_modal.c (Table 1's modal density and products, the band growing with "
         "the number of modes; `fivbench --gen-modal N` prints one), same contact parameters as E1_cw."},
        {"classic", "Classic hard cases", "Wilkinson 20 and 40, Chebyshev T_64, a Mignotte polynomial."},
        {"hostile", "MPSolve's failures",
         "The cubic and the quadratic on which MPSolve 3.2.1 fails on this machine (issue 3), and D_inf_cw.pol: p_D of "
         "Table 1 (mu 0.5, rigid contact) as `fiv poly --format mpsolve` writes it (79 digits, `Precision = 79`), on "
         "which the `mpsolve` program dies of SIGFPE here. MPSolve gets each through its C API as exact rationals (not "
         "through its file reader), as every polynomial here."},
        {"peer", "MPSolve's own test suite", "The polynomials of ../shared/peer-tests/mpsolve (MPSolve's unisolve tests), "
                                             "at 16 and 100 digits (MPSolve's own two check levels); the decimals of each "
                                             "file taken as exact."},
    };
    for (int k = 0; k < 4; k++) {
        int any = 0;
        for (long pi = 0; pi < set->n; pi++) any |= !strcmp(set->p[pi].family, sec[k].family);
        if (!any) continue;
        fprintf(md, "## %s\n\n%s\n\n", sec[k].title, sec[k].text);
        if (!strcmp(sec[k].family, "peer")) {
            fprintf(md, "### fiv against MPSolve, 16 and 100 digits (issue 15)\n\n");
            bench_suite_table(md, res, set);
            fprintf(md, "### Every solver, 16 digits\n\n");
            compact_table(md, res, set, "peer");
            if (set->n_skipped) {
                fprintf(md, "Not used:\n\n");
                for (int i = 0; i < set->n_skipped; i++) fprintf(md, "- %s\n", set->skipped[i]);
                fprintf(md, "\n");
            }
            continue;
        }
        for (long pi = 0; pi < set->n; pi++) {
            if (strcmp(set->p[pi].family, sec[k].family)) continue;
            fprintf(md, "### %s (degree %ld): %s\n\n", set->p[pi].name, set->p[pi].degree, set->p[pi].desc);
            poly_table(md, res, set, pi, 16, 0);
        }
        if (!strcmp(sec[k].family, "synthetic")) {
            fprintf(md, "Ratios, best against best:\n\n");
            ratio_table(md, res, set, "synthetic");
        }
    }
    if (!res->quick) {
        int any = 0;
        for (long pi = 0; pi < set->n; pi++) any |= !strcmp(set->p[pi].family, "peer");
        if (!any) fprintf(md, "## MPSolve's own test suite\n\nSkipped: %s was not found.\n\n", set->peer_dir);
    }

    /* failures */
    fprintf(md, "## Where each method fails\n\nEvery row of this run where a method did not finish, got roots wrong by more "
                "than 1e-10, did not certify every root it was asked to, or broke its own claim.\n\n");
    failures(md, res, set);
    bench_report_notes(md, res, set);
    fclose(md);
    fprintf(stderr, "fivbench: wrote %s/RESULTS.md, %s/results.csv and %s/\n", out_dir, out_dir, charts);
    return 0;
}
