/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmark's polynomial set: the paper's, synthetic modal models, classic hard cases, issue 3's
 * hostile inputs and MPSolve's own test suite. */
#ifndef FIV_BENCH_POLYSET_H
#define FIV_BENCH_POLYSET_H

#include "bench.h"

typedef struct {
    bench_poly_t *p;
    long n, cap;
    char skipped[64][200]; /* files of the peer suite that could not be used, and why */
    int n_skipped;
    char peer_dir[512];    /* where the peer suite was looked for */
    int have_peer;
} bench_set_t;

/* quick: the paper's polynomials and the synthetic models only. shared_dir: the ../shared folder (peer suite under
 * peer-tests/mpsolve), may be NULL. only: a comma-separated list of names to keep (NULL: all).
 * pol_files: comma-separated polynomial files added to the hostile family (NULL: none). */
int bench_set_build(bench_set_t *set, int quick, const char *shared_dir, const char *only, const char *pol_files);
void bench_set_clear(bench_set_t *set);

/* Contact parameters of the model-derived polynomials (the paper's E1, Table 1 of the issue). */
#define BENCH_KN "2e6"
#define BENCH_EPSN0 "10"
#define BENCH_ZETA "0.005"
/* Synthetic models: sizes and seed. */
#define BENCH_SYNTH_SEED 2024UL

#endif
