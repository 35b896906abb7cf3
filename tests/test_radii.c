/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The inclusion-disc bounds of the engine (roots_radii.c), from MPFR approximations and from the
 * floating-point tier's double-double ones, against the same quantities computed exactly enough to
 * judge them (MPFR at 512 bits from the exact differences):
 *  - each radius is at least n ub_i / (lead prod_j |z_i - z_j|) (the Weierstrass bound it must not
 *    understate), and not more than 1e-9 above it when the points are in double's range (the fast
 *    double paths must stay tight);
 *  - two discs are put in one component whenever they meet, and isolated discs are truly apart.
 * Points are drawn to exercise every path: far apart, 2^-30 to 2^-70 apart relatively (double copies
 * equal or nearly so), parts beyond double's range, exact zeros. */
#include <math.h>
#include <stdlib.h>

#include "roots_state.h"
#include "xd.h"
#include "testutil.h"

#define PREC 512

static void exact_dist(mpfr_t out, const mpc_t a, const mpc_t b)
{
    mpc_t d;
    mpc_init2(d, 4 * PREC);
    mpc_sub(d, a, b, MPC_RNDNN);
    mpc_abs(out, d, MPFR_RNDN);
    mpc_clear(d);
}

/* n points: clusters of close points around random centres, scaled by 2^scale. */
static void draw_points(fiv_test_t *t, mpc_t *z, long n, long scale)
{
    mpfr_t e;
    mpfr_init2(e, PREC);
    for (long i = 0; i < n; i++) {
        mpc_init2(z[i], PREC);
        if (i > 0 && gsl_rng_uniform(t->rng) < 0.4) { /* near an earlier point */
            long j = (long)gsl_rng_uniform_int(t->rng, (unsigned long)i);
            long k = 30 + (long)gsl_rng_uniform_int(t->rng, 41); /* 2^-30 .. 2^-70 relative */
            mpc_set(z[i], z[j], MPC_RNDNN);
            mpc_abs(e, z[j], MPFR_RNDN);
            mpfr_mul_2si(e, e, -k, MPFR_RNDN);
            mpfr_mul_d(e, e, gsl_rng_uniform(t->rng) + 0.25, MPFR_RNDN);
            mpfr_add(mpc_realref(z[i]), mpc_realref(z[i]), e, MPFR_RNDN);
            mpfr_mul_d(e, e, gsl_rng_uniform(t->rng) - 0.5, MPFR_RNDN);
            mpfr_add(mpc_imagref(z[i]), mpc_imagref(z[i]), e, MPFR_RNDN);
        } else {
            double re = gsl_rng_uniform(t->rng) - 0.5, im = gsl_rng_uniform(t->rng) < 0.2 ? 0 : gsl_rng_uniform(t->rng) - 0.5;
            mpc_set_d_d(z[i], re, im, MPC_RNDNN);
            mpc_mul_2si(z[i], z[i], scale, MPC_RNDNN);
        }
    }
    mpfr_clear(e);
}

