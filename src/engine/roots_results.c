/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The engine's results (roots.h): the rows of fiv_roots_t filled from the final state and discs (real
 * roots proven, clusters' enclosing discs, condition numbers), the rows that need no iteration (exact
 * zeros, an evaluator's known roots), and their release and order. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "roots_state.h"
#include "xd.h"

/* Real roots: an isolated disc whose centre moved onto the real axis, enlarged by the move, that still
 * meets no other disc holds a root equal to its own conjugate. */
static void mark_real(fiv_roots_t *out, fiv_state_t *s, fiv_discs_t *d)
{
    mpc_t c;
    mpfr_t r, ai;
    mpc_init2(c, s->prec);
    mpfr_inits2(64, r, ai, (mpfr_ptr)0);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        if (d->comp_size[i] != 1 || !mpfr_number_p(d->radius[i])) continue;
        mpfr_abs(ai, mpc_imagref(s->z[i]), MPFR_RNDU);
        if (mpfr_cmp(ai, d->radius[i]) > 0) continue;
        mpfr_add(r, d->radius[i], ai, MPFR_RNDU);
        mpc_set_prec(c, fiv_mpc_prec(s->z[i]));
        mpc_set_fr(c, mpc_realref(s->z[i]), MPC_RNDNN);
        if (fiv_discs_meets_other(d, s->z, c, r, d->comp[i])) continue;
        mpc_set(root->z, c, MPC_RNDNN);
        mpfr_set(root->radius, r, MPFR_RNDU);
        root->is_real = 1;
    }
    mpc_clear(c);
    mpfr_clears(r, ai, (mpfr_ptr)0);
}

/* cond = sum |c_k| |z|^k / (|z| |p'(z)|) from the evaluator's magnitudes. */
static double cond_number(const fiv_eval_t *ev, const mpc_t z, const mpfr_t dpabs)
{
    if (!ev->abs_eval || !(mpfr_sgn(dpabs) > 0)) return NAN;
    mpfr_t a;
    mpfr_init2(a, 64);
    mpc_abs(a, z, MPFR_RNDN);
    fiv_xd_t az = fiv_xd_from_mpfr(a, 1), den;
    mpfr_mul(a, a, dpabs, MPFR_RNDN);
    den = fiv_xd_from_mpfr(a, 0);
    mpfr_clear(a);
    fiv_xd_t num = ev->abs_eval(ev->ctx, az);
    if (num.m == 0 || den.m == 0 || !isfinite(num.m) || !isfinite(den.m)) return NAN;
    return ldexp(num.m / den.m, (int)(num.e - den.e > 2000 ? 2000 : num.e - den.e < -2000 ? -2000 : num.e - den.e));
}

void fiv_results_fill(fiv_roots_t *out, fiv_state_t *s, fiv_discs_t *d, const fiv_eval_t *ev,
                         const fiv_roots_opts_t *o)
{
    mpc_t c;
    mpfr_t R;
    mpc_init2(c, s->prec);
    mpfr_init2(R, 64);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        mpc_set_prec(root->z, fiv_mpc_prec(s->z[i]));
        mpc_set(root->z, s->z[i], MPC_RNDNN);
        mpc_set_prec(root->approx, fiv_mpc_prec(s->z[i]));
        mpc_set(root->approx, s->z[i], MPC_RNDNN);
        mpfr_set(root->radius, d->radius[i], MPFR_RNDU);
        root->cluster_size = d->comp_size[i];
        root->gon = s->cluster[i] > 0 ? s->cluster[i] : 0;
        root->is_real = 0;
        root->cond = o->want_cond ? cond_number(ev, s->z[i], s->dpabs[i]) : NAN;
    }
    if (ev->is_real && !o->keep_centres) mark_real(out, s, d);
    for (long i = 0; i < s->n; i++) {
        fiv_root_t *root = &out->r[i];
        if (d->comp_size[i] == 1) {
            root->digits = fiv_disc_digits(root->z, root->radius);
            int ok = mpfr_number_p(root->radius) &&
                     (o->goal == FIV_GOAL_ISOLATE || root->digits >= fiv_want_digits(o, i));
            root->status = ok ? FIV_ROOT_OK : FIV_ROOT_UNCERTIFIED;
        } else {
            mpc_set_prec(c, s->prec > 64 ? s->prec : 64);
            fiv_component_disc(c, R, s, d, d->comp[i]);
            int isolated = mpfr_number_p(R) && !fiv_discs_meets_other(d, s->z, c, R, d->comp[i]);
            mpc_set_prec(root->z, fiv_mpc_prec(c));
            mpc_set(root->z, c, MPC_RNDNN);
            mpfr_set(root->radius, R, MPFR_RNDU);
            root->digits = fiv_disc_digits(root->z, root->radius);
            root->status = isolated ? FIV_ROOT_CLUSTER : FIV_ROOT_UNCERTIFIED;
        }
    }
    mpc_clear(c);
    mpfr_clear(R);
}

/* ---- results ---- */

