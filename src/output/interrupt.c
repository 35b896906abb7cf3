/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Signals, allocation failure and the end of a run (interrupt.h).
 *
 * This is the program's one piece of mutable state outside the commands' stacks: a signal handler can
 * reach nothing else. Everything the handler reads is published before it is needed through lock-free
 * atomics (the paths are written first, then the flag that makes them valid), and the handler calls
 * only async-signal-safe functions: kill, waitpid, open, read, openat, getdents64, unlinkat, lseek,
 * close, unlink, write, pthread_self, pthread_kill, _exit. (getdents64 is the system call under readdir; readdir
 * itself may allocate, which a handler must not.)
 *
 * A signal that reaches another thread (OpenMP's workers) is passed on to the main thread, so that the
 * main thread's blocking (cli_guard_block) covers the whole process. SIGABRT is handled where it is
 * raised: abort() does not return to let it be passed on. */
#define _GNU_SOURCE
#include "interrupt.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static struct {
    char tmp[PATH_MAX], final[PATH_MAX], lock[PATH_MAX], kept[PATH_MAX];
    atomic_int tmp_set, final_set, folder_done, lock_fd, child, stdout_state, main_ended, kept_set;
    atomic_flag ending;
    pthread_t main;
} guard = {.lock_fd = -1, .ending = ATOMIC_FLAG_INIT};

static const int handled[] = {SIGINT, SIGTERM, SIGHUP, SIGABRT};

static void handled_set(sigset_t *s)
{
    sigemptyset(s);
    for (size_t k = 0; k < sizeof handled / sizeof *handled; k++) sigaddset(s, handled[k]);
}

void cli_guard_block(sigset_t *saved)
{
    sigset_t s;
    handled_set(&s);
    pthread_sigmask(SIG_BLOCK, &s, saved);
}

void cli_guard_unblock(const sigset_t *saved) { pthread_sigmask(SIG_SETMASK, saved, NULL); }

/* Copies text into a registry buffer; the caller then sets the flag that makes it valid. */
static void put(char *dst, const char *src)
{
    size_t n = strlen(src);
    if (n >= PATH_MAX) n = PATH_MAX - 1;
    memcpy(dst, src, n);
    dst[n] = 0;
}

void cli_guard_folder(const char *tmp, const char *final)
{
    atomic_store(&guard.tmp_set, 0);
    atomic_store(&guard.final_set, 0);
    if (!tmp) return;
    put(guard.tmp, tmp);
    put(guard.final, final);
    atomic_store(&guard.folder_done, 0);
    atomic_store(&guard.final_set, 1);
    atomic_store(&guard.tmp_set, 1);
}

void cli_guard_folder_done(void)
{
    atomic_store(&guard.tmp_set, 0);
    atomic_store(&guard.folder_done, 1);
}

void cli_guard_lock(const char *path, int fd)
{
    atomic_store(&guard.lock_fd, -1);
    if (!path) return;
    put(guard.lock, path);
    atomic_store(&guard.lock_fd, fd);
}

void cli_guard_child(pid_t pid) { atomic_store(&guard.child, (int)pid); }
void cli_guard_stdout(int state) { atomic_store(&guard.stdout_state, state); }

static int remove_tree_at(int dirfd, const char *name, int depth)
{
    if (unlinkat(dirfd, name, AT_REMOVEDIR) == 0 || errno == ENOENT) return 0;
    if (depth <= 0 || (errno != ENOTEMPTY && errno != EEXIST)) return -1;
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return -1;
    _Alignas(struct dirent64) char buf[2048];
    /* entries removed while the folder is read may be skipped: read it again from the start until a
     * pass finds it empty, or removes nothing */
    for (int pass = 0; pass < 64; pass++) {
        long seen = 0, removed = 0;
        ssize_t n;
        lseek(fd, 0, SEEK_SET);
        while ((n = getdents64(fd, buf, sizeof buf)) > 0)
            for (ssize_t at = 0; at < n;) {
                const struct dirent64 *e = (const struct dirent64 *)(buf + at);
                at += e->d_reclen;
                const char *s = e->d_name;
                if (s[0] == '.' && (!s[1] || (s[1] == '.' && !s[2]))) continue;
                seen++;
                if (unlinkat(fd, s, 0) == 0 || (errno == EISDIR && remove_tree_at(fd, s, depth - 1) == 0))
                    removed++;
            }
        if (!seen || !removed) break;
    }
    close(fd);
    return unlinkat(dirfd, name, AT_REMOVEDIR) == 0 || errno == ENOENT ? 0 : -1;
}

int cli_remove_tree(const char *path) { return remove_tree_at(AT_FDCWD, path, 8); }

/* Kills and reaps the child, removes the temporary folder, releases the lock. */
static void undo(void)
{
    pid_t c = (pid_t)atomic_exchange(&guard.child, 0);
    if (c > 0) {
        kill(c, SIGKILL);
        while (waitpid(c, NULL, 0) < 0 && errno == EINTR) continue;
    }
    if (atomic_exchange(&guard.tmp_set, 0)) cli_remove_tree(guard.tmp);
    int fd = atomic_exchange(&guard.lock_fd, -1);
    if (fd >= 0) { /* unlinked while still held: a waiting run then locks a fresh file (cli_outdir.c) */
        unlink(guard.lock);
        close(fd);
    }
}