static void one_case(fiv_test_t *t, long n, long scale, int dd)
{
    mpc_t *z = malloc(sizeof(mpc_t) * (size_t)n);
    mpfr_t *ub = malloc(sizeof(mpfr_t) * (size_t)n);
    draw_points(t, z, n, scale);
    mpfr_t lead, want, dist, prod, sum;
    mpfr_init2(lead, 64);
    mpfr_set_d(lead, 1.5, MPFR_RNDN);
    mpfr_mul_2si(lead, lead, -scale, MPFR_RNDN);
    mpfr_inits2(PREC, want, dist, prod, sum, (mpfr_ptr)0);
    for (long i = 0; i < n; i++) { /* |p(z_i)| bounds spanning many magnitudes */
        mpfr_init2(ub[i], 64);
        mpfr_set_d(ub[i], gsl_rng_uniform(t->rng) + 0.1, MPFR_RNDN);
        mpfr_mul_2si(ub[i], ub[i], -(long)gsl_rng_uniform_int(t->rng, 200), MPFR_RNDN);
    }
    /* dd: the points rounded to double-double and taken as exact from there, for both computations */
    fiv_ddc_t *zdd = malloc(sizeof(fiv_ddc_t) * (size_t)n);
    fiv_xd_t *ubx = malloc(sizeof(fiv_xd_t) * (size_t)n), *rad = malloc(sizeof(fiv_xd_t) * (size_t)n);
    if (dd) {
        mpfr_t r;
        mpfr_init2(r, PREC);
        for (long i = 0; i < n; i++) {
            mpfr_srcptr part[2] = {mpc_realref(z[i]), mpc_imagref(z[i])};
            fiv_dd_t *out[2] = {&zdd[i].re, &zdd[i].im};
            for (int q = 0; q < 2; q++) {
                out[q]->hi = mpfr_get_d(part[q], MPFR_RNDN);
                mpfr_sub_d(r, part[q], out[q]->hi, MPFR_RNDN);
                out[q]->lo = mpfr_get_d(r, MPFR_RNDN);
            }
            mpfr_set_d(mpc_realref(z[i]), zdd[i].re.hi, MPFR_RNDN);
            mpfr_add_d(mpc_realref(z[i]), mpc_realref(z[i]), zdd[i].re.lo, MPFR_RNDN);
            mpfr_set_d(mpc_imagref(z[i]), zdd[i].im.hi, MPFR_RNDN);
            mpfr_add_d(mpc_imagref(z[i]), mpc_imagref(z[i]), zdd[i].im.lo, MPFR_RNDN);
            ubx[i] = fiv_xd_from_mpfr(ub[i], 1);
            fiv_xd_get_mpfr(ub[i], ubx[i]); /* the bound the tier sees */
        }
        mpfr_clear(r);
    }
    fiv_discs_t d;
    fiv_discs_init(&d, n);
    if (dd) fiv_discs_compute_dd(&d, rad, zdd, ubx, fiv_xd_from_mpfr(lead, 0), n % 2 ? 1 : 2);
    else fiv_discs_compute(&d, z, ub, lead);
    long understated = 0, loose = 0, merged_apart = 0, isolated_meeting = 0;
    for (long i = 0; i < n; i++) {
        mpfr_set(prod, lead, MPFR_RNDN);
        for (long j = 0; j < n; j++)
            if (j != i) exact_dist(dist, z[i], z[j]), mpfr_mul(prod, prod, dist, MPFR_RNDN);
        mpfr_mul_ui(want, ub[i], (unsigned long)n, MPFR_RNDN);
        mpfr_div(want, want, prod, MPFR_RNDN);
        if (mpfr_cmp(d.radius[i], want) < 0) understated++;
        if (scale > -900 && scale < 900) { /* in double's range: within 1e-9 relative */
            mpfr_mul_d(sum, want, 1 + 1e-9, MPFR_RNDN);
            if (mpfr_cmp(d.radius[i], sum) > 0) loose++;
        }
    }
    for (long i = 0; i < n; i++)
        for (long j = i + 1; j < n; j++) {
            exact_dist(dist, z[i], z[j]);
            mpfr_add(sum, d.radius[i], d.radius[j], MPFR_RNDN);
            int meet = mpfr_cmp(dist, sum) <= 0;
            if (meet && d.comp[i] != d.comp[j]) merged_apart++;
            /* an isolated disc next to another it meets would be a wrong "isolated" */
            if (meet && (d.comp_size[i] == 1 || d.comp_size[j] == 1)) isolated_meeting++;
        }
    FIV_CHECK(t, understated == 0, "n %ld scale 2^%ld dd %d: %ld radii below the Weierstrass bound", n, scale, dd,
              understated);
    FIV_CHECK(t, loose == 0, "n %ld scale 2^%ld: %ld radii more than 1e-9 above it", n, scale, loose);
    FIV_CHECK(t, merged_apart == 0 && isolated_meeting == 0,
              "n %ld scale 2^%ld: %ld meeting pairs in different components, %ld isolated discs meeting another", n,
              scale, merged_apart, isolated_meeting);
    /* fiv_discs_meets_other agrees with the exact test for each disc against the others' components */
    long wrong_meets = 0;
    for (long i = 0; i < n; i++) {
        int got = fiv_discs_meets_other(&d, z, z[i], d.radius[i], d.comp[i]), exact = 0;
        for (long j = 0; j < n && !exact; j++) {
            if (d.comp[j] == d.comp[i]) continue;
            exact_dist(dist, z[i], z[j]);
            mpfr_add(sum, d.radius[i], d.radius[j], MPFR_RNDN);
            exact = mpfr_cmp(dist, sum) <= 0;
        }
        wrong_meets += exact && !got; /* saying "apart" for discs that meet is the failure */
    }
    FIV_CHECK(t, wrong_meets == 0, "n %ld scale 2^%ld: fiv_discs_meets_other missed %ld meetings", n, scale, wrong_meets);
    fiv_discs_clear(&d);
    for (long i = 0; i < n; i++) mpc_clear(z[i]), mpfr_clear(ub[i]);
    free(zdd);
    free(ubx);
    free(rad);
    free(z);
    free(ub);
    mpfr_clears(lead, want, dist, prod, sum, (mpfr_ptr)0);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_radii");
    static const long scales[] = {0, 20, -40, 1100, -1100, 3000};
    for (int rep = 0; rep < 20; rep++)
        for (size_t k = 0; k < sizeof scales / sizeof *scales; k++) {
            one_case(&t, 2 + rep * 3, scales[k], 0);
            if (labs(scales[k]) < 900) one_case(&t, 2 + rep * 3, scales[k], 1); /* double-double points */
        }
    one_case(&t, 300, 0, 1); /* threads over the radii (degree >= 256) */
    mpfr_free_cache();
    return fiv_test_end(&t);
}
