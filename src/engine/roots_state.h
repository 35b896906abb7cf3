/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pieces of the Aberth engine shared by its source files: internal, so under src/, not include/.
 *   roots_state.c   the ground floor: working state, options' defaults and cap, threads
 *   roots_judge.c   which roots meet the goal, from their discs
 *   roots_results.c the results (roots.h) from the final state and discs, and the rows needing no iteration
 *   roots_double.c  the double-precision stage (its Aberth sums in aberth_sum.c)
 *   roots_fp.c      the double-double tier: refinement and rigorous floating-point discs
 *   roots_fp_pole.c its bound where double-double cannot evaluate (next to a pole), from MPFR
 *   roots_mp.c      the multiprecision stages
 *   roots_mp_eval.c their evaluations (in threads where the evaluator allows)
 *   roots_radii.c   inclusion discs and their components, from MPFR or double-double data
 *   roots_secular.c secular restarts: ill-conditioned roots' noise approximations placed afresh
 *   roots_secular_state.c  which roots they place, in which frame, and what a root may take
 *   roots_secular_eval.c  the secular form as an evaluator for the double stage
 *   roots_threads.h when a stage uses a thread team
 *   roots.c         the driver on top (fiv_roots_find, fiv_roots_validate): the stages in order */
#ifndef FIV_ROOTS_STATE_H
#define FIV_ROOTS_STATE_H

#include <complex.h> /* before mpc.h, which then declares mpc_get_dc */
#include <math.h>

#include "fiv/bounds.h"
#include "fiv/disc.h" /* fiv_disc_digits */
#include "fiv/roots.h"
#include "roots_threads.h"

/* The larger precision of z's two parts (mpc_get_prec says 0 when they differ). */
static inline mpfr_prec_t fiv_mpc_prec(const mpc_t z)
{
    mpfr_prec_t a = mpfr_get_prec(mpc_realref(z)), b = mpfr_get_prec(mpc_imagref(z));
    return a > b ? a : b;
}

/* the most precision the engine takes unasked: a cluster's predicted need may raise the cap to it */
#define FIV_PREC_HARD_CAP 65536

/* Points per call of an evaluator's batch form where the stages evaluate in threads: fixed, so that
 * the results do not depend on the number of threads. */
#define FIV_EVAL_BLOCK 64

/* OpenMP's default team size, or 1 without OpenMP. */
int fiv_default_threads(void);
/* The threads the options ask for (o->threads, 0: OpenMP's default). */
static inline int fiv_opts_threads(const fiv_roots_opts_t *o)
{
    return o->threads > 0 ? o->threads : fiv_default_threads();
}

/* The digits root i must reach (goal digits). */
static inline double fiv_want_digits(const fiv_roots_opts_t *o, long i)
{
    return (double)(o->digits_each ? o->digits_each[i] : o->digits);
}

/* ---- the engine's working state ---- */

typedef struct {
    long n;
    mpc_t *z;          /* approximations, exactly (the double-double tier's values are held exactly);
                        * both parts of each always at one precision */
    mpfr_t *ub;        /* upper bound on |exact p(z_i)| at the last evaluation */
    mpfr_t *dpabs;     /* |p'(z_i)| at the last evaluation (for cond) */
    char *final;       /* certified to the goal: no more work */
    char *at_noise;    /* |p(z_i)| within the evaluation error at the current precision */
    char *settled;     /* its last Aberth step was far below the digits asked: no more sweeps this level */
    char *fresh;       /* ub[i] belongs to the current z[i] */
    long *cluster;     /* placed by a cluster restart: m as one of an m-gon (a few sweeps only), -1 just outside
                        * a cluster's structure or on a nest's ring (for the secular restarts, then swept
                        * and looked at afresh), else 0 (roots_cluster.c) */
    mpfr_prec_t *gon_want; /* an m-gon's: the precision that resolves its goal circle (0: this one does) */
    mpfr_prec_t *law_held; /* the precision at which a restart found its cluster already inside the goal
                            * circle and m-fold as deep as that precision resolves: not swept at it */
    char *cluster_met; /* judgements in a row at which its cluster's disc has met the goal (fiv_judge) */
    long *partner;     /* real coefficients: the conjugate partner (i itself: kept real; -1: none) */
    char *slave;       /* the conjugate of its partner, never evaluated: p(conj z) = conj p(z) */
    mpfr_prec_t prec;
    long iterations;
    /* what the last stage counted (each stage returns a status only) */
    long left;         /* roots not final at the last judgement */
    int fp_done;       /* the floating-point tier ran (fiv_fp_stage; 0: it could not, s is as it was) */
    int stalled;       /* the last fiv_mp_sweeps were cut where they stalled */
    long placed;       /* roots the last cluster restart moved */
    mpfr_prec_t want;  /* the precision the clusters of the last restart ask for (0: none known) */
} fiv_state_t;

