/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The characteristic functions evaluated straight from the modal sums at a complex point s,
 * never expanded (doc/model.md):
 *   S_pq = sum_j a_pq^(j) / den_j,  den_j = s^2 + 2 zeta_j w_j s + w_j^2,
 *   D = S11 + mu S12 + 1/kn,  E1 = D + s eps [(S11 + 1/kn)(S22 + 1/kt) - S12^2],  E2 = 1 + s eps (S22 + 1/kt),
 * with their s-derivatives, and the pole factor P = prod den_j^(m_j) with P'/P, m_j = 2 for the modes
 * whose double pole survives in E1 (charpoly.h) and 1 otherwise. The characteristic polynomial is p = F P.
 * The sums are written once (src/eval/modal_sums.h) for every arithmetic the library uses: plain double
 * here, and double-double and MPC balls inside the modal evaluator (eval_modal.h). */
#ifndef FIV_MODAL_H
#define FIV_MODAL_H

#include <complex.h>
#include <mpc.h>
#include "fiv/model.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

/* Double precision: the model's numbers as doubles. */
typedef struct {
    long n;
    fiv_func_t f;
    const int *pole;     /* order of den_j in P (m_j above; the modal evaluator's own set-up may lower it) */
    const int *inert;    /* 1 for a mode with no term in f's sums (a11 = a12 = 0 for D, a22 = 0 for E2, all three for E1) */
    double *w2, *b, *a11, *a12, *a22;  /* w_j^2, 2 zeta_j w_j, the modal products */
    double *det;         /* a11 a22 - a12^2 of each mode split off (split_w > 0), from its decimals; 0 elsewhere */
    double *split_w;     /* E1: |a11 a22| + a12^2, which picks the mode whose double pole is split off */
    double mu, inv_kn, inv_kt, eps;
    int *own;            /* the arrays pole and inert point into (owned), or NULL */
} fiv_modal_d_t;

/* Returns FIV_OK or FIV_ENOMEM. */
int fiv_modal_d_init(fiv_modal_d_t *e, const fiv_model_t *m, fiv_func_t f);
void fiv_modal_d_clear(fiv_modal_d_t *e);
/* F, F' at s, and dlogP = P'/P. P itself is returned as mantissa * 2^exp (it overflows a double
 * for many modes); any output pointer may be NULL. At a pole the values are not finite. */
void fiv_modal_d_eval(const fiv_modal_d_t *e, double complex s, double complex *F, double complex *dF,
                      double complex *P_mant, long *P_exp, double complex *dlogP);

/* The modal form's own condition number at a root z: sum over every model parameter theta of
 * |theta dp/dtheta| / (|z| |p'(z)|), so a relative perturbation u of all of them moves z by about
 * kappa_modal u |z|. Beside the coefficient condition number it tells what the model's data, not its
 * expansion, can resolve. */
double fiv_modal_cond_d(const fiv_modal_d_t *e, double complex s);

/* Multiprecision: the sums in MPC ball arithmetic at a fixed precision (the balls' centres returned). */
typedef struct {
    struct fiv_modal_mp_impl *impl;
} fiv_modal_mp_t;

/* Returns FIV_OK or FIV_ENOMEM. */
int fiv_modal_mp_init(fiv_modal_mp_t *e, const fiv_model_t *m, fiv_func_t f, mpfr_prec_t prec);
void fiv_modal_mp_clear(fiv_modal_mp_t *e);
/* F, F', P, P' at s, at the evaluator's precision (outputs initialised by the caller; may be NULL).
 * Returns 0, or -1 when s is on a pole. */
int fiv_modal_mp_eval(const fiv_modal_mp_t *e, const mpc_t s, mpc_ptr F, mpc_ptr dF, mpc_ptr P, mpc_ptr dP);

/* The uncoupled poles, roots of den_j = s^2 + 2 zeta_j w_j s + w_j^2, two per mode in table order
 * (upper half-plane first); out holds 2 m->table.n values. */
void fiv_uncoupled_poles(double complex *out, const fiv_model_t *m);

/* m_j of each mode for f (an array of m->table.n ints, malloc'd; NULL when out of memory). */
int *fiv_modal_multiplicities(const fiv_model_t *m, fiv_func_t f);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
