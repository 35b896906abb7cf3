/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stability read from a root's disc, never from its midpoint: a root s = growth + i omega is proven
 * unstable when its whole disc lies in Re s > 0 (growth > radius), proven stable when it lies in
 * Re s < 0 (growth < -radius), and marginal otherwise (the disc meets the imaginary axis: a root on
 * the axis, or one whose growth the disc does not resolve).
 *
 * Roots proven on the axis. When p has real coefficients and p(-s) = +-p(s) (every odd, or every
 * even, coefficient exactly zero), the roots are symmetric about the imaginary axis: w a root implies
 * -conj(w) a root. For an isolated disc D(c, r) (exactly one root w) that meets the axis, the disc
 * D* = D(i Im c, r + |Re c|) holds D and its mirror image D(-conj c, r); when D* meets no other root's
 * disc it holds exactly one root, which must then be both w and -conj(w): Re w = 0 exactly. (The
 * engine's proof of real roots, roots.c mark_real, mirrored across the diagonal.) */
#ifndef FIV_STABILITY_H
#define FIV_STABILITY_H

#include <mpfr.h>
#include "fiv/model.h"
#include "fiv/qpoly.h"
#include "fiv/roots.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { FIV_STABLE = 0, FIV_MARGINAL = 1, FIV_UNSTABLE = 2 } fiv_stability_t;

const char *fiv_stability_name(fiv_stability_t s); /* "stable", "marginal", "unstable" */

/* The disc whose centre's real part lies in [growth_lo, growth_hi] (a decimal known only by its two
 * directed readings, or an exact value given twice), radius at most radius: unstable when
 * growth_lo > radius, stable when growth_hi < -radius, else marginal (also for a NaN or infinite radius). */
fiv_stability_t fiv_stability_range(const mpfr_t growth_lo, const mpfr_t growth_hi, const mpfr_t radius);
fiv_stability_t fiv_stability_mp(const mpfr_t growth, const mpfr_t radius);
fiv_stability_t fiv_stability_d(double growth, double radius);

/* Whether two discs prove the same stability: 1 (both stable, or both unstable), 0 (one stable, the
 * other unstable), -1 (not known: one is marginal). */
int fiv_stability_same(fiv_stability_t a, fiv_stability_t b);

/* Counts of each class over n discs (growth[i], radius[i]); any count pointer may be NULL. */
void fiv_stability_count_d(const double *growth, const double *radius, long n, long *unstable, long *marginal,
                           long *stable);

/* p(-s) = +-p(s) with real coefficients, decided exactly: from a file's rationals (every odd or every
 * even coefficient zero), or from a model's structure (every zeta_j = 0, so each den_j is even in s,
 * and F = D, or epsN0 = 0 so that E1 = D and E2 = 1). 1 when so, 0 when not known. */
int fiv_qpoly_axis_symmetric(const fiv_qpoly_t *q);
int fiv_model_axis_symmetric(const fiv_model_t *m, fiv_func_t f);

/* The proof above on every isolated root of r (cluster_size 1, finite radius) whose disc meets the
 * imaginary axis, for a polynomial known to be axis-symmetric: a proven row gets centre i Im c (real
 * part exactly 0) and radius r + |Re c|, its digits recomputed, and on_axis[i] = 1 (on_axis may be
 * NULL). A root certified to goal_digits (status ok) is left as it is when the larger disc would no
 * longer carry them. Returns the number proven. */
long fiv_roots_prove_on_axis(fiv_roots_t *r, char *on_axis, long goal_digits);

#ifdef __cplusplus
}
#endif

#endif