/* The options' region test (region_outside) on root i's disc held in doubles (centre re + i im, radius r,
 * holding the root's disc), and on its conjugate partner's, the mirror image, when it has one. It is
 * asked of the disc twice as wide: the disc a caller prints (its centre rounded to the digits the
 * radius certifies plus a guard digit, the radius rounded up; within 1.2 r of the centre) then lies
 * outside too, so a root left unrefined here is never one whose printed disc meets the region. */
static inline int fiv_region_out(const fiv_roots_opts_t *o, const fiv_state_t *s, long i, double re, double im, double r)
{
    if (!o->region_outside || !isfinite(r)) return 0;
    long j = s->partner[i];
    double wide = 2 * r;
    return o->region_outside(o->region_ctx, re, im, wide) &&
           (j < 0 || j == i || o->region_outside(o->region_ctx, re, -im, wide));
}

int fiv_state_init(fiv_state_t *s, long n, mpfr_prec_t prec);
void fiv_state_clear(fiv_state_t *s);
/* Raises the precision of every approximation to at least prec (the values are kept exactly). */
void fiv_state_raise_prec(fiv_state_t *s, mpfr_prec_t prec);
/* Real coefficients: pairs approximations into exact conjugates (see roots.c). */
int fiv_state_pair_conjugates(fiv_state_t *s);
/* The slave of a pair takes its master's state, conjugated (zd: double copies to update, or NULL). */
void fiv_state_follow_partner(fiv_state_t *s, long i, double complex *zd);

/* p(z) and its error bound by the evaluator's value-only form where it has one, else by eval_mp (dp
 * its scratch then): for callers that need no p'. */
static inline int fiv_eval_value(const fiv_eval_t *ev, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    return ev->eval_mp_value ? ev->eval_mp_value(ev->ctx, z, p, err) : ev->eval_mp(ev->ctx, z, p, dp, err);
}

/* ---- stages ---- */

/* Aberth in double, Gauss-Seidel order, from z (n points) in place. Returns 0, or -1 when the evaluator
 * cannot work in double there. */
int fiv_double_stage(double complex *z, long n, const fiv_eval_t *ev, long max_sweeps, int threads, long *iters,
                     int *converged_count);

/* A point rounded to double for the fast distance bounds: parts to nearest, and whether they are
 * comfortably in double's normal range (else the exact path is taken). */
typedef struct {
    double re, im;
    int ok;
} fiv_point_d_t;

/* log2 |x| in double (-inf for 0), for the engine's scale decisions: a rounded value, no bound. */
static inline double fiv_log2_abs(const mpfr_t x)
{
    if (mpfr_zero_p(x)) return -INFINITY;
    long e;
    double m = mpfr_get_d_2exp(&e, x, MPFR_RNDN);
    return log2(fabs(m)) + (double)e;
}

/* log2 |z| in double from the parts' leading bits (no MPFR modulus): a rounded value for the engine's
 * scale decisions, -inf for 0. */
