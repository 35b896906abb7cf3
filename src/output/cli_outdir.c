/* SPDX-License-Identifier: GPL-3.0-or-later */
/* --out DIR built beside itself and renamed into place when complete (cli_outdir.h). */
#define _GNU_SOURCE /* fopencookie, renameat2 */
#include "cli_outdir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_write.h"
#include "interrupt.h"

/* The file that marks a folder as fiv's own: only such a folder (or an empty one) is replaced. */
static const char marker[] = ".fiv-output";

void cli_outdir_fail(cli_outdir_t *d, const char *name, int e)
{
    if (d->error) return;
    d->error = e ? e : EIO;
    snprintf(d->failed, sizeof d->failed, "%s", name);
}

int cli_outdir_ok(const cli_outdir_t *d) { return !d->error; }

int cli_outdir_path(char *buf, size_t size, const cli_outdir_t *d, const char *name)
{
    return (size_t)snprintf(buf, size, "%s/%s", d->tmp, name) >= size ? -1 : 0;
}

/* ---- one file: a stdio stream whose writes go straight to its descriptor, each checked ---- */

typedef struct {
    int fd;
    cli_outdir_t *d;
    char name[NAME_MAX + 1];
} ofile_t;

static ssize_t ofile_write(void *cookie, const char *buf, size_t n)
{
    ofile_t *o = cookie;
    if (o->d->error) return 0; /* the run has failed: nothing more is written */
    int e = cli_write_all(o->fd, buf, n);
    if (e) {
        cli_outdir_fail(o->d, o->name, e);
        return 0;
    }
    return (ssize_t)n;
}

static int ofile_close(void *cookie)
{
    ofile_t *o = cookie;
    if (close(o->fd)) cli_outdir_fail(o->d, o->name, errno);
    int bad = o->d->error != 0;
    o->d->open_files--;
    free(o);
    return bad ? -1 : 0;
}

FILE *cli_outdir_open(cli_outdir_t *d, const char *name)
{
    char path[PATH_MAX];
    if (d->error) return NULL;
    if (strlen(name) > NAME_MAX || cli_outdir_path(path, sizeof path, d, name)) {
        cli_outdir_fail(d, name, ENAMETOOLONG);
        return NULL;
    }
    ofile_t *o = malloc(sizeof *o);
    if (!o) {
        cli_outdir_fail(d, name, ENOMEM);
        return NULL;
    }
    o->d = d;
    snprintf(o->name, sizeof o->name, "%s", name);
    o->fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (o->fd < 0) {
        cli_outdir_fail(d, name, errno);
        free(o);
        return NULL;
    }
    cookie_io_functions_t io = {.read = NULL, .write = ofile_write, .seek = NULL, .close = ofile_close};
    FILE *f = fopencookie(o, "w", io);
    if (!f) {
        cli_outdir_fail(d, name, ENOMEM);
        close(o->fd);
        free(o);
        return NULL;
    }
    d->open_files++;
    return f;
}

void cli_outdir_write(cli_outdir_t *d, const char *name, int (*write)(FILE *f, const void *ctx), const void *ctx)
{
    FILE *f = cli_outdir_open(d, name);
    if (!f) return;
    if (write(f, ctx)) cli_outdir_fail(d, name, ENOMEM);
    fclose(f); /* its failure is recorded in d */
}

/* ---- begin: the names, the lock, stale folders, the private folder ---- */

/* PARENT/.NAME.fiv-SUFFIX, the names fiv uses beside DIR. -1 when too long. */
static int beside(char *buf, size_t size, const cli_outdir_t *d, const char *suffix)
{
    return (size_t)snprintf(buf, size, "%s/.%s.fiv-%s", d->parent, d->base, suffix) >= size ? -1 : 0;
}

