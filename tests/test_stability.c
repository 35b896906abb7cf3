/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Stability read from discs (stability.h): the classification, the symmetry that proves roots on the
 * imaginary axis, and the counts the study and fiv roots report from them. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fiv/polyio.h"
#include "fiv/rootset.h"
#include "fiv/stability.h"
#include "testutil.h"

/* A disc straddling the axis is marginal, however its midpoint leans; only a disc wholly on one side
 * is stable or unstable. */
static void test_classification(fiv_test_t *t)
{
    FIV_CHECK(t, fiv_stability_d(0, 1.8e-23) == FIV_MARGINAL, "growth 0 +- 1.8e-23");
    FIV_CHECK(t, fiv_stability_d(1e-24, 1.8e-23) == FIV_MARGINAL, "growth 1e-24 +- 1.8e-23");
    FIV_CHECK(t, fiv_stability_d(-1e-24, 1.8e-23) == FIV_MARGINAL, "growth -1e-24 +- 1.8e-23");
    FIV_CHECK(t, fiv_stability_d(1.8e-23, 1.8e-23) == FIV_MARGINAL, "growth = radius touches the axis");
    FIV_CHECK(t, fiv_stability_d(2e-23, 1.8e-23) == FIV_UNSTABLE, "growth 2e-23 +- 1.8e-23");
    FIV_CHECK(t, fiv_stability_d(-2e-23, 1.8e-23) == FIV_STABLE, "growth -2e-23 +- 1.8e-23");
    FIV_CHECK(t, fiv_stability_d(0, 0) == FIV_MARGINAL, "a root exactly on the axis");
    FIV_CHECK(t, fiv_stability_d(213, INFINITY) == FIV_MARGINAL && fiv_stability_d(213, NAN) == FIV_MARGINAL,
              "no disc, no verdict");
    mpfr_t lo, hi, r;
    mpfr_inits2(64, lo, hi, r, (mpfr_ptr)0);
    mpfr_set_d(lo, 0.5, MPFR_RNDN), mpfr_set_d(hi, 2, MPFR_RNDN), mpfr_set_d(r, 1, MPFR_RNDN);
    FIV_CHECK(t, fiv_stability_range(lo, hi, r) == FIV_MARGINAL, "a centre known in [0.5, 2], radius 1");
    mpfr_set_d(lo, 1.5, MPFR_RNDN);
    FIV_CHECK(t, fiv_stability_range(lo, hi, r) == FIV_UNSTABLE, "a centre known in [1.5, 2], radius 1");
    mpfr_clears(lo, hi, r, (mpfr_ptr)0);
    FIV_CHECK(t, fiv_stability_same(FIV_STABLE, FIV_STABLE) == 1 && fiv_stability_same(FIV_STABLE, FIV_UNSTABLE) == 0 &&
                     fiv_stability_same(FIV_MARGINAL, FIV_MARGINAL) == -1,
              "same stability: proven, contradicted, unknown");
}

static int symmetric_text(const char *text)
{
    fiv_qpoly_t q;
    fiv_err_t err;
    if (fiv_poly_parse(&q, text, strlen(text), "test", &err)) return -1;
    int s = fiv_qpoly_axis_symmetric(&q);
    fiv_qpoly_clear(&q);
    return s;
}

static void three_modes(fiv_model_t *m, const char *mu, const char *zeta, const char *eps, const char *kn)
{
    fiv_table_t tab, sel;
    fiv_contact_t c;
    fiv_err_t err;
    fiv_contact_default(&c);
    if (fiv_table_default(&tab, &err) || fiv_table_select(&sel, &tab, "pin2,pin3,disc5", -INFINITY, INFINITY, &err) ||
        fiv_num_parse(&c.mu, mu, &err) || fiv_num_parse(&c.zeta, zeta, &err) || fiv_num_parse(&c.epsN0, eps, &err) ||
        fiv_num_parse_or_inf(&c.kn, kn, &err) || fiv_num_parse_or_inf(&c.kt, kn, &err) ||
        fiv_model_init(m, &sel, &c, &err)) {
        fprintf(stderr, "three_modes: %s\n", err.msg);
        abort();
    }
    fiv_table_clear(&tab);
    fiv_table_clear(&sel);
}

