/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One polynomial in threads (roots_double.c's Jacobi sweeps, roots_fp.c's evaluations and radii, the
 * MPFR stages' evaluations of a sweep, where roots_threads.h's rule says the work pays for a team: the
 * inputs here are large enough that it does): the certified roots are the same to the last bit whatever
 * the number of threads, for the modal form and for the expanded coefficients, with simple roots and with
 * clusters. */
#include <stdlib.h>

#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/solve.h" /* fiv_roots_of_model */
#include "fiv/sources.h"
#include "testutil.h"

static int same_roots(const fiv_roots_t *a, const fiv_roots_t *b)
{
    if (a->n != b->n) return 0;
    for (long i = 0; i < a->n; i++)
        if (mpc_cmp(a->r[i].z, b->r[i].z) != 0 || !mpfr_equal_p(a->r[i].radius, b->r[i].radius) ||
            a->r[i].status != b->r[i].status || a->r[i].cluster_size != b->r[i].cluster_size)
            return 0;
    return 1;
}

/* p's roots with 1, 2 and 3 threads at `digits`: the same bits, and the MPFR stages reached (the
 * precision above double-double's 106 bits). */
static void same_in_threads(fiv_test_t *t, const char *what, const fiv_cpoly_t *p, long digits)
{
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, p, what);
    fiv_roots_t r[3];
    int rc[3];
    for (int k = 0; k < 3; k++) {
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        o.digits = digits;
        o.threads = k + 1;
        fiv_err_t err;
        rc[k] = fiv_roots_of_source(&r[k], &src, &o, &err);
    }
    FIV_CHECK(t, !rc[0] && !rc[1] && !rc[2], "%s: solves", what);
    if (!rc[0] && !rc[1] && !rc[2]) {
        FIV_CHECK(t, r[0].prec_max > 106, "%s at %ld digits: the MPFR stages ran (up to %ld bits)", what, digits,
                  (long)r[0].prec_max);
        FIV_CHECK(t, same_roots(&r[0], &r[1]) && same_roots(&r[0], &r[2]),
                  "%s at %ld digits: 1, 2 and 3 threads give the same roots, radii and statuses", what, digits);
    }
    for (int k = 0; k < 3; k++)
        if (!rc[k]) fiv_roots_clear(&r[k]);
    fiv_fixed_source_clear(&fs);
}

/* The MPFR stages in threads (sweeps long enough to take them): (s - 1)(s - 2)...(s - 60) at 16
 * digits (its roots need some 300 bits), s^300 + s + 1 at 100 digits (its sweeps long enough for threads), and (s - 1)^5 (s^60 - 2) (a
 * 5-fold cluster restarted) at 30 digits. */
static void mp_stages(fiv_test_t *t)
{
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, 60, 512);
    for (long k = 0; k <= 60; k++) mpc_set_ui(p.c[k], k == 0, MPC_RNDNN);
    for (long r = 1; r <= 60; r++) /* p <- p (s - r), exactly in 512 bits */
        for (long k = 60; k >= 0; k--) {
            mpc_mul_si(p.c[k], p.c[k], -r, MPC_RNDNN);
            if (k > 0) mpc_add(p.c[k], p.c[k], p.c[k - 1], MPC_RNDNN);
        }
    p.is_real = 1;
    same_in_threads(t, "(s - 1)...(s - 60)", &p, 16);
    fiv_cpoly_clear(&p);
    fiv_cpoly_init(&p, 300, 64);
    for (long k = 0; k <= 300; k++) mpc_set_ui(p.c[k], k == 0 || k == 1 || k == 300, MPC_RNDNN);
    p.is_real = 1;
    same_in_threads(t, "s^300 + s + 1", &p, 100);
    fiv_cpoly_clear(&p);
    /* (s - 1)^5 (s^60 - 2): (s - 1)^5's binomial coefficients times s^60 - 2 */
    fiv_cpoly_init(&p, 65, 64);
    static const long b5[] = {-1, 5, -10, 10, -5, 1};
    for (long k = 0; k <= 65; k++) mpc_set_ui(p.c[k], 0, MPC_RNDNN);
    for (long j = 0; j <= 5; j++) {
        mpc_set_si(p.c[j + 60], b5[j], MPC_RNDNN);
        mpc_set_si(p.c[j], -2 * b5[j], MPC_RNDNN);
    }
    p.is_real = 1;
    same_in_threads(t, "(s - 1)^5 (s^60 - 2)", &p, 30);
    fiv_cpoly_clear(&p);
}

