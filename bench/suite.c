/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv against MPSolve over MPSolve's own test suite (report.h; issue 15's goals): per polynomial, fiv's
 * certified time over MPSolve's fastest at 16 and at 100 digits, whether fiv certified every root and
 * whether a reference root fell outside a disc of fiv's; over the suite, the geometric mean of the
 * ratio and the polynomials where fiv is not faster. fiv's row is its fastest certifying setting
 * (fiv aberth on these files), whatever it certified: the claims column says what it did. */
#include <math.h>
#include <string.h>

#include "report.h"

static const bench_row_t *fiv_row(const bench_results_t *res, long pi, long digits)
{
    const bench_row_t *b = bench_best(res, pi, "fiv", digits, 1, 1);
    if (b) return b;
    b = bench_best(res, pi, "fiv", digits, 0, 1);
    if (b) return b;
    for (long i = 0; i < res->n; i++) /* did not finish: the row says how */
        if (res->r[i].poly == pi && res->r[i].s.certifying && res->r[i].s.digits == digits &&
            !strcmp(res->r[i].s.family, "fiv"))
            return &res->r[i];
    return NULL;
}

static void add_name(char *list, size_t n, const char *name)
{
    size_t k = strlen(list);
    if (k + strlen(name) + 8 < n) snprintf(list + k, n - k, "%s%s", k ? ", " : "", name);
    else if (k + 5 < n && strcmp(list + k - 3, "...")) snprintf(list + k, n - k, ", ...");
}

int bench_suite_summary(bench_suite_t *out, const bench_results_t *res, const bench_set_t *set, long digits)
{
    memset(out, 0, sizeof *out);
    out->digits = digits;
    double sum = 0;
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "peer") || !bench_has_rows(res, pi, digits)) continue;
        out->polys++;
        const char *name = set->p[pi].name;
        const bench_row_t *f = fiv_row(res, pi, digits), *m = bench_peer_best(res, pi, "mpsolve", digits);
        if (!f || f->status != RUN_OK) {
            out->fiv_failed++;
            out->not_faster++;
            add_name(out->slower, sizeof out->slower, name);
            add_name(out->unclaimed, sizeof out->unclaimed, name);
            out->not_all_claimed++;
            continue;
        }
        if (!f->all_claimed) {
            out->not_all_claimed++;
            add_name(out->unclaimed, sizeof out->unclaimed, name);
        }
        out->outside += f->acc.outside;
        out->false_claims += f->acc.false_claims;
        if (!m) {
            out->mps_failed++;
            continue;
        }
        double x = f->t_med / m->t_med;
        out->compared++;
        sum += log(x);
        if (x > 1) {
            out->not_faster++;
            add_name(out->slower, sizeof out->slower, name);
        }
    }
    out->geomean = out->compared ? exp(sum / (double)out->compared) : NAN;
    return out->polys ? 0 : -1;
}

void bench_suite_line(char *b, size_t n, const bench_suite_t *s)
{
    char a[32];
    snprintf(b, n, "peer suite %ld digits: geometric mean fiv/mpsolve %s over %ld polynomials; fiv not faster on %ld of %ld; "
                   "every root certified on %ld; roots outside fiv's discs %ld",
             s->digits, bench_fmt_ratio(a, s->geomean), s->compared, s->not_faster, s->polys, s->polys - s->not_all_claimed,
             s->outside);
}

/* One level's cells: fiv ms, MPSolve's fastest, the ratio, fiv's claims, roots outside fiv's discs. */
static void cells(FILE *md, const bench_results_t *res, long pi, long digits, long n)
{
    char a[32], b[32], c[32], st[300];
    if (!bench_has_rows(res, pi, digits)) {
        fprintf(md, " — | — | — | — | — |");
        return;
    }
    const bench_row_t *f = fiv_row(res, pi, digits), *m = bench_peer_best(res, pi, "mpsolve", digits);
    if (!f || f->status != RUN_OK) {
        if (f) bench_status_text(st, f), st[60] = 0;
        fprintf(md, " **%s** |", f ? st : "not run");
    } else fprintf(md, " %s |", bench_fmt_ms(a, f->t_med));
    if (m) fprintf(md, " %s %s |", m->s.solver == SOLVER_MPS_SECULAR ? "s" : "u", bench_fmt_ms(b, m->t_med));
    else fprintf(md, " neither finished |");
    double x = f && f->status == RUN_OK && m ? f->t_med / m->t_med : NAN;
    fprintf(md, isfinite(x) && x > 1 ? " **%s** |" : " %s |", bench_fmt_ratio(c, x));
    if (!f || f->status != RUN_OK) fprintf(md, " — | — |");
    else {
        if (f->all_claimed) fprintf(md, " ✓ |");
        else fprintf(md, " **%ld/%ld** |", f->acc.claimed, n);
        fprintf(md, f->acc.outside ? " **%ld** |" : " %ld |", f->acc.outside);
    }
}

void bench_suite_table(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    fprintf(md, "fiv's certified time (fiv aberth: the exact coefficients, the engine's tiers) over MPSolve's fastest "
                "(`s` secsolve or `u` unisolve: the faster of those that claimed every root, else of those that finished), "
                "same run. *Claims*: ✓ when fiv certified every root to the digits (ok, or in a cluster whose disc gives "
                "them), else how many; *outside*: reference roots outside fiv's discs. A ratio above 1 is in bold.\n\n"
                "| polynomial | n | fiv 16d ms | MPSolve 16d ms | fiv/MPSolve | claims | outside | fiv 100d ms | "
                "MPSolve 100d ms | fiv/MPSolve | claims | outside |\n|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "peer")) continue;
        fprintf(md, "| %s | %ld |", set->p[pi].name, set->p[pi].degree);
        cells(md, res, pi, 16, set->p[pi].degree);
        cells(md, res, pi, 100, set->p[pi].degree);
        fprintf(md, "\n");
    }
    fprintf(md, "\n");
}
