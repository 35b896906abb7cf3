/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The expanded evaluator's 64-bit Horner in long double (poly_ld.c) gives, bit for bit, what MPFR
 * computes at 64 bits with MPFR_RNDN in the same steps, for p and p': at double points (the secular
 * restarts' nodes, the double stage's values) and at 64-bit points, on random polynomials, real and complex, of degree 1 to
 * 200 with coefficients spread over 2^+-60, and at points whose exponent is near the range it takes;
 * outside that range it declines (and the MPFR Horner runs instead). The reference below is MPFR's
 * own arithmetic in eval_poly.c's documented order: four products, the two sums, then c. A step in
 * another order (c added before t2 is subtracted), or z rounded to double instead of 64 bits, fails
 * here (both planted once). Where long double is not MPFR's 64 bits (an emulator computing it in
 * double), the long double form declines and this test is skipped. The error bound at 64 bits is
 * test_eval_bounds' (its 64-bit case). */
#include <math.h>
#include <stdlib.h>

#include "fiv/cpoly.h"
#include "poly_ld.h"
#include "testutil.h"

static void ref_mul_add(mpc_t v, const mpc_t z, mpc_srcptr c, int c_real, mpfr_t *t)
{
    mpfr_mul(t[0], mpc_realref(v), mpc_realref(z), MPFR_RNDN);
    mpfr_mul(t[1], mpc_imagref(v), mpc_imagref(z), MPFR_RNDN);
    mpfr_mul(t[2], mpc_realref(v), mpc_imagref(z), MPFR_RNDN);
    mpfr_mul(mpc_imagref(v), mpc_imagref(v), mpc_realref(z), MPFR_RNDN);
    mpfr_add(mpc_imagref(v), mpc_imagref(v), t[2], MPFR_RNDN);
    mpfr_sub(mpc_realref(v), t[0], t[1], MPFR_RNDN);
    mpfr_add(mpc_realref(v), mpc_realref(v), mpc_realref(c), MPFR_RNDN);
    if (!c_real) mpfr_add(mpc_imagref(v), mpc_imagref(v), mpc_imagref(c), MPFR_RNDN);
}

static void ref_horner(const fiv_cpoly_t *q, const mpc_t z, mpc_t p, mpc_t dp)
{
    mpfr_t t[3];
    for (int k = 0; k < 3; k++) mpfr_init2(t[k], 64);
    mpc_set(p, q->c[q->degree], MPC_RNDNN);
    mpc_set_ui(dp, 0, MPC_RNDNN);
    for (long k = q->degree - 1; k >= 0; k--) {
        ref_mul_add(dp, z, p, 0, t);
        ref_mul_add(p, z, q->c[k], q->is_real, t);
    }
    for (int k = 0; k < 3; k++) mpfr_clear(t[k]);
}

/* identical as MPFR values: the same number (or both NaN), and the same sign of a zero */
static int same(const mpc_t a, const mpc_t b)
{
    mpfr_srcptr x[2] = {mpc_realref(a), mpc_imagref(a)}, y[2] = {mpc_realref(b), mpc_imagref(b)};
    for (int k = 0; k < 2; k++) {
        if (mpfr_nan_p(x[k]) || mpfr_nan_p(y[k])) return mpfr_nan_p(x[k]) && mpfr_nan_p(y[k]);
        if (mpfr_cmp(x[k], y[k]) != 0 || mpfr_signbit(x[k]) != mpfr_signbit(y[k])) return 0;
    }
    return 1;
}

