/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A lying evaluator must be caught: the engine's certificate is only as sound as the error bound the
 * evaluator reports (roots.h: r_i = n ub_i / (|c_n| prod |z_i - z_j|), ub_i >= |exact p(z_i)|), so an
 * evaluator that under-reports that bound by a factor F must make a certified disc miss its root, and
 * the honest one never does. In the spirit of FLINT's and MPFR's own harnesses, which plant wrong
 * answers to show that their checks see them.
 *
 * The liar wraps a real evaluator and divides the error bound it reports (eval_mp's err) by F; it
 * offers no floating-point tier, so the multiprecision bounds decide. Where the under-report matters:
 *  1. p(x) = x - 1/3 from its exact rational coefficients (polyio's exact source), the data rounded at
 *     24 bits, validated at the root of the rounded polynomial: there the computed p is exactly 0 and
 *     the whole certificate is the bound (|p(z)| = |c_0 - 1/3| is all the data error). The real
 *     evaluator there is a tight one (the exact data error, rounded up: below), so that any F > 1
 *     shows; F = 2, 16, 2^20 must each leave the disc D(z, r) without the root 1/3, F = 1 must keep it.
 *  2. Wilkinson's polynomial of degree 20 (exact roots 1..20) with the library's expanded-coefficient
 *     evaluator (eval_poly.h), its bound roomy by design ((8n + 8) u sum |c_k| |z|^k), validated at
 *     64 bits with one middle root moved to within its noise there (the computed value then mostly
 *     rounding): honest, every disc claimed holds its root; lying by 2^20, discs claimed miss their
 *     roots. (Lying by 2 or 16 there stays within the bound's own room and the radius' factor n: with
 *     the other approximations exact, a miss needs n (|computed p| + err / F) < |p|, which the roomy
 *     bound keeps out of reach; that is no soundness failure, and case 1 shows those factors.)
 * Containment is decided rigorously: the distance from the true root to the centre rounded up
 * (fiv_dist_upper), against the radius (already an upper bound). */
#include <gmp.h>
#include <math.h>
#include <stdlib.h>

#include "fiv/bounds.h"
#include "fiv/eval_poly.h"
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"

/* ---- the liar ---- */

typedef struct {
    fiv_eval_t inner;
    double factor; /* the error bound divided by this (1: honest) */
} liar_t;

static int liar_eval_mp(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    const liar_t *l = ctx;
    int rc = l->inner.eval_mp(l->inner.ctx, z, p, dp, err);
    if (!rc) mpfr_div_d(err, err, l->factor, MPFR_RNDD);
    return rc;
}

static int liar_prepare(void *ctx, mpfr_prec_t prec, fiv_err_t *err)
{
    liar_t *l = ctx;
    return l->inner.prepare(l->inner.ctx, prec, err);
}

static void liar_lead_lower(void *ctx, mpfr_t out)
{
    const liar_t *l = ctx;
    l->inner.lead_lower(l->inner.ctx, out);
}

static int liar_start_points(void *ctx, double *log2r, double *angle)
{
    const liar_t *l = ctx;
    return l->inner.start_points(l->inner.ctx, log2r, angle);
}

static int liar_newton_d(void *ctx, double complex z, double complex *ratio, int *at_noise)
{
    const liar_t *l = ctx;
    return l->inner.newton_d(l->inner.ctx, z, ratio, at_noise);
}

/* ev: the liar around inner (still the caller's to clear), its error bound divided by factor. Only
 * the entries the engine needs for these tests: the rest NULL (the engine then does without them). */
static void liar_init(fiv_eval_t *ev, liar_t *l, const fiv_eval_t *inner, double factor)
{
    l->inner = *inner;
    l->factor = factor;
    *ev = (fiv_eval_t){0};
    ev->ctx = l;
    ev->degree = inner->degree;
    ev->is_real = inner->is_real;
    ev->what = inner->what;
    ev->start_points = inner->start_points ? liar_start_points : NULL;
    ev->newton_d = inner->newton_d ? liar_newton_d : NULL;
    ev->prepare = liar_prepare;
    ev->eval_mp = liar_eval_mp;
    ev->lead_lower = liar_lead_lower;
}

/* Whether the true root x (exact in 64 bits) lies in D(c, r): the distance rounded up. */
static int holds(const mpc_t c, const mpfr_t r, const mpc_t x)
{
    mpfr_t d;
    mpfr_init2(d, 64);
    fiv_dist_upper(d, c, x);
    int in = mpfr_cmp(d, r) <= 0;
    mpfr_clear(d);
    return in;
}

/* ---- 1. the tight evaluator of x - 1/3 on data rounded at DATA_BITS ---- */

#define DATA_BITS 24

typedef struct {
    mpfr_t c0;     /* -1/3 rounded to DATA_BITS (the evaluator's data) */
    mpfr_t error;  /* |c0 + 1/3| rounded up: the data's error, exactly what p(z) loses */
} third_t;

static int third_prepare(void *ctx, mpfr_prec_t prec, fiv_err_t *err)
{
    (void)ctx, (void)prec, (void)err;
    return FIV_OK;
}

/* p(z) = z + c0 exactly (at the precision of z and c0 together), p' = 1, err = the data's error. */
static int third_eval_mp(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    const third_t *t = ctx;
    mpc_set_prec(p, mpc_get_prec(z) + DATA_BITS + 64);
    mpc_add_fr(p, z, t->c0, MPC_RNDNN);
    mpc_set_ui(dp, 1, MPC_RNDNN);
    mpfr_set(err, t->error, MPFR_RNDU);
    return FIV_OK;
}

static void third_lead_lower(void *ctx, mpfr_t out)
{
    (void)ctx;
    mpfr_set_ui(out, 1, MPFR_RNDD);
}

/* The liar by factor around x - 1/3, validated at the root of its rounded data; 1 when the disc
 * returned (certified: status ok) holds 1/3. */
static int third_holds(fiv_test_t *t, double factor)
{
    third_t th;
    mpfr_init2(th.c0, DATA_BITS);
    mpfr_init2(th.error, 64);
    mpq_t third, e;
    mpq_inits(third, e, (mpq_ptr)0);
    mpq_set_si(third, -1, 3);
    mpfr_set_q(th.c0, third, MPFR_RNDN);
    mpfr_get_q(e, th.c0);
    mpq_sub(e, e, third);
    mpq_abs(e, e);
    mpfr_set_q(th.error, e, MPFR_RNDU);
    fiv_eval_t inner = {0}, ev;
    inner.ctx = &th;
    inner.degree = 1;
    inner.is_real = 1;
    inner.prepare = third_prepare;
    inner.eval_mp = third_eval_mp;
    inner.lead_lower = third_lead_lower;
    liar_t l;
    liar_init(&ev, &l, &inner, factor);
    mpc_t z, x;
    mpc_init2(z, DATA_BITS);
    mpc_init2(x, 128);
    mpc_set_fr(z, th.c0, MPC_RNDNN);
    mpc_neg(z, z, MPC_RNDNN); /* the root of the rounded data: p computes exactly 0 there */
    mpc_set_ui(x, 0, MPC_RNDNN);
    mpfr_set_q(mpc_realref(x), third, MPFR_RNDN);
    mpc_neg(x, x, MPC_RNDNN);
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = 3;
    o.keep_centres = 1;
    fiv_roots_t r;
    fiv_err_t err;
    int rc = fiv_roots_validate(&r, &ev, &z, 1, 128, &o, &err);
    FIV_CHECK(t, rc == FIV_OK, "x - 1/3, factor %g: validated (%s)", factor, rc ? err.msg : "ok");
    int in = 1;
    if (!rc) {
        FIV_CHECK(t, r.r[0].status == FIV_ROOT_OK, "x - 1/3, factor %g: the disc is claimed certified", factor);
        /* the true root 1/3 to 128 bits, within 2^-128 of it: far inside any disc it is in by more */
        in = holds(r.r[0].z, r.r[0].radius, x);
        fiv_roots_clear(&r);
    }
    mpc_clear(z), mpc_clear(x);
    mpq_clears(third, e, (mpq_ptr)0);
    mpfr_clear(th.c0), mpfr_clear(th.error);
    return in;
}

/* ---- 2. Wilkinson's polynomial with the library's evaluator ---- */

#define W_DEGREE 20

/* Validation through the liar at 64 bits of the exact roots 1..20 with root i moved to i + m 2^-e for
 * m = 1..64 and e = 21, 25, 29 (from 2e-9 to 3e-5: within the noise of the middle roots at 64 bits,
 * where the computed value is mostly rounding), for i = 8..15. *claimed counts the discs certified
 * (ok); returns how many of those miss their true root (the integer nearest the centre). */
static long wilkinson_misses(fiv_test_t *t, double factor, long *claimed)
{
    double complex truth[W_DEGREE];
    for (long k = 0; k < W_DEGREE; k++) truth[k] = (double)(k + 1);
    fiv_cpoly_t p;
    fiv_test_poly_from_roots(&p, truth, W_DEGREE, 128); /* exact: integers below 2^64 */
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_eval_t inner, ev;
    fiv_err_t err;
    long misses = 0;
    *claimed = 0;
    int rc = fiv_fixed_source_init(&fs, &src, &p, "W20");
    if (!rc) rc = fiv_eval_poly_init(&inner, &src, &err);
    FIV_CHECK(t, rc == FIV_OK, "W20: evaluator (%s)", rc ? err.msg : "ok");
    if (rc) return 0;
    liar_t l;
    liar_init(&ev, &l, &inner, factor);
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = 1;
    o.keep_centres = 1;
    mpc_t z[W_DEGREE], x;
    for (long k = 0; k < W_DEGREE; k++) mpc_init2(z[k], 64);
    mpc_init2(x, 64);
    for (long i = 8; i <= 15 && !rc; i++)
        for (long m = 1; m <= 64 && !rc; m++)
            for (long e = 21; e <= 29 && !rc; e += 4) {
                for (long k = 0; k < W_DEGREE; k++) mpc_set_si(z[k], k + 1, MPC_RNDNN);
                mpfr_set_si_2exp(mpc_realref(x), m, -e, MPFR_RNDN);
                mpfr_add_si(mpc_realref(z[i - 1]), mpc_realref(x), i, MPFR_RNDN); /* exact in 64 bits */
                fiv_roots_t r;
                rc = fiv_roots_validate(&r, &ev, z, W_DEGREE, 64, &o, &err);
                FIV_CHECK(t, rc == FIV_OK, "W20, factor %g: validated (%s)", factor, rc ? err.msg : "ok");
                if (rc) break;
                for (long q = 0; q < r.n; q++) {
                    if (r.r[q].status != FIV_ROOT_OK) continue;
                    ++*claimed;
                    long k = lround(mpfr_get_d(mpc_realref(r.r[q].z), MPFR_RNDN));
                    mpc_set_si(x, k < 1 ? 1 : k > W_DEGREE ? W_DEGREE : k, MPC_RNDNN);
                    misses += !holds(r.r[q].z, r.r[q].radius, x);
                }
                fiv_roots_clear(&r);
            }
    for (long k = 0; k < W_DEGREE; k++) mpc_clear(z[k]);
    mpc_clear(x);
    fiv_eval_clear(&inner);
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
    return misses;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "lying_eval");
    /* 1: the bound is the whole certificate; any under-report is caught */
    FIV_CHECK(&t, third_holds(&t, 1), "x - 1/3: the honest bound's disc holds 1/3");
    const double lies[] = {2, 16, 0x1p20};
    for (int q = 0; q < 3; q++)
        FIV_CHECK(&t, !third_holds(&t, lies[q]), "x - 1/3: the bound under-reported by %g is caught (a disc "
                  "claimed certified misses 1/3)", lies[q]);
    /* 2: the library's evaluator, roomy by design: a gross under-report is caught */
    long claimed = 0, misses = wilkinson_misses(&t, 1, &claimed);
    FIV_CHECK(&t, claimed > 0 && misses == 0, "W20 at 64 bits, honest: %ld discs claimed, %ld miss their root",
              claimed, misses);
    misses = wilkinson_misses(&t, 0x1p20, &claimed);
    FIV_CHECK(&t, misses > 0, "W20 at 64 bits, the bound under-reported by 2^20: %ld of %ld discs claimed miss "
              "their root", misses, claimed);
    return fiv_test_end(&t);
}
