/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Finding rows of the run and writing their figures (report.h): the lookups and formats every part of
 * the report shares. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"

const bench_row_t *bench_best(const bench_results_t *res, long pi, const char *family, long digits,
                              int need_claims, int fiv_certified_methods_only)
{
    const bench_row_t *best = NULL;
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (r->poly != pi || strcmp(r->s.family, family) || r->s.digits != digits || r->status != RUN_OK) continue;
        if (need_claims && !r->all_claimed) continue;
        if (fiv_certified_methods_only && !r->s.certifying) continue;
        if (!best || r->t_med < best->t_med) best = r;
    }
    return best;
}

const bench_row_t *bench_peer_best(const bench_results_t *res, long pi, const char *family, long digits)
{
    const bench_row_t *b = bench_best(res, pi, family, digits, 1, 0);
    return b ? b : bench_best(res, pi, family, digits, 0, 0);
}

const bench_row_t *bench_find_row(const bench_results_t *res, long pi, const char *label)
{
    for (long i = 0; i < res->n; i++)
        if (res->r[i].poly == pi && !strcmp(res->r[i].s.label, label)) return &res->r[i];
    return NULL;
}

const bench_row_t *bench_row_named(const bench_results_t *res, const bench_set_t *set, const char *poly,
                                   const char *label)
{
    long pi = bench_poly_index(set, poly);
    return pi < 0 ? NULL : bench_find_row(res, pi, label);
}

long bench_poly_index(const bench_set_t *set, const char *name)
{
    for (long i = 0; i < set->n; i++)
        if (!strcmp(set->p[i].name, name)) return i;
    return -1;
}

const char *bench_fmt_ms(char *b, double s)
{
    double ms = s * 1e3;
    if (!isfinite(ms)) snprintf(b, 32, "—");
    else if (ms >= 100) snprintf(b, 32, "%.0f", ms);
    else if (ms >= 10) snprintf(b, 32, "%.1f", ms);
    else if (ms >= 1) snprintf(b, 32, "%.2f", ms);
    else snprintf(b, 32, "%.3f", ms);
    return b;
}

/* 10^l as "3.9e-34"; exact: "0"; missing roots: "∞" */
const char *bench_fmt_pow10(char *b, double l)
{
    if (isnan(l)) snprintf(b, 32, "—");
    else if (l == -INFINITY) snprintf(b, 32, "0");
    else if (l == INFINITY) snprintf(b, 32, "∞ (root missing)");
    else {
        double e = floor(l), m = pow(10.0, l - e);
        if (m >= 9.95) m = 1, e += 1;
        snprintf(b, 32, "%.1fe%+03.0f", m, e);
    }
    return b;
}

const char *bench_fmt_err(char *b, const bench_acc_t *a, double l)
{
    char t[32];
    bench_fmt_pow10(t, l);
    if (isfinite(l) && isfinite(a->lfloor) && l <= a->lfloor + 1e-9) snprintf(b, 48, "≤ %s", t);
    else snprintf(b, 48, "%s", t);
    return b;
}

const char *bench_status_text(char *b, const bench_row_t *r)
{
    switch (r->status) {
    case RUN_OK: snprintf(b, 300, "%.100s%s%.191s", r->msg, r->msg[0] && r->info[0] ? "; " : "", r->info); break;
    case RUN_ERROR: snprintf(b, 300, "failed: %s", r->msg); break;
    case RUN_TIMEOUT: snprintf(b, 300, "timeout: %s", r->msg); break;
    case RUN_CRASH: snprintf(b, 300, "crashed: %s", r->msg); break;
    default: snprintf(b, 300, "%s", r->msg); /* "not run: why" */
    }
    for (char *c = b; *c; c++)
        if (*c == '|') *c = '/';
    return b;
}

const char *bench_fmt_ratio(char *b, double x)
{
    if (!isfinite(x)) snprintf(b, 32, "n/a");
    else snprintf(b, 32, "%.3f", x);
    return b;
}

void bench_ratios(bench_ratio_t *q, const bench_results_t *res, long pi, long digits)
{
    memset(q, 0, sizeof *q);
    q->r_mps = q->r_arb = q->lo_mps = q->hi_mps = q->lo_arb = q->hi_arb = NAN;
    q->fiv = bench_best(res, pi, "fiv", digits, 1, 1);
    q->mps = bench_peer_best(res, pi, "mpsolve", digits);
    q->arb = bench_peer_best(res, pi, "arb", digits);
    if (q->fiv && q->mps) {
        q->r_mps = q->fiv->t_med / q->mps->t_med;
        q->lo_mps = q->fiv->t_min / q->mps->t_max;
        q->hi_mps = q->fiv->t_max / q->mps->t_min;
    }
    if (q->fiv && q->arb) {
        q->r_arb = q->fiv->t_med / q->arb->t_med;
        q->lo_arb = q->fiv->t_min / q->arb->t_max;
        q->hi_arb = q->fiv->t_max / q->arb->t_min;
    }
}

int bench_has_rows(const bench_results_t *res, long pi, long digits)
{
    for (long i = 0; i < res->n; i++)
        if (res->r[i].poly == pi && res->r[i].s.digits == digits) return 1;
    return 0;
}
