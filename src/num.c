#include "fiv/num.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Strict decimal syntax: [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit.
 * strtod alone would also take "nan", "inf", hex floats and leading blanks. */
static int is_decimal(const char *s)
{
    const char *p = s;
    int digits = 0;
    if (*p == '+' || *p == '-') p++;
    while (isdigit((unsigned char)*p)) { p++; digits++; }
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) { p++; digits++; }
    }
    if (digits == 0) return 0;
    if (*p == 'e' || *p == 'E') {
        int edigits = 0;
        p++;
        if (*p == '+' || *p == '-') p++;
        while (isdigit((unsigned char)*p)) { p++; edigits++; }
        if (edigits == 0) return 0;
    }
    return *p == '\0';
}

int fiv_num_parse(fiv_num_t *x, const char *text, fiv_err_t *err)
{
    size_t len = strlen(text);
    if (len == 0) return fiv_err_set(err, FIV_EINPUT, "empty value, expected a number");
    if (len >= FIV_NUM_TEXT_MAX)
        return fiv_err_set(err, FIV_EINPUT, "number too long (at most %d characters)",
                           FIV_NUM_TEXT_MAX - 1);
    if (strcasecmp(text, "nan") == 0 || strcasecmp(text, "-nan") == 0 || strcasecmp(text, "+nan") == 0)
        return fiv_err_set(err, FIV_EINPUT, "NaN is not allowed");
    if (!is_decimal(text)) return fiv_err_set(err, FIV_EINPUT, "'%s' is not a number", text);
    errno = 0;
    double d = strtod(text, NULL);
    if (!isfinite(d)) return fiv_err_set(err, FIV_EINPUT, "'%s' overflows a double", text);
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
