/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A binding's coefficients as an exact polynomial (fiv/plain.h): texts read as a coefficient file's
 * numbers are (qpoly.h), doubles at their exact binary values; the checks of a file's reader (the zero
 * polynomial, the degree limit) made the same way. */
#include <math.h>
#include <stdlib.h>

#include "fiv/polyio.h"
#include "plain_internal.h"

/* Refuses what no polynomial file may hold: no coefficients, more than FIV_DEGREE_MAX + 1. */
static int check_count(long n, fiv_err_t *err)
{
    if (n <= 0) return fiv_err_set(err, FIV_EINPUT, "no coefficients (a polynomial needs at least one)");
    if (n > FIV_DEGREE_MAX + 1)
        return fiv_err_set(err, FIV_EINPUT, "%ld coefficients: more than FIV_DEGREE_MAX + 1 = %ld", n, FIV_DEGREE_MAX + 1);
    return FIV_OK;
}

static int start(fiv_plain_poly_t **out, long n, int is_complex, fiv_err_t *err)
{
    *out = NULL;
    int rc = check_count(n, err);
    if (rc) return rc;
    fiv_plain_poly_t *p = malloc(sizeof *p);
    if (!p || fiv_qpoly_init(&p->q, n - 1, is_complex)) {
        free(p);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory for %ld coefficients", n);
    }
    *out = p;
    return FIV_OK;
}

/* The end shared with the file readers' checks: the zero polynomial refused, vanishing leading terms dropped. */
static int finish(fiv_plain_poly_t **out, int rc, fiv_err_t *err)
{
    fiv_plain_poly_t *p = *out;
    int zero = 1;
    for (long k = 0; !rc && zero && k <= p->q.degree; k++)
        zero = mpq_sgn(p->q.re[k]) == 0 && (!p->q.is_complex || mpq_sgn(p->q.im[k]) == 0);
    if (!rc && zero) rc = fiv_err_set(err, FIV_EINPUT, "zero polynomial (every coefficient is 0)");
    if (rc) {
        fiv_plain_poly_free(p);
        *out = NULL;
        return rc;
    }
    fiv_qpoly_trim(&p->q);
    return FIV_OK;
}

static int set_text(mpq_t q, const char *text, long k, const char *part, fiv_err_t *err)
{
    if (!text) {
        mpq_set_ui(q, 0, 1);
        return FIV_OK;
    }
    fiv_err_t e;
    int rc = fiv_q_set_decimal(q, text, &e);
    return rc ? fiv_err_set(err, rc, "coefficient %ld (%s part): %s", k, part, e.msg) : FIV_OK;
}

int fiv_plain_poly_new(fiv_plain_poly_t **out, const char *const *re, const char *const *im, long n, int descending,
                       fiv_err_t *err)
{
    int rc = start(out, n, im != NULL, err);
    if (rc) return rc;
    if (!re) rc = fiv_err_set(err, FIV_EINPUT, "no coefficient texts");
    for (long k = 0; k < n && !rc; k++) {
        long power = descending ? n - 1 - k : k;
        rc = set_text((*out)->q.re[power], re[k], k, "real", err);
        if (!rc && im) rc = set_text((*out)->q.im[power], im[k], k, "imaginary", err);
    }
    return finish(out, rc, err);
}

static int set_double(mpq_t q, double x, long k, const char *part, fiv_err_t *err)
{
    if (!isfinite(x)) return fiv_err_set(err, FIV_EINPUT, "coefficient %ld (%s part): %s is not a finite number", k, part,
                                         isnan(x) ? "nan" : x > 0 ? "inf" : "-inf");
    mpq_set_d(q, x); /* exact: a double is a dyadic rational */
    return FIV_OK;
}

int fiv_plain_poly_new_d(fiv_plain_poly_t **out, const double *re, const double *im, long n, int descending,
                         fiv_err_t *err)
{
    int rc = start(out, n, im != NULL, err);
    if (rc) return rc;
    if (!re) rc = fiv_err_set(err, FIV_EINPUT, "no coefficients given");
    for (long k = 0; k < n && !rc; k++) {
        long power = descending ? n - 1 - k : k;
        rc = set_double((*out)->q.re[power], re[k], k, "real", err);
        if (!rc && im) rc = set_double((*out)->q.im[power], im[k], k, "imaginary", err);
    }
    return finish(out, rc, err);
}

void fiv_plain_poly_free(fiv_plain_poly_t *p)
{
    if (!p) return;
    fiv_qpoly_clear(&p->q);
    free(p);
}

long fiv_plain_poly_degree(const fiv_plain_poly_t *p) { return p->q.degree; }
