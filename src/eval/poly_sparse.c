/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A polynomial evaluated by its nonzero terms (poly_sparse.h). Every value is v 2^E with v a complex
 * double-double kept near 1 (so no degree leaves the range) and a bound err >= |v 2^E - exact value|,
 * carried as an extended magnitude through each product: for computed x~ = X + xi, y~ = Y + eta,
 * |x~ y~ - X Y| <= |x~| e_y + |y~| e_x + e_x e_y, plus the product's rounding FIV_DDC_MUL_EPS |x~||y~|
 * (dd.h); each sum adds FIV_DDC_ADD_EPS of its result; scalings by powers of 2 are exact but where a
 * low part underflows (below 2^-1074 of the scale 2^E), which 2^-1000 2^E per operation covers. The
 * extended magnitudes (xd.h) round upward, so each bound holds as computed. */
#include "poly_sparse.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>

#include "dd.h"
#include "xd.h"

typedef struct {
    fiv_ddc_t v;
    long E;
    fiv_xd_t err;
} sval_t;

/* What an underflow can cost at the scale 2^E, with room. */
static fiv_xd_t tiny(long E) { return fiv_xd_norm(0.5, E - 999); }

static fiv_xd_t modulus_xd(const fiv_ddc_t *v, long E) { return fiv_xd_norm(fiv_ddc_modulus_up(*v), E); }

/* v scaled by the power of 2 that brings its larger high part into [1/2, 1), E adjusted. */
static void normalise(sval_t *s)
{
    double a = fmax(fabs(s->v.re.hi), fabs(s->v.im.hi));
    if (a == 0 || !isfinite(a)) return;
    int k;
    fiv_frexp(a, &k);
    if (k == 0) return;
    s->v = fiv_ddc_ldexp(s->v, -k);
    s->E += k;
    s->err = fiv_xd_add_up(s->err, tiny(s->E));
}

static sval_t smul(const sval_t *x, const sval_t *y)
{
    fiv_xd_t ax = modulus_xd(&x->v, x->E), ay = modulus_xd(&y->v, y->E);
    sval_t r = {fiv_ddc_mul(x->v, y->v), x->E + y->E, fiv_xd_norm(0, 0)};
    fiv_xd_t e = fiv_xd_add_up(fiv_xd_mul_up(ax, y->err), fiv_xd_mul_up(ay, x->err));
    e = fiv_xd_add_up(e, fiv_xd_mul_up(x->err, y->err));
    e = fiv_xd_add_up(e, fiv_xd_mul_up(fiv_xd_d(FIV_DDC_MUL_EPS), fiv_xd_mul_up(ax, ay)));
    r.err = fiv_xd_add_up(e, tiny(r.E));
    normalise(&r);
    return r;
}

/* u^d, d >= 1, by squaring (right to left). */
static sval_t spow(const sval_t *u, long d)
{
    sval_t r = *u, b = *u;
    int have = 0;
    while (d > 0) {
        if (d & 1) r = have ? smul(&r, &b) : b, have = 1;
        d >>= 1;
        if (d) b = smul(&b, &b);
    }
    return r;
}

long fiv_sparse_cost(const long *k, long m)
{
    long cost = 0, prev = 0;
    for (long j = 0; j < m; j++) {
        for (long d = k[j] - prev; d > 0; d >>= 1) cost += 1 + (d & 1); /* a squaring, and a product per bit set */
        cost += 2; /* the term's product and its sum */
        prev = k[j];
    }
    return cost;
}

void fiv_sparse_clear(fiv_sparse_t *sp)
{
    free(sp->k);
    free(sp->q);
    free(sp->ex);
    sp->k = NULL, sp->q = NULL, sp->ex = NULL;
    sp->m = 0;
}

