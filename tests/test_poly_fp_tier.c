/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Well-conditioned polynomials of high degree given by their coefficients are certified to 16 digits
 * in the floating-point tier (double-double, no MPFR), and every disc it gives holds its root: x^n - 1
 * against exp(2 pi i k / n) computed in MPFR, and sparse random integer polynomials against an
 * MPFR-only solve of the same polynomial to 30 digits (each of whose discs must lie inside one of the
 * tier's, one to one); x^n - x - 1 likewise; and the evaluator's bounds at a point where |z|^n leaves
 * double's range. */
#include <math.h>
#include <stdlib.h>

#include "fiv/eval_poly.h" /* before bounds.h: complex.h ahead of mpc.h */
#include "fiv/bounds.h"
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"
#include "xd.h"

static int solve(fiv_roots_t *res, const fiv_cpoly_t *p, long digits, int no_fp_tier)
{
    return fiv_test_solve_poly(res, p, digits, no_fp_tier);
}

/* Discs of res holding each disc D(truth[i], truth_r[i]) entirely (dist rounded up + truth_r <= radius),
 * each disc of res taken once: the count of truths so held. */
static long held(const fiv_roots_t *res, mpc_t *truth, mpfr_t *truth_r, long n)
{
    char *used = calloc((size_t)res->n, 1);
    mpfr_t d;
    mpfr_init2(d, 64);
    long count = 0;
    for (long i = 0; i < n; i++) {
        double complex t = mpc_get_dc(truth[i], MPC_RNDNN);
        long best = -1;
        double bestd = INFINITY;
        for (long j = 0; j < res->n; j++) {
            double dj = cabs(mpc_get_dc(res->r[j].z, MPC_RNDNN) - t);
            if (!used[j] && dj < bestd) best = j, bestd = dj;
        }
        if (best < 0) continue;
        fiv_dist_upper(d, res->r[best].z, truth[i]);
        mpfr_add(d, d, truth_r[i], MPFR_RNDU);
        if (mpfr_cmp(d, res->r[best].radius) <= 0) used[best] = 1, count++;
    }
    mpfr_clear(d);
    free(used);
    return count;
}

/* held() with the discs of another solve's rows as the truths. */
static long held_discs(const fiv_roots_t *res, const fiv_roots_t *ref)
{
    mpc_t *z = malloc(sizeof(mpc_t) * (size_t)ref->n);
    mpfr_t *r = malloc(sizeof(mpfr_t) * (size_t)ref->n);
    for (long j = 0; j < ref->n; j++) {
        mpfr_prec_t a = mpfr_get_prec(mpc_realref(ref->r[j].z)), b = mpfr_get_prec(mpc_imagref(ref->r[j].z));
        mpc_init2(z[j], a > b ? a : b);
        mpc_set(z[j], ref->r[j].z, MPC_RNDNN);
        mpfr_init2(r[j], 64);
        mpfr_set(r[j], ref->r[j].radius, MPFR_RNDU);
    }
    long h = held(res, z, r, ref->n);
    for (long j = 0; j < ref->n; j++) mpc_clear(z[j]), mpfr_clear(r[j]);
    free(z), free(r);
    return h;
}

/* Property: x^n - 1 (n = 500, 2000): every root certified to 16 digits in the floating-point tier,
 * and each disc holds its n-th root of unity (computed at 256 bits; 2^-250 added to cover its error). */
static void roots_of_unity(fiv_test_t *t)
{
    const long degrees[] = {500, 2000};
    for (int c = 0; c < 2; c++) {
        long n = degrees[c];
        fiv_cpoly_t p;
        fiv_cpoly_init(&p, n, 64);
        for (long k = 0; k <= n; k++) mpc_set_ui(p.c[k], 0, MPC_RNDNN);
        mpc_set_si(p.c[0], -1, MPC_RNDNN);
        mpc_set_ui(p.c[n], 1, MPC_RNDNN);
        p.is_real = 1;
        fiv_roots_t res;
        if (solve(&res, &p, 16, 0)) {
            FIV_CHECK(t, 0, "x^%ld - 1: the solve failed", n);
            fiv_cpoly_clear(&p);
            continue;
        }
        mpc_t *w = malloc(sizeof(mpc_t) * (size_t)n);
        mpfr_t *wr = malloc(sizeof(mpfr_t) * (size_t)n), th;
        mpfr_init2(th, 256);
        for (long k = 0; k < n; k++) {
            mpc_init2(w[k], 256);
            mpfr_init2(wr[k], 64);
            mpfr_const_pi(th, MPFR_RNDN);
            mpfr_mul_ui(th, th, (unsigned long)(2 * k), MPFR_RNDN);
            mpfr_div_ui(th, th, (unsigned long)n, MPFR_RNDN);
            mpfr_sin_cos(mpc_imagref(w[k]), mpc_realref(w[k]), th, MPFR_RNDN);
            mpfr_set_ui_2exp(wr[k], 1, -250, MPFR_RNDU);
        }
        long h = held(&res, w, wr, n), ok = fiv_test_count_ok(&res);
        FIV_CHECK(t, res.fp_certified == n && res.prec_max == 106,
                  "x^%ld - 1: %ld of %ld roots certified in floating point (precision up to %ld bits)", n,
                  res.fp_certified, n, (long)res.prec_max);
        FIV_CHECK(t, ok == n && h == n, "x^%ld - 1: %ld ok, %ld of %ld roots of unity in their discs", n, ok, h, n);
        for (long k = 0; k < n; k++) mpc_clear(w[k]), mpfr_clear(wr[k]);
        free(w), free(wr);
        mpfr_clear(th);
        fiv_roots_clear(&res);
        fiv_cpoly_clear(&p);
    }
}

/* Property: a sparse random integer polynomial (degree 300-800, 3-8 terms with coefficients in
 * [-1000, 1000], the constant and leading ones nonzero): every root certified to 16 digits in the
 * floating-point tier, and each disc of an MPFR-only solve to 30 digits lies inside one of its discs. */
static void sparse_random(fiv_test_t *t)
{
    for (int trial = 0; trial < 4; trial++) {
        long n = fiv_test_int(t, 300, 800), terms = fiv_test_int(t, 3, 8);
        fiv_cpoly_t p;
        fiv_cpoly_init(&p, n, 64);
        for (long k = 0; k <= n; k++) mpc_set_ui(p.c[k], 0, MPC_RNDNN);
        for (long m = 0; m < terms; m++) {
            long k = m == 0 ? 0 : m == 1 ? n : fiv_test_int(t, 1, n - 1), c = 0;
            while (c == 0) c = fiv_test_int(t, -1000, 1000);
            mpc_set_si(p.c[k], c, MPC_RNDNN);
        }
        p.is_real = 1;
        fiv_roots_t fp, mp;
        if (solve(&fp, &p, 16, 0) || solve(&mp, &p, 30, 1)) {
            FIV_CHECK(t, 0, "sparse degree %ld: a solve failed", n);
            fiv_cpoly_clear(&p);
            continue;
        }
        long h = held_discs(&fp, &mp), ok = fiv_test_count_ok(&fp), ok_mp = fiv_test_count_ok(&mp);
        FIV_CHECK(t, fp.fp_certified == fp.n && fp.prec_max == 106,
                  "sparse degree %ld (%ld terms): %ld of %ld roots certified in floating point (up to %ld bits)", n,
                  terms, fp.fp_certified, fp.n, (long)fp.prec_max);
        FIV_CHECK(t, ok == fp.n && ok_mp == mp.n && h == mp.n,
                  "sparse degree %ld: %ld ok (MPFR-only %ld), %ld of %ld MPFR discs inside the tier's", n, ok, ok_mp, h,
                  mp.n);
        fiv_roots_clear(&fp);
        fiv_roots_clear(&mp);
        fiv_cpoly_clear(&p);
    }
}

/* x^n + c_0 (c_0 = -1 or -x - 1 as terms) at double precision 64 bits. */
static void binomial_poly(fiv_cpoly_t *p, long n, int with_x)
{
    fiv_cpoly_init(p, n, 64);
    for (long k = 0; k <= n; k++) mpc_set_ui(p->c[k], 0, MPC_RNDNN);
    mpc_set_si(p->c[0], -1, MPC_RNDNN);
    if (with_x) mpc_set_si(p->c[1], -1, MPC_RNDNN);
    mpc_set_ui(p->c[n], 1, MPC_RNDNN);
    p->is_real = 1;
}

/* Property: x^2000 - x - 1 (whose double iterates wander out to |z| ~ 1.4, where |z|^2000 nears 2^1000):
 * every root certified in the floating-point tier, each disc of an MPFR-only solve to 24 digits inside
 * one of its discs. */
static void x_n_minus_x_minus_1(fiv_test_t *t)
{
    long n = 2000;
    fiv_cpoly_t p;
    binomial_poly(&p, n, 1);
    fiv_roots_t fp, mp;
    if (solve(&fp, &p, 16, 0) || solve(&mp, &p, 24, 1)) {
        FIV_CHECK(t, 0, "x^%ld - x - 1: a solve failed", n);
        fiv_cpoly_clear(&p);
        return;
    }
    long h = held_discs(&fp, &mp), ok = fiv_test_count_ok(&fp);
    FIV_CHECK(t, fp.fp_certified == n && fp.prec_max == 106,
              "x^%ld - x - 1: %ld of %ld certified in floating point (up to %ld bits)", n, fp.fp_certified, n,
              (long)fp.prec_max);
    FIV_CHECK(t, ok == n && fiv_test_count_ok(&mp) == n && h == n, "x^%ld - x - 1: %ld ok, %ld of %ld MPFR discs inside", n, ok,
              h, n);
    fiv_roots_clear(&fp);
    fiv_roots_clear(&mp);
    fiv_cpoly_clear(&p);
}

/* p(z) and p'(z) of p at z by Horner in MPC at 1024 bits, and S = sum |c_k| |z|^k: the reference (its
 * error, below 2^-1000 S, is allowed for in the checks). */
static void reference(const fiv_cpoly_t *p, const mpc_t z, mpc_t v, mpc_t dv, mpfr_t S)
{
    mpfr_t az, ac;
    mpfr_inits2(1024, az, ac, (mpfr_ptr)0);
    mpc_abs(az, z, MPFR_RNDN);
    mpc_set_ui(v, 0, MPC_RNDNN), mpc_set_ui(dv, 0, MPC_RNDNN), mpfr_set_ui(S, 0, MPFR_RNDN);
    for (long k = p->degree; k >= 0; k--) {
        mpc_fma(dv, dv, z, v, MPC_RNDNN);
        mpc_fma(v, v, z, p->c[k], MPC_RNDNN);
        mpc_abs(ac, p->c[k], MPFR_RNDN);
        mpfr_fma(S, S, az, ac, MPFR_RNDN);
    }
    mpfr_clears(az, ac, (mpfr_ptr)0);
}

/* Does the evaluator's double-double bound hold at z, and is it tight (below 2^-80 S)? Is ub >= |p|,
 * and newton_d's ratio p / p' to 1e-10 (where p' is not tiny)? Returns the failures (printed). */
static int bounds_at(fiv_test_t *t, const fiv_eval_t *ev, const fiv_cpoly_t *p, const fiv_ddc_t *z, const char *what,
                     int check_ratio)
{
    mpc_t zm, v, dv, got;
    mpfr_t S, d, e, lim;
    mpc_init2(zm, 1024), mpc_init2(v, 1024), mpc_init2(dv, 1024), mpc_init2(got, 256);
    mpfr_inits2(1024, S, d, e, lim, (mpfr_ptr)0);
    mpfr_set_d(mpc_realref(zm), z->re.hi, MPFR_RNDN), mpfr_add_d(mpc_realref(zm), mpc_realref(zm), z->re.lo, MPFR_RNDN);
    mpfr_set_d(mpc_imagref(zm), z->im.hi, MPFR_RNDN), mpfr_add_d(mpc_imagref(zm), mpc_imagref(zm), z->im.lo, MPFR_RNDN);
    reference(p, zm, v, dv, S);
    fiv_eval_dd_t o;
    int rc = ev->eval_dd(ev->ctx, z, &o), bad = 0;
    if (rc == 0) {
        mpfr_set_d(mpc_realref(got), o.p.re.hi, MPFR_RNDN), mpfr_add_d(mpc_realref(got), mpc_realref(got), o.p.re.lo, MPFR_RNDN);
        mpfr_set_d(mpc_imagref(got), o.p.im.hi, MPFR_RNDN), mpfr_add_d(mpc_imagref(got), mpc_imagref(got), o.p.im.lo, MPFR_RNDN);
        mpc_mul_2si(got, got, o.p_exp, MPC_RNDNN);
        fiv_dist_lower(d, got, v);
        fiv_xd_get_mpfr(e, o.err);
        mpfr_mul_2si(lim, S, -1000, MPFR_RNDU);
        mpfr_add(lim, lim, e, MPFR_RNDU);
        bad += mpfr_cmp(d, lim) > 0;
        mpfr_mul_2si(lim, S, -80, MPFR_RNDN);
        bad += mpfr_cmp(e, lim) > 0;
        fiv_xd_get_mpfr(e, o.ub);
        mpc_abs(lim, v, MPFR_RNDN);
        bad += mpfr_cmp(e, lim) < 0;
    }
    double complex zd = z->re.hi + I * z->im.hi, ratio = 0;
    int noise = 0, rcd = ev->newton_d(ev->ctx, zd, &ratio, &noise);
    mpc_div(v, v, dv, MPC_RNDNN);
    double complex want = mpc_get_dc(v, MPC_RNDNN);
    int ratio_bad = check_ratio && (rcd != 0 || !(cabs(ratio - want) <= 1e-10 * cabs(want)));
    FIV_CHECK(t, rc == 0 && bad == 0 && !ratio_bad,
              "%s at %.17g%+.17gi: eval_dd rc %d, %d of its bound checks failed (|computed - exact| %g, bound %g); "
              "newton_d rc %d ratio %g%+gi, want %g%+gi",
              what, z->re.hi, z->im.hi, rc, bad, mpfr_get_d(d, MPFR_RNDN), fiv_xd_get_d_up(o.err), rcd, creal(ratio),
              cimag(ratio), creal(want), cimag(want));
    mpc_clear(zm), mpc_clear(v), mpc_clear(dv), mpc_clear(got);
    mpfr_clears(S, d, e, lim, (mpfr_ptr)0);
    return rc != 0 || bad != 0 || ratio_bad;
}

/* Property: the double-double bound holds (against MPC at 1024 bits) and is tight, and the double ratio
 * is right, at 1.4 e^(0.3 i) (|z|^3000 about 2^1456, beyond double), at 1.5 e^(0.7 i) (the scaled
 * |u|^3000 about 2^-1245, below it), at 0.63 e^(0.4 i) (most terms too small to scale) and at 20 random points with
 * |z| in 2^[-0.3, 0.5] (where p / p' of x^3000 - 1 stays in double's range) and nonzero low parts, on x^3000 - 1 and a sparse random integer polynomial of
 * degree 3000 (the evaluator takes their terms alone, poly_sparse.c) and on the dense sum of x^k,
 * k <= 3000 (Horner with its running exponent). */
static void bounds_hold(fiv_test_t *t)
{
    const char *what[] = {"x^3000 - 1", "sparse random, degree 3000", "sum of x^k, k <= 3000"};
    for (int c = 0; c < 3; c++) {
        long n = 3000;
        fiv_cpoly_t p;
        binomial_poly(&p, n, 0);
        for (long k = 1; k < n && c > 0; k++)
            if (c == 2 || fiv_test_int(t, 0, 600) == 0) mpc_set_si(p.c[k], c == 2 ? 1 : fiv_test_int(t, -1000, 1000), MPC_RNDNN);
        if (c == 2) mpc_set_ui(p.c[0], 1, MPC_RNDNN);
        fiv_fixed_source_t fs;
        fiv_coef_source_t src;
        fiv_fixed_source_init(&fs, &src, &p, "test polynomial");
        fiv_eval_t ev;
        fiv_err_t err;
        if (fiv_eval_poly_init(&ev, &src, &err)) {
            FIV_CHECK(t, 0, "evaluator: %s", err.msg);
        } else {
            double complex far = 1.4 * cexp(0.3 * I);
            fiv_ddc_t z = {{creal(far), 0}, {cimag(far), 0}};
            int failed = bounds_at(t, &ev, &p, &z, what[c], 1);
            /* |z| = 1.5: z = u 2^1 with |u| = 0.75, |u|^3000 about 2^-1245, where Horner's values fall
             * below the underflow allowance unless its running exponent also rises (the bound only:
             * newton_d's Horner in double has no such exponent, and steers only) */
            far = 1.5 * cexp(0.7 * I);
            z = (fiv_ddc_t){{creal(far), 0}, {cimag(far), 0}};
            failed += bounds_at(t, &ev, &p, &z, what[c], 0);
            /* |z| = 0.63 on the dense sum (Horner's; p / p' of the sparse two is beyond double there): |u| =
             * 1.26, the terms of degree above about 900 dropped, and Horner's first 2000 steps exact zeros (an
             * underflow allowance for each would grow with |u|^k to 2^16) */
            far = 0.63 * cexp(0.4 * I);
            z = (fiv_ddc_t){{creal(far), 0}, {cimag(far), 0}};
            if (c == 2) failed += bounds_at(t, &ev, &p, &z, what[c], 1);
            for (int i = 0; i < 20 && !failed; i++) {
                double r = exp2(fiv_test_uniform(t, -0.3, 0.5)), th = fiv_test_uniform(t, 0, 6.283);
                double re = r * cos(th), im = r * sin(th);
                z = (fiv_ddc_t){{re, re * 0x1p-60 * fiv_test_uniform(t, -1, 1)}, {im, im * 0x1p-60 * fiv_test_uniform(t, -1, 1)}};
                failed = bounds_at(t, &ev, &p, &z, what[c], 1);
            }
            fiv_eval_clear(&ev);
        }
        fiv_fixed_source_clear(&fs);
        fiv_cpoly_clear(&p);
    }
}

/* Property: eval_mp_value gives eval_mp's p(z) and bound exactly (the secular weights and cluster probes
 * take it instead), at 10 random points of a random dense integer polynomial of degree 200, 160 bits. */
static void value_only_is_eval_mp(fiv_test_t *t)
{
    long n = 200;
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, n, 64);
    for (long k = 0; k <= n; k++) mpc_set_si(p.c[k], fiv_test_int(t, -1000, 1000), MPC_RNDNN);
    mpc_set_ui(p.c[n], 1, MPC_RNDNN);
    p.is_real = 1;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, &p, "test polynomial");
    fiv_eval_t ev;
    fiv_err_t err;
    int rc = fiv_eval_poly_init(&ev, &src, &err);
    if (!rc) rc = ev.prepare(ev.ctx, 160, &err);
    FIV_CHECK(t, rc == 0 && ev.eval_mp_value, "evaluator: %s", rc ? err.msg : "no eval_mp_value");
    long same = 0;
    for (int i = 0; i < 10 && rc == 0; i++) {
        mpc_t z, v1, d1, v2;
        mpfr_t e1, e2;
        mpc_init2(z, 160), mpc_init2(v1, 160), mpc_init2(d1, 160), mpc_init2(v2, 160);
        mpfr_inits2(64, e1, e2, (mpfr_ptr)0);
        mpc_set_dc(z, exp2(fiv_test_uniform(t, -1, 1)) * cexp(I * fiv_test_uniform(t, 0, 6.283)), MPC_RNDNN);
        int r1 = ev.eval_mp(ev.ctx, z, v1, d1, e1), r2 = ev.eval_mp_value(ev.ctx, z, v2, e2);
        same += r1 == 0 && r2 == 0 && mpc_cmp(v1, v2) == 0 && mpfr_equal_p(e1, e2);
        mpc_clear(z), mpc_clear(v1), mpc_clear(d1), mpc_clear(v2);
        mpfr_clears(e1, e2, (mpfr_ptr)0);
    }
    FIV_CHECK(t, same == 10, "eval_mp_value: %ld of 10 points give eval_mp's value and bound", same);
    if (ev.ctx) fiv_eval_clear(&ev);
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
}

