/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Progress lines on a terminal's standard error (progress.h). */
#include "progress.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "interrupt.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Under p->lock. */
static void draw(cli_progress_t *p, double t)
{
    if (p->total > 0)
        fprintf(stderr, "\r\033[K%s: %ld of %ld %s, %.0f s", p->who, p->done, p->total, p->unit, t - p->t0);
    else fprintf(stderr, "\r\033[K%s: %s, %.0f s", p->who, p->what, t - p->t0);
    fflush(stderr);
    p->drawn = 1;
    p->shown = t;
}

static void begin(cli_progress_t *p, const char *who, const char *what, const char *unit, long total)
{
    memset(p, 0, sizeof *p);
    p->who = who, p->what = what, p->unit = unit, p->total = total;
    p->on = isatty(STDERR_FILENO);
    p->t0 = p->shown = now();
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
}

static void *tick(void *arg)
{
    cli_progress_t *p = arg;
    pthread_mutex_lock(&p->lock);
    while (!p->stopping) {
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_sec += 1;
        if (pthread_cond_timedwait(&p->wake, &p->lock, &until) == ETIMEDOUT && !p->stopping) draw(p, now());
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

void cli_progress_start(cli_progress_t *p, const char *who, const char *what)
{
    begin(p, who, what, NULL, 0);
    if (!p->on) return;
    sigset_t saved; /* the clock's thread takes no signal: the main thread handles them (interrupt.h) */
    cli_guard_block(&saved);
    p->ticking = pthread_create(&p->thread, NULL, tick, p) == 0;
    cli_guard_unblock(&saved);
}

void cli_progress_counted(cli_progress_t *p, const char *who, const char *unit, long total)
{
    begin(p, who, NULL, unit, total);
}

static void update(cli_progress_t *p, long done, long total)
{
    if (!p->on) return;
    pthread_mutex_lock(&p->lock);
    p->done = done;
    if (total > 0) p->total = total;
    double t = now();
    if (t - p->shown >= 0.1 || done == p->total) draw(p, t);
    pthread_mutex_unlock(&p->lock);
}

void cli_progress_step(cli_progress_t *p, long done) { update(p, done, 0); }

void cli_progress_callback(void *ctx, long done, long total) { update(ctx, done, total); }

void cli_progress_stop(cli_progress_t *p)
{
    pthread_mutex_lock(&p->lock);
    p->stopping = 1;
    pthread_cond_signal(&p->wake);
    pthread_mutex_unlock(&p->lock);
    if (p->ticking) pthread_join(p->thread, NULL);
    if (p->drawn) fputs("\r\033[K", stderr);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->wake);
}
