/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Child processes through posix_spawn and waitpid, registered so that a signal to fiv kills and reaps
 * them (cli_files.h). */
#define _GNU_SOURCE /* posix_spawn_file_actions_addchdir_np (glibc 2.29) */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_files.h"
#include "interrupt.h"

extern char **environ;

int cli_on_path(const char *program)
{
    const char *path = getenv("PATH");
    if (!path) return 0;
    for (const char *p = path;; p++) {
        const char *end = strchr(p, ':');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        char file[PATH_MAX];
        struct stat st;
        if ((size_t)snprintf(file, sizeof file, "%.*s/%s", (int)n, n ? p : ".", program) < sizeof file &&
            stat(file, &st) == 0 && S_ISREG(st.st_mode) && access(file, X_OK) == 0)
            return 1;
        if (!end) return 0;
        p = end;
    }
}

int cli_run(const char *const argv[], const char *cwd)
{
    posix_spawn_file_actions_t fa;
    posix_spawnattr_t at;
    if (posix_spawn_file_actions_init(&fa)) return errno = ENOMEM, -1;
    if (posix_spawnattr_init(&at)) {
        posix_spawn_file_actions_destroy(&fa);
        return errno = ENOMEM, -1;
    }
    /* the child starts with every signal unblocked and at its default action (fiv ignores SIGPIPE and
     * SIGXFSZ, and may have its handled signals blocked right now) */
    sigset_t none, dfl;
    sigemptyset(&none);
    sigfillset(&dfl);
    sigdelset(&dfl, SIGKILL);
    sigdelset(&dfl, SIGSTOP);
    int rc = posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    if (!rc) rc = posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    if (!rc) rc = posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (!rc && cwd) rc = posix_spawn_file_actions_addchdir_np(&fa, cwd);
    if (!rc) rc = posix_spawnattr_setsigmask(&at, &none);
    if (!rc) rc = posix_spawnattr_setsigdefault(&at, &dfl);
    if (!rc) rc = posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    if (!rc) { /* blocked from the spawn until the child is registered: a signal between them would miss it */
        sigset_t saved;
        cli_guard_block(&saved);
        rc = posix_spawnp(&pid, argv[0], &fa, &at, (char *const *)argv, environ);
        if (!rc) cli_guard_child(pid);
        cli_guard_unblock(&saved);
    }
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    if (rc) return errno = rc, -1;
    int status;
    pid_t w;
    while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR) continue;
    cli_guard_child(0);
    if (w < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/* The names in folder dir, each followed by a NUL, in one allocated block (*len bytes); NULL when
 * the folder cannot be read or memory is short. */
static char *list_names(const char *dir, size_t *len)
{
    DIR *dp = opendir(dir);
    if (!dp) return NULL;
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    for (struct dirent *e; f && (e = readdir(dp));) fwrite(e->d_name, 1, strlen(e->d_name) + 1, f);
    closedir(dp);
    if (!f || fclose(f)) {
        free(buf);
        return NULL;
    }
    return buf;
}

static int listed(const char *names, size_t len, const char *name)
{
    for (size_t at = 0; at < len; at += strlen(names + at) + 1)
        if (!strcmp(names + at, name)) return 1;
    return 0;
}

/* Removes what gnuplot added to the folder since `before` (its charts, perhaps half drawn). */
static void remove_added(const cli_outdir_t *d, const char *before, size_t len)
{
    size_t now_len;
    char *now = list_names(d->tmp, &now_len);
    for (size_t at = 0; now && at < now_len; at += strlen(now + at) + 1) {
        char path[PATH_MAX];
        if (!listed(before, len, now + at) && !cli_outdir_path(path, sizeof path, d, now + at)) unlink(path);
    }
    free(now);
}

int cli_gnuplot(cli_outdir_t *d, const char *script, const char *who)
{
    if (!cli_outdir_ok(d)) return 0; /* the run has failed: no chart is drawn into a folder that is discarded */
    size_t len = 0;
    char *before = list_names(d->tmp, &len);
    const char *argv[] = {"gnuplot", script, NULL};
    int st = before ? cli_run(argv, d->tmp) : -1;
    int e = errno;
    /* "charts skipped" is then true: none is left half drawn (a full disk, a gnuplot error midway) */
    if (st != 0 && before) remove_added(d, before, len);
    free(before);
    if (st == 0) return 1;
    if (st < 0 && e == ENOENT)
        fprintf(stderr, "%s: gnuplot not found: charts skipped (data and %s kept)\n", who, script);
    else if (st < 0)
        fprintf(stderr, "%s: cannot run gnuplot (%s): charts skipped (data and %s kept)\n", who, strerror(e), script);
    else
        fprintf(stderr, "%s: gnuplot failed on %s (status %d): charts skipped (data and %s kept)\n", who, script, st,
                script);
    return 0;
}
