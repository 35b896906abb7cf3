/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The secular form and its restarts (roots_secular_eval.c, roots_secular.c).
 * 1. The secular evaluator's Newton ratio is p / p': for p = prod (s - k), k = 1..8, with weights
 *    from the known roots at nodes off the roots, at points between them and at a node itself (the
 *    pole the evaluator takes apart).
 * 2. Restarts from noise: Wilkinson's polynomial of degree 40 from its exact integer coefficients
 *    (condition numbers up to about 1e27, beyond double), started 1e-3 away from every root, ends
 *    with every approximation within 1e-12 of its root, in at most the restarts allowed; so does
 *    prod ((s - k)^2 + 1), k = 1..20, with nodes held in conjugate pairs (p there not evaluated but
 *    conjugated). A wrong weight or ratio leaves the roots where the noise put them.
 * 3. The same restarts in 1 and in 2 threads give bit-identical approximations (degree 64).
 * 4. Each polynomial solved by the engine from its own start points: every root ok to 16 digits and
 *    every true root inside its disc.
 * 5. The restarts in a cluster's own frame (below). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "roots_state.h"
#include "fiv/eval_poly.h"
#include "fiv/sources.h"
#include "testutil.h"

static double complex ratio_direct(double complex x, long n)
{
    double complex sum = 0;
    for (long k = 1; k <= n; k++) sum += 1 / (x - (double)k);
    return 1 / sum;
}

static void check_ratio(fiv_test_t *t)
{
    enum { N = 8 };
    double complex b[N], L[N];
    for (long j = 0; j < N; j++) b[j] = (double)(j + 1) + 0.05 * cexp(I * (0.3 + (double)j));
    for (long j = 0; j < N; j++) {
        double complex num = 1, den = 1;
        for (long k = 0; k < N; k++) {
            num *= b[j] - (double)(k + 1);
            if (k != j) den *= b[j] - b[k];
        }
        L[j] = num / den;
    }
    fiv_secular_t sc = {N, b, L, NULL};
    fiv_eval_t ev;
    fiv_eval_secular_init(&ev, &sc);
    double worst = 0;
    double complex pts[] = {0.5 + 0.2 * I, 2.7 - 0.4 * I, 4.1, 6.6 + 1.5 * I, 9.3 - 0.1 * I, b[3], b[6]};
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        double complex r;
        int noise;
        int rc = ev.newton_d(ev.ctx, pts[i], &r, &noise);
        double complex want = ratio_direct(pts[i], N);
        double e = rc ? INFINITY : cabs(r - want) / cabs(want);
        if (e > worst) worst = e;
    }
    FIV_CHECK(t, worst <= 1e-12, "secular Newton ratio against p/p' from the roots: worst relative error %.2e", worst);
}

/* p = prod (s - r_k) with exact integer coefficients for Gaussian-integer roots r (conjugate pairs
 * given side by side when mirrored), from z started 1e-3 away from every root. */
