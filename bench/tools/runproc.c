/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * runproc: one command run as a whole process and measured, with as little of the runner's own cost in
 * the figure as it can manage (issue 29). bench/cli_runs.sh timed each run through /usr/bin/time and
 * timeout, two more processes whose start-up (about 10 ms here) was in every figure and pulled the
 * ratios of small inputs toward 1. This runner spawns the command itself (posix_spawn, which glibc
 * does with a vfork-like clone), reads the monotonic clock just before the spawn and just after wait4
 * returns, and takes CPU time and peak memory from wait4's rusage.
 *
 *   runproc [-t SECONDS] [-o FILE] [-e FILE] [--] COMMAND [ARG...]
 *
 * -t: the time limit (default none); at the limit the command's process group is killed (SIGKILL).
 * -o, -e: its standard output and error (default /dev/null); standard input is /dev/null.
 * The command runs in a process group of its own, so that the kill reaches its children too; the
 * group is killed also when the command ends (so nothing it started outlives the run) and when runproc
 * itself gets SIGINT, SIGTERM or SIGHUP.
 *
 * Prints one line on standard output:  WALL_S CPU_S PEAK_KB STATUS CODE
 *   WALL_S   seconds from just before the spawn to the command's end (to the kill, at the limit)
 *   CPU_S    user + system seconds of the command and its waited-for children (rusage)
 *   PEAK_KB  the largest resident set among them, kB (rusage's ru_maxrss); at least runproc's own (about
 *            1.3 MB), which the spawned child shares until its exec and the kernel counts as its peak
 *   STATUS   ok (exit status 0), failed (another exit status, or a signal) or timeout
 *   CODE     exit=N or signal=N
 * Exit status: 0 when the command exited 0, 1 when it failed, 124 at the limit (as timeout(1) does),
 * 125 when runproc could not run it (usage, an output file, the spawn: one line on standard error and
 * no measurement line), 128 + N when runproc was stopped by signal N.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

enum { EXIT_RUNPROC_ERROR = 125, EXIT_TIMEOUT = 124 };

struct options {
    double limit_s; /* 0: none */
    const char *out_path;
    const char *err_path;
    char **argv; /* the command */
};

static int usage(const char *why) {
    fprintf(stderr, "runproc: %s\nusage: runproc [-t SECONDS] [-o FILE] [-e FILE] [--] COMMAND [ARG...]\n", why);
    return EXIT_RUNPROC_ERROR;
}

/* 0 and the options, or runproc's error status (after one line on stderr) */
static int parse_options(int argc, char **argv, struct options *o) {
    o->limit_s = 0;
    o->out_path = "/dev/null";
    o->err_path = "/dev/null";
    int i = 1;
    for (; i < argc && argv[i][0] == '-'; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--") == 0) {
            i++;
            break;
        }
        if ((strcmp(a, "-t") && strcmp(a, "-o") && strcmp(a, "-e")) || a[2] != '\0')
            return usage("unknown option");
        if (i + 1 >= argc)
            return usage("an option without its value");
        const char *v = argv[++i];
        if (a[1] == 'o') {
            o->out_path = v;
        } else if (a[1] == 'e') {
            o->err_path = v;
        } else {
            char *end;
            errno = 0;
            o->limit_s = strtod(v, &end);
            if (errno || end == v || *end != '\0' || !(o->limit_s > 0) || o->limit_s > 1e7)
                return usage("-t: the limit must be a number of seconds in (0, 1e7]");
        }
    }
    if (i >= argc)
        return usage("no command");
    o->argv = argv + i;
    return 0;
}

static int now(struct timespec *t) {
    if (clock_gettime(CLOCK_MONOTONIC, t) != 0) {
        perror("runproc: clock_gettime");
        return -1;
    }
    return 0;
}

static double seconds_between(const struct timespec *a, const struct timespec *b) {
    return (double)(b->tv_sec - a->tv_sec) + 1e-9 * (double)(b->tv_nsec - a->tv_nsec);
}

/* the command's standard output or error, opened here so that a failure names the file */
static int open_output(const char *path) {
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        fprintf(stderr, "runproc: %s: %s\n", path, strerror(errno));
    return fd;
}

/* the child's file descriptors, its own process group, default signals and an empty mask */
static int spawn_setup(int out_fd, int err_fd, posix_spawn_file_actions_t *fa, posix_spawnattr_t *at) {
    int e;
    if ((e = posix_spawn_file_actions_init(fa)) != 0)
        goto fail;
    if ((e = posix_spawn_file_actions_addopen(fa, 0, "/dev/null", O_RDONLY, 0)) != 0 ||
        (e = posix_spawn_file_actions_adddup2(fa, out_fd, 1)) != 0 ||
        (e = posix_spawn_file_actions_adddup2(fa, err_fd, 2)) != 0)
        goto fail_fa;
    if ((e = posix_spawnattr_init(at)) != 0)
        goto fail_fa;
    sigset_t none, all;
    if (sigemptyset(&none) != 0 || sigfillset(&all) != 0) {
        e = errno;
        goto fail_at;
    }
    short flags = POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
    if ((e = posix_spawnattr_setflags(at, flags)) != 0 || (e = posix_spawnattr_setpgroup(at, 0)) != 0 ||
        (e = posix_spawnattr_setsigmask(at, &none)) != 0 || (e = posix_spawnattr_setsigdefault(at, &all)) != 0)
        goto fail_at;
    return 0;
fail_at:
    posix_spawnattr_destroy(at);
fail_fa:
    posix_spawn_file_actions_destroy(fa);
fail:
    fprintf(stderr, "runproc: setting up the spawn: %s\n", strerror(e));
    return -1;
}

