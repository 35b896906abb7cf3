/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial's coefficients at 64 bits held in long double, for Horner at MPFR's 64 bits without
 * MPFR (poly_ld.c): where long double has a 64-bit significand rounded to nearest even (the x87's
 * extended type, checked at run time), its products and sums are MPFR's at 64 bits with MPFR_RNDN, bit
 * for bit, as long as no value leaves its exponent range; at a tenth of MPFR's cost per operation. */
#ifndef FIV_POLY_LD_H
#define FIV_POLY_LD_H

#include <mpc.h>

#include "fiv/cpoly.h"

typedef struct {
    long n;
    long double *re, *im; /* c_k exactly, k = 0..n */
    int is_real;
} fiv_poly_ld_t;

/* Fills q from c at 64 bits (c->prec == 64). Returns 1 when q holds it; 0 when long double is not
 * MPFR's 64 bits here, a coefficient's exponent is outside +-FIV_LD_EXP, or out of memory (q empty). */
int fiv_poly_ld_init(fiv_poly_ld_t *q, const fiv_cpoly_t *c);
void fiv_poly_ld_clear(fiv_poly_ld_t *q);

/* Horner for p(z), and p'(z) unless dp is NULL, in the steps and order of eval_poly.c's MPFR Horner, into
 * p and dp (64 bits): z rounded to 64 bits first (exactly z where it has 64 bits or fewer, as a
 * double or a 64-bit value). So the values are MPFR's bit for bit only for such a z; for a longer one
 * the rounding of z adds a relative 2^-64 to each part, well inside the (8n + 8) 2^-64 bound the
 * evaluator states (and printed radii may then differ in their last digits from a build without this
 * path). Returns 1 when done; 0 (nothing written) when z is outside the range where no intermediate
 * value can leave long double's exponent range, or long double does not round as MPFR here. */
int fiv_poly_ld_horner(const fiv_poly_ld_t *q, const mpc_t z, mpc_t p, mpc_t dp);

#endif
