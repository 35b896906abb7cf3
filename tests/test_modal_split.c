/* SPDX-License-Identifier: GPL-3.0-or-later */
/* E1's double pole split off in the modal sums (modal_sums.h), on a table of the dense family's shape:
 * every fourth mode of tests/data/dense128_digits40.csv (32 modes, 8 of them pin modes of rank one but
 * for their 40th digit, so det = a11 a22 - a12^2 is some 1e-40 of a11 a22). Two properties:
 *  - the forms agree: next to each mode's pole (1e-8 to 1e-26 of |pole| away) the double-double ball of
 *    F meets the 512-bit MPC ball at the same exact point (a rigorous bound cannot miss the other);
 *  - Pf = prod den_j^pole_j stays sharp off the axes: its ball's radius relative to its value grows by
 *    about one rounding per product (at most (2N + 2) 2^-94 after its 2N products at z = -93441 - 93097i;
 *    with |re| + |im| for the moduli it grew by up to 2 per product, 2.7e-24 here, 1e99 at 1000 modes,
 *    where it joined every disc into one); the same of the MPC form at 512 bits, against 2^-406 of that;
 *  - the cure: every root of p_E1 is certified to 16 digits in the floating-point tier (no MPFR, at most
 *    106 bits; before the split, G formed as A B - S12^2 carried a12's rounding in a11 a22 / den^2, the
 *    solve went to 320 bits and the tier certified none of the 129), and every disc holds the root an
 *    independent solve finds: the faithful expansion (never the modal sums), MPFR only, 24 digits. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/evaluator.h"
#include "fiv/model.h"
#include "fiv/solve.h"
#include "modal_internal.h"
#include "testutil.h"

/* the table's comment and header lines and every fourth mode row */
static int read_quarter(fiv_table_t *tb, fiv_err_t *err)
{
    FILE *f = fopen(FIV_SOURCE_DIR "/tests/data/dense128_digits40.csv", "r");
    if (!f) return -1;
    char line[512], *text = calloc(1, 65536);
    size_t len = 0;
    long row = 0;
    while (text && fgets(line, sizeof line, f)) {
        int is_mode = strncmp(line, "pin,", 4) == 0 || strncmp(line, "disc,", 5) == 0;
        if (is_mode && row++ % 4 != 0) continue;
        size_t k = strlen(line);
        if (len + k >= 65536) break;
        memcpy(text + len, line, k);
        len += k;
    }
    fclose(f);
    int rc = text ? fiv_table_parse(tb, text, len, "dense32_digits40", err) : -1;
    free(text);
    return rc;
}

/* the exact point pole_j (1 + i delta) as double-double, from the pole at 256 bits */
static fiv_ddc_t near_pole(const fiv_mode_t *md, double delta, mpc_t z)
{
    mpfr_t rad, t;
    mpfr_init2(rad, 64);
    mpfr_init2(t, 256);
    fiv_modal_pole_mp(z, rad, md, 1);
    mpc_t w;
    mpc_init2(w, 256);
    mpfr_mul_d(mpc_imagref(w), mpc_realref(z), delta, MPFR_RNDN);
    mpfr_mul_d(mpc_realref(w), mpc_imagref(z), -delta, MPFR_RNDN);
    mpc_add(z, z, w, MPC_RNDNN); /* z (1 + i delta) */
    fiv_ddc_t s;
    s.re.hi = mpfr_get_d(mpc_realref(z), MPFR_RNDN);
    mpfr_sub_d(t, mpc_realref(z), s.re.hi, MPFR_RNDN);
    s.re.lo = mpfr_get_d(t, MPFR_RNDN);
    s.im.hi = mpfr_get_d(mpc_imagref(z), MPFR_RNDN);
    mpfr_sub_d(t, mpc_imagref(z), s.im.hi, MPFR_RNDN);
    s.im.lo = mpfr_get_d(t, MPFR_RNDN);
    /* z = the double-double point exactly */
    mpfr_set_d(mpc_realref(z), s.re.hi, MPFR_RNDN);
    mpfr_add_d(mpc_realref(z), mpc_realref(z), s.re.lo, MPFR_RNDN);
    mpfr_set_d(mpc_imagref(z), s.im.hi, MPFR_RNDN);
    mpfr_add_d(mpc_imagref(z), mpc_imagref(z), s.im.lo, MPFR_RNDN);
    mpc_clear(w);
    mpfr_clear(rad);
    mpfr_clear(t);
    return s;
}

