/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The study's verdict logic (study_cloud.h): stability of a cloud read from discs, the comparison of a
 * local cloud with a global one both ways, the verdict's order of precedence, and the joint grid that
 * finds the paper's anticlockwise instability near 3.2 kHz which one-at-a-time variation misses. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "fiv/model_vary.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "fiv/study_cloud.h"
#include "testutil.h"

/* A cloud of `points` grid points (one axis, values 0..points-1) holding the given roots at each. */
static void hand_cloud(fiv_cloud_t *c, long points, const double complex *z, const double *r, long n)
{
    memset(c, 0, sizeof *c);
    c->points = points, c->n = n, c->naxes = 1;
    c->value = malloc(sizeof(double) * (size_t)points);
    c->z = malloc(sizeof(double complex) * (size_t)(points * n));
    c->radius = malloc(sizeof(double) * (size_t)(points * n));
    c->status = calloc((size_t)(points * n), sizeof(fiv_root_status_t));
    for (long k = 0; k < points; k++) {
        c->value[k] = (double)k;
        for (long i = 0; i < n; i++) c->z[k * n + i] = z[i], c->radius[k * n + i] = r[i];
    }
}

static double complex at_hz(double growth, double hz) { return growth + I * FIV_TWO_PI * hz; }

/* A root with growth 0 +- r is marginal, never unstable; growth just above its radius is unstable,
 * just below minus its radius stable (the midpoint's sign alone would call the first unstable). */
static void test_marginal(fiv_test_t *t)
{
    double complex z[4] = {at_hz(0, 3000), at_hz(1e-23, 3100), at_hz(2e-23, 3200), at_hz(-2e-23, 3300)};
    double r[4] = {1.8e-23, 1.8e-23, 1.8e-23, 1.8e-23};
    fiv_cloud_t c;
    hand_cloud(&c, 1, z, r, 4);
    fiv_cloud_band_t b;
    fiv_cloud_band(&b, &c, 0, 1e4);
    FIV_CHECK(t, b.roots == 4 && b.marginal == 2 && b.unstable == 1 && b.stable == 1 && b.points_unstable == 1,
              "growth 0 and 1e-23 within radius 1.8e-23 are marginal: %ld roots, %ld marginal, %ld unstable, %ld stable",
              b.roots, b.marginal, b.unstable, b.stable);
    /* a local cloud whose only root in the band is marginal does not capture the global instability */
    fiv_cloud_t g;
    double complex zg[1] = {at_hz(500, 3000)};
    double rg[1] = {1e-6};
    hand_cloud(&g, 1, zg, rg, 1);
    fiv_cloud_t l;
    hand_cloud(&l, 1, z, r, 1);
    fiv_cloud_compare_t cmp;
    fiv_err_t err;
    int rc = fiv_cloud_compare(&cmp, &l, &g, 2500, 3500, 0.02, &err);
    FIV_CHECK(t, rc == 0 && cmp.points_global_only == 1 && cmp.points_both_unstable == 0 &&
                     fiv_cloud_verdict(&cmp, 0.02) == FIV_LOCAL_MISSES,
              "a marginal local root against an unstable global one: %ld both, %ld global only, verdict %s",
              cmp.points_both_unstable, cmp.points_global_only, fiv_local_verdict_name(fiv_cloud_verdict(&cmp, 0.02)));
    fiv_cloud_clear(&c), fiv_cloud_clear(&g), fiv_cloud_clear(&l);
}

/* Distances both ways: a global root in the band with no local partner is counted (the 11 kHz case:
 * measured only from local to global it went unseen), and the verdict is then partial, not agrees. */
