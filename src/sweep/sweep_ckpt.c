/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Checkpoints of a sweep (sweep.h): DIR/rank-R.ckpt, append-only, each record one write() followed by
 * fsync(), so that a killed process loses at most the sample it was writing, and a crashed machine
 * none that was reported written. The first line ties the file to its plan:
 *     fiv-sweep-checkpoint 1 FINGERPRINT rank R pid PID */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweep_internal.h"

#define HEADER_TAG "fiv-sweep-checkpoint 1 "

static int write_all(int fd, const char *buf, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, buf, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return w < 0 ? errno : EIO;
        buf += w, n -= (size_t)w;
    }
    return 0;
}

/* 1 when the header line names the plan, 0 when it names another, -1 when it is not a header. */
static int header_matches(const char *line, const fiv_sweep_plan_t *p)
{
    size_t t = strlen(HEADER_TAG);
    if (strncmp(line, HEADER_TAG, t)) return -1;
    char want[17];
    snprintf(want, sizeof want, "%016llx", p->fingerprint);
    return !strncmp(line + t, want, 16) && line[t + 16] == ' ';
}

static int other_plan(const char *path, fiv_err_t *err)
{
    return fiv_err_set(err, FIV_EINPUT,
                       "%s: a checkpoint of another sweep (other model or options): resume with those, or use another --out",
                       path);
}

/* The offset just past the last '\n' of fd's file of the given size (0 when there is none). */
static off_t end_of_last_line(int fd, off_t size)
{
    char buf[4096];
    for (off_t end = size; end > 0;) {
        off_t start = end > (off_t)sizeof buf ? end - (off_t)sizeof buf : 0;
        ssize_t got = pread(fd, buf, (size_t)(end - start), start);
        if (got <= 0) return 0;
        for (ssize_t i = got - 1; i >= 0; i--)
            if (buf[i] == '\n') return start + i + 1;
        end = start;
    }
    return 0;
}

int fiv_sweep_ckpt_open(fiv_sweep_ckpt_t *c, const char *dir, int rank, const fiv_sweep_plan_t *p, fiv_err_t *err)
{
    c->fd = -1;
    if ((size_t)snprintf(c->path, sizeof c->path, "%s/rank-%d.ckpt", dir, rank) >= sizeof c->path)
        return fiv_err_set(err, FIV_EINPUT, "%s: path too long", dir);
    int fd = open(c->path, O_RDWR | O_CREAT | O_APPEND, 0644);
    if (fd < 0) return fiv_err_set(err, FIV_EINPUT, "%s: cannot open: %s", c->path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st)) {
        close(fd);
        return fiv_err_set(err, FIV_EINPUT, "%s: %s", c->path, strerror(errno));
    }
    int e = 0;
    off_t keep = st.st_size > 0 ? end_of_last_line(fd, st.st_size) : 0;
    if (keep < st.st_size && ftruncate(fd, keep)) e = errno; /* a torn last line (or header) is cut off */
    if (!e && keep > 0) {
        char head[128] = {0};
        ssize_t got = pread(fd, head, sizeof head - 1, 0);
        if (got <= 0 || header_matches(head, p) != 1) {
            close(fd);
            return other_plan(c->path, err);
        }
    } else if (!e) {
        char head[128];
        int n = snprintf(head, sizeof head, HEADER_TAG "%016llx rank %d pid %ld\n", p->fingerprint, rank, (long)getpid());
        e = write_all(fd, head, (size_t)n);
        if (!e && fsync(fd)) e = errno;
        int dfd = open(dir, O_RDONLY); /* the new file's name, on disk too */
        if (dfd >= 0) {
            if (fsync(dfd) && !e) e = errno;
            close(dfd);
        }
    }
    if (e) {
        close(fd);
        return fiv_err_set(err, FIV_EINPUT, "%s: cannot write: %s", c->path, strerror(e));
    }
    c->fd = fd;
    return FIV_OK;
}

int fiv_sweep_ckpt_append(fiv_sweep_ckpt_t *c, const char *line, size_t len, fiv_err_t *err)
{
    int e = write_all(c->fd, line, len);
    if (!e && fsync(c->fd)) e = errno;
    return e ? fiv_err_set(err, FIV_EINPUT, "%s: cannot write: %s", c->path, strerror(e)) : FIV_OK;
}

int fiv_sweep_ckpt_close(fiv_sweep_ckpt_t *c, fiv_err_t *err)
{
    if (c->fd < 0) return FIV_OK;
    int bad = close(c->fd);
    c->fd = -1;
    return bad ? fiv_err_set(err, FIV_EINPUT, "%s: cannot write: %s", c->path, strerror(errno)) : FIV_OK;
}

static int is_ckpt_name(const char *name)
{
    size_t n = strlen(name);
    return !strncmp(name, "rank-", 5) && n > 10 && !strcmp(name + n - 5, ".ckpt");
}

long fiv_sweep_ckpt_count(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return errno == ENOENT ? 0 : -1;
    long n = 0;
    for (struct dirent *e; (e = readdir(d));) n += is_ckpt_name(e->d_name);
    closedir(d);
    return n;
}

/* The records of one file into the empty slots of [lo, hi). */
static int load_file(fiv_sweep_sample_t *slots, long lo, long hi, long *found, const char *path,
                     const fiv_sweep_plan_t *p, fiv_err_t *err)
{
    FILE *f = fopen(path, "r");
    if (!f) return fiv_err_set(err, FIV_EINPUT, "%s: cannot read: %s", path, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    ssize_t len = getline(&line, &cap, f);
    if (len <= 0 || line[len - 1] != '\n') { /* no header yet: created by a run that died at once */
        free(line);
        fclose(f);
        return FIV_OK;
    }
    int rc = header_matches(line, p) == 1 ? FIV_OK : other_plan(path, err);
    while (!rc && (len = getline(&line, &cap, f)) > 0) {
        long k = fiv_sweep_record_index(line);
        if (k < lo || k >= hi || slots[k - lo].n >= 0) continue;
        fiv_sweep_sample_t s;
        int r = fiv_sweep_record_parse(&s, line, (size_t)len, p->o.samples);
        if (r == FIV_ENOMEM) rc = fiv_err_set(err, FIV_ENOMEM, "%s: out of memory reading it", path);
        else if (r == FIV_OK && s.sample == k) {
            slots[k - lo] = s;
            ++*found;
        } else if (r == FIV_OK)
            fiv_sweep_sample_clear(&s);
    }
    if (!rc && ferror(f)) rc = fiv_err_set(err, FIV_EINPUT, "%s: cannot read: %s", path, strerror(errno));
    free(line);
    fclose(f);
    return rc;
}

int fiv_sweep_ckpt_load(fiv_sweep_sample_t *slots, long lo, long hi, long *found, const char *dir,
                        const fiv_sweep_plan_t *p, fiv_err_t *err)
{
    *found = 0;
    DIR *d = opendir(dir);
    if (!d) return errno == ENOENT ? FIV_OK : fiv_err_set(err, FIV_EINPUT, "%s: cannot read: %s", dir, strerror(errno));
    int rc = FIV_OK;
    for (struct dirent *e; !rc && (e = readdir(d));) {
        if (!is_ckpt_name(e->d_name)) continue;
        char path[4096];
        if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, e->d_name) >= sizeof path)
            rc = fiv_err_set(err, FIV_EINPUT, "%s: path too long", dir);
        else
            rc = load_file(slots, lo, hi, found, path, p, err);
    }
    closedir(d);
    return rc;
}
