/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Polynomial readers: exact decimals, fiv's coef format, MPSolve's .pol inputs and .res roots.
 * The peer part reads MPSolve's own test suite from FIV_SHARED_DIR (never copied here) and checks
 * each reading against MPSolve's reference roots. */
#include "fiv/polyio.h"
#include "testutil.h"

#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- helpers ----------------------------------------------------------------------------- */

static int q_equals_str(const mpq_t q, const char *expected)
{
    mpq_t e;
    mpq_init(e);
    mpq_set_str(e, expected, 10);
    mpq_canonicalize(e);
    int eq = mpq_equal(q, e);
    mpq_clear(e);
    return eq;
}

/* Coefficient k of p is exactly re + im i (im NULL: p must be real). */
static void expect_coef(fiv_test_t *t, const char *what, const fiv_qpoly_t *p, long k,
                        const char *re, const char *im)
{
    FIV_CHECK(t, k <= p->degree && q_equals_str(p->re[k], re), "%s: re[%ld] != %s", what, k, re);
    if (im) {
        FIV_CHECK(t, p->is_complex && k <= p->degree && q_equals_str(p->im[k], im),
                  "%s: im[%ld] != %s", what, k, im);
    }
}

static int parse_str(fiv_qpoly_t *p, const char *text, const char *name, fiv_err_t *err)
{
    return fiv_poly_parse(p, text, strlen(text), name, err);
}

static char *write_temp(const char *text, size_t len)
{
    char *path = strdup("/tmp/fiv_test_polyio_XXXXXX");
    int fd = mkstemp(path);
    if (fd < 0) {
        free(path);
        return NULL;
    }
    ssize_t w = write(fd, text, len);
    close(fd);
    if (w != (ssize_t)len) {
        remove(path);
        free(path);
        return NULL;
    }
    return path;
}

/* ---- (2) exact decimals ------------------------------------------------------------------ */

/* Property: fiv_q_set_decimal gives the exact rational the text denotes (no rounding anywhere),
 * and refuses everything that is not [+-]digits[.digits][(e|E)[+-]digits] or p/q. */
static void test_decimal_exact(fiv_test_t *t)
{
    static const struct { const char *text, *value; } good[] = {
        {"0.1", "1/10"},
        {"-2.5E+3", "-2500"}, {"3/4", "3/4"}, {"-3/6", "-1/2"}, {"+7", "7"}, {"0.e-1756", "0"},
        {".5", "1/2"}, {"5.", "5"}, {"007.50", "15/2"}, {"-0.0", "0"}, {"1.25e-3", "1/800"},
        {"0.1e1", "1"}, {"123e0", "123"}, {"1E2", "100"}, {"0/5", "0"}, {"10/4", "5/2"},
        {"-0.999999000001e0", "-999999000001/1000000000000"}};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        mpq_t q;
        mpq_init(q);
        fiv_err_t err = {""};
        int rc = fiv_q_set_decimal(q, good[i].text, &err);
        FIV_CHECK(t, rc == FIV_OK && q_equals_str(q, good[i].value), "'%s' -> %s (rc %d: %s)",
                  good[i].text, good[i].value, rc, err.msg);
        mpq_clear(q);
    }

    /* The exponent limit is inclusive; beyond it the message says so (hostile input cannot make
     * us build 10^huge). */
    mpq_t q;
    mpq_init(q);
    fiv_err_t err = {""};
    mpq_t want;
    mpq_init(want);
    mpz_ui_pow_ui(mpq_denref(want), 10, 300);
    mpz_set_ui(mpq_numref(want), 1);
    FIV_CHECK(t, fiv_q_set_decimal(q, "1e-300", &err) == FIV_OK && mpq_equal(q, want),
              "1e-300 is exactly 1/10^300");
    mpq_clear(want);
    FIV_CHECK(t, fiv_q_set_decimal(q, "1e100000", &err) == FIV_OK, "1e100000 accepted: %s", err.msg);
    FIV_CHECK(t, mpz_sizeinbase(mpq_numref(q), 10) == 100001, "1e100000 has 100001 digits");
    FIV_CHECK(t, fiv_q_set_decimal(q, "-1e-100000", &err) == FIV_OK, "1e-100000 accepted");
    FIV_CHECK(t, fiv_q_set_decimal(q, "1e100001", &err) == FIV_EINPUT && strstr(err.msg, "exponent"),
              "1e100001 refused for its exponent: %s", err.msg);
    FIV_CHECK(t, fiv_q_set_decimal(q, "0e-999999999999999999999999", &err) == FIV_EINPUT,
              "huge exponent refused even on zero");
    FIV_CHECK(t, fiv_q_set_decimal(q, "1/0", &err) == FIV_EINPUT && strstr(err.msg, "denominator"),
              "1/0 refused for its denominator: %s", err.msg);

    static const char *bad[] = {"", "+", "-", ".", "e5", "1e", "1e+", "nan", "NaN", "inf", "-inf",
                                "0x10", "0x1p3", "1.2.3", "--1", "+-1", "1/-2", "1.5/2", "/2", "1/",
                                " 1", "1 ", "1,5", "1e5.5", "1d5", "12a", "1/2/3", "e", "\x01"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err.msg[0] = '\0';
        int rc = fiv_q_set_decimal(q, bad[i], &err);
        FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "is not a number"), "'%s' refused: %s",
                  bad[i], err.msg);
        FIV_CHECK(t, !strchr(err.msg, '\n') && !strchr(err.msg, '\x01'), "message is one clean line");
    }
    mpq_clear(q);
}

/* Property: for random digit strings, point positions and exponents, the value is exactly
 * digits * 10^(exponent - fraction digits), whatever way it is spelled. */
