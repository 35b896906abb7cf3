/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sweep_timing.h: per-phase wall (CLOCK_MONOTONIC) and CPU (getrusage) seconds of a rank. */
#include "sweep_timing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static const char *const phase_names[SWEEP_PHASES] = {"start", "plan", "dz", "ckpt", "samples", "wait", "gather", "write", "end"};

static void now(double *wall, double *cpu)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    *wall = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    *cpu = (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

void sweep_timing_start(sweep_timing_t *t)
{
    memset(t, 0, sizeof *t);
    const char *e = getenv("FIV_SWEEP_TIMING");
    t->on = e && *e && strcmp(e, "0");
    now(&t->wall0, &t->cpu0);
}

void sweep_timing_lap(sweep_timing_t *t, sweep_phase_t ph)
{
    if (!t->on) return;
    double w, c;
    now(&w, &c);
    t->wall[ph] += w - t->wall0;
    t->cpu[ph] += c - t->cpu0;
    t->wall0 = w;
    t->cpu0 = c;
}

void sweep_timing_report(const sweep_timing_t *t, int rank, int size)
{
    int threads = t->threads;
    if (!t->on) return;
    char line[1024];
    int n = snprintf(line, sizeof line, "fiv sweep timing: rank %d of %d (%d thread%s):", rank, size, threads,
                     threads == 1 ? "" : "s");
    double wall = 0, cpu = 0;
    for (int p = 0; p < SWEEP_PHASES; p++) {
        n += snprintf(line + n, sizeof line - (size_t)n, " %s %.3f/%.3f", phase_names[p], t->wall[p], t->cpu[p]);
        wall += t->wall[p], cpu += t->cpu[p];
    }
    snprintf(line + n, sizeof line - (size_t)n, "; total %.3f/%.3f s (wall/cpu)\n", wall, cpu);
    fputs(line, stderr); /* one write: the ranks' lines do not interleave */
}
