/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An MPSolve .pol read as MPSolve reads it, for the peer comparisons (fivbench and tests/test_roots_peer.c):
 * fiv_poly_read refuses a file holding more numbers than its degree needs (polyio.h), while MPSolve reads
 * the first degree + 1 coefficients and drops the rest, and its suite's .res files hold the roots of
 * those. Its suite has one such file, exp50.pol (exp100's coefficients under "degree 50"). Not a reader
 * of the library: fiv itself refuses such files, and so do the program and the library's readers. */
#ifndef BENCH_POL_MPSOLVE_H
#define BENCH_POL_MPSOLVE_H

#include "fiv/polyio.h"

/* fiv_poly_read(q, path, err), but a file refused for numbers past its degree's needs is read again up to
 * the start of the line of the first surplus number (what MPSolve takes when the surplus starts a line,
 * as in exp50.pol); *cut is then 1. Any other refusal, or a surplus starting inside a line, is returned
 * as fiv_poly_read gives it (*cut 0). FIV_OK or the error code with err set. */
int bench_pol_read_as_mpsolve(fiv_qpoly_t *q, const char *path, fiv_err_t *err, int *cut);

#endif