static void test_decimal_random(fiv_test_t *t)
{
    mpq_t got, want;
    mpz_t pw;
    mpq_init(got);
    mpq_init(want);
    mpz_init(pw);
    for (int trial = 0; trial < 300; trial++) {
        char digits[80], text[128];
        int nd = (int)fiv_test_int(t, 1, 60), point = (int)fiv_test_int(t, 0, nd);
        long e = fiv_test_int(t, -400, 400);
        for (int i = 0; i < nd; i++) digits[i] = (char)('0' + fiv_test_int(t, 0, 9));
        digits[nd] = '\0';
        int neg = (int)fiv_test_int(t, 0, 1);
        const char *echar = fiv_test_int(t, 0, 1) ? "e" : "E";
        snprintf(text, sizeof text, "%s%.*s.%s%s%+ld", neg ? "-" : "", point, digits, digits + point,
                 echar, e);
        mpz_set_str(mpq_numref(want), digits, 10);
        mpz_set_ui(mpq_denref(want), 1);
        long scale = e - (nd - point);
        mpz_ui_pow_ui(pw, 10, (unsigned long)(scale < 0 ? -scale : scale));
        if (scale >= 0) mpz_mul(mpq_numref(want), mpq_numref(want), pw);
        else mpz_set(mpq_denref(want), pw);
        if (neg) mpq_neg(want, want);
        mpq_canonicalize(want);
        fiv_err_t err = {""};
        int rc = fiv_q_set_decimal(got, text, &err);
        FIV_CHECK(t, rc == FIV_OK && mpq_equal(got, want), "'%s' read exactly (%s)", text, err.msg);
    }
    mpz_clear(pw);
    mpq_clear(got);
    mpq_clear(want);
}

/* Property: fiv_qpoly_get_mpc rounds each exact part once, to nearest, at the target precision. */
static void test_get_mpc(fiv_test_t *t)
{
    fiv_qpoly_t p;
    fiv_err_t err = {""};
    int rc = parse_str(&p, "1/3 -2/7\n1\n", "mpc.txt", &err);
    FIV_CHECK(t, rc == FIV_OK, "parse: %s", err.msg);
    if (rc) return;
    mpc_t c;
    mpfr_t want;
    mpc_init2(c, 20);
    mpfr_init2(want, 20);
    fiv_qpoly_get_mpc(c, &p, 0);
    mpfr_set_q(want, p.re[0], MPFR_RNDN);
    FIV_CHECK(t, mpfr_equal_p(mpc_realref(c), want), "re rounded to nearest at 20 bits");
    mpfr_set_q(want, p.im[0], MPFR_RNDN);
    FIV_CHECK(t, mpfr_equal_p(mpc_imagref(c), want), "im rounded to nearest at 20 bits");
    fiv_qpoly_get_mpc(c, &p, 5);
    FIV_CHECK(t, mpc_cmp_si(c, 0) == 0, "beyond the degree: 0");
    mpfr_clear(want);
    mpc_clear(c);
    fiv_qpoly_clear(&p);
}

/* ---- small files of every kind ----------------------------------------------------------- */

typedef struct {
    const char *what, *text;
    long degree, trimmed;
    int is_complex;
    const char *coefs[8][2]; /* re, im (im NULL for real), lowest degree first */
} small_case_t;

/* Property: every .pol type code and header form puts each value at the right degree and part
 * (complex rational: re_num re_den im_num im_den; sparse: degree then value), exactly. */
