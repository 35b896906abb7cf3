/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Secular restarts (Bini and Robol 2014, MPSolve's secsolve): where the double stage's approximations
 * of ill-conditioned roots are noise (Wilkinson's polynomials: condition numbers of 1e59), MPFR
 * sweeps on the coefficients spend dozens of sweeps in Aberth's global phase. Instead the current
 * approximations become the nodes of p's secular form (roots_secular_eval.c), whose weights need one
 * accurate evaluation of p per node, and the same double stage iterates on that form: its roots are
 * far better conditioned there than in the coefficients, so each restart gains about what double
 * holds of the distance to the nodes. A few restarts leave approximations to about double's
 * resolution, from which the MPFR stage converges at once. With a shift the nodes are shift + z, z in
 * double: a cluster's own frame (roots_secular_state.c), where double resolves the nodes to 2^-53 of
 * the cluster's size rather than of |z|. Steering only: nothing here is certified. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "roots_state.h"
#include "xd.h"

#define SECULAR_MAX_RESTARTS 8
#define SECULAR_VALUE_BITS 50  /* p at each node to this relative accuracy: the weights' */
#define SECULAR_MOVED_LOG2 -44 /* a restart that moves no root by more than this (relative) is the last */

/* v as m 2^e with m's larger part in [0.5, 1) (m = 0 for v = 0). */
static void mpc_to_scaled(const mpc_t v, double complex *m, long *e)
{
    long er = LONG_MIN, ei = LONG_MIN;
    double mr = 0, mi = 0;
    if (!mpfr_zero_p(mpc_realref(v))) mr = mpfr_get_d_2exp(&er, mpc_realref(v), MPFR_RNDN);
    if (!mpfr_zero_p(mpc_imagref(v))) mi = mpfr_get_d_2exp(&ei, mpc_imagref(v), MPFR_RNDN);
    *e = er > ei ? er : ei;
    if (*e == LONG_MIN) {
        *m = 0, *e = 0;
        return;
    }
    long dr = er - *e < -1100 ? -1100 : er - *e, di = ei - *e < -1100 ? -1100 : ei - *e;
    *m = CMPLX(mr == 0 ? 0 : ldexp(mr, (int)dr), mi == 0 ? 0 : ldexp(mi, (int)di));
}

/* m <- m with its larger part scaled into [0.5, 1), the scale added to *e. */
static void renormalise(double complex *m, long *e)
{
    int k;
    double a = fmax(fabs(creal(*m)), fabs(cimag(*m)));
    if (a == 0 || !isfinite(a)) return;
    frexp(a, &k);
    *m = CMPLX(ldexp(creal(*m), -k), ldexp(cimag(*m), -k));
    *e += k;
}

/* The weights' denominators c_n prod_{j != i} (b_i - b_j) as dm 2^de. Returns 0, or 1 when one is 0
 * or beyond double (two nodes coincide). */
static int denominators(const double complex *b, long n, double complex lm, long le, double complex *dm, long *de)
{
    for (long i = 0; i < n; i++) {
        dm[i] = lm, de[i] = le;
        for (long j = 0; j < n; j++) {
            if (j == i) continue;
            dm[i] *= b[i] - b[j];
            renormalise(&dm[i], &de[i]);
        }
        if (dm[i] == 0 || !isfinite(creal(dm[i])) || !isfinite(cimag(dm[i]))) return 1;
    }
    return 0;
}

/* log2 |m 2^e| */
static double log2_scaled(double complex m, long e) { return log2(cabs(m)) + (double)e; }

/* Takes p(b_i) = pm 2^pe, known to within 2^le, as node i's weight when the bound gives it to
 * SECULAR_VALUE_BITS, or the weight to within 2^-60 |b_i| (a node on a root to that resolution: its
 * weight is as good as 0). Returns 1 when taken, 0 when more bits are needed, -1 when the weight is
 * beyond double; *lack is then the bits missing. */
static int take_value(fiv_secular_t *sc, long i, double complex pm, long pe, double le, const double complex *dm,
                      const long *de, double *lack)
{
    double lp = pm == 0 ? -INFINITY : log2_scaled(pm, pe);
    double lden = log2_scaled(dm[i], de[i]), lb = fmax(log2(cabs(sc->b[i])), -1000);
    /* a node not to be moved (open 0) shapes the others' roots only through its weight: 30 bits of
     * it, or 2^-50 |b_i|, are plenty */
    double vbits = sc->open[i] ? SECULAR_VALUE_BITS : 30, wbits = sc->open[i] ? 60 : 50;
    if (!(le <= lp - vbits || le - lden <= lb - wbits)) {
        *lack = fmin(le - lp + vbits, le - lden - lb + wbits);
        return 0;
    }
    double complex q = pm / dm[i];
    long qe = pe - de[i];
    renormalise(&q, &qe);
    if (pm != 0 && qe > 1000) return -1;
    sc->L[i] = pm == 0 || qe < -1070 ? 0 : CMPLX(ldexp(creal(q), (int)qe), ldexp(cimag(q), (int)qe));
    return 1;
}

/* p at each node as the last restart found it, pm 2^pe within 2^le (have: for the node as it is: a
 * node that did not move keeps its value, and the restarts evaluate only the nodes that moved). */
typedef struct {
    double complex *pm;
    long *pe;
    double *le;
    char *have;
} node_values_t;

/* take_value, and the value remembered for node i when taken. */
static int take_and_remember(fiv_secular_t *sc, long i, double complex pm, long pe, double le,
                             const double complex *dm, const long *de, node_values_t *cache, double *lack)
{
    int t = take_value(sc, i, pm, pe, le, dm, de, lack);
    if (t == 1) cache->pm[i] = pm, cache->pe[i] = pe, cache->le[i] = le, cache->have[i] = 1;
    return t;
}

/* Node i's value from the cache, else by double-double where the evaluator has one and the nodes are
 * in double (enough for the nodes p's coefficients condition well); else *bits raised to what
 * double-double says is missing. */
static void weights_known(const fiv_eval_t *ev, fiv_secular_t *sc, const long *mirror, mpc_srcptr shift,
                          char *done, const double complex *dm, const long *de, node_values_t *cache,
                          mpfr_prec_t *bits)
{
    for (long i = 0; i < sc->n; i++) {
        if (mirror[i] >= 0) continue;
        double lack;
        if (cache->have[i] && take_value(sc, i, cache->pm[i], cache->pe[i], cache->le[i], dm, de, &lack) == 1) {
            done[i] = 1;
            continue;
        }
        fiv_ddc_t z = {{creal(sc->b[i]), 0}, {cimag(sc->b[i]), 0}};
        fiv_eval_dd_t out;
        if (shift || !ev->eval_dd || ev->eval_dd(ev->ctx, &z, &out) || !fiv_xd_is_finite(out.err)) continue;
        double complex pm = CMPLX(out.p.re.hi, out.p.im.hi);
        double le = fiv_xd_log2(out.err);
        int t = take_and_remember(sc, i, pm, out.p_exp, le, dm, de, cache, &lack);
        if (t == 1) {
            done[i] = 1;
        } else if (t == 0 && isfinite(lack)) {
            /* MPFR at P bits errs about 2^(106 - P) times what double-double does */
            mpfr_prec_t want = (mpfr_prec_t)(ceil((106 + lack + 16) / 64) * 64);
            if (want > bits[i]) bits[i] = want;
        }
    }
}

/* The precision that holds c + b exactly (53 for c = 0). */
static mpfr_prec_t exact_sum_prec(mpfr_srcptr c, double b)
{
    if (mpfr_zero_p(c)) return 53;
    mpfr_exp_t ec = mpfr_get_exp(c);
    mpfr_prec_t pc = mpfr_get_prec(c);
    if (b == 0) return pc;
    int eb;
    frexp(b, &eb);
    long hi = ec > eb ? ec : eb, lo = ec - pc < eb - 53 ? ec - pc : eb - 53;
    return (mpfr_prec_t)(hi - lo + 1);
}

/* z <- the node shift + b exactly (b alone without a shift), z initialised here. */
static void node_point(mpc_t z, mpc_srcptr shift, double complex b)
{
    if (!shift) {
        mpc_init2(z, 53);
        mpc_set_dc(z, b, MPC_RNDNN);
        return;
    }
    mpc_init3(z, exact_sum_prec(mpc_realref(shift), creal(b)), exact_sum_prec(mpc_imagref(shift), cimag(b)));
    mpfr_add_d(mpc_realref(z), mpc_realref(shift), creal(b), MPFR_RNDN);
    mpfr_add_d(mpc_imagref(z), mpc_imagref(shift), cimag(b), MPFR_RNDN);
}

/* Node i by MPFR at the prepared P bits (its own temporaries, so that nodes run side by side): its
 * weight taken (done), or bits[i] raised. Returns FIV_OK, 1 (a weight beyond double) or eval_mp's
 * error. */
static int weight_mp(const fiv_eval_t *ev, fiv_secular_t *sc, mpc_srcptr shift, long i, mpfr_prec_t P,
                     mpfr_prec_t *bits, char *done, const double complex *dm, const long *de, node_values_t *cache)
{
    mpc_t z, p, dp;
    mpfr_t e;
    node_point(z, shift, sc->b[i]);
    mpc_init2(p, P);
    mpc_init2(dp, P);
    mpfr_init2(e, 64);
    int rc = fiv_eval_value(ev, z, p, dp, e); /* the weight needs p alone */
    if (!rc) {
        double complex pm;
        long pe;
        mpc_to_scaled(p, &pm, &pe);
        double lack = 0, le = mpfr_zero_p(e) ? -INFINITY : fiv_log2_abs(e);
        int t = take_and_remember(sc, i, pm, pe, le, dm, de, cache, &lack);
        if (t < 0) rc = 1;
        if (t > 0) {
            done[i] = 1;
        } else if (t == 0) { /* the bits the value lacks, and a margin */
            if (!isfinite(lack)) lack = (double)P;
            mpfr_prec_t want = P + (mpfr_prec_t)(ceil((lack + 16) / 64) * 64);
            bits[i] = want < 2 * P ? want : 2 * P;
        }
    }
    mpc_clear(z), mpc_clear(p), mpc_clear(dp);
    mpfr_clear(e);
    return rc;
}

/* The weights L_i = p(b_i) / denominator_i, each to what double holds, into sc->L (take_value): p
 * at node i from the cache or by double-double, else at bits[i], raised where eval_mp's bound says
 * it must be (the nodes of one precision in `threads` threads where the evaluator allows it and the
 * work pays, as the MPFR sweeps); node i with mirror[i] = j >= 0 is conj(b_j) and takes conj(p(b_j))
 * (real coefficients). idx: n slots. Returns FIV_OK, 1 when a node needs more than cap bits or a
 * weight is beyond double (the restarts then stop), or eval_mp's error. */
static int weights(const fiv_eval_t *ev, fiv_secular_t *sc, const long *mirror, mpc_srcptr shift, mpfr_prec_t *bits,
                   mpfr_prec_t cap, char *done, const double complex *dm, const long *de, node_values_t *cache,
                   long *idx, int threads, fiv_err_t *err)
{
    long n = sc->n;
    memset(done, 0, (size_t)n);
    weights_known(ev, sc, mirror, shift, done, dm, de, cache, bits);
    int rc = FIV_OK;
    for (;;) {
        mpfr_prec_t P = 0;
        for (long i = 0; i < n; i++)
            if (!done[i] && mirror[i] < 0 && (P == 0 || bits[i] < P)) P = bits[i];
        if (P == 0) break;
        if (P > cap) {
            rc = 1;
            break;
        }
        if ((rc = ev->prepare(ev->ctx, P, err))) break;
        long cnt = 0;
        for (long i = 0; i < n; i++)
            if (!done[i] && mirror[i] < 0 && bits[i] == P) idx[cnt++] = i;
        int par = fiv_mp_threads_pay(ev, threads, cnt, n, P);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (par)
        for (long c = 0; c < cnt; c++) {
            int r = weight_mp(ev, sc, shift, idx[c], P, bits, done, dm, de, cache);
            if (r) {
#pragma omp critical(fiv_secular_weights_rc)
                if (rc == FIV_OK || r != 1) rc = r;
            }
        }
        if (rc) break;
    }
    /* a mirror's value is its master's, conjugated: p(conj b) = conj p(b) */
    for (long i = 0; i < n && rc == FIV_OK; i++)
        if (mirror[i] >= 0) {
            long j = mirror[i];
            double lack;
            if (!cache->have[j] || take_value(sc, i, conj(cache->pm[j]), cache->pe[j], -INFINITY, dm, de, &lack) < 0)
                rc = 1;
        }
    return rc;
}

typedef struct {
    double complex *b, *L, *dm, *zs;
    long *de, *idx;
    mpfr_prec_t *bits;
    char *done;
    node_values_t cache;
} secular_mem_t;

static void secular_mem_free(secular_mem_t *m)
{
    free(m->b), free(m->L), free(m->dm), free(m->zs), free(m->de), free(m->idx), free(m->bits), free(m->done);
    free(m->cache.pm), free(m->cache.pe), free(m->cache.le), free(m->cache.have);
}

static int secular_mem_alloc(secular_mem_t *m, long n)
{
    size_t k = (size_t)n, c = sizeof(double complex) * k;
    *m = (secular_mem_t){malloc(c), malloc(c), malloc(c), malloc(c), malloc(sizeof(long) * k),
                         malloc(sizeof(long) * k), malloc(sizeof(mpfr_prec_t) * k), malloc(k),
                         {malloc(c), malloc(sizeof(long) * k), malloc(sizeof(double) * k), calloc(k, 1)}};
    if (m->b && m->L && m->dm && m->zs && m->de && m->idx && m->bits && m->done && m->cache.pm && m->cache.pe && m->cache.le &&
        m->cache.have)
        return 0;
    secular_mem_free(m);
    return -1;
}

int fiv_secular_restarts(fiv_secular_job_t *job, fiv_err_t *err)
{
    double complex *z = job->z;
    long n = job->n, *restarts = &job->restarts, *iters = job->iters;
    const long *mirror = job->mirror;
    const char *open = job->open;
    const fiv_eval_t *ev = job->ev;
    mpfr_prec_t bits0 = job->bits0;
    *restarts = 0;
    double complex lm;
    long le;
    if (!ev->lead_d || ev->lead_d(ev->ctx, &lm, &le) || lm == 0) return FIV_OK;
    secular_mem_t m;
    if (secular_mem_alloc(&m, n)) return fiv_err_set(err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    for (long i = 0; i < n; i++) m.bits[i] = bits0;
    fiv_secular_t sc = {n, m.b, m.L, open};
    fiv_eval_t sev;
    fiv_eval_secular_init(&sev, &sc);
    int rc = FIV_OK;
    long last_moved = n + 1;
    for (int r = 0; r < SECULAR_MAX_RESTARTS; r++) {
        memcpy(m.b, z, sizeof(double complex) * (size_t)n);
        if (denominators(m.b, n, lm, le, m.dm, m.de)) break;
        int v = weights(ev, &sc, mirror, job->shift, m.bits, job->cap, m.done, m.dm, m.de, &m.cache, m.idx,
                        job->threads, err);
        if (v == 1) break;
        if ((rc = v)) break;
        memcpy(m.zs, m.b, sizeof(double complex) * (size_t)n);
        int conv;
        if (fiv_double_stage(m.zs, n, &sev, 200 + n, 1, iters, &conv)) break;
        long moved = 0;
        for (long i = 0; i < n; i++) {
            double step = cabs(m.zs[i] - m.b[i]), a = cabs(m.b[i]);
            /* a node not to be taken stays, and keeps its value; so does one whose step is at
             * double's resolution */
            if (!open[i] || step <= 0x1p-50 * a) m.zs[i] = m.b[i];
            else m.cache.have[i] = 0;
            moved += open[i] && !(step <= ldexp(a, SECULAR_MOVED_LOG2));
        }
        memcpy(z, m.zs, sizeof(double complex) * (size_t)n);
        for (long i = 0; i < n; i++)
            if (mirror[i] >= 0) z[i] = conj(z[mirror[i]]); /* the nodes stay conjugate pairs */
        ++*restarts;
        /* done when nothing moved; given up when fewer do not move (what double cannot resolve, a
         * cluster, only wanders) */
        if (moved == 0 || (r >= 2 && moved >= last_moved)) break;
        last_moved = moved;
    }
    secular_mem_free(&m);
    return rc;
}
