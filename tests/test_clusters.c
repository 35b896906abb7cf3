/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Clusters and multiple roots (roots_cluster.c, the engine's judging): for polynomials built from
 * exactly known roots (products taken exactly at a precision that holds them),
 *  - every true root lies in a returned disc, each disc holding as many true roots as its
 *    cluster_size says and, for an ok row, exactly one;
 *  - a k-fold root (k = 2, 4, 5, 20) ends as one cluster of k roots certified to the digits asked,
 *    with complex or real coefficients, beside simple roots, within a bounded precision (the restart
 *    predicts the bits a k-fold root needs, about k d log2 10, instead of doubling to the cap);
 *  - roots merely close (1e-12 and 1e-20 apart, 1e20 + {0, 1, 2}, Mignotte's pair) come out separated
 *    as ok rows, on the real-coefficient path as on the complex one;
 *  - k distinct roots on a ring 1e-25 wide (k = 2, 4, 20) are one k-cluster at 16 digits and k ok
 *    rows at 40; a nest of roots 1 + 10^-4j all ok at 30 digits, and a spiral of pairs nested eight
 *    deep all ok at 60 within a bounded number of Aberth steps.
 * A restart that placed its m-gon off the root's centre, a wrong multiplicity, or a cluster declared
 * final too early breaks one of these. */
#include <math.h>
#include <stdlib.h>

#include "fiv/constants.h"
#include "fiv/eval_poly.h"
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"

#define EXACT_PREC 4096

/* p = lead prod (s - r_i) exactly (EXACT_PREC holds every product of the roots used here). */
static void poly_of(fiv_cpoly_t *p, mpc_t *r, long n)
{
    fiv_cpoly_init(p, n, EXACT_PREC);
    mpc_t t;
    mpc_init2(t, EXACT_PREC);
    for (long k = 0; k <= n; k++) mpc_set_ui(p->c[k], k == 0, MPC_RNDNN);
    for (long i = 0; i < n; i++) /* multiply by (s - r_i) */
        for (long k = i + 1; k >= 0; k--) {
            mpc_mul(t, p->c[k], r[i], MPC_RNDNN);
            mpc_neg(t, t, MPC_RNDNN);
            if (k > 0) mpc_add(t, t, p->c[k - 1], MPC_RNDNN);
            mpc_set(p->c[k], t, MPC_RNDNN);
        }
    p->is_real = 1;
    for (long k = 0; k <= n; k++) p->is_real &= mpfr_zero_p(mpc_imagref(p->c[k])) != 0;
    p->coef_relerr = 0;
    mpc_clear(t);
}

typedef struct {
    long in_disc, bad_count, ok, cluster, uncertified, largest_cluster;
} verdict_t;

/* Every true root in a disc; each disc's count of true roots against its claim. */
static verdict_t judge(const fiv_roots_t *res, mpc_t *r, long n)
{
    verdict_t v = {0, 0, 0, 0, 0, 0};
    mpc_t d;
    mpfr_t a;
    mpc_init2(d, EXACT_PREC + 64);
    mpfr_init2(a, 64);
    char *seen = calloc((size_t)n, 1);
    for (long j = 0; j < res->n; j++) {
        const fiv_root_t *w = &res->r[j];
        long inside = 0;
        for (long i = 0; i < n; i++) {
            mpc_sub(d, r[i], w->z, MPC_RNDNN);
            mpc_abs(a, d, MPFR_RNDD);
            if (mpfr_cmp(a, w->radius) <= 0) {
                inside++;
                if (!seen[i]) seen[i] = 1, v.in_disc++;
            }
        }
        /* a disc holds exactly the roots of its component: as many as cluster_size (the rows of one
         * cluster share the disc, so each sees them all) */
        if (w->status != FIV_ROOT_UNCERTIFIED && inside != w->cluster_size) v.bad_count++;
        v.ok += w->status == FIV_ROOT_OK;
        v.cluster += w->status == FIV_ROOT_CLUSTER;
        v.uncertified += w->status == FIV_ROOT_UNCERTIFIED;
        if (w->status == FIV_ROOT_CLUSTER && w->cluster_size > v.largest_cluster) v.largest_cluster = w->cluster_size;
    }
    free(seen);
    mpc_clear(d);
    mpfr_clear(a);
    return v;
}

static int solve(fiv_roots_t *res, const fiv_cpoly_t *p, long digits)
{
    return fiv_test_solve_poly(res, p, digits, 0);
}

static void set_root(mpc_t z, const char *re, const char *im)
{
    mpc_init2(z, EXACT_PREC);
    mpfr_set_str(mpc_realref(z), re, 10, MPFR_RNDN);
    mpfr_set_str(mpc_imagref(z), im, 10, MPFR_RNDN);
}

/* A k-fold root at c beside three simple roots; real or complex coefficients. */
static void multiple_root(fiv_test_t *t, long k, int real)
{
    long n = k + 3;
    mpc_t *r = malloc(sizeof(mpc_t) * (size_t)n);
    for (long i = 0; i < k; i++) set_root(r[i], real ? "0.5" : "0.3", real ? "0" : "0.7");
    set_root(r[k], "-2", "0");
    set_root(r[k + 1], real ? "1.5" : "1.5", real ? "1" : "0.25");
    set_root(r[k + 2], real ? "1.5" : "-0.75", real ? "-1" : "2");
    fiv_cpoly_t p;
    poly_of(&p, r, n);
    fiv_roots_t res;
    const long digits = 16;
    if (solve(&res, &p, digits) == 0) {
        verdict_t v = judge(&res, r, n);
        FIV_CHECK(t, v.in_disc == n, "%ld-fold (%s): %ld of %ld true roots in a disc", k, real ? "real" : "complex",
                  v.in_disc, n);
        FIV_CHECK(t, v.bad_count == 0, "%ld-fold: %ld discs holding other than their count", k, v.bad_count);
        FIV_CHECK(t, v.uncertified == 0 && v.ok == 3 && v.cluster == k && v.largest_cluster == k,
                  "%ld-fold (%s): %ld ok, %ld cluster (largest %ld), %ld uncertified", k, real ? "real" : "complex",
                  v.ok, v.cluster, v.largest_cluster, v.uncertified);
        long cluster_digits_ok = 1;
        for (long j = 0; j < res.n; j++)
            if (res.r[j].status == FIV_ROOT_CLUSTER && res.r[j].digits < (double)digits) cluster_digits_ok = 0;
        FIV_CHECK(t, cluster_digits_ok, "%ld-fold: the cluster's disc has the digits asked", k);
        /* about k d log2 10 bits make a k-fold root's disc that small; the restart predicts them: at
         * most a factor 3 above (doubling to the 4096-bit cap would exceed it for k = 20) */
        double need = (double)k * (double)digits * FIV_LOG2_10 + 128;
        FIV_CHECK(t, (double)res.prec_max <= 3 * need, "%ld-fold: %ld bits used, about %.0f needed", k,
                  (long)res.prec_max, need);
        fiv_roots_clear(&res);
    } else {
        FIV_CHECK(t, 0, "%ld-fold: solve failed", k);
    }
    fiv_cpoly_clear(&p);
    for (long i = 0; i < n; i++) mpc_clear(r[i]);
    free(r);
}

/* Distinct roots apart by less than the digits asked (1e-20 relative at 16 digits) or by more (1e-12)
 * are separated into ok rows, real coefficients or not (issue 15: the real path separates what the
 * complex path can); also at 4 more digits than their separation. */
static void expect(fiv_test_t *t, const char *what, mpc_t *r, long n, long digits, long ok);
static void close_roots(fiv_test_t *t, const char *what, const char *const *re, const char *const *im, long n,
                        long apart_digits)
{
    mpc_t *r = malloc(sizeof(mpc_t) * (size_t)n);
    for (long i = 0; i < n; i++) set_root(r[i], re[i], im[i]);
    expect(t, what, r, n, 16, n);
    if (apart_digits >= 16) expect(t, what, r, n, apart_digits + 4, n);
    for (long i = 0; i < n; i++) mpc_clear(r[i]);
    free(r);
}

/* The verdict on n known roots solved to `digits`: every root in a disc with its count right, none
 * uncertified, `ok` ok rows (-1: any number, the rest in clusters), cluster discs with the digits
 * asked. */
static void expect(fiv_test_t *t, const char *what, mpc_t *r, long n, long digits, long ok)
{
    fiv_cpoly_t p;
    poly_of(&p, r, n);
    fiv_roots_t res;
    if (solve(&res, &p, digits) == 0) {
        verdict_t v = judge(&res, r, n);
        FIV_CHECK(t, v.in_disc == n && v.bad_count == 0, "%s at %ld digits: %ld of %ld in discs, %ld bad counts", what,
                  digits, v.in_disc, n, v.bad_count);
        FIV_CHECK(t, v.uncertified == 0 && (ok < 0 || v.ok == ok),
                  "%s at %ld digits: %ld ok (want %ld), %ld in clusters, %ld uncertified", what, digits, v.ok, ok,
                  v.cluster, v.uncertified);
        long short_cluster = 0;
        for (long j = 0; j < res.n; j++)
            short_cluster += res.r[j].status == FIV_ROOT_CLUSTER && res.r[j].digits < (double)digits;
        FIV_CHECK(t, short_cluster == 0, "%s at %ld digits: %ld cluster rows short of the digits", what, digits,
                  short_cluster);
        fiv_roots_clear(&res);
    } else {
        FIV_CHECK(t, 0, "%s: solve failed", what);
    }
    fiv_cpoly_clear(&p);
}

/* k distinct roots on a ring of radius 1e-25 around c, beside three simple roots: at 16 digits
 * certified, as a k-cluster (they agree to 25 digits) or separated; at 40 digits k ok rows, which
 * takes a restart that sees the ring's structure (from outside it looks k-fold; an m-gon inside the
 * ring converges to nothing).
 * Real coefficients: the ring symmetric about the real axis. */
static void ring(fiv_test_t *t, long k, int real)
{
    long n = k + 3;
    mpc_t *r = malloc(sizeof(mpc_t) * (size_t)n);
    mpfr_t eps, th;
    mpfr_inits2(EXACT_PREC, eps, th, (mpfr_ptr)0);
    mpfr_set_str(eps, "1e-25", 10, MPFR_RNDN);
    for (long j = 0; j < k; j++) {
        set_root(r[j], real ? "0.5" : "0.3", real ? "0" : "0.7");
        long q = real && j >= k / 2 ? k - 1 - j : j; /* the mirror image of the first half */
        mpfr_const_pi(th, MPFR_RNDN);
        mpfr_mul_d(th, th, 2.0 * ((double)q + 0.5) / (double)k + (real ? 0 : 0.03), MPFR_RNDN);
        mpfr_t c, sn;
        mpfr_inits2(EXACT_PREC, c, sn, (mpfr_ptr)0);
        mpfr_sin_cos(sn, c, th, MPFR_RNDN);
        mpfr_mul(c, c, eps, MPFR_RNDN);
        mpfr_mul(sn, sn, eps, MPFR_RNDN);
        if (real && j >= k / 2) mpfr_neg(sn, sn, MPFR_RNDN);
        mpfr_add(mpc_realref(r[j]), mpc_realref(r[j]), c, MPFR_RNDN);
        mpfr_add(mpc_imagref(r[j]), mpc_imagref(r[j]), sn, MPFR_RNDN);
        mpfr_clears(c, sn, (mpfr_ptr)0);
    }
    set_root(r[k], "-2", "0");
    set_root(r[k + 1], "1.5", real ? "1" : "0.25");
    set_root(r[k + 2], real ? "1.5" : "-0.75", real ? "-1" : "2");
    char what[64];
    snprintf(what, sizeof what, "ring of %ld (%s)", k, real ? "real" : "complex");
    expect(t, what, r, n, 16, -1);
    expect(t, what, r, n, 40, n);
    mpfr_clears(eps, th, (mpfr_ptr)0);
    for (long i = 0; i < n; i++) mpc_clear(r[i]);
    free(r);
}

/* A nest: real roots 1 + 10^-4j (j = 1..6) beside 2 and -1, each scale inside the last (spiral20's
 * shape): at 30 digits every one ok, one restart per scale; at 16 digits certified (1 + 1e-20 and
 * 1 + 1e-24 as a 2-cluster or apart). */
static void nest(fiv_test_t *t)
{
    static const char *const re[] = {"1.0001", "1.00000001", "1.000000000001", "1.0000000000000001",
                                     "1.00000000000000000001", "1.000000000000000000000001", "2", "-1"};
    long n = 8;
    mpc_t r[8];
    for (long i = 0; i < n; i++) set_root(r[i], re[i], "0");
    expect(t, "nest 1 + 10^-4j", r, n, 30, n);
    expect(t, "nest 1 + 10^-4j", r, n, 16, -1);
    for (long i = 0; i < n; i++) mpc_clear(r[i]);
}

/* spiral20's shape, complex: pairs 2 10^-(6l+3) apart, each pair's centre 10^-6l inside the last
 * (l = 1..8), beside 2 and -1 + i. From outside it looks 16-fold; each scale breaks the law in turn.
 * At 60 digits every root ok, within a bounded number of Aberth steps: a restart that places the
 * whole nest at once, a ring at each scale, took 2642 (all stages, double ones included), where one
 * m-gon just outside the structure, the sweeps left to find each scale, took 3980. */
static void spiral_nest(fiv_test_t *t)
{
    long n = 18;
    mpc_t r[18], c, u;
    mpc_init2(c, EXACT_PREC);
    mpc_init2(u, EXACT_PREC);
    mpc_set_d_d(c, 0.5, 0.25, MPC_RNDNN);
    for (long l = 1; l <= 8; l++) {
        mpc_set_ui_ui(u, 1, 1, MPC_RNDNN); /* the centre moves by (1 + i) 10^-5l */
        mpfr_t e;
        mpfr_init2(e, EXACT_PREC);
        mpfr_ui_pow_ui(e, 10, (unsigned long)(6 * l), MPFR_RNDN);
        mpc_div_fr(u, u, e, MPC_RNDNN);
        mpc_add(c, c, u, MPC_RNDNN);
        mpfr_ui_pow_ui(e, 10, (unsigned long)(6 * l + 3), MPFR_RNDN);
        for (int sgn = 0; sgn < 2; sgn++) { /* the pair: c +- 10^-(5l+2) e^(i l) */
            mpc_t *z = &r[2 * (l - 1) + sgn];
            mpc_init2(*z, EXACT_PREC);
            mpc_set_d_d(*z, cos((double)l), sin((double)l), MPC_RNDNN);
            mpc_div_fr(*z, *z, e, MPC_RNDNN);
            if (sgn) mpc_neg(*z, *z, MPC_RNDNN);
            mpc_add(*z, *z, c, MPC_RNDNN);
        }
        mpfr_clear(e);
    }
    set_root(r[16], "2", "0");
    set_root(r[17], "-1", "1");
    fiv_cpoly_t p;
    poly_of(&p, r, n);
    fiv_roots_t res;
    if (solve(&res, &p, 60) == 0) {
        verdict_t v = judge(&res, r, n);
        FIV_CHECK(t, v.in_disc == n && v.bad_count == 0 && v.ok == n,
                  "spiral nest at 60 digits: %ld of %ld in discs, %ld bad counts, %ld ok", v.in_disc, n, v.bad_count,
                  v.ok);
        FIV_CHECK(t, res.iterations < 3400, "spiral nest at 60 digits: %ld Aberth steps (want < 3400)", res.iterations);
        fiv_roots_clear(&res);
    } else {
        FIV_CHECK(t, 0, "spiral nest: solve failed");
    }
    fiv_cpoly_clear(&p);
    for (long i = 0; i < n; i++) mpc_clear(r[i]);
    mpc_clear(c);
    mpc_clear(u);
}

/* Mignotte's x^30 - 2 (100 x - 1)^2: two real roots within 1e-30 of each other near 0.01; the truth
 * from a 120-digit solve of the same polynomial (separated there), every reference root in a disc of
 * the 16-digit solve and every disc holding its count of them. */
static void mignotte_pair(fiv_test_t *t)
{
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, 30, 256);
    for (long k = 0; k <= 30; k++) mpc_set_ui(p.c[k], 0, MPC_RNDNN);
    mpc_set_si(p.c[0], -2, MPC_RNDNN);
    mpc_set_si(p.c[1], 400, MPC_RNDNN);
    mpc_set_si(p.c[2], -20000, MPC_RNDNN);
    mpc_set_si(p.c[30], 1, MPC_RNDNN);
    p.is_real = 1;
    p.coef_relerr = 0;
    fiv_roots_t ref, res;
    if (solve(&ref, &p, 120) == 0 && solve(&res, &p, 16) == 0) {
        long separated = 0;
        for (long j = 0; j < ref.n; j++) separated += ref.r[j].status == FIV_ROOT_OK;
        FIV_CHECK(t, separated == 30, "Mignotte: the 120-digit reference separates every root (%ld ok)", separated);
        mpc_t *r = malloc(sizeof(mpc_t) * 30);
        for (long j = 0; j < 30; j++) {
            mpc_init2(r[j], EXACT_PREC);
            mpc_set(r[j], ref.r[j].z, MPC_RNDNN);
        }
        verdict_t v = judge(&res, r, 30);
        /* the reference's own radius (1e-120 relative) is far below the 16-digit discs: their centres
         * stand for the truth */
        FIV_CHECK(t, v.in_disc == 30 && v.bad_count == 0, "Mignotte: %ld of 30 in discs, %ld bad counts", v.in_disc,
                  v.bad_count);
        FIV_CHECK(t, v.uncertified == 0, "Mignotte: %ld uncertified", v.uncertified);
        for (long j = 0; j < 30; j++) mpc_clear(r[j]);
        free(r);
        fiv_roots_clear(&ref);
        fiv_roots_clear(&res);
    } else {
        FIV_CHECK(t, 0, "Mignotte: solve failed");
    }
    fiv_cpoly_clear(&p);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_clusters");
    static const long ks[] = {2, 4, 5, 20};
    for (size_t q = 0; q < sizeof ks / sizeof *ks; q++) {
        multiple_root(&t, ks[q], 1);
        multiple_root(&t, ks[q], 0);
    }
    static const char *const re12[] = {"1", "1.000000000001", "1.000000000002", "2"}, *im0[] = {"0", "0", "0", "0"};
    close_roots(&t, "1, 1 + 1e-12, 1 + 2e-12, 2 (real)", re12, im0, 4, 12);
    static const char *const re20[] = {"1", "1.00000000000000000001", "3"};
    close_roots(&t, "1 and 1 + 1e-20 (real)", re20, im0, 3, 20);
    static const char *const big[] = {"100000000000000000000", "100000000000000000001", "100000000000000000002"};
    close_roots(&t, "1e20 + {0, 1, 2} (real)", big, im0, 3, 20);
    static const char *const cre[] = {"1", "1", "2"}, *cim[] = {"1", "1.000000000001", "0.5"};
    close_roots(&t, "1 + i, 1 + (1 + 1e-12) i (complex)", cre, cim, 3, 12);
    mignotte_pair(&t);
    static const long rings[] = {2, 4, 20};
    for (size_t q = 0; q < sizeof rings / sizeof *rings; q++) {
        ring(&t, rings[q], 0);
        ring(&t, rings[q], 1);
    }
    nest(&t);
    spiral_nest(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
