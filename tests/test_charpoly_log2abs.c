/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv_charpoly_log2abs (charpoly.h), the |c_k| behind the cond column, against the faithful expansion
 * (fiv_charpoly_mp at 53 bits, whose coefficients are within 2^-52 of the exact ones). Properties:
 *  - the same degree (trimmed leading coefficients included) and, at every k, log2 |c_k| within
 *    log2(1 + TOL) + 2^-51 of the faithful one's (-Inf exactly where the faithful coefficient is 0), on
 *    Table 1 (D, E1, E2; the poles reduced or not), the dense 128-mode table (E1, degree 513, pins of
 *    rank one but for their 40th digit) and random models of every contact case;
 *  - the cheap pass is what runs on those (else the first property says nothing of it);
 *  - a leading coefficient that cancels exactly (D with rigid contact, sum a11 + mu a12 = 0 in decimals)
 *    is not the cheap pass's to judge: it falls back, and the degree is the faithful, trimmed one. */
#include <math.h>
#include <stdlib.h>

#include "fiv/charpoly.h"
#include "testutil.h"

/* Compares one model's estimate with the faithful expansion; returns whether the cheap pass ran. */
static int compare(fiv_test_t *t, const fiv_model_t *m, fiv_func_t f, const char *what)
{
    fiv_err_t err;
    fiv_mpoly_t c;
    double *l2 = NULL;
    long degree = -2;
    int faithful = -1;
    int rc = fiv_charpoly_mp(&c, m, f, 53, NULL, &err);
    FIV_CHECK(t, rc == 0, "%s: faithful expansion: %s", what, err.msg);
    if (rc) return 0;
    rc = fiv_charpoly_log2abs(&l2, &degree, &faithful, m, f, &err);
    FIV_CHECK(t, rc == 0, "%s: estimate: %s", what, err.msg);
    if (rc) {
        fiv_mpoly_clear(&c);
        return 0;
    }
    FIV_CHECK(t, degree == c.degree, "%s: degree %ld, the faithful expansion's %ld", what, degree, c.degree);
    double tol = log2(1 + FIV_CHARPOLY_LOG2ABS_TOL) + 0x1p-51, worst = 0;
    long bad = 0;
    for (long k = 0; k <= c.degree && k <= degree; k++) {
        long e;
        double mant = mpfr_zero_p(c.c[k]) ? 0 : mpfr_get_d_2exp(&e, c.c[k], MPFR_RNDN);
        double ref = mant == 0 ? -INFINITY : log2(fabs(mant)) + (double)e;
        if (isinf(ref) || isinf(l2[k])) {
            bad += ref != l2[k];
            continue;
        }
        double d = fabs(l2[k] - ref);
        if (d > worst) worst = d;
        bad += d > tol;
    }
    FIV_CHECK(t, bad == 0, "%s: %ld of %ld coefficients off by more than %.3g in log2 (worst %.3g)", what, bad,
              c.degree + 1, tol, worst);
    free(l2);
    fiv_mpoly_clear(&c);
    return !faithful;
}

static void table1(fiv_test_t *t)
{
    const char *eps[] = {"10", "0"};
    for (int e = 0; e < 2; e++)
        for (int reduced = 0; reduced < 2; reduced++) {
            fiv_model_t m;
            fiv_test_table1_model(&m, "0.5", "2e6", eps[e], "0.005");
            m.reduced_poles = reduced;
            int cheap = compare(t, &m, FIV_FUNC_E1, "Table 1, E1");
            cheap &= compare(t, &m, FIV_FUNC_D, "Table 1, D");
            cheap &= compare(t, &m, FIV_FUNC_E2, "Table 1, E2");
            FIV_CHECK(t, cheap, "Table 1 (epsN0 %s, reduced %d): the cheap pass did not run", eps[e], reduced);
            fiv_model_clear(&m);
        }
}

static void dense128(fiv_test_t *t)
{
    fiv_table_t tb;
    fiv_model_t m;
    if (fiv_test_dense128_model(&tb, &m)) {
        FIV_CHECK(t, 0, "tests/data/dense128_digits40.csv does not read");
        return;
    }
    m.reduced_poles = 1; /* as the modal evaluator's reduced model has it */
    FIV_CHECK(t, compare(t, &m, FIV_FUNC_E1, "dense 128, E1"), "dense 128: the cheap pass did not run");
    fiv_model_clear(&m);
    fiv_table_clear(&tb);
}

static void random_models(fiv_test_t *t)
{
    int cheap = 0;
    for (int trial = 0; trial < 24; trial++) {
        fiv_model_t m;
        fiv_test_random_model(t, &m, fiv_test_int(t, 1, 40), trial & 1, (trial >> 1) & 1, (trial >> 2) & 1);
        cheap += compare(t, &m, (fiv_func_t)((trial >> 3) % 3), "random model");
        fiv_model_clear(&m);
    }
    FIV_CHECK(t, cheap >= 12, "the cheap pass ran on %d of 24 random models", cheap);
}

static void cancelling_lead(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_random_model(t, &m, 2, 1, 1, 1);
    fiv_num_parse(&m.table.modes[0].a11, "0.3", NULL);
    fiv_num_parse(&m.table.modes[0].a12, "0.1", NULL);
    fiv_num_parse(&m.table.modes[1].a11, "-0.25", NULL);
    fiv_num_parse(&m.table.modes[1].a12, "0", NULL);
    fiv_num_parse(&m.c.mu, "-0.5", NULL); /* 0.3 - 0.05 - 0.25 = 0 exactly in decimals */
    double *l2 = NULL;
    long degree = -2;
    int faithful = 0;
    fiv_err_t err;
    int rc = fiv_charpoly_log2abs(&l2, &degree, &faithful, &m, FIV_FUNC_D, &err);
    FIV_CHECK(t, rc == 0 && faithful == 1 && degree < 2, "cancelling lead: rc %d, faithful %d, degree %ld", rc,
              faithful, degree);
    compare(t, &m, FIV_FUNC_D, "cancelling lead");
    free(l2);
    fiv_model_clear(&m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "charpoly_log2abs");
    table1(&t);
    dense128(&t);
    random_models(&t);
    cancelling_lead(&t);
    return fiv_test_end(&t);
}
