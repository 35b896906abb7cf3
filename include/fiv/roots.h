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
#include "fiv/eval.h" /* the evaluator interface, fiv_eval_t */
#include "fiv/fp.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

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
    /* NULL, or a flag another thread (a binding's interrupt handler) may set while the solve runs: the
     * multiprecision stages look at it before every sweep and stop with FIV_ECANCEL, returning nothing.
     * The double and double-double stages, bounded in sweeps, are not interrupted. */
    const volatile int *cancel;
    /* A region of interest (region.h): region_outside(region_ctx, re, im, r) is nonzero when the disc of
     * centre re + i im and radius r lies outside it. A root whose isolated disc it proves outside (and
     * its conjugate partner's too) is final: refined no further, so not certified to the digits asked
     * (its status says so). NULL: every root is refined. */
    int (*region_outside)(const void *region_ctx, double re, double im, double r);
    const void *region_ctx;
} fiv_roots_opts_t;

/* The defaults: goal FIV_GOAL_DIGITS, 16 digits, every other field 0 (or NULL). */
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

/* Frees the roots and their MPFR/MPC values. */
void fiv_roots_clear(fiv_roots_t *r);

/* Sort by frequency (imaginary part), then growth (real part). */
void fiv_roots_sort(fiv_roots_t *r);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
