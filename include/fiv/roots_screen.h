/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Whether the disc of a root set's row meets another row's: a screen in double, and the rigorous test
 * behind it. Used by the printer (decimal.h: a printed disc that claims its roots must stay clear of the
 * others) and by the proofs on the imaginary axis (stability.h); over the engine's rows (roots.h), so
 * above the engine, where the engine's own discs have theirs (fiv_discs_meets_other). */
#ifndef FIV_ROOTS_SCREEN_H
#define FIV_ROOTS_SCREEN_H

#include <complex.h>
#include <mpc.h>
#include "fiv/roots.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

/* The rows' discs in double (centres rounded, radii rounded up), built once for the screen below. */
typedef struct {
    long n;
    double complex *z;
    double *r;
} fiv_roots_screen_t;
int fiv_roots_screen_init(fiv_roots_screen_t *s, const fiv_roots_t *r); /* FIV_OK or FIV_ENOMEM */
void fiv_roots_screen_clear(fiv_roots_screen_t *s);

/* 1 when D(c, R) meets the disc of a row of r other than row self (rows with self's own disc, the
 * members of its cluster, do not count): rigorous, the pairs the double screen s cannot separate
 * decided at 64 bits with directed rounding. */
int fiv_roots_disc_meets_other(const fiv_roots_t *r, const fiv_roots_screen_t *s, long self, const mpc_t c,
                               const mpfr_t R);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