void cli_guard_cleanup(void)
{
    undo();
    atomic_store(&guard.main_ended, 1);
}

static size_t append(char *buf, size_t at, size_t cap, const char *s)
{
    while (*s && at + 1 < cap) buf[at++] = *s++;
    return at;
}

void cli_guard_kept(const char *path)
{
    atomic_store(&guard.kept_set, 0);
    if (!path) return;
    put(guard.kept, path);
    atomic_store(&guard.kept_set, 1);
}

/* The records of the kept file: its complete lines after the first (a header), with open and read only;
 * -1 when it cannot be read. */
static long kept_records(void)
{
    int fd = open(guard.kept, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    char buf[4096];
    long lines = 0;
    for (ssize_t got; (got = read(fd, buf, sizeof buf)) != 0;) {
        if (got < 0) {
            if (errno == EINTR) continue;
            lines = 0;
            break;
        }
        for (ssize_t i = 0; i < got; i++) lines += buf[i] == '\n';
    }
    close(fd);
    return lines > 0 ? lines - 1 : 0;
}

/* "; PATH holds N samples, kept for --resume" with async-signal-safe calls only. */
static size_t append_kept(char *line, size_t n, size_t cap)
{
    if (!atomic_load(&guard.kept_set)) return n;
    long k = kept_records();
    char num[24], *p = num + sizeof num;
    *--p = 0;
    unsigned long v = k < 0 ? 0 : (unsigned long)k;
    do *--p = (char)('0' + v % 10), v /= 10;
    while (v);
    n = append(line, n, cap, "; ");
    n = append(line, n, cap, guard.kept);
    if (k < 0) return append(line, n, cap, " could not be read");
    n = append(line, n, cap, " holds ");
    n = append(line, n, cap, p);
    return append(line, n, cap, k == 1 ? " sample, kept for --resume" : " samples, kept for --resume");
}

_Noreturn void cli_guard_fail(const char *what, int status)
{
    sigset_t saved; /* never restored: the run ends here */
    cli_guard_block(&saved); /* a signal now must not re-enter this thread, which then could never finish */
    if (atomic_flag_test_and_set(&guard.ending))
        for (;;) pause(); /* another thread is already ending the run; it exits the process */
    int committed = atomic_load(&guard.folder_done) && atomic_load(&guard.final_set);
    int building = atomic_load(&guard.tmp_set) && atomic_load(&guard.final_set);
    undo();
    char line[PATH_MAX + 256];
    size_t n = append(line, 0, sizeof line, "fiv: ");
    n = append(line, n, sizeof line, what);
    n = append(line, n, sizeof line, "; ");
    int out = atomic_load(&guard.stdout_state);
    if (!committed && out == CLI_STDOUT_NONE) {
        n = append(line, n, sizeof line, "no output was written");
        if (building) {
            n = append(line, n, sizeof line, " (");
            n = append(line, n, sizeof line, guard.final);
            n = append(line, n, sizeof line,
                       atomic_load(&guard.kept_set) ? "'s files unchanged but for its checkpoints)" : " unchanged)");
        }
        n = append_kept(line, n, sizeof line);
    } else {
        if (committed || building) {
            n = append(line, n, sizeof line, guard.final);
            n = append(line, n, sizeof line, committed ? " was written in full, " : " unchanged, ");
        }
        n = append(line, n, sizeof line,
                   out == CLI_STDOUT_WRITING   ? "standard output is incomplete"
                   : out == CLI_STDOUT_WRITTEN ? "standard output was written in full"
                                               : "nothing on standard output");
    }
    n = append(line, n, sizeof line, "\n");
    ssize_t w = write(STDERR_FILENO, line, n);
    (void)w;
    _exit(status);
}

static void on_signal(int sig)
{
    if (sig != SIGABRT && !pthread_equal(pthread_self(), guard.main)) {
        pthread_kill(guard.main, sig); /* handled there, under its blocking */
        return;
    }
    cli_guard_fail(sig == SIGABRT ? "aborted" : "interrupted", 128 + sig);
}

/* exit() called before main's end is a library ending the run (libgomp does when it cannot allocate):
 * it would leave the temporary folder, with the library's status (1 would read "uncertified"). */
static void on_exit_call(void)
{
    if (!atomic_load(&guard.main_ended)) cli_guard_fail("a library ended the run", 2);
}

/* A closed standard descriptor gets /dev/null opened the other way round: any use of it fails as it
 * would have (EBADF), and no file opened later can take its number. */
static void hold_closed_std_fds(void)
{
    for (int fd = 0; fd <= 2; fd++) {
        if (fcntl(fd, F_GETFD) >= 0 || errno != EBADF) continue;
        int g = open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
        if (g >= 0 && g != fd) {
            dup2(g, fd);
            close(g);
        }
    }
}

void cli_guard_install(void)
{
    hold_closed_std_fds();
    guard.main = pthread_self();
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART;
    handled_set(&sa.sa_mask);
    for (size_t k = 0; k < sizeof handled / sizeof *handled; k++) sigaction(handled[k], &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
    signal(SIGXFSZ, SIG_IGN);
    atexit(on_exit_call);
}