/* DIR without trailing slashes (a link to a folder: the folder), its parent and its name. */
static int split(cli_outdir_t *d, const char *dir, fiv_err_t *err)
{
    size_t n = strlen(dir);
    if (!n) return fiv_err_set(err, FIV_EINPUT, "--out: empty folder name");
    if (n >= sizeof d->final) return fiv_err_set(err, FIV_EINPUT, "--out %.60s...: path too long", dir);
    memcpy(d->final, dir, n + 1);
    while (n > 1 && d->final[n - 1] == '/') d->final[--n] = 0;
    struct stat st;
    if (lstat(d->final, &st) == 0 && S_ISLNK(st.st_mode)) { /* replace the folder it names, not the link */
        char *r = realpath(d->final, NULL);
        if (!r) return fiv_err_set(err, FIV_EINPUT, "--out %s: %s", dir, strerror(errno));
        int long_ = strlen(r) >= sizeof d->final;
        if (!long_) strcpy(d->final, r);
        free(r);
        if (long_) return fiv_err_set(err, FIV_EINPUT, "--out %.60s...: path too long", dir);
    }
    char *slash = strrchr(d->final, '/');
    const char *base = slash ? slash + 1 : d->final;
    if (!*base || !strcmp(base, ".") || !strcmp(base, ".."))
        return fiv_err_set(err, FIV_EINPUT, "--out %s: name the folder itself (not '/', '.' or '..'): fiv builds "
                           "it beside and renames it into place", dir);
    if (strlen(base) + sizeof ".fiv-XXXXXX" + 1 > NAME_MAX)
        return fiv_err_set(err, FIV_EINPUT, "--out %.60s...: folder name too long", dir);
    strcpy(d->base, base);
    if (!slash) strcpy(d->parent, ".");
    else if (slash == d->final) strcpy(d->parent, "/");
    else memcpy(d->parent, d->final, (size_t)(slash - d->final)), d->parent[slash - d->final] = 0;
    if (beside(d->tmp, sizeof d->tmp, d, "XXXXXX") || beside(d->tmp, sizeof d->tmp, d, "lock"))
        return fiv_err_set(err, FIV_EINPUT, "--out %.60s...: path too long", dir);
    return FIV_OK;
}

/* Locks PARENT/.NAME.fiv-lock (its path is in d->tmp). A holder unlinks the file before it lets go, so
 * a file locked after it was unlinked is not the lock: then try again on the new one. */
static int take_lock(cli_outdir_t *d, fiv_err_t *err)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        sigset_t saved;
        cli_guard_block(&saved);
        int fd = open(d->tmp, O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
        if (fd < 0) {
            int e = errno;
            cli_guard_unblock(&saved);
            return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot create its lock %s: %s", d->final, d->tmp, strerror(e));
        }
        if (flock(fd, LOCK_EX | LOCK_NB)) {
            int e = errno;
            close(fd);
            cli_guard_unblock(&saved);
            if (e == EWOULDBLOCK)
                return fiv_err_set(err, FIV_EINPUT, "--out %s: another fiv run is writing it (it holds %s): let it "
                                   "finish, or choose another folder", d->final, d->tmp);
            return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot lock %s: %s", d->final, d->tmp, strerror(e));
        }
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(d->tmp, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
            cli_guard_lock(d->tmp, fd);
            cli_guard_unblock(&saved);
            return FIV_OK;
        }
        close(fd);
        cli_guard_unblock(&saved);
    }
    return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot lock %s: it keeps being replaced", d->final, d->tmp);
}

/* DIR may be replaced: absent, empty, or fiv's (it holds the marker). */
static int replaceable(const cli_outdir_t *d, fiv_err_t *err)
{
    struct stat st;
    if (lstat(d->final, &st)) {
        if (errno == ENOENT) return FIV_OK;
        return fiv_err_set(err, FIV_EINPUT, "--out %s: %s", d->final, strerror(errno));
    }
    if (!S_ISDIR(st.st_mode)) return fiv_err_set(err, FIV_EINPUT, "--out %s: exists and is not a folder", d->final);
    DIR *dp = opendir(d->final);
    if (!dp) return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot read it: %s", d->final, strerror(errno));
    int ours = 0, others = 0;
    for (struct dirent *e; (e = readdir(dp));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (!strcmp(e->d_name, marker)) ours = 1;
        else others = 1;
    }
    closedir(dp);
    if (others && !ours)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: holds files fiv did not write (no %s in it), and fiv replaces "
                           "the folder as a whole: remove it, or choose another folder", d->final, marker);
    return FIV_OK;
}