static int results_init(fiv_roots_t *out, long total)
{
    memset(out, 0, sizeof *out);
    out->r = calloc((size_t)(total > 0 ? total : 1), sizeof(fiv_root_t));
    if (!out->r) return FIV_ENOMEM;
    out->n = total;
    for (long i = 0; i < total; i++) {
        mpc_init2(out->r[i].z, 64);
        mpc_set_ui(out->r[i].z, 0, MPC_RNDNN);
        mpc_init2(out->r[i].approx, 64);
        mpc_set_ui(out->r[i].approx, 0, MPC_RNDNN);
        mpfr_init2(out->r[i].radius, 64);
        mpfr_set_zero(out->r[i].radius, 1);
        out->r[i].status = FIV_ROOT_OK;
        out->r[i].cluster_size = 1;
        out->r[i].digits = INFINITY;
        out->r[i].is_real = 1;
        out->r[i].cond = NAN;
    }
    out->prec_max = 53;
    return FIV_OK;
}

/* Orders known rows by their discs (centre, then radius), so that rows sharing one disc are adjacent. */
static int cmp_disc(const void *a, const void *b)
{
    const fiv_root_t *x = *(const fiv_root_t *const *)a, *y = *(const fiv_root_t *const *)b;
    int c = mpfr_cmp(mpc_realref(x->z), mpc_realref(y->z));
    if (!c) c = mpfr_cmp(mpc_imagref(x->z), mpc_imagref(y->z));
    return c ? c : mpfr_cmp(x->radius, y->radius);
}

/* Known rows that print one disc hold one multiple root: two modes with the same pole (a doublet
 * split into two rank-one modes of one frequency and damping) each give it as a simple root, and
 * printed so each would claim a disc holding two roots to hold one. The rows of a disc are as many as
 * the roots in it (rows repeat per multiplicity), so each gets that count as its cluster size. */
static int merge_shared_discs(fiv_root_t *rows, long k)
{
    if (k < 2) return FIV_OK;
    fiv_root_t **by = malloc(sizeof *by * (size_t)k);
    if (!by) return FIV_ENOMEM;
    for (long i = 0; i < k; i++) by[i] = &rows[i];
    qsort(by, (size_t)k, sizeof *by, cmp_disc);
    for (long lo = 0, hi; lo < k; lo = hi) {
        for (hi = lo + 1; hi < k && cmp_disc(&by[lo], &by[hi]) == 0; hi++) continue;
        if (hi - lo > by[lo]->cluster_size)
            for (long i = lo; i < hi; i++) by[i]->cluster_size = hi - lo;
    }
    free(by);
    return FIV_OK;
}

/* The rows that need no iteration: exact zero roots (radius 0, real, from results_init) after the
 * iterated ones, then the evaluator's known roots. */
static int known_rows(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    /* exact zero roots follow the iterated ones: radius 0, real (already so from results_init), all k
     * of them in the one point disc D(0, 0), reported as any multiple root is: a cluster of size k (ok
     * when simple); then the evaluator's known roots */
    for (long i = 0; i < ev->zero_roots; i++) {
        out->r[ev->degree + i].cluster_size = ev->zero_roots;
        out->r[ev->degree + i].status = ev->zero_roots > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
    }
    fiv_root_t *known = &out->r[ev->degree + ev->zero_roots];
    for (long i = 0; i < ev->known_roots; i++) {
        fiv_root_t *r = &known[i];
        mpc_set_prec(r->z, (mpfr_prec_t)((double)o->digits * FIV_LOG2_10) + 64);
        int rc = ev->known_root(ev->ctx, i, r->z, r->radius, &r->cluster_size);
        if (rc) return fiv_err_set(err, rc, "out of memory computing a known root");
        mpc_set_prec(r->approx, fiv_mpc_prec(r->z));
        mpc_set(r->approx, r->z, MPC_RNDNN);
        r->digits = fiv_disc_digits(r->z, r->radius);
        r->is_real = mpfr_zero_p(mpc_imagref(r->z)) != 0;
    }
    if (merge_shared_discs(known, ev->known_roots)) return fiv_err_set(err, FIV_ENOMEM, "out of memory (known roots)");
    for (long i = 0; i < ev->known_roots; i++) {
        fiv_root_t *r = &known[i];
        r->status = r->cluster_size > 1 ? FIV_ROOT_CLUSTER : FIV_ROOT_OK;
        if (o->goal == FIV_GOAL_DIGITS && r->digits < (double)o->digits) r->status = FIV_ROOT_UNCERTIFIED;
    }
    return FIV_OK;
}

int fiv_results_begin(fiv_roots_t *out, const fiv_eval_t *ev, const fiv_roots_opts_t *o, fiv_err_t *err)
{
    if (o->goal == FIV_GOAL_DIGITS && o->digits < 1)
        return fiv_err_set(err, FIV_EINPUT, "--digits must be at least 1");
    if (results_init(out, ev->degree + ev->zero_roots + ev->known_roots))
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", ev->degree);
    int rc = known_rows(out, ev, o, err);
    if (rc) fiv_roots_clear(out);
    return rc;
}

void fiv_roots_clear(fiv_roots_t *r)
{
    for (long i = 0; i < r->n; i++) {
        mpc_clear(r->r[i].z);
        mpc_clear(r->r[i].approx);
        mpfr_clear(r->r[i].radius);
    }
    free(r->r);
    r->r = NULL;
    r->n = 0;
}

static int cmp_root(const void *a, const void *b)
{
    const fiv_root_t *x = a, *y = b;
    int c = mpfr_cmp(mpc_imagref(x->z), mpc_imagref(y->z));
    if (c) return c;
    return mpfr_cmp(mpc_realref(x->z), mpc_realref(y->z));
}

void fiv_roots_sort(fiv_roots_t *r) { qsort(r->r, (size_t)r->n, sizeof(fiv_root_t), cmp_root); }
