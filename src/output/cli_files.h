/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Writing output in full or saying why not: standard output held until a command has succeeded, and
 * the child processes (gnuplot) that draw the charts of an --out folder. */
#ifndef FIV_CLI_FILES_H
#define FIV_CLI_FILES_H

#include <stddef.h>
#include "cli.h"
#include "cli_outdir.h"

/* Writes all n bytes to fd (retrying short writes and EINTR). Returns 0, or the errno of the failure. */
int cli_write_all(int fd, const void *buf, size_t n);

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