/* PARENT/.NAME.fiv-XXXXXX folders of ours. Called with the lock held: each is a dead run's. Counted in
 * d->stale, said by commit: a run that fails says one line, its failure. */
static void remove_stale(cli_outdir_t *d)
{
    char prefix[NAME_MAX + 1];
    if ((size_t)snprintf(prefix, sizeof prefix, ".%s.fiv-", d->base) >= sizeof prefix) return;
    size_t pl = strlen(prefix);
    DIR *dp = opendir(d->parent);
    if (!dp) return;
    long removed = 0;
    for (struct dirent *e; (e = readdir(dp));) {
        char path[PATH_MAX];
        struct stat st;
        if (strncmp(e->d_name, prefix, pl) || strlen(e->d_name + pl) != 6 ||
            (size_t)snprintf(path, sizeof path, "%s/%s", d->parent, e->d_name) >= sizeof path ||
            lstat(path, &st) || !S_ISDIR(st.st_mode) || st.st_uid != geteuid())
            continue;
        removed += cli_remove_tree(path) == 0;
    }
    closedir(dp);
    d->stale = removed;
}

int cli_outdir_begin(cli_outdir_t *d, const char *dir, fiv_err_t *err)
{
    memset(d, 0, sizeof *d);
    int rc = split(d, dir, err);
    if (!rc) rc = take_lock(d, err);
    if (!rc) rc = replaceable(d, err);
    if (rc) {
        cli_outdir_abort(d);
        return rc;
    }
    remove_stale(d);
    sigset_t saved;
    cli_guard_block(&saved);
    int ok = !beside(d->tmp, sizeof d->tmp, d, "XXXXXX") && mkdtemp(d->tmp), e = errno; /* fits: split() checked */
    if (ok) cli_guard_folder(d->tmp, d->final);
    cli_guard_unblock(&saved);
    if (!ok) {
        d->tmp[0] = 0;
        cli_outdir_abort(d);
        return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot create a folder in %s: %s", d->final, d->parent,
                           strerror(e));
    }
    return FIV_OK;
}

int cli_outdir_keep(const cli_outdir_t *d, fiv_err_t *err)
{
    char path[PATH_MAX];
    if (mkdir(d->final, 0777) && errno != EEXIST)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot create: %s", d->final, strerror(errno));
    if ((size_t)snprintf(path, sizeof path, "%s/%s", d->final, marker) >= sizeof path)
        return fiv_err_set(err, FIV_EINPUT, "--out %s: path too long", d->final);
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return errno == EEXIST ? FIV_OK : fiv_err_set(err, FIV_EINPUT, "%s: %s", path, strerror(errno));
    static const char text[] = "This folder was written by fiv. The next fiv run into it replaces it as a whole.\n";
    int e = cli_write_all(fd, text, sizeof text - 1);
    if (close(fd) && !e) e = errno;
    return e ? fiv_err_set(err, FIV_EINPUT, "%s: %s", path, strerror(e)) : FIV_OK;
}

/* ---- commit ---- */

static int fsync_path(const char *path)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return errno;
    int e = fsync(fd) ? errno : 0;
    close(fd);
    return e;
}

/* Every file and the folder itself on disk before the rename: a crash after it cannot leave a DIR of
 * empty files (gnuplot's charts included, which fiv did not write itself). */
