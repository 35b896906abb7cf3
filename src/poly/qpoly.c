/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/qpoly.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Entries are allocated for degrees 0..degree and every one is initialised, so clear only needs
 * the current degree (trim clears what it drops). A failed init leaves pointers NULL, which clear
 * accepts. */
int fiv_qpoly_init(fiv_qpoly_t *p, long degree, int is_complex)
{
    p->degree = -1;
    p->re = NULL;
    p->im = NULL;
    p->is_complex = is_complex != 0;
    p->var_log2 = 0;
    p->trimmed = 0;
    if (degree < 0) return FIV_EINPUT;
    size_t n = (size_t)degree + 1;
    p->re = malloc(n * sizeof *p->re);
    if (p->is_complex) p->im = malloc(n * sizeof *p->im);
    if (!p->re || (p->is_complex && !p->im)) {
        free(p->re);
        free(p->im);
        p->re = p->im = NULL;
        return FIV_ENOMEM;
    }
    for (size_t k = 0; k < n; k++) {
        mpq_init(p->re[k]);
        if (p->im) mpq_init(p->im[k]);
    }
    p->degree = degree;
    return FIV_OK;
}

void fiv_qpoly_clear(fiv_qpoly_t *p)
{
    for (long k = 0; p->re && k <= p->degree; k++) {
        mpq_clear(p->re[k]);
        if (p->im) mpq_clear(p->im[k]);
    }
    free(p->re);
    free(p->im);
    p->re = p->im = NULL;
    p->degree = -1;
}

static int coef_is_zero(const fiv_qpoly_t *p, long k)
{
    return mpq_sgn(p->re[k]) == 0 && (!p->im || mpq_sgn(p->im[k]) == 0);
}

void fiv_qpoly_trim(fiv_qpoly_t *p)
{
    /* Degree 0 is kept even when zero: the caller decides what a zero polynomial means. */
    while (p->degree > 0 && coef_is_zero(p, p->degree)) {
        mpq_clear(p->re[p->degree]);
        if (p->im) mpq_clear(p->im[p->degree]);
        p->degree--;
        p->trimmed++;
    }
}

void fiv_qpoly_get_mpc(mpc_t c, const fiv_qpoly_t *p, long k)
{
    if (k < 0 || k > p->degree) {
        mpc_set_ui(c, 0, MPC_RNDNN);
        return;
    }
    mpfr_set_q(mpc_realref(c), p->re[k], MPFR_RNDN);
    if (p->im) mpfr_set_q(mpc_imagref(c), p->im[k], MPFR_RNDN);
    else mpfr_set_zero(mpc_imagref(c), 1);
}

/* The text as it may appear inside a one-line message: at most 40 characters, non-printing
 * bytes shown as '?', so hostile input cannot break the one-line contract. */
static void quote(char *out, size_t size, const char *text)
{
    size_t n = 0, max = 40;
    for (; text[n] && n < max && n + 4 < size; n++)
        out[n] = isprint((unsigned char)text[n]) ? text[n] : '?';
    out[n] = '\0';
    if (text[n] && n + 4 <= size) strcpy(out + n, "...");
}

static int not_a_number(const char *text, fiv_err_t *err)
{
    char q[48];
    quote(q, sizeof q, text);
    return fiv_err_set(err, FIV_EINPUT, "'%s' is not a number", q);
}

static size_t span_digits(const char *s)
{
    size_t n = 0;
    while (isdigit((unsigned char)s[n])) n++;
    return n;
}

/* "p/q": integers, q unsigned and non-zero. mpz_set_str would skip blanks, so the syntax is
 * checked first. */
