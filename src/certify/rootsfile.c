/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The roots files of rootsfile.h. The first line that is not blank or a comment decides the file's
 * form; every later line must be in the same form, so a file is read one way or refused, never
 * guessed line by line. */
#include "fiv/constants.h"
#include "fiv/rootsfile.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "textfile.h"

#define FILE_MAX ((size_t)1 << 30)

static int fail_at(fiv_err_t *err, const char *name, long line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail_at(fiv_err_t *err, const char *name, long line, const char *fmt, ...)
{
    char msg[448];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return fiv_err_set(err, FIV_EINPUT, "%s:%ld: %s", name, line, msg);
}

/* A field as it may appear in a one-line message: at most 40 characters, non-printing bytes '?'. */
static const char *quote(char out[48], const char *s, size_t b, size_t e)
{
    size_t n = 0;
    for (; b + n < e && n < 40; n++) out[n] = isprint((unsigned char)s[b + n]) ? s[b + n] : '?';
    out[n] = '\0';
    if (b + n < e) strcpy(out + n, "...");
    return out;
}

/* ---- fields ---- */

typedef struct {
    size_t *b, *e;
    long n, cap;
    int oom;    /* a push failed: the fields are incomplete */
} fields_t;

static void fields_push(fields_t *f, size_t b, size_t e)
{
    if (f->n == f->cap) {
        long cap = f->cap ? 2 * f->cap : 16;
        size_t *nb = realloc(f->b, sizeof(size_t) * (size_t)cap);
        if (nb) f->b = nb;
        size_t *ne = nb ? realloc(f->e, sizeof(size_t) * (size_t)cap) : NULL;
        if (ne) f->e = ne;
        if (!ne) {
            f->oom = 1;
            return;
        }
        f->cap = cap;
    }
    f->b[f->n] = b, f->e[f->n] = e, f->n++;
}

static void trim(const char *s, size_t *b, size_t *e)
{
    while (*b < *e && isspace((unsigned char)s[*b])) (*b)++;
    while (*e > *b && isspace((unsigned char)s[*e - 1])) (*e)--;
}

/* CSV: split on every comma, each field trimmed (empty fields kept). */
static void split_csv(fields_t *f, const char *s, size_t b, size_t e)
{
    f->n = 0;
    for (size_t p = b;; p++) {
        if (p == e || s[p] == ',') {
            size_t fb = b, fe = p;
            trim(s, &fb, &fe);
            fields_push(f, fb, fe);
            if (p == e) break;
            b = p + 1;
        }
    }
}

/* Tokens between runs of whitespace, and of commas too when `commas` is not NULL (it then counts
 * them). */
static void split_tokens(fields_t *f, const char *s, size_t b, size_t e, long *commas)
{
    f->n = 0;
    size_t p = b;
    while (p < e) {
        while (p < e && (isspace((unsigned char)s[p]) || (commas && s[p] == ','))) {
            if (s[p] == ',') (*commas)++;
            p++;
        }
        size_t tb = p;
        while (p < e && !isspace((unsigned char)s[p]) && !(commas && s[p] == ',')) p++;
        if (p > tb) fields_push(f, tb, p);
    }
}

/* ---- numbers ---- */

/* A decimal [+-]digits[.digits][(e|E)[+-]digits] into x (initialised here, also on failure) at
 * max(53, the bits its significant digits carry). 0 ok, 1 not a number, 2 not finite, 3 out of memory. */
static int parse_number(mpfr_t x, const char *s, size_t b, size_t e)
{
    size_t p = b;
    long sig = 0, digits = 0;
    int leading = 1;
    if (p < e && (s[p] == '+' || s[p] == '-')) p++;
    for (int dot = 0; p < e && (isdigit((unsigned char)s[p]) || (s[p] == '.' && !dot)); p++) {
        if (s[p] == '.') { dot = 1; continue; }
        digits++;
        if (s[p] != '0') leading = 0;
        if (!leading) sig++;
    }
    int ok = digits > 0;
    if (ok && p < e && (s[p] == 'e' || s[p] == 'E')) {
        p++;
        if (p < e && (s[p] == '+' || s[p] == '-')) p++;
        size_t eb = p;
        while (p < e && isdigit((unsigned char)s[p])) p++;
        ok = p > eb;
    }
    ok = ok && p == e;
    double bits = ceil((double)sig * FIV_LOG2_10) + 2;
    mpfr_init2(x, bits < 53 ? 53 : bits > FIV_GIVEN_PREC_MAX ? FIV_GIVEN_PREC_MAX : (mpfr_prec_t)bits);
    if (!ok) return 1;
    char *t = malloc(e - b + 1);
    if (!t) return 3;
    memcpy(t, s + b, e - b);
    t[e - b] = '\0';
    ok = mpfr_set_str(x, t, 10, MPFR_RNDN) == 0;
    free(t);
    if (!ok) return 1;
    return mpfr_number_p(x) ? 0 : 2;
}

/* ---- the roots read so far ---- */

typedef struct {
    fiv_given_roots_t *g;
    long cap;
    const char *s, *name;
    fiv_err_t *err;
} acc_t;

/* One part of a root, s[b..e), into x (initialised here, cleared again on failure). */
static int parse_part(acc_t *a, mpfr_t x, size_t b, size_t e, const char *what, long line)
{
    int rc = parse_number(x, a->s, b, e);
    if (!rc) return FIV_OK;
    mpfr_clear(x);
    char q[48];
    if (rc == 3) return fiv_err_set(a->err, FIV_ENOMEM, "%s:%ld: out of memory", a->name, line);
    if (b == e) return fail_at(a->err, a->name, line, "empty %s field", what);
    return fail_at(a->err, a->name, line, "'%s' is %s", quote(q, a->s, b, e),
                   rc == 1 ? "not a number (expected a decimal such as -1.25e+03)" : "not a finite number");
}

/* Appends re + i im (both initialised, cleared here). */
static int push_root(acc_t *a, mpfr_t re, mpfr_t im, long line)
{
    fiv_given_roots_t *g = a->g;
    int rc = FIV_OK;
    if (g->n >= FIV_GIVEN_ROOTS_MAX) rc = fail_at(a->err, a->name, line, "more than %ld roots", FIV_GIVEN_ROOTS_MAX);
    if (!rc && g->n == a->cap) {
        long cap = a->cap ? 2 * a->cap : 64;
        mpc_t *z = realloc(g->z, sizeof(mpc_t) * (size_t)cap);
        if (z) g->z = z;
        long *l = z ? realloc(g->line, sizeof(long) * (size_t)cap) : NULL;
        if (l) g->line = l;
        if (l) a->cap = cap;
        else rc = fiv_err_set(a->err, FIV_ENOMEM, "%s:%ld: out of memory after %ld roots", a->name, line, g->n);
    }
    if (!rc) {
        mpfr_prec_t p0 = mpfr_get_prec(re), p1 = mpfr_get_prec(im);
        mpc_init2(g->z[g->n], p0 > p1 ? p0 : p1); /* one precision for both parts; exact copy */
        mpc_set_fr_fr(g->z[g->n], re, im, MPC_RNDNN);
        g->line[g->n++] = line;
    }
    mpfr_clears(re, im, (mpfr_ptr)0);
    return rc;
}

enum { BOTH_PARTS, NO_RE, NO_IM }; /* which part of a root is not written (and is 0) */

/* The root s[rb..re) + i s[ib..ie), the part `missing` names 0; neg_im negates the imaginary part. */
static int add_root(acc_t *a, size_t rb, size_t re, size_t ib, size_t ie, int missing, int neg_im, long line)
{
    mpfr_t x[2];
    size_t fb[2] = {rb, ib}, fe[2] = {re, ie};
    for (int k = 0; k < 2; k++) {
        int rc = FIV_OK;
        if (missing == (k ? NO_IM : NO_RE)) {
            mpfr_init2(x[k], 53);
            mpfr_set_zero(x[k], 1);
        } else {
            rc = parse_part(a, x[k], fb[k], fe[k], k ? "im" : "re", line);
        }
        if (rc) {
            if (k) mpfr_clear(x[0]);
            return rc;
        }
    }
    if (neg_im) mpfr_neg(x[1], x[1], MPFR_RNDN);
    return push_root(a, x[0], x[1], line);
}

/* ---- complex literals: Python's (1.5-2j), 2j; numpy's 1.5-2.j; Octave's -1.5 - 2i, 3i ---- */

#define NOT_THIS_SHAPE (-1)

/* Does s[b..e) end in one of the letters of `unit` ("jJ" or "iI")? */
static int ends_with(const char *s, size_t b, size_t e, const char *unit)
{
    return e > b && strchr(unit, s[e - 1]) != NULL;
}

static int is_sign(char c) { return c == '+' || c == '-'; }

/* Where the literal s[b..e) (its unit letter already cut) splits into real and imaginary parts: the
 * last sign that is neither its first character nor an exponent's. e when there is none (a pure
 * imaginary literal such as 2j or -1e-05j). */
static size_t literal_split(const char *s, size_t b, size_t e)
{
    for (size_t k = e; k-- > b + 1;)
        if (is_sign(s[k]) && s[k - 1] != 'e' && s[k - 1] != 'E') return k;
    return e;
}

/* One complex literal written as one to three tokens tb/te[0..n) (blanks between a part and its sign,
 * as Octave and numpy's padding write them): "a+bj", "bj", "(a+bj)", "a +bj", "a + bi", "a+ bi".
 * NOT_THIS_SHAPE, or add_root's status. */
static int add_literal(acc_t *a, const size_t *tb, const size_t *te, long n, const char *unit, long line)
{
    if (n < 1 || n > 3) return NOT_THIS_SHAPE;
    const char *s = a->s;
    size_t b = tb[0], e = te[n - 1];
    if (n == 1 && e - b >= 2 && s[b] == '(' && s[e - 1] == ')') b++, e--; /* Python's (1+2j) */
    if (!ends_with(s, b, e, unit)) return NOT_THIS_SHAPE;
    e--; /* the unit letter */
    if (n == 1) {
        size_t k = literal_split(s, b, e);
        return k == e ? add_root(a, b, b, b, e, NO_RE, 0, line) : add_root(a, b, k, k, e, BOTH_PARTS, 0, line);
    }
    size_t re_e = te[0], im_b = tb[1];
    int neg = 0;
    if (n == 3) { /* a + bi: the sign a token of its own */
        if (te[1] - tb[1] != 1 || !is_sign(s[tb[1]]) || is_sign(s[tb[2]])) return NOT_THIS_SHAPE;
        neg = s[tb[1]] == '-';
        im_b = tb[2];
    } else if (is_sign(s[tb[1]])) { /* a +bi */
        if (ends_with(s, tb[0], te[0], unit)) return NOT_THIS_SHAPE;
    } else if (te[0] - tb[0] > 1 && is_sign(s[te[0] - 1])) { /* a+ bi */
        neg = s[te[0] - 1] == '-';
        re_e--;
    } else {
        return NOT_THIS_SHAPE;
    }
    return add_root(a, tb[0], re_e, im_b, e, BOTH_PARTS, neg, line);
}

/* ---- the forms of a file ---- */

typedef enum { FORM_PLAIN, FORM_TABLE, FORM_PAREN, FORM_PYTHON, FORM_OCTAVE, FORM_ARRAY } form_t;

static const char *const form_name[] = {
    "'re im' or 're,im'", "a table under a header", "MPSolve's '(re, im)'",
    "Python's complex form such as (1.5-2j)", "Octave's and MATLAB's form such as -1.5 - 2i",
    "an array such as numpy prints, [1.+2.j 3.-4.j]"};

/* The form the line s[b..e) (trimmed, without its comment) is written in. */
static form_t line_form(const char *s, size_t b, size_t e)
{
    if (s[b] == '[' || (e - b >= 6 && !strncmp(s + b, "array(", 6))) return FORM_ARRAY;
    size_t le = e > b + 1 && s[e - 1] == ')' ? e - 1 : e;
    if (ends_with(s, b, le, "jJ")) return FORM_PYTHON;
    if (ends_with(s, b, le, "iI")) return FORM_OCTAVE;
    if (s[b] == '(') return FORM_PAREN;
    return FORM_PLAIN;
}

/* What other programs print that is not a list of roots, named so that the message says how to get
 * one; NULL for anything else. */
static const char *known_other(const char *s, size_t b, size_t e)
{
    static const struct { const char *start, *what; } known[] = {
        {"Root(", "MPSolve's verbose output (-Ov): write the roots with its default output, -Ob or -Og"},
        {"set ", "MPSolve's gnuplot script (-Ogf, -Ogp): write the roots with its default output, -Ob or -Og"},
        {"plot ", "MPSolve's gnuplot script (-Ogf, -Ogp): write the roots with its default output, -Ob or -Og"},
        {"Status:", "MPSolve's full output (-Of): write the roots with its default output, -Ob or -Og"},
        {"Columns ", "Octave's or MATLAB's column display: write the roots one per line (dlmwrite, or disp of a column)"},
        {"ans =", "Octave's or MATLAB's 'ans =' line: give the numbers only"}};
    for (size_t k = 0; k < sizeof known / sizeof *known; k++) {
        size_t n = strlen(known[k].start);
        if (e - b >= n && !strncmp(s + b, known[k].start, n)) return known[k].what;
    }
    if (e - b >= 2 && s[e - 1] == '*' && isspace((unsigned char)s[e - 2])) /* "1.0e+03 *" */
        return "a common scale factor line (Octave's and MATLAB's '1.0e+03 *'): print the roots with "
               "'format long e', or write them with dlmwrite";
    /* MPSolve -Of's radius line, one token such as 0.88839526013462x-015 */
    size_t k = b;
    while (k < e && (isdigit((unsigned char)s[k]) || s[k] == '.')) k++;
    if (k > b && k + 2 < e && s[k] == 'x' && is_sign(s[k + 1])) {
        for (k += 2; k < e && isdigit((unsigned char)s[k]); k++) continue;
        if (k == e) return "MPSolve's full output (-Of): write the roots with its default output, -Ob or -Og";
    }
    return NULL;
}

typedef struct {
    acc_t a;
    fields_t f;
    form_t form;
    long form_line;       /* the line that decided the form */
    long header_fields;   /* FORM_TABLE: the header's fields and the columns taken */
    int col_re, col_im, header_csv;
    int array_open;       /* FORM_ARRAY: between '[' and ']' */
    long array_closed;    /* the line of the closing ']' (0 while open) */
    size_t pend_b, pend_e; /* FORM_ARRAY: a real part waiting for its imaginary part */
    long pend_line;
    int one_column;       /* FORM_PLAIN: the form's line held one number, a real root (np.savetxt of a real array) */
} parser_t;

static int header_column(const char *s, const fields_t *f, const char *col)
{
    size_t n = strlen(col);
    for (long k = 0; k < f->n; k++)
        if (f->e[k] - f->b[k] == n && !strncasecmp(s + f->b[k], col, n)) return (int)k;
    return -1;
}

static int nomem(parser_t *p, long line)
{
    return fiv_err_set(p->a.err, FIV_ENOMEM, "%s:%ld: out of memory", p->a.name, line);
}

/* A line that is not in the file's form: another form is said to be one. */
static int refuse_line(parser_t *p, size_t b, size_t e, long line, const char *expected)
{
    const char *s = p->a.s;
    char q[48];
    form_t f = line_form(s, b, e);
    if (line > p->form_line && f != p->form && p->form != FORM_TABLE)
        return fail_at(p->a.err, p->a.name, line, "'%s' is %s, line %ld %s: one form per file", quote(q, s, b, e),
                       form_name[f], p->form_line, form_name[p->form]);
    return fail_at(p->a.err, p->a.name, line, "expected %s, found '%s'", expected, quote(q, s, b, e));
}

static int table_header(parser_t *p, size_t b, size_t e, long line)
{
    const char *s = p->a.s;
    p->header_csv = memchr(s + b, ',', e - b) != NULL; /* else columns split by whitespace */
    if (p->header_csv) split_csv(&p->f, s, b, e);
    else split_tokens(&p->f, s, b, e, NULL);
    if (p->f.oom) return nomem(p, line);
    p->header_fields = p->f.n;
    p->col_re = header_column(s, &p->f, "re");
    p->col_im = header_column(s, &p->f, "im");
    return p->col_im < 0 ? fail_at(p->a.err, p->a.name, line, "the header has no im column") : FIV_OK;
}

static int table_row(parser_t *p, size_t b, size_t e, long line)
{
    if (p->header_csv) split_csv(&p->f, p->a.s, b, e);
    else split_tokens(&p->f, p->a.s, b, e, NULL);
    fields_t *f = &p->f;
    if (f->oom) return nomem(p, line);
    if (f->n != p->header_fields)
        return fail_at(p->a.err, p->a.name, line, "%ld fields, the header on line %ld has %ld", f->n, p->form_line,
                       p->header_fields);
    return add_root(&p->a, f->b[p->col_re], f->e[p->col_re], f->b[p->col_im], f->e[p->col_im], 0, 0, line);
}

static int plain_line(parser_t *p, size_t b, size_t e, long line)
{
    long commas = 0;
    split_tokens(&p->f, p->a.s, b, e, &commas);
    fields_t *f = &p->f;
    if (f->oom) return nomem(p, line);
    if (line == p->form_line && f->n == 1 && commas == 0) p->one_column = 1;
    if (p->one_column) {
        if (f->n == 1 && commas == 0) return add_root(&p->a, f->b[0], f->e[0], 0, 0, NO_IM, 0, line);
        return fail_at(p->a.err, p->a.name, line, "expected one real root per line, as line %ld has, found %ld fields",
                       p->form_line, f->n);
    }
    if (f->n == 2 && commas <= 1) return add_root(&p->a, f->b[0], f->e[0], f->b[1], f->e[1], 0, 0, line);
    if (line > p->form_line && line_form(p->a.s, b, e) != FORM_PLAIN) return refuse_line(p, b, e, line, "");
    return fail_at(p->a.err, p->a.name, line, "expected two numbers 're im' or 're,im', found %ld field%s%s", f->n,
                   f->n == 1 ? "" : "s", commas > 1 ? " and more than one comma" : "");
}

static int paren_line(parser_t *p, size_t b, size_t e, long line)
{
    size_t f[4];
    if (!fiv_text_paren_pair(p->a.s, b, e, f)) return refuse_line(p, b, e, line, "a root '(re, im)' as MPSolve writes it");
    return add_root(&p->a, f[0], f[1], f[2], f[3], 0, 0, line);
}

/* One complex literal per line (Python's or Octave's, by the unit letter of the file's form). */
static int literal_line(parser_t *p, size_t b, size_t e, long line)
{
    split_tokens(&p->f, p->a.s, b, e, NULL);
    if (p->f.oom) return nomem(p, line);
    int rc = add_literal(&p->a, p->f.b, p->f.e, p->f.n, p->form == FORM_PYTHON ? "jJ" : "iI", line);
    if (rc != NOT_THIS_SHAPE) return rc;
    return refuse_line(p, b, e, line, p->form == FORM_PYTHON ? "a complex number such as (1.5-2j) or 2j"
                                                             : "a complex number such as -1.5 - 2i or 3i");
}

/* ---- arrays: numpy's printed [1.+2.j -3.-0.j], its repr array([...]), Python's list [(1+2j), 2j] ---- */

/* The real part waiting in p->pend (a real element when no imaginary part follows). */
static int flush_pending(parser_t *p)
{
    if (!p->pend_line) return FIV_OK;
    long line = p->pend_line;
    p->pend_line = 0;
    return add_root(&p->a, p->pend_b, p->pend_e, 0, 0, NO_IM, 0, line);
}

/* One element token s[b..e) of an array on line `line`. */
static int array_token(parser_t *p, size_t b, size_t e, long line)
{
    const char *s = p->a.s;
    if (e - b == 3 && !strncmp(s + b, "...", 3))
        return fail_at(p->a.err, p->a.name, line, "numpy summarised the array ('...'): print it whole "
                                                  "(np.set_printoptions(threshold=sys.maxsize)) or save it with np.savetxt");
    size_t le = e > b + 1 && s[e - 1] == ')' ? e - 1 : e;
    if (!ends_with(s, b, le, "jJ")) { /* a real part, or a real element */
        int rc = flush_pending(p);
        p->pend_b = b, p->pend_e = e, p->pend_line = line;
        return rc;
    }
    int rc;
    if (p->pend_line && is_sign(s[b])) { /* "1. +2.j": numpy's padding split the element */
        size_t tb[2] = {p->pend_b, b}, te[2] = {p->pend_e, e};
        long at = p->pend_line;
        p->pend_line = 0;
        rc = add_literal(&p->a, tb, te, 2, "jJ", at);
    } else {
        rc = flush_pending(p);
        if (!rc) rc = add_literal(&p->a, &b, &e, 1, "jJ", line); /* "(1+2j)", "2.-1.j", "2j" */
    }
    return rc == NOT_THIS_SHAPE ? refuse_line(p, b, e, line, "an array element such as 1.5-2.j or (1.5-2j)") : rc;
}

/* What may follow the closing ']': nothing, or the end of numpy's repr, ")" or ", dtype=NAME)". */
static int array_tail(const char *s, size_t b, size_t e)
{
    trim(s, &b, &e);
    if (b == e || (e - b == 1 && s[b] == ')')) return 1;
    if (s[b] != ',' || s[e - 1] != ')') return 0;
    b++;
    trim(s, &b, &e);
    return e - b > 7 && !strncmp(s + b, "dtype=", 6);
}

static int array_line(parser_t *p, size_t b, size_t e, long line)
{
    const char *s = p->a.s;
    char q[48];
    if (p->array_closed)
        return fail_at(p->a.err, p->a.name, line, "'%s' after the array closed on line %ld", quote(q, s, b, e),
                       p->array_closed);
    if (!p->array_open) { /* the form's line: "[" or "array([" */
        if (s[b] != '[') b = b + 6 < e ? b + 6 : e;
        if (b == e || s[b] != '[') return fail_at(p->a.err, p->a.name, line, "expected '[' after 'array('");
        b++;
        p->array_open = 1;
    }
    const char *close = memchr(s + b, ']', e - b);
    size_t end = close ? (size_t)(close - s) : e;
    if (memchr(s + b, '[', end - b))
        return fail_at(p->a.err, p->a.name, line, "a nested array: give the roots as one list");
    long commas = 0;
    split_tokens(&p->f, s, b, end, &commas);
    if (p->f.oom) return nomem(p, line);
    for (long k = 0; k < p->f.n; k++) {
        int rc = array_token(p, p->f.b[k], p->f.e[k], line);
        if (rc) return rc;
    }
    if (!close) return FIV_OK;
    p->array_open = 0;
    p->array_closed = line;
    if (!array_tail(s, end + 1, e))
        return fail_at(p->a.err, p->a.name, line, "'%s' after the array's ']'", quote(q, s, end + 1, e));
    return flush_pending(p);
}

/* ---- the file ---- */

/* The first line that is not blank or a comment: a header (first field "re") makes a table, else the
 * line's own form is the file's. */
static int first_line(parser_t *p, size_t b, size_t e, long line)
{
    const char *s = p->a.s;
    p->form_line = line;
    if (memchr(s + b, ',', e - b)) split_csv(&p->f, s, b, e);
    else split_tokens(&p->f, s, b, e, NULL);
    if (p->f.oom) return nomem(p, line);
    if (p->f.n > 0 && p->f.e[0] - p->f.b[0] == 2 && !strncasecmp(s + p->f.b[0], "re", 2)) {
        p->form = FORM_TABLE;
        return table_header(p, b, e, line);
    }
    p->form = line_form(s, b, e);
    return -1; /* not consumed: read as a root of that form */
}

static int parse_line(parser_t *p, size_t b, size_t e, long line)
{
    if (!p->form_line) {
        int rc = first_line(p, b, e, line);
        if (rc >= 0) return rc;
    }
    const char *other = p->form == FORM_TABLE ? NULL : known_other(p->a.s, b, e);
    if (other) return fail_at(p->a.err, p->a.name, line, "%s", other);
    switch (p->form) {
    case FORM_TABLE: return table_row(p, b, e, line);
    case FORM_PAREN: return paren_line(p, b, e, line);
    case FORM_PYTHON: case FORM_OCTAVE: return literal_line(p, b, e, line);
    case FORM_ARRAY: return array_line(p, b, e, line);
    default: return plain_line(p, b, e, line);
    }
}

int fiv_given_roots_parse(fiv_given_roots_t *g, const char *s, size_t len, const char *name, fiv_err_t *err)
{
    g->n = 0;
    g->z = NULL;
    g->line = NULL;
    size_t skip;
    char why[160];
    int rc = fiv_text_bom(s, len, &skip, why, sizeof why);
    if (rc) return fail_at(err, name, 1, "%s", why);
    s += skip, len -= skip;
    const char *nul = memchr(s, '\0', len); /* it would silently end every C-string routine */
    if (nul) {
        long l = 1;
        for (const char *c = s; c < nul; c++) l += *c == '\n';
        return fail_at(err, name, l, "NUL byte in the file");
    }
    parser_t p;
    memset(&p, 0, sizeof p);
    p.a = (acc_t){g, 0, s, name, err};
    long line = 0;
    for (size_t pos = 0; pos < len && rc == FIV_OK;) {
        line++;
        const char *nl = memchr(s + pos, '\n', len - pos);
        size_t b = pos, e = nl ? (size_t)(nl - s) : len;
        pos = nl ? e + 1 : len;
        const char *hash = memchr(s + b, '#', e - b);
        if (hash) e = (size_t)(hash - s);
        trim(s, &b, &e);
        if (b < e) rc = parse_line(&p, b, e, line);
    }
    if (rc == FIV_OK && p.array_open)
        rc = fail_at(err, name, line, "the array opened on line %ld has no closing ']'", p.form_line);
    if (rc == FIV_OK && g->n == 0)
        rc = fail_at(err, name, line > 0 ? line : 1, len == 0 ? "empty file (expected 're im' per line)"
                                                               : "no roots given (only comments or a header)");
    free(p.f.b);
    free(p.f.e);
    if (rc) fiv_given_roots_clear(g);
    return rc;
}

int fiv_given_roots_read(fiv_given_roots_t *g, const char *path, fiv_err_t *err)
{
    g->n = 0;
    g->z = NULL;
    g->line = NULL;
    fiv_text_t t;
    char why[300];
    int rc = fiv_text_read(&t, path, FILE_MAX, why, sizeof why);
    if (rc) return fiv_err_set(err, rc, "%s:1: %s", t.name, why);
    rc = fiv_given_roots_parse(g, t.buf, t.len, t.name, err);
    fiv_text_free(&t);
    return rc;
}

void fiv_given_roots_clear(fiv_given_roots_t *g)
{
    for (long i = 0; i < g->n; i++) mpc_clear(g->z[i]);
    free(g->z);
    free(g->line);
    g->z = NULL;
    g->line = NULL;
    g->n = 0;
}
