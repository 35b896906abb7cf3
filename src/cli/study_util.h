/* Small pieces shared by the parts of fiv study: models by name, certified roots to CSV, poles. */
#ifndef FIV_CLI_STUDY_UTIL_H
#define FIV_CLI_STUDY_UTIL_H

#include <complex.h>
#include <stdio.h>
#include "fiv/model.h"
#include "fiv/roots.h"
#include "fiv/rootset.h"
#include "cli_outdir.h"

typedef struct {
    cli_outdir_t *out;     /* output folder, being built */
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
/* Certified roots (16 digits, expanded evaluator; those on the imaginary axis proven there when the
 * model is symmetric, stability.h) as double discs, sorted by frequency; returns the count or -1 (rs
 * then empty). uncertified (may be NULL) counts roots not ok. */
long study_roots(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long *uncertified);
/* Writes freq_hz,growth rows of z to DIR/NAME (header "freq_hz,growth"): points without discs (poles). */
void study_write_points(const study_t *s, const char *name, const double complex *z, long n);
/* Writes the roots' discs to DIR/NAME as printed certified (fiv/decimal.h): freq_hz,growth,radius,
 * status,stability,freq_radius. */
void study_write_roots(const study_t *s, const char *name, const fiv_rootset_t *rs);
/* The uncoupled poles of m (roots of every den_j). */
long study_poles(double complex **z, const fiv_model_t *m);
/* Appends a row to the claims table. */
void study_claim(study_t *s, const char *claim, const char *paper, const char *found, int reproduced);
/* Roots of positive frequency (one of each conjugate pair) proven unstable by their discs (growth >
 * radius), and in *marginal (may be NULL) those whose disc meets the axis; the largest growth (centre)
 * among the roots of positive frequency, and its frequency. */
long study_unstable(const fiv_rootset_t *rs, long *marginal, double *max_growth, double *at_freq);

/* The parts written in study_paper2.c. */
void study_part_loci(study_t *s);
void study_part_reduction(study_t *s);

#endif
