/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Certified roots as doubles (rootset.h): one place that drives the solver for the study tools. */
#include <complex.h> /* before mpc.h, for mpc_get_dc */
#include <math.h>
#include <stdlib.h>

#include "fiv/bounds.h"
#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/rootset.h"
#include "fiv/sources.h"
#include "fiv/stability.h"

static int alloc_set(fiv_rootset_t *rs, long n)
{
    rs->n = n;
    size_t k = (size_t)(n > 0 ? n : 1);
    rs->z = malloc(sizeof(double complex) * k);
    rs->radius = malloc(sizeof(double) * k);
    rs->status = malloc(sizeof(fiv_root_status_t) * k);
    if (rs->z && rs->radius && rs->status) return FIV_OK;
    fiv_rootset_clear(rs);
    return FIV_ENOMEM;
}

double fiv_root_to_double(double complex *zd, const mpc_t z, const mpfr_t r)
{
    *zd = mpc_get_dc(z, MPC_RNDNN);
    if (!mpfr_number_p(r)) return INFINITY;
    mpc_t c;
    mpfr_t d;
    mpc_init2(c, 53);
    mpfr_init2(d, 64);
    mpc_set_dc(c, *zd, MPC_RNDNN); /* exact */
    fiv_dist_upper(d, z, c);
    mpfr_add(d, d, r, MPFR_RNDU);
    double out = mpfr_get_d(d, MPFR_RNDU);
    mpc_clear(c);
    mpfr_clear(d);
    return out;
}

int fiv_rootset_solve_eval(fiv_rootset_t *rs, const fiv_eval_t *ev, const fiv_roots_opts_t *opts,
                           const double complex *start, long start_n, int axis, fiv_err_t *err)
{
    fiv_roots_opts_t o = *opts;
    mpc_t *st = NULL;
    if (start && start_n == ev->degree && ev->degree > 0) {
        st = malloc(sizeof(mpc_t) * (size_t)start_n);
        if (!st) return fiv_err_set(err, FIV_ENOMEM, "out of memory");
        for (long i = 0; i < start_n; i++) {
            mpc_init2(st[i], 53);
            mpc_set_dc(st[i], start[i], MPC_RNDNN);
        }
        o.start = st;
        o.start_n = start_n;
    } else {
        o.start = NULL, o.start_n = 0, o.digits_each = NULL; /* afresh: no root continues a start point */
    }
    fiv_roots_t r;
    int rc = fiv_roots_find(&r, ev, &o, err);
    if (!rc && axis) fiv_roots_prove_on_axis(&r, NULL, o.digits);
    if (st) {
        for (long i = 0; i < start_n; i++) mpc_clear(st[i]);
        free(st);
    }
    if (rc) return rc;
    if (alloc_set(rs, r.n)) rc = fiv_err_set(err, FIV_ENOMEM, "out of memory");
    else {
        rs->iterated = ev->degree;
        rs->prec_max = r.prec_max;
        for (long i = 0; i < r.n; i++) {
            rs->radius[i] = fiv_root_to_double(&rs->z[i], r.r[i].z, r.r[i].radius);
            rs->status[i] = r.r[i].status;
        }
    }
    fiv_roots_clear(&r);
    return rc;
}

/* The engine on ev for digits: fiv_rootset_solve_eval with the default options. */
static int solve_ev(fiv_rootset_t *rs, const fiv_eval_t *ev, long digits, const double complex *start, long start_n,
                    int axis, fiv_err_t *err)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
    return fiv_rootset_solve_eval(rs, ev, &o, start, start_n, axis, err);
}

static void rootset_empty(fiv_rootset_t *rs)
{
    rs->n = 0;
    rs->z = NULL, rs->radius = NULL, rs->status = NULL;
    rs->iterated = 0;
    rs->prec_max = 0;
}

int fiv_rootset_solve_source(fiv_rootset_t *rs, const fiv_coef_source_t *src, long digits,
                             const double complex *start, long start_n, fiv_err_t *err)
{
    rootset_empty(rs);
    if (src->degree <= 0) /* a constant has no roots (e.g. one mode, rigid contact, D): none to report */
        return alloc_set(rs, 0) ? fiv_err_set(err, FIV_ENOMEM, "out of memory") : FIV_OK;
    fiv_eval_t ev;
    int rc = fiv_eval_poly_init(&ev, src, err);
    if (rc) return rc;
    rc = solve_ev(rs, &ev, digits, start, start_n, 0, err);
    fiv_eval_clear(&ev);
    if (rc) fiv_rootset_clear(rs);
    return rc;
}

int fiv_rootset_solve(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long digits,
                      const double complex *start, long start_n, fiv_err_t *err)
{
    rootset_empty(rs);
    if (fiv_charpoly_degree(m, f) <= 0)
        return alloc_set(rs, 0) ? fiv_err_set(err, FIV_ENOMEM, "out of memory") : FIV_OK;
    fiv_eval_t ev;
    int rc = fiv_eval_model_init(&ev, m, f, FIV_EVAL_AUTO, NULL, NULL, err);
    if (rc) return rc;
    rc = solve_ev(rs, &ev, digits, start, start_n, fiv_model_axis_symmetric(m, f), err);
    fiv_eval_clear(&ev);
    if (rc) fiv_rootset_clear(rs);
    return rc;
}

void fiv_rootset_clear(fiv_rootset_t *rs)
{
    free(rs->z);
    free(rs->radius);
    free(rs->status);
    rs->z = NULL, rs->radius = NULL, rs->status = NULL;
    rs->n = 0;
}

long fiv_rootset_uncertified(const fiv_rootset_t *rs)
{
    long k = 0;
    for (long i = 0; i < rs->n; i++) k += rs->status[i] != FIV_ROOT_OK;
    return k;
}

typedef struct {
    double freq, growth;
    long i;
} by_freq_t;

static int cmp_by_freq(const void *a, const void *b)
{
    const by_freq_t *x = a, *y = b;
    if (x->freq != y->freq) return x->freq < y->freq ? -1 : 1;
    if (x->growth != y->growth) return x->growth < y->growth ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

int fiv_order_by_frequency(long *order, const double complex *z, long n)
{
    by_freq_t *k = malloc(sizeof *k * (size_t)(n > 0 ? n : 1));
    if (!k) return FIV_ENOMEM;
    for (long i = 0; i < n; i++) k[i] = (by_freq_t){cimag(z[i]), creal(z[i]), i};
    qsort(k, (size_t)n, sizeof *k, cmp_by_freq);
    for (long i = 0; i < n; i++) order[i] = k[i].i;
    free(k);
    return FIV_OK;
}
