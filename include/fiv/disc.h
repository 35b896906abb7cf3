/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The geometry of a disc D(z, r) (binary centre z, r an absolute upper bound): the digits it certifies.
 * Beside bounds.h at the bottom, so that the engine (its judgement), the certificates and the printer
 * ask one rule. */
#ifndef FIV_DISC_H
#define FIV_DISC_H

#include <mpc.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Certified significant digits of D(z, r): -log10(r / (|z| - r)) rounded down, 0 when the disc holds 0,
 * +Inf for r = 0 (a point). */
double fiv_disc_digits(const mpc_t z, const mpfr_t r);

#ifdef __cplusplus
}
#endif

#endif
