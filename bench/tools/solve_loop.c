/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fivloop: one polynomial file solved REPS times in one process, for A/B timing of engine changes
 * (bench/tools/ab_suite.sh); the process start and the file's parse are left out of the time.
 *     fivloop FILE REPS [DIGITS [double]]
 * prints the time per solve (ms), the ok/cluster/uncertified counts and the largest precision. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fiv.h"
#include "fiv/polyio.h"
#include "fiv/sources.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: fivloop FILE REPS [DIGITS [double]]\n");
        return 2;
    }
    long reps = atol(argv[2]), digits = argc > 3 ? atol(argv[3]) : 16;
    int double_only = argc > 4 && strcmp(argv[4], "double") == 0;
    if (reps < 1 || digits < 1) {
        fprintf(stderr, "fivloop: REPS and DIGITS must be positive\n");
        return 2;
    }
    fiv_err_t err;
    fiv_qpoly_t q;
    if (fiv_poly_read(&q, argv[1], &err)) {
        fprintf(stderr, "fivloop: %s\n", err.msg);
        return 2;
    }
    long count[3] = {0, 0, 0};
    long prec = 0;
    double t0 = now();
    int rc = 0;
    for (long r = 0; r < reps && !rc; r++) {
        fiv_coef_source_t src;
        fiv_qpoly_source_init(&src, &q);
        fiv_eval_t ev;
        if ((rc = fiv_eval_poly_init(&ev, &src, &err))) break;
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        o.digits = digits;
        o.double_only = double_only;
        fiv_roots_t res;
        rc = fiv_roots_find(&res, &ev, &o, &err);
        if (!rc && r == 0) {
            for (long i = 0; i < res.n; i++) count[res.r[i].status]++;
            prec = (long)res.prec_max;
        }
        if (!rc) fiv_roots_clear(&res);
        fiv_eval_clear(&ev);
    }
    double ms = (now() - t0) / (double)reps * 1e3;
    fiv_qpoly_clear(&q);
    if (rc) {
        fprintf(stderr, "fivloop: %s\n", err.msg);
        return 1;
    }
    printf("%.4f ms per solve; %ld ok, %ld cluster, %ld uncertified; up to %ld bits\n", ms, count[FIV_ROOT_OK],
           count[FIV_ROOT_CLUSTER], count[FIV_ROOT_UNCERTIFIED], prec);
    return 0;
}