static void test_small_files(fiv_test_t *t)
{
    static const small_case_t cases[] = {
        {"dri", "dri 0 2\n1 -3 2\n", 2, 0, 0, {{"1"}, {"-3"}, {"2"}}},
        {"dri spread", "! c\ndri\n0 2 1\n\n ! mid\n-3\n   2", 2, 0, 0, {{"1"}, {"-3"}, {"2"}}},
        {"dci", "dci 0 1\n1 2\n3 4\n", 1, 0, 1, {{"1", "2"}, {"3", "4"}}},
        {"drq", "drq 0 1\n1 3\n-2 4\n", 1, 0, 0, {{"1/3"}, {"-1/2"}}},
        {"drq negative denominator", "drq 0 1\n1 -3\n1 1\n", 1, 0, 0, {{"-1/3"}, {"1"}}},
        {"dcq", "dcq 0 1\n1 2 3 4\n5 6 7 8\n", 1, 0, 1, {{"1/2", "3/4"}, {"5/6", "7/8"}}},
        {"drf", "drf 15 1\n0.1 1e-3\n", 1, 0, 0, {{"1/10"}, {"1/1000"}}},
        {"dcf", "dcf 0 1\n0.5 -1.5\n2 0\n", 1, 0, 1, {{"1/2", "-3/2"}, {"2", "0"}}},
        {"sri", "sri 0 5 2\n5 1\n0 -1\n", 5, 0, 0, {{"-1"}, {"0"}, {"0"}, {"0"}, {"0"}, {"1"}}},
        {"sci", "sci 0 3 2\n0 1 2\n3 0 1\n", 3, 0, 1, {{"1", "2"}, {"0", "0"}, {"0", "0"}, {"0", "1"}}},
        {"srq", "srq 0 2 2\n2 3 4\n0 1 1\n", 2, 0, 0, {{"1"}, {"0"}, {"3/4"}}},
        {"scq", "scq 0 1 1\n1 1 2 3 4\n", 1, 0, 1, {{"0", "0"}, {"1/2", "3/4"}}},
        {"srf", "srf 15 2 2\n0 1.0e-3\n2 1\n", 2, 0, 0, {{"1/1000"}, {"0"}, {"1"}}},
        {"dri trailing zeros trimmed", "dri 0 3\n1 2 0 0\n", 1, 2, 0,
         {{"1"}, {"2"}}},
        {"newer real rational", "Degree=2;\nReal;\nRational;\n1/2 -3/4 1\n", 2, 0, 0,
         {{"1/2"}, {"-3/4"}, {"1"}}},
        {"newer complex", "! x\nDegree = 1 ;\nComplex; Monomial;\n1 2\n3 4\n", 1, 0, 1,
         {{"1", "2"}, {"3", "4"}}},
        {"newer default is complex", "Degree=1;\n1 2 3 4\n", 1, 0, 1, {{"1", "2"}, {"3", "4"}}},
        {"newer sparse", "Degree=4;\nSparse;\nReal;\nInteger;\nPrecision=10;\n4 1\n0 -1\n", 4, 0, 0,
         {{"-1"}, {"0"}, {"0"}, {"0"}, {"1"}}},
        {"newer sparse complex", "Degree=3;\nSparse;\nComplex;\nFloatingPoint;\n3 1 0\n0 0 -1.5\n", 3,
         0, 1, {{"0", "-3/2"}, {"0", "0"}, {"0", "0"}, {"1", "0"}}},
        {"newer Rational, one number p/q each (MPSolve's documentation)", "Degree = 2; Dense; Rational; Real;\n6/1\n-5\n1/1\n",
         2, 0, 0, {{"6"}, {"-5"}, {"1"}}},
        {"coef", "# c\n1\n-2.5\n", 1, 0, 0, {{"1"}, {"-5/2"}}},
        {"coef complex mixed", "1 2\n3\t4\n5\n", 2, 0, 1, {{"1", "2"}, {"3", "4"}, {"5", "0"}}},
        {"coef CRLF", "1\r\n\r\n2 -1\r\n", 1, 0, 1, {{"1", "0"}, {"2", "-1"}}},
        {"coef re,im under its header", "# c\n RE , im \n1,2\n3 ,\t-4\n", 1, 0, 1, {{"1", "2"}, {"3", "-4"}}},
        {"coef header CRLF", "re,im\r\n2 , -1\r\n", 0, 0, 1, {{"2", "-1"}}},
        {"coef UTF-8 byte order mark", "\xEF\xBB\xBF# c\n1\n-2.5\n", 1, 0, 0, {{"1"}, {"-5/2"}}},
        {"coef byte order mark then a number", "\xEF\xBB\xBF" "1\n2\n", 1, 0, 0, {{"1"}, {"2"}}},
        {"legacy .pol after a byte order mark", "\xEF\xBB\xBF" "dri 0 1\n1 2\n", 1, 0, 0, {{"1"}, {"2"}}},
        {"coef trimmed", "1\n0\n2\n0\n0 0\n", 2, 2, 1, {{"1", "0"}, {"0", "0"}, {"2", "0"}}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const small_case_t *c = &cases[i];
        fiv_qpoly_t p;
        fiv_err_t err = {""};
        int rc = parse_str(&p, c->text, "small", &err);
        FIV_CHECK(t, rc == FIV_OK, "%s: parses (%s)", c->what, err.msg);
        if (rc) continue;
        FIV_CHECK(t, p.degree == c->degree && p.trimmed == c->trimmed && p.is_complex == c->is_complex,
                  "%s: degree %ld trimmed %ld complex %d", c->what, p.degree, p.trimmed, p.is_complex);
        for (long k = 0; k <= c->degree && k <= p.degree; k++)
            expect_coef(t, c->what, &p, k, c->coefs[k][0], c->coefs[k][1]);
        FIV_CHECK(t, p.var_log2 == 0, "%s: plain variable", c->what);
        fiv_qpoly_clear(&p);
    }
}

/* ---- (3) bad input ----------------------------------------------------------------------- */

typedef struct {
    const char *text;
    size_t len; /* 0: strlen */
    long line;
    const char *says;
} bad_case_t;

/* Property: every malformed input is FIV_EINPUT with one line "NAME:LINE: ..." naming the right
 * line and what is wrong, and leaves nothing to free. */
static void check_bad(fiv_test_t *t, const bad_case_t *c, const char *name)
{
    fiv_qpoly_t p;
    fiv_err_t err = {""};
    size_t len = c->len ? c->len : strlen(c->text);
    int rc = fiv_poly_parse(&p, c->text, len, name, &err);
    char prefix[64];
    snprintf(prefix, sizeof prefix, "%s:%ld: ", name, c->line);
    FIV_CHECK(t, rc == FIV_EINPUT, "'%.40s' refused (rc %d)", c->text, rc);
    FIV_CHECK(t, strncmp(err.msg, prefix, strlen(prefix)) == 0 && strstr(err.msg, c->says),
              "'%.40s': message '%s' starts with '%s' and says '%s'", c->text, err.msg, prefix,
              c->says);
    FIV_CHECK(t, !strchr(err.msg, '\n'), "one line: %s", err.msg);
    if (rc == FIV_OK) fiv_qpoly_clear(&p);
    fiv_qpoly_clear(&p); /* harmless after a failure */
}

static void test_bad_inputs(fiv_test_t *t)
{
    static const bad_case_t cases[] = {
        /* coef format */
        {"1\n2\nx\n", 0, 3, "'x' is not a number"},
        {"1\nnan\n", 0, 2, "'nan' is not a number"},
        {"inf\n", 0, 1, "'inf' is not a number"},
        {"1\n0x10\n", 0, 2, "not a number"},
        {"1\n1.2.3\n", 0, 2, "not a number"},
        {"1\n1e\n", 0, 2, "not a number"},
        {"1\n--1\n", 0, 2, "not a number"},
        {"1\n1e100001\n", 0, 2, "exponent"},
        {"1\n1/0\n", 0, 2, "zero denominator"},
        {"1 2 3\n", 0, 1, "expected 're' or 're im'"},
        {"1,\n", 0, 1, "a comma in a coefficient"},
        {"1 ,, 2\n", 0, 1, "a comma in a coefficient"},
        /* the decimal-comma trap: 2,5 is not read as 2 + 5i without the header that says so */
        {"# p\n1\n2,5\n", 0, 3, "'2,5': a comma in a coefficient (a decimal comma is not read"},
        {"1 2\n3, 4\n", 0, 2, "a comma in a coefficient"},
        {"re,im\n1,2\n3\n", 0, 3, "expected 're,im' (as the header on line 1 says), found '3'"},
        {"re,im\n1,2\n3 4\n", 0, 3, "expected 're,im'"},
        {"re,im\n1,2,3\n", 0, 2, "expected 're,im'"},
        {"1\nre,im\n2,3\n", 0, 2, "a comma in a coefficient"}, /* a header comes first or not at all */
        {"# h\nre,im\n# nothing\n", 0, 3, "no coefficients (only a header)"},
        /* byte order marks: UTF-8's skipped (above), the others named */
        {"\xFF\xFE" "1\0\n\0", 6, 1, "UTF-16 (little-endian), as its byte order mark says"},
        {"\xFE\xFF\0" "1\0\n", 6, 1, "UTF-16 (big-endian)"},
        {"\xFF\xFE\0\0" "1\0\0\0", 8, 1, "UTF-32 (little-endian)"},
        {"\xEF\xBB\xBF", 0, 1, "empty file"},
        {"\xEF\xBB\xBF" "1\nx\n", 0, 2, "'x' is not a number"},
        {"0\n0.0\n0e5 -0\n", 0, 3, "zero polynomial"},
        {"# variable: t = s * 2^3\n1\n", 0, 1, "variable"},
        {"# variable: t = s / 2^x\n1\n", 0, 1, "variable"},
        {"# variable: t = s / 2^3\n# variable: t = s / 2^4\n1\n", 0, 2, "variable"},
        {"# a\n# b\n", 0, 2, "no coefficients"},
        {"", 0, 1, "empty file"},
        {"  \n\n", 0, 1, "empty file"},
        {"1\n2\0\n", 5, 2, "NUL byte"},
        /* legacy .pol */
        {"dri\n0\n3\n1\n2\n", 0, 5, "too few coefficients"},
        {"dri\n0\n1\n1\n2\n3\nx\n", 0, 6, "1 more number from '3' on: the file holds more than its degree 1 needs"},
        {"dri 0 1\n1 2\n3 4\n", 0, 3, "2 more numbers from '3' on: the file holds more than its degree 1 needs (2 coefficients)"},
        {"dri\n0\n1\n1\n2\nx\n", 0, 6, "trailing junk 'x'"},
        {"drq\n0\n1\n1 2\n3 4\n5 6/7\n", 0, 6, "1 more number from '5' on"},
        {"drq\n0\n1\n1 2\n3 4\n6/7\n", 0, 6, "trailing junk '6/7'"},
        {"sri 0 3 1\n3 1\n0 1\n", 0, 3, "2 more numbers from '0' on, after the entries its header counts"},
        {"dri\n0\n-1\n", 0, 3, "degree"},
        {"dri\n0\n100001\n1\n", 0, 3, "degree"},
        {"dri\n0\n99999999999999999999999\n", 0, 3, "degree"},
        {"dri\n0\n2.5\n", 0, 3, "not an integer"},
        {"sri\n0\n3\n2\n0 1\n4 1\n", 0, 6, "degree"},
        {"sri\n0\n3\n2\n3 1\n3 2\n", 0, 6, "twice"},
        {"sri\n0\n3\n2\n-1 1\n", 0, 5, "degree"},
        {"sri 0 2 5\n", 0, 1, "number of sparse entries"},
        {"sri 0 2 2\n0 1\n", 0, 2, "too few entries"},
        {"sri 0 2 2\n0 1\n2\n", 0, 3, "no coefficient"},
        {"drq\n0\n1\n1 0\n1 1\n", 0, 4, "zero denominator"},
        {"dcq 0 0\n1 1 1 0\n", 0, 2, "zero denominator"},
        {"dri 0 1\n1.5 2\n", 0, 2, "integer"},
        {"drq 0 1\n1 2\n1/2 3\n", 0, 3, "integer"},
        {"drf 0 1\n1.5 abc\n", 0, 2, "'abc' is not a number"},
        {"dri 0 2\n0 0 0\n", 0, 2, "zero polynomial"},
        {"! user\nuri\n0\n31\n",
         0, 2, "MPSolve user-program polynomial (type 'uri'): no coefficients to read"},
        {"dxi 0 1 1 1", 0, 1, "type code"},
        {"! a .pol by its comments\nxy 0 1 1 1\n", 0, 2, "unknown MPSolve type code 'xy'"},
        {"dri\n0\n", 0, 2, "incomplete"},
        {"dri\nx\n", 0, 2, "precision"},
        /* newer .pol */
        {"Real;\nMonomial;\n1 2\n", 0, 2, "Degree"},
        {"Degree=2;\nFoo;\n1 2 3\n", 0, 2, "unknown"},
        {"Degree=1;\nChebyshev;\n1 1\n", 0, 2, "Monomial"},
        {"Degree=-3;\n", 0, 1, "Degree"},
        {"Degree=100001;\n", 0, 1, "Degree"},
        {"Degree=abc;\n", 0, 1, "Degree"},
        {"Degree=2; Real\n", 0, 1, "expected ';'"},
        {"Degree=2;\nReal;\n1\n2\n", 0, 4, "too few coefficients"},
        {"Degree=1;\nReal;\n1\n2\n;\n", 0, 5, "trailing junk ';'"},
        {"Degree=1;\nReal;\n1 2 3.5 1/2\n", 0, 3, "2 more numbers from '3.5' on"},
        /* issue 30: Rational over numerator-denominator pairs is not read as other coefficients */
        {"Degree = 2; Dense; Rational; Real;\n6 1\n-5 1\n1 1\n", 0, 3, "3 more numbers from '1' on: the file holds more than "
                                                                       "its degree 2 needs (3 coefficients, each one number: a Rational one is p/q"},
        {"Degree = 5;\nDegree = 2;\nReal;\n6\n-5\n1\n", 0, 2, "'Degree' after 'Degree' on line 1: each MPSolve header key is given once"},
        {"Degree = 2;\nReal; Dense;\nSparse;\n0 1\n2 1\n", 0, 3, "'Sparse' after 'Dense' on line 2"},
        {"Degree = 2;\nPrecision = 10; Real; Precision = 20;\n1\n2\n3\n", 0, 2, "'Precision' after 'Precision' on line 2"},
        {"Degree=2;\nReal;\nSparse;\n0 1\n0 2\n", 0, 5, "twice"},
        {"Degree=2;\nReal;\nSparse;\n3 1\n", 0, 4, "degree"},
        {"Degree=1;\n1 0\n", 0, 2, "too few coefficients"},
        {"Degree=1;\nReal;\n1 nan\n", 0, 3, "'nan' is not a number"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) check_bad(t, &cases[i], "in.pol");

    /* More than FIV_DEGREE_MAX + 1 coefficient lines. */
    size_t n = (size_t)FIV_DEGREE_MAX + 2;
    char *big = malloc(2 * n + 1);
    for (size_t i = 0; i < n; i++) memcpy(big + 2 * i, "1\n", 2);
    big[2 * n] = '\0';
    bad_case_t many = {big, 0, (long)n, "FIV_DEGREE_MAX"};
    check_bad(t, &many, "big.txt");
    free(big);

    /* Files that cannot be read: the path and a line number still lead the message. */
    const char *paths[] = {"/nonexistent/dir/x.pol", "/tmp"};
    for (int i = 0; i < 2; i++) {
        fiv_qpoly_t p;
        fiv_err_t err = {""};
        char prefix[64];
        snprintf(prefix, sizeof prefix, "%s:1: cannot", paths[i]);
        int rc = fiv_poly_read(&p, paths[i], &err);
        FIV_CHECK(t, rc == FIV_EINPUT && strncmp(err.msg, prefix, strlen(prefix)) == 0,
                  "%s unreadable: rc %d '%s'", paths[i], rc, err.msg);
    }

    /* .res: a malformed line and a bad number are named by line. */
    static const struct { const char *text; long line; const char *says; } res_bad[] = {
        {"(1, 2)\n(3 4)\n", 2, "(re, im)"},
        {"! c\n\n(1, 2)\n(3, nan)\n", 4, "'nan' is not a number"},
        {"(1, 2) x\n", 1, "(re, im)"},
    };
    for (size_t i = 0; i < sizeof res_bad / sizeof res_bad[0]; i++) {
        char *path = write_temp(res_bad[i].text, strlen(res_bad[i].text));
        FIV_CHECK(t, path != NULL, "temp file");
        if (!path) continue;
        mpc_t *roots;
        size_t nr;
        fiv_err_t err = {""};
        char prefix[96];
        snprintf(prefix, sizeof prefix, "%s:%ld: ", path, res_bad[i].line);
        int rc = fiv_res_read(&roots, &nr, path, 64, &err);
        FIV_CHECK(t, rc == FIV_EINPUT && strncmp(err.msg, prefix, strlen(prefix)) == 0 &&
                         strstr(err.msg, res_bad[i].says),
                  ".res '%s': '%s'", res_bad[i].text, err.msg);
        FIV_CHECK(t, roots == NULL && nr == 0, "nothing left to free");
        remove(path);
        free(path);
    }
}

/* ---- (4) coef round trip ----------------------------------------------------------------- */

/* x as text in one of the forms a coef file may hold: "p/q", or a decimal (when q = 10^k). */
static void q_to_text(char **out, const mpq_t x, int decimal_form)
{
    if (!decimal_form) {
        *out = mpq_get_str(NULL, 10, x);
        return;
    }
    /* x = a / 10^k: write a with a point k digits from the right, or with an exponent. */
    mpz_t a, pw;
    mpz_init(a);
    mpz_init(pw);
    size_t k = 0;
    for (;; k++) {
        mpz_ui_pow_ui(pw, 10, k);
        mpz_mul(a, mpq_numref(x), pw);
        if (mpz_divisible_p(a, mpq_denref(x))) break;
    }
    mpz_divexact(a, a, mpq_denref(x));
    int neg = mpz_sgn(a) < 0;
    mpz_abs(a, a);
    char *digits = mpz_get_str(NULL, 10, a);
    size_t nd = strlen(digits), len = nd + 32;
    *out = malloc(len);
    if (k > 0 && k < nd) /* "-123.45" */
        snprintf(*out, len, "%s%.*s.%s", neg ? "-" : "", (int)(nd - k), digits, digits + nd - k);
    else /* "-12345e-7" */
        snprintf(*out, len, "%s%se-%zu", neg ? "-" : "", digits, k);
    free(digits);
    mpz_clear(a);
    mpz_clear(pw);
}

/* A random rational; decimal ones have denominators 2^a 5^b so that they have a decimal text. */
static void random_q(fiv_test_t *t, mpq_t x, int decimal_form)
{
    mpz_set_si(mpq_numref(x), fiv_test_int(t, -1000000000L, 1000000000L));
    mpz_mul_si(mpq_numref(x), mpq_numref(x), fiv_test_int(t, -1000000000L, 1000000000L));
    if (decimal_form) {
        mpz_ui_pow_ui(mpq_denref(x), 2, (unsigned long)fiv_test_int(t, 0, 40));
        mpz_t f;
        mpz_init(f);
        mpz_ui_pow_ui(f, 5, (unsigned long)fiv_test_int(t, 0, 40));
        mpz_mul(mpq_denref(x), mpq_denref(x), f);
        mpz_clear(f);
    } else {
        mpz_set_si(mpq_denref(x), fiv_test_int(t, 1, 1000000000L));
    }
    mpq_canonicalize(x);
}

/* Property: a polynomial written in coef format (comments anywhere, "# variable" line, bare or with
 * the "(w_ref = ...)" remark fiv poly adds, blank separators or commas under a "re,im" header, trailing
 * zero coefficients) reads back exactly, with var_log2 and the trimmed count, from text and from a
 * file; written highest power first, it reads back the same with FIV_POLY_DESCENDING. */
static void test_coef_roundtrip(fiv_test_t *t)
{
    for (int trial = 0; trial < 40; trial++) {
        long n = fiv_test_int(t, 0, 25), zeros = fiv_test_int(t, 0, 3), m = fiv_test_int(t, -60, 60);
        int cplx = (int)fiv_test_int(t, 0, 1), crlf = trial % 5 == 0, header = cplx && trial % 4 < 2;
        int descending = trial % 3 == 1;
        const char *eol = crlf ? "\r\n" : "\n";
        fiv_qpoly_t want;
        fiv_qpoly_init(&want, n, cplx);
        size_t cap = 4096, len = 0;
        char *text = malloc(cap);
        /* Odd trials: the variable line as `fiv poly` writes it, with its w_ref remark. */
        char remark[64] = "";
        if (trial % 2)
            snprintf(remark, sizeof remark, " (w_ref = 2^%ld = %.17g 1/s)", m, ldexp(1, (int)m));
        len += (size_t)snprintf(text, cap, "# fiv poly: test %d%s# variable: t = s / 2^%ld%s%s%s", trial,
                                eol, m, remark, eol, header ? "re, im\n" : "");
        for (long j = 0; j <= n + zeros; j++) {
            long k = descending ? n + zeros - j : j; /* descending: the trailing zeros come first */
            char *re = NULL, *im = NULL;
            if (k <= n) {
                random_q(t, want.re[k], trial % 2);
                if (k == n && mpq_sgn(want.re[k]) == 0) mpq_set_ui(want.re[k], 1, 1);
                q_to_text(&re, want.re[k], trial % 2);
                if (cplx) {
                    random_q(t, want.im[k], trial % 3 == 0);
                    q_to_text(&im, want.im[k], trial % 3 == 0);
                }
            } else {
                re = strdup("0");
                if (cplx) im = strdup("0.0e-5");
            }
            size_t need = strlen(re) + (im ? strlen(im) : 0) + 64;
            if (len + need > cap) {
                cap = 2 * (len + need);
                text = realloc(text, cap);
            }
            const char *sep = header ? (k % 3 == 0 ? ", " : k % 3 == 1 ? "," : "\t,") : (k % 2 ? " " : "\t ");
            len += (size_t)snprintf(text + len, cap - len, "%s%s%s%s%s", re, im ? sep : "",
                                    im ? im : "", eol, k % 4 == 2 ? "# a comment\n\n" : "");
            free(re);
            free(im);
        }
        for (int from_file = 0; from_file < 2; from_file++) {
            fiv_qpoly_t got;
            fiv_err_t err = {""};
            char *path = from_file ? write_temp(text, len) : NULL;
            int order = descending ? FIV_POLY_DESCENDING : FIV_POLY_ASCENDING;
            int rc = from_file ? (path ? fiv_poly_read_order(&got, path, order, &err) : -1)
                               : fiv_poly_parse_order(&got, text, len, "rt.txt", order, &err);
            FIV_CHECK(t, rc == FIV_OK, "trial %d (file %d) parses: %s", trial, from_file, err.msg);
            if (path) {
                remove(path);
                free(path);
            }
            if (rc) continue;
            FIV_CHECK(t, got.degree == n && got.trimmed == zeros && got.is_complex == cplx &&
                             got.var_log2 == m,
                      "trial %d: degree %ld/%ld trimmed %ld/%ld complex %d var %ld/%ld", trial,
                      got.degree, n, got.trimmed, zeros, got.is_complex, got.var_log2, m);
            long same = 0;
            for (long k = 0; k <= n && k <= got.degree; k++)
                same += mpq_equal(got.re[k], want.re[k]) && (!cplx || mpq_equal(got.im[k], want.im[k]));
            FIV_CHECK(t, same == n + 1, "trial %d: %ld of %ld coefficients exact", trial, same, n + 1);
            fiv_qpoly_clear(&got);
        }
        fiv_qpoly_clear(&want);
        free(text);
    }
}

/* ---- (5) standard input and the order of the lines ------------------------------------ */

/* Property: "-" reads standard input, named "<stdin>" in messages; FIV_POLY_DESCENDING reads numpy's
 * order (highest power first) as the same polynomial, and is refused for an MPSolve .pol, whose order
 * is fixed. */
static void test_stdin_and_order(fiv_test_t *t)
{
    static const char numpy_order[] = "1.0\n-3.0\n2.0\n"; /* np.poly([1, 2]): s^2 - 3 s + 2 */
    char *path = write_temp(numpy_order, strlen(numpy_order));
    FIV_CHECK(t, path && freopen(path, "rb", stdin), "standard input from %s", path ? path : "?");
    fiv_qpoly_t p;
    fiv_err_t err = {""};
    int rc = fiv_poly_read_order(&p, "-", FIV_POLY_DESCENDING, &err);
    FIV_CHECK(t, rc == FIV_OK, "numpy's order from standard input: %s", err.msg);
    if (!rc) {
        FIV_CHECK(t, p.degree == 2, "degree %ld", p.degree);
        expect_coef(t, "descending", &p, 0, "2", NULL);
        expect_coef(t, "descending", &p, 1, "-3", NULL);
        expect_coef(t, "descending", &p, 2, "1", NULL);
        fiv_qpoly_clear(&p);
    }
    rc = fiv_poly_read(&p, "-", &err); /* standard input is now at its end */
    FIV_CHECK(t, rc == FIV_EINPUT && !strcmp(err.msg, "<stdin>:1: empty file"), "stdin named: '%s'", err.msg);
    rc = fiv_poly_parse_order(&p, numpy_order, strlen(numpy_order), "np.txt", FIV_POLY_ASCENDING, &err);
    FIV_CHECK(t, rc == FIV_OK && mpq_cmp_si(p.re[0], 1, 1) == 0 && mpq_cmp_si(p.re[2], 2, 1) == 0,
              "ascending by default: the reciprocal polynomial's coefficients");
    if (!rc) fiv_qpoly_clear(&p);
    static const char pol[] = "dri 0 2\n2 -3 1\n";
    rc = fiv_poly_parse_order(&p, pol, strlen(pol), "a.pol", FIV_POLY_DESCENDING, &err);
    FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "a.pol:1: an MPSolve .pol file lists its coefficients"),
              ".pol refuses descending: '%s'", err.msg);
    if (path) {
        remove(path);
        free(path);
    }
}