static inline double fiv_log2_abs_c(const mpc_t z)
{
    long er = 0, ei = 0;
    double mr = mpfr_zero_p(mpc_realref(z)) ? 0 : mpfr_get_d_2exp(&er, mpc_realref(z), MPFR_RNDN);
    double mi = mpfr_zero_p(mpc_imagref(z)) ? 0 : mpfr_get_d_2exp(&ei, mpc_imagref(z), MPFR_RNDN);
    if (mr == 0 && mi == 0) return -INFINITY;
    if (mr == 0 || mi == 0) return log2(fabs(mr + mi)) + (double)(mr == 0 ? ei : er);
    long e = er > ei ? er : ei, dr = er - e < -2000 ? -2000 : er - e, di = ei - e < -2000 ? -2000 : ei - e;
    return log2(hypot(ldexp(mr, (int)dr), ldexp(mi, (int)di))) + (double)e;
}

/* Inclusion discs and their connected components. */
typedef struct {
    long n;
    fiv_point_d_t *pts; /* the centres as fiv_discs_compute* saw them, rounded to double */
    mpfr_t *radius;   /* 64-bit, rounded up; +Inf when p' vanished or no bound */
    double *radius_d; /* the same rounded up to double (+Inf beyond double's range), for fast tests */
    long *comp;       /* component id (the smallest root index in it) */
    long *comp_size;
} fiv_discs_t;

int fiv_discs_init(fiv_discs_t *d, long n);
void fiv_discs_clear(fiv_discs_t *d);
/* r_i = n ub_i / (lead_lo prod_{j != i} |z_i - z_j|), then components of overlapping discs. */
int fiv_discs_compute(fiv_discs_t *d, mpc_t *z, mpfr_t *ub, const mpfr_t lead_lo);
/* The same from double-double approximations and extended-magnitude bounds; rad receives the radii
 * as extended magnitudes (d->radius and d->radius_d hold them too). */
int fiv_discs_compute_dd(fiv_discs_t *d, fiv_xd_t *rad, const fiv_ddc_t *z, const fiv_xd_t *ub, fiv_xd_t lead_lo,
                         int threads);
/* Does D(c, r) meet any disc other than those of component `comp`? */
int fiv_discs_meets_other(const fiv_discs_t *d, mpc_t *z, const mpc_t c, const mpfr_t r, long comp);

/* ---- the stages' context ---- */

/* What every stage works on: the state and its discs, the evaluator, the options, and where a failure
 * is told. A stage returns FIV_OK or an error code, err then set by the stage, which knows the cause;
 * what it counts goes in the state (left, fp_done, stalled, placed, want). */
typedef struct {
    fiv_state_t *s;
    fiv_discs_t *d;
    const fiv_eval_t *ev;
    const fiv_roots_opts_t *o;
    fiv_err_t *err;
} fiv_stage_t;

/* err set for the failure rc of a callee that returns a code only (an evaluation, an allocation), the
 * message rc's ("out of memory", "a numerical limit was reached" ...) followed by where it happened
 * (printf-style: "in the multiprecision stage"). Returns rc. */
int fiv_stage_fail(const fiv_stage_t *st, int rc, const char *where, ...) __attribute__((format(printf, 3, 4)));

/* The secular form on n nodes b with weights L (roots_secular_eval.c): an evaluator with a double Newton
 * ratio only, for the double stage; sc must outlive ev. */
typedef struct {
    long n;
    double complex *b, *L;
    const char *open; /* the nodes to be moved (the others' weights need fewer bits) */
} fiv_secular_t;
void fiv_eval_secular_init(fiv_eval_t *ev, fiv_secular_t *sc);

/* Secular restarts (roots_secular.c): z[0..n) (in double's range) improved in place by restarts of
 * the double stage on p's secular form with the nodes shift + z, where the evaluator gives its leading
 * coefficient (lead_d). */
