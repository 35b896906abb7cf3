/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An --out DIR that appears complete or not at all.
 *
 * The files are written into a fresh private folder beside DIR (PARENT/.NAME.fiv-XXXXXX, mode 0700)
 * and the folder is renamed into place when every file is complete; an existing DIR is replaced only
 * at that moment (exchanged with the new folder in one step where the file system can, else renamed
 * aside, the new one renamed in, the old one removed). A run holds a lock (flock on PARENT/.NAME.fiv-lock)
 * from begin to commit: a second run into the same DIR is refused with one line. A temporary folder
 * of DIR that exists while the lock is held belongs to a run that died without cleaning up (a run
 * creates one only while it holds the lock, and the kernel drops a dead process's locks): begin removes
 * it. An existing DIR is replaced only when it is empty or was written by fiv (it holds .fiv-output),
 * never a folder of the user's.
 *
 * Every write is checked: the first failure (errno and the file it happened in) is kept here, later
 * writes are skipped, and commit then refuses, removes the temporary folder, and says which file and
 * why, leaving DIR as it was. */
#ifndef FIV_CLI_OUTDIR_H
#define FIV_CLI_OUTDIR_H

#include <limits.h>
#include <stdio.h>
#include "fiv/error.h"

typedef struct {
    char final[PATH_MAX];     /* DIR as it will be named */
    char tmp[PATH_MAX];       /* the private folder being filled */
    char parent[PATH_MAX];
    char base[NAME_MAX + 1];
    int error;                /* first write error (an errno value), 0 if none */
    char failed[NAME_MAX + 1];/* the file it happened in */
    int open_files;
    long stale;               /* temporary folders of dead runs removed by begin (commit says so) */
} cli_outdir_t;

/* Takes the lock, removes stale temporary folders of dead runs (said on stderr by a commit that
 * succeeds, so that a run that fails prints its one line alone), creates the private folder. */
int cli_outdir_begin(cli_outdir_t *d, const char *dir, fiv_err_t *err);
/* A new file NAME in the folder: write to it, then fclose() it (which writes it out and records any
 * failure here). NULL when it cannot be created (recorded here). */
FILE *cli_outdir_open(cli_outdir_t *d, const char *name);
/* Writes NAME through write(f, ctx) (open, write, close); write returns 0, or non-zero when it ran out
 * of memory (the file is then not all there: recorded). */
void cli_outdir_write(cli_outdir_t *d, const char *name, int (*write)(FILE *f, const void *ctx), const void *ctx);
/* Records that NAME is not all there (e), as a failed write would. */
void cli_outdir_fail(cli_outdir_t *d, const char *name, int e);
/* 1 when nothing has failed so far. */
int cli_outdir_ok(const cli_outdir_t *d);
/* The path of NAME as it is while the folder is built (for reading back, e.g. a chart gnuplot drew). */
int cli_outdir_path(char *buf, size_t size, const cli_outdir_t *d, const char *name);
/* Creates DIR itself when absent and marks it as fiv's (the marker commit writes), so that commit may
 * later replace it: for a command that keeps files in DIR while it runs, beside the private folder
 * (fiv sweep's checkpoints, which must outlive a run that dies). */
int cli_outdir_keep(const cli_outdir_t *d, fiv_err_t *err);
/* Renames the folder into place, replacing DIR; or, after a failure, removes it and says why. */
int cli_outdir_commit(cli_outdir_t *d, fiv_err_t *err);
/* Removes the folder and releases the lock (nothing written). */
void cli_outdir_abort(cli_outdir_t *d);

#endif
