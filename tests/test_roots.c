/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of the Aberth engine with the coefficient evaluator (roots.h, eval_poly.h). */
#include <math.h>
#include <stdlib.h>

#include "fiv/eval_poly.h" /* before bounds.h: complex.h ahead of mpc.h */
#include "fiv/bounds.h"
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"

typedef struct {
    long found_in_disc;   /* true roots inside some returned disc, each disc used at most its count */
    long ok, cluster, uncertified;
    double worst_rel;     /* max relative distance true root - its disc centre */
} check_t;

/* Every true root must lie in a returned disc (matching a disc to at most cluster_size roots). */
static check_t check_roots(const fiv_roots_t *res, const double complex *truth, long n)
{
    check_t c = {0, 0, 0, 0, 0};
    long *used = calloc((size_t)res->n, sizeof(long));
    mpc_t z;
    mpfr_t d, rel;
    mpc_init2(z, 64);
    mpfr_inits2(64, d, rel, (mpfr_ptr)0);
    for (long i = 0; i < n; i++) {
        mpc_set_dc(z, truth[i], MPC_RNDNN);
        long best = -1;
        double bestd = INFINITY;
        for (long j = 0; j < res->n; j++) {
            if (used[j] >= res->r[j].cluster_size) continue;
            fiv_dist_upper(d, res->r[j].z, z); /* rounded up: "inside" is then rigorous */
            if (mpfr_cmp(d, res->r[j].radius) <= 0 && mpfr_get_d(d, MPFR_RNDN) <= bestd) {
                best = j;
                bestd = mpfr_get_d(d, MPFR_RNDN);
            }
        }
        if (best >= 0) {
            used[best]++;
            c.found_in_disc++;
            double r = bestd / cabs(truth[i]);
            if (r > c.worst_rel) c.worst_rel = r;
        }
    }
    for (long j = 0; j < res->n; j++) {
        c.ok += res->r[j].status == FIV_ROOT_OK;
        c.cluster += res->r[j].status == FIV_ROOT_CLUSTER;
        c.uncertified += res->r[j].status == FIV_ROOT_UNCERTIFIED;
    }
    mpc_clear(z);
    mpfr_clears(d, rel, (mpfr_ptr)0);
    free(used);
    return c;
}

static int solve_opts(fiv_roots_t *res, const fiv_cpoly_t *p, const fiv_roots_opts_t *o)
{
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, p, "test polynomial");
    fiv_eval_t ev;
    fiv_err_t err;
    int rc = fiv_eval_poly_init(&ev, &src, &err);
    if (!rc) {
        rc = fiv_roots_find(res, &ev, o, &err);
        fiv_eval_clear(&ev);
    }
    if (rc) fprintf(stderr, "solve: %s\n", err.msg);
    fiv_fixed_source_clear(&fs);
    return rc;
}

static int solve(fiv_roots_t *res, const fiv_cpoly_t *p, long digits)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    return solve_opts(res, p, &o);
}

/* Property: for random known roots (conjugate pairs and real roots, moduli from 1e-100 to 1e100,
 * some in tight clusters), every true root lies in a returned disc and the discs meet the digits. */
