/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The child side of a run (runner.h): the solver called repeatedly in this one process, each call
 * timed (wall clock and process CPU time, which counts every thread), the roots of the first call
 * and each time written to fd as they come, so a run killed later still leaves its first results.
 * Shared by fivbench's forked children and by the fivbench-mpsolve helper. */
#include "runner.h"

#include <math.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

static double now(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void bench_child_loop(int fd, bench_solve_fn fn, const bench_poly_t *p, const bench_setting_t *s,
                      const bench_run_opts_t *o)
{
    FILE *w = fdopen(fd, "w");
    char msg[256] = "";
    bench_roots_t roots;
    double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
    int rc = fn(&roots, p, s, msg);
    double tw = now(CLOCK_MONOTONIC) - w0, tc = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
    if (rc) {
        for (char *c = msg; *c; c++)
            if (*c == '\n') *c = ' ';
        fprintf(w, "E %s\n", msg[0] ? msg : "solver failed");
        fclose(w);
        _exit(0);
    }
    bench_roots_write(w, &roots);
    bench_roots_clear(&roots);
    /* a cheap first run is a warm-up (page faults, caches); a costly one is kept */
    int warm = tw < 0.05;
    long reps;
    if (tw >= o->budget) {
        reps = (long)fmin(o->min_reps, floor(0.7 * o->timeout / tw));
        if (o->long_budget > 0) reps = (long)fmin((double)reps, floor(o->long_budget / tw));
    } else reps = (long)fmax(o->min_reps, fmin(o->max_reps, floor(o->budget / tw)));
    if (reps < 1) reps = 1;
    if (!warm) {
        fprintf(w, "T %.9e %.9e\n", tw, tc);
        reps--;
    }
    fflush(w);
    for (long k = 0; k < reps; k++) {
        w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        rc = fn(&roots, p, s, msg);
        tw = now(CLOCK_MONOTONIC) - w0, tc = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
        if (rc) break;
        bench_roots_clear(&roots);
        fprintf(w, "T %.9e %.9e\n", tw, tc);
        fflush(w);
    }
    fprintf(w, "D\n");
    fclose(w);
    _exit(0);
}

