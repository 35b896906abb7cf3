/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plain-data entry points (fiv/plain.h) from C, as a binding uses them. Properties:
 *  - random polynomials with known integer roots (some repeated), given as texts: every disc returned about
 *    its double centre holds exactly cluster_size of the known roots, decided exactly (GMP rationals), and
 *    every known root lies in a disc; an ok row has the digits asked;
 *  - the same coefficients as doubles (exact when they fit), or in descending order, give the same texts;
 *  - a cancel flag already set stops a solve that needs the multiprecision stages: FIV_ECANCEL, no result;
 *  - bad input (no, zero, NaN or unreadable coefficients, too many, a bad method or digits, bad model
 *    options) is refused with one line and no result, the status named by fiv_strerror;
 *  - the model calls (roots, poly, certify, perturb, boundary) give results of the model's degree, the
 *    model's own certified roots certify ok, and a boundary's crossings change stability.
 * Every result is freed (the sanitized build's leak check sees what is not). */
#include <gmp.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/plain.h"
#include "testutil.h"

#define MAXN 24

/* Exact: |k - (re + i im)| <= r. */
static int holds(long k, double re, double im, double r)
{
    mpq_t d, e, rr;
    mpq_inits(d, e, rr, NULL);
    mpq_set_d(d, re);
    mpq_set_si(e, k, 1);
    mpq_sub(d, d, e);
    mpq_mul(d, d, d);
    mpq_set_d(e, im);
    mpq_mul(e, e, e);
    mpq_add(d, d, e);
    mpq_set_d(rr, r);
    mpq_mul(rr, rr, rr);
    int in = mpq_cmp(d, rr) <= 0;
    mpq_clears(d, e, rr, NULL);
    return in;
}

/* c[0..n] = prod (x - root[j]) as integers, ascending powers. */
static void expand(mpz_t *c, const long *root, long n)
{
    mpz_set_ui(c[0], 1);
    for (long k = 1; k <= n; k++) mpz_set_ui(c[k], 0);
    for (long j = 0; j < n; j++) /* times (x - root[j]): c[k] = c[k-1] - root[j] c[k], from the top down */
        for (long k = j + 1; k >= 0; k--) {
            mpz_mul_si(c[k], c[k], -root[j]);
            if (k > 0) mpz_add(c[k], c[k], c[k - 1]);
        }
}

static void check_discs(fiv_test_t *t, const fiv_plain_roots_t *r, const long *root, long n, long digits)
{
    FIV_CHECK(t, r->n == n, "%ld roots for degree %ld", r->n, n);
    for (long i = 0; i < r->n; i++) {
        long in = 0;
        for (long j = 0; j < n; j++) in += holds(root[j], r->re[i], r->im[i], r->radius[i]);
        FIV_CHECK(t, in == r->cluster_size[i], "row %ld (%s) holds %ld known roots, cluster_size %ld", i,
                  r->status_text[i], in, r->cluster_size[i]);
        if (r->status[i] == 0) FIV_CHECK(t, r->digits[i] >= (double)digits, "ok row %ld: %.1f digits", i, r->digits[i]);
    }
    for (long j = 0; j < n; j++) {
        int found = 0;
        for (long i = 0; i < r->n && !found; i++) found = holds(root[j], r->re[i], r->im[i], r->radius[i]);
        FIV_CHECK(t, found, "root %ld in no disc", root[j]);
    }
}

static int same_texts(const fiv_plain_roots_t *a, const fiv_plain_roots_t *b)
{
    if (a->n != b->n) return 0;
    for (long i = 0; i < a->n; i++)
        if (strcmp(a->re_text[i], b->re_text[i]) || strcmp(a->im_text[i], b->im_text[i]) ||
            strcmp(a->radius_text[i], b->radius_text[i]))
            return 0;
    return 1;
}

static void random_polynomials(fiv_test_t *t)
{
    mpz_t c[MAXN + 1];
    for (long k = 0; k <= MAXN; k++) mpz_init(c[k]);
    for (int trial = 0; trial < 30; trial++) {
        long n = fiv_test_int(t, 1, 12), root[MAXN];
        for (long j = 0; j < n; j++) root[j] = j > 0 && fiv_test_int(t, 0, 3) == 0 ? root[j - 1] : fiv_test_int(t, -9, 9);
        expand(c, root, n);
        char *text[MAXN + 1], *rev[MAXN + 1];
        double d[MAXN + 1];
        int fits = 1;
        for (long k = 0; k <= n; k++) {
            text[k] = mpz_get_str(NULL, 10, c[k]);
            rev[n - k] = text[k];
            d[k] = mpz_get_d(c[k]);
            fits &= mpz_cmp_d(c[k], d[k]) == 0;
        }
        long digits = fiv_test_int(t, 5, 40);
        fiv_plain_opts_t o;
        fiv_plain_opts_default(&o);
        o.digits = digits;
        fiv_err_t err;
        fiv_plain_poly_t *p = NULL, *pr = NULL, *pd = NULL;
        fiv_plain_roots_t *r = NULL, *rr = NULL, *rd = NULL;
        int rc = fiv_plain_poly_new(&p, (const char *const *)text, NULL, n + 1, 0, &err);
        FIV_CHECK(t, rc == FIV_OK && fiv_plain_poly_degree(p) == n, "poly: %s", rc ? err.msg : "degree");
        if (!rc && !(rc = fiv_plain_roots(&r, p, &o, &err))) check_discs(t, r, root, n, digits);
        FIV_CHECK(t, rc == FIV_OK, "roots: %s", err.msg);
        if (!fiv_plain_poly_new(&pr, (const char *const *)rev, NULL, n + 1, 1, &err) && !fiv_plain_roots(&rr, pr, &o, &err))
            FIV_CHECK(t, r && same_texts(r, rr), "descending texts differ (trial %d)", trial);
        if (fits && !fiv_plain_poly_new_d(&pd, d, NULL, n + 1, 0, &err) && !fiv_plain_roots(&rd, pd, &o, &err))
            FIV_CHECK(t, r && same_texts(r, rd), "doubles give other texts (trial %d)", trial);
        fiv_plain_roots_free(r), fiv_plain_roots_free(rr), fiv_plain_roots_free(rd);
        fiv_plain_poly_free(p), fiv_plain_poly_free(pr), fiv_plain_poly_free(pd);
        for (long k = 0; k <= n; k++) free(text[k]);
    }
    for (long k = 0; k <= MAXN; k++) mpz_clear(c[k]);
}

static void cancelled(fiv_test_t *t)
{
    long root[MAXN];
    mpz_t c[MAXN + 1];
    char *text[MAXN + 1];
    for (long j = 0; j < MAXN; j++) root[j] = j + 1;
    for (long k = 0; k <= MAXN; k++) mpz_init(c[k]);
    expand(c, root, MAXN);
    for (long k = 0; k <= MAXN; k++) text[k] = mpz_get_str(NULL, 10, c[k]);
    fiv_plain_poly_t *p = NULL;
    fiv_plain_roots_t *r = (fiv_plain_roots_t *)&root; /* must become NULL */
    fiv_err_t err;
    volatile int stop = 1;
    fiv_plain_opts_t o;
    fiv_plain_opts_default(&o);
    o.digits = 2000; /* beyond the double-double tier: the multiprecision sweeps look at the flag */
    o.cancel = &stop;
    int rc = fiv_plain_poly_new(&p, (const char *const *)text, NULL, MAXN + 1, 0, &err);
    if (!rc) rc = fiv_plain_roots(&r, p, &o, &err);
    FIV_CHECK(t, rc == FIV_ECANCEL && r == NULL, "cancelled solve: status %d (%s)", rc, fiv_strerror(rc));
    stop = 0;
    o.digits = 40;
    if (!fiv_plain_roots(&r, p, &o, &err)) {
        check_discs(t, r, root, MAXN, 40);
        fiv_plain_roots_free(r);
    }
    fiv_plain_poly_free(p);
    for (long k = 0; k <= MAXN; k++) free(text[k]), mpz_clear(c[k]);
}

/* rc is a refusal with one line, naming want when not NULL. */
static void refused(fiv_test_t *t, int rc, const void *out, const fiv_err_t *err, const char *want, const char *what)
{
    FIV_CHECK(t, rc == FIV_EINPUT && out == NULL, "%s: status %d", what, rc);
    if (rc) FIV_CHECK(t, err->msg[0] && !strchr(err->msg, '\n') && (!want || strstr(err->msg, want)), "%s: '%s'", what, err->msg);
}

static void bad_input(fiv_test_t *t)
{
    fiv_err_t err;
    fiv_plain_poly_t *p = NULL;
    const char *zero[] = {"0", "0"}, *nan[] = {"1", "nan", "1"}, *word[] = {"1", "two"}, *big[] = {"1e999999", "1"};
    double dn[] = {1, NAN, 1}, dr[] = {1, 2}, di[] = {1, INFINITY};
    refused(t, fiv_plain_poly_new(&p, zero, NULL, 0, 0, &err), p, &err, "no coefficients", "empty");
    refused(t, fiv_plain_poly_new(&p, zero, NULL, 2, 0, &err), p, &err, "zero polynomial", "zero");
    refused(t, fiv_plain_poly_new(&p, nan, NULL, 3, 0, &err), p, &err, "coefficient 1", "nan text");
    refused(t, fiv_plain_poly_new(&p, word, NULL, 2, 0, &err), p, &err, "coefficient 1", "a word");
    refused(t, fiv_plain_poly_new(&p, big, NULL, 2, 0, &err), p, &err, "exponent", "huge exponent");
    refused(t, fiv_plain_poly_new(&p, zero, NULL, 100002, 0, &err), p, &err, "FIV_DEGREE_MAX", "huge degree");
    refused(t, fiv_plain_poly_new_d(&p, dn, NULL, 3, 0, &err), p, &err, "nan", "nan double");
    refused(t, fiv_plain_poly_new_d(&p, dr, di, 2, 0, &err), p, &err, "imaginary part): inf", "inf imaginary part");
    const char *ok[] = {"2", "-3", "1"};
    int rc = fiv_plain_poly_new(&p, ok, NULL, 3, 0, &err);
    FIV_CHECK(t, rc == FIV_OK, "2 - 3x + x^2: %s", err.msg);
    fiv_plain_opts_t o;
    fiv_plain_opts_default(&o);
    fiv_plain_roots_t *r = NULL;
    o.method = "newton";
    refused(t, p ? fiv_plain_roots(&r, p, &o, &err) : FIV_EINPUT, r, &err, "method", "bad method");
    o.method = "modal";
    refused(t, p ? fiv_plain_roots(&r, p, &o, &err) : FIV_EINPUT, r, &err, "modal", "modal on a polynomial");
    o.method = NULL, o.digits = 0;
    refused(t, p ? fiv_plain_roots(&r, p, &o, &err) : FIV_EINPUT, r, &err, "digits", "0 digits");
    fiv_plain_cert_t *c = NULL;
    double v[] = {1, NAN};
    refused(t, p ? fiv_plain_certify(&c, p, v, NULL, 2, NULL, &err) : FIV_EINPUT, c, &err, "value 1", "nan value");
    refused(t, p ? fiv_plain_certify(&c, p, v, NULL, 0, NULL, &err) : FIV_EINPUT, c, &err, "no values", "no values");
    fiv_plain_poly_free(p);
    const char *names[6];
    for (int k = 0; k < 6; k++) names[k] = fiv_strerror(k);
    FIV_CHECK(t, strcmp(names[FIV_EINPUT], names[FIV_ENOMEM]) && strcmp(names[FIV_ENUM], names[FIV_ECANCEL]) &&
                     !strcmp(fiv_strerror(99), "unknown error code"),
              "fiv_strerror names each code");
}

static void model_calls(fiv_test_t *t)
{
    fiv_err_t err;
    fiv_plain_model_t *m = NULL, *none = NULL;
    refused(t, fiv_plain_model_new_csv(&none, "/nonexistent/table.csv", &err), none, &err, "table.csv", "missing csv");
    if (fiv_plain_model_new_paper(&m, &err)) {
        FIV_CHECK(t, 0, "paper: %s", err.msg);
        return;
    }
    FIV_CHECK(t, fiv_plain_model_modes(m) == 16 && !strcmp(fiv_plain_model_mode_name(m, 0), "pin1") &&
                     fiv_plain_model_mode_name(m, 16) == NULL,
              "Table 1 has 16 modes, pin1 first");
    fiv_plain_model_args_t a;
    fiv_plain_model_args_default(&a);
    a.modes = "pin2,pin3,disc5", a.kn = "2e6", a.epsN0 = "10";
    fiv_plain_roots_t *r = NULL;
    int rc = fiv_plain_model_roots(&r, m, &a, NULL, &err);
    FIV_CHECK(t, rc == FIV_OK && r->n == 13, "E1 of three modes: %s", rc ? err.msg : "13 roots");
    fiv_plain_coefs_t *c = NULL;
    rc = fiv_plain_model_poly(&c, m, &a, 128, &err);
    FIV_CHECK(t, rc == FIV_OK && c->degree == 13 && c->prec == 128, "poly: %s", rc ? err.msg : "degree 13");
    if (r && !rc) { /* the model's own certified roots certify ok against it */
        fiv_plain_cert_t *cert = NULL;
        rc = fiv_plain_model_certify(&cert, m, &a, r->re, r->im, r->n, NULL, &err);
        FIV_CHECK(t, rc == FIV_OK && cert->ok == 13 && cert->wrong == 0 && cert->missing == 0, "certify: %s",
                  rc ? err.msg : "not all ok");
        fiv_plain_cert_free(cert);
    }
    fiv_plain_perturb_args_t pa;
    fiv_plain_perturb_args_default(&pa);
    pa.trials = 2, pa.samples = 2;
    fiv_plain_perturb_t *pt = NULL;
    rc = fiv_plain_model_perturb(&pt, m, &a, &pa, &err);
    FIV_CHECK(t, rc == FIV_OK && pt->n == 13 && pt->trials[0] == 2 && pt->trials[1] == 2, "perturb: %s",
              rc ? err.msg : "sizes");
    fiv_plain_model_args_t d;
    fiv_plain_model_args_default(&d);
    d.function = "D", d.modes = "pin2,pin3,disc4,disc5";
    fiv_plain_boundary_args_t ba;
    fiv_plain_boundary_args_default(&ba);
    ba.vary = "mu=0.1:3", ba.scan = 9, ba.tol = 1e-4;
    fiv_plain_boundary_t *b = NULL;
    rc = fiv_plain_model_boundary(&b, m, &d, &ba, &err);
    FIV_CHECK(t, rc == FIV_OK && b->n >= 1 && b->csv && !strncmp(b->csv, "param,lo,hi", 11), "boundary: %s",
              rc ? err.msg : "no crossing");
    for (long i = 0; !rc && i < b->n; i++)
        FIV_CHECK(t, strcmp(b->stability_lo[i], b->stability_hi[i]) && b->lo[i] < b->hi[i], "crossing %ld", i);
    fiv_plain_roots_free(r), fiv_plain_coefs_free(c), fiv_plain_perturb_free(pt), fiv_plain_boundary_free(b);
    r = NULL;
    const char *bad[][2] = {{"mu", "nan"}, {"kn", "-1"}, {"modes", "pin99"}, {"modes", ""}, {"function", "X"}};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        fiv_plain_model_args_t x = a;
        const char *v = bad[k][1];
        if (!strcmp(bad[k][0], "mu")) x.mu = v;
        else if (!strcmp(bad[k][0], "kn")) x.kn = v;
        else if (!strcmp(bad[k][0], "modes")) x.modes = v;
        else x.function = v;
        refused(t, fiv_plain_model_roots(&r, m, &x, NULL, &err), r, &err, NULL, bad[k][0]);
    }
    fiv_plain_model_free(m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_plain");
    random_polynomials(&t);
    cancelled(&t);
    bad_input(&t);
    model_calls(&t);
    return fiv_test_end(&t);
}
