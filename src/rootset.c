/* Certified roots as doubles (rootset.h): one place that drives the solver for the study tools. */
#include <complex.h> /* before mpc.h, for mpc_get_dc */
#include <math.h>
#include <stdlib.h>

#include "fiv/ball.h"
#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/evaluator.h"
#include "fiv/rootset.h"
#include "fiv/sources.h"
#include "fiv/stability.h"
#include "modal_internal.h"

static int alloc_set(fiv_rootset_t *rs, long n)
{
    rs->n = n;
    size_t k = (size_t)(n > 0 ? n : 1);
    rs->z = malloc(sizeof(double complex) * k);
    rs->radius = malloc(sizeof(double) * k);
    rs->status = malloc(sizeof(fiv_root_status_t) * k);
    return rs->z && rs->radius && rs->status ? FIV_OK : FIV_ENOMEM;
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

/* The engine on ev, from start when it has one point per iterated root, into rs; axis: the polynomial
 * is known axis-symmetric (stability.h), so roots on the imaginary axis are proven there. */
static int solve_ev(fiv_rootset_t *rs, const fiv_eval_t *ev, long digits, const double complex *start, long start_n,
                    int axis, fiv_err_t *err)
{
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    o.digits = digits;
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
    }
    fiv_roots_t r;
    int rc = fiv_roots_find(&r, ev, &o, err);
    if (!rc && axis) fiv_roots_prove_on_axis(&r, NULL, digits);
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

void fiv_uncoupled_poles(double complex *out, const fiv_model_t *m)
{
    for (size_t j = 0; j < m->table.n; j++) {
        out[2 * j] = fiv_modal_pole_d(&m->table.modes[j], 1);
        out[2 * j + 1] = fiv_modal_pole_d(&m->table.modes[j], 0);
    }
}

typedef struct {
    double d;
    long i, j;
} pair_t;

static int cmp_pair(const void *a, const void *b)
{
    const pair_t *x = a, *y = b;
    if (x->d != y->d) return x->d < y->d ? -1 : 1;
    if (x->i != y->i) return x->i < y->i ? -1 : 1;
    return (x->j > y->j) - (x->j < y->j);
}

int fiv_match_points(long *match, double *rel, const double complex *a, long na, const double complex *b,
                     long nb, double scale)
{
    for (long i = 0; i < na; i++) match[i] = -1, rel[i] = INFINITY;
    if (na == 0 || nb == 0) return FIV_OK;
    pair_t *p = (size_t)na > SIZE_MAX / sizeof(pair_t) / (size_t)nb ? NULL : malloc(sizeof(pair_t) * (size_t)na * (size_t)nb);
    char *used = p ? calloc((size_t)nb, 1) : NULL;
    if (!p || !used) {
        free(p), free(used);
        return FIV_ENOMEM;
    }
    long k = 0;
    for (long i = 0; i < na; i++)
        for (long j = 0; j < nb; j++) {
            double d = cabs(a[i] - b[j]) / fmax(cabs(b[j]), scale);
            p[k++] = (pair_t){isnan(d) ? INFINITY : d, i, j};
        }
    qsort(p, (size_t)k, sizeof *p, cmp_pair);
    for (long q = 0; q < k; q++)
        if (match[p[q].i] < 0 && !used[p[q].j]) {
            match[p[q].i] = p[q].j;
            rel[p[q].i] = p[q].d;
            used[p[q].j] = 1;
        }
    free(p);
    free(used);
    return FIV_OK;
}