static void random_known_roots(fiv_test_t *t)
{
    for (int trial = 0; trial < 40; trial++) {
        long n = fiv_test_int(t, 1, 24);
        double complex *r = malloc(sizeof(double complex) * (size_t)n);
        double span = trial < 20 ? 1e3 : 1e100;
        long i = 0;
        while (i < n) {
            double mod = fiv_test_loguniform(t, 1 / span, span), th = fiv_test_uniform(t, 0.1, 3.0);
            int kind = (int)fiv_test_int(t, 0, 3);
            if (kind == 0 || i == n - 1) r[i++] = mod * (fiv_test_uniform(t, 0, 1) < 0.5 ? -1 : 1);
            else {
                r[i++] = mod * (cos(th) + I * sin(th));
                r[i] = conj(r[i - 1]);
                i++;
                if (kind == 3 && i + 2 <= n) { /* a close pair: 1e-8 relative apart */
                    r[i] = r[i - 2] * (1 + 1e-8);
                    r[i + 1] = conj(r[i]);
                    i += 2;
                }
            }
        }
        fiv_cpoly_t p;
        /* exact: every product of n double roots spanning 2^+-333 fits in (53 + 700) n bits */
        fiv_test_poly_from_roots(&p, r, n, (mpfr_prec_t)(753 * n + 128));
        fiv_roots_t res;
        if (solve(&res, &p, 16) == 0) {
            check_t c = check_roots(&res, r, n);
            FIV_CHECK(t, c.found_in_disc == n, "trial %d n=%ld: %ld of %ld true roots in their discs", trial, n,
                      c.found_in_disc, n);
            FIV_CHECK(t, c.ok == n, "trial %d n=%ld: %ld ok %ld cluster %ld uncertified", trial, n, c.ok,
                      c.cluster, c.uncertified);
            FIV_CHECK(t, c.worst_rel < 1e-15, "trial %d: worst relative error %.3e", trial, c.worst_rel);
            /* conjugate symmetry: a real polynomial's computed roots, conjugated, are roots again */
            long real_marked = 0;
            for (long j = 0; j < res.n; j++) real_marked += res.r[j].is_real;
            long real_true = 0;
            for (long j = 0; j < n; j++) real_true += cimag(r[j]) == 0;
            FIV_CHECK(t, real_marked == real_true, "trial %d: %ld roots certified real, %ld are", trial,
                      real_marked, real_true);
            /* pairs are solved once: each root above the axis has its exact conjugate in the output, but for
             * approximations too close to pair unambiguously after the double stage (the close pairs
             * made here), which are then solved separately: at most the two of one close pair */
            long unpaired = 0;
            for (long j = 0; j < res.n; j++) {
                if (mpfr_sgn(mpc_imagref(res.r[j].z)) <= 0) continue;
                int found = 0;
                for (long k = 0; k < res.n && !found; k++)
                    found = mpfr_equal_p(mpc_realref(res.r[k].z), mpc_realref(res.r[j].z)) &&
                            mpfr_cmpabs(mpc_imagref(res.r[k].z), mpc_imagref(res.r[j].z)) == 0 &&
                            mpfr_sgn(mpc_imagref(res.r[k].z)) < 0;
                unpaired += !found;
            }
            FIV_CHECK(t, unpaired <= 2, "trial %d: %ld roots without their exact conjugate", trial, unpaired);
            fiv_roots_clear(&res);
        }
        fiv_cpoly_clear(&p);
        free(r);
    }
}

/* Property: a root of multiplicity k ends as one cluster of k roots whose disc holds the root, and
 * the solver terminates (no endless loop); simple roots beside it stay ok. */
static void multiple_root(fiv_test_t *t)
{
    long ks[] = {2, 3, 5, 8, 20};
    for (int q = 0; q < 5; q++) {
        long k = ks[q], n = k + 3;
        double complex *r = malloc(sizeof(double complex) * (size_t)n);
        for (long i = 0; i < k; i++) r[i] = 1.5;
        r[k] = -2;
        r[k + 1] = 0.5 + 3 * I;
        r[k + 2] = 0.5 - 3 * I;
        fiv_cpoly_t p;
        fiv_test_poly_from_roots(&p, r, n, 2048);
        fiv_roots_t res;
        if (solve(&res, &p, 16) == 0) {
            check_t c = check_roots(&res, r, n);
            FIV_CHECK(t, c.found_in_disc == n, "multiplicity %ld: %ld of %ld in discs", k, c.found_in_disc, n);
            FIV_CHECK(t, c.cluster == k && c.ok == 3, "multiplicity %ld: %ld cluster, %ld ok", k, c.cluster, c.ok);
            fiv_roots_clear(&res);
        }
        fiv_cpoly_clear(&p);
        free(r);
    }
}

/* Sets p from decimal coefficients (ascending). */
static void poly_from_text(fiv_cpoly_t *p, const char *const *c, long n, mpfr_prec_t prec)
{
    fiv_cpoly_init(p, n, prec);
    for (long k = 0; k <= n; k++) mpc_set_str(p->c[k], c[k], 10, MPC_RNDNN);
}

/* The polynomials MPSolve 3.2.1 fails on (issue 3): a cubic with coefficients 1e-295 .. 1e185 whose real
 * root is near -2.05e480, and a quadratic with roots near 8.8e301 and -3.2e-567. Each must come out
 * certified, real where real, and agree with an independent closed-form value. */
