/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fivbench: shared types. This header includes only GMP and MPFR (no GNU MPC), because MPSolve's
 * headers define their own mpc_t: peers_mpsolve.c can include it next to <mps/mps.h>. */
#ifndef FIV_BENCH_H
#define FIV_BENCH_H

#include <stdio.h> /* before gmp.h and mpfr.h, for their FILE functions */
#include <gmp.h>
#include <mpfr.h>

#define BENCH_LOG2_10 3.32192809488736234787
#define BENCH_INFO_LEN 192 /* a solver's account of its work, one line */

/* Roots as a solver gave them: approximations and the solver's own absolute error radius
 * (+Inf when it claims none), and whether it claims the root correct to the digits asked. */
typedef struct {
    long n;
    mpfr_t *re, *im;
    mpfr_t *rad;
    char *claimed;
    double *cond;     /* condition number per root, when the solver gives one (fiv); else NaN */
    char info[BENCH_INFO_LEN]; /* what the solver reports of its work: precision reached, iterations ... */
} bench_roots_t;

void bench_roots_init(bench_roots_t *r, long n, mpfr_prec_t prec);
void bench_roots_clear(bench_roots_t *r);
/* Text form (for the pipe from a child run): "R n" then one line per root. */
void bench_roots_write(FILE *f, const bench_roots_t *r);
int bench_roots_read(bench_roots_t *r, FILE *f, long n); /* after the "R n" line */

/* A polynomial of the set: exact rational coefficients in ascending powers (the same view as
 * fiv_qpoly_t), and for the model-derived ones the model itself (for the methods that start from it). */
typedef struct {
    char name[48];
    char family[16];     /* "paper", "synthetic", "classic", "hostile", "peer" */
    char desc[200];
    long degree;
    int is_complex;
    mpq_t *re, *im;      /* degree + 1 each; im NULL when real */
    void *model;         /* fiv_model_t *, or NULL */
    int func;            /* fiv_func_t of the model */
    long modes;          /* modes of the model (0 when none) */
    void *owner;         /* whatever holds re/im (freed by polyset) */
} bench_poly_t;

typedef enum {
    SOLVER_FIV_ABERTH,   /* fiv, expanded coefficients of the exact polynomial, adaptive precision */
    SOLVER_FIV_MODEL,    /* fiv, coefficients expanded again from the model at each precision */
    SOLVER_FIV_MODAL,    /* fiv, modal-form evaluator (never expanded) */
    SOLVER_FIV_DOUBLE,   /* fiv, double Aberth alone (discs then computed at 128 bits) */
    SOLVER_FIV_FIXED,    /* fiv, one MPC Aberth stage at a fixed precision (after the double stage) */
    SOLVER_MPS_SECULAR,  /* MPSolve, secular-equation algorithm (its default, "s") */
    SOLVER_MPS_STANDARD, /* MPSolve, standard MPSolve algorithm ("u", unisolve) */
    SOLVER_ARB,          /* Arb: acb_poly_find_roots + acb_poly_validate_roots, doubling precision */
    SOLVER_GSL,          /* GSL's companion matrix (gsl_poly_complex_solve) */
    SOLVER_FIV_PERTURB   /* fiv perturb: the coefficient-noise and mu experiment (solve_perturb.c) */
} bench_solver_t;

#define BENCH_PERTURB_TRIALS 100

/* Interleaved rounds on the model polynomials (fivbench.c). */
#define BENCH_ROUNDS 3

/* Degree up to which the expanded-coefficient iterations (fiv aberth, fiv model) and Arb run: above
 * it their time passes the time limit (fiv aberth took 13 s at degree 513 and 130 s at 1025 on this
 * machine; Arb did not finish 513 in 60 s). The reference above it is the modal form. */
#define BENCH_EXPANDED_MAX_DEGREE 513

typedef struct {
    bench_solver_t solver;
    const char *family;   /* "fiv", "mpsolve", "arb", "gsl" */
    char label[40];       /* "fiv aberth 16d", "mpsolve s 32d", "fiv fixed 256b" ... */
    char method[24];      /* "aberth", "model", "modal", "double", "fixed", "secular", "standard" ... */
    long digits;          /* digits asked (0 for runs that ask none: double, fixed, gsl) */
    long bits;            /* fixed precision (SOLVER_FIV_FIXED) */
    int certifying;       /* a run of this setting may claim certified digits */
    int goal;             /* a goal reads its time: run it even when its growth predicts the time limit */
    int want_cond;        /* condition numbers asked (the reference only) */
} bench_setting_t;

/* A solver returns FIV-style status: 0, or nonzero with a one-line message in msg (size 256). */
typedef int (*bench_solve_fn)(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s,
                              char *msg);

/* Availability (0 when the peer was not found at configure time; why in *why). */
int bench_mpsolve_available(const char **why);
int bench_arb_available(const char **why);
const char *bench_mpsolve_version(void);
const char *bench_arb_version(void);
const char *bench_gsl_version(void);

int bench_solve_fiv(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg);
int bench_solve_mpsolve(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg);
int bench_solve_arb(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg);
int bench_solve_gsl(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg);
int bench_solve_perturb(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg);

/* The polynomial as text (for the MPSolve helper): "P degree is_complex", then one line per
 * coefficient, "re" or "re im", each an exact rational num/den in base 10. */
void bench_poly_write(FILE *f, const bench_poly_t *p);
int bench_poly_read(bench_poly_t *p, FILE *f); /* allocates re, im; free with bench_poly_free */
void bench_poly_free(bench_poly_t *p);

/* The exact zero roots (c_0 = ... = c_{k-1} = 0) of p: k. */
long bench_zero_roots(const bench_poly_t *p);
/* An exponent M such that the coefficients c_k 2^(M k) (k >= low) have the smallest spread of binary
 * exponents: s = 2^M t makes the roots t of order one (the scaling GSL and Arb are given). */
long bench_balance_exponent(const bench_poly_t *p, long low);

#endif
