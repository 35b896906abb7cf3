/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Every evaluator's error bounds against a reference four times as precise (MPFR's tgeneric idea):
 * at random points — in an annulus of the roots, near poles, near roots, huge and tiny |s| — the
 * value an evaluator computes and the bound it claims for its error are compared with the exact
 * value, known to within a tiny radius from a 424-bit ball evaluation:
 *     |computed - exact| <= claimed error      (a claimed error that is ever too small fails)
 * for the double-double tier (eval_dd: both the modal form and the expansion) and the MPFR tier
 * (eval_mp at 128 bits, and the expansion's at 64 bits, whose Horner runs in long double). Near a root the computed value is all rounding, so there the claim is the
 * error bound itself; a bound made optimistic (a rounding constant too small, a dropped input
 * radius) fails here. The evaluators may decline a point (a pole): that is counted, not failed.
 * An evaluator's batch forms (eval_dd_many, newton_d_many, newton_dd_many) must give every point
 * exactly what the single-point form gives it, so the bounds checked here are the batch's too. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal_internal.h"
#include "xd.h"
#include "fiv/eval_modal.h"
#include "fiv/eval_poly.h"
#include "fiv/sources.h"
#include "fiv/evaluator.h"
#include "fiv/modal.h"
#include "fiv/rootset.h"
#include "testutil.h"

#define REF_PREC 424
#define POINTS 24 /* per evaluator and case, in one batch */

typedef struct {
    long points, declined, bad;
    long batched, batch_differs; /* points also run through the batch forms; those not identical */
    double worst;  /* log2 of the largest |computed - exact| / claimed error */
    mpfr_prec_t prec; /* eval_mp's precision (0: 128) */
} tally_t;

/* The exact p at z within the ball (c, r). */
typedef void (*reference_fn)(void *ctx, const mpc_t z, mpc_t c, mpfr_t r);

/* |computed - c| - r <= err? Records the ratio (|computed - c| - r) / err. */
static void judge(tally_t *tl, const mpc_t computed, const mpfr_t err, const mpc_t c, const mpfr_t r)
{
    mpc_t d;
    mpfr_t a;
    mpc_init2(d, 2 * REF_PREC);
    mpfr_init2(a, 64);
    mpc_sub(d, computed, c, MPC_RNDNN);
    mpc_abs(a, d, MPFR_RNDD);
    mpfr_sub(a, a, r, MPFR_RNDD);
    tl->points++;
    if (mpfr_sgn(a) > 0) {
        if (mpfr_cmp(a, err) > 0) tl->bad++;
        mpfr_div(a, a, err, MPFR_RNDU);
        double l = log2(mpfr_get_d(a, MPFR_RNDU));
        if (l > tl->worst) tl->worst = l;
    }
    mpc_clear(d);
    mpfr_clear(a);
}

/* One point through both tiers of ev. z is a double-double point (hi + lo), held exactly in zm. */
static void check_point(tally_t *dd, tally_t *mp, const fiv_eval_t *ev, reference_fn ref, void *rctx, fiv_ddc_t z)
{
    mpc_t zm, c, v, dv;
    mpfr_t r, err;
    mpc_init2(zm, 256);
    mpc_init2(c, REF_PREC);
    mpc_init2(v, 2 * REF_PREC);
    mpc_init2(dv, 128);
    mpfr_inits2(64, r, err, (mpfr_ptr)0);
    mpfr_set_d(mpc_realref(zm), z.re.hi, MPFR_RNDN);
    mpfr_add_d(mpc_realref(zm), mpc_realref(zm), z.re.lo, MPFR_RNDN);
    mpfr_set_d(mpc_imagref(zm), z.im.hi, MPFR_RNDN);
    mpfr_add_d(mpc_imagref(zm), mpc_imagref(zm), z.im.lo, MPFR_RNDN);
    ref(rctx, zm, c, r);
    fiv_eval_dd_t o;
    if (ev->eval_dd(ev->ctx, &z, &o) == 0) {
        mpfr_set_d(mpc_realref(v), o.p.re.hi, MPFR_RNDN);
        mpfr_add_d(mpc_realref(v), mpc_realref(v), o.p.re.lo, MPFR_RNDN);
        mpfr_set_d(mpc_imagref(v), o.p.im.hi, MPFR_RNDN);
        mpfr_add_d(mpc_imagref(v), mpc_imagref(v), o.p.im.lo, MPFR_RNDN);
        mpc_mul_2si(v, v, o.p_exp, MPC_RNDNN);
        fiv_xd_get_mpfr(err, o.err);
        judge(dd, v, err, c, r);
    } else {
        dd->declined++;
    }
    mpc_set_prec(v, mp->prec ? mp->prec : 128);
    mpc_set_prec(dv, mp->prec ? mp->prec : 128);
    if (ev->eval_mp(ev->ctx, zm, v, dv, err) == 0) judge(mp, v, err, c, r);
    else mp->declined++;
    mpc_clear(zm), mpc_clear(c), mpc_clear(v), mpc_clear(dv);
    mpfr_clears(r, err, (mpfr_ptr)0);
}

static fiv_ddc_t dd_point(fiv_test_t *t, double complex z)
{
    /* a low part too, so that the evaluators see genuine double-double input */
    fiv_ddc_t p = {{creal(z), creal(z) * fiv_test_uniform(t, -0x1p-54, 0x1p-54)},
                   {cimag(z), cimag(z) * fiv_test_uniform(t, -0x1p-54, 0x1p-54)}};
    return p;
}

static int same_dd(const fiv_eval_dd_t *a, const fiv_eval_dd_t *b)
{
    return memcmp(&a->p, &b->p, sizeof a->p) == 0 && a->p_exp == b->p_exp && memcmp(&a->err, &b->err, sizeof a->err) == 0 &&
           memcmp(&a->ub, &b->ub, sizeof a->ub) == 0 && memcmp(&a->dp, &b->dp, sizeof a->dp) == 0 &&
           a->at_noise == b->at_noise &&
           memcmp(&a->ratio, &b->ratio, sizeof a->ratio) == 0;
}

/* The batch forms against the single-point ones on the same points (in one batch, so that they run
 * in groups of the batch's width and in the remainder's path). */
static void check_batch(tally_t *dd, const fiv_eval_t *ev, const fiv_ddc_t *pts, long np)
{
    fiv_eval_dd_t one, many[POINTS];
    double complex z[POINTS], r1, rm[POINTS];
    int rc[POINTS], n1, nm[POINTS];
    if (ev->eval_dd_many) {
        ev->eval_dd_many(ev->ctx, pts, np, many, rc);
        for (long q = 0; q < np; q++) {
            int rc1 = ev->eval_dd(ev->ctx, &pts[q], &one);
            dd->batched++;
            dd->batch_differs += rc1 != rc[q] || (rc1 == 0 && !same_dd(&one, &many[q]));
        }
    }
    if (ev->newton_d_many) {
        for (long q = 0; q < np; q++) z[q] = CMPLX(pts[q].re.hi, pts[q].im.hi);
        ev->newton_d_many(ev->ctx, z, np, rm, nm, rc);
        for (long q = 0; q < np; q++) {
            int rc1 = ev->newton_d(ev->ctx, z[q], &r1, &n1);
            dd->batched++;
            dd->batch_differs += rc1 != rc[q] || (rc1 == 0 && (memcmp(&r1, &rm[q], sizeof r1) != 0 || n1 != nm[q]));
        }
    }
    if (ev->newton_dd_many) {
        for (long q = 0; q < np; q++) z[q] = CMPLX(pts[q].re.hi, pts[q].im.hi);
        ev->newton_dd_many(ev->ctx, z, np, rm, rc);
        for (long q = 0; q < np; q++) {
            int rc1 = ev->newton_dd(ev->ctx, z[q], &r1);
            dd->batched++;
            dd->batch_differs += rc1 != rc[q] || (rc1 == 0 && memcmp(&r1, &rm[q], sizeof r1) != 0);
        }
    }
}

/* Points of every kind around the roots w[0..nw) (certified beforehand) and the poles. */
static void check_points(fiv_test_t *t, tally_t *dd, tally_t *mp, const fiv_eval_t *ev, reference_fn ref, void *rctx,
                         const double complex *w, long nw, const double complex *poles, long np, double scale)
{
    fiv_ddc_t pts[POINTS];
    for (int q = 0; q < POINTS; q++) {
        double th = fiv_test_uniform(t, 0, FIV_TWO_PI);
        double complex u = cos(th) + I * sin(th), z;
        int kind = q % 6;
        if (kind == 0) z = scale * fiv_test_loguniform(t, 0.05, 20) * u;         /* the roots' annulus */
        else if (kind == 1 && np) z = poles[fiv_test_int(t, 0, np - 1)] * (1 + pow(10, -fiv_test_int(t, 2, 13)) * u);
        else if (kind == 2 || kind == 3 || (kind == 1 && !np))                   /* near a root */
            z = w[fiv_test_int(t, 0, nw - 1)] * (1 + pow(10, -fiv_test_int(t, 6, 31)) * u);
        else if (kind == 4) z = scale * fiv_test_loguniform(t, 1e4, 1e12) * u;   /* huge */
        else z = scale * fiv_test_loguniform(t, 1e-12, 1e-4) * u;               /* tiny */
        pts[q] = dd_point(t, z);
        check_point(dd, mp, ev, ref, rctx, pts[q]);
    }
    check_batch(dd, ev, pts, POINTS);
}

/* ---- the modal form: the reference is the 424-bit MPC-ball evaluation of the same F Pf ---- */

typedef struct {
    fiv_modal_shape_t sh;
    fiv_modal_pmp_t p;
    fiv_modal_work_mp_t w;
    fiv_cball_t s, pb;
} modal_ref_t;

static void modal_ref(void *ctx, const mpc_t z, mpc_t c, mpfr_t r)
{
    modal_ref_t *m = ctx;
    fiv_cball_set_mpc(&m->s, z);
    if (!fiv_modal_sums_mp(&m->p, &m->s, &m->w)) { /* on a pole: no reference */
        mpc_set_ui(c, 0, MPC_RNDNN);
        mpfr_set_inf(r, 1);
        return;
    }
    fiv_cball_mul(&m->pb, &m->w.F, &m->w.P);
    mpc_set(c, m->pb.c, MPC_RNDNN);
    mpfr_set(r, m->pb.r, MPFR_RNDU);
}

static void modal_cases(fiv_test_t *t, tally_t *dd, tally_t *mp)
{
    for (int trial = 0; trial < 36; trial++) {
        int kn_inf = trial & 1, kt_inf = (trial >> 1) & 1, eps_zero = (trial >> 2) & 1;
        fiv_func_t f = (fiv_func_t)(trial % 3);
        fiv_model_t m;
        fiv_test_random_model(t, &m, fiv_test_int(t, 1, 10), kn_inf, kt_inf, eps_zero);
        fiv_eval_t ev;
        fiv_err_t err;
        fiv_roots_t roots;
        fiv_roots_opts_t o;
        fiv_roots_opts_default(&o);
        if (fiv_eval_modal_init(&ev, &m, f, &err)) { /* declined (p(0) = 0, no roots ...) */
            fiv_model_clear(&m);
            continue;
        }
        if (fiv_roots_find(&roots, &ev, &o, &err) == 0) {
            modal_ref_t R;
            fiv_modal_shape_init(&R.sh, &m, f, &err);
            fiv_modal_pmp_init(&R.p, &m, f, R.sh.pole, R.sh.inert, REF_PREC);
            fiv_modal_work_mp_init(&R.w, REF_PREC);
            fiv_cball_init(&R.s, REF_PREC);
            fiv_cball_init(&R.pb, REF_PREC);
            double complex *w = malloc(sizeof(double complex) * (size_t)(roots.n + 1));
            double complex *poles = malloc(sizeof(double complex) * (2 * m.table.n + 1));
            for (long i = 0; i < roots.n; i++) w[i] = mpc_get_dc(roots.r[i].z, MPC_RNDNN);
            fiv_uncoupled_poles(poles, &m);
            ev.prepare(ev.ctx, 128, &err);
            check_points(t, dd, mp, &ev, modal_ref, &R, w, roots.n, poles, 2 * (long)m.table.n,
                         FIV_TWO_PI * m.table.modes[0].f_hz.d);
            free(w);
            free(poles);
            fiv_cball_clear(&R.s), fiv_cball_clear(&R.pb);
            fiv_modal_work_mp_clear(&R.w);
            fiv_modal_pmp_clear(&R.p);
            fiv_modal_shape_clear(&R.sh);
            fiv_roots_clear(&roots);
        }
        fiv_eval_clear(&ev);
        fiv_model_clear(&m);
    }
}

/* ---- expanded coefficients: the reference is Horner at 848 bits on the same exact coefficients ---- */

static void horner_ref(void *ctx, const mpc_t z, mpc_t c, mpfr_t r)
{
    const fiv_cpoly_t *p = ctx;
    mpc_t v;
    mpc_init2(v, 2 * REF_PREC);
    mpc_set_ui(v, 0, MPC_RNDNN);
    for (long k = p->degree; k >= 0; k--) {
        mpc_mul(v, v, z, MPC_RNDNN);
        mpc_add(v, v, p->c[k], MPC_RNDNN);
    }
    mpc_set(c, v, MPC_RNDNN);
    /* 2n roundings at 848 bits and the last one at 424, each within 2^-847 of sum |c_k||z|^k: far
     * below anything an evaluator claims; bounded generously by 2^-400 |v| + 2^-800 (|z| + 1)^n max|c_k| */
    mpfr_t a, zz;
    mpfr_inits2(64, a, zz, (mpfr_ptr)0);
    mpc_abs(a, c, MPFR_RNDU);
    mpfr_mul_2si(r, a, -400, MPFR_RNDU);
    mpc_abs(zz, z, MPFR_RNDU);
    mpfr_add_ui(zz, zz, 1, MPFR_RNDU);
    mpfr_pow_ui(zz, zz, (unsigned long)p->degree, MPFR_RNDU);
    mpfr_mul_2si(zz, zz, -780, MPFR_RNDU);
    mpfr_add(r, r, zz, MPFR_RNDU);
    mpfr_clears(a, zz, (mpfr_ptr)0);
    mpc_clear(v);
}

static void expanded_cases(fiv_test_t *t, tally_t *dd, tally_t *mp, tally_t *mp64)
{
    for (int trial = 0; trial < 30; trial++) {
        long n = fiv_test_int(t, 2, 40);
        double complex *w = malloc(sizeof(double complex) * (size_t)n);
        double scale = fiv_test_loguniform(t, 1e-3, 1e5);
        for (long i = 0; i < n; i++) { /* some close pairs and conjugates, like the models' roots */
            double complex z = scale * fiv_test_loguniform(t, 0.1, 10) * cexp(I * fiv_test_uniform(t, 0, FIV_TWO_PI));
            if (i > 0 && fiv_test_uniform(t, 0, 1) < 0.3) z = w[i - 1] * (1 + 1e-8 * fiv_test_uniform(t, -1, 1));
            if (i > 0 && trial % 2 && fiv_test_uniform(t, 0, 1) < 0.5) z = conj(w[i - 1]);
            w[i] = z;
        }
        fiv_cpoly_t p;
        fiv_test_poly_from_roots(&p, w, n, 64 * (n + 2));
        fiv_fixed_source_t fs;
        fiv_coef_source_t src;
        fiv_fixed_source_init(&fs, &src, &p, "test polynomial");
        fiv_eval_t ev;
        fiv_err_t err;
        if (fiv_eval_poly_init(&ev, &src, &err) == 0) {
            ev.prepare(ev.ctx, 128, &err);
            check_points(t, dd, mp, &ev, horner_ref, &fs.p, w, n, NULL, 0, scale);
            /* at 64 bits, where the Horner runs in long double (poly_ld.h) on z rounded to 64 bits */
            tally_t again = *dd;
            ev.prepare(ev.ctx, 64, &err);
            check_points(t, &again, mp64, &ev, horner_ref, &fs.p, w, n, NULL, 0, scale);
            fiv_eval_clear(&ev);
        }
        fiv_fixed_source_clear(&fs);
        fiv_cpoly_clear(&p);
        free(w);
    }
}

static void report(fiv_test_t *t, const char *what, const tally_t *tl)
{
    printf("%s: %ld points, %ld declined, %ld with an error above its bound; worst error/bound 2^%.1f; %ld through the batch forms\n", what,
           tl->points, tl->declined, tl->bad, tl->worst, tl->batched);
    FIV_CHECK(t, tl->bad == 0, "%s: %ld points where the computed value is farther from the exact one than claimed",
              what, tl->bad);
    FIV_CHECK(t, tl->points > 100, "%s: only %ld points judged", what, tl->points);
    FIV_CHECK(t, tl->batch_differs == 0, "%s: %ld of %ld points where a batch form differs from the single-point one",
              what, tl->batch_differs, tl->batched);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_eval_bounds");
    tally_t mdd = {0, 0, 0, 0, 0, -INFINITY, 0}, mmp = mdd, edd = mdd, emp = mdd, emp64 = mdd;
    emp64.prec = 64;
    modal_cases(&t, &mdd, &mmp);
    expanded_cases(&t, &edd, &emp, &emp64);
    report(&t, "modal form, double-double", &mdd);
    report(&t, "modal form, MPFR at 128 bits", &mmp);
    report(&t, "expanded, double-double", &edd);
    report(&t, "expanded, MPFR at 128 bits", &emp);
    report(&t, "expanded, MPFR at 64 bits", &emp64);
    /* the expansion has both batch forms: they must have been exercised */
    FIV_CHECK(&t, edd.batched > 100, "expanded: only %ld points through the batch forms", edd.batched);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
