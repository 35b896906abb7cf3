/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internal (not installed): the text of an input file as every reader of the library takes it, and
 * the line shapes more than one reader shares.
 *  - a path, or "-" for standard input (named "<stdin>" in messages), read whole into memory;
 *  - a byte order mark: UTF-8's is skipped, UTF-16's and UTF-32's are named and refused (their text
 *    would otherwise fail later as NUL bytes or "'???1' is not a number");
 *  - MPSolve's root line "(re, im)" (its .res files and its default output). */
#ifndef FIV_TEXTFILE_H
#define FIV_TEXTFILE_H

#include <stddef.h>
#include "fiv/error.h"

#define FIV_STDIN_NAME "<stdin>"

typedef struct {
    char *buf;        /* malloc'd, len bytes (not NUL-terminated) */
    size_t len;
    const char *name; /* the path, or FIV_STDIN_NAME */
} fiv_text_t;

/* Reads path ("-": standard input) whole, refusing more than max bytes. On failure returns FIV_EINPUT
 * or FIV_ENOMEM with what went wrong, without a location, in why ("cannot open: No such file or
 * directory", "cannot read: Is a directory", "larger than 16 MiB", "out of memory"): each reader
 * puts it after the location its messages use. t->name is set even on failure. */
int fiv_text_read(fiv_text_t *t, const char *path, size_t max, char *why, size_t why_size);
void fiv_text_free(fiv_text_t *t);

/* *skip = how many bytes of a byte order mark lead s (3 for UTF-8's, else 0); FIV_EINPUT for a UTF-16 or
 * UTF-32 mark, with why (no location) naming it. */
int fiv_text_bom(const char *s, size_t len, size_t *skip, char *why, size_t why_size);

/* Is s[b..e) the root "(re, im)" (blanks allowed around each part, nothing after the ')')? Then f
 * holds the ranges of re (f[0]..f[1]) and im (f[2]..f[3]), both non-empty. */
int fiv_text_paren_pair(const char *s, size_t b, size_t e, size_t f[4]);

#endif
