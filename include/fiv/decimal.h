/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certified decimal output: a root known as a disc D(z, r) (binary centre z, any precision; r an
 * absolute upper bound) printed as decimal texts re, im and radius such that the disc centred on the
 * *decimal* re + i im, with the *decimal* radius, contains all of D(z, r):
 *     printed radius >= r + |z - z_printed|.
 * The decimal is not a binary number: |z - z_printed| is bounded by reading each printed part back
 * twice, rounded down and up, at a precision beyond its digits, and taking the farther reading; the
 * radius is printed rounded up (4 significant digits).
 *
 * How many digits (both parts to one absolute position, the larger part's):
 *  - the radius certifies the digits down to r's decade; one guard digit below it keeps the rounding
 *    of the centre under 0.071 r (0.05 r a part), so the printed radius is at most 7.2 % above r and
 *    a printed digits column loses at most 0.03 digits; without it the rounding could double r;
 *  - never more than the digits asked plus that guard digit, never fewer than min_digits (default 6,
 *    enough to locate the root; 17, the full double, for a double result) even when fewer are
 *    certified, so a centre is never printed as 0 when it is not 0; an exact 0 part prints "0";
 *  - a smaller part below the larger part's last printed position prints "0" (the radius covers it).
 * When a disc must keep a number of certified digits (a row that claims them), or must stay clear of
 * the other roots' discs (a row that claims how many roots it holds), more guard digits are printed
 * until it does: 1, 2, 4, 8 more, and for roots closer together than the digits asked tell apart, on in
 * doubling steps up to the digits the disc certifies plus 2 (fiv_decimal_roots: (x-1)(x-1-1e-30)(x+2) at
 * 16 digits prints 1 + 1e-30 with 33 digits), the radius with 2 more digits per guard digit (at most
 * 16 more); a claim that cannot be kept is reported to the caller.
 * freq_hz = im / (2 pi) is printed at the significant digits of im, with its own radius covering the
 * printed disc's radius / 2 pi, the rounding of pi, of the division and of its own printing. */
#ifndef FIV_DECIMAL_H
#define FIV_DECIMAL_H

#include <complex.h>
#include <mpc.h>
#include "fiv/disc.h"         /* fiv_disc_digits */
#include "fiv/roots.h"
#include "fiv/roots_screen.h" /* the rows' discs apart */
#include "fiv/stability.h"

#ifdef __cplusplus
/* C++ (g++, clang++): "complex" as C's <complex.h> spells it, _Complex, for these declarations only */
#define complex _Complex
extern "C" {
#endif

#define FIV_DECIMAL_DIGITS_MAX 9999.0 /* the digits column of a disc of radius 0 */

typedef struct {
    long digits;        /* significant digits asked, >= 1 */
    long min_digits;    /* the larger part never with fewer significant digits */
    int round_trip;     /* each part with the fewest digits that read back to the same binary at its
                         * precision (another program's values as given: 0.8660254 is 8.660254e-01),
                         * the radius covering that rounding */
    int guard;          /* digits below the radius' decade (default 1) */
    int radius_digits;  /* significant digits of the radius, rounded up (default 4) */
    long keep_digits;   /* more guard digits until the printed disc keeps these certified digits (0: none) */
} fiv_decimal_opts_t;

/* digits asked; min_digits 6. */
void fiv_decimal_opts_default(fiv_decimal_opts_t *o, long digits);
/* For double centres (a double method's approximations): min_digits 17 when the digits asked reach
 * it (at --digits 4 a double is printed with 6). */
void fiv_decimal_opts_double(fiv_decimal_opts_t *o, long digits);

typedef struct {
    char *re, *im;            /* the printed centre (growth = re) */
    char *freq;               /* freq_hz = im / 2 pi */
    char radius[48];          /* the printed radius, rounded up ("inf" when there is no disc) */
    char freq_radius[48];     /* |freq_hz of the root - freq| <= freq_radius */
    double digits;            /* certified significant digits of the printed disc, rounded down to 0.1;
                               * FIV_DECIMAL_DIGITS_MAX for a point (radius 0), 0 when it holds 0 */
    fiv_stability_t stability; /* of the printed disc */
    int off_real_axis;        /* the printed disc misses the real axis: the root is not real */
    mpfr_t reach;             /* 64-bit: the printed disc lies inside D(z, reach) */
} fiv_decimal_disc_t;

/* Initialises d (free with fiv_decimal_disc_clear, also after a failure). r NaN counts as +Inf.
 * Returns FIV_OK or FIV_ENOMEM. */
int fiv_decimal_disc(fiv_decimal_disc_t *d, const mpc_t z, const mpfr_t r, const fiv_decimal_opts_t *o);
int fiv_decimal_disc_d(fiv_decimal_disc_t *d, double complex z, double r, const fiv_decimal_opts_t *o);
void fiv_decimal_disc_clear(fiv_decimal_disc_t *d);

/* A row of a double root set (rootset.h): the disc D(z, r) printed at the digits asked, keeping them when
 * its status is ok, up to 15 (a double centre holds no more than 15.95 certified digits: the rounding to
 * double alone may cost 2^-53 relative); *printed is the status as printed (uncertified when the printed
 * disc could not keep them). Returns FIV_OK or FIV_ENOMEM; clear d either way. */
int fiv_decimal_row_d(fiv_decimal_disc_t *d, fiv_root_status_t *printed, double complex z, double r,
                      fiv_root_status_t status, long digits);

/* The printed discs of every root of r, out[i] for r->r[i] (n of them; clear each). A row certified to
 * o->digits (status ok) keeps them as printed; a row that claims how many roots its disc holds (ok,
 * cluster, or an isolated uncertified root) has a printed disc meeting no other root's disc, so that
 * it holds exactly those roots. claim_kept[i] = 0 (may be NULL) when that could not be reached: the row
 * must then be printed as uncertified. Returns FIV_OK or FIV_ENOMEM. */
int fiv_decimal_roots(fiv_decimal_disc_t *out, char *claim_kept, const fiv_roots_t *r, const fiv_decimal_opts_t *o);

/* "ok", "cluster", "uncertified": the status column of every root CSV. */
const char *fiv_root_status_name(fiv_root_status_t s);

/* x = the value of a decimal text ("1.5e+03", "0", "inf") rounded to nearest, at a precision set here
 * that tells apart any two texts of that length (for sorting rows by what they print). */
void fiv_decimal_value(mpfr_t x, const char *text);

#ifdef __cplusplus
}
#undef complex
#endif

#endif
