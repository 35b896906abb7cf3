/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The paper's stability statements that doc/model.md lists as checks the data passed, from certified roots. */
#include <math.h>
#include <stdlib.h>

#include "testutil.h"

/* Unstable roots of positive frequency (growth > 0 beyond the root's certified radius); the largest. */
static long unstable(const fiv_model_t *m, fiv_func_t f, double *freq, double *growth, long *uncertified)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    fiv_roots_t r;
    long k = -1;
    *growth = -INFINITY;
    if (fiv_test_solve_model(&r, m, f, &o) == 0) {
        k = 0;
        *uncertified = 0;
        for (long i = 0; i < r.n; i++) {
            double re = mpfr_get_d(mpc_realref(r.r[i].z), MPFR_RNDN), im = mpfr_get_d(mpc_imagref(r.r[i].z), MPFR_RNDN);
            double rad = mpfr_get_d(r.r[i].radius, MPFR_RNDU);
            *uncertified += r.r[i].status != FIV_ROOT_OK;
            if (im <= 0) continue;
            if (re - rad > 0) k++;
            if (re > *growth) *growth = re, *freq = im / (FIV_TWO_PI);
        }
        fiv_roots_clear(&r);
    }
    return k;
}

static void model(fiv_model_t *m, const char *modes, const char *mu, const char *zeta)
{
    fiv_model_t all;
    fiv_test_table1_model(&all, mu, "inf", "0", zeta);
    fiv_table_t sel;
    fiv_err_t err;
    fiv_table_select(&sel, &all.table, modes, -INFINITY, INFINITY, &err);
    fiv_model_init(m, &sel, &all.c, &err);
    fiv_table_clear(&sel);
    fiv_model_clear(&all);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_paper");
    fiv_model_t m;
    double f, g;
    long unc;
    /* pin 2, pin 3, disc 5, zeta 0, rigid, constant friction: one unstable pair near 3098 Hz, growth
     * about +213 1/s anticlockwise; stable clockwise */
    model(&m, "pin2,pin3,disc5", "-0.5", "0");
    long k = unstable(&m, FIV_FUNC_D, &f, &g, &unc);
    FIV_CHECK(&t, k == 1 && fabs(f - 3098) < 2 && fabs(g - 213) < 2 && unc == 0,
              "3 modes anticlockwise: %ld unstable, largest growth %.2f at %.2f Hz", k, g, f);
    fiv_model_clear(&m);
    model(&m, "pin2,pin3,disc5", "0.5", "0");
    k = unstable(&m, FIV_FUNC_D, &f, &g, &unc);
    FIV_CHECK(&t, k == 0, "3 modes clockwise: %ld unstable", k);
    fiv_model_clear(&m);
    /* the global D model with zeta 0.005 is stable at mu = +-0.5 */
    for (int d = 0; d < 2; d++) {
        model(&m, NULL, d ? "-0.5" : "0.5", "0.005");
        k = unstable(&m, FIV_FUNC_D, &f, &g, &unc);
        FIV_CHECK(&t, k == 0 && unc == 0, "global D %s: %ld unstable", d ? "acw" : "cw", k);
        fiv_model_clear(&m);
    }
    mpfr_free_cache();
    return fiv_test_end(&t);
}
