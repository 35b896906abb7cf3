/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Rigorous bounds at 64 bits, for inclusion radii: distances between two MPC points rounded toward or
 * away from zero, and an upper bound on the modulus sum |c_k| |z|^k a polynomial's rounding errors are
 * measured against. Whatever the precisions of the inputs, the exact quantity lies on the stated side. */
#ifndef FIV_BOUNDS_H
#define FIV_BOUNDS_H

#include <mpc.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Lower and upper bounds on |a - b| (the exact difference of each part rounded toward or away from
 * zero, whatever the precisions, then the modulus rounded down or up). */
void fiv_dist_lower(mpfr_t out, const mpc_t a, const mpc_t b);
void fiv_dist_upper(mpfr_t out, const mpc_t a, const mpc_t b);
/* A bound on |z| (up: above, else below): each part rounded to 64 bits away from (towards) zero,
 * then squares, sum and root rounded the same way; several times cheaper than MPC's correctly rounded
 * modulus of parts held at a high precision. */
void fiv_abs_bound64(mpfr_t out, const mpc_t z, int up);
/* Upper bound on sum_k absc[k] |z|^k, k = 0..n (absc upper bounds on |c_k|), by Horner rounded up. */
void fiv_abs_horner_upper(mpfr_t out, mpfr_t *absc, long n, const mpc_t z);
/* The disc D(z, r) held in doubles: *re, *im the centre's parts rounded to nearest, the returned radius
 * r widened by that rounding and rounded up, so that the double disc holds D(z, r); +Inf when r is not
 * finite or a part is beyond double's range (the double disc then says nothing). */
double fiv_disc_double(double *re, double *im, const mpc_t z, const mpfr_t r);

#ifdef __cplusplus
}
#endif

#endif