/* ---- (1) MPSolve's test suite ------------------------------------------------------------ */

static char *slurp_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0, got;
    char *b = malloc(cap);
    while ((got = fread(b + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) b = realloc(b, cap *= 2);
    }
    fclose(f);
    *len = n;
    return b;
}

/* The longest run of digits in a .res file: its roots' significand length. */
static long res_digits(const char *path)
{
    size_t len;
    char *s = slurp_file(path, &len);
    long best = 0, run = 0;
    for (size_t i = 0; s && i < len; i++) {
        run = (s[i] >= '0' && s[i] <= '9') ? run + 1 : 0;
        if (run > best) best = run;
    }
    free(s);
    return best;
}

/* log10 of |p(z)| / sum |c_k| |z|^k by Horner at c's precision; -inf when p(z) = 0 exactly. */
static double log10_residual(mpc_t *c, long n, const mpc_t z, mpfr_prec_t wp)
{
    mpc_t acc;
    mpfr_t s, az, ac;
    mpc_init2(acc, wp);
    mpfr_inits2(wp, s, az, ac, (mpfr_ptr)0);
    mpc_abs(az, z, MPFR_RNDN);
    mpc_set(acc, c[n], MPC_RNDNN);
    mpc_abs(s, c[n], MPFR_RNDN);
    for (long k = n - 1; k >= 0; k--) {
        mpc_fma(acc, acc, z, c[k], MPC_RNDNN);
        mpc_abs(ac, c[k], MPFR_RNDN);
        mpfr_fma(s, s, az, ac, MPFR_RNDN);
    }
    mpc_abs(ac, acc, MPFR_RNDN);
    double r = -INFINITY;
    if (!mpfr_zero_p(ac)) {
        mpfr_div(ac, ac, s, MPFR_RNDN);
        mpfr_log10(ac, ac, MPFR_RNDN);
        r = mpfr_get_d(ac, MPFR_RNDN);
    }
    mpc_clear(acc);
    mpfr_clears(s, az, ac, (mpfr_ptr)0);
    return r;
}