static int set_ratio(mpq_t q, const char *text, const char *num, const char *slash, int neg,
                     fiv_err_t *err)
{
    size_t nn = span_digits(num), nd = span_digits(slash + 1);
    if (nn == 0 || num + nn != slash || nd == 0 || slash[1 + nd] != '\0')
        return not_a_number(text, err);
    char *buf = malloc(nn + 1);
    if (!buf) return fiv_err_set(err, FIV_ENOMEM, "out of memory reading a number");
    memcpy(buf, num, nn);
    buf[nn] = '\0';
    mpz_set_str(mpq_numref(q), buf, 10);
    free(buf);
    mpz_set_str(mpq_denref(q), slash + 1, 10);
    if (mpz_sgn(mpq_denref(q)) == 0) {
        char qt[48];
        quote(qt, sizeof qt, text);
        mpq_set_ui(q, 0, 1);
        return fiv_err_set(err, FIV_EINPUT, "'%s': zero denominator", qt);
    }
    if (neg) mpz_neg(mpq_numref(q), mpq_numref(q));
    mpq_canonicalize(q);
    return FIV_OK;
}

/* Reads "(e|E)[+-]digits" at *s. Returns 0 on bad syntax; *big is set when |exp| exceeds
 * FIV_DECIMAL_EXP_MAX (digits are still consumed, so the value never overflows). */
static int read_exponent(const char **s, long *exp, int *big)
{
    const char *p = *s + 1;
    int neg = 0;
    if (*p == '+' || *p == '-') neg = *p++ == '-';
    size_t n = span_digits(p);
    if (n == 0) return 0;
    long e = 0;
    *big = 0;
    for (size_t i = 0; i < n; i++) {
        if (e <= FIV_DECIMAL_EXP_MAX) e = 10 * e + (p[i] - '0');
        if (e > FIV_DECIMAL_EXP_MAX) *big = 1;
    }
    *exp = neg ? -e : e;
    *s = p + n;
    return 1;
}

/* q = sign * digits * 10^scale, digits being the concatenated integer and fraction digits. */
static int set_scaled(mpq_t q, const char *ip, size_t ni, const char *fp, size_t nf, long scale,
                      int neg, fiv_err_t *err)
{
    char *buf = malloc(ni + nf + 1);
    if (!buf) return fiv_err_set(err, FIV_ENOMEM, "out of memory reading a number");
    memcpy(buf, ip, ni);
    memcpy(buf + ni, fp, nf);
    buf[ni + nf] = '\0';
    mpz_set_str(mpq_numref(q), buf, 10);
    free(buf);
    mpz_set_ui(mpq_denref(q), 1);
    if (mpz_sgn(mpq_numref(q)) == 0) return FIV_OK; /* 0.e-1756 is just 0 */
    if (scale >= 0) {
        mpz_t t;
        mpz_init(t);
        mpz_ui_pow_ui(t, 10, (unsigned long)scale);
        mpz_mul(mpq_numref(q), mpq_numref(q), t);
        mpz_clear(t);
    } else {
        mpz_ui_pow_ui(mpq_denref(q), 10, (unsigned long)-scale);
    }
    if (neg) mpz_neg(mpq_numref(q), mpq_numref(q));
    mpq_canonicalize(q);
    return FIV_OK;
}

int fiv_q_set_decimal(mpq_t q, const char *text, fiv_err_t *err)
{
    const char *s = text;
    int neg = 0;
    if (*s == '+' || *s == '-') neg = *s++ == '-';
    const char *slash = strchr(s, '/');
    if (slash) return set_ratio(q, text, s, slash, neg, err);

    const char *ip = s, *fp = "";
    size_t ni = span_digits(ip), nf = 0;
    s += ni;
    if (*s == '.') {
        fp = s + 1;
        nf = span_digits(fp);
        s = fp + nf;
    }
    if (ni + nf == 0) return not_a_number(text, err);
    long exp = 0;
    int big = 0;
    if ((*s == 'e' || *s == 'E') && !read_exponent(&s, &exp, &big)) return not_a_number(text, err);
    if (*s != '\0') return not_a_number(text, err);
    if (big) {
        char qt[48];
        quote(qt, sizeof qt, text);
        return fiv_err_set(err, FIV_EINPUT, "'%s': exponent beyond +-%ld", qt, FIV_DECIMAL_EXP_MAX);
    }
    return set_scaled(q, ip, ni, fp, nf, exp - (long)nf, neg, err);
}