/* the double-double and the 512-bit balls of F near every mode's pole: how many points fail to meet */
static long forms_disagree(const fiv_model_t *m, long *evaluated)
{
    fiv_err_t err;
    fiv_modal_shape_t sh;
    fiv_modal_pdd_t pdd;
    fiv_modal_pmp_t pmp;
    if (fiv_modal_shape_init(&sh, m, FIV_FUNC_E1, &err)) return -1;
    fiv_modal_pdd_init(&pdd, m, FIV_FUNC_E1, sh.pole, sh.inert);
    fiv_modal_pmp_init(&pmp, m, FIV_FUNC_E1, sh.pole, sh.inert, 512);
    fiv_modal_work_mp_t w;
    fiv_modal_work_mp_init(&w, 512);
    fiv_cball_t s;
    fiv_cball_init(&s, 512);
    mpc_t z, d;
    mpc_init2(z, 512);
    mpc_init2(d, 512);
    mpfr_t a;
    mpfr_init2(a, 64);
    long bad = 0;
    const double deltas[] = {1e-8, 1e-14, 1e-20, 1e-26};
    for (long j = 0; j < sh.n; j++) {
        for (int q = 0; q < 4; q++) {
            fiv_ddb_t sd = fiv_ddb_exact(near_pole(&m->table.modes[j], deltas[q], z));
            fiv_modal_out_dd_t o;
            fiv_cball_set_mpc(&s, z);
            if (!fiv_modal_sums_dd(&pdd, &sd, &o) || !fiv_modal_sums_mp(&pmp, &s, &w)) continue;
            (*evaluated)++;
            mpfr_set_d(mpc_realref(d), o.F.c.re.hi, MPFR_RNDN);
            mpfr_add_d(mpc_realref(d), mpc_realref(d), o.F.c.re.lo, MPFR_RNDN);
            mpfr_set_d(mpc_imagref(d), o.F.c.im.hi, MPFR_RNDN);
            mpfr_add_d(mpc_imagref(d), mpc_imagref(d), o.F.c.im.lo, MPFR_RNDN);
            mpc_sub(d, d, w.F.c, MPC_RNDNN);
            mpc_abs(a, d, MPFR_RNDD);
            mpfr_sub(a, a, w.F.r, MPFR_RNDD);
            bad += mpfr_cmp_d(a, o.F.r) > 0;
        }
    }
    mpfr_clear(a);
    mpc_clear(z);
    mpc_clear(d);
    fiv_cball_clear(&s);
    fiv_modal_work_mp_clear(&w);
    fiv_modal_pmp_clear(&pmp);
    fiv_modal_pdd_clear(&pdd);
    fiv_modal_shape_clear(&sh);
    return bad;
}

/* Pf's relative radius at a point off the axes in double-double (returned) and, times 2^406, at 512
 * bits (rel_mp), and its product count */
