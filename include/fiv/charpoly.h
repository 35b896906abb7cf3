/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The characteristic polynomials of doc/model.md, expanded in ascending powers of s = i omega:
 *   p_D = D P,  p_E1 = E1 P Q,  p_E2 = E2 P,  P = prod_j den_j,  den_j = s^2 + 2 zeta_j w_j s + w_j^2.
 * By default Q = P (p_E1 = E1 P^2, degree 4N + 1, as doc/model.md and the paper count). E1 has a pole of
 * order two at den_j only when epsN0 != 0 and a11 a22 != a12^2 for that mode; for a rank-one mode
 * (one mode shape: a11 a22 = a12^2 exactly, decided on the decimals) E1 P^2 carries the exact factor
 * den_j, whose two roots are the pole itself, not a root of E1. With m->reduced_poles, Q keeps only the
 * modes with a double pole: a single rank-one mode then gives degree 3, as the paper says of its
 * single-mode models. Table 1 as printed has one such mode (disc 9: a12 = a22 = 0.00), so its reduced
 * E1 has degree 63, not 65. epsN0 = 0 gives p_E1 = p_D.
 * Expansion uses only the algebra: products of quadratics and sums of cofactor products, built up
 * one mode at a time (P_k = P_{k-1} Q_k, S_k = S_{k-1} Q_k + a_k P_{k-1}), so it is O(N^2). */
#ifndef FIV_CHARPOLY_H
#define FIV_CHARPOLY_H

#include "fiv/model.h"
#include "fiv/mpoly.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    long structural_degree; /* highest power whose terms do not all vanish (1/kn = 0, epsN0 = 0 ...) */
    long trimmed;           /* leading coefficients that cancel to zero and were removed */
    long zeroed;            /* interior coefficients that cancel to zero (set to exactly 0) */
    mpfr_prec_t work_prec;  /* precision the expansion finally ran at */
    double max_relerr;      /* largest bound on a coefficient's relative error (before the final rounding) */
} fiv_charpoly_info_t;

/* p = the characteristic polynomial of f, every coefficient within one unit in the last place of
 * prec bits (faithful): the expansion runs with guard bits and is redone at a higher working
 * precision until its error bound, tracked from the magnitudes of the terms, is below 2^-prec of each
 * coefficient. A coefficient still indistinguishable from zero at 16 prec + 1024 bits is taken as
 * zero (leading ones trimmed), and counted in info. p is initialised here at precision prec.
 * prec >= 2 (64 and up is the documented range). info may be NULL. */
int fiv_charpoly_mp(fiv_mpoly_t *p, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec,
                    fiv_charpoly_info_t *info, fiv_err_t *err);

/* The same expansion run once in IEEE double arithmetic (53-bit rounding to nearest on every
 * operation) with an unbounded exponent, so it never overflows: coefficient k is
 * mant[k] * 2^exp2[k], |mant| in [0.5, 1) or 0. Arrays of length degree + 1 are allocated here.
 * The degree is the one fiv_charpoly_mp reports. */
typedef struct {
    long degree;
    double *mant;
    long *exp2;
    double *relerr;       /* measured: |c_double - c_exact| / |c_exact| against a faithful 128-bit expansion */
    double *relerr_bound; /* a priori: the rounding bound of the double expansion, from the term magnitudes */
} fiv_xpoly_t;
/* The double expansion described above, into p (then fiv_xpoly_clear); clear frees its arrays. */
int fiv_charpoly_double(fiv_xpoly_t *p, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err);
void fiv_xpoly_clear(fiv_xpoly_t *p);

/* log2 |c_k| of the characteristic polynomial, k = 0..*degree (the degree fiv_charpoly_mp reports; -Inf
 * for a coefficient that is exactly 0), for estimates such as the coefficient condition number: each
 * |c_k| within a relative FIV_CHARPOLY_LOG2ABS_TOL of its exact value. From the expansion in double
 * with an unbounded exponent (several times cheaper than MPFR's) when its rounding bound, from the
 * term magnitudes, proves that at every coefficient and that the leading one does not vanish; else from
 * fiv_charpoly_mp at 53 bits (*faithful = 1 then; faithful may be NULL). *log2c is allocated here (free). */
#define FIV_CHARPOLY_LOG2ABS_TOL 0x1p-20
int fiv_charpoly_log2abs(double **log2c, long *degree, int *faithful, const fiv_model_t *m, fiv_func_t f,
                         fiv_err_t *err);

/* Structural degree of f for this model from the closed form (4N+1 for E1 with finite k, epsN0 > 0, ...),
 * before any cancellation. */
long fiv_charpoly_degree(const fiv_model_t *m, fiv_func_t f);

/* The leading coefficient in closed form (rounded to out's precision), for the degree
 * fiv_charpoly_degree gives: D 1/kn (rigid: sum(a11 + mu a12)); E2 epsN0/kt (rigid or epsN0 = 0: 1);
 * E1 epsN0/(kn kt), epsN0 sum(a11)/kt when kn is rigid, 1/kn when kt is rigid, sum(a11 + mu a12) when
 * both are, and D's when epsN0 = 0. Zero when the sums cancel (the expansion then trims). The model's
 * numbers are read as the expansion reads them (one place: src/eval/modal_params.h). FIV_OK or FIV_ENOMEM. */
int fiv_charpoly_lead(mpfr_t out, const fiv_model_t *m, fiv_func_t f);

/* 1 when mode md keeps a double pole in E1 (a11 a22 != a12^2 exactly). */
int fiv_charpoly_double_pole(const fiv_mode_t *md);

#ifdef __cplusplus
}
#endif

#endif