/* p(-s) = +-p(s), decided exactly: a file's zero coefficients, a model's zeta = 0 with F = D or epsN0 = 0. */
static void test_symmetry(fiv_test_t *t)
{
    FIV_CHECK(t, symmetric_text("25\n0\n6\n0\n1\n") == 1, "x^4 + 6x^2 + 25 is even");
    FIV_CHECK(t, symmetric_text("0\n-1\n0\n1\n") == 1, "x^3 - x is odd");
    FIV_CHECK(t, symmetric_text("25\n1e-300\n6\n0\n1\n") == 0, "a tiny odd coefficient breaks it");
    FIV_CHECK(t, symmetric_text("1 1\n0\n1\n") == 0, "complex coefficients: no mirror symmetry claimed");
    fiv_model_t m;
    three_modes(&m, "0.5", "0", "10", "2e6");
    FIV_CHECK(t, fiv_model_axis_symmetric(&m, FIV_FUNC_D) && !fiv_model_axis_symmetric(&m, FIV_FUNC_E1) &&
                     !fiv_model_axis_symmetric(&m, FIV_FUNC_E2),
              "zeta = 0: D symmetric, E1 and E2 with epsN0 = 10 not");
    fiv_model_clear(&m);
    three_modes(&m, "0.5", "0", "0", "2e6");
    FIV_CHECK(t, fiv_model_axis_symmetric(&m, FIV_FUNC_E1) && fiv_model_axis_symmetric(&m, FIV_FUNC_E2),
              "zeta = 0, epsN0 = 0: E1 = D and E2 = 1 are symmetric");
    fiv_model_clear(&m);
    three_modes(&m, "0.5", "0.005", "0", "2e6");
    FIV_CHECK(t, !fiv_model_axis_symmetric(&m, FIV_FUNC_D), "damped: not symmetric");
    fiv_model_clear(&m);
}

/* The three modes pin2, pin3, disc5 undamped, rigid, constant friction (the study's claim): clockwise
 * every root is on the imaginary axis, proven there (Re exactly 0), none counted unstable; anticlockwise
 * one unstable pair and its mirror image, stable. */
static void test_three_modes(fiv_test_t *t)
{
    for (int d = 0; d < 2; d++) {
        fiv_model_t m;
        fiv_err_t err;
        three_modes(&m, d ? "-0.5" : "0.5", "0", "0", "inf");
        fiv_rootset_t rs;
        if (fiv_rootset_solve(&rs, &m, FIV_FUNC_D, 16, NULL, 0, &err) == 0) {
            double g[8], r[8];
            long on_axis = 0, u, mg, s;
            for (long i = 0; i < rs.n && i < 8; i++) g[i] = creal(rs.z[i]), r[i] = rs.radius[i], on_axis += g[i] == 0;
            fiv_stability_count_d(g, r, rs.n < 8 ? rs.n : 8, &u, &mg, &s);
            if (d == 0)
                FIV_CHECK(t, rs.n == 4 && on_axis == 4 && u == 0 && mg == 4,
                          "clockwise: %ld roots, %ld proven on the axis, %ld unstable, %ld marginal", rs.n, on_axis, u, mg);
            else
                FIV_CHECK(t, rs.n == 4 && on_axis == 0 && u == 2 && s == 2,
                          "anticlockwise: %ld roots, %ld on the axis, %ld unstable, %ld stable", rs.n, on_axis, u, s);
            fiv_rootset_clear(&rs);
        } else {
            FIV_CHECK(t, 0, "solve: %s", err.msg);
        }
        fiv_model_clear(&m);
    }
}

/* fiv roots: the summary states the counts from the printed discs, and an even polynomial's roots on the
 * axis are printed on it (re 0, on_axis yes, marginal). */
static void test_cli(fiv_test_t *t)
{
    char cmd[700], path[] = "/tmp/fiv_stability_XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return;
    /* (x^2 + 1)(x^2 + 4)(x^4 + 6x^2 + 25): roots +-i, +-2i, +-1 +-2i */
    const char *poly = "100\n0\n149\n0\n59\n0\n11\n0\n1\n";
    if (write(fd, poly, strlen(poly)) != (ssize_t)strlen(poly)) FIV_CHECK(t, 0, "cannot write %s", path);
    close(fd);
    snprintf(cmd, sizeof cmd, "%s roots --poly %s", FIV_BINARY, path);
    char *out = NULL, *err = NULL;
    int rc = fiv_test_run(cmd, &out, &err);
    long axis = 0;
    for (const char *p = out ? out : ""; (p = strstr(p, "\n0,")); p++)
        axis += strstr(p + 1, ",marginal,yes,") && strstr(p + 1, ",marginal,yes,") < strchr(p + 1, '\n');
    FIV_CHECK(t, rc == 0 && axis == 4, "even polynomial: exit %d, %ld rows printed on the axis, proven", rc, axis);
    FIV_CHECK(t, err && strstr(err, "2 unstable, 4 marginal, 2 stable") && strstr(err, "4 proven on the imaginary axis"),
              "even polynomial: summary '%s'", err ? err : "");
    free(out), free(err);
    remove(path);
    snprintf(cmd, sizeof cmd, "%s roots --modes pin2,pin3,disc5 --zeta 0 --mu 0.5", FIV_BINARY);
    rc = fiv_test_run(cmd, &out, &err);
    FIV_CHECK(t, rc == 0 && err && strstr(err, "0 unstable, 4 marginal, 0 stable"),
              "three modes, zeta 0, clockwise: summary '%s'", err ? err : "");
    free(out), free(err);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_stability");
    test_classification(&t);
    test_symmetry(&t);
    test_three_modes(&t);
    test_cli(&t);
    return fiv_test_end(&t);
}
