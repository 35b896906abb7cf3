/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small property-test harness: checks counted per test, failures printed with their context,
 * a seeded random generator (seed from FIV_TEST_SEED, else fixed) so failures reproduce. */
#ifndef FIV_TESTUTIL_H
#define FIV_TESTUTIL_H

#include <complex.h>
#include <gsl/gsl_rng.h>
#include <stdio.h>

#include "fiv/constants.h"
#include "fiv/cpoly.h"
#include "fiv/model.h"
#include "fiv/roots.h"

typedef struct {
    const char *name;
    long checks;
    long failures;
    gsl_rng *rng;
    unsigned long seed;
} fiv_test_t;

void fiv_test_begin(fiv_test_t *t, const char *name);
/* Prints "NAME: N passed, N failed" and returns the process exit status (0 when none failed). */
int fiv_test_end(fiv_test_t *t);
/* Exit status 77 (ctest's skip) with a message saying why. */
int fiv_test_skip(fiv_test_t *t, const char *why);

#define FIV_CHECK(t, cond, ...)                                                   \
    do {                                                                          \
        (t)->checks++;                                                            \
        if (!(cond)) {                                                            \
            (t)->failures++;                                                      \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                         \
            fputc('\n', stderr);                                                  \
        }                                                                         \
    } while (0)

/* Uniform in [lo, hi). */
double fiv_test_uniform(fiv_test_t *t, double lo, double hi);
/* Log-uniform in [lo, hi), lo > 0. */
double fiv_test_loguniform(fiv_test_t *t, double lo, double hi);
long fiv_test_int(fiv_test_t *t, long lo, long hi); /* inclusive */

/* Path of a folder under ../shared (FIV_SHARED_DIR) in buf; returns 1 when it exists. */
int fiv_test_shared(char *buf, size_t size, const char *sub);

/* Runs a shell command, capturing stdout and stderr into malloc'd strings (NUL-terminated).
 * Returns the exit status, or -1 when it could not run. */
int fiv_test_run(const char *cmd, char **out, char **err);

/* A random model of n modes: frequencies log-uniform in 20 Hz .. 15 kHz (distinct), modal products
 * of both signs with the magnitudes of Table 1, zeta uniform in [0, 0.02]; contact parameters
 * mu in +-[0.3, 0.7], k log-uniform in 1e5 .. 1e8 unless rigid, epsN0 in 1 .. 30 unless zero. */
void fiv_test_random_model(fiv_test_t *t, fiv_model_t *m, long n, int kn_inf, int kt_inf, int eps_zero);
/* Table 1 with the given contact parameters (kt = kn; "inf" allowed). */
void fiv_test_table1_model(fiv_model_t *m, const char *mu, const char *kn, const char *epsN0,
                           const char *zeta);
/* The contact the dense family is solved with (bench/cli_runs.sh): mu 0.5, kn = kt = 2e6, epsN0 10. */
void fiv_test_dense_contact(fiv_contact_t *c);
/* tests/data/dense128_digits40.csv (the bench's dense 128-mode table, variant digits40) with that
 * contact, into tb and m (then fiv_model_clear, fiv_table_clear). 0 when it reads. */
int fiv_test_dense128_model(fiv_table_t *tb, fiv_model_t *m);
/* The same for the table at path (a file of tests/data/, say). */
int fiv_test_dense_model(fiv_table_t *tb, fiv_model_t *m, const char *path);
/* How many roots of r have status ok. */
long fiv_test_count_ok(const fiv_roots_t *r);
/* The polynomial p solved from its coefficients to `digits` digits into res (no_fp_tier: MPFR only);
 * a failure's message on stderr. 0 when it solves. */
int fiv_test_solve_poly(fiv_roots_t *res, const fiv_cpoly_t *p, long digits, int no_fp_tier);
/* p_E1 of m solved with the modal form to 16 digits (one thread) into r, and a reference into ref: the
 * evaluator ref_kind, MPFR only (no floating-point tier), 24 digits. 0 when both solve. */
int fiv_test_solve_with_reference(fiv_roots_t *r, fiv_roots_t *ref, const fiv_model_t *m, int ref_kind);
/* How many discs of r hold no root of ref: each against its nearest reference root (distance at 512
 * bits, compared with the sum of the two radii). */
long fiv_test_discs_missing(const fiv_roots_t *r, const fiv_roots_t *ref);
/* Checks that every disc of r holds a root of ref (fiv_test_discs_missing), then clears both. */
void fiv_test_check_discs_clear(fiv_test_t *t, fiv_roots_t *r, fiv_roots_t *ref);

/* p = prod (s - r_i) at precision prec, exact when prec holds every product of the double roots
 * (64 (n + 2) bits always do); is_real set when every coefficient is real. */
void fiv_test_poly_from_roots(fiv_cpoly_t *p, const double complex *r, long n, mpfr_prec_t prec);

/* Solves p_f of model m with the engine on its expanded coefficients (expanded again at each precision
 * the engine asks, so the certificate is for the exact model), options o. Returns the status, the
 * message printed on failure. */
int fiv_test_solve_model(fiv_roots_t *r, const fiv_model_t *m, fiv_func_t f, const fiv_roots_opts_t *o);

#endif