/* SIGKILL to the command's group; a group already empty is no error */
static int kill_group(pid_t pid) {
    if (kill(-pid, SIGKILL) != 0 && errno != ESRCH) {
        perror("runproc: kill");
        return -1;
    }
    return 0;
}

struct outcome {
    int wait_status;
    struct rusage usage;
    int timed_out;
    int stopped_by; /* the signal that stopped runproc itself, or 0 */
};

/* waits for pid to end, or for the deadline (none when limit_s is 0), or for a signal that stops runproc
 * (all watched signals are blocked, so sigtimedwait takes them one at a time); then kills the command's
 * group while the command is still a zombie (so its group id cannot have been reused) and reaps it */
static int wait_for(pid_t pid, const struct timespec *start, double limit_s, const sigset_t *watched,
                    struct outcome *r) {
    memset(r, 0, sizeof *r);
    for (;;) {
        siginfo_t info;
        info.si_pid = 0;
        if (waitid(P_PID, (id_t)pid, &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
            perror("runproc: waitid");
            return -1;
        }
        if (info.si_pid == pid)
            break;
        struct timespec t, *timeout = NULL;
        if (limit_s > 0) {
            struct timespec cur;
            if (now(&cur) != 0)
                return -1;
            double left = limit_s - seconds_between(start, &cur);
            if (left <= 0) {
                r->timed_out = 1;
                break;
            }
            t.tv_sec = (time_t)left;
            t.tv_nsec = (long)((left - (double)t.tv_sec) * 1e9);
            timeout = &t;
        }
        int sig = sigtimedwait(watched, NULL, timeout);
        if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) {
            r->stopped_by = sig;
            break;
        }
        if (sig < 0 && errno != EAGAIN && errno != EINTR) {
            perror("runproc: sigtimedwait");
            return -1;
        }
    }
    if (kill_group(pid) != 0)
        return -1;
    while (wait4(pid, &r->wait_status, 0, &r->usage) < 0) {
        if (errno != EINTR) {
            perror("runproc: wait4");
            return -1;
        }
    }
    return 0;
}

static int report(const struct outcome *r, double wall_s) {
    double cpu = (double)(r->usage.ru_utime.tv_sec + r->usage.ru_stime.tv_sec) +
                 1e-6 * (double)(r->usage.ru_utime.tv_usec + r->usage.ru_stime.tv_usec);
    const char *status = "failed";
    int exit_status = 1;
    if (r->timed_out) {
        status = "timeout";
        exit_status = EXIT_TIMEOUT;
    } else if (WIFEXITED(r->wait_status) && WEXITSTATUS(r->wait_status) == 0) {
        status = "ok";
        exit_status = 0;
    }
    const char *kind = WIFSIGNALED(r->wait_status) ? "signal" : "exit";
    int code = WIFSIGNALED(r->wait_status) ? WTERMSIG(r->wait_status) : WEXITSTATUS(r->wait_status);
    if (printf("%.6f %.6f %ld %s %s=%d\n", wall_s, cpu, r->usage.ru_maxrss, status, kind, code) < 0 ||
        fflush(stdout) != 0) {
        perror("runproc: standard output");
        return EXIT_RUNPROC_ERROR;
    }
    return r->stopped_by ? 128 + r->stopped_by : exit_status;
}

/* the signals runproc watches, blocked before the spawn (so that a command that ends at once still leaves
 * its SIGCHLD pending); SIGCHLD at its default, since an inherited SIG_IGN would reap the command unseen */
static int watch_signals(sigset_t *watched) {
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    if (sigemptyset(&dfl.sa_mask) != 0 || sigaction(SIGCHLD, &dfl, NULL) != 0 || sigemptyset(watched) != 0 ||
        sigaddset(watched, SIGCHLD) != 0 || sigaddset(watched, SIGINT) != 0 || sigaddset(watched, SIGTERM) != 0 ||
        sigaddset(watched, SIGHUP) != 0 || sigprocmask(SIG_BLOCK, watched, NULL) != 0) {
        perror("runproc: signals");
        return -1;
    }
    return 0;
}

int main(int argc, char **argv) {
    struct options o;
    int e = parse_options(argc, argv, &o);
    if (e != 0)
        return e;
    sigset_t watched;
    if (watch_signals(&watched) != 0)
        return EXIT_RUNPROC_ERROR;
    int out_fd = open_output(o.out_path);
    if (out_fd < 0)
        return EXIT_RUNPROC_ERROR;
    int err_fd = open_output(o.err_path);
    posix_spawn_file_actions_t fa;
    posix_spawnattr_t at;
    if (err_fd < 0 || spawn_setup(out_fd, err_fd, &fa, &at) != 0) {
        close(out_fd);
        if (err_fd >= 0)
            close(err_fd);
        return EXIT_RUNPROC_ERROR;
    }
    struct timespec start, end;
    pid_t pid;
    struct outcome r;
    int status = EXIT_RUNPROC_ERROR;
    if (now(&start) != 0)
        goto done;
    if ((e = posix_spawnp(&pid, o.argv[0], &fa, &at, o.argv, environ)) != 0) {
        fprintf(stderr, "runproc: %s: %s\n", o.argv[0], strerror(e));
        goto done;
    }
    if (wait_for(pid, &start, o.limit_s, &watched, &r) == 0 && now(&end) == 0)
        status = report(&r, seconds_between(&start, &end));
    else
        (void)kill_group(pid); /* nothing left running after a failed wait (it says so itself if it fails) */
done:
    posix_spawnattr_destroy(&at);
    posix_spawn_file_actions_destroy(&fa);
    if (close(out_fd) != 0 || close(err_fd) != 0) { /* the command wrote through its own copies */
        perror("runproc: close");
        status = EXIT_RUNPROC_ERROR;
    }
    return status;
}
