/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of the characteristic-polynomial expansion (charpoly.h) against the modal form (modal.h). */
#include <math.h>
#include <stdlib.h>

#include "fiv/charpoly.h"
#include "fiv/modal.h"
#include "testutil.h"

/* Horner in MPC; also sum |c_k| |z|^k into mag (the scale of the evaluation's rounding error). */
static void horner(mpc_t v, mpfr_t mag, const fiv_mpoly_t *p, const mpc_t z)
{
    mpfr_t az, t;
    mpfr_inits2(64, az, t, (mpfr_ptr)0);
    mpc_abs(az, z, MPFR_RNDU);
    mpc_set_ui(v, 0, MPC_RNDNN);
    mpfr_set_zero(mag, 1);
    for (long k = p->degree; k >= 0; k--) {
        mpc_mul(v, v, z, MPC_RNDNN);
        mpc_add_fr(v, v, p->c[k], MPC_RNDNN);
        mpfr_mul(mag, mag, az, MPFR_RNDU);
        mpfr_abs(t, p->c[k], MPFR_RNDU);
        mpfr_add(mag, mag, t, MPFR_RNDU);
    }
    mpfr_clears(az, t, (mpfr_ptr)0);
}

/* log2 |a - b| / scale */
static double rel_gap(const mpc_t a, const mpc_t b, const mpfr_t scale)
{
    mpc_t d;
    mpfr_t r;
    mpc_init2(d, mpc_get_prec(a));
    mpfr_init2(r, 64);
    mpc_sub(d, a, b, MPC_RNDNN);
    mpc_abs(r, d, MPFR_RNDU);
    mpfr_div(r, r, scale, MPFR_RNDU);
    double out = mpfr_zero_p(r) ? -INFINITY : log2(mpfr_get_d(r, MPFR_RNDU));
    mpc_clear(d);
    mpfr_clear(r);
    return out;
}

/* Property: at random complex points the expanded p equals F P from the modal sums, to within
 * a few ulps (relative to sum |c_k||z|^k) at 256 bits, for random models of every contact case. */
static void expansion_equals_modal_form(fiv_test_t *t)
{
    const mpfr_prec_t prec = 256;
    for (int trial = 0; trial < 48; trial++) {
        int kn_inf = trial & 1, kt_inf = (trial >> 1) & 1, eps_zero = (trial >> 2) & 1;
        fiv_func_t f = (fiv_func_t)((trial >> 3) % 3);
        long n = fiv_test_int(t, 1, 12);
        fiv_model_t m;
        fiv_test_random_model(t, &m, n, kn_inf, kt_inf, eps_zero);
        fiv_mpoly_t p;
        fiv_err_t err;
        int rc = fiv_charpoly_mp(&p, &m, f, prec, NULL, &err);
        FIV_CHECK(t, rc == 0, "charpoly failed: %s", err.msg);
        if (rc) { fiv_model_clear(&m); continue; }
        fiv_modal_mp_t ev;
        fiv_modal_mp_init(&ev, &m, f, prec + 64);
        mpc_t z, v, F, P, w;
        mpfr_t mag;
        mpc_init2(z, prec + 64); mpc_init2(v, prec + 64); mpc_init2(F, prec + 64);
        mpc_init2(P, prec + 64); mpc_init2(w, prec + 64);
        mpfr_init2(mag, 64);
        for (int i = 0; i < 4; i++) {
            double r = FIV_TWO_PI * fiv_test_loguniform(t, 10, 20000), th = fiv_test_uniform(t, 0, FIV_TWO_PI);
            mpc_set_d_d(z, r * cos(th), r * sin(th), MPC_RNDNN);
            horner(v, mag, &p, z);
            fiv_modal_mp_eval(&ev, z, F, NULL, P, NULL);
            mpc_mul(w, F, P, MPC_RNDNN);
            double gap = rel_gap(v, w, mag);
            FIV_CHECK(t, gap < -(double)prec + 12, "f=%s n=%ld kn_inf=%d kt_inf=%d eps0=%d: log2 gap %.1f",
                      fiv_func_name(f), n, kn_inf, kt_inf, eps_zero, gap);
        }
        mpc_clear(z); mpc_clear(v); mpc_clear(F); mpc_clear(P); mpc_clear(w);
        mpfr_clear(mag);
        fiv_modal_mp_clear(&ev);
        fiv_mpoly_clear(&p);
        fiv_model_clear(&m);
    }
}

/* Property: the result is faithful to the requested precision: every coefficient at 256 bits
 * agrees with a 1024-bit expansion to within 2^-255 relative (Table 1, E1, where cancellation is worst). */
