/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Roots on the modal form (eval_modal.h) against roots of the expanded polynomial (eval_poly.h). */
#include <math.h>
#include <stdlib.h>

#include "fiv/charpoly.h"
#include "fiv/eval_modal.h"
#include "fiv/modal.h"
#include "testutil.h"

static int solve_expanded(fiv_roots_t *r, const fiv_model_t *m, fiv_func_t f, long digits)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    return fiv_test_solve_model(r, m, f, &o);
}

static int solve_modal(fiv_roots_t *r, const fiv_model_t *m, fiv_func_t f, long digits, int double_only)
{
    fiv_eval_t ev;
    fiv_err_t err;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    o.double_only = double_only;
    if (fiv_eval_modal_init(&ev, m, f, &err)) {
        fprintf(stderr, "modal: %s\n", err.msg);
        return -1;
    }
    int rc = fiv_roots_find(r, &ev, &o, &err);
    fiv_eval_clear(&ev);
    return rc;
}

/* One-to-one: each root of a has a root of b whose disc meets its own (greedy, nearest first).
 * Returns the number of roots of a without a partner. */
static long unmatched(const fiv_roots_t *a, const fiv_roots_t *b)
{
    char *used = calloc((size_t)b->n + 1, 1);
    long miss = 0;
    mpc_t d;
    mpfr_t dist, sum;
    mpc_init2(d, 512);
    mpfr_inits2(64, dist, sum, (mpfr_ptr)0);
    for (long i = 0; i < a->n; i++) {
        long best = -1;
        double bestd = INFINITY;
        for (long j = 0; j < b->n; j++) {
            if (used[j]) continue;
            mpc_sub(d, a->r[i].z, b->r[j].z, MPC_RNDNN);
            mpc_abs(dist, d, MPFR_RNDD);
            mpfr_add(sum, a->r[i].radius, b->r[j].radius, MPFR_RNDU);
            if (mpfr_cmp(dist, sum) <= 0 && mpfr_get_d(dist, MPFR_RNDN) < bestd)
                best = j, bestd = mpfr_get_d(dist, MPFR_RNDN);
        }
        if (best < 0) miss++;
        else used[best] = 1;
    }
    mpc_clear(d);
    mpfr_clears(dist, sum, (mpfr_ptr)0);
    free(used);
    return miss;
}

static long count_status(const fiv_roots_t *r, fiv_root_status_t s)
{
    long k = 0;
    for (long i = 0; i < r->n; i++) k += r->r[i].status == s;
    return k;
}

/* Property: the modal form's certified roots and the expanded solver's certified roots are the same
 * roots (discs meet one to one), all ok, for random models of every contact case, N from 1 to 24 and
 * one of 40. */
static void modal_equals_expanded(fiv_test_t *t)
{
    for (int trial = 0; trial < 26; trial++) {
        int kn_inf = trial & 1, kt_inf = (trial >> 1) & 1, eps0 = (trial >> 2) & 1;
        fiv_func_t f = (fiv_func_t)(trial % 3);
        long n = trial == 25 ? 40 : fiv_test_int(t, 1, trial < 16 ? 8 : 24);
        fiv_model_t m;
        fiv_test_random_model(t, &m, n, kn_inf, kt_inf, eps0);
        fiv_roots_t a, b;
        if (solve_modal(&a, &m, f, 16, 0) == 0 && solve_expanded(&b, &m, f, 16) == 0) {
            FIV_CHECK(t, a.n == b.n, "trial %d: %ld modal roots, %ld expanded", trial, a.n, b.n);
            long miss = unmatched(&a, &b);
            FIV_CHECK(t, miss == 0, "trial %d (%s, N=%ld, kn_inf=%d kt_inf=%d eps0=%d): %ld modal roots match no "
                      "expanded root", trial, fiv_func_name(f), n, kn_inf, kt_inf, eps0, miss);
            FIV_CHECK(t, count_status(&a, FIV_ROOT_OK) == a.n, "trial %d: %ld of %ld modal roots ok", trial,
                      count_status(&a, FIV_ROOT_OK), a.n);
            fiv_roots_clear(&a);
            fiv_roots_clear(&b);
        } else {
            FIV_CHECK(t, 0, "trial %d: a solve failed", trial);
        }
        fiv_model_clear(&m);
    }
}