static void check_restarts(fiv_test_t *t, const char *what, const double complex *r, long n, int mirrored, int threads,
                           double complex *out)
{
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, n, 768); /* exact: the coefficients stay below 2^500 */
    mpc_set_ui(p.c[0], 1, MPC_RNDNN);
    mpc_t root, tmp;
    mpc_init2(root, 64);
    mpc_init2(tmp, 768);
    for (long d = 1; d <= n; d++) { /* times (s - r): c_k <- c_(k-1) - r c_k, ascending powers */
        mpc_set_dc(root, r[d - 1], MPC_RNDNN);
        mpc_set_ui(p.c[d], 0, MPC_RNDNN);
        for (long k = d; k >= 1; k--) {
            mpc_mul(tmp, p.c[k], root, MPC_RNDNN);
            mpc_sub(p.c[k], p.c[k - 1], tmp, MPC_RNDNN);
        }
        mpc_mul(p.c[0], p.c[0], root, MPC_RNDNN);
        mpc_neg(p.c[0], p.c[0], MPC_RNDNN);
    }
    mpc_clear(root);
    mpc_clear(tmp);
    p.is_real = 1;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_eval_t ev;
    fiv_err_t err;
    fiv_fixed_source_init(&fs, &src, &p, what);
    if (fiv_eval_poly_init(&ev, &src, &err)) {
        FIV_CHECK(t, 0, "evaluator: %s", err.msg);
        return;
    }
    double complex *z = malloc(sizeof(double complex) * (size_t)n);
    long *mirror = malloc(sizeof(long) * (size_t)n);
    char *open = malloc((size_t)n), *used = calloc((size_t)n, 1);
    for (long k = 0; k < n; k++) {
        z[k] = r[k] * (1 + 1e-3 * cexp(I * (0.7 + 2.4 * (double)k)));
        mirror[k] = mirrored && k % 2 ? k - 1 : -1;
        if (mirror[k] >= 0) z[k] = conj(z[k - 1]);
        open[k] = 1;
    }
    long iters = 0;
    fiv_secular_job_t job = {.z = z, .n = n, .mirror = mirror, .open = open, .shift = NULL, .bits0 = 64, .cap = 4096,
                             .ev = &ev, .threads = threads, .iters = &iters};
    int rc = fiv_secular_restarts(&job, &err);
    long restarts = job.restarts;
    FIV_CHECK(t, rc == FIV_OK, "%s: restarts ran (%s)", what, rc ? err.msg : "ok");
    /* each root has an approximation within 1e-12 of it (relative), each approximation used once */
    long found = 0;
    double worst = 0;
    for (long k = 0; k < n; k++) {
        long best = -1;
        for (long i = 0; i < n; i++)
            if (!used[i] && (best < 0 || cabs(z[i] - r[k]) < cabs(z[best] - r[k]))) best = i;
        double e = cabs(z[best] - r[k]) / cabs(r[k]);
        used[best] = 1;
        if (e > worst) worst = e;
        found += e <= 1e-12;
    }
    FIV_CHECK(t, found == n, "%s from 1e-3 noise: %ld of %ld roots within 1e-12 after %ld restarts (worst %.1e)",
              what, found, n, restarts, worst);
    FIV_CHECK(t, restarts >= 1 && restarts <= 8, "%s: %ld restarts", what, restarts);
    /* the whole engine from its own start (the secular restarts run on the noise roots): every root
     * certified to 16 digits, each true root inside its root's disc */
    fiv_roots_t res;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.threads = threads;
    if (fiv_roots_find(&res, &ev, &o, &err) == FIV_OK) {
        long inside = 0, ok = 0;
        mpc_t d;
        mpfr_t a;
        mpc_init2(d, 128);
        mpfr_init2(a, 64);
        memset(used, 0, (size_t)n);
        for (long k = 0; k < n; k++) {
            long best = -1;
            double bd = INFINITY;
            for (long i = 0; i < res.n; i++) {
                double dist = cabs(mpc_get_dc(res.r[i].z, MPC_RNDNN) - r[k]);
                if (!used[i] && dist < bd) bd = dist, best = i;
            }
            if (best < 0) continue;
            used[best] = 1;
            mpc_set_dc(d, r[k], MPC_RNDNN);
            mpc_sub(d, res.r[best].z, d, MPC_RNDNN);
            mpc_abs(a, d, MPFR_RNDU);
            inside += mpfr_cmp(a, res.r[best].radius) <= 0;
            ok += res.r[best].status == FIV_ROOT_OK && res.r[best].digits >= 16;
        }
        mpc_clear(d);
        mpfr_clear(a);
        FIV_CHECK(t, inside == n && ok == n, "%s solved: %ld of %ld true roots inside their discs, %ld ok to 16 digits",
                  what, inside, n, ok);
        fiv_roots_clear(&res);
    } else {
        FIV_CHECK(t, 0, "%s: solve failed: %s", what, err.msg);
    }
    for (long k = 0; k < n; k++) out[k] = z[k];
    free(z), free(mirror), free(open), free(used);
    fiv_eval_clear(&ev);
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
}

/* 5. In a cluster's frame: eight roots 1 + 1e-20 (k + i k^2 / 8), k = 1..8, beside -1 and 2, closer
 *    together than double resolves at 1 (2^-53 ~ 1e-16). With the nodes held as c + z (c near the
 *    cluster, z in double, p at the exact sums), restarts from noise of 1e-3 of their spacing bring
 *    each to within 1e-12 of its spacing; without the shift double could not even tell them apart. */
