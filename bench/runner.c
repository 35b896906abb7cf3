/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The child-process runner (runner.h). Protocol on the pipe, one line each: "R n" and the roots
 * (roots_store.c), "T wall cpu" per timed run, "E message" for a solver error, "D" when done. */
#include "runner.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Limits and quiet output for a child; then either the solver here, or the MPSolve helper (whose
 * library cannot share a process with GNU MPC: both define mpc_init2, mpc_clear, ...). */
static void child(int fd, int poly_fd, bench_solve_fn fn, const bench_poly_t *p, const bench_setting_t *s,
                  const bench_run_opts_t *o)
{
    struct rlimit rl = {(rlim_t)o->mem_limit_mb << 20, (rlim_t)o->mem_limit_mb << 20};
    setrlimit(RLIMIT_AS, &rl);
    int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) { /* peers may print (MPSolve does) */
        dup2(devnull, 1);
        dup2(devnull, 2);
    }
    if (poly_fd < 0) bench_child_loop(fd, fn, p, s, o);
    dup2(poly_fd, 0);
    char a_fd[16], a_solver[16], a_digits[32], a_budget[32], a_timeout[32], a_min[16], a_max[16], a_long[32];
    snprintf(a_fd, sizeof a_fd, "%d", fd);
    snprintf(a_solver, sizeof a_solver, "%d", (int)s->solver);
    snprintf(a_digits, sizeof a_digits, "%ld", s->digits);
    snprintf(a_budget, sizeof a_budget, "%.17g", o->budget);
    snprintf(a_timeout, sizeof a_timeout, "%.17g", o->timeout);
    snprintf(a_min, sizeof a_min, "%d", o->min_reps);
    snprintf(a_max, sizeof a_max, "%d", o->max_reps);
    snprintf(a_long, sizeof a_long, "%.17g", o->long_budget);
    const char *helper = bench_mpsolve_helper();
    char *args[] = {(char *)helper, a_fd, a_solver, a_digits, a_budget, a_timeout, a_min, a_max, a_long, NULL};
    execv(helper, args);
    FILE *w = fdopen(fd, "w");
    fprintf(w, "E cannot run %s: %s\n", helper, strerror(errno));
    fclose(w);
    _exit(0);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double bench_quantile(const double *v, long n, double q)
{
    if (n <= 0) return NAN;
    double x = q * (double)(n - 1);
    long i = (long)floor(x);
    if (i >= n - 1) return v[n - 1];
    return v[i] + (x - (double)i) * (v[i + 1] - v[i]);
}

void bench_run(bench_run_t *r, bench_solve_fn fn, const bench_poly_t *p, const bench_setting_t *s,
               const bench_run_opts_t *o)
{
    memset(r, 0, sizeof *r);
    int fds[2];
    if (pipe(fds)) {
        r->status = RUN_ERROR;
        snprintf(r->msg, sizeof r->msg, "pipe: %s", strerror(errno));
        return;
    }
    int poly_fd = -1;
    if (s->solver == SOLVER_MPS_SECULAR || s->solver == SOLVER_MPS_STANDARD) {
        char tmpl[] = "/tmp/fivbench-poly-XXXXXX";
        poly_fd = mkstemp(tmpl);
        if (poly_fd < 0) {
            r->status = RUN_ERROR;
            snprintf(r->msg, sizeof r->msg, "mkstemp: %s", strerror(errno));
            close(fds[0]), close(fds[1]);
            return;
        }
        unlink(tmpl);
        FILE *pf = fdopen(dup(poly_fd), "w");
        bench_poly_write(pf, p);
        fclose(pf);
        lseek(poly_fd, 0, SEEK_SET);
    }
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        r->status = RUN_ERROR;
        snprintf(r->msg, sizeof r->msg, "fork: %s", strerror(errno));
        close(fds[0]), close(fds[1]);
        if (poly_fd >= 0) close(poly_fd);
        return;
    }
    if (pid == 0) {
        close(fds[0]);
        child(fds[1], poly_fd, fn, p, s, o);
    }
    close(fds[1]);
    if (poly_fd >= 0) close(poly_fd);
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    double deadline = now(CLOCK_MONOTONIC) + o->timeout;
    int timed_out = 0;
    for (;;) {
        double left = deadline - now(CLOCK_MONOTONIC);
        if (left <= 0) {
            timed_out = 1;
            break;
        }
        struct pollfd pf = {fds[0], POLLIN, 0};
        int k = poll(&pf, 1, (int)fmin(left * 1000 + 1, 1000));
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) continue;
        if (len + 65536 > cap) buf = realloc(buf, cap *= 2);
        ssize_t got = read(fds[0], buf + len, cap - len - 1);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) break;
        len += (size_t)got;
    }
    close(fds[0]);
    int st = 0;
    if (timed_out) kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
    buf[len] = 0;
    /* parse */
    FILE *f = fmemopen(buf, len, "r");
    char *line = NULL;
    size_t lcap = 0;
    long tcap = 0;
    int done = 0, err = 0;
    char info[BENCH_INFO_LEN] = "";
    while (f && getline(&line, &lcap, f) > 0) {
        if (line[0] == 'I') {
            line[strcspn(line, "\n")] = 0;
            snprintf(info, sizeof info, "%s", line + 2);
        } else if (line[0] == 'R') {
            long n = atol(line + 2);
            if (bench_roots_read(&r->roots, f, n) == 0) {
                r->have_roots = 1;
                snprintf(r->roots.info, sizeof r->roots.info, "%s", info);
            } else bench_roots_clear(&r->roots);
        } else if (line[0] == 'T') {
            if (r->reps == tcap) {
                tcap = tcap ? 2 * tcap : 16;
                r->wall = realloc(r->wall, sizeof(double) * (size_t)tcap);
                r->cpu = realloc(r->cpu, sizeof(double) * (size_t)tcap);
            }
            sscanf(line + 2, "%lf %lf", &r->wall[r->reps], &r->cpu[r->reps]);
            r->reps++;
        } else if (line[0] == 'E') {
            err = 1;
            line[strcspn(line, "\n")] = 0;
            snprintf(r->msg, sizeof r->msg, "%s", line + 2);
        } else if (line[0] == 'D') {
            done = 1;
        }
    }
    free(line);
    if (f) fclose(f);
    free(buf);
    if (r->reps > 1) {
        qsort(r->wall, (size_t)r->reps, sizeof(double), cmp_d);
        qsort(r->cpu, (size_t)r->reps, sizeof(double), cmp_d);
    }
    if (err) r->status = RUN_ERROR;
    else if (r->have_roots && r->reps > 0) {
        r->status = RUN_OK;
        if (!done) snprintf(r->msg, sizeof r->msg, "%s after %ld timed runs",
                            timed_out ? "time limit" : "child died", r->reps);
    } else if (timed_out) {
        r->status = RUN_TIMEOUT;
        snprintf(r->msg, sizeof r->msg, "no result within %.0f s (killed)", o->timeout);
    } else if (WIFSIGNALED(st)) {
        r->status = RUN_CRASH;
        snprintf(r->msg, sizeof r->msg, "killed by signal %d (%s)", WTERMSIG(st), strsignal(WTERMSIG(st)));
    } else {
        r->status = RUN_CRASH;
        snprintf(r->msg, sizeof r->msg, "child exited with status %d without a result", WEXITSTATUS(st));
    }
}

void bench_run_clear(bench_run_t *r)
{
    if (r->have_roots) bench_roots_clear(&r->roots);
    free(r->wall);
    free(r->cpu);
    memset(r, 0, sizeof *r);
}