int fiv_sparse_init(fiv_sparse_t *sp, const long *k, long m, const double *hi_re, const double *lo_re,
                    const double *hi_im, const double *lo_im, const long *ex, double relerr)
{
    size_t len = (size_t)(m > 0 ? m : 1);
    sp->m = m;
    sp->n = m > 0 ? k[m - 1] : 0;
    sp->relerr = relerr;
    sp->k = malloc(sizeof(long) * len);
    sp->q = malloc(sizeof(fiv_ddc_t) * len);
    sp->ex = malloc(sizeof(long) * len);
    if (!sp->k || !sp->q || !sp->ex) {
        fiv_sparse_clear(sp);
        return FIV_ENOMEM;
    }
    for (long j = 0; j < m; j++) {
        long p = k[j];
        sp->k[j] = p;
        sp->q[j] = fiv_ddc_make((fiv_dd_t){hi_re[p], lo_re[p]}, (fiv_dd_t){hi_im[p], lo_im[p]});
        sp->ex[j] = ex[p];
    }
    return FIV_OK;
}

/* The sum of the terms: acc 2^A (its bound in err), sum k_j t_j (p'(z) z, in double: steering) in the
 * same frame; the frame moves up to a larger term (acc scaled down exactly, but for underflow). */
typedef struct {
    fiv_ddc_t acc;
    double complex dacc;
    long A;
    int started;
    fiv_xd_t err;
} ssum_t;

static void add_term(ssum_t *s, const sval_t *t, long k)
{
    if (!s->started || t->E > s->A) {
        long down = s->started ? s->A - t->E : 0; /* < 0 */
        if (down < -1000) { /* the sum so far, below 2^-1000 of the new frame: into the bound whole */
            s->err = fiv_xd_add_up(s->err, modulus_xd(&s->acc, s->A));
            s->acc = fiv_ddc_d(0, 0), s->dacc = 0;
        } else if (down < 0) {
            s->acc = fiv_ddc_ldexp(s->acc, (int)down);
            s->dacc = fiv_ldexp(creal(s->dacc), (int)down) + I * fiv_ldexp(cimag(s->dacc), (int)down);
        }
        s->A = t->E, s->started = 1;
        s->err = fiv_xd_add_up(s->err, tiny(s->A));
    }
    s->err = fiv_xd_add_up(s->err, t->err);
    long sh = t->E - s->A; /* <= 0 */
    if (sh < -1000) { /* below 2^-1000 of the frame: into the bound whole */
        s->err = fiv_xd_add_up(s->err, modulus_xd(&t->v, t->E));
        return;
    }
    fiv_ddc_t x = fiv_ddc_ldexp(t->v, (int)sh);
    s->acc = fiv_ddc_add(s->acc, x);
    s->err = fiv_xd_add_up(s->err, tiny(s->A));
    s->err = fiv_xd_add_up(s->err, fiv_xd_mul_up(fiv_xd_d(FIV_DDC_ADD_EPS * (1 + 0x1p-90)), modulus_xd(&s->acc, s->A)));
    s->dacc += (double)k * (x.re.hi + I * x.im.hi);
}

