/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the parts of the report share (report.c, rows.c, charts.c, goals.c, suite.c, notes.c): lookups
 * over the run's rows, the figures' formats, the best-against-best ratios, the degree series. */
#ifndef FIV_BENCH_REPORT_H
#define FIV_BENCH_REPORT_H

#include "results.h"

/* ---- lookups (rows.c) ---- */

/* MPSolve's or Arb's fastest at these digits: among those that claimed every root, else any that ran. */
const bench_row_t *bench_peer_best(const bench_results_t *res, long pi, const char *family, long digits);
/* The row of polynomial pi with this label, NULL when none. */
const bench_row_t *bench_find_row(const bench_results_t *res, long pi, const char *label);
/* The same by the polynomial's name. */
const bench_row_t *bench_row_named(const bench_results_t *res, const bench_set_t *set, const char *poly,
                                   const char *label);
long bench_poly_index(const bench_set_t *set, const char *name);
/* Does polynomial pi have runs at this digits level? */
int bench_has_rows(const bench_results_t *res, long pi, long digits);

/* Best against best: fiv's fastest certified method over MPSolve's and Arb's fastest, and the range
 * the spreads allow (fiv min / peer max .. fiv max / peer min). */
typedef struct {
    double r_mps, r_arb, lo_mps, hi_mps, lo_arb, hi_arb;
    const bench_row_t *fiv, *mps, *arb;
} bench_ratio_t;
void bench_ratios(bench_ratio_t *q, const bench_results_t *res, long pi, long digits);

/* ---- formats (rows.c); b holds 32 bytes (fmt_err: 48, status_text: 300) ---- */

const char *bench_fmt_ms(char *b, double seconds);  /* milliseconds, 3 significant digits; "—" */
const char *bench_fmt_pow10(char *b, double l);     /* 10^l as "3.9e-34"; -inf: "0"; +inf: missing */
const char *bench_fmt_err(char *b, const bench_acc_t *a, double l); /* "≤ " at the reference's floor */
const char *bench_status_text(char *b, const bench_row_t *r);
const char *bench_fmt_ratio(char *b, double x);     /* "0.123"; "n/a" */

/* ---- charts (charts.c) ---- */

#define BENCH_N_SERIES 8
typedef struct {
    char label[40];
    long n;
    double x[16], y[16];
    double slope;
} bench_series_t;

int bench_have_gnuplot(void);
/* 0 drawn, 1 data and script written (no gnuplot), -1 nothing to draw or a write failed. */
int bench_chart_frontier(const bench_results_t *res, const bench_set_t *set, long pi, const char *dir, int draw);
/* Time against degree over a family (synthetic; the paper's when no synthetic model ran): one series
 * per method at 16 digits; the slope is the least-squares fit of log t on log n. */
long bench_degree_series(bench_series_t *S, const bench_results_t *res, const bench_set_t *set, const char *family);
int bench_chart_degree(const bench_series_t *S, long ns, const char *family, const char *dir, int draw);
/* The series of one label, NULL when it did not run. */
const bench_series_t *bench_series_of(const bench_series_t *S, long ns, const char *label);

/* ---- the goals (goals.c) and the peer suite (suite.c) ---- */

/* The goals tables of RESULTS.md: issue 14's and issue 15's, each row the figure, the goal, met. */
void bench_goals(FILE *md, const bench_results_t *res, const bench_set_t *set, const bench_series_t *S, long ns);

/* fiv against MPSolve over MPSolve's test suite at one digits level (issue 15). */
typedef struct {
    long digits;
    long polys;          /* polynomials of the suite in this run */
    long compared;       /* of them, with both fiv's and MPSolve's time */
    double geomean;      /* of fiv / MPSolve over the compared ones */
    long not_faster;     /* fiv's time above MPSolve's, or fiv did not finish */
    long mps_failed;     /* MPSolve finished with neither algorithm (not compared; fiv finished) */
    long fiv_failed;     /* fiv did not finish */
    long not_all_claimed;/* fiv did not certify every root (claims not all ticks) */
    long outside;        /* reference roots outside fiv's discs, summed */
    long false_claims;   /* fiv's roots claimed to the digits but wrong, summed */
    char slower[400];    /* names where fiv is not faster */
    char unclaimed[400]; /* names where fiv did not certify every root */
} bench_suite_t;
/* 0, or -1 when no polynomial of the suite ran at these digits. */
int bench_suite_summary(bench_suite_t *out, const bench_results_t *res, const bench_set_t *set, long digits);
/* The per-polynomial table: ratio at 16 and 100 digits, fiv's claims, roots outside its discs. */
void bench_suite_table(FILE *md, const bench_results_t *res, const bench_set_t *set);
/* The headline lines for the suite ("peer suite 16 digits: geometric mean fiv/MPSolve ...") into b. */
void bench_suite_line(char *b, size_t n, const bench_suite_t *s);

#endif