static void test_both_ways(fiv_test_t *t)
{
    double complex zg[3] = {at_hz(-100, 3000), at_hz(-120, 5185), at_hz(-90, 4000 * 1.5)};
    double complex zl[1] = {at_hz(-100.5, 3001)};
    double rg[3] = {1e-9, 1e-9, 1e-9}, rl[1] = {1e-9};
    fiv_cloud_t g, l;
    hand_cloud(&g, 3, zg, rg, 3);
    hand_cloud(&l, 3, zl, rl, 1);
    fiv_cloud_compare_t cmp;
    fiv_err_t err;
    int rc = fiv_cloud_compare(&cmp, &l, &g, 2500, 5500, 0.02, &err);
    FIV_CHECK(t, rc == 0 && cmp.local_roots == 3 && cmp.global_roots == 6 && cmp.local_unpartnered == 0 &&
                     cmp.global_unpartnered == 3 && cmp.local_median < 1e-3,
              "local %ld roots (%ld unpartnered, median %g), global %ld (%ld unpartnered)", cmp.local_roots,
              cmp.local_unpartnered, cmp.local_median, cmp.global_roots, cmp.global_unpartnered);
    FIV_CHECK(t, fiv_cloud_verdict(&cmp, 0.02) == FIV_LOCAL_PARTIAL, "verdict %s, expected partial",
              fiv_local_verdict_name(fiv_cloud_verdict(&cmp, 0.02)));
    /* the same local root alone in a band holding only its partner: agrees */
    rc = fiv_cloud_compare(&cmp, &l, &g, 2500, 3500, 0.02, &err);
    FIV_CHECK(t, rc == 0 && fiv_cloud_verdict(&cmp, 0.02) == FIV_LOCAL_AGREES, "verdict %s, expected agrees",
              fiv_local_verdict_name(fiv_cloud_verdict(&cmp, 0.02)));
    /* a local instability where the global root is stable: a false alarm, whatever the distance */
    l.z[0] = at_hz(+1, 3001), l.z[1] = at_hz(+1, 3001), l.z[2] = at_hz(+1, 3001);
    rc = fiv_cloud_compare(&cmp, &l, &g, 2500, 3500, 0.02, &err);
    FIV_CHECK(t, rc == 0 && cmp.points_local_only == 3 && fiv_cloud_verdict(&cmp, 0.02) == FIV_LOCAL_FALSE_ALARM,
              "local unstable, global stable: %ld local-only points, verdict %s", cmp.points_local_only,
              fiv_local_verdict_name(fiv_cloud_verdict(&cmp, 0.02)));
    /* unstable at all three points where the global model is unstable at one: it over-predicts */
    g.z[1 * 3 + 0] = at_hz(+50, 3000);
    rc = fiv_cloud_compare(&cmp, &l, &g, 2500, 3500, 0.02, &err);
    FIV_CHECK(t, rc == 0 && cmp.points_both_unstable == 1 && cmp.points_local_only == 2 &&
                     fiv_cloud_verdict(&cmp, 0.02) == FIV_LOCAL_OVERPREDICTS,
              "local unstable at 3 points, global at 1: %ld both, %ld local only, verdict %s", cmp.points_both_unstable,
              cmp.points_local_only, fiv_local_verdict_name(fiv_cloud_verdict(&cmp, 0.02)));
    /* different grids are refused */
    fiv_cloud_t one;
    hand_cloud(&one, 1, zl, rl, 1);
    FIV_CHECK(t, fiv_cloud_compare(&cmp, &one, &g, 0, 1e4, 0.02, &err) == FIV_EINPUT, "different grids refused");
    fiv_cloud_clear(&g), fiv_cloud_clear(&l), fiv_cloud_clear(&one);
}

/* The joint grid over |mu| 0.4..0.6 and pin 3's frequency +-10 % (Figs. 6-8) finds the global p_D's
 * anticlockwise instability near 3.2 kHz, proven by the discs (mu = -0.6 with pin 3 x 1.04: about
 * +607 1/s at 3199 Hz); each cloud member equals an independent certified solve of its model. */
static void test_joint_cloud(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "-0.5", "inf", "0", "0.005");
    fiv_grid_t g = {2, {{"mu", -0.6, -0.4}, {"f.pin3", 0.9, 1.1}}, 11};
    fiv_cloud_t c;
    fiv_err_t err;
    int rc = fiv_cloud_run(&c, &m, FIV_FUNC_D, &g, 10, &err);
    FIV_CHECK(t, rc == 0, "joint cloud: %s", rc ? err.msg : "");
    if (rc) {
        fiv_model_clear(&m);
        return;
    }
    fiv_cloud_band_t b;
    fiv_cloud_band(&b, &c, 3000, 3500);
    FIV_CHECK(t, c.points == 121 && c.uncertified == 0 && b.points_unstable >= 10 && b.max_growth > b.max_growth_radius,
              "121 points, %ld uncertified, %ld unstable in 3-3.5 kHz (largest %g +- %g at %g Hz)", c.uncertified,
              b.points_unstable, b.max_growth, b.max_growth_radius, b.max_growth_hz);
    /* the grid point mu = -0.6 (first), f.pin3 = 1.04 (index 7) */
    long k = 0 * 11 + 7, found = 0;
    for (long i = 0; i < c.n; i++) {
        double complex z = c.z[k * c.n + i];
        if (fabs(cimag(z) / FIV_TWO_PI - 3199) < 10 && fabs(creal(z) - 607) < 10 && creal(z) > c.radius[k * c.n + i]) found++;
    }
    FIV_CHECK(t, c.naxes == 2 && c.value[2 * k] == -0.6 && fabs(c.value[2 * k + 1] - 1.04) < 1e-12 && found == 1,
              "mu = %g, f.pin3 x %g: %ld unstable root near 3199 Hz, +607 1/s", c.value[2 * k], c.value[2 * k + 1], found);
    /* one at a time (mu alone at pin 3 x 1; pin 3 alone at mu = -0.5) the band stays stable: the paper's
     * instability needs both */
    fiv_grid_t gm = {1, {{"mu", -0.6, -0.4}}, 11}, gf = {1, {{"f.pin3", 0.9, 1.1}}, 11};
    fiv_cloud_t cm, cf;
    if (fiv_cloud_run(&cm, &m, FIV_FUNC_D, &gm, 10, &err) == 0 && fiv_cloud_run(&cf, &m, FIV_FUNC_D, &gf, 10, &err) == 0) {
        fiv_cloud_band_t bm, bf;
        fiv_cloud_band(&bm, &cm, 3000, 3500), fiv_cloud_band(&bf, &cf, 3000, 3500);
        FIV_CHECK(t, bm.points_unstable + bf.points_unstable < b.points_unstable,
                  "one at a time: %ld + %ld unstable points against %ld jointly", bm.points_unstable, bf.points_unstable,
                  b.points_unstable);
        fiv_cloud_clear(&cm), fiv_cloud_clear(&cf);
    } else FIV_CHECK(t, 0, "one-at-a-time clouds: %s", err.msg);
    /* continuation gives the roots of each point's own model */
    fiv_model_t v1, v2;
    fiv_rootset_t rs;
    long worst = 0;
    if (fiv_model_vary(&v1, &m, "mu", -0.6, &err) == 0 && fiv_model_vary(&v2, &v1, "f.pin3", 1.04, &err) == 0 &&
        fiv_rootset_solve(&rs, &v2, FIV_FUNC_D, 10, NULL, 0, &err) == 0) {
        for (long i = 0; i < rs.n; i++) {
            long at = 0; /* the cloud's nearest root: the two discs must meet */
            for (long j = 1; j < c.n; j++)
                if (cabs(rs.z[i] - c.z[k * c.n + j]) < cabs(rs.z[i] - c.z[k * c.n + at])) at = j;
            worst += !(cabs(rs.z[i] - c.z[k * c.n + at]) <= rs.radius[i] + c.radius[k * c.n + at]);
        }
        fiv_rootset_clear(&rs);
        fiv_model_clear(&v2);
    }
    fiv_model_clear(&v1);
    FIV_CHECK(t, worst == 0, "%ld roots of the independent solve not within the discs of the cloud's point", worst);
    fiv_cloud_clear(&c);
    fiv_model_clear(&m);
}

