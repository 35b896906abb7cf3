/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Regions of the s-plane and the rigorous test that a disc lies outside one (region.h). */
#include "fiv/region.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fiv/bounds.h"
#include "fiv/constants.h"
#include "fiv/num.h"

const char *const fiv_region_names[] = {"right", "left", "upper", "lower", "inside", "outside", "real", "box", NULL};

/* x = 2 pi F rounded down (up) to a double. */
static double two_pi_times(const fiv_num_t *f, int up)
{
    mpfr_t x, pi;
    mpfr_inits2(128, x, pi, (mpfr_ptr)0);
    fiv_num_get_mpfr(x, f); /* 128 bits of a decimal of at most 79 characters: error far below 2^-53 */
    mpfr_const_pi(pi, up ? MPFR_RNDU : MPFR_RNDD);
    mpfr_mul_2ui(pi, pi, 1, MPFR_RNDN);
    /* |x| error < 2^-127 |x|; the product rounded outward at 128 bits then to a double outward */
    mpfr_mul(x, x, pi, up ? MPFR_RNDU : MPFR_RNDD);
    double d = mpfr_get_d(x, up ? MPFR_RNDU : MPFR_RNDD);
    mpfr_clears(x, pi, (mpfr_ptr)0);
    return up ? nextafter(d, INFINITY) : nextafter(d, -INFINITY); /* covers the decimal's own rounding */
}

/* RE0,RE1,F0,F1 of a box. */
static int parse_box(fiv_region_t *g, const char *list, fiv_err_t *err)
{
    fiv_num_t v[4];
    const char *p = list;
    for (int k = 0; k < 4; k++) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        char buf[FIV_NUM_TEXT_MAX];
        if ((k < 3) != (end != NULL) || len >= sizeof buf)
            return fiv_err_set(err, FIV_EINPUT, "box:RE0,RE1,F0,F1 takes four numbers (Re s from RE0 to RE1, frequency "
                                                "from F0 to F1 Hz): '%s'", g->spec);
        memcpy(buf, p, len);
        buf[len] = 0;
        fiv_err_t e;
        if (fiv_num_parse(&v[k], buf, &e))
            return fiv_err_set(err, FIV_EINPUT, "box: '%s': %s", buf, e.msg);
        p = end ? end + 1 : p + len;
    }
    if (v[0].d > v[1].d || v[2].d > v[3].d)
        return fiv_err_set(err, FIV_EINPUT, "box:RE0,RE1,F0,F1 needs RE0 <= RE1 and F0 <= F1: '%s'", g->spec);
    mpfr_t x;
    mpfr_init2(x, 128);
    fiv_num_get_mpfr(x, &v[0]);
    g->re_lo = nextafter(mpfr_get_d(x, MPFR_RNDD), -INFINITY);
    fiv_num_get_mpfr(x, &v[1]);
    g->re_hi = nextafter(mpfr_get_d(x, MPFR_RNDU), INFINITY);
    mpfr_clear(x);
    g->im_lo = two_pi_times(&v[2], 0);
    g->im_hi = two_pi_times(&v[3], 1);
    return FIV_OK;
}

int fiv_region_parse(fiv_region_t *g, const char *spec, fiv_err_t *err)
{
    memset(g, 0, sizeof *g);
    snprintf(g->spec, sizeof g->spec, "%s", spec);
    for (int k = 0; fiv_region_names[k]; k++) {
        if (k == FIV_REGION_BOX && !strncmp(spec, "box:", 4)) {
            g->kind = FIV_REGION_BOX;
            return parse_box(g, spec + 4, err);
        }
        if (k != FIV_REGION_BOX && !strcmp(spec, fiv_region_names[k])) {
            g->kind = (fiv_region_kind_t)k;
            return FIV_OK;
        }
    }
    return fiv_err_set(err, FIV_EINPUT, "unknown region '%s' (right, left, upper, lower, inside, outside, real or "
                                        "box:RE0,RE1,F0,F1)", g->spec);
}

/* Rounding: a comparison of one rounded sum with a double is exact in direction (rounding is monotone),
 * so "re + r < 0" computed proves it; moduli and distances are scaled by 1 -+ 2^-50 to cover their own
 * rounding. */
int fiv_region_outside_d(const void *ctx, double re, double im, double r)
{
    const fiv_region_t *g = ctx;
    if (!isfinite(re) || !isfinite(im) || !(r >= 0) || !isfinite(r)) return 0;
    switch (g->kind) {
    case FIV_REGION_RIGHT: return re + r < 0;
    case FIV_REGION_LEFT: return re - r > 0;
    case FIV_REGION_UPPER: return im + r < 0;
    case FIV_REGION_LOWER: return im - r > 0;
    case FIV_REGION_REAL: return fabs(im) - r > 0;
    case FIV_REGION_INSIDE: return hypot(re, im) * (1 - 0x1p-50) - r > 1;
    case FIV_REGION_OUTSIDE: return hypot(re, im) * (1 + 0x1p-50) + r < 1;
    case FIV_REGION_BOX: {
        if (re + r < g->re_lo || re - r > g->re_hi || im + r < g->im_lo || im - r > g->im_hi) return 1;
        /* near a corner: the distance to it (a lower bound) against r */
        double dx = re < g->re_lo ? g->re_lo - re : re > g->re_hi ? re - g->re_hi : 0;
        double dy = im < g->im_lo ? g->im_lo - im : im > g->im_hi ? im - g->im_hi : 0;
        return dx > 0 && dy > 0 && hypot(dx, dy) * (1 - 0x1p-50) > r;
    }
    }
    return 0;
}

int fiv_region_disc_outside(const fiv_region_t *g, const mpc_t z, const mpfr_t r)
{
    double re, im, rd = fiv_disc_double(&re, &im, z, r);
    return fiv_region_outside_d(g, re, im, rd);
}

void fiv_region_opts(fiv_roots_opts_t *o, const fiv_region_t *g)
{
    o->region_outside = fiv_region_outside_d;
    o->region_ctx = g;
}
