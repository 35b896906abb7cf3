/* All roots of a polynomial, each with a certified inclusion disc: one Aberth engine (Gauss-Seidel
 * order, Newton-polygon start points, per-root stopping at the rounding-error level, adaptive
 * precision) that asks an evaluator for p(z), p'(z) and a bound on the rounding error of that
 * evaluation. Evaluators: expanded coefficients (eval_poly.h), the modal form (eval_modal.h).
 *
 * Certification: with approximations z_1..z_n, the discs D(z_i, r_i),
 *   r_i = n (|p(z_i)| + err_i) / (|c_n| prod_{j != i} |z_i - z_j|),
 * cover every root, and each connected component of m discs holds exactly m roots (counted with
 * multiplicity). err_i bounds the rounding of the evaluation and the coefficients' own error against
 * the exact polynomial the evaluator stands for; the radii themselves are rounded upward. */
#ifndef FIV_ROOTS_H
#define FIV_ROOTS_H

#include <complex.h>
#include <mpc.h>
#include "fiv/error.h"

typedef struct {
    void *ctx;
    long degree;        /* n: the number of roots the engine finds by iteration */
    long zero_roots;    /* further roots exactly at 0 (c_0 = ... = 0 exactly), reported with radius 0 */
    /* further roots the evaluator knows in closed form (factors it has divided out), one row each,
     * repeated per multiplicity: known_root(ctx, i, z, radius, &mult) for i < known_roots. */
    long known_roots;
    void (*known_root)(void *ctx, long i, mpc_t z, mpfr_t radius, long *multiplicity);
    int is_real;        /* real coefficients: roots come in conjugate pairs */
    /* Prepares evaluation at precision prec (the coefficients are rounded again at prec). */
    int (*prepare)(void *ctx, mpfr_prec_t prec, fiv_err_t *err);
    /* log2 |c_k|, k = 0..degree, -INFINITY for a zero coefficient: the start points' Newton polygon. */
    void (*log2_coeffs)(void *ctx, double *out);
    /* Double precision Newton ratio p(z)/p'(z); *at_noise = 1 when |p(z)| is within the rounding error
     * of its evaluation (iterating further at this precision is pointless). Returns 0, or -1 when z
     * cannot be evaluated in double (outside the range the evaluator handles). */
    int (*newton_d)(void *ctx, double complex z, double complex *ratio, int *at_noise);
    /* The same ratio with p(z) evaluated in compensated double arithmetic (as if in twice the
     * precision, on the same double data), for polishing after the double stage; NULL when the
     * evaluator has none. Returns 0 or -1 as newton_d. */
    int (*newton_dd)(void *ctx, double complex z, double complex *ratio);
    /* At the prepared precision: p(z), p'(z), and err >= |computed p(z) - exact p(z)| (upward). */
    void (*eval_mp)(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err);
    /* A lower bound on |c_n| (the exact leading coefficient), 64-bit. */
    void (*lead_lower)(void *ctx, mpfr_t out);
    /* Upper bound on sum_k |c_k| |z|^k (for the condition number); NULL when not available. */
    void (*abs_eval)(void *ctx, const mpc_t z, mpfr_t out);
    const char *what;   /* what was certified: "the exact model", "the polynomial as given" ... */
} fiv_eval_t;

typedef enum { FIV_ROOT_OK = 0, FIV_ROOT_CLUSTER = 1, FIV_ROOT_UNCERTIFIED = 2 } fiv_root_status_t;

typedef struct {
    mpc_t z;            /* the approximation; for a cluster, the centre of the cluster's disc */
    mpc_t approx;       /* the iterate itself, also for a cluster member (z is then the centre) */
    mpfr_t radius;      /* certified inclusion radius (absolute, 64-bit, rounded up); +Inf when none */
    double cond;        /* coefficient condition number sum|c_k||z|^k / (|z||p'(z)|); NaN if unknown */
    fiv_root_status_t status;
    long cluster_size;  /* roots in its connected component (1 when isolated) */
    int is_real;        /* certified real (its isolated disc is symmetric about the real axis) */
    double digits;      /* certified significant digits: -log10(radius / |z|) (capped), 0 if none */
} fiv_root_t;

typedef struct {
    long n;
    fiv_root_t *r;
    mpfr_prec_t prec_max;   /* highest working precision used */
    long iterations;        /* Aberth corrections applied, all stages */
    int double_converged;   /* roots that the double stage brought to its noise level */
} fiv_roots_t;

typedef enum { FIV_GOAL_DIGITS = 0, FIV_GOAL_ISOLATE = 1 } fiv_goal_t;

typedef struct {
    fiv_goal_t goal;
    long digits;            /* correct significant digits wanted (goal digits) */
    int double_only;        /* no escalation: the double stage, then radii at 53+ bits */
    mpfr_prec_t max_prec;   /* precision cap; 0 chooses one from the digits */
    long max_iter;          /* Aberth sweeps per precision level; 0 chooses */
    /* Given approximations instead of start points (n of them, any precision), e.g. another program's
     * roots to certify; with no_iterate they are judged as given, at precision start_prec. */
    mpc_t *start;
    long start_n;
    int no_iterate;
    mpfr_prec_t start_prec;
} fiv_roots_opts_t;

void fiv_roots_opts_default(fiv_roots_opts_t *o);
/* Precision cap the engine uses for these options (stated in output). */
mpfr_prec_t fiv_roots_prec_cap(const fiv_roots_opts_t *o, long degree);

/* Solves. out is initialised here (free with fiv_roots_clear). Returns FIV_OK even when some roots are
 * not certified (their status says so); errors only for bad arguments or evaluator failures. */
int fiv_roots_solve(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err);
void fiv_roots_clear(fiv_roots_t *r);

/* Sort by frequency (imaginary part), then growth (real part). */
void fiv_roots_sort(fiv_roots_t *r);

#endif