/* A grid whose edge nearly cancels the leading coefficient (pin 3, disc 4, disc 5 rigid: sum a11 + mu a12
 * = 10.13 - 0.6 x 16.89 ~ 0 at mu = -0.6, two real roots near +-1e6): every point is certified all the
 * same, and the nominal point holds the unstable pair at 2728 Hz (+5669 1/s) of a fresh solve. (A solve
 * continued from that edge once came back as one 4-fold cluster; the cloud then solves afresh.) */
static void test_edge_of_degree(fiv_test_t *t)
{
    fiv_table_t tab, sel;
    fiv_err_t err;
    fiv_contact_t c;
    fiv_model_t m;
    fiv_table_default(&tab, &err);
    fiv_table_select(&sel, &tab, "pin3,disc4,disc5", -INFINITY, INFINITY, &err);
    fiv_contact_default(&c);
    fiv_num_from_double(&c.mu, -0.5);
    int rc = fiv_model_init(&m, &sel, &c, &err);
    fiv_table_clear(&tab), fiv_table_clear(&sel);
    if (rc) {
        FIV_CHECK(t, 0, "model: %s", err.msg);
        return;
    }
    fiv_grid_t g = {2, {{"mu", -0.6, -0.4}, {"f.pin3", 0.9, 1.1}}, 11};
    fiv_cloud_t cl;
    rc = fiv_cloud_run(&cl, &m, FIV_FUNC_D, &g, 10, &err);
    long found = 0, k = cl.points / 2;
    for (long i = 0; !rc && i < cl.n; i++) {
        double complex z = cl.z[k * cl.n + i];
        found += fabs(cimag(z) / FIV_TWO_PI - 2728.09) < 0.1 && fabs(creal(z) - 5669.49) < 0.1 && cl.radius[k * cl.n + i] < 1e-6;
    }
    FIV_CHECK(t, rc == 0 && cl.uncertified == 0 && found == 1, "%ld uncertified cloud roots; nominal pair at 2728 Hz found %ld",
              rc ? -1 : cl.uncertified, found);
    if (!rc) fiv_cloud_clear(&cl);
    fiv_model_clear(&m);
}

/* fiv_cloud_move: 0 for a grid whose points hold the same roots; the largest distance to the nominal
 * point's roots otherwise. */
static void test_move(fiv_test_t *t)
{
    double complex z[1] = {at_hz(-10, 1000)};
    double r[1] = {1e-9};
    fiv_cloud_t c;
    hand_cloud(&c, 3, z, r, 1);
    double still = fiv_cloud_move(&c, 1, 0, 2000);
    c.z[2] = at_hz(-10, 1001);
    double moved = fiv_cloud_move(&c, 1, 0, 2000);
    FIV_CHECK(t, still == 0 && fabs(moved - FIV_TWO_PI) < 1e-9, "move %g (expected 0), %g (expected 2 pi)", still, moved);
    fiv_cloud_clear(&c);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_study_cloud");
    test_marginal(&t);
    test_both_ways(&t);
    test_joint_cloud(&t);
    test_edge_of_degree(&t);
    test_move(&t);
    return fiv_test_end(&t);
}