/* Property: the closed-form leading coefficient equals the expansion's, in every contact case. */
static void closed_form_lead(fiv_test_t *t)
{
    for (int c = 0; c < 8; c++)
        for (int fi = 0; fi < 3; fi++) {
            fiv_model_t m;
            fiv_test_random_model(t, &m, fiv_test_int(t, 1, 6), c & 1, (c >> 1) & 1, (c >> 2) & 1);
            fiv_mpoly_t p;
            fiv_err_t err;
            fiv_charpoly_mp(&p, &m, (fiv_func_t)fi, 128, NULL, &err);
            mpfr_t lead, d;
            mpfr_inits2(128, lead, d, (mpfr_ptr)0);
            fiv_charpoly_lead(lead, &m, (fiv_func_t)fi);
            mpfr_sub(d, lead, p.c[p.degree], MPFR_RNDN);
            mpfr_div(d, d, p.c[p.degree], MPFR_RNDN);
            FIV_CHECK(t, fabs(mpfr_get_d(d, MPFR_RNDN)) < 1e-30, "case %d %s: closed-form lead off by %.3e", c,
                      fiv_func_name((fiv_func_t)fi), mpfr_get_d(d, MPFR_RNDN));
            FIV_CHECK(t, p.degree == fiv_charpoly_degree(&m, (fiv_func_t)fi), "case %d: degree", c);
            mpfr_clears(lead, d, (mpfr_ptr)0);
            fiv_mpoly_clear(&p);
            fiv_model_clear(&m);
        }
}

/* Degenerate models the modal form must handle, each against the expansion: two modes at exactly the
 * same frequency (a double pole of P), a mode with zero coefficients (its den divides p: roots exactly
 * on the pole, known in closed form), a rank-one mode in E1 (E1 P^2 carries its den: a pole-zero
 * cancellation). */
static void degenerate_modes(fiv_test_t *t)
{
    for (int kind = 0; kind < 5; kind++)
        for (int fi = 0; fi < 3; fi++) {
            fiv_model_t m;
            fiv_test_random_model(t, &m, 4, 0, 0, 0);
            fiv_mode_t *md = &m.table.modes[1];
            if (kind == 0) md->f_hz = m.table.modes[0].f_hz, md->zeta = m.table.modes[0].zeta;
            if (kind == 1) {
                fiv_num_parse(&md->a11, "0", NULL);
                fiv_num_parse(&md->a12, "0", NULL);
                fiv_num_parse(&md->a22, "0", NULL);
            }
            if (kind == 3) fiv_num_parse(&md->a22, "0", NULL); /* inert for E2 only */
            if (kind == 4) {                                    /* inert for D only */
                fiv_num_parse(&md->a11, "0", NULL);
                fiv_num_parse(&md->a12, "0", NULL);
            }
            if (kind == 2) {
                fiv_num_parse(&md->a11, "4", NULL);
                fiv_num_parse(&md->a12, "-6", NULL);
                fiv_num_parse(&md->a22, "9", NULL);
            }
            fiv_roots_t a, b;
            if (solve_modal(&a, &m, (fiv_func_t)fi, 16, 0) == 0 && solve_expanded(&b, &m, (fiv_func_t)fi, 16) == 0) {
                long miss = unmatched(&a, &b);
                FIV_CHECK(t, a.n == b.n && miss == 0, "degenerate kind %d %s: %ld vs %ld roots, %ld unmatched", kind,
                          fiv_func_name((fiv_func_t)fi), a.n, b.n, miss);
                fiv_roots_clear(&a);
                fiv_roots_clear(&b);
            } else {
                FIV_CHECK(t, 0, "degenerate kind %d %s: a solve failed", kind, fiv_func_name((fiv_func_t)fi));
            }
            fiv_model_clear(&m);
        }
}

/* The paper's global E1 (Table 1, kn = kt = 2e6, epsN0 = 10): the modal form in double alone gives
 * every root isolated with at least 12 certified digits, and those discs meet the exact roots', while
 * the monomial double pipeline cannot certify most of them (doc/model.md: 28 of 65 wrong by > 1e-6). */
