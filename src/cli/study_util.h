/* Small pieces shared by the parts of fiv study: models by name, certified roots to CSV, poles. */
#ifndef FIV_CLI_STUDY_UTIL_H
#define FIV_CLI_STUDY_UTIL_H

#include <complex.h>
#include <stdio.h>
#include "fiv/model.h"
#include "fiv/roots.h"

typedef struct {
    const char *dir;       /* output folder */
    FILE *report;          /* report.md being written */
    fiv_table_t table;     /* Table 1 */
    int charts;            /* gnuplot available */
    long nfig;             /* charts written */
    long nclaims;
    char claims[32][512];  /* rows of the claims table */
} study_t;

/* A model of the table's modes `modes` (NULL: all) with contact parameters; kn "inf" for rigid. */
int study_model(fiv_model_t *m, const study_t *s, const char *modes, double fmax, const char *mu,
                const char *kn, const char *epsN0, const char *zeta, fiv_err_t *err);
/* Certified roots (16 digits, expanded evaluator) as doubles, sorted by frequency; returns the count
 * or -1. *z is malloc'd. uncertified (may be NULL) counts roots not ok. */
long study_roots(double complex **z, const fiv_model_t *m, fiv_func_t f, long *uncertified);
/* Writes freq_hz,growth rows of z to DIR/NAME (header "freq_hz,growth"). */
void study_write_points(const study_t *s, const char *name, const double complex *z, long n);
/* The uncoupled poles of m (roots of every den_j). */
long study_poles(double complex **z, const fiv_model_t *m);
/* Appends a row to the claims table. */
void study_claim(study_t *s, const char *claim, const char *paper, const char *found, int reproduced);
/* Count of roots with growth > 0 and positive frequency, and the largest growth among them. */
long study_unstable(const double complex *z, long n, double *max_growth, double *at_freq);

/* The parts written in study_paper2.c. */
void study_part_loci(study_t *s);
void study_part_reduction(study_t *s);

#endif