/* Property: abs_eval (the condition numbers' sum |c_k| r^k) agrees with MPFR's to 1e-10 (its upward
 * roundings compound: up to about n 2^-50) at r = 0.7, 1, 1.4 and 1e3 on a dense random integer
 * polynomial of degree 3000 (r^3000 far beyond double at 1.4 and 1e3, where the double form rescales),
 * and on x^3000 - 1 (by the terms). */
static void abs_eval_agrees(fiv_test_t *t)
{
    for (int c = 0; c < 2; c++) {
        long n = 3000;
        fiv_cpoly_t p;
        binomial_poly(&p, n, 0);
        for (long k = 0; k < n && c == 0; k++) mpc_set_si(p.c[k], fiv_test_int(t, 1, 1000), MPC_RNDNN);
        fiv_fixed_source_t fs;
        fiv_coef_source_t src;
        fiv_fixed_source_init(&fs, &src, &p, "test polynomial");
        fiv_eval_t ev;
        fiv_err_t err;
        long good = 0;
        const double rs[] = {0.7, 1, 1.4, 1e3};
        if (!fiv_eval_poly_init(&ev, &src, &err)) {
            mpfr_t want, a, rr, got;
            mpfr_inits2(256, want, a, rr, got, (mpfr_ptr)0);
            for (int i = 0; i < 4; i++) {
                mpfr_set_d(rr, rs[i], MPFR_RNDN);
                mpfr_set_ui(want, 0, MPFR_RNDN);
                for (long k = n; k >= 0; k--) {
                    mpc_abs(a, p.c[k], MPFR_RNDN);
                    mpfr_fma(want, want, rr, a, MPFR_RNDN);
                }
                fiv_xd_get_mpfr(got, ev.abs_eval(ev.ctx, fiv_xd_d(rs[i])));
                mpfr_sub(a, got, want, MPFR_RNDN);
                mpfr_div(a, a, want, MPFR_RNDN);
                good += fabs(mpfr_get_d(a, MPFR_RNDN)) <= 1e-10;
            }
            mpfr_clears(want, a, rr, got, (mpfr_ptr)0);
            fiv_eval_clear(&ev);
        }
        FIV_CHECK(t, good == 4, "abs_eval on %s: %ld of 4 radii agree with MPFR", c ? "x^3000 - 1" : "a dense polynomial", good);
        fiv_fixed_source_clear(&fs);
        fiv_cpoly_clear(&p);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_poly_fp_tier");
    roots_of_unity(&t);
    sparse_random(&t);
    x_n_minus_x_minus_1(&t);
    bounds_hold(&t);
    value_only_is_eval_mp(&t);
    abs_eval_agrees(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