static void check_frame(fiv_test_t *t)
{
    enum { N = 10, K = 8, PREC = 4096 };
    mpc_t r[N], c, tmp;
    for (long k = 0; k < N; k++) mpc_init2(r[k], 256);
    mpc_init2(c, 256);
    mpc_init2(tmp, PREC);
    mpfr_t eps;
    mpfr_init2(eps, 256);
    mpfr_set_str(eps, "1e-20", 10, MPFR_RNDN);
    for (long k = 1; k <= K; k++) {
        mpfr_mul_si(mpc_realref(r[k - 1]), eps, k, MPFR_RNDN);
        mpfr_add_ui(mpc_realref(r[k - 1]), mpc_realref(r[k - 1]), 1, MPFR_RNDN);
        mpfr_mul_d(mpc_imagref(r[k - 1]), eps, (double)(k * k) / 8, MPFR_RNDN);
    }
    mpc_set_si(r[8], -1, MPC_RNDNN);
    mpc_set_si(r[9], 2, MPC_RNDNN);
    mpfr_mul_d(mpc_realref(c), eps, 4.5, MPFR_RNDN); /* the frame's centre: 1 + 4.5e-20 + 3e-20 i */
    mpfr_add_ui(mpc_realref(c), mpc_realref(c), 1, MPFR_RNDN);
    mpfr_mul_d(mpc_imagref(c), eps, 3, MPFR_RNDN);
    fiv_cpoly_t p; /* prod (s - r_k) exactly: 4096 bits hold every product of ten 256-bit roots */
    fiv_cpoly_init(&p, N, PREC);
    mpc_set_ui(p.c[0], 1, MPC_RNDNN);
    for (long d = 1; d <= N; d++) {
        mpc_set_ui(p.c[d], 0, MPC_RNDNN);
        for (long k = d; k >= 1; k--) {
            mpc_mul(tmp, p.c[k], r[d - 1], MPC_RNDNN);
            mpc_sub(p.c[k], p.c[k - 1], tmp, MPC_RNDNN);
        }
        mpc_mul(p.c[0], p.c[0], r[d - 1], MPC_RNDNN);
        mpc_neg(p.c[0], p.c[0], MPC_RNDNN);
    }
    p.is_real = 0;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_eval_t ev;
    fiv_err_t err;
    fiv_fixed_source_init(&fs, &src, &p, "cluster frame");
    if (fiv_eval_poly_init(&ev, &src, &err)) {
        FIV_CHECK(t, 0, "evaluator: %s", err.msg);
        return;
    }
    double complex z[N], truth[N];
    long mirror[N];
    char open[N];
    for (long k = 0; k < N; k++) { /* the roots in the frame, the cluster's with noise */
        mpc_sub(tmp, r[k], c, MPC_RNDNN);
        truth[k] = mpc_get_dc(tmp, MPC_RNDNN);
        open[k] = k < K, mirror[k] = -1;
        z[k] = truth[k] + (k < K ? 1e-23 * cexp(I * (0.7 + 2.4 * (double)k)) : 0);
    }
    long iters = 0;
    fiv_secular_job_t job = {.z = z, .n = N, .mirror = mirror, .open = open, .shift = c, .bits0 = 256, .cap = PREC,
                             .ev = &ev, .threads = 1, .iters = &iters};
    int rc = fiv_secular_restarts(&job, &err);
    long restarts = job.restarts;
    FIV_CHECK(t, rc == FIV_OK, "frame: restarts ran (%s)", rc ? err.msg : "ok");
    long found = 0;
    double worst = 0;
    for (long k = 0; k < K; k++) {
        double e = cabs(z[k] - truth[k]) / 1e-20;
        if (e > worst) worst = e;
        found += e <= 1e-12;
    }
    FIV_CHECK(t, found == K, "frame: %ld of %d roots 1e-20 apart within 1e-12 of their spacing after %ld restarts "
              "(worst %.1e)", found, K, restarts, worst);
    fiv_eval_clear(&ev);
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
    for (long k = 0; k < N; k++) mpc_clear(r[k]);
    mpc_clear(c), mpc_clear(tmp);
    mpfr_clear(eps);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_secular");
    check_ratio(&t);
    double complex r[64], z1[64], z2[64];
    for (long k = 0; k < 40; k++) r[k] = (double)(k + 1);
    check_restarts(&t, "Wilkinson 40", r, 40, 0, 1, z1);
    for (long k = 0; k < 40; k++) r[k] = (double)(k / 2 + 1) + (k % 2 ? -I : I);
    check_restarts(&t, "roots k +- i, k = 1..20, mirrored nodes", r, 40, 1, 1, z1);
    /* degree 64: the nodes' MPFR evaluations run in threads; the result is the same bits */
    for (long k = 0; k < 64; k++) r[k] = (double)(k + 1);
    check_restarts(&t, "Wilkinson 64, 1 thread", r, 64, 0, 1, z1);
    check_restarts(&t, "Wilkinson 64, 2 threads", r, 64, 0, 2, z2);
    long same = 0;
    for (long k = 0; k < 64; k++) same += creal(z1[k]) == creal(z2[k]) && cimag(z1[k]) == cimag(z2[k]);
    FIV_CHECK(&t, same == 64, "1 and 2 threads: %ld of 64 approximations bit-identical", same);
    check_frame(&t);
    return fiv_test_end(&t);
}
