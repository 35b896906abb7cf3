/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The peer suite for the root finder: every polynomial of MPSolve's own test suite (read from
 * FIV_SHARED_DIR/peer-tests/mpsolve, never copied here) solved at 15 and at 100 digits, the
 * computed roots checked against MPSolve's reference roots as MPSolve's own check does:
 *  - each reference root is matched to a distinct computed root: the computed roots, in order of
 *    increasing radius (tight discs first, so a wide cluster disc cannot take an isolated root's
 *    reference), each claim the nearest reference root not yet claimed;
 *  - the reference root lies in the computed root's certified disc (for a cluster, the cluster's
 *    disc, which every root of the cluster reports): |ref - z| <= radius(z);
 *  - the computed root agrees with the reference to the digits asked, with a factor 10 of slack:
 *    |ref - z| <= 10 * 10^-digits * |ref|, unless its status is cluster (a multiple or very close
 *    root, for which only the containment is asked);
 *  - no root is uncertified, and every cluster disc has the digits asked (roots that agree to them).
 * A reference root is only as good as MPSolve made it, and the digits a file prints are no guide:
 * wilk*, kir1_*, test and spiral* print 1 to 54 digits of exact roots; kam4 prints 1000 digits of six
 * roots that are wrong after the 19th; the lar* files print ~50 digits of which ~42-50 are right. So
 * each reference gets its own error bound, independent of the solver: its binary rounding when it is
 * an exact root (checked in rational arithmetic); otherwise a bound on the distance from it to the
 * nearest root (n |p/p'|, and on clusters the higher-derivative forms, see root_bound) evaluated at
 * high precision with the rounding counted. The bound is added to both the disc radius and the digits
 * tolerance; each file's lines say to how many digits its references are good, and so how many the
 * comparison actually verifies there.
 *
 * umand31 is an MPSolve user program (no coefficients): fiv_poly_read must refuse it (FIV_EINPUT);
 * it is reported as skipped with that reason. FIV_PEER_QUICK=1 skips the two slowest 100-digit
 * passes (see slow_at_100), saying so. */
#include <stdio.h> /* before mpfr.h, for mpfr_fprintf */

#include "fiv/eval_poly.h"
#include "fiv/polyio.h"
#include "fiv/qpoly.h"
#include "fiv/roots.h"
#include "fiv/sources.h"
#include "testutil.h"
#include "../bench/pol_mpsolve.h"

#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_FILES 128
#define MAX_SKIPPED 64

/* The two slowest passes (measured with the engine of commit 856f1f2, 2 cores): together ~23 s of
 * the suite's ~57 s in a RelWithDebInfo build, ~36 s of ~108 s under ASan + UBSan. They run by
 * default; FIV_PEER_QUICK=1 skips them (printed, never silently). Their 15-digit passes always run. */
static const struct { const char *name, *why; } slow_at_100[] = {
    {"kir1_40", "FIV_PEER_QUICK: 100-digit pass skipped (~13 s RelWithDebInfo, ~20 s ASan)"},
    {"mig1_500_1", "FIV_PEER_QUICK: 100-digit pass skipped (~10 s RelWithDebInfo, ~17 s ASan)"},
};

typedef struct {
    char *text[MAX_SKIPPED];
    int n;
} skipped_t;

static void skipped_add(skipped_t *s, const char *fmt, const char *name, long digits, const char *why)
{
    if (s->n >= MAX_SKIPPED) return;
    char buf[512];
    if (digits > 0) snprintf(buf, sizeof buf, fmt, name, digits, why);
    else snprintf(buf, sizeof buf, fmt, name, why);
    s->text[s->n++] = strdup(buf);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static const char *status_name(fiv_root_status_t s)
{
    return s == FIV_ROOT_OK ? "ok" : s == FIV_ROOT_CLUSTER ? "cluster" : "uncertified";
}

/* ---- the reference roots as text: digits printed, exact rationals ------------------------- */

typedef struct {
    size_t n;
    char **re, **im; /* the two decimals of each "(re, im)" line */
    long digits;     /* D: the most significant digits any part prints */
} res_text_t;

/* Significant digits of a decimal as printed: the mantissa's digits after leading zeros. */
static long sig_digits(const char *s)
{
    long n = 0;
    int started = 0;
    if (*s == '+' || *s == '-') s++;
    for (; *s && *s != 'e' && *s != 'E'; s++) {
        if (!isdigit((unsigned char)*s)) continue;
        if (*s != '0') started = 1;
        if (started) n++;
    }
    return n;
}

static char *trim_dup(const char *b, const char *e)
{
    while (b < e && isspace((unsigned char)*b)) b++;
    while (e > b && isspace((unsigned char)e[-1])) e--;
    return strndup(b, (size_t)(e - b));
}

static void res_text_clear(res_text_t *r)
{
    for (size_t i = 0; i < r->n; i++) free(r->re[i]), free(r->im[i]);
    free(r->re);
    free(r->im);
    r->n = 0;
}

/* Reads the "(re, im)" lines of a .res file (the same lines fiv_res_read reads). Returns 0 or -1. */
static int res_text_read(res_text_t *r, const char *path)
{
    r->n = 0;
    r->re = r->im = NULL;
    r->digits = 0;
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char *line = NULL;
    size_t cap = 0, alloc = 0;
    int rc = 0;
    while (getline(&line, &cap, f) >= 0) {
        const char *b = line;
        while (*b && isspace((unsigned char)*b)) b++;
        if (!*b || *b == '!' || *b == '#') continue;
        const char *comma = strchr(b, ','), *close = strchr(b, ')');
        if (*b != '(' || !comma || !close || close < comma) {
            rc = -1;
            break;
        }
        if (r->n == alloc) {
            alloc = alloc ? 2 * alloc : 64;
            r->re = realloc(r->re, alloc * sizeof(char *));
            r->im = realloc(r->im, alloc * sizeof(char *));
        }
        r->re[r->n] = trim_dup(b + 1, comma);
        r->im[r->n] = trim_dup(comma + 1, close);
        long d1 = sig_digits(r->re[r->n]), d2 = sig_digits(r->im[r->n]);
        if (d1 > r->digits) r->digits = d1;
        if (d2 > r->digits) r->digits = d2;
        r->n++;
    }
    free(line);
    fclose(f);
    return rc;
}

/* Complex rationals, for the exact check p(ref) = 0. */
typedef struct {
    mpq_t re, im;
} cq_t;

static void cq_init(cq_t *a) { mpq_init(a->re), mpq_init(a->im); }
static void cq_clear(cq_t *a) { mpq_clear(a->re), mpq_clear(a->im); }

static void cq_mul(cq_t *out, const cq_t *a, const cq_t *b)
{
    mpq_t t1, t2, r;
    mpq_inits(t1, t2, r, (mpq_ptr)0);
    mpq_mul(t1, a->re, b->re);
    mpq_mul(t2, a->im, b->im);
    mpq_sub(r, t1, t2);
    mpq_mul(t1, a->re, b->im);
    mpq_mul(t2, a->im, b->re);
    mpq_add(out->im, t1, t2);
    mpq_set(out->re, r);
    mpq_clears(t1, t2, r, (mpq_ptr)0);
}

/* out = x^e (e >= 0); out must not be x. */
static void cq_pow(cq_t *out, const cq_t *x, unsigned long e)
{
    cq_t b;
    cq_init(&b);
    mpq_set(b.re, x->re);
    mpq_set(b.im, x->im);
    mpq_set_ui(out->re, 1, 1);
    mpq_set_ui(out->im, 0, 1);
    while (e) {
        if (e & 1) cq_mul(out, out, &b);
        e >>= 1;
        if (e) cq_mul(&b, &b, &b);
    }
    cq_clear(&b);
}

/* 1 when p(x) = 0 exactly. The powers of x advance from one non-zero coefficient to the next, so a
 * sparse polynomial of high degree costs only its terms. */
static int exact_root(const fiv_qpoly_t *p, const cq_t *x)
{
    cq_t P, step, sum, term;
    cq_init(&P), cq_init(&step), cq_init(&sum), cq_init(&term);
    mpq_set_ui(P.re, 1, 1);
    long at = 0;
    for (long k = 0; k <= p->degree; k++) {
        int im_zero = !p->is_complex || mpq_sgn(p->im[k]) == 0;
        if (mpq_sgn(p->re[k]) == 0 && im_zero) continue;
        if (k > at) {
            cq_pow(&step, x, (unsigned long)(k - at));
            cq_mul(&P, &P, &step);
            at = k;
        }
        cq_t c;
        cq_init(&c);
        mpq_set(c.re, p->re[k]);
        if (p->is_complex) mpq_set(c.im, p->im[k]);
        cq_mul(&term, &c, &P);
        cq_clear(&c);
        mpq_add(sum.re, sum.re, term.re);
        mpq_add(sum.im, sum.im, term.im);
    }
    int zero = mpq_sgn(sum.re) == 0 && mpq_sgn(sum.im) == 0;
    cq_clear(&P), cq_clear(&step), cq_clear(&sum), cq_clear(&term);
    return zero;
}

/* A rational modulo the prime m; 0 when its denominator is not invertible there. */
static int q_mod(mpz_t out, const mpq_t q, const mpz_t m)
{
    mpz_t d;
    mpz_init(d);
    mpz_mod(d, mpq_denref(q), m);
    int ok = mpz_invert(d, d, m) != 0;
    if (ok) {
        mpz_mod(out, mpq_numref(q), m);
        mpz_mul(out, out, d);
        mpz_mod(out, out, m);
    }
    mpz_clear(d);
    return ok;
}

/* Marks each reference root printed with at most EXACT_MAX_DIGITS digits in both parts that is an
 * exact root. A quick filter first: p(x) modulo the prime m = 2^127 - 1 (in Z_m[i]; m = 3 mod 4, so
 * i^2 = -1 has no solution there and Z_m[i] is a field) is a ring image of p(x), so a non-zero residue
 * proves p(x) != 0; only the survivors are evaluated in rational arithmetic, which decides. Returns
 * how many are exact, or -1 when a decimal cannot be read as a rational. */
#define EXACT_MAX_DIGITS 120
static long mark_exact(char *exact, const fiv_qpoly_t *p, const res_text_t *r)
{
    long n = p->degree, count = 0;
    mpz_t m, xr, xi, vr, vi, t1, t2;
    mpz_inits(m, xr, xi, vr, vi, t1, t2, (mpz_ptr)0);
    mpz_ui_pow_ui(m, 2, 127);
    mpz_sub_ui(m, m, 1);
    mpz_t *cr = malloc(sizeof(mpz_t) * (size_t)(n + 1)), *ci = malloc(sizeof(mpz_t) * (size_t)(n + 1));
    int filter = 1; /* every coefficient has a residue */
    for (long k = 0; k <= n; k++) {
        mpz_init(cr[k]);
        mpz_init(ci[k]);
        filter &= q_mod(cr[k], p->re[k], m);
        if (p->is_complex) filter &= q_mod(ci[k], p->im[k], m);
    }
    cq_t x;
    cq_init(&x);
    for (size_t i = 0; i < r->n; i++) {
        exact[i] = 0;
        if (sig_digits(r->re[i]) > EXACT_MAX_DIGITS || sig_digits(r->im[i]) > EXACT_MAX_DIGITS) continue;
        fiv_err_t err = {""};
        if (fiv_q_set_decimal(x.re, r->re[i], &err) || fiv_q_set_decimal(x.im, r->im[i], &err)) {
            count = -1;
            break;
        }
        if (filter && q_mod(xr, x.re, m) && q_mod(xi, x.im, m)) {
            mpz_set(vr, cr[n]);
            mpz_set(vi, ci[n]);
            for (long k = n - 1; k >= 0; k--) { /* v = v x + c_k */
                mpz_mul(t1, vr, xr);
                mpz_submul(t1, vi, xi);
                mpz_mul(t2, vr, xi);
                mpz_addmul(t2, vi, xr);
                mpz_add(vr, t1, cr[k]);
                mpz_add(vi, t2, ci[k]);
                mpz_mod(vr, vr, m);
                mpz_mod(vi, vi, m);
            }
            if (mpz_sgn(vr) || mpz_sgn(vi)) continue; /* p(x) != 0 */
        }
        exact[i] = (char)exact_root(p, &x);
        count += exact[i];
    }
    cq_clear(&x);
    for (long k = 0; k <= n; k++) mpz_clear(cr[k]), mpz_clear(ci[k]);
    free(cr);
    free(ci);
    mpz_clears(m, xr, xi, vr, vi, t1, t2, (mpz_ptr)0);
    return count;
}

/* ---- how far each reference root may be from a root: its own error bound ------------------- */

/* The coefficients rounded at one precision, for the test's own Horner (independent of the solver). */
typedef struct {
    long n;
    mpc_t *c;
    mpfr_t *absc; /* |c_k| rounded up, 64-bit */
    mpfr_prec_t prec;
} coefs_t;

static void coefs_set(coefs_t *cs, const fiv_qpoly_t *q, mpfr_prec_t prec)
{
    if (cs->c && cs->prec == prec) return;
    if (!cs->c) {
        cs->n = q->degree;
        cs->c = malloc(sizeof(mpc_t) * (size_t)(q->degree + 1));
        cs->absc = malloc(sizeof(mpfr_t) * (size_t)(q->degree + 1));
        for (long k = 0; k <= q->degree; k++) mpc_init2(cs->c[k], prec), mpfr_init2(cs->absc[k], 64);
    }
    for (long k = 0; k <= q->degree; k++) {
        mpc_set_prec(cs->c[k], prec);
        fiv_qpoly_get_mpc(cs->c[k], q, k);
        mpc_abs(cs->absc[k], cs->c[k], MPFR_RNDU);
    }
    cs->prec = prec;
}

static void coefs_clear(coefs_t *cs)
{
    if (!cs->c) return;
    for (long k = 0; k <= cs->n; k++) mpc_clear(cs->c[k]), mpfr_clear(cs->absc[k]);
    free(cs->c);
    free(cs->absc);
    cs->c = NULL;
}

/* An upper bound on the distance from x to the nearest root of p. Since p^(k)(x) / p(x) is k! times
 * the sum, over the k-sets S of roots, of prod_S 1 / (x - z_j), the nearest root lies within
 *   (C(n,k) |p(x)| / |T_k|)^(1/k),   T_k = p^(k)(x) / k! = sum_j c_j C(j,k) x^(j-k),
 * for every k (k = 1: the Newton disc n |p/p'|); the smallest over k = 1..K is taken. Higher k serve
 * a reference on a cluster or multiple root, where p' nearly vanishes. The powers of x, binomials,
 * coefficients (rounded at P bits) and sums err by less than (8n + 8t + 32) 2^-P sum_j |c_j| C(j,k)
 * |x|^(j-k) (t non-zero coefficients; each rounded complex product adds under 1.5 2^-P relative, and
 * the relative error of x^m grows linearly with m), which is counted against |T_0| and |T_k|. For
 * K = 1 the powers are taken along the non-zero coefficients only (binary powering across the gaps),
 * so sparse polynomials of high degree cost their terms. The precision doubles from start until
 * |p(x)| stands clear of its rounding (the bound then reflects x's own accuracy) or the bound is
 * below x's own rounding; +Inf when no precision up to max_prec gives a bound. */
static void root_bound(mpfr_t out, const fiv_qpoly_t *q, coefs_t *cs, const mpc_t x, long K, mpfr_prec_t start,
                       mpfr_prec_t max_prec)
{
    long n = q->degree, t = 0;
    if (K > n) K = n;
    mpfr_set_inf(out, 1);
    if (K < 1) return;
    long *js = malloc(sizeof(long) * (size_t)(n + 1));
    for (long j = 0; j <= n; j++)
        if (mpq_sgn(q->re[j]) || (q->is_complex && mpq_sgn(q->im[j]))) js[t++] = j;
    mpfr_t ax, g, A0, D, b, v, target;
    mpfr_inits2(64, ax, g, A0, D, b, v, target, (mpfr_ptr)0);
    mpc_abs(ax, x, MPFR_RNDU);
    mpfr_mul_2si(target, ax, 8 - (long)mpc_get_prec(x), MPFR_RNDN); /* x's own rounding */
    mpfr_t *S = malloc(sizeof(mpfr_t) * (size_t)(K + 1));
    mpc_t *T = malloc(sizeof(mpc_t) * (size_t)(K + 1));
    for (long k = 0; k <= K; k++) mpfr_init2(S[k], 64), mpc_init2(T[k], start);
    /* the magnitude sums, which do not depend on P */
    mpz_t bin;
    mpz_init(bin);
    coefs_set(cs, q, start);
    for (long k = 0; k <= K; k++) {
        mpfr_set_zero(S[k], 1);
        for (long i = 0; i < t; i++) {
            long j = js[i];
            if (j < k) continue;
            mpz_bin_uiui(bin, (unsigned long)j, (unsigned long)k);
            mpfr_pow_ui(v, ax, (unsigned long)(j - k), MPFR_RNDU);
            mpfr_set_z(b, bin, MPFR_RNDU);
            mpfr_mul(v, v, b, MPFR_RNDU);
            mpfr_mul(v, v, cs->absc[j], MPFR_RNDU);
            mpfr_add(S[k], S[k], v, MPFR_RNDU);
        }
        mpfr_mul_d(S[k], S[k], 1 + 0x1p-40, MPFR_RNDU); /* |c_j| at other precisions: within 2^-start */
    }
    mpc_t *pw = NULL; /* x^0 .. x^n, for K > 1 */
    if (K > 1) {
        pw = malloc(sizeof(mpc_t) * (size_t)(n + 1));
        for (long i = 0; i <= n; i++) mpc_init2(pw[i], start);
    }
    for (mpfr_prec_t P = start; P <= max_prec; P *= 2) {
        coefs_set(cs, q, P);
        mpc_t term, cur, step;
        mpfr_t bf;
        mpc_init2(term, P);
        mpc_init2(cur, P);
        mpc_init2(step, P);
        mpfr_init2(bf, P);
        for (long k = 0; k <= K; k++) mpc_set_prec(T[k], P), mpc_set_ui(T[k], 0, MPC_RNDNN);
        if (K == 1) {
            long at = 0; /* cur = x^at */
            mpc_set_ui(cur, 1, MPC_RNDNN);
            for (long i = 0; i < t; i++) {
                long j = js[i];
                if (j == 0) {
                    mpc_add(T[0], T[0], cs->c[0], MPC_RNDNN);
                    continue;
                }
                if (j - 1 > at) {
                    mpc_pow_ui(step, x, (unsigned long)(j - 1 - at), MPC_RNDNN);
                    mpc_mul(cur, cur, step, MPC_RNDNN);
                    at = j - 1;
                }
                mpc_mul(term, cs->c[j], cur, MPC_RNDNN); /* c_j x^(j-1) */
                mpc_mul_ui(step, term, (unsigned long)j, MPC_RNDNN);
                mpc_add(T[1], T[1], step, MPC_RNDNN);
                mpc_mul(term, term, x, MPC_RNDNN);
                mpc_add(T[0], T[0], term, MPC_RNDNN);
            }
        } else {
            for (long i = 0; i <= n; i++) mpc_set_prec(pw[i], P);
            mpc_set_ui(pw[0], 1, MPC_RNDNN);
            for (long i = 1; i <= n; i++) mpc_mul(pw[i], pw[i - 1], x, MPC_RNDNN);
            for (long k = 0; k <= K; k++)
                for (long i = 0; i < t; i++) {
                    long j = js[i];
                    if (j < k) continue;
                    mpz_bin_uiui(bin, (unsigned long)j, (unsigned long)k);
                    mpfr_set_z(bf, bin, MPFR_RNDN);
                    mpc_mul_fr(term, cs->c[j], bf, MPC_RNDNN);
                    mpc_mul(term, term, pw[j - k], MPC_RNDNN);
                    mpc_add(T[k], T[k], term, MPC_RNDNN);
                }
        }
        mpc_clear(term);
        mpc_clear(cur);
        mpc_clear(step);
        mpfr_clear(bf);
        mpfr_set_ui(g, (unsigned long)(8 * n + 8 * t + 32), MPFR_RNDU);
        mpfr_mul_2si(g, g, -(long)P, MPFR_RNDU);
        mpfr_mul(b, g, S[0], MPFR_RNDU); /* the rounding bound of T_0 */
        mpc_abs(v, T[0], MPFR_RNDU);
        int p_clear = mpfr_cmp(b, v) <= 0;
        mpfr_add(A0, v, b, MPFR_RNDU);
        for (long k = 1; k <= K; k++) {
            mpc_abs(v, T[k], MPFR_RNDD);
            mpfr_mul(b, g, S[k], MPFR_RNDU);
            mpfr_sub(D, v, b, MPFR_RNDD);
            if (mpfr_sgn(D) <= 0) continue;
            mpz_bin_uiui(bin, (unsigned long)n, (unsigned long)k);
            mpfr_set_z(b, bin, MPFR_RNDU);
            mpfr_mul(b, b, A0, MPFR_RNDU);
            mpfr_div(b, b, D, MPFR_RNDU);
            mpfr_rootn_ui(b, b, (unsigned long)k, MPFR_RNDU);
            if (mpfr_cmp(b, out) < 0) mpfr_set(out, b, MPFR_RNDU);
        }
        if ((p_clear && mpfr_number_p(out)) || mpfr_cmp(out, target) <= 0) break;
    }
    if (pw) {
        for (long i = 0; i <= n; i++) mpc_clear(pw[i]);
        free(pw);
    }
    for (long k = 0; k <= K; k++) mpfr_clear(S[k]), mpc_clear(T[k]);
    free(S);
    free(T);
    free(js);
    mpz_clear(bin);
    mpfr_clears(ax, g, A0, D, b, v, target, (mpfr_ptr)0);
}

/* ---- one solve, checked -------------------------------------------------------------------- */

typedef struct {
    const char *name;
    const fiv_qpoly_t *q;
    mpc_t *ref;          /* reference roots */
    size_t nref;
    mpfr_t *eref;        /* eref[i] >= distance from ref i (as read) to the nearest root, 64-bit */
    const char *exact;   /* exact[i]: ref i is an exact root (eref is then its binary rounding) */
    long n_exact;
    double ref_verified; /* min over refs of -log10(eref / |ref|): the digits a comparison can check */
} peer_file_t;

#define MAX_DETAILS 3

/* Solves at the given digits and checks; prints the file's line. Returns the time taken. */
static double solve_and_check(fiv_test_t *t, const peer_file_t *pf, long digits)
{
    fiv_coef_source_t src;
    fiv_eval_t ev;
    fiv_roots_t res;
    fiv_roots_opts_t o;
    fiv_err_t err = {""};
    fiv_roots_opts_default(&o);
    o.digits = digits;
    double t0 = now_s();
    fiv_qpoly_source_init(&src, pf->q);
    int rc = fiv_eval_poly_init(&ev, &src, &err);
    FIV_CHECK(t, rc == FIV_OK, "%s: evaluator: %s", pf->name, err.msg);
    if (rc) return now_s() - t0;
    rc = fiv_roots_find(&res, &ev, &o, &err);
    double elapsed = now_s() - t0;
    FIV_CHECK(t, rc == FIV_OK, "%s @%ld digits: fiv_roots_find: %s", pf->name, digits, err.msg);
    if (rc) {
        fiv_eval_clear(&ev);
        return elapsed;
    }
    long n = res.n;
    FIV_CHECK(t, (size_t)n == pf->nref, "%s @%ld digits: %ld roots computed, %zu in the reference", pf->name,
              digits, n, pf->nref);

    long counts[3] = {0, 0, 0};
    double cl_digits = INFINITY; /* the fewest certified digits of a cluster disc */
    for (long i = 0; i < n; i++) {
        counts[res.r[i].status]++;
        if (res.r[i].status == FIV_ROOT_CLUSTER) cl_digits = fmin(cl_digits, res.r[i].digits);
    }

    /* computed roots by increasing radius (stable: index breaks ties) */
    long *order = malloc(sizeof(long) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) order[i] = i;
    for (long i = 1; i < n; i++) { /* insertion sort: n <= 500 */
        long v = order[i], j = i;
        while (j > 0 && mpfr_cmp(res.r[order[j - 1]].radius, res.r[v].radius) > 0) order[j] = order[j - 1], j--;
        order[j] = v;
    }
    char *claimed = calloc(pf->nref > 0 ? pf->nref : 1, 1);
    mpc_t diff;
    mpfr_t dist, best, bound, aref, tol, rel;
    mpc_init2(diff, 64);
    mpfr_inits2(64, dist, best, bound, aref, tol, rel, (mpfr_ptr)0);
    mpfr_set_ui(tol, 10, MPFR_RNDN);
    mpfr_pow_si(tol, tol, 1 - digits, MPFR_RNDU); /* 10 * 10^-digits */
    long bad_disc = 0, bad_digits = 0, details = 0;
    double max_rel = 0, max_rel_cluster = 0;
    for (long oi = 0; oi < n && pf->nref > 0; oi++) {
        long i = order[oi];
        const fiv_root_t *r = &res.r[i];
        long jbest = -1;
        for (size_t j = 0; j < pf->nref; j++) {
            if (claimed[j]) continue;
            mpc_sub(diff, pf->ref[j], r->z, MPC_RNDNN); /* correctly rounded from the exact difference */
            mpc_abs(dist, diff, MPFR_RNDD);
            if (jbest < 0 || mpfr_cmp(dist, best) < 0) mpfr_set(best, dist, MPFR_RNDD), jbest = (long)j;
        }
        if (jbest < 0) break;
        claimed[jbest] = 1;
        mpc_abs(aref, pf->ref[jbest], MPFR_RNDN);
        if (mpfr_zero_p(aref)) mpfr_set_si(rel, mpfr_zero_p(best) ? 0 : 1, MPFR_RNDN);
        else mpfr_div(rel, best, aref, MPFR_RNDN);
        double reld = mpfr_get_d(rel, MPFR_RNDN);
        if (r->status == FIV_ROOT_CLUSTER) max_rel_cluster = fmax(max_rel_cluster, reld);
        else max_rel = fmax(max_rel, reld);

        mpfr_add(bound, r->radius, pf->eref[jbest], MPFR_RNDU);
        int in_disc = mpfr_cmp(best, bound) <= 0;
        mpfr_mul(bound, aref, tol, MPFR_RNDU);
        mpfr_add(bound, bound, pf->eref[jbest], MPFR_RNDU);
        int agrees = r->status == FIV_ROOT_CLUSTER || mpfr_cmp(best, bound) <= 0;
        bad_disc += !in_disc;
        bad_digits += !agrees;
        if ((!in_disc || !agrees) && details < MAX_DETAILS) {
            details++;
            char *zs = mpc_get_str(10, 22, r->z, MPC_RNDNN), *rs = mpc_get_str(10, 22, pf->ref[jbest], MPC_RNDNN);
            mpfr_fprintf(stderr, "  %s @%ld digits: root %ld (%s, cluster size %ld, radius %.3Re, digits %.1f) "
                                 "z = %s; nearest unclaimed reference%s %s (its error bound %.2Re) at %.3Re "
                                 "(relative %.3Re)%s%s\n",
                         pf->name, digits, i, status_name(r->status), r->cluster_size, r->radius, r->digits, zs,
                         pf->exact[jbest] ? " (exact)" : "", rs, pf->eref[jbest], best, rel,
                         in_disc ? "" : ": outside the disc",
                         agrees ? "" : ": too few digits");
            mpc_free_str(zs);
            mpc_free_str(rs);
        }
    }
    FIV_CHECK(t, bad_disc == 0, "%s @%ld digits: %ld of %ld reference roots outside their computed root's "
              "certified disc", pf->name, digits, bad_disc, n);
    FIV_CHECK(t, bad_digits == 0, "%s @%ld digits: %ld of %ld computed roots (not cluster) differ from their "
              "reference by more than 10 * 10^-%ld relative", pf->name, digits, bad_digits, n, digits);
    /* the goal met everywhere: no root left uncertified, and a cluster only where its disc has the
     * digits asked (a cluster row with fewer is a correct statement but not the answer asked for) */
    FIV_CHECK(t, counts[2] == 0, "%s @%ld digits: %ld roots uncertified", pf->name, digits, counts[2]);
    FIV_CHECK(t, counts[1] == 0 || cl_digits >= (double)digits, "%s @%ld digits: a cluster disc has only %.1f digits",
              pf->name, digits, cl_digits);

    char refinfo[160];
    if (pf->n_exact == (long)pf->nref) snprintf(refinfo, sizeof refinfo, "ref exact");
    else if (pf->ref_verified >= (double)digits + 1)
        snprintf(refinfo, sizeof refinfo, "ref >= %.0f dig", floor(pf->ref_verified));
    else
        snprintf(refinfo, sizeof refinfo, "ref >= %.0f dig only: checks %.0f", floor(pf->ref_verified),
                 floor(pf->ref_verified));
    char cl[32] = "";
    if (counts[1]) snprintf(cl, sizeof cl, "(%.0f dig)", cl_digits);
    printf("  %-11s deg %4ld  %3ld digits  ok %4ld  cluster %4ld %-9s uncert %4ld  maxrel %8.1e  cl %8.1e  "
           "prec %5ld  %6.2f s  %s%s\n",
           pf->name, pf->q->degree, digits, counts[0], counts[1], cl, counts[2], max_rel, max_rel_cluster,
           (long)res.prec_max, elapsed, refinfo, bad_disc || bad_digits ? "  FAIL" : "");
    fflush(stdout);

    mpc_clear(diff);
    mpfr_clears(dist, best, bound, aref, tol, rel, (mpfr_ptr)0);
    free(order);
    free(claimed);
    fiv_roots_clear(&res);
    fiv_eval_clear(&ev);
    return elapsed;
}

/* ---- the suite ----------------------------------------------------------------------------- */

static const char *slow_reason(const char *name)
{
    for (size_t i = 0; i < sizeof slow_at_100 / sizeof slow_at_100[0]; i++)
        if (!strcmp(name, slow_at_100[i].name)) return slow_at_100[i].why;
    return NULL;
}

static void peer_file(fiv_test_t *t, const char *dir, const char *name, int quick, skipped_t *skipped,
                      skipped_t *notes, double *total)
{
    static const long digit_levels[] = {15, 100};
    char pol[1024], resp[1024];
    snprintf(pol, sizeof pol, "%s/%s.pol", dir, name);
    snprintf(resp, sizeof resp, "%s/%s.res", dir, name);
    fiv_qpoly_t q;
    fiv_err_t err = {""};
    if (!strcmp(name, "umand31")) {
        int rc = fiv_poly_read(&q, pol, &err);
        FIV_CHECK(t, rc == FIV_EINPUT, "umand31: a user program, fiv_poly_read must refuse it with FIV_EINPUT "
                  "(rc %d: %s)", rc, err.msg);
        if (rc == FIV_OK) fiv_qpoly_clear(&q);
        skipped_add(skipped, "%s: %s", name, 0,
                    "MPSolve user program (type 'u', no coefficients): fiv_poly_read refuses it with FIV_EINPUT");
        printf("  %-11s skipped: user program, refused with FIV_EINPUT (%s)\n", name, err.msg);
        return;
    }
    res_text_t rt;
    if (res_text_read(&rt, resp)) {
        FIV_CHECK(t, 0, "%s: no readable reference roots %s", name, resp);
        skipped_add(skipped, "%s: %s", name, 0, "no readable .res file");
        res_text_clear(&rt);
        return;
    }
    /* exp50.pol holds more numbers than its degree needs: fiv_poly_read refuses it, MPSolve drops the
     * surplus and the .res holds the roots of what it reads; read here as MPSolve reads it (bench/) */
    int cut = 0, rc = bench_pol_read_as_mpsolve(&q, pol, &err, &cut);
    FIV_CHECK(t, rc == FIV_OK, "%s: fiv_poly_read: %s", name, err.msg);
    FIV_CHECK(t, cut == !strcmp(name, "exp50"), "%s: %s than its degree needs, as exp50 alone of the suite", name,
              cut ? "holds more numbers" : "holds no more numbers");
    if (cut) printf("  %-11s refused by fiv_poly_read (more numbers than its degree needs): read up to the first surplus, as MPSolve reads it\n", name);
    if (rc) {
        skipped_add(skipped, "%s: %s", name, 0, "fiv_poly_read failed (see above)");
        res_text_clear(&rt);
        return;
    }
    FIV_CHECK(t, q.var_log2 == 0, "%s: a .pol file's variable is s itself (var_log2 %ld)", name, q.var_log2);

    /* which references are exact roots (short decimals only) */
    double t0 = now_s();
    char *exact = calloc(rt.n > 0 ? rt.n : 1, 1);
    long n_exact = mark_exact(exact, &q, &rt);
    FIV_CHECK(t, n_exact >= 0, "%s: reference decimals readable as rationals", name);
    if (n_exact < 0) n_exact = 0, memset(exact, 0, rt.n);

    /* read at 3.33 D + 64 bits (at least 400); exact references at more than any working precision the
     * solver reaches, so that their rounding does not blur the containment check */
    double bits = 3.33 * (double)rt.digits + 64;
    mpfr_prec_t base = bits < 400 ? 400 : (mpfr_prec_t)ceil(bits), prec = base;
    if (n_exact > 0 && prec < 4096 + 64) prec = 4096 + 64;
    peer_file_t pf = {name, &q, NULL, 0, NULL, exact, n_exact, INFINITY};
    rc = fiv_res_read(&pf.ref, &pf.nref, resp, prec, &err);
    FIV_CHECK(t, rc == FIV_OK && pf.nref == rt.n, "%s: fiv_res_read: %s (%zu roots, %zu lines)", name, err.msg,
              pf.nref, rt.n);
    if (rc || pf.nref != rt.n) {
        skipped_add(skipped, "%s: %s", name, 0, "reference roots unreadable (see above)");
        if (!rc) fiv_res_free(pf.ref, pf.nref);
        free(exact);
        fiv_qpoly_clear(&q);
        res_text_clear(&rt);
        return;
    }

    /* each reference's own error bound */
    pf.eref = malloc(sizeof(mpfr_t) * (pf.nref > 0 ? pf.nref : 1));
    coefs_t cs = {0, NULL, NULL, 0};
    mpfr_t a, r;
    mpfr_inits2(64, a, r, (mpfr_ptr)0);
    long weak = 0; /* references good to fewer than 102 digits */
    for (size_t i = 0; i < pf.nref; i++) {
        mpfr_init2(pf.eref[i], 64);
        mpc_abs(a, pf.ref[i], MPFR_RNDU);
        if (exact[i]) mpfr_mul_2si(pf.eref[i], a, 2 - (long)prec, MPFR_RNDU); /* both parts rounded */
        else {
            root_bound(pf.eref[i], &q, &cs, pf.ref[i], 1, base + 64, 16 * (base + 64));
            /* much worse than the digits printed (beyond the Newton disc's factor n): a cluster or
             * multiple root? the higher derivatives tell */
            mpfr_set_ui(r, 10, MPFR_RNDN);
            mpfr_pow_si(r, r, 3 - rt.digits, MPFR_RNDN);
            mpfr_mul_ui(r, r, (unsigned long)q.degree, MPFR_RNDN);
            mpfr_mul(r, r, a, MPFR_RNDN);
            if (mpfr_cmp(pf.eref[i], r) > 0) {
                mpfr_t tb;
                mpfr_init2(tb, 64);
                root_bound(tb, &q, &cs, pf.ref[i], 64, base + 64, 16 * (base + 64));
                if (mpfr_cmp(tb, pf.eref[i]) < 0) mpfr_set(pf.eref[i], tb, MPFR_RNDU);
                mpfr_clear(tb);
            }
        }
        if (mpfr_zero_p(pf.eref[i])) continue;
        mpfr_div(r, pf.eref[i], a, MPFR_RNDU);
        mpfr_log10(r, r, MPFR_RNDU);
        double v = -mpfr_get_d(r, MPFR_RNDU);
        if (v < pf.ref_verified) pf.ref_verified = v;
        weak += v < (double)digit_levels[1] + 2;
    }
    mpfr_clears(a, r, (mpfr_ptr)0);
    coefs_clear(&cs);
    double tref = now_s() - t0;
    *total += tref;
    printf("  %-11s reference: %zu roots, %ld digits printed, %ld exact roots, verified to >= %.1f digits "
           "(%ld below 102); %.2f s\n",
           name, pf.nref, rt.digits, n_exact, pf.ref_verified, weak, tref);
    if (weak && n_exact < (long)pf.nref) {
        char why[256];
        snprintf(why, sizeof why, "%ld of %zu reference roots are only good to >= %.1f digits (bound on the distance "
                 "from the .res value to a root; %ld digits printed): the checks there verify that many", weak, pf.nref,
                 pf.ref_verified, rt.digits);
        skipped_add(notes, "%s: %s", name, 0, why);
    }

    for (size_t k = 0; k < sizeof digit_levels / sizeof digit_levels[0]; k++) {
        long digits = digit_levels[k];
        const char *why = digits == 100 && quick ? slow_reason(name) : NULL;
        if (why) {
            skipped_add(skipped, "%s @%ld digits: %s", name, digits, why);
            printf("  %-11s deg %4ld  %3ld digits  skipped: %s\n", name, q.degree, digits, why);
            continue;
        }
        *total += solve_and_check(t, &pf, digits);
    }
    for (size_t i = 0; i < pf.nref; i++) mpfr_clear(pf.eref[i]);
    free(pf.eref);
    free(exact);
    fiv_res_free(pf.ref, pf.nref);
    fiv_qpoly_clear(&q);
    res_text_clear(&rt);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_roots_peer");
    char dir[512];
    if (!fiv_test_shared(dir, sizeof dir, "peer-tests/mpsolve"))
        return fiv_test_skip(&t, "MPSolve peer suite not found (../shared/peer-tests/mpsolve absent)");
    const char *env = getenv("FIV_PEER_QUICK");
    int quick = env && *env && strcmp(env, "0");
    DIR *d = opendir(dir);
    FIV_CHECK(&t, d != NULL, "open %s", dir);
    if (!d) return fiv_test_end(&t);
    char *names[MAX_FILES];
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) && count < MAX_FILES) {
        size_t l = strlen(e->d_name);
        if (l > 4 && strcmp(e->d_name + l - 4, ".pol") == 0) names[count++] = strndup(e->d_name, l - 4);
    }
    closedir(d);
    qsort(names, (size_t)count, sizeof names[0], by_name);
    FIV_CHECK(&t, count > 0, "no .pol files in %s", dir);
    printf("MPSolve peer suite (%s), %d files, digits 15 and 100%s\n", dir, count,
           quick ? " (FIV_PEER_QUICK: the slowest 100-digit passes skipped)" : "");
    skipped_t skipped = {{0}, 0}, notes = {{0}, 0};
    double total = 0, wall0 = now_s();
    for (int i = 0; i < count; i++) {
        peer_file(&t, dir, names[i], quick, &skipped, &notes, &total);
        free(names[i]);
    }
    printf("solves and reference checks %.1f s, whole suite %.1f s\n", total, now_s() - wall0);
    if (notes.n) {
        printf("references that limit the check:\n");
        for (int i = 0; i < notes.n; i++) printf("  %s\n", notes.text[i]), free(notes.text[i]);
    }
    printf("skipped:%s\n", skipped.n ? "" : " none");
    for (int i = 0; i < skipped.n; i++) printf("  %s\n", skipped.text[i]), free(skipped.text[i]);
    return fiv_test_end(&t);
}
