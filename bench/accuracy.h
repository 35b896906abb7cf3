/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Accuracy of a solver's roots against the certified reference (fiv at high digits). */
#ifndef FIV_BENCH_ACCURACY_H
#define FIV_BENCH_ACCURACY_H

#include "bench.h"

#define BENCH_WRONG_TOL 1e-10

typedef struct {
    long n_ref, n_got;
    double lmax, lmed;      /* log10 of the max and median relative error over roots (-inf: exact) */
    double lfloor;          /* log10 of the largest relative radius of the reference: errors below are unresolved */
    long n_wrong;           /* relative error > 1e-10 (unmatched roots count) */
    long n_unresolved;      /* error not resolved: the reference's own disc is wider than 1e-10 there */
    long claimed;           /* roots the solver claimed correct to the digits asked */
    long false_claims;      /* claimed, but the error exceeds 10^-digits (beyond the reference's own radius) */
    long outside;           /* reference root outside the solver's own disc (radius + reference radius) */
    long with_radius;       /* roots that came with a finite radius */
    double max_err_ku;      /* max over roots of error / (cond * 2^-53), cond from the reference */
    double max_cond;        /* the largest condition number of the reference's roots */
} bench_acc_t;

/* Matches got's roots one-to-one to ref's (greedy on relative distance, nearest pairs first; pairs
 * closer than 1e-14 are compared at the roots' full precision, so that the roots of a tight cluster
 * pair up right) and measures. digits: what was asked (16 for runs that ask none), for the false-claim count. */
void bench_accuracy(bench_acc_t *a, const bench_roots_t *got, const bench_roots_t *ref, long digits);

#endif
