/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/num.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Decimal exponents beyond this never reach strtod or MPFR: a double's range needs less than 400
 * (with at most FIV_NUM_TEXT_MAX mantissa digits), so a nonzero mantissa over- or underflows and
 * a zero one is refused; MPFR 4.2 misreads some huge exponents (it reads
 * ".02e-6666666666666666666666666666888888888888888888888888055886666666663" as +Inf, strtod
 * as 0). */
#define NUM_EXP_MAX 1000

/* Strict decimal syntax: [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit.
 * strtod alone would also take "nan", "inf", hex floats and leading blanks. Sets *nonzero when a
 * mantissa digit is not 0 and *e10 to the exponent (its magnitude capped just above NUM_EXP_MAX). */
static int is_decimal(const char *s, int *nonzero, long *e10)
{
    const char *p = s;
    int digits = 0;
    *nonzero = 0;
    *e10 = 0;
    if (*p == '+' || *p == '-') p++;
    while (isdigit((unsigned char)*p)) { *nonzero |= *p != '0'; p++; digits++; }
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) { *nonzero |= *p != '0'; p++; digits++; }
    }
    if (digits == 0) return 0;
    if (*p == 'e' || *p == 'E') {
        int edigits = 0, neg = 0;
        p++;
        if (*p == '+' || *p == '-') neg = *p++ == '-';
        while (isdigit((unsigned char)*p)) {
            if (*e10 <= NUM_EXP_MAX) *e10 = 10 * *e10 + (*p - '0');
            p++;
            edigits++;
        }
        if (edigits == 0) return 0;
        if (neg) *e10 = -*e10;
    }
    return *p == '\0';
}

/* text (shorter than FIV_NUM_TEXT_MAX) as it may appear in a one-line message: non-printing
 * bytes (a newline, an escape sequence) shown as '?'. */
static const char *shown(char out[FIV_NUM_TEXT_MAX], const char *text)
{
    size_t n = 0;
    for (; text[n] && n + 1 < FIV_NUM_TEXT_MAX; n++)
        out[n] = isprint((unsigned char)text[n]) ? text[n] : '?';
    out[n] = '\0';
    return out;
}

int fiv_num_parse(fiv_num_t *x, const char *text, fiv_err_t *err)
{
    char q[FIV_NUM_TEXT_MAX];
    size_t len = strlen(text);
    if (len == 0) return fiv_err_set(err, FIV_EINPUT, "empty value, expected a number");
    if (len >= FIV_NUM_TEXT_MAX)
        return fiv_err_set(err, FIV_EINPUT, "number too long (at most %d characters)",
                           FIV_NUM_TEXT_MAX - 1);
    if (strcasecmp(text, "nan") == 0 || strcasecmp(text, "-nan") == 0 || strcasecmp(text, "+nan") == 0)
        return fiv_err_set(err, FIV_EINPUT, "NaN is not allowed");
    int nonzero;
    long e10;
    if (!is_decimal(text, &nonzero, &e10))
        return fiv_err_set(err, FIV_EINPUT, "'%s' is not a number", shown(q, text));
    int huge = e10 > NUM_EXP_MAX || e10 < -NUM_EXP_MAX;
    if (huge && !nonzero)
        return fiv_err_set(err, FIV_EINPUT, "'%s': exponent beyond +-%d", shown(q, text),
                           NUM_EXP_MAX);
    errno = 0;
    double d = huge ? (e10 > 0 ? INFINITY : 0) : strtod(text, NULL);
    if (!isfinite(d))
        return fiv_err_set(err, FIV_EINPUT, "'%s' overflows a double", shown(q, text));
    /* Below double's normal range the double and the text (which MPFR reads) would disagree:
     * 1e-400 is 0 as a double, 1e-320 a double of a few bits. */
    if (nonzero && !(fabs(d) >= DBL_MIN))
        return fiv_err_set(err, FIV_EINPUT, "'%s' underflows a double (magnitude below %.3g)",
                           shown(q, text), DBL_MIN);
    x->d = d;
    x->is_inf = 0;
    memcpy(x->text, text, len + 1);
    return FIV_OK;
}

int fiv_num_parse_or_inf(fiv_num_t *x, const char *text, fiv_err_t *err)
{
    if (strcasecmp(text, "inf") == 0 || strcasecmp(text, "+inf") == 0 ||
        strcasecmp(text, "infinity") == 0) {
        x->d = INFINITY;
        x->is_inf = 1;
        strcpy(x->text, "inf");
        return FIV_OK;
    }
    return fiv_num_parse(x, text, err);
}

void fiv_num_from_double(fiv_num_t *x, double d)
{
    x->d = d;
    x->is_inf = isinf(d) && d > 0;
    if (x->is_inf) strcpy(x->text, "inf");
    else snprintf(x->text, sizeof x->text, "%a", d); /* hexadecimal: the double's exact value */
}

void fiv_num_get_mpfr(mpfr_t rop, const fiv_num_t *x)
{
    if (x->is_inf) mpfr_set_inf(rop, 1);
    else mpfr_set_str(rop, x->text, 0, MPFR_RNDN); /* base 0: decimal, or hex from fiv_num_from_double */
}

void fiv_shortest_decimal(char buf[32], double v)
{
    /* %.15g already gives the shortest text of a double that has one of at most 15 digits (%g drops
     * the trailing zeros); 17 always reads back */
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
}
