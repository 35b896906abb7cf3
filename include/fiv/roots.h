/* SPDX-License-Identifier: GPL-3.0-or-later */
/* All roots of a polynomial, each with a certified inclusion disc: one Aberth engine (Gauss-Seidel
 * order, start points from the evaluator, per-root stopping at the rounding-error level, tiers of
 * arithmetic raised per root: double, then double-double with rigorous bounds, then MPFR/MPC at
 * adaptive precision) that asks an evaluator for p(z), p'(z) and a bound on the error of that
 * evaluation. Evaluators: expanded coefficients (eval_poly.h), the modal form (eval_modal.h); the
 * factory evaluator.h chooses one for a model.
 *
 * Certification: with approximations z_1..z_n, the discs D(z_i, r_i),
 *   r_i = n ub_i / (|c_n| prod_{j != i} |z_i - z_j|),  ub_i >= |p(z_i)| of the exact polynomial,
 * cover every root, and each connected component of m discs holds exactly m roots (counted with
 * multiplicity). ub_i bounds the computed value plus the rounding of the evaluation and the error of
 * the evaluator's data against the exact polynomial it stands for; the radii are rounded upward. The
 * same holds whether ub_i comes from the floating-point tier (double-double balls, fp.h) or from MPFR. */
#ifndef FIV_ROOTS_H
#define FIV_ROOTS_H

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
    /* 1 when eval_mp only reads ctx, so that several threads may call it at once (the MPFR stages then
     * evaluate a sweep's roots side by side); 0 (the default) when it writes scratch in ctx. */
    int mp_threadsafe;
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

typedef enum { FIV_ROOT_OK = 0, FIV_ROOT_CLUSTER = 1, FIV_ROOT_UNCERTIFIED = 2 } fiv_root_status_t;

typedef struct {
    mpc_t z;            /* the approximation; for a cluster, the centre of the cluster's disc */
    mpc_t approx;       /* the iterate itself, also for a cluster member (z is then the centre) */
    mpfr_t radius;      /* certified inclusion radius (absolute, 64-bit, rounded up); +Inf when none */
    double cond;        /* coefficient condition number sum|c_k||z|^k / (|z||p'(z)|); NaN if unknown or
                         * not asked for (want_cond) */
    fiv_root_status_t status;
    long cluster_size;  /* roots in its connected component (1 when isolated): always counted by the
                         * component theorem of the discs (k discs meeting no other hold k roots) */
    long gon;           /* how those discs' centres were found: m > 0 when a cluster restart placed this
                         * approximation on an m-gon around the root of p^(m-1) (a multiple root), 0
                         * when Aberth's iteration converged to it */
    int is_real;        /* certified real (its isolated disc is symmetric about the real axis) */
    double digits;      /* certified significant digits: -log10(radius / |z|) (capped), 0 if none */
} fiv_root_t;

typedef struct {
    long n;
    fiv_root_t *r;
    mpfr_prec_t prec_max;   /* highest working precision used (53: the double tier, 106: double-double) */
    long iterations;        /* Aberth corrections applied, all stages */
    int double_converged;   /* roots that the double stage brought to its noise level */
    long fp_certified;      /* roots certified in floating point, without MPFR */
} fiv_roots_t;

typedef enum { FIV_GOAL_DIGITS = 0, FIV_GOAL_ISOLATE = 1 } fiv_goal_t;

typedef struct {
    fiv_goal_t goal;
    long digits;            /* correct significant digits wanted (goal digits) */
    int double_only;        /* no escalation: the double stage's approximations, their discs certified */
    mpfr_prec_t max_prec;   /* precision cap; 0 chooses one from the digits */
    long max_iter;          /* Aberth sweeps per precision level; 0 chooses */
    int no_fp_tier;         /* skip the double-double tier (tests and benchmarks of the MPFR path) */
    int keep_centres;       /* every disc around its approximation (no move onto the real axis) */
    int want_cond;          /* fill fiv_root_t.cond (for the modal form this costs an expansion of p) */
    int threads;            /* OpenMP threads for one polynomial, used only where a stage's work
                             * pays for a team (about 20 ms of serial work a region: the large
                             * degrees' double and double-double sweeps and discs, long MPFR sweeps
                             * with an evaluator that allows it, mp_threadsafe); 0: OpenMP's
                             * default, 1: none. The result does not depend on it. */
    /* Approximations to start from instead of the evaluator's start points (continuation), start_n of
     * them (= the evaluator's degree), any precision. */
    mpc_t *start;
    long start_n;
    /* Digits wanted of each iterated root (root i continues start[i]), each at most digits (which
     * sets the precision cap and the known roots' digits); NULL: digits for all. The fewest bits
     * each root needs: the perturbation harness asks a root only what its cloud can show. */
    const long *digits_each;
} fiv_roots_opts_t;

void fiv_roots_opts_default(fiv_roots_opts_t *o);
/* Precision cap the engine uses for these options (stated in output). */
mpfr_prec_t fiv_roots_prec_cap(const fiv_roots_opts_t *o, long degree);

/* Finds every root. out is initialised here (free with fiv_roots_clear). Returns FIV_OK even when
 * some roots are not certified (their status says so); errors only for bad arguments or evaluator
 * failures. */
int fiv_roots_find(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err);

/* Certifies given approximations as they are, without iterating: z[0..n), n = ev->degree, any
 * precision (kept exactly); the discs of the given set at precision prec (0: 128 bits, or the
 * double-double tier when it applies), goal and digits as in o. out as for fiv_roots_find. */
int fiv_roots_validate(fiv_roots_t *out, const fiv_eval_t *ev, mpc_t *z, long n, mpfr_prec_t prec,
                       const fiv_roots_opts_t *o, fiv_err_t *err);

void fiv_roots_clear(fiv_roots_t *r);

/* Sort by frequency (imaginary part), then growth (real part). */
void fiv_roots_sort(fiv_roots_t *r);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