typedef struct {
    double complex *z;     /* the approximations, improved in place */
    long n;
    /* z[i] with mirror[i] = j >= 0 is held at conj(z[j]) (real coefficients, and a real shift: p there
     * is conj p(z[j]), not evaluated), -1 for the others */
    const long *mirror;
    /* the roots the caller will take (a slave's mark is its master's): the others stay where they
     * are, nodes only */
    const char *open;
    mpc_srcptr shift;      /* NULL: the nodes are z itself */
    mpfr_prec_t bits0;     /* p at the nodes from bits0 bits (64: double-double first, where the nodes */
    mpfr_prec_t cap;       /* are in double) up to cap */
    const fiv_eval_t *ev;
    int threads;           /* MPFR evaluations in up to this many threads (the result does not depend on it) */
    long *iters;           /* the restarts' Aberth steps added to *iters */
    long restarts;         /* out: the restarts run (0: none) */
} fiv_secular_job_t;
/* Returns FIV_OK, or an evaluator's error with err set. */
int fiv_secular_restarts(fiv_secular_job_t *job, fiv_err_t *err);

/* A point the double stage can take: finite, and of a modulus comfortably inside double's range. */
static inline int fiv_in_double_range(double complex z)
{
    double a = cabs(z);
    return isfinite(a) && a < 0x1p900 && (a == 0 || a > 0x1p-900);
}

/* The secular restarts applied to the engine's state (roots_secular_state.c). After the
 * floating-point tier: the roots it left with discs wider than double's resolution placed afresh
 * (st->d: the tier's discs; the restarts' Aberth steps added to s->iterations). */
int fiv_secular_refine(const fiv_stage_t *st);
/* In the multiprecision stages: the roots a cluster restart left to the sweeps (cluster -1: placed
 * just outside a cluster's structure, or on the rings of a nest) placed afresh first, each component
 * of d in coordinates centred on it, and a nest that double does not resolve there in coordinates of
 * its own; their cluster marks are then 0 (the sweeps' from here). */
int fiv_secular_clusters(const fiv_stage_t *st);

/* The floating-point tier (roots_fp.c): from the double stage's approximations in s (z at 53 bits),
 * refines them in double-double and certifies in floating point; on return s->z, s->ub, s->dpabs hold
 * exact values for every root, s->final marks those that meet the goal, st->d their discs, s->left the
 * number of roots left and s->fp_done 1; s->fp_done 0 when the tier could not run (s is then as it
 * was). refine = 0: the approximations are judged as they stand (double_only, validation). */
int fiv_fp_stage(const fiv_stage_t *st, int refine);
/* A rigorous bound ub >= |p(z)| at a double-double point where eval_dd cannot evaluate (next to a pole),
 * from the evaluator's MPFR form (roots_fp_pole.c; it prepares the evaluator at its own precision).
 * Returns 0, or -1 when that cannot either. */
int fiv_fp_bound_by_mp(const fiv_eval_t *ev, const fiv_ddc_t *z, fiv_xd_t *ub);

/* The multiprecision stages (roots_mp.c): Aberth sweeps at s->prec over the roots not final, until
 * each is at its noise level, or settled (its step far below the digits o asks: more precision than
 * the goal needs is not spent converging), or max_sweeps is reached (ub then describes every
 * approximation), or, with stall > 0, the number of roots still moving has not fallen for stall
 * sweeps (s->stalled = 1: the approximations of a cluster this precision does not resolve only drift,
 * converging linearly, and a restart places them at once); the first level's precision, from one
 * 64-bit evaluation of each root left (what 64 bits leave of its
 * relative radius, and the digits asked); the next level's, from the worst disc left; and the release
 * of roots kept on the real axis that did not converge there (half of a close complex pair). */
int fiv_mp_sweeps(const fiv_stage_t *st, long max_sweeps, long stall);
int fiv_mp_first_prec(const fiv_stage_t *st, mpfr_prec_t *prec);
mpfr_prec_t fiv_mp_next_prec(const fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o);
void fiv_mp_release_stuck_reals(fiv_state_t *s);
/* Evaluates every root not final whose bound does not describe it (fresh 0), masters only. */
int fiv_mp_evaluate_stale(const fiv_stage_t *st);