static void faithful_to_precision(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    for (int fi = 0; fi < 3; fi++) {
        fiv_mpoly_t lo, hi;
        fiv_err_t err;
        fiv_charpoly_mp(&lo, &m, (fiv_func_t)fi, 256, NULL, &err);
        fiv_charpoly_mp(&hi, &m, (fiv_func_t)fi, 1024, NULL, &err);
        FIV_CHECK(t, lo.degree == hi.degree, "degrees %ld %ld", lo.degree, hi.degree);
        mpfr_t d;
        mpfr_init2(d, 1024);
        double worst = -INFINITY;
        for (long k = 0; k <= lo.degree && k <= hi.degree; k++) {
            mpfr_sub(d, lo.c[k], hi.c[k], MPFR_RNDN);
            if (mpfr_zero_p(d)) continue;
            mpfr_div(d, d, hi.c[k], MPFR_RNDN);
            double e = log2(fabs(mpfr_get_d(d, MPFR_RNDN)));
            if (e > worst) worst = e;
        }
        FIV_CHECK(t, worst <= -255, "%s: worst relative difference 2^%.1f", fiv_func_name((fiv_func_t)fi), worst);
        mpfr_clear(d);
        fiv_mpoly_clear(&lo);
        fiv_mpoly_clear(&hi);
    }
    fiv_model_clear(&m);
}

/* Property: degrees follow doc/model.md in every contact case: D 2N (2N-2 rigid), E2 2N+1 (2N when
 * rigid tangentially or epsN0 = 0), E1 4N+1 with finite k and epsN0 > 0 (random modes are not rank
 * one, so every double pole survives), 4N-1 / 4N / 4N-2 when kn / kt / both are rigid, p_D when epsN0 = 0. */
static void degrees(fiv_test_t *t)
{
    for (long n = 1; n <= 6; n++)
        for (int c = 0; c < 8; c++) {
            int kn_inf = c & 1, kt_inf = (c >> 1) & 1, eps0 = (c >> 2) & 1;
            fiv_model_t m;
            fiv_test_random_model(t, &m, n, kn_inf, kt_inf, eps0);
            long want[3];
            want[FIV_FUNC_D] = kn_inf ? 2 * n - 2 : 2 * n;
            want[FIV_FUNC_E2] = eps0 ? 2 * n : kt_inf ? 2 * n : 2 * n + 1;
            if (eps0) want[FIV_FUNC_E1] = want[FIV_FUNC_D]; /* E1 = D */
            else if (!kn_inf && !kt_inf) want[FIV_FUNC_E1] = 4 * n + 1;
            else if (kn_inf && !kt_inf) want[FIV_FUNC_E1] = 4 * n - 1;
            else if (!kn_inf && kt_inf) want[FIV_FUNC_E1] = 4 * n;
            else want[FIV_FUNC_E1] = 4 * n - 2;
            for (int fi = 0; fi < 3; fi++) {
                fiv_mpoly_t p;
                fiv_err_t err;
                fiv_charpoly_info_t info;
                if (fiv_charpoly_mp(&p, &m, (fiv_func_t)fi, 64, &info, &err)) {
                    FIV_CHECK(t, 0, "n=%ld case %d: %s", n, c, err.msg);
                    continue;
                }
                FIV_CHECK(t, p.degree == want[fi], "%s n=%ld kn_inf=%d kt_inf=%d eps0=%d: degree %ld, want %ld",
                          fiv_func_name((fiv_func_t)fi), n, kn_inf, kt_inf, eps0, p.degree, want[fi]);
                FIV_CHECK(t, fiv_charpoly_degree(&m, (fiv_func_t)fi) == want[fi], "closed form %s", "degree");
                fiv_mpoly_clear(&p);
            }
            fiv_model_clear(&m);
        }
}

/* The two degree facts the paper states: a single mode (one mode shape, so a11 a22 = a12^2) with
 * finite k and epsN0 gives E1 and E2 of degree 3; two modes, rigid, constant friction give D of degree 2. */
