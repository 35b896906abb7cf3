/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Approximate roots as other programs write them, to be certified (certify.h). The first line that is
 * not blank or a comment decides the file's form; every later line must be in the same form (a file is
 * read one way or refused, never guessed line by line):
 *  - one root per line, "re im" or "re,im" (whitespace and/or one comma between), decimals; this is also
 *    MPSolve's -Ob and -Og output; or one real root per line, "re" (np.savetxt of a real array: numpy
 *    returns one when every root is real);
 *  - a table whose first line is a header naming the columns, the first being "re" (what `fiv roots`
 *    writes): the "re" and "im" columns are taken, the others ignored; columns are split by commas
 *    when the header has one, else by whitespace;
 *  - MPSolve's default output and its .res files: "(re, im)" per line;
 *  - Python's and numpy's complex repr, one per line: "(1.00000000000306+0j)", "1+2j", "2j", "-0j",
 *    np.savetxt's " (1.0e+00+2.0e+00j)";
 *  - Octave's and MATLAB's "-1.5 + 2i", "-1.5-2i", "3i" (blanks around the sign or not);
 *  - an array as numpy prints it, "[ 1.+2.j -3. +0.j]" (numpy's padding between the parts, wrapped over
 *    lines; real arrays "[3. 2.]" too), its repr "array([...])" (", dtype=..." allowed after the ']'),
 *    or a Python list "[(1+2j), 2j]": several roots a line, each with the line it starts on.
 * Named and refused: MPSolve's -Of, -Ov and gnuplot outputs, Octave's "1.0e+03 *" scale factor lines,
 * "Columns ..." and "ans =" lines, numpy's summarised arrays ("..."), a second form in one file.
 * '#' starts a comment (to the end of the line); blank lines are skipped; a UTF-8 byte order mark is
 * skipped and UTF-16/UTF-32 text refused naming its mark. Each value is read at max(53, the bits its
 * written digits carry) bits, at most FIV_GIVEN_PREC_MAX: a double printed with 17 digits comes back
 * exactly. Every error is one line "NAME:LINE: what is wrong". fiv_given_roots_read's path "-" reads
 * standard input, named "<stdin>" in messages. */
#ifndef FIV_ROOTSFILE_H
#define FIV_ROOTSFILE_H

#include <mpc.h>
#include <stddef.h>
#include "fiv/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FIV_GIVEN_ROOTS_MAX 1000000L
#define FIV_GIVEN_PREC_MAX 65536

typedef struct {
    long n;
    mpc_t *z;      /* owned */
    long *line;    /* the line of the file each value came from */
} fiv_given_roots_t;

/* Reads the file at path (or text of len bytes, called name in messages) in one of the forms above;
 * clear frees g. */
int fiv_given_roots_read(fiv_given_roots_t *g, const char *path, fiv_err_t *err);
int fiv_given_roots_parse(fiv_given_roots_t *g, const char *text, size_t len, const char *name,
                          fiv_err_t *err);
void fiv_given_roots_clear(fiv_given_roots_t *g);

#ifdef __cplusplus
}
#endif

#endif