static void mpsolve_failures(fiv_test_t *t)
{
    const char *cubic[] = {"7.925965171636945e+112", "-1.6583144507216154e-264", "6.734565977709723e+185",
                           "3.2842919874852823e-295"};
    const char *quad[] = {"9.143252377413755e-293", "2.8756624916409617e+274", "-3.276309880154409e-28"};
    fiv_cpoly_t p;
    fiv_roots_t res;
    poly_from_text(&p, cubic, 3, 64); /* the decimals rounded to 64 bits are the polynomial tested */
    if (solve(&res, &p, 16) == 0) {
        long ok = 0, real = 0;
        for (long i = 0; i < res.n; i++) ok += res.r[i].status == FIV_ROOT_OK, real += res.r[i].is_real;
        FIV_CHECK(t, ok == 3 && real == 1, "cubic: %ld ok, %ld real", ok, real);
        /* the real root is about -c2/c3 (the other two are tiny against it) */
        mpfr_t ref, d;
        mpfr_inits2(256, ref, d, (mpfr_ptr)0);
        mpfr_div(ref, mpc_realref(p.c[2]), mpc_realref(p.c[3]), MPFR_RNDN);
        mpfr_neg(ref, ref, MPFR_RNDN);
        int found = 0;
        for (long i = 0; i < res.n; i++) {
            if (!res.r[i].is_real) continue;
            mpfr_sub(d, mpc_realref(res.r[i].z), ref, MPFR_RNDN);
            mpfr_div(d, d, ref, MPFR_RNDN);
            found = fabs(mpfr_get_d(d, MPFR_RNDN)) < 1e-15 && mpfr_get_exp(ref) > 1590;
        }
        FIV_CHECK(t, found, "cubic: real root near -2.05e480 %s", "not found");
        mpfr_clears(ref, d, (mpfr_ptr)0);
        fiv_roots_clear(&res);
    }
    fiv_cpoly_clear(&p);
    poly_from_text(&p, quad, 2, 64);
    if (solve(&res, &p, 16) == 0) {
        /* closed form at 512 bits: z = (-b -+ sqrt(b^2 - 4ac)) / 2a, small one as 2c / (-b - sqrt) */
        mpfr_t a, b, c, disc, big, small, d;
        mpfr_inits2(512, a, b, c, disc, big, small, d, (mpfr_ptr)0);
        mpfr_set(a, mpc_realref(p.c[2]), MPFR_RNDN);
        mpfr_set(b, mpc_realref(p.c[1]), MPFR_RNDN);
        mpfr_set(c, mpc_realref(p.c[0]), MPFR_RNDN);
        mpfr_sqr(disc, b, MPFR_RNDN);
        mpfr_mul(d, a, c, MPFR_RNDN);
        mpfr_mul_2ui(d, d, 2, MPFR_RNDN);
        mpfr_sub(disc, disc, d, MPFR_RNDN);
        mpfr_sqrt(disc, disc, MPFR_RNDN);
        mpfr_add(d, b, disc, MPFR_RNDN);
        mpfr_neg(d, d, MPFR_RNDN);            /* q = -(b + sqrt) (b > 0) */
        mpfr_div(big, d, a, MPFR_RNDN);
        mpfr_mul(a, a, a, MPFR_RNDN);         /* reuse: small = 2c / q */
        mpfr_mul_2ui(c, c, 1, MPFR_RNDN);
        mpfr_div(small, c, d, MPFR_RNDN);
        mpfr_mul_2ui(big, big, 1, MPFR_RNDN);
        mpfr_div_2ui(big, big, 2, MPFR_RNDN); /* big = q / a */
        mpfr_div_2ui(small, small, 0, MPFR_RNDN);
        long good = 0;
        for (long i = 0; i < res.n; i++) {
            const mpfr_t *ref = mpfr_cmpabs_ui(mpc_realref(res.r[i].z), 1) > 0 ? &big : &small;
            mpfr_sub(d, mpc_realref(res.r[i].z), *ref, MPFR_RNDN);
            mpfr_div(d, d, *ref, MPFR_RNDN);
            good += res.r[i].status == FIV_ROOT_OK && res.r[i].is_real && fabs(mpfr_get_d(d, MPFR_RNDN)) < 1e-15;
        }
        FIV_CHECK(t, good == 2, "quadratic: %ld of 2 roots ok, real and right", good);
        mpfr_clears(a, b, c, disc, big, small, d, (mpfr_ptr)0);
        fiv_roots_clear(&res);
    }
    fiv_cpoly_clear(&p);
}

/* Property: c_0 = ... = c_{z-1} = 0 gives z roots exactly 0 with radius 0, reported as any multiple root
 * is (status cluster, cluster_size z on each of the z rows); degree 1 and 2 exact. */
