/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One measured row (solver setting x polynomial), and the report written from all of them. */
#ifndef FIV_BENCH_RESULTS_H
#define FIV_BENCH_RESULTS_H

#include "accuracy.h"
#include "polyset.h"
#include "runner.h"

typedef struct {
    long poly;                  /* index into the set */
    bench_setting_t s;
    bench_run_status_t status;
    char msg[256];
    char info[BENCH_INFO_LEN];  /* the solver's account of its work (precision reached, ...) */
    long reps;                  /* timed runs, all rounds */
    int rounds;                 /* rounds the setting ran in (interleaved with the others) */
    double first_med;           /* median wall time of the first round's runs */
    double limit;               /* its time limit, s */
    double *wall, *cpu;         /* the timed runs, sorted */
    double t_med, t_min, t_max, t_q1, t_q3, cpu_med;
    bench_acc_t acc;
    int all_claimed;            /* every root claimed correct to the digits asked */
} bench_row_t;

typedef struct {
    bench_row_t *r;
    long n, cap;
    int quick;
    char started[64], finished[64];
    double load_start[3], load_end[3];
    double wall_total;
    double budget;              /* seconds of timed runs per setting */
    double long_budget;         /* seconds within which a run longer than budget is repeated */
    double timeout;             /* time limit of a setting on the model polynomials */
    char ref_note[64][400];     /* reference runs that did not certify every root */
    int n_ref_note;
    double ref_digits[1024];    /* per polynomial: digits of the reference */
    bench_solver_t ref_solver[1024]; /* per polynomial: the fiv method of the reference */
} bench_results_t;

/* Writes out_dir/results.csv, out_dir/charts/ (data, gnuplot scripts, PNG and SVG when gnuplot is
 * there) and out_dir/RESULTS.md; prints the ratio lines on stdout. */
int bench_report(const bench_results_t *res, const bench_set_t *set, const char *out_dir);

/* The closing notes of RESULTS.md: what the failures mean, read from this run's rows (notes.c). */
void bench_report_notes(FILE *md, const bench_results_t *res, const bench_set_t *set);

/* Fastest row of a solver family at the given digits for polynomial pi, among those that claimed
 * every root (certified) when need_claims; NULL when none. */
const bench_row_t *bench_best(const bench_results_t *res, long pi, const char *family, long digits,
                              int need_claims, int fiv_certified_methods_only);

#endif
