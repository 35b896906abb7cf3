/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Runs one solver setting on one polynomial in a child process: repeated runs timed in that one
 * process (wall clock and process CPU time), the roots of the first run sent back; a time limit and
 * an address-space limit, so a solver that hangs, exhausts memory or dies costs one row, not the run. */
#ifndef FIV_BENCH_RUNNER_H
#define FIV_BENCH_RUNNER_H

#include "bench.h"

typedef enum { RUN_OK = 0, RUN_ERROR, RUN_TIMEOUT, RUN_CRASH, RUN_SKIPPED } bench_run_status_t;

typedef struct {
    bench_run_status_t status;
    char msg[256];
    long reps;
    double *wall, *cpu;   /* reps entries, sorted ascending */
    bench_roots_t roots;  /* valid when have_roots */
    int have_roots;
} bench_run_t;

typedef struct {
    double budget;        /* seconds of timed runs to aim for (more repetitions of fast runs) */
    double timeout;       /* seconds before the child is killed */
    int min_reps, max_reps;
    long mem_limit_mb;    /* address-space limit of the child */
    double long_budget;   /* a run longer than budget is repeated only while the runs stay within this
                           * many seconds (at least one run): MPSolve at degree 2001 runs once */
} bench_run_opts_t;

void bench_run(bench_run_t *r, bench_solve_fn fn, const bench_poly_t *p, const bench_setting_t *s,
               const bench_run_opts_t *o);
void bench_run_clear(bench_run_t *r);

/* The child's loop: runs, times and reports on fd, then exits. */
void bench_child_loop(int fd, bench_solve_fn fn, const bench_poly_t *p, const bench_setting_t *s,
                      const bench_run_opts_t *o) __attribute__((noreturn));

/* Path of the fivbench-mpsolve helper (beside this program). */
const char *bench_mpsolve_helper(void);

/* Median, quartiles of a sorted array (linear interpolation). */
double bench_quantile(const double *sorted, long n, double q);

#endif