static void zero_roots_and_low_degree(fiv_test_t *t)
{
    double complex r[6] = {0, 0, 0, 2, -3, 0.25};
    fiv_cpoly_t p;
    fiv_test_poly_from_roots(&p, r, 6, 512);
    fiv_roots_t res;
    if (solve(&res, &p, 30) == 0) {
        long zeros = 0;
        for (long i = 0; i < res.n; i++)
            zeros += mpc_cmp_si_si(res.r[i].z, 0, 0) == 0 && mpfr_zero_p(res.r[i].radius) &&
                     res.r[i].status == FIV_ROOT_CLUSTER && res.r[i].cluster_size == 3;
        check_t c = check_roots(&res, r, 6);
        FIV_CHECK(t, zeros == 3 && c.found_in_disc == 6 && c.ok == 3 && c.cluster == 3,
                  "zero roots: %ld exact zeros reported as a cluster of 3; %ld ok", zeros, c.ok);
        fiv_roots_clear(&res);
    }
    fiv_cpoly_clear(&p);
    for (long n = 1; n <= 2; n++) {
        double complex q[2] = {-0.1, 7e5};
        fiv_test_poly_from_roots(&p, q, n, 512);
        if (solve(&res, &p, 40) == 0) {
            check_t c = check_roots(&res, q, n);
            FIV_CHECK(t, c.found_in_disc == n && c.ok == n, "degree %ld: %ld ok", n, c.ok);
            fiv_roots_clear(&res);
        }
        fiv_cpoly_clear(&p);
    }
}

/* Property: caps end the work, never loop, and what they leave is honest. With one Aberth sweep per
 * level and a 128-bit precision cap, Wilkinson's 20 and a multiplicity-6 root beside simple ones come
 * back promptly; every root is ok, cluster or uncertified, each ok disc holds a true root and meets
 * the digits, and some roots end short of them, uncertified or as a cluster without the digits (the caps
 * did bite, and say so). */
static void caps_end_uncertified(fiv_test_t *t)
{
    double complex w[20], m[9];
    for (long i = 0; i < 20; i++) w[i] = (double)(i + 1);
    for (long i = 0; i < 6; i++) m[i] = -0.75;
    m[6] = 2, m[7] = 1 + 2 * I, m[8] = 1 - 2 * I;
    const double complex *sets[2] = {w, m};
    long sizes[2] = {20, 9};
    for (int q = 0; q < 2; q++) {
        fiv_cpoly_t p;
        fiv_test_poly_from_roots(&p, sets[q], sizes[q], 2048);
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        o.digits = 30;
        o.max_iter = 1;
        o.max_prec = 128;
        fiv_roots_t res;
        if (solve_opts(&res, &p, &o) == 0) {
            check_t c = check_roots(&res, sets[q], sizes[q]);
            long bad_ok = 0, unmet = 0;
            for (long i = 0; i < res.n; i++) {
                bad_ok += res.r[i].status == FIV_ROOT_OK && res.r[i].digits < 30;
                /* what fiv roots exits 1 for: uncertified, or a cluster short of the digits */
                unmet += res.r[i].status == FIV_ROOT_UNCERTIFIED ||
                         (res.r[i].status == FIV_ROOT_CLUSTER && res.r[i].digits < 30);
            }
            FIV_CHECK(t, c.found_in_disc == sizes[q], "caps, set %d: %ld of %ld true roots in discs", q, c.found_in_disc,
                      sizes[q]);
            FIV_CHECK(t, bad_ok == 0 && c.ok + c.cluster + c.uncertified == sizes[q],
                      "caps, set %d: %ld ok without the digits", q, bad_ok);
            FIV_CHECK(t, unmet > 0, "caps, set %d: the caps left every root with its digits (%ld ok, %ld cluster)", q,
                      c.ok, c.cluster);
            fiv_roots_clear(&res);
        }
        fiv_cpoly_clear(&p);
    }
}

/* Property: the double stage is as accurate as double coefficients allow: on Table 1's p_E1 (both
 * directions, degree 65, condition numbers up to 1e15) and p_D, every double root is within 16 kappa
 * 2^-53 of the certified one (kappa: the certified root's coefficient condition number). Where the
 * double iteration stops inside a pseudo-zero set it can be 4 (n + 2) kappa 2^-53 away (51 kappa u on
 * E1 clockwise before the compensated polish). */