static void random_poly(fiv_test_t *t, fiv_cpoly_t *q, long n, int real)
{
    fiv_cpoly_init(q, n, 64);
    q->is_real = real;
    for (long k = 0; k <= n; k++) {
        double s = fiv_test_loguniform(t, 0x1p-60, 0x1p60), re = s * fiv_test_uniform(t, -1, 1);
        double im = real ? 0 : s * fiv_test_uniform(t, -1, 1);
        if (fiv_test_uniform(t, 0, 1) < 0.1) re = 0, im = 0; /* sparse terms: a value then only shrinks */
        if (k == n && re == 0 && im == 0) re = 1;
        mpfr_set_d(mpc_realref(q->c[k]), re, MPFR_RNDN);
        mpfr_set_d(mpc_imagref(q->c[k]), im, MPFR_RNDN);
        if (re != 0) mpfr_nextabove(mpc_realref(q->c[k])); /* a full 64-bit significand, not a double's */
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_poly_ld");
    fiv_cpoly_t probe;
    fiv_cpoly_init(&probe, 1, 64);
    mpc_set_ui(probe.c[0], 1, MPC_RNDNN);
    mpc_set_ui(probe.c[1], 1, MPC_RNDNN);
    fiv_poly_ld_t q;
    int have = fiv_poly_ld_init(&q, &probe);
    fiv_cpoly_clear(&probe);
    if (!have) return fiv_test_skip(&t, "long double is not a 64-bit significand rounded to nearest here");
    fiv_poly_ld_clear(&q);
    long points = 0, differ = 0, declined = 0, wide_declined = 0;
    mpc_t z, p, dp, rp, rdp;
    mpc_init2(z, 64);
    mpc_init2(p, 64), mpc_init2(dp, 64), mpc_init2(rp, 64), mpc_init2(rdp, 64);
    for (int trial = 0; trial < 200; trial++) {
        long n = fiv_test_int(&t, 1, 200);
        fiv_cpoly_t c;
        random_poly(&t, &c, n, trial % 2);
        FIV_CHECK(&t, fiv_poly_ld_init(&q, &c), "trial %d: coefficients within 2^+-61 declined", trial);
        /* points near the unit circle and as far out and in as the range allows (inward, the larger
         * part of z may have an exponent one below |z|'s) */
        long emax = 2000 / (n + 1) - 1;
        for (int k = 0; k < 20; k++) {
            double r = k < 14 ? fiv_test_loguniform(&t, 0.25, 4) : ldexp(fiv_test_uniform(&t, 0.5, 1), (int)(k % 2 ? emax : 2 - emax));
            double a = fiv_test_uniform(&t, 0, 6.283185307179586);
            mpfr_set_d(mpc_realref(z), r * cos(a), MPFR_RNDN);
            mpfr_set_d(mpc_imagref(z), k == 5 ? 0 : r * sin(a), MPFR_RNDN);
            if (k % 3 == 0) mpfr_nextabove(mpc_realref(z)); /* a 64-bit point, beyond a double */
            if (!fiv_poly_ld_horner(&q, z, p, dp)) {
                declined++;
                continue;
            }
            ref_horner(&c, z, rp, rdp);
            points++;
            if (!same(p, rp) || !same(dp, rdp)) differ++;
        }
        /* beyond the range: |z|^n could leave long double's exponent range */
        mpfr_set_d(mpc_realref(z), ldexp(1, (int)(2100 / (n + 1) + 2)), MPFR_RNDN);
        mpfr_set_ui(mpc_imagref(z), 0, MPFR_RNDN);
        wide_declined += !fiv_poly_ld_horner(&q, z, p, dp);
        fiv_poly_ld_clear(&q);
        fiv_cpoly_clear(&c);
    }
    printf("%ld points, %ld differing from MPFR's 64-bit Horner, %ld declined in range; %ld of 200 declined beyond it\n",
           points, differ, declined, wide_declined);
    FIV_CHECK(&t, differ == 0, "%ld of %ld points where long double's p or p' differs from MPFR's", differ, points);
    FIV_CHECK(&t, points > 3000, "only %ld points compared", points);
    FIV_CHECK(&t, declined == 0, "%ld points declined inside the range", declined);
    FIV_CHECK(&t, wide_declined == 200, "only %ld of 200 points beyond the range declined", wide_declined);
    mpc_clear(z), mpc_clear(p), mpc_clear(dp), mpc_clear(rp), mpc_clear(rdp);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