static void paper_e1_double(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    fiv_roots_t d, x;
    if (solve_modal(&d, &m, FIV_FUNC_E1, 16, 1) == 0 && solve_expanded(&x, &m, FIV_FUNC_E1, 16) == 0) {
        long low = 0;
        for (long i = 0; i < d.n; i++) low += !(d.r[i].digits >= 12) || d.r[i].cluster_size != 1;
        FIV_CHECK(t, d.n == 65 && low == 0, "double modal E1: %ld of %ld roots below 12 certified digits", low, d.n);
        FIV_CHECK(t, unmatched(&d, &x) == 0, "double modal E1 discs miss %ld exact roots", unmatched(&d, &x));
        fiv_roots_clear(&d);
        fiv_roots_clear(&x);
    } else {
        FIV_CHECK(t, 0, "paper E1: a solve %s", "failed");
    }
    fiv_model_clear(&m);
}

/* Table 1's global model: D, E1 and E2 all certified to 16 digits in the floating-point tier (no
 * precision above 106 bits), E2 included, whose pin mode 1 (a22 = 0) is a known factor: evaluating at
 * its poles would fail. */
static void paper_fp_tier(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    for (int fi = 0; fi < 3; fi++) {
        fiv_roots_t r;
        if (solve_modal(&r, &m, (fiv_func_t)fi, 16, 0) == 0) {
            long ok = count_status(&r, FIV_ROOT_OK);
            FIV_CHECK(t, r.prec_max <= 106 && ok == r.n, "Table 1 %s: %ld of %ld ok, up to %ld bits",
                      fiv_func_name((fiv_func_t)fi), ok, r.n, (long)r.prec_max);
            fiv_roots_clear(&r);
        } else {
            FIV_CHECK(t, 0, "Table 1 %s: the modal solve failed", fiv_func_name((fiv_func_t)fi));
        }
    }
    fiv_model_clear(&m);
}

/* Property: the modal condition number bounds the first-order motion of every root when every model
 * parameter moves by a relative u (|dz| / |z| <= kappa_modal u, up to second order), and is not
 * vacuous: some root moves by a good fraction of its bound. */
static void modal_condition_bounds(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    fiv_roots_t a;
    if (solve_modal(&a, &m, FIV_FUNC_E1, 30, 0)) {
        FIV_CHECK(t, 0, "nominal solve %s", "failed");
        return;
    }
    fiv_modal_d_t md;
    fiv_modal_d_init(&md, &m, FIV_FUNC_E1);
    const double u = 1e-9;
    double worst = 0, best = 0;
    for (int trial = 0; trial < 4; trial++) {
        fiv_model_t v;
        fiv_err_t err;
        fiv_model_init(&v, &m.table, &m.c, &err);
        fiv_num_t *x[5 * 16 + 4];
        long k = 0;
        for (size_t j = 0; j < v.table.n; j++) {
            fiv_mode_t *q = &v.table.modes[j];
            x[k++] = &q->a11, x[k++] = &q->a12, x[k++] = &q->a22, x[k++] = &q->f_hz, x[k++] = &q->zeta;
        }
        x[k++] = &v.c.mu, x[k++] = &v.c.kn, x[k++] = &v.c.kt, x[k++] = &v.c.epsN0;
        for (long q = 0; q < k; q++) /* 1/k moves by -u when k moves by +u: same size */
            fiv_num_from_double(x[q], x[q]->d * (1 + u * (gsl_rng_uniform(t->rng) < 0.5 ? -1 : 1)));
        fiv_roots_t b;
        if (solve_modal(&b, &v, FIV_FUNC_E1, 30, 0) == 0) {
            for (long i = 0; i < a.n; i++) {
                double complex z = mpc_get_dc(a.r[i].z, MPC_RNDNN);
                double dmin = INFINITY;
                for (long j = 0; j < b.n; j++) dmin = fmin(dmin, cabs(mpc_get_dc(b.r[j].z, MPC_RNDNN) - z));
                double ratio = dmin / cabs(z) / (fiv_modal_cond_d(&md, z) * u);
                worst = fmax(worst, ratio);
                best = fmax(best, ratio);
            }
            fiv_roots_clear(&b);
        }
        fiv_model_clear(&v);
    }
    FIV_CHECK(t, worst <= 1.01, "a root moved %.3f times its modal-condition bound", worst);
    FIV_CHECK(t, best >= 0.05, "the modal-condition bound is loose everywhere (best ratio %.3f)", best);
    fiv_modal_d_clear(&md);
    fiv_roots_clear(&a);
    fiv_model_clear(&m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_modal_roots");
    closed_form_lead(&t);
    degenerate_modes(&t);
    paper_e1_double(&t);
    paper_fp_tier(&t);
    modal_condition_bounds(&t);
    modal_equals_expanded(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
