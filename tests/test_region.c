/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Regions of the s-plane (region.h): a disc is "outside" only when no point of it lies in the closed
 * region. Property: for random discs, whenever the test says outside, the disc's nearest point to the
 * region, computed exactly in MPFR, is outside it; discs that touch a boundary, a corner or the unit
 * circle exactly are never outside; the box's decimal bounds and its 2 pi F are held outward. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "fiv/region.h"
#include "testutil.h"

static fiv_region_t region(fiv_test_t *t, const char *spec)
{
    fiv_region_t g;
    fiv_err_t err;
    FIV_CHECK(t, fiv_region_parse(&g, spec, &err) == FIV_OK, "parse %s: %s", spec, err.msg);
    return g;
}

/* Discs that touch the closed region at one point are not outside; a hair smaller, they are. */
static void test_touching(fiv_test_t *t)
{
    struct { const char *spec; double re, im, r; } touch[] = {
        {"right", -1, 5, 1},       {"left", 1, -5, 1},        {"upper", 3, -2, 2},   {"lower", 3, 2, 2},
        {"real", 7, 0.25, 0.25},   {"inside", 2, 0, 1},       {"inside", 0, -3, 2},  {"outside", 0.5, 0, 0.5},
        {"box:0,1,0,1", -3, 2 * FIV_PI, 3}, /* the left edge at Re 0, at its corner F = 1 Hz */
    };
    for (size_t k = 0; k < sizeof touch / sizeof *touch; k++) {
        fiv_region_t g = region(t, touch[k].spec);
        FIV_CHECK(t, !fiv_region_outside_d(&g, touch[k].re, touch[k].im, touch[k].r), "%s: touching disc (%g, %g) r %g kept",
                  touch[k].spec, touch[k].re, touch[k].im, touch[k].r);
        FIV_CHECK(t, fiv_region_outside_d(&g, touch[k].re, touch[k].im, touch[k].r * (1 - 1e-9)),
                  "%s: the disc a hair smaller is outside", touch[k].spec);
    }
    /* a box corner: centre 3, 4 away from the corner (0, 2 pi F0) along both axes, radius 5 */
    fiv_region_t b = region(t, "box:0,1,0.5,1");
    double im0 = FIV_PI; /* 2 pi 0.5 */
    FIV_CHECK(t, !fiv_region_outside_d(&b, -3, im0 - 4, 5), "box corner: a disc reaching it is kept");
    FIV_CHECK(t, fiv_region_outside_d(&b, -3, im0 - 4, 4.99), "box corner: a disc short of it is outside");
    /* the box's bounds as decimals: Re 0.1 is not the double 0.1 */
    fiv_region_t d = region(t, "box:0.1,0.2,0,1");
    FIV_CHECK(t, d.re_lo < 0.1 && d.re_hi > 0.2 && d.im_lo <= 0 && d.im_hi > 2 * FIV_PI, "box bounds held outward");
}

/* The distance from (x, y) to the closed region, exactly enough (MPFR at 256 bits); 0 inside. */
static double dist_to(const fiv_region_t *g, double x, double y)
{
    mpfr_t a, b, c;
    mpfr_inits2(256, a, b, c, (mpfr_ptr)0);
    double out = 0;
    switch (g->kind) {
    case FIV_REGION_RIGHT: out = x < 0 ? -x : 0; break;
    case FIV_REGION_LEFT: out = x > 0 ? x : 0; break;
    case FIV_REGION_UPPER: out = y < 0 ? -y : 0; break;
    case FIV_REGION_LOWER: out = y > 0 ? y : 0; break;
    case FIV_REGION_REAL: out = fabs(y); break;
    case FIV_REGION_INSIDE: case FIV_REGION_OUTSIDE:
        mpfr_set_d(a, x, MPFR_RNDN), mpfr_set_d(b, y, MPFR_RNDN);
        mpfr_hypot(c, a, b, MPFR_RNDN);
        mpfr_sub_ui(c, c, 1, MPFR_RNDN);
        if (g->kind == FIV_REGION_OUTSIDE) mpfr_neg(c, c, MPFR_RNDN);
        out = mpfr_sgn(c) > 0 ? mpfr_get_d(c, MPFR_RNDD) : 0;
        break;
    case FIV_REGION_BOX: {
        double dx = x < g->re_lo ? g->re_lo - x : x > g->re_hi ? x - g->re_hi : 0;
        double dy = y < g->im_lo ? g->im_lo - y : y > g->im_hi ? y - g->im_hi : 0;
        mpfr_set_d(a, dx, MPFR_RNDN), mpfr_set_d(b, dy, MPFR_RNDN);
        mpfr_hypot(c, a, b, MPFR_RNDN);
        out = mpfr_get_d(c, MPFR_RNDD);
        break;
    }
    }
    mpfr_clears(a, b, c, (mpfr_ptr)0);
    return out;
}

/* Random discs near each boundary: "outside" implies the exact distance to the region exceeds r; and
 * a disc well clear (distance above 1.001 r) is found outside. */
static void test_random(fiv_test_t *t)
{
    const char *specs[] = {"right", "left", "upper", "lower", "real", "inside", "outside", "box:-1,2,-0.5,0.25"};
    srand(20261224);
    for (size_t k = 0; k < sizeof specs / sizeof *specs; k++) {
        fiv_region_t g = region(t, specs[k]);
        long wrong = 0, missed = 0, said = 0;
        for (int i = 0; i < 20000; i++) {
            double x = 6 * ((double)rand() / RAND_MAX) - 3, y = 6 * ((double)rand() / RAND_MAX) - 3;
            double r = 2 * ((double)rand() / RAND_MAX);
            double dist = dist_to(&g, x, y);
            int out = fiv_region_outside_d(&g, x, y, r);
            said += out;
            wrong += out && !(dist > r);
            missed += !out && dist > 1.001 * r + 1e-12;
        }
        FIV_CHECK(t, wrong == 0, "%s: %ld discs said outside that reach the region", specs[k], wrong);
        FIV_CHECK(t, missed == 0, "%s: %ld discs well clear not found outside", specs[k], missed);
        FIV_CHECK(t, said > 100, "%s: the test says outside at all (%ld)", specs[k], said);
    }
}

static void test_refused(fiv_test_t *t)
{
    const char *bad[] = {"Right", "box", "box:1,2,3", "box:1,2,3,4,5", "box:2,1,0,1", "box:0,1,1,0", "box:0,1,a,2", ""};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        fiv_region_t g;
        fiv_err_t err;
        FIV_CHECK(t, fiv_region_parse(&g, bad[k], &err) == FIV_EINPUT, "'%s' refused", bad[k]);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_region");
    test_touching(&t);
    test_random(&t);
    test_refused(&t);
    return fiv_test_end(&t);
}
