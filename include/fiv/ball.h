/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Complex balls: an MPC centre and a 64-bit radius rounded upward, so that every operation returns a
 * ball that contains the exact result for every input inside the input balls. Enough of Arb's idea for
 * the modal-form evaluator to carry a rigorous error bound. */
#ifndef FIV_BALL_H
#define FIV_BALL_H

#include <mpc.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    mpc_t c;
    mpfr_t r;
} fiv_cball_t;

/* A ball of centre x->c and radius x->r: init (centre 0, radius 0, at prec bits) and clear; set copies y. */
void fiv_cball_init(fiv_cball_t *x, mpfr_prec_t prec);
void fiv_cball_clear(fiv_cball_t *x);
void fiv_cball_set(fiv_cball_t *x, const fiv_cball_t *y);
void fiv_cball_set_ui(fiv_cball_t *x, unsigned long v);           /* exact */
void fiv_cball_set_mpc(fiv_cball_t *x, const mpc_t v);            /* exact if x's precision holds v */
/* A real number read from text (decimal or hex), with radius one ulp when the reading is inexact. */
void fiv_cball_set_str(fiv_cball_t *x, const char *text);
void fiv_cball_set_pi(fiv_cball_t *x);
void fiv_cball_add(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y);
void fiv_cball_sub(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y);
void fiv_cball_mul(fiv_cball_t *z, const fiv_cball_t *x, const fiv_cball_t *y);
void fiv_cball_mul_si(fiv_cball_t *z, const fiv_cball_t *x, long k);
/* z = 1/x; radius +Inf when the ball x contains 0. */
void fiv_cball_inv(fiv_cball_t *z, const fiv_cball_t *x);
int fiv_cball_is_finite(const fiv_cball_t *x);

#ifdef __cplusplus
}
#endif

#endif