/* Largest log10 residual over the roots (stopping early once above tol). */
static double max_residual(mpc_t *c, long n, mpc_t *roots, size_t nr, mpfr_prec_t wp, double tol)
{
    double worst = -INFINITY;
    for (size_t i = 0; i < nr && worst <= tol; i++) {
        double d = log10_residual(c, n, roots[i], wp);
        if (d > worst) worst = d;
    }
    return worst;
}

/* Deliberately wrong readings, to show the residual check would catch them. */
enum { WRONG_REVERSED, WRONG_ROTATED, WRONG_NO_IMAG, WRONG_COUNT };
static const char *wrong_name[WRONG_COUNT] = {"coefficients reversed", "coefficients off by one",
                                              "imaginary parts dropped"};

static void wrong_reading(mpc_t *w, mpc_t *c, long n, int how)
{
    for (long k = 0; k <= n; k++) {
        if (how == WRONG_REVERSED) mpc_set(w[k], c[n - k], MPC_RNDNN);
        else if (how == WRONG_ROTATED) mpc_set(w[k], c[(k + 1) % (n + 1)], MPC_RNDNN);
        else mpc_set_fr(w[k], mpc_realref(c[k]), MPC_RNDNN);
    }
}

typedef struct {
    int files;
    int wrong_applicable[WRONG_COUNT], wrong_passed[WRONG_COUNT];
} peer_tally_t;

