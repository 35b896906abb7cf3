/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Standard output held in memory until the command has succeeded, then written with every write
 * checked (cli_files.h). */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_files.h"
#include "interrupt.h"

void cli_out_open(cli_out_t *o)
{
    o->buf = NULL;
    o->len = 0;
    o->error = 0;
    o->f = open_memstream(&o->buf, &o->len);
    if (!o->f) cli_guard_fail("out of memory", EXIT_BAD_INPUT);
}

/* Where standard output ends before fiv writes, when it is a regular file written at its end (fiv
 * poly > f, >> f): a failed write is undone by cutting the file back there. -1 otherwise. */
static off_t undo_point(void)
{
    struct stat st;
    if (fstat(STDOUT_FILENO, &st) || !S_ISREG(st.st_mode)) return -1;
    int fl = fcntl(STDOUT_FILENO, F_GETFL);
    off_t at = fl >= 0 && (fl & O_APPEND) ? st.st_size : lseek(STDOUT_FILENO, 0, SEEK_CUR);
    return at == st.st_size ? at : -1; /* written in the middle of a file: nothing to undo safely */
}

int cli_out_commit(cli_out_t *o, fiv_err_t *err)
{
    int e = o->error ? o->error : ferror(o->f) ? ENOMEM : 0; /* a memory stream fails only for want of memory */
    if (fclose(o->f) && !e) e = ENOMEM;
    if (!e && fflush(stdout)) e = errno; /* anything stdio holds goes first */
    if (!e) {
        off_t start = undo_point();
        cli_guard_stdout(CLI_STDOUT_WRITING);
        e = cli_write_all(STDOUT_FILENO, o->buf, o->len);
        if (e && start >= 0 && ftruncate(STDOUT_FILENO, start) == 0) cli_guard_stdout(CLI_STDOUT_NONE);
        else cli_guard_stdout(e ? CLI_STDOUT_WRITING : CLI_STDOUT_WRITTEN);
    }
    free(o->buf);
    if (e) return fiv_err_set(err, FIV_EINPUT, "standard output: %s", strerror(e));
    return FIV_OK;
}

void cli_out_discard(cli_out_t *o)
{
    fclose(o->f);
    free(o->buf);
}

int cli_finish(cli_out_t *out, cli_outdir_t *d, fiv_err_t *err)
{
    if (d && !cli_outdir_ok(d)) {
        cli_out_discard(out);
        return cli_outdir_commit(d, err); /* refuses, and says which file failed */
    }
    if (cli_out_commit(out, err)) {
        if (d) cli_outdir_abort(d);
        return FIV_EINPUT;
    }
    return d ? cli_outdir_commit(d, err) : FIV_OK;
}
