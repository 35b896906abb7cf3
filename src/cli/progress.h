/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Progress on standard error while a command works, only when standard error is a terminal (quiet in
 * pipes, files and tests): a count ("fiv perturb: 12 of 100 solves, 3 s") where the work is counted, a
 * clock ("fiv roots: solving, 3 s") where it is one long call, each line redrawn in place and erased
 * when the work is done, so that what follows on stderr (the summary) starts on a clean line. */
#ifndef FIV_CLI_PROGRESS_H
#define FIV_CLI_PROGRESS_H

#include <pthread.h>

typedef struct {
    const char *who, *what;
    int on;                 /* standard error is a terminal */
    double t0, shown;       /* when the work started, when a line was last drawn (monotonic seconds) */
    long done, total;       /* the count (total 0: a clock only) */
    const char *unit;
    int drawn;              /* a line is on the screen */
    int ticking, stopping;  /* the clock's thread runs / is asked to stop */
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
} cli_progress_t;

/* Work of unknown length: after the first second, "WHO: WHAT, N s" once a second until stopped. */
void cli_progress_start(cli_progress_t *p, const char *who, const char *what);
/* Counted work: "WHO: DONE of TOTAL UNIT, N s", redrawn at most ten times a second (thread-safe). */
void cli_progress_counted(cli_progress_t *p, const char *who, const char *unit, long total);
void cli_progress_step(cli_progress_t *p, long done);
/* The library's progress callbacks (ctx a cli_progress_t begun by cli_progress_counted). */
void cli_progress_callback(void *ctx, long done, long total);
/* Stops the clock, erases the line. */
void cli_progress_stop(cli_progress_t *p);

#endif