/* p at z into out (as eval.h), and S >= sum_j |q_j| |z|^(k_j) (for the noise level). */
static int eval_core(const fiv_sparse_t *sp, const fiv_ddc_t *z, fiv_eval_dd_t *out, fiv_xd_t *S)
{
    if (!isfinite(z->re.hi) || !isfinite(z->im.hi)) return -1;
    sval_t u = {*z, 0, fiv_xd_norm(0, 0)}, P = {fiv_ddc_d(0.5, 0), 1, fiv_xd_norm(0, 0)};
    normalise(&u);
    ssum_t s = {fiv_ddc_d(0, 0), 0, 0, 0, fiv_xd_norm(0, 0)};
    *S = fiv_xd_norm(0, 0);
    long prev = 0;
    for (long j = 0; j < sp->m; j++) {
        long d = sp->k[j] - prev;
        prev = sp->k[j];
        if (d > 0) {
            sval_t w = spow(&u, d);
            P = smul(&P, &w);
        }
        /* the term q_j P: |q~ P~ - q~ P| <= |q~| e_P, and the product's rounding */
        fiv_xd_t aq = modulus_xd(&sp->q[j], sp->ex[j]), aP = modulus_xd(&P.v, P.E);
        sval_t t = {fiv_ddc_mul(sp->q[j], P.v), P.E + sp->ex[j], fiv_xd_norm(0, 0)};
        t.err = fiv_xd_add_up(fiv_xd_mul_up(aq, P.err), fiv_xd_mul_up(fiv_xd_d(FIV_DDC_MUL_EPS), fiv_xd_mul_up(aq, aP)));
        t.err = fiv_xd_add_up(t.err, tiny(t.E));
        normalise(&t);
        *S = fiv_xd_add_up(*S, fiv_xd_mul_up(aq, fiv_xd_add_up(aP, P.err)));
        add_term(&s, &t, sp->k[j]);
    }
    /* the coefficients' own error: relerr |q_exact| |z|^k <= relerr (1 + 2 relerr) |q~| (|P~| + e_P) */
    fiv_xd_t coef = fiv_xd_mul_up(*S, fiv_xd_d(sp->relerr * (1 + 2 * sp->relerr) * (1 + 0x1p-50)));
    fiv_xd_t err = fiv_xd_add_up(s.err, coef), av = modulus_xd(&s.acc, s.A);
    double complex zd = z->re.hi + I * z->im.hi, a = (s.acc.re.hi + s.acc.re.lo) + I * (s.acc.im.hi + s.acc.im.lo);
    if (!fiv_xd_is_finite(err) || !isfinite(creal(s.dacc)) || !isfinite(cimag(s.dacc)) || s.dacc == 0) return -1;
    out->p = s.acc;
    out->p_exp = s.A;
    out->err = err;
    out->ub = fiv_xd_add_up(av, err);
    out->at_noise = fiv_xd_cmp(av, err) <= 0;
    /* p'(z) = (sum k_j t_j) / z */
    out->dp = fiv_xd_div_up(fiv_xd_norm(cabs(s.dacc), s.A), fiv_xd_norm(cabs(zd), 0));
    out->ratio = a / s.dacc * zd;
    return isfinite(creal(out->ratio)) && isfinite(cimag(out->ratio)) ? 0 : -1;
}

int fiv_sparse_eval_dd(const fiv_sparse_t *sp, const fiv_ddc_t *z, fiv_eval_dd_t *out)
{
    fiv_xd_t S;
    return eval_core(sp, z, out, &S);
}

int fiv_sparse_newton(const fiv_sparse_t *sp, double complex z, double complex *ratio, int *at_noise)
{
    fiv_ddc_t zz = fiv_ddc_d(creal(z), cimag(z));
    fiv_eval_dd_t o;
    fiv_xd_t S;
    int rc = eval_core(sp, &zz, &o, &S);
    if (rc) return rc;
    *ratio = o.ratio;
    fiv_xd_t lim = fiv_xd_mul_up(S, fiv_xd_d(4.0 * (double)(sp->n + 2) * 0x1p-53));
    *at_noise = fiv_xd_cmp(fiv_xd_norm(fiv_ddc_modulus_up(o.p), o.p_exp), lim) <= 0;
    return 0;
}

fiv_xd_t fiv_sparse_abs_eval(const fiv_sparse_t *sp, fiv_xd_t r)
{
    fiv_xd_t acc = fiv_xd_norm(0, 0), pw = fiv_xd_d(1);
    long prev = 0;
    for (long j = 0; j < sp->m; j++) {
        fiv_xd_t b = r, f = fiv_xd_d(1);
        for (long d = sp->k[j] - prev; d > 0; d >>= 1) { /* r^d by squaring */
            if (d & 1) f = fiv_xd_mul_up(f, b);
            if (d > 1) b = fiv_xd_mul_up(b, b);
        }
        pw = fiv_xd_mul_up(pw, f);
        prev = sp->k[j];
        acc = fiv_xd_add_up(acc, fiv_xd_mul_up(pw, modulus_xd(&sp->q[j], sp->ex[j])));
    }
    return acc;
}