static void paper_degrees(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_mpoly_t p;
    fiv_err_t err;
    fiv_test_random_model(t, &m, 1, 0, 0, 0);
    fiv_num_parse(&m.table.modes[0].a11, "5.72", NULL);
    fiv_num_parse(&m.table.modes[0].a12, "-3.3", NULL);
    fiv_num_parse(&m.table.modes[0].a22, "1.903846153846153846153846153846153846153846", NULL);
    /* 1.9038... is not 3.3^2 / 5.72 exactly: still a double pole, degree 5 even reduced */
    m.reduced_poles = 1;
    fiv_charpoly_mp(&p, &m, FIV_FUNC_E1, 64, NULL, &err);
    FIV_CHECK(t, p.degree == 5, "nearly rank-one single-mode E1 degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_num_parse(&m.table.modes[0].a11, "4", NULL);
    fiv_num_parse(&m.table.modes[0].a22, "2.25", NULL);
    fiv_num_parse(&m.table.modes[0].a12, "-3", NULL);
    m.reduced_poles = 0;
    fiv_charpoly_mp(&p, &m, FIV_FUNC_E1, 64, NULL, &err);
    FIV_CHECK(t, p.degree == 5, "rank-one single-mode E1 P^2 degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    m.reduced_poles = 1; /* drop the exact factor den: E1 P */
    fiv_charpoly_mp(&p, &m, FIV_FUNC_E1, 64, NULL, &err);
    FIV_CHECK(t, p.degree == 3, "single-mode E1 degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_charpoly_mp(&p, &m, FIV_FUNC_E2, 64, NULL, &err);
    FIV_CHECK(t, p.degree == 3, "single-mode E2 degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_model_clear(&m);
    fiv_test_random_model(t, &m, 2, 1, 1, 1);
    fiv_charpoly_mp(&p, &m, FIV_FUNC_D, 64, NULL, &err);
    FIV_CHECK(t, p.degree == 2, "two-mode rigid D degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_model_clear(&m);
}

/* Property: a leading coefficient that cancels exactly (sum of a11 + mu a12 = 0 with 1/kn = 0) is
 * trimmed and reported (at 53 and 128 bits), and epsN0 = 0 makes E2 equal P (monic, degree 2N). */
static void trimming(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_random_model(t, &m, 2, 1, 1, 1);
    fiv_num_parse(&m.table.modes[0].a11, "0.3", NULL);
    fiv_num_parse(&m.table.modes[0].a12, "0.1", NULL);
    fiv_num_parse(&m.table.modes[1].a11, "0.7", NULL);
    fiv_num_parse(&m.table.modes[1].a12, "1.1", NULL);
    fiv_num_parse(&m.c.mu, "-0.5", NULL);  /* (0.3 - 0.05) + (0.7 - 0.55) = 0.4: not zero */
    fiv_mpoly_t p;
    fiv_charpoly_info_t info;
    fiv_err_t err;
    fiv_charpoly_mp(&p, &m, FIV_FUNC_D, 128, &info, &err);
    FIV_CHECK(t, p.degree == 2 && info.trimmed == 0, "no cancellation: degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_num_parse(&m.table.modes[1].a11, "-0.25", NULL);
    fiv_num_parse(&m.table.modes[1].a12, "0", NULL);  /* 0.3 - 0.05 - 0.25 = 0 exactly in decimals */
    /* at 53 bits too: the loop passes 1074 bits there, where 2^-wp is no double (the bound read as 0,
     * and a residue of -4.4e-398 stood as the leading coefficient) */
    for (mpfr_prec_t prec = 53; prec <= 128; prec += 75) {
        fiv_charpoly_mp(&p, &m, FIV_FUNC_D, prec, &info, &err);
        FIV_CHECK(t, p.degree < 2 && info.trimmed >= 1, "cancelling lead at %ld bits: degree %ld trimmed %ld",
                  (long)prec, p.degree, info.trimmed);
        fiv_mpoly_clear(&p);
    }
    fiv_charpoly_mp(&p, &m, FIV_FUNC_E2, 128, &info, &err);
    FIV_CHECK(t, p.degree == 4 && mpfr_cmp_ui(p.c[4], 1) == 0, "E2 with epsN0 = 0 is P: degree %ld", p.degree);
    fiv_mpoly_clear(&p);
    fiv_model_clear(&m);
}

/* Property: the double expansion never overflows (200 modes, E1 of degree 801 reaches far past
 * 1e308) and its measured componentwise error stays within its own a priori bound. */
static void double_expansion(fiv_test_t *t)
{
    long sizes[] = {16, 200};
    for (int i = 0; i < 2; i++) {
        fiv_model_t m;
        fiv_test_random_model(t, &m, sizes[i], 0, 0, 0);
        fiv_xpoly_t x;
        fiv_err_t err;
        int rc = fiv_charpoly_double(&x, &m, FIV_FUNC_E1, &err);
        FIV_CHECK(t, rc == 0, "%s", err.msg);
        if (rc) continue;
        FIV_CHECK(t, x.degree == 4 * sizes[i] + 1, "degree %ld", x.degree);
        long bad = 0, nonfinite = 0;
        for (long k = 0; k <= x.degree; k++) {
            if (!isfinite(x.mant[k])) nonfinite++;
            if (x.relerr[k] > x.relerr_bound[k]) bad++;
        }
        FIV_CHECK(t, nonfinite == 0, "%ld non-finite mantissas", nonfinite);
        FIV_CHECK(t, bad == 0, "N=%ld: %ld coefficients beyond their error bound", sizes[i], bad);
        FIV_CHECK(t, x.exp2[x.degree / 2] > 1100 || sizes[i] < 100, "expected exponents past double range");
        fiv_xpoly_clear(&x);
        fiv_model_clear(&m);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_charpoly");
    expansion_equals_modal_form(&t);
    faithful_to_precision(&t);
    degrees(&t);
    paper_degrees(&t);
    trimming(&t);
    double_expansion(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