static void sync_all(cli_outdir_t *d)
{
    DIR *dp = opendir(d->tmp);
    if (!dp) {
        cli_outdir_fail(d, ".", errno);
        return;
    }
    for (struct dirent *e; !d->error && (e = readdir(dp));) {
        char path[PATH_MAX];
        if (e->d_name[0] == '.' && (!e->d_name[1] || !strcmp(e->d_name, ".."))) continue;
        int r = cli_outdir_path(path, sizeof path, d, e->d_name) ? ENAMETOOLONG : fsync_path(path);
        if (r) cli_outdir_fail(d, e->d_name, r);
    }
    closedir(dp);
    int r = d->error ? 0 : fsync_path(d->tmp);
    if (r) cli_outdir_fail(d, ".", r);
}

/* Puts the folder at DIR; old gets where the previous DIR now is ("" when there was none). */
static int swap_into_place(cli_outdir_t *d, char *old, size_t size, fiv_err_t *err)
{
    old[0] = 0;
    if (rename(d->tmp, d->final) == 0) return FIV_OK; /* DIR absent, or an empty folder */
    int e = errno;
    if (e == ENOTEMPTY || e == EEXIST) {
        if (renameat2(AT_FDCWD, d->tmp, AT_FDCWD, d->final, RENAME_EXCHANGE) == 0) {
            snprintf(old, size, "%s", d->tmp);
            return FIV_OK;
        }
        e = errno;
        if (e == EINVAL || e == ENOSYS) { /* no exchange here: the old DIR aside, the new one in */
            if (beside(old, size, d, "XXXXXX") || !mkdtemp(old)) e = errno;
            else if (rename(d->final, old)) e = errno, rmdir(old);
            else if (rename(d->tmp, d->final)) e = errno, rename(old, d->final);
            else return FIV_OK;
            old[0] = 0;
        }
    }
    return fiv_err_set(err, FIV_EINPUT, "--out %s: cannot rename %s into place: %s (%s unchanged)", d->final, d->tmp,
                       strerror(e), d->final);
}

int cli_outdir_commit(cli_outdir_t *d, fiv_err_t *err)
{
    if (d->open_files) cli_outdir_fail(d, "(a file still open)", EBUSY); /* a caller's bug: never a half-written file */
    FILE *m = cli_outdir_open(d, marker);
    if (m) {
        fputs("This folder was written by fiv. The next fiv run into it replaces it as a whole.\n", m);
        fclose(m);
    }
    mode_t mask = umask(0);
    umask(mask);
    if (!d->error && chmod(d->tmp, 0777 & ~mask)) cli_outdir_fail(d, ".", errno); /* mkdtemp made it 0700 */
    if (!d->error) sync_all(d);
    if (d->error) {
        fiv_err_set(err, FIV_EINPUT, "%s/%s: %s (%s unchanged)", d->final, d->failed, strerror(d->error), d->final);
        cli_outdir_abort(d);
        return FIV_EINPUT;
    }
    char old[PATH_MAX];
    sigset_t saved;
    cli_guard_block(&saved); /* the swap and what a stop would say about it change together */
    int rc = swap_into_place(d, old, sizeof old, err);
    if (rc) {
        cli_guard_unblock(&saved);
        cli_outdir_abort(d);
        return rc;
    }
    cli_guard_folder_done();
    if (d->stale)
        fprintf(stderr, "fiv: removed %ld temporary folder%s of %s left by a run that did not finish\n", d->stale,
                d->stale > 1 ? "s" : "", d->final);
    if (old[0] && cli_remove_tree(old))
        fprintf(stderr, "fiv: note: the previous %s, now %s, could not be removed: %s\n", d->final, old, strerror(errno));
    fsync_path(d->parent);
    cli_guard_cleanup(); /* releases the lock */
    d->tmp[0] = 0;
    cli_guard_unblock(&saved);
    return FIV_OK;
}

void cli_outdir_abort(cli_outdir_t *d)
{
    cli_guard_cleanup();
    d->tmp[0] = 0;
}
