/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Regions of the s-plane (s = growth + i omega; freq_hz = omega / 2 pi), as MPSolve's -S: which roots a
 * caller wants. Each is closed:
 *   right  Re s >= 0 (the roots not proven stable)     left   Re s <= 0
 *   upper  Im s >= 0                                   lower  Im s <= 0
 *   inside |s| <= 1 (the unit disc)                    outside |s| >= 1
 *   real   Im s = 0
 *   box:RE0,RE1,F0,F1   RE0 <= Re s <= RE1 and F0 <= Im s / (2 pi) <= F1 (frequency in Hz)
 * A disc "meets" a region unless it is proven outside it; the tests are rigorous (the bounds of a box are
 * held rounded outward), so a disc proven outside holds no point of the region. Given to the engine as
 * fiv_roots_opts_t.region_outside (fiv_region_opts), a root proven outside is refined no further. */
#ifndef FIV_REGION_H
#define FIV_REGION_H

#include "fiv/error.h"
#include "fiv/roots.h" /* <complex.h> before <mpc.h> */

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    FIV_REGION_RIGHT = 0, FIV_REGION_LEFT, FIV_REGION_UPPER, FIV_REGION_LOWER, FIV_REGION_INSIDE,
    FIV_REGION_OUTSIDE, FIV_REGION_REAL, FIV_REGION_BOX
} fiv_region_kind_t;

typedef struct {
    fiv_region_kind_t kind;
    double re_lo, re_hi, im_lo, im_hi; /* box: Re and Im s bounds, rounded outward (Im = 2 pi F) */
    char spec[96];                     /* the region as given, for messages */
} fiv_region_t;

/* "right", "left", "upper", "lower", "inside", "outside", "real", "box" in the enum's order, then NULL. */
extern const char *const fiv_region_names[];

/* Parses a region as above (box bounds: decimals, RE0 <= RE1, F0 <= F1). FIV_EINPUT with the reason. */
int fiv_region_parse(fiv_region_t *g, const char *spec, fiv_err_t *err);

/* Nonzero when the disc of centre re + i im and radius r (doubles) lies outside the region g: the
 * engine's predicate (ctx is a const fiv_region_t *). */
int fiv_region_outside_d(const void *g, double re, double im, double r);

/* Nonzero when D(z, r) lies outside the region (z any precision; r NaN or +Inf: never outside). */
int fiv_region_disc_outside(const fiv_region_t *g, const mpc_t z, const mpfr_t r);

/* Sets o's region predicate to g (g must outlive the solve). */
void fiv_region_opts(fiv_roots_opts_t *o, const fiv_region_t *g);

#ifdef __cplusplus
}
#endif

#endif