/* The double stage's Jacobi sweeps and the discs in threads: p_E1 of a 600-mode model (degree 2401, each
 * sweep and the discs long enough to pay for a team), the double stage alone, its discs certified. */
static void double_stage_in_threads(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_random_model(t, &m, 600, 0, 0, 0);
    fiv_roots_t r[2];
    int rc[2];
    for (int k = 0; k < 2; k++) {
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        o.double_only = 1;
        o.threads = k + 1;
        fiv_err_t err;
        rc[k] = fiv_roots_of_model(&r[k], &m, FIV_FUNC_E1, FIV_EVAL_MODAL, &o, NULL, &err);
    }
    FIV_CHECK(t, !rc[0] && !rc[1], "degree 2401, double stage: solves");
    if (!rc[0] && !rc[1]) {
        FIV_CHECK(t, r[0].n == 2401, "degree 2401, double stage: degree %ld", r[0].n);
        FIV_CHECK(t, same_roots(&r[0], &r[1]), "degree 2401, double stage: 1 and 2 threads give the same roots and discs");
    }
    for (int k = 0; k < 2; k++)
        if (!rc[k]) fiv_roots_clear(&r[k]);
    fiv_model_clear(&m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_threads");
    fiv_model_t m;
    fiv_test_random_model(&t, &m, 130, 0, 0, 0); /* p_E1 of degree 521 */
    const fiv_eval_kind_t kinds[] = {FIV_EVAL_MODAL};
    for (int q = 0; q < 1; q++) {
        fiv_roots_t r1, r2;
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        fiv_err_t err;
        o.threads = 1;
        int rc1 = fiv_roots_of_model(&r1, &m, FIV_FUNC_E1, kinds[q], &o, NULL, &err);
        o.threads = 2;
        int rc2 = fiv_roots_of_model(&r2, &m, FIV_FUNC_E1, kinds[q], &o, NULL, &err);
        FIV_CHECK(&t, rc1 == 0 && rc2 == 0, "%s: solves", fiv_eval_kind_name(kinds[q]));
        if (rc1 || rc2) continue;
        FIV_CHECK(&t, r1.n == 521, "%s: degree %ld", fiv_eval_kind_name(kinds[q]), r1.n);
        FIV_CHECK(&t, same_roots(&r1, &r2), "%s: 1 and 2 threads give the same roots, radii and statuses",
                  fiv_eval_kind_name(kinds[q]));
        fiv_roots_clear(&r1);
        fiv_roots_clear(&r2);
    }
    fiv_model_clear(&m);
    double_stage_in_threads(&t);
    /* expanded coefficients: s^1200 + s + 1 (well conditioned, its double-double evaluations long enough
     * to pay for threads) */
    fiv_cpoly_t p;
    fiv_cpoly_init(&p, 1200, 64);
    for (long k = 0; k <= 1200; k++) mpc_set_ui(p.c[k], k == 0 || k == 1 || k == 1200, MPC_RNDNN);
    p.is_real = 1;
    p.coef_relerr = 0;
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, &p, "s^1200 + s + 1");
    fiv_roots_t r1, r2;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    fiv_err_t err;
    o.threads = 1;
    int rc1 = fiv_roots_of_source(&r1, &src, &o, &err);
    o.threads = 2;
    int rc2 = fiv_roots_of_source(&r2, &src, &o, &err);
    FIV_CHECK(&t, rc1 == 0 && rc2 == 0, "s^1200 + s + 1: solves");
    if (!rc1 && !rc2) {
        FIV_CHECK(&t, same_roots(&r1, &r2), "s^1200 + s + 1: 1 and 2 threads give the same roots");
        fiv_roots_clear(&r1);
        fiv_roots_clear(&r2);
    }
    fiv_fixed_source_clear(&fs);
    fiv_cpoly_clear(&p);
    mp_stages(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