/* Tolerance on the relative residual |p(z)| / sum |c_k||z|^k, as log10. A simple root right to
 * d digits has residual about 10^-d / cond (cond >= 1/n); a root of multiplicity m is right to
 * only about d/m digits. The .res files print up to 1000 digits whether or not they are all right:
 * kam4's near-double roots near 1.19e-6 are right to about 19 and leave residual 1e-38; kir1's
 * 12-digit roots and Wilkinson's integer roots are exact. So a fixed 1e-10 holds for every correct
 * reading with a wide margin, while a misread polynomial leaves a residual of order 1 (see the
 * wrong readings below). */
#define PEER_TOL_LOG10 (-10.0)

/* A log10 residual for printing: "1e-38", or "0" for an exact root. */
static const char *show(char buf[16], double lg)
{
    if (isinf(lg)) return "0";
    snprintf(buf, 16, "1e%.0f", lg);
    return buf;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void peer_file(fiv_test_t *t, const char *dir, const char *base, peer_tally_t *tally)
{
    char pol[1200], res[1200];
    snprintf(pol, sizeof pol, "%s/%s.pol", dir, base);
    snprintf(res, sizeof res, "%s/%s.res", dir, base);
    fiv_qpoly_t p;
    fiv_err_t err = {""};
    int rc = fiv_poly_read(&p, pol, &err);
    if (strcmp(base, "umand31") == 0) {
        /* Property: a user-program .pol is refused, saying why, at the type code's line. */
        FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "umand31.pol:3: MPSolve user-program "
                                                         "polynomial (type 'uri'): no coefficients"),
                  "umand31 refused: %s", err.msg);
        if (rc == FIV_OK) fiv_qpoly_clear(&p);
        return;
    }
    if (strcmp(base, "exp50") == 0) {
        /* Property: a .pol holding more numbers than its degree needs is refused at the first surplus
         * number: exp50.pol holds exp100's 101 rational coefficients under "degree 50" (MPSolve drops
         * the 50 after the first 51) */
        FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "exp50.pol:160: 100 more numbers from '1' on: the file holds "
                                                         "more than its degree 50 needs (51 coefficients, each a numerator"),
                  "exp50 refused: %s", err.msg);
        if (rc == FIV_OK) fiv_qpoly_clear(&p);
        return;
    }
    /* Property: every other peer .pol reads, with as many roots in .res as its degree, and every
     * reference root nearly annihilates it. */
    FIV_CHECK(t, rc == FIV_OK, "%s reads: %s", base, err.msg);
    if (rc) return;
    long digits = res_digits(res);
    mpfr_prec_t bits = (mpfr_prec_t)(3.33 * (double)digits) + 64, wp = bits + 64;
    mpc_t *roots;
    size_t nr;
    rc = fiv_res_read(&roots, &nr, res, bits, &err);
    FIV_CHECK(t, rc == FIV_OK, "%s.res reads: %s", base, err.msg);
    if (rc) {
        fiv_qpoly_clear(&p);
        return;
    }
    FIV_CHECK(t, (long)nr == p.degree, "%s: %zu roots for degree %ld", base, nr, p.degree);
    long n = p.degree;
    mpc_t *c = malloc((size_t)(n + 1) * sizeof *c), *w = malloc((size_t)(n + 1) * sizeof *w);
    for (long k = 0; k <= n; k++) {
        mpc_init2(c[k], wp);
        mpc_init2(w[k], wp);
        fiv_qpoly_get_mpc(c[k], &p, k);
    }
    double tol = PEER_TOL_LOG10, worst = max_residual(c, n, roots, nr, wp, INFINITY);
    FIV_CHECK(t, worst < tol, "%s: relative residual 1e%.1f at a reference root (tolerance 1e%.1f)",
              base, worst, tol);
    char b1[16], b2[16];
    printf("  peer %-10s degree %3ld%-8s .res %4ld digits: max residual %s (tolerance %s)\n", base, n,
           p.is_complex ? " complex" : "", digits, show(b1, worst), show(b2, tol));
    tally->files++;
    for (int how = 0; how < WRONG_COUNT; how++) {
        if (how == WRONG_NO_IMAG && !p.is_complex) continue;
        wrong_reading(w, c, n, how);
        tally->wrong_applicable[how]++;
        double bad = max_residual(w, n, roots, nr, wp, tol);
        if (bad < tol) {
            tally->wrong_passed[how]++;
            printf("  peer %-10s %s would pass the check (residual %s)\n", base,
                   wrong_name[how], show(b1, bad));
        }
    }
    for (long k = 0; k <= n; k++) {
        mpc_clear(c[k]);
        mpc_clear(w[k]);
    }
    free(c);
    free(w);
    fiv_res_free(roots, nr);
    fiv_qpoly_clear(&p);
}

