/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator interface: what the Aberth engine (roots.h) asks of a way to evaluate p (p(z), p'(z)
 * and a bound on the error of that evaluation, in double, double-double and MPFR), and what each
 * evaluator (eval_poly.h, eval_modal.h, the factory evaluator.h) fills in. Its own header, below both:
 * evaluators need not know the engine, nor the engine any evaluator. */
#ifndef FIV_EVAL_H
#define FIV_EVAL_H

#include <complex.h>
#include <mpc.h>
#include "fiv/error.h"
#include "fiv/fp.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

/* What a rigorous floating-point evaluation at a double-double point returns. */
typedef struct {
    double complex ratio;  /* p(z) / p'(z), from p's double-double value (steering: not a bound) */
    fiv_ddc_t p;           /* the computed p(z) is p 2^p_exp */
    long p_exp;
    fiv_xd_t err;          /* >= |computed p(z) - exact p(z)|: rounding and the data's own error */
    fiv_xd_t ub;           /* >= |exact p(z)|: |computed p(z)| + err, upward */
    fiv_xd_t dp;           /* |p'(z)|, an estimate (condition numbers) */
    int at_noise;          /* |computed p(z)| is within the error bound: refining here is pointless */
} fiv_eval_dd_t;

typedef struct fiv_eval fiv_eval_t;
struct fiv_eval {
    void *ctx;
    long degree;        /* n: the number of roots the engine finds by iteration */
    long zero_roots;    /* further roots exactly at 0 (c_0 = ... = 0 exactly), reported with radius 0 */
    /* further roots the evaluator knows in closed form (factors it has divided out), one row each,
     * repeated per multiplicity: known_root(ctx, i, z, radius, &mult) for i < known_roots. */
    long known_roots;
    int (*known_root)(void *ctx, long i, mpc_t z, mpfr_t radius, long *multiplicity);
    int is_real;        /* real coefficients: roots come in conjugate pairs */
    const char *what;   /* what was certified: "the exact model", "the polynomial as given" ... */
    /* n start points as log2 of their modulus and their angle (so moduli beyond double's range are
     * fine): the evaluator's own model of where the roots are. */
    int (*start_points)(void *ctx, double *log2r, double *angle);
    /* Double precision Newton ratio p(z)/p'(z); *at_noise = 1 when |p(z)| is within the rounding error
     * of its evaluation (iterating further at this precision is pointless). Returns 0, or -1 when z
     * cannot be evaluated in double (outside the range the evaluator handles). */
    int (*newton_d)(void *ctx, double complex z, double complex *ratio, int *at_noise);
    /* newton_d at count points at once, rc[i] its return for z[i]: the double stage evaluates every
     * open root at the start of a sweep (a root does not move before its own step, so Gauss-Seidel
     * order is kept), which lets an evaluator run independent chains side by side instead of one
     * latency-bound chain. NULL: newton_d point by point. */
    void (*newton_d_many)(void *ctx, const double complex *z, long count, double complex *ratio, int *at_noise,
                          int *rc);
    /* The same ratio with p(z) evaluated in compensated double arithmetic (as if in twice the
     * precision, on the same double data), for polishing after the double stage; NULL when the
     * evaluator has none. Returns 0 or -1 as newton_d. */
    int (*newton_dd)(void *ctx, double complex z, double complex *ratio);
    /* newton_dd at count points at once (rc[i] its return for z[i]), each result exactly newton_dd's.
     * NULL: newton_dd point by point. */
    void (*newton_dd_many)(void *ctx, const double complex *z, long count, double complex *ratio, int *rc);
    /* The floating-point certified tier: p at a double-double point with a rigorous bound. Returns 0,
     * or -1 when it cannot here (out of range, on a pole): that root then goes to MPFR. NULL: no tier. */
    int (*eval_dd)(void *ctx, const fiv_ddc_t *z, fiv_eval_dd_t *out);
    /* eval_dd at count points at once (rc[i] its return for z[i]), each result exactly eval_dd's:
     * independent chains side by side, as newton_d_many. NULL: eval_dd point by point. */
    void (*eval_dd_many)(void *ctx, const fiv_ddc_t *z, long count, fiv_eval_dd_t *out, int *rc);
    /* Prepares evaluation at precision prec (the coefficients are rounded again at prec). */
    int (*prepare)(void *ctx, mpfr_prec_t prec, fiv_err_t *err);
    /* At the prepared precision: p(z), p'(z), and err >= |computed p(z) - exact p(z)| (upward).
     * Returns 0 or an error code (FIV_ENOMEM ...). */
    int (*eval_mp)(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err);
    /* eval_mp's p(z) and err alone (the same values), where the caller needs no p' (the secular
     * form's weights, a cluster's probes): Horner without p' costs half the products. NULL: the
     * engine calls eval_mp. */
    int (*eval_mp_value)(void *ctx, const mpc_t z, mpc_t p, mpfr_t err);
    /* 1 when eval_mp only reads ctx, so that several threads may call it at once (the MPFR stages then
     * evaluate a sweep's roots side by side); 0 (the default) when it writes scratch in ctx. */
    int mp_threadsafe;
    /* The terms one double or double-double evaluation costs, for the thread rule: Horner's n + 1
     * steps, fewer where the evaluator uses a sparse form (a few nonzero terms by their powers).
     * 0 (the default): the degree. */
    long eval_terms;
    /* At the prepared precision, the Taylor coefficients p^(k)(z) / k! and p^(k+1)(z) / (k+1)! into tk,
     * tk1 (their precision): the centre of a cluster of k roots is a root of the first, found far
     * better than any of the roots themselves. Steering only, no bound. NULL: not available (the
     * cluster's centre is then its approximations' centroid). Returns 0 or an error code. */
    int (*taylor_mp)(void *ctx, const mpc_t z, long k, mpc_t tk, mpc_t tk1);
    /* A lower bound on |c_n| (the exact leading coefficient), 64-bit. */
    void (*lead_lower)(void *ctx, mpfr_t out);
    /* The leading coefficient c_n as m 2^e in double (to about 2^-53 of it): for the secular form
     * (roots_secular.c). Returns 0; NULL (or -1) when the evaluator cannot say. */
    int (*lead_d)(void *ctx, double complex *m, long *e);
    /* An estimate of sum_k |c_k| r^k (the condition number's numerator) at r = |z|; NULL when the
     * evaluator has none (the condition number is then NaN). */
    fiv_xd_t (*abs_eval)(void *ctx, fiv_xd_t r);
    /* Releases ctx; NULL when there is nothing to release. */
    void (*free)(void *ctx);
};

/* Releases what the evaluator holds (ev->free) and empties ev; an empty ev is left alone. */
void fiv_eval_clear(fiv_eval_t *ev);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