/* The multiprecision evaluations (roots_mp_eval.c). One root's: p, p' at the working precision, the
 * error bound, and the Newton ratio p/p' at 64 bits. */
typedef struct {
    mpc_t p, dp, N;
    mpfr_t err;
} fiv_mp_result_t;
/* An evaluation's temporaries: t, u at the working precision, the rest at 64 bits. */
typedef struct {
    mpfr_t a, b, ap, t[4], u[2];
} fiv_mp_temps_t;
void fiv_mp_result_init(fiv_mp_result_t *r, mpfr_prec_t prec);
void fiv_mp_result_clear(fiv_mp_result_t *r);
void fiv_mp_temps_init(fiv_mp_temps_t *w, mpfr_prec_t prec);
void fiv_mp_temps_clear(fiv_mp_temps_t *w);
/* Evaluates root i into r, and sets its at_noise, ub, dpabs and fresh. */
int fiv_mp_evaluate(fiv_state_t *s, long i, const fiv_eval_t *ev, fiv_mp_result_t *r, fiv_mp_temps_t *w);
/* The roots idx[0..cnt) each into r[idx[c]], in `threads` threads (the evaluator's eval_mp must allow
 * it: mp_threadsafe); the results are what fiv_mp_evaluate gives each. */
int fiv_mp_evaluate_many(fiv_state_t *s, const long *idx, long cnt, const fiv_eval_t *ev, fiv_mp_result_t *r,
                         int threads);
/* N = p / dp at N's precision, as p conj(dp) / |dp|^2 (0 when dp is 0): it only steers, so a few
 * roundings are fine, where MPC's correctly rounded quotient costs several times more. t: four
 * temporaries of at least N's precision (N may be p). */
void fiv_mp_quotient(mpc_t N, const mpc_t p, const mpc_t dp, mpfr_t *t);
/* x <- 1 - N A at x's precision by four plain products (it only steers); u: two temporaries of at
 * least that precision. */
void fiv_mp_one_minus_product(mpc_t x, const mpc_t N, const mpc_t A, mpfr_t *u);
/* Whether evaluating `points` points of a degree-`degree` polynomial at prec bits pays for threads:
 * the evaluator allows it and the work passes the rule of roots_threads.h. */
static inline int fiv_mp_threads_pay(const fiv_eval_t *ev, int threads, long points, long degree, mpfr_prec_t prec)
{
    return ev->mp_threadsafe && fiv_threads_pay(threads, fiv_work_mp(points, degree, prec));
}

/* Cluster restarts (roots_cluster.c): every component of k >= 2 discs not final has its roots placed
 * on a circle around its centre (they are then in s->cluster, not evaluated yet: fresh 0), except,
 * with keep_waiting, m-gons already placed for a higher precision, and, with only_met, components
 * whose disc did not meet the goal at the last judgement; s->want is the precision the clusters ask
 * for next (0: none known), s->placed the roots moved. */
int fiv_cluster_restart(const fiv_stage_t *st, int keep_waiting, int only_met);

/* Judging (roots_judge.c): marks final the roots that meet the goal; returns the number left. */
long fiv_judge(fiv_state_t *s, const fiv_discs_t *d, const fiv_roots_opts_t *o);
/* Enclosing disc of component comp: centre = mean of its approximations, radius = max(|z_i - c| + r_i). */
void fiv_component_disc(mpc_t c, mpfr_t R, const fiv_state_t *s, const fiv_discs_t *d, long comp);

/* ---- results (roots_results.c) ---- */

/* out initialised for the evaluator's rows (iterated, exact zeros, known roots), the rows that need no
 * iteration filled; checks o's digits. On failure out is cleared and err says why. */
int fiv_results_begin(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err);
/* The iterated rows of out from the final state s and its discs d. */
void fiv_results_fill(fiv_roots_t *out, fiv_state_t *s, fiv_discs_t *d, const fiv_eval_t *ev,
                      const fiv_roots_opts_t *o);

#endif