static void test_peer_suite(fiv_test_t *t)
{
    char dir[512];
    if (!fiv_test_shared(dir, sizeof dir, "peer-tests/mpsolve")) {
        printf("  peer suite skipped: %s not found\n", dir);
        return;
    }
    DIR *d = opendir(dir);
    FIV_CHECK(t, d != NULL, "open %s", dir);
    if (!d) return;
    char *names[128];
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) && count < 128) {
        size_t l = strlen(e->d_name);
        if (l > 4 && strcmp(e->d_name + l - 4, ".pol") == 0) names[count++] = strndup(e->d_name, l - 4);
    }
    closedir(d);
    qsort(names, (size_t)count, sizeof names[0], by_name);
    FIV_CHECK(t, count == 37, "37 .pol files in the peer suite, found %d", count);
    peer_tally_t tally = {0};
    for (int i = 0; i < count; i++) {
        peer_file(t, dir, names[i], &tally);
        free(names[i]);
    }
    /* Property: the residual check has teeth: each wrong reading fails it on at least 3/4 of the
     * files. It passes only where the roots cannot tell: nroots50 (x^50 - 1) is its own reversal,
     * spiral10/20 have every root within 1e-3 of -1 (so any polynomial with roots near -1 has a
     * tiny residual there), kir1_40 is dominated by huge middle coefficients. */
    for (int how = 0; how < WRONG_COUNT; how++) {
        int a = tally.wrong_applicable[how], passed = tally.wrong_passed[how];
        printf("  wrong reading '%s' caught on %d of %d files\n", wrong_name[how], a - passed, a);
        FIV_CHECK(t, a > 0 && 4 * passed <= a, "'%s' caught on at least 3/4 of the files",
                  wrong_name[how]);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_polyio");
    test_decimal_exact(&t);
    test_decimal_random(&t);
    test_get_mpc(&t);
    test_small_files(&t);
    test_bad_inputs(&t);
    test_coef_roundtrip(&t);
    test_stdin_and_order(&t);
    test_peer_suite(&t);
    return fiv_test_end(&t);
}
