/* Approximate roots as another program writes them, to be certified (certify.h). Accepted:
 *  - one root per line, "re im" or "re,im" (whitespace and/or one comma between), decimals;
 *  - a table whose first line is a header naming the columns, the first being "re" (what `fiv roots`
 *    writes): the "re" and "im" columns are taken, the others ignored; columns are split by commas
 *    when the header has one, else by whitespace;
 * '#' starts a comment (to the end of the line); blank lines are skipped. Each value is read at
 * max(53, the bits its written digits carry) bits, at most FIV_GIVEN_PREC_MAX: a double printed with
 * 17 digits comes back exactly. Every error is one line "NAME:LINE: what is wrong". */
#ifndef FIV_ROOTSFILE_H
#define FIV_ROOTSFILE_H

#include <mpc.h>
#include <stddef.h>
#include "fiv/error.h"

#define FIV_GIVEN_ROOTS_MAX 1000000L
#define FIV_GIVEN_PREC_MAX 65536

typedef struct {
    long n;
    mpc_t *z;      /* owned */
    long *line;    /* the line of the file each value came from */
} fiv_given_roots_t;

int fiv_given_roots_read(fiv_given_roots_t *g, const char *path, fiv_err_t *err);
int fiv_given_roots_parse(fiv_given_roots_t *g, const char *text, size_t len, const char *name,
                          fiv_err_t *err);
void fiv_given_roots_clear(fiv_given_roots_t *g);

#endif
