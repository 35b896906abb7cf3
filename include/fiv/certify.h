/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certifying approximate roots from any program (MATLAB's roots, numpy.roots, GSL, a double Aberth):
 * for each given value a certified disc around it, the true root it belongs to, how many of its
 * significant digits are right, and whether it is a sound answer; true roots no given value
 * claims are reported as missing. Two questions are answered at once: right for the polynomial as
 * given (e.g. the double-rounded coefficients the other program saw), and right for an exact model.
 *
 * How a given value z is judged (given = the polynomial as given, solved here to max_digits + 5
 * certified digits; every true root w has its certified disc D(w, rho)):
 *  - matching: each given value is matched to a true root of its own, as MPSolve's check pairs each
 *    computed root with a distinct true root: closest pairs first (over each value's 32 nearest
 *    groups; a cluster of true roots sharing one disc is one group with room for as many values as it
 *    has roots). Two values -2, -2 for the roots -2 +- 1e-10 i each get one of them. A value left over
 *    (more values than roots, or every near root taken by closer values) is wrong and describes itself:
 *    no root of its own, so no disc (radius +Inf), no correct digits, no true root (truth = -1; its
 *    exact-model digits, against its own nearest exact root, stay); true roots left unmatched are rows of
 *    their own, status missing. A duplicated value is thus matched to the root
 *    it left (and judged, usually wrong, against it), not reported beside a missing row.
 *  - disc: when there are exactly as many given values as roots, the engine's inclusion discs of the
 *    given set as it stands (fiv_roots_validate: Weierstrass radii, rounding bounded);
 *    otherwise, or when that disc is not isolated, D(z, |z - w| + rho), which holds w's disc whole and
 *    is isolated when it meets no other true root's disc. Both are rigorous.
 *  - correct_digits = floor(-log10(e)), e = (|z - w| + rho) / (|w| - rho) an upper bound on the relative
 *    error |z - w| / |w|, clipped to [0, max_digits] (17 for double input); max_digits when z = w
 *    exactly, 0 when |w| <= rho (a root at 0 has no significant digits to get right).
 *  - the exact-model column repeats the digits against the nearest root u of the exact model; the
 *    error that dominates is the representation error |w - u| / |u| (the root moved by the
 *    coefficients' rounding) or the solver error e, whichever is larger.
 *  - status: wrong when the value was left over, or when either digits column is below ok_digits (default
 *    6: an error above 1e-6 relative is not ok; a sign-swapped real root, e = 2, has 0 digits); else
 *    ok when the disc is isolated (or z = w exactly); else cluster (the disc holds several roots:
 *    the value is right to ok_digits but its roots are too close to tell apart). */
#ifndef FIV_CERTIFY_H
#define FIV_CERTIFY_H

#include "fiv/roots.h" /* first: <complex.h> before <mpc.h> */
#include "fiv/model.h"
#include "fiv/qpoly.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { FIV_CERT_OK = 0, FIV_CERT_CLUSTER, FIV_CERT_WRONG, FIV_CERT_MISSING } fiv_cert_status_t;
typedef enum { FIV_DISC_GIVEN_SET = 0, FIV_DISC_TRUE_ROOT } fiv_cert_disc_t;
typedef enum { FIV_DOMINANT_NONE = 0, FIV_DOMINANT_SOLVER, FIV_DOMINANT_REPRESENTATION } fiv_cert_dominant_t;

typedef struct {
    long given;            /* index of the given value; -1 for a missing root */
    mpc_t z;               /* the given value (for a missing root: the true root) */
    mpfr_t radius;         /* D(z, radius) is certified to hold the true root (its cluster); may be +Inf */
    int isolated;          /* that disc holds exactly one root */
    fiv_cert_disc_t disc_from;
    int left_over;         /* a value with no root of its own: wrong, radius +Inf, digits 0, truth -1 (and
                            * without an exact model digits_exact 0, exact -1) */
    long truth;            /* index into truth.r of the matched true root; -1 for a value left over */
    long digits;           /* correct significant digits against the polynomial as given */
    long exact;            /* index into exact.r of the nearest exact-model root; -1 without one */
    long digits_exact;     /* against the exact model (= digits when the polynomial as given is exact) */
    mpfr_t solver_err;     /* e above: relative, upward; NaN for a missing root */
    mpfr_t repr_err;       /* |w - u| / |u| with the radii added, upward; 0 without an exact model */
    fiv_cert_dominant_t dominant;
    fiv_cert_status_t status;
} fiv_cert_row_t;

typedef struct {
    long max_digits;        /* correct_digits is at most this (default 17: all a double can hold) */
    long ok_digits;         /* correct digits (both questions) a value needs to be ok, 1..max_digits */
    mpfr_prec_t start_prec; /* precision of the given set's inclusion discs; 0 (default): double-double
                             * when the values fit, else 128 bits */
    const volatile int *cancel; /* NULL, or a flag that stops the true roots' solves (FIV_ECANCEL): roots.h */
} fiv_cert_opts_t;

typedef struct {
    long n_rows;
    fiv_cert_row_t *row;    /* the given values in their order, then one row per missing root */
    fiv_roots_t truth;      /* the polynomial as given, certified to max_digits + 5 digits */
    fiv_roots_t exact;      /* the exact model (n = 0 when the polynomial as given is exact) */
    long ok, cluster, wrong, missing;
    long truth_uncertified; /* true roots the solver could not certify: their rows are not proofs */
    int given_set_discs;    /* the count matched the degree: the given set's own discs were computed */
    const char *given_what; /* the polynomial as given, as output says it (fiv_certify_of_*; else NULL) */
    int have_exact;         /* an exact model was judged against too */
} fiv_cert_t;

/* The defaults: max_digits 17, ok_digits 6, start_prec 0. */
void fiv_cert_opts_default(fiv_cert_opts_t *o);

/* The raw form (FLINT's practice: the public functions below wrap it): judges the n values z (not
 * changed; any precision >= 53 bits is kept as given) against the roots of the evaluator `given`, and,
 * when exact is not NULL, of `exact` (both evaluators in the same variable). For any evaluators a caller
 * builds; a model or a polynomial file goes through fiv_certify_of_model or fiv_certify_of_qpoly. out
 * is initialised here; free with fiv_cert_clear. Errors only for bad arguments or evaluator failures. */
int _fiv_certify(fiv_cert_t *out, const fiv_eval_t *given, const fiv_eval_t *exact, mpc_t *z, long n,
                const fiv_cert_opts_t *o, fiv_err_t *err);
void fiv_cert_clear(fiv_cert_t *c);

/* fiv certify's two questions set up from what a user has, the values z in s:
 *  - of a model: the polynomial as given is the model's p_f expanded in double (IEEE rounding, exponent
 *    unbounded: what `fiv poly --prec double` writes and a double-precision program is given), taken
 *    as exact 53-bit values; the exact model is the library's evaluator (evaluator.h);
 *  - of a file: its exact decimals are both the polynomial as given and the exact one; a file in the
 *    scaled variable t = s / 2^M is judged in t, and every value, root and radius given back in s. */
int fiv_certify_of_model(fiv_cert_t *out, const fiv_model_t *m, fiv_func_t f, mpc_t *z, long n,
                         const fiv_cert_opts_t *o, fiv_err_t *err);
int fiv_certify_of_qpoly(fiv_cert_t *out, const fiv_qpoly_t *q, mpc_t *z, long n, const fiv_cert_opts_t *o,
                         fiv_err_t *err);

const char *fiv_cert_status_name(fiv_cert_status_t s);   /* "ok", "cluster", "wrong", "missing" */
const char *fiv_cert_dominant_name(fiv_cert_dominant_t d); /* "none", "solver", "representation" */

#ifdef __cplusplus
}
#endif

#endif