static double pole_factor_rel(const fiv_model_t *m, long *products, double *rel_mp)
{
    fiv_err_t err;
    fiv_modal_shape_t sh;
    fiv_modal_pdd_t pdd;
    if (fiv_modal_shape_init(&sh, m, FIV_FUNC_E1, &err)) return INFINITY;
    fiv_modal_pdd_init(&pdd, m, FIV_FUNC_E1, sh.pole, sh.inert);
    *products = 0;
    for (long j = 0; j < sh.n; j++) *products += sh.pole[j];
    fiv_ddb_t s = fiv_ddb_exact(fiv_ddc_d(-93440.7, -93097.1));
    fiv_modal_out_dd_t o;
    double rel = fiv_modal_sums_dd(&pdd, &s, &o) ? o.Pm.r / fiv_ddc_abs_down(o.Pm.c) : INFINITY;
    fiv_modal_pdd_clear(&pdd);
    /* the MPC form at 512 bits, its relative radius scaled by 2^406 to compare with the same bound */
    fiv_modal_pmp_t pmp;
    fiv_modal_work_mp_t w;
    fiv_cball_t sm;
    fiv_modal_pmp_init(&pmp, m, FIV_FUNC_E1, sh.pole, sh.inert, 512);
    fiv_modal_work_mp_init(&w, 512);
    fiv_cball_init(&sm, 512);
    mpc_t z;
    mpc_init2(z, 53);
    mpc_set_d_d(z, -93440.7, -93097.1, MPC_RNDNN);
    fiv_cball_set_mpc(&sm, z);
    mpfr_t a;
    mpfr_init2(a, 64);
    if (fiv_modal_sums_mp(&pmp, &sm, &w)) {
        mpc_abs(a, w.P.c, MPFR_RNDD);
        mpfr_div(a, w.P.r, a, MPFR_RNDU);
        mpfr_mul_2si(a, a, 406, MPFR_RNDU);
        *rel_mp = mpfr_get_d(a, MPFR_RNDU);
    }
    mpfr_clear(a);
    mpc_clear(z);
    fiv_cball_clear(&sm);
    fiv_modal_work_mp_clear(&w);
    fiv_modal_pmp_clear(&pmp);
    fiv_modal_shape_clear(&sh);
    return rel;
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_modal_split");
    fiv_err_t err;
    fiv_table_t tb;
    fiv_model_t m;
    fiv_contact_t c;
    fiv_test_dense_contact(&c);
    int ok = !read_quarter(&tb, &err) && !fiv_model_init(&m, &tb, &c, &err);
    FIV_CHECK(&t, ok && m.table.n == 32, "the 32-mode table reads");
    if (!ok) return fiv_test_end(&t);
    long evaluated = 0, bad = forms_disagree(&m, &evaluated);
    FIV_CHECK(&t, bad == 0 && evaluated >= 32 * 3, "double-double meets MPC next to every pole (%ld of %ld points do not)",
              bad, evaluated);
    long products = 0;
    double rel_mp = INFINITY, rel = pole_factor_rel(&m, &products, &rel_mp);
    FIV_CHECK(&t, products > 32 && rel <= (double)(products + 2) * 0x1p-94,
              "Pf's ball off the axes: relative radius %.3g after %ld products", rel, products);
    FIV_CHECK(&t, rel_mp <= (double)(products + 2) * 0x1p-94, "the same at 512 bits: %.3g 2^-406", rel_mp);
    fiv_roots_t r, ref;
    int rc = fiv_test_solve_with_reference(&r, &ref, &m, FIV_EVAL_EXPANDED);
    FIV_CHECK(&t, !rc, "solves (modal form, 16 digits; the reference, the expansion in MPFR, 24 digits)");
    if (!rc) {
        long certified = fiv_test_count_ok(&r);
        FIV_CHECK(&t, r.n == 129 && certified == r.n, "degree 129, every root certified to 16 digits (%ld of %ld)",
                  certified, r.n);
        FIV_CHECK(&t, r.fp_certified == r.n && r.prec_max <= 106,
                  "every root certified in floating point (%ld of %ld; precision up to %ld bits)", r.fp_certified, r.n,
                  (long)r.prec_max);
        FIV_CHECK(&t, ref.n == r.n, "the expansion's reference has every root (%ld of %ld)", ref.n, r.n);
        fiv_test_check_discs_clear(&t, &r, &ref);
    }
    fiv_model_clear(&m);
    fiv_table_clear(&tb);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
