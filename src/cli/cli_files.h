/* Files a command writes into its --out DIR, and the charts gnuplot draws from them (reduce, locus). */
#ifndef FIV_CLI_FILES_H
#define FIV_CLI_FILES_H

#include <stdio.h>
#include "fiv/error.h"

/* Writes DIR/NAME through write(f, ctx): to a temporary name first, renamed when complete, so a
 * failure leaves no partial file. DIR is created when missing. */
int cli_write_file(const char *dir, const char *name, void (*write)(FILE *f, const void *ctx), const void *ctx,
                   fiv_err_t *err);

/* Runs gnuplot on DIR/SCRIPT. Returns 1 when the charts were drawn, 0 when gnuplot is missing or
 * failed (a note goes to stderr, prefixed by `who`; the data files stay). */
int cli_gnuplot(const char *dir, const char *script, const char *who);

#endif
