/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Where a certified verdict changes: every value of one model parameter in [LO, HI] at which a root of
 * the model's characteristic polynomial changes its certified stability (stability.h), each found as a
 * bracket [lo, hi] of two values at which every root is certified and that root's verdicts differ.
 * This is the critical friction coefficient (vary mu) and the damping a design needs (vary zeta).
 *
 * The parameter is any row of the parameter table (params.h: mu, kn, kt, epsN0, zeta, f.MODE), set
 * with fiv_model_vary (fiv_model_vary_tied when opts.tie); every solve is fiv_rootset_solve, every
 * verdict fiv_stability_d on the certified disc, or marginal for a root proven on the imaginary axis
 * (stability.h: an axis-symmetric model) and for an exact zero root.
 *
 * A root's verdict at a value x is certified when its disc is clear of the imaginary axis (stable or
 * unstable), or the root is proven on it (marginal). A disc that merely meets the axis is not a
 * verdict: a solve with such a root (or any root not certified) is done again afresh, then at twice
 * the digits, and when it still has one the value is not used (counted in uncertified). The value
 * solved is the shortest decimal that reads back to the double x, set as the parameter's exact text
 * (so the printed lo, hi are what was solved; for f.MODE the frequency is the double product).
 *
 * Ends. A root marginal at LO (its disc meets the axis, or it is proven on it: every root of an
 * undamped axis-symmetric model at zeta = 0) but not at the next certified value inward is narrowed:
 * the end moves inward, by bisection, to the value nearest LO at which no more roots are marginal than
 * there, within tol max(|LO|, |HI|); those roots are counted (marginal_lo, marginal_hi), not reported
 * as crossings. Likewise at HI. A root marginal all along (proven on the axis) stays marginal.
 *
 * The scan. Values x_0 = LO < x_1 < ... < x_{scan-1} = HI (evenly, or geometrically for the table's
 * log-scale parameters kn, kt, epsN0 when LO > 0) are solved afresh (in parallel), each with each
 * root's velocity dz/dx (fiv_roots_dz_dtheta, perturb.h; none at x = 0 of zeta or epsN0, where the
 * chord stands in); roots are followed from one value to the next by matching (match.h) each root's
 * prediction z + (dz/dx) h to the roots there. A step is split at its midpoint (in the scan's
 * coordinate; a midpoint solved from the left end's roots) while
 *  - a root's match lies more than a third of the way to its nearest other root (identity unsure), or
 *  - some root's verdicts differ at its two ends and the bracket is not yet narrow enough (this is
 *    the bisection: the halves are judged by the same rules), or
 *  - some root's growth g = Re z has the same certified sign at both ends, but a curvature bound
 *    cannot exclude a zero of g in between: with h the step, g0, g1, g0', g1' the growths and their
 *    x-derivatives at its ends and K = 2 max(|g1' - g0'| / h, 2 |(g1 - g0) / h - g0'| / h,
 *    2 |(g1 - g0) / h - g1'| / h) (twice the largest curvature the four numbers imply), the Taylor
 *    bounds g0 + g0' t +- K t^2 / 2 and g1 - g1' (h - t) +- K (h - t)^2 / 2 must keep g's sign over
 *    the whole step.
 * Guarantee, and what can still be missed: if on every step |g''| <= K (the growth curves at most
 * twice as sharply as its end values and slopes imply) and roots keep their identities, no crossing
 * is missed, however close two crossings are, down to the finest step tol max(|LO|, |HI|). What can
 * be missed: a root whose growth varies faster inside a step than its ends suggest (a loop of the
 * locus within one step); two on-axis roots of an axis-symmetric model that leave the axis and return
 * within one step (and a mirror pair w, -conj w is followed as a pair: it parts only through the
 * axis); a crossing and recrossing closer than the finest step (a root that only touches the axis).
 * A finest step where the curvature bound still fails, or where two roots of different verdicts at
 * both ends cannot be told apart, is counted (unresolved), never silent; the program exits 1.
 *
 * Brackets. A step with a crossing is split until hi - lo <= tol min(|lo|, |hi|) (so that
 * hi - lo <= tol |hi| as asked, whichever end is the larger); a bracket with an end at 0 or across it
 * (LO = 0 of zeta, or mu through 0) is narrowed to tol max(|LO|, |HI|) instead. When no midpoint can
 * be certified the bracket stays wider (narrowed = 0, counted in unnarrowed). Each crossing row is
 * one root, by default only a root whose disc meets the closed upper half-plane at lo or hi (with
 * real coefficients its conjugate crosses in the same bracket); a collision of two on-axis roots of an
 * axis-symmetric model (the onset of flutter) is two rows, marginal to unstable and marginal to
 * stable. */
#ifndef FIV_BOUNDARY_H
#define FIV_BOUNDARY_H

#include <complex.h>
#include <stdio.h>
#include "fiv/error.h"
#include "fiv/model.h"
#include "fiv/stability.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

typedef struct {
    double tol;          /* relative width of each bracket (default 1e-6), > 0 and < 1 */
    long digits;         /* digits each root is certified to (default 16); twice that where a root is not certified */
    fiv_func_t f;        /* the characteristic function (default FIV_FUNC_D, as the program's --function) */
    int threads;         /* threads for the initial scan's solves: 0 (default) OpenMP's default, 1 none */
    long scan;           /* values of the initial scan, both ends included (default 33), >= 2 */
    int tie;             /* vary kn: kt follows it (fiv_model_vary_tied; default 0) */
    int conjugates;      /* report both members of each conjugate pair (default 0: Im >= 0 only) */
    /* Called now and then with the solves done so far; NULL (default): none. */
    void (*progress)(void *ctx, long solves);
    void *progress_ctx;
} fiv_boundary_opts_t;

void fiv_boundary_opts_default(fiv_boundary_opts_t *o);

/* One root's certified change of stability. */
typedef struct {
    char param[40];                 /* the parameter varied */
    double lo, hi;                  /* the bracket: the exact doubles at which the model was solved */
    long root_lo;                   /* the root's index in the solve at lo */
    double complex z_lo, z_hi;      /* the root's certified disc centres at lo and at hi */
    double radius_lo, radius_hi;    /* their radii (absolute, rounded up) */
    double freq_hz;                 /* Im z_lo / 2 pi (a double, not a certified decimal) */
    double growth_lo, growth_hi;    /* Re z_lo, Re z_hi, 1/s */
    fiv_stability_t stability_lo, stability_hi; /* different, each certified */
    int narrowed;                   /* 1 when hi - lo met the tolerance (see above), 0 when a midpoint failed */
} fiv_crossing_t;

typedef struct {
    char param[40];
    double lo, hi;                  /* the range asked */
    double lo_used, hi_used;        /* the ends after narrowing marginal discs (= lo, hi when none) */
    long marginal_lo, marginal_hi;  /* roots marginal at LO, at HI (not certified, or proven on the axis)
                                     * and not at lo_used, hi_used: the ends narrowed for them */
    long on_axis;                   /* roots marginal at lo_used: proven on the imaginary axis, exact zeros */
    long roots;                     /* roots per solve */
    long n;                         /* crossings */
    fiv_crossing_t *crossing;       /* [n], sorted by lo, then freq_hz, then growth_lo */
    long solves;                    /* certified solves, retries at more digits included */
    long points;                    /* values at which every root was certified (ends, scan and bisection) */
    long uncertified;               /* values skipped: some root could not be certified */
    long unresolved;                /* finest steps where a crossing and recrossing could not be excluded */
    long unnarrowed;                /* crossings whose bracket is wider than tol */
    double tol;
    long digits;
    fiv_func_t f;
    double seconds;                 /* wall time */
} fiv_boundary_t;

/* An empty result (n = 0, crossing NULL): what fiv_boundary_clear may always be given. */
void fiv_boundary_init(fiv_boundary_t *r);
void fiv_boundary_clear(fiv_boundary_t *r);

/* Every crossing of param over [lo, hi] in m (the parameter's own value in m is ignored). r is
 * initialised here (and may be cleared after any return). FIV_EINPUT, with one line, for an unknown
 * parameter or mode, lo >= hi (zero width or reversed), a bound outside the parameter's domain (or
 * not finite), tol outside (0, 1), digits < 1 or scan < 2; FIV_ENUM when the roots cannot be
 * certified at either end even after narrowing, or the number of roots changes within the range
 * (a cancelling leading coefficient); FIV_ENOMEM. Crossings found are reported even when some
 * values were uncertified or some steps unresolved (the counts say so). */
int fiv_boundary_find(fiv_boundary_t *r, const fiv_model_t *m, const char *param, double lo, double hi,
                      const fiv_boundary_opts_t *o, fiv_err_t *err);

/* CSV: param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi, one row per crossing in
 * r's order. lo and hi print as the shortest decimals that read back to the doubles solved at;
 * freq_hz to the digits its radius resolves (|printed - true| <= one unit of its last digit); each
 * growth as a certified bound rounded toward zero (the axis): an unstable root grows at least, a
 * stable one decays at least, as fast as printed (6 significant digits, fewer when the radius
 * allows no more; 0 for a root proven on the axis). FIV_OK, or FIV_EINPUT when a write failed. */
int fiv_boundary_write_csv(FILE *out, const fiv_boundary_t *r);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