static void double_as_accurate_as_double_data(fiv_test_t *t)
{
    static const struct { const char *mu, *kn, *eps; fiv_func_t f; } cases[] = {
        {"0.5", "2e6", "10", FIV_FUNC_E1}, {"-0.5", "2e6", "10", FIV_FUNC_E1}, {"0.5", "2e6", "10", FIV_FUNC_D}};
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        fiv_model_t m;
        fiv_test_table1_model(&m, cases[c].mu, cases[c].kn, cases[c].eps, "0.005");
        fiv_roots_t ref, dbl;
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        o.digits = 30;
        int rc = fiv_test_solve_model(&ref, &m, cases[c].f, &o);
        o.digits = 16;
        o.double_only = 1;
        if (!rc && (rc = fiv_test_solve_model(&dbl, &m, cases[c].f, &o))) fiv_roots_clear(&ref);
        FIV_CHECK(t, rc == 0, "case %zu: both solves", c);
        if (rc == 0) {
            double worst = 0;
            char *used = calloc((size_t)dbl.n, 1);
            for (long i = 0; i < ref.n; i++) { /* nearest unused double root */
                double complex r = mpc_get_dc(ref.r[i].z, MPC_RNDNN);
                long best = -1;
                double bd = INFINITY;
                for (long j = 0; j < dbl.n; j++) {
                    double d = cabs(mpc_get_dc(dbl.r[j].approx, MPC_RNDNN) - r);
                    if (!used[j] && d < bd) bd = d, best = j;
                }
                if (best >= 0) used[best] = 1;
                double ku = bd / (cabs(r) * ref.r[i].cond * 0x1p-53);
                if (ku > worst) worst = ku;
            }
            FIV_CHECK(t, worst <= 16, "case %zu (%s, mu %s): a double root %.3g kappa 2^-53 from the certified one", c,
                      fiv_func_name(cases[c].f), cases[c].mu, worst);
            free(used);
            fiv_roots_clear(&ref);
            fiv_roots_clear(&dbl);
        }
        fiv_model_clear(&m);
    }
}

/* Property: from the caller's approximations (continuation) the engine finds every root whatever they
 * are: close to the roots (root i then continues start i), with pairs of them coincident (a previous
 * result's cluster rows share one centre), or all at one point (Aberth's correction is singular where
 * start points meet: seen failing with every root uncertified before they were moved apart). */
static void caller_start_points(fiv_test_t *t)
{
    for (int trial = 0; trial < 12; trial++) {
        long n = 2 * fiv_test_int(t, 4, 15);
        double complex *r = malloc(sizeof(double complex) * (size_t)n);
        for (long i = 0; i < n; i += 2) {
            double mod = fiv_test_loguniform(t, 1e-3, 1e3), th = fiv_test_uniform(t, 0.1, 3.0);
            r[i] = mod * (cos(th) + I * sin(th));
            r[i + 1] = conj(r[i]);
        }
        fiv_cpoly_t p; /* exact: n double roots make products of at most 53 n bits */
        fiv_test_poly_from_roots(&p, r, n, 53 * n + 64);
        mpc_t *st = malloc(sizeof(mpc_t) * (size_t)n);
        for (long i = 0; i < n; i++) mpc_init2(st[i], 53);
        for (int kind = 0; kind < 3; kind++) {
            for (long i = 0; i < n; i++) {
                double complex z = kind == 0 ? r[i] * (1 + 1e-6 * (double)(i % 3 + 1))
                                 : kind == 1 ? r[i & ~1L]
                                             : 0.5;
                mpc_set_dc(st[i], z, MPC_RNDNN);
            }
            fiv_roots_opts_t o;
            fiv_roots_opts_default(&o);
            o.digits = 16;
            o.start = st;
            o.start_n = n;
            fiv_roots_t res;
            static const char *const what[] = {"near the roots", "in coincident pairs", "all at 0.5"};
            if (solve_opts(&res, &p, &o) != 0) {
                FIV_CHECK(t, 0, "start %s: solve failed", what[kind]);
                continue;
            }
            check_t c = check_roots(&res, r, n);
            FIV_CHECK(t, c.found_in_disc == n && c.ok == n, "start %s (n %ld): %ld of %ld in discs, %ld ok",
                      what[kind], n, c.found_in_disc, n, c.ok);
            if (kind == 0) {
                long kept = 0;
                for (long i = 0; i < n; i++)
                    kept += cabs(mpc_get_dc(res.r[i].z, MPC_RNDNN) - r[i]) <= 1e-4 * cabs(r[i]);
                FIV_CHECK(t, kept == n, "start near the roots: %ld of %ld roots continue their start point", kept, n);
            }
            fiv_roots_clear(&res);
        }
        for (long i = 0; i < n; i++) mpc_clear(st[i]);
        free(st);
        fiv_cpoly_clear(&p);
        free(r);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_roots");
    random_known_roots(&t);
    multiple_root(&t);
    mpsolve_failures(&t);
    zero_roots_and_low_degree(&t);
    caps_end_uncertified(&t);
    double_as_accurate_as_double_data(&t);
    caller_start_points(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
