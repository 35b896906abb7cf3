/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing output in full or saying why not: standard output held until a command has succeeded, and
 * the child processes (gnuplot) that draw the charts of an --out folder. */
#ifndef FIV_CLI_FILES_H
#define FIV_CLI_FILES_H

#include <stddef.h>
#include "cli_outdir.h"
#include "cli_write.h"
#include "fiv/error.h"

/* Exit statuses (doc/output.md). 2 also when output could not be written (a full disk, a closed stdout, out
 * of memory): nothing was, or a message says what; a signal ends a run with 128 + signal. */
enum { EXIT_CERTIFIED = 0, EXIT_UNCERTIFIED = 1, EXIT_BAD_INPUT = 2 };

/* Standard output held in memory until the command has succeeded, so that a failure leaves no partial
 * output (cli_files.c). Out of memory for it ends the run (interrupt.h). */
typedef struct {
    char *buf;
    size_t len;
    FILE *f;
    int error; /* set (an errno value) when what was written into f is not all there: commit refuses */
} cli_out_t;
void cli_out_open(cli_out_t *o);
/* Writes it to standard output and frees it. A failed write is one message in err ("standard output:"
 * and the OS error; FIV_EINPUT, exit 2), with a regular file cut back to where it ended before. */
int cli_out_commit(cli_out_t *o, fiv_err_t *err);
void cli_out_discard(cli_out_t *o);

/* The end of a command: its --out folder d (NULL: none) already filled, out (its standard output) is
 * written, then d renamed into place. A failure at any step writes nothing more and leaves the folder
 * as it was; err says which file and why. */
int cli_finish(cli_out_t *out, cli_outdir_t *d, fiv_err_t *err);

/* Runs argv[0], found on PATH, in folder cwd with its standard streams on /dev/null, and waits for it.
 * A signal to fiv meanwhile kills and reaps it (interrupt.h). Returns its exit status, 128 + signal
 * when a signal ended it, or -1 when it could not be started (errno set; ENOENT: not found). */
int cli_run(const char *const argv[], const char *cwd);
/* 1 when program is an executable file in a folder of PATH. */
int cli_on_path(const char *program);

/* Runs gnuplot on SCRIPT in the folder (its paths are relative to it). Returns 1 when it succeeded,
 * 0 when gnuplot is missing or failed (a note goes to stderr, prefixed by `who`; the data stay). */
int cli_gnuplot(cli_outdir_t *d, const char *script, const char *who);

#endif
