/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A roots table as `fiv roots` prints it: every root's disc printed so that it holds the root as printed
 * (decimal.h), the status each row may claim as printed, and the order of the rows (by the printed
 * frequency, then the printed growth, then the engine's index). The program's CSV and the plain-data
 * entry points (plain.h) both read it, so that a binding's decimals are the CLI's, digit for digit. */
#ifndef FIV_PRINTED_H
#define FIV_PRINTED_H

#include "fiv/decimal.h"
#include "fiv/roots.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long n;
    fiv_decimal_disc_t *disc;   /* disc[i]: root i of the table's roots, as printed */
    fiv_root_status_t *status;  /* status[i] as printed: uncertified when the printed disc could not keep the
                                 * root's claim (its digits, or its count of roots) */
    long *order;                /* order[k]: the root printed in row k */
} fiv_printed_t;

/* The table of r at digits asked; double_centres: the centres are a double method's results (printed with
 * 17 digits, fiv_decimal_opts_double). FIV_OK or FIV_ENOMEM (t then holds nothing). */
int fiv_printed_init(fiv_printed_t *t, const fiv_roots_t *r, long digits, int double_centres);
void fiv_printed_clear(fiv_printed_t *t);

/* How row i's cluster_size was established, as the count_by column says it: "isolated" (ok: one disc, one
 * root), "component" (a cluster: its discs' connected component), "component_after_restart" (its discs'
 * centres placed by a cluster restart on an m-gon), "none" (uncertified). */
const char *fiv_printed_count_by(const fiv_printed_t *t, const fiv_roots_t *r, long i);

#ifdef __cplusplus
}
#endif

#endif
