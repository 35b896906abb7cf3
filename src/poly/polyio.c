/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "fiv/polyio.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "textfile.h"

/* A file larger than this is refused rather than read (FIV_ENOMEM): FIV_DEGREE_MAX coefficients
 * of a few thousand digits each fit well below it. */
#define FILE_MAX ((size_t)1 << 30)

/* Internal: the token stream ended where a value was expected; the caller says what was missing. */
#define AT_EOF (-1)

/* ---- messages ---------------------------------------------------------------------------- */

static int fail_at(fiv_err_t *err, int code, const char *name, long line, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* Every reader error is one line "NAME:LINE: what is wrong" (control bytes of NAME shown as '?';
 * the rest is kept, as a name may be UTF-8). */
static int fail_at(fiv_err_t *err, int code, const char *name, long line, const char *fmt, ...)
{
    char msg[448], shown[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    size_t n = 0;
    for (; name[n] && n + 1 < sizeof shown; n++)
        shown[n] = (unsigned char)name[n] < 0x20 || name[n] == 0x7f ? '?' : name[n];
    shown[n] = '\0';
    return fiv_err_set(err, code, "%s:%ld: %s", shown, line, msg);
}

/* A token as it may appear in a one-line message: at most 40 characters, non-printing bytes '?'. */
static const char *quote(char out[48], const char *text)
{
    size_t n = 0;
    for (; text[n] && n < 40; n++) out[n] = isprint((unsigned char)text[n]) ? text[n] : '?';
    out[n] = '\0';
    if (text[n]) strcpy(out + n, "...");
    return out;
}

/* ---- whole-file helpers ------------------------------------------------------------------ */

static int read_text(fiv_text_t *t, const char *path, fiv_err_t *err)
{
    char why[300];
    int rc = fiv_text_read(t, path, FILE_MAX, why, sizeof why);
    return rc ? fail_at(err, rc, t->name, 1, "%s", why) : FIV_OK;
}

static long line_of(const char *s, size_t pos)
{
    long line = 1;
    for (size_t i = 0; i < pos; i++) line += s[i] == '\n';
    return line;
}

/* A NUL byte would silently end every C-string routine, so it is an error of its own. */
static int check_nul(const char *s, size_t len, const char *name, fiv_err_t *err)
{
    const char *z = memchr(s, '\0', len);
    if (!z) return FIV_OK;
    return fail_at(err, FIV_EINPUT, name, line_of(s, (size_t)(z - s)), "NUL byte in the file");
}

static size_t line_end(const char *s, size_t len, size_t pos)
{
    const char *nl = memchr(s + pos, '\n', len - pos);
    return nl ? (size_t)(nl - s) : len;
}

static size_t skip_blank(const char *s, size_t pos, size_t end)
{
    while (pos < end && isspace((unsigned char)s[pos])) pos++;
    return pos;
}

/* ---- integers ---------------------------------------------------------------------------- */

/* [+-]digits into a long: 0 ok, 1 not an integer, 2 out of range (sign kept in *v as +-LONG_MAX). */
static int parse_long(const char *t, long *v)
{
    const char *p = t;
    int neg = 0;
    if (*p == '+' || *p == '-') neg = *p++ == '-';
    if (!isdigit((unsigned char)*p)) return 1;
    long x = 0;
    int over = 0;
    for (; isdigit((unsigned char)*p); p++) {
        int d = *p - '0';
        if (x > (LONG_MAX - d) / 10) over = 1;
        else x = 10 * x + d;
    }
    if (*p) return 1;
    *v = over ? (neg ? -LONG_MAX : LONG_MAX) : (neg ? -x : x);
    return over ? 2 : 0;
}

/* An integer token ([+-]digits) exactly; mpz_set_str alone would also skip blanks. */
static int is_integer(const char *t)
{
    if (*t == '+' || *t == '-') t++;
    if (!*t) return 0;
    for (; *t; t++)
        if (!isdigit((unsigned char)*t)) return 0;
    return 1;
}

static void q_set_integer(mpq_t q, const char *t)
{
    mpz_set_str(mpq_numref(q), t + (*t == '+'), 10);
    mpz_set_ui(mpq_denref(q), 1);
}

/* ---- tokens ------------------------------------------------------------------------------ */

typedef struct {
    const char *s;
    size_t len, pos;
    long line;           /* line of s[pos] */
    const char *comments; /* a token starting with one of these begins a comment to end of line */
    const char *name;
    char *tok;           /* NUL-terminated copy of the current token */
    size_t cap;
    long tokline;        /* line of the current (or last) token */
    fiv_err_t *err;
} lexer_t;

static void lex_init(lexer_t *lx, const char *s, size_t len, size_t pos, long line,
                     const char *comments, const char *name, fiv_err_t *err)
{
    *lx = (lexer_t){.s = s, .len = len, .pos = pos, .line = line, .comments = comments,
                    .name = name, .tok = NULL, .cap = 0, .tokline = line, .err = err};
}

static void lex_free(lexer_t *lx)
{
    free(lx->tok);
    lx->tok = NULL;
}

/* Next whitespace-separated token into lx->tok: FIV_OK, AT_EOF, or FIV_ENOMEM. */
static int lex_next(lexer_t *lx)
{
    for (;;) {
        while (lx->pos < lx->len && isspace((unsigned char)lx->s[lx->pos]))
            lx->line += lx->s[lx->pos++] == '\n';
        if (lx->pos < lx->len && lx->s[lx->pos] && strchr(lx->comments, lx->s[lx->pos]))
            lx->pos = line_end(lx->s, lx->len, lx->pos);
        else
            break;
    }
    if (lx->pos >= lx->len) return AT_EOF;
    size_t start = lx->pos;
    while (lx->pos < lx->len && !isspace((unsigned char)lx->s[lx->pos])) lx->pos++;
    size_t n = lx->pos - start;
    if (n + 1 > lx->cap) {
        char *t = realloc(lx->tok, n + 1);
        if (!t) return fail_at(lx->err, FIV_ENOMEM, lx->name, lx->line, "out of memory");
        lx->tok = t;
        lx->cap = n + 1;
    }
    memcpy(lx->tok, lx->s + start, n);
    lx->tok[n] = '\0';
    lx->tokline = lx->line;
    return FIV_OK;
}

static int lex_fail(lexer_t *lx, const char *what)
{
    char q[48];
    return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline, "%s '%s'", what, quote(q, lx->tok));
}

/* Next token as a long in [lo, hi]; what names it in messages ("degree", "count"). */
static int lex_long(lexer_t *lx, long *v, long lo, long hi, const char *what)
{
    int rc = lex_next(lx);
    if (rc) return rc;
    char q[48];
    int bad = parse_long(lx->tok, v);
    if (bad == 1) return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                                 "%s '%s' is not an integer", what, quote(q, lx->tok));
    if (bad == 2 || *v < lo || *v > hi)
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline, "%s %s is out of range [%ld, %ld]",
                       what, quote(q, lx->tok), lo, hi);
    return FIV_OK;
}

/* ---- .pol coefficients ------------------------------------------------------------------- */

/* How the coefficients of a .pol are written. kind: 'i' integers, 'q' numerator and denominator
 * as two integer tokens (legacy rational), 'x' any exact number (decimal, integer or p/q). */
typedef struct {
    int sparse, complex;
    char kind;
    int rational; /* the newer header says Rational (each value one number, p/q) */
} poltype_t;

static int read_part(lexer_t *lx, char kind, mpq_t v)
{
    int rc = lex_next(lx);
    if (rc) return rc;
    if (kind == 'x') {
        fiv_err_t inner;
        rc = fiv_q_set_decimal(v, lx->tok, &inner);
        if (rc) return fail_at(lx->err, rc, lx->name, lx->tokline, "%s", inner.msg);
        return FIV_OK;
    }
    if (!is_integer(lx->tok)) return lex_fail(lx, "expected an integer, found");
    q_set_integer(v, lx->tok);
    if (kind != 'q') return FIV_OK;
    mpz_t num;
    mpz_init_set(num, mpq_numref(v));
    rc = lex_next(lx);
    if (!rc && !is_integer(lx->tok)) rc = lex_fail(lx, "expected an integer denominator, found");
    if (!rc) {
        q_set_integer(v, lx->tok);
        if (mpz_sgn(mpq_numref(v)) == 0) rc = lex_fail(lx, "zero denominator");
    }
    if (!rc) {
        mpz_swap(mpq_denref(v), mpq_numref(v));
        mpz_swap(mpq_numref(v), num);
        if (mpz_sgn(mpq_denref(v)) < 0) {
            mpz_neg(mpq_denref(v), mpq_denref(v));
            mpz_neg(mpq_numref(v), mpq_numref(v));
        }
        mpq_canonicalize(v);
    }
    mpz_clear(num);
    return rc;
}

/* Coefficient k: re, then im for complex types (rational: re_num re_den im_num im_den). */
static int read_coef(lexer_t *lx, const poltype_t *t, fiv_qpoly_t *p, long k)
{
    int rc = read_part(lx, t->kind, p->re[k]);
    if (!rc && t->complex) rc = read_part(lx, t->kind, p->im[k]);
    return rc;
}

static int read_dense(lexer_t *lx, const poltype_t *t, fiv_qpoly_t *p)
{
    for (long k = 0; k <= p->degree; k++) {
        int rc = read_coef(lx, t, p, k);
        if (rc == AT_EOF)
            return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                           "too few coefficients: expected %ld, found %ld", p->degree + 1, k);
        if (rc) return rc;
    }
    return FIV_OK;
}

/* One sparse entry "degree value": the degree must be in range and new. */
static int read_entry(lexer_t *lx, const poltype_t *t, fiv_qpoly_t *p, char *seen)
{
    long k;
    int rc = lex_long(lx, &k, 0, p->degree, "degree");
    if (rc) return rc;
    if (seen[k])
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline, "degree %ld given twice", k);
    seen[k] = 1;
    rc = read_coef(lx, t, p, k);
    if (rc == AT_EOF)
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                       "entry of degree %ld has no coefficient", k);
    return rc;
}

/* count < 0: entries until the end (newer form); else exactly count entries (legacy form). */
static int read_sparse(lexer_t *lx, const poltype_t *t, fiv_qpoly_t *p, long count)
{
    char *seen = calloc((size_t)p->degree + 1, 1);
    if (!seen) return fail_at(lx->err, FIV_ENOMEM, lx->name, lx->line, "out of memory");
    int rc = FIV_OK;
    for (long j = 0; count < 0 || j < count; j++) {
        rc = read_entry(lx, t, p, seen);
        if (rc == AT_EOF) {
            rc = count < 0 ? FIV_OK
                           : fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                                     "too few entries: expected %ld, found %ld", count, j);
            break;
        }
        if (rc) break;
    }
    free(seen);
    return rc;
}

/* A token that could be a coefficient part of this kind. */
static int is_number(const char *tok, char kind, mpq_t scratch)
{
    if (kind != 'x') return is_integer(tok);
    return fiv_q_set_decimal(scratch, tok, NULL) == FIV_OK;
}

/* After the last coefficient: the end of the file. A number there means the file holds more than its
 * degree needs (MPSolve's reader would take the first degree + 1 coefficients and drop the rest, as in
 * the peer suite's exp50.pol, exp100's coefficients under "degree 50"; a header saying Rational over
 * numerator-denominator pairs, "6 1", would be read as other coefficients): refused, never read as
 * something else. Anything else is junk. */
static int check_end(lexer_t *lx, const poltype_t *t, long degree)
{
    mpq_t scratch;
    mpq_init(scratch);
    int rc = lex_next(lx);
    long first = lx->tokline, more = 0;
    char q[48], tok[48];
    if (rc == FIV_OK && is_number(lx->tok, t->kind, scratch)) {
        snprintf(tok, sizeof tok, "%s", quote(q, lx->tok));
        do more++;
        while ((rc = lex_next(lx)) == FIV_OK && is_number(lx->tok, t->kind, scratch));
    }
    mpq_clear(scratch);
    if (rc != FIV_OK && rc != AT_EOF) return rc;
    if (more && t->sparse)
        return fail_at(lx->err, FIV_EINPUT, lx->name, first,
                       "%ld more number%s from '%s' on, after the entries its header counts: refused rather than "
                       "read as something else", more, more == 1 ? "" : "s", tok);
    if (more)
        return fail_at(lx->err, FIV_EINPUT, lx->name, first,
                       "%ld more number%s from '%s' on: the file holds more than its degree %ld needs (%ld coefficients%s); "
                       "refused rather than read as something else",
                       more, more == 1 ? "" : "s", tok, degree, degree + 1,
                       t->kind == 'q' ? ", each a numerator and a denominator"
                       : t->complex   ? ", each re im (without 'Real;' a coefficient is complex)"
                       : t->rational  ? ", each one number: a Rational one is p/q, '6/1', not '6 1'"
                                      : "");
    if (rc == AT_EOF) return FIV_OK;
    return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                   "trailing junk '%s' after the last coefficient", quote(q, lx->tok));
}

/* The common end of every reader: refuse the zero polynomial, drop vanishing leading terms. */
static int finish(fiv_qpoly_t *p, const char *name, long line, fiv_err_t *err)
{
    long k = 0;
    while (k <= p->degree && mpq_sgn(p->re[k]) == 0 && (!p->im || mpq_sgn(p->im[k]) == 0)) k++;
    if (k > p->degree)
        return fail_at(err, FIV_EINPUT, name, line, "zero polynomial (every coefficient is 0)");
    fiv_qpoly_trim(p);
    return FIV_OK;
}

/* Allocates p for degree n and reads the coefficients and the end of the file. */
static int read_body(fiv_qpoly_t *p, lexer_t *lx, const poltype_t *t, long n, long count)
{
    int rc = fiv_qpoly_init(p, n, t->complex);
    if (rc) return fail_at(lx->err, rc, lx->name, lx->tokline, "out of memory");
    rc = t->sparse ? read_sparse(lx, t, p, count) : read_dense(lx, t, p);
    if (!rc) rc = check_end(lx, t, n);
    if (!rc) rc = finish(p, lx->name, lx->tokline, lx->err);
    if (rc) fiv_qpoly_clear(p);
    return rc;
}

/* ---- MPSolve legacy .pol ----------------------------------------------------------------- */

static int legacy_type(lexer_t *lx, poltype_t *t)
{
    const char *c = lx->tok;
    char q[48];
    if (strlen(c) == 3 && c[0] == 'u')
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                       "MPSolve user-program polynomial (type '%s'): no coefficients to read",
                       quote(q, c));
    if (strlen(c) != 3 || !strchr("ds", c[0]) || !strchr("rc", c[1]) || !strchr("iqf", c[2]))
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                       "unknown MPSolve type code '%s' (expected [ds][rc][iqf])", quote(q, c));
    t->sparse = c[0] == 's';
    t->complex = c[1] == 'c';
    t->kind = c[2] == 'f' ? 'x' : c[2];
    return FIV_OK;
}

/* type code, input precision (ignored: the decimals are exact), degree, [count,] coefficients. */
static int read_legacy(fiv_qpoly_t *p, lexer_t *lx)
{
    poltype_t t = {0, 0, 'x', 0};
    long prec, n, count = -1;
    int rc = lex_next(lx);
    if (!rc) rc = legacy_type(lx, &t);
    if (!rc) rc = lex_long(lx, &prec, 0, LONG_MAX, "input precision");
    if (!rc) rc = lex_long(lx, &n, 0, FIV_DEGREE_MAX, "degree");
    if (!rc && t.sparse) rc = lex_long(lx, &count, 0, n + 1, "number of sparse entries");
    if (rc == AT_EOF)
        return fail_at(lx->err, FIV_EINPUT, lx->name, lx->tokline,
                       "incomplete MPSolve header (type code, precision, degree%s)",
                       t.sparse ? ", count" : "");
    if (rc) return rc;
    return read_body(p, lx, &t, n, count);
}

/* ---- MPSolve newer .pol: "Key = value;" lines -------------------------------------------- */

/* The header's keys, a group of alternatives counting as one key (Dense or Sparse, ...). */
enum { KEY_DEGREE, KEY_PRECISION, KEY_LAYOUT, KEY_FIELD, KEY_NUMBERS, KEY_BASIS, KEY_COUNT };

typedef struct {
    long degree; /* -1 until given */
    poltype_t t;
    long key_line[KEY_COUNT]; /* the line each key was given on (0: not yet) */
    char key_text[KEY_COUNT][32];
} header_t;

/* A key given a second time (or a second of its alternatives) is refused: never "the last one wins". */
static int header_key(header_t *h, int key, const char *text, const char *name, long line, fiv_err_t *err)
{
    char q[48], r[48];
    if (h->key_line[key])
        return fail_at(err, FIV_EINPUT, name, line, "'%s' after '%s' on line %ld: each MPSolve header key is given once",
                       quote(q, text), quote(r, h->key_text[key]), h->key_line[key]);
    h->key_line[key] = line;
    snprintf(h->key_text[key], sizeof h->key_text[key], "%s", text);
    return FIV_OK;
}

/* s[b..e) without surrounding blanks. */
static void trim_range(const char *s, size_t *b, size_t *e)
{
    while (*b < *e && isspace((unsigned char)s[*b])) (*b)++;
    while (*e > *b && isspace((unsigned char)s[*e - 1])) (*e)--;
}

/* 1 when key is a flag (set in h), 0 when not; -1 with err set when it was given before. */
static int header_flag(header_t *h, const char *key, const char *name, long line, fiv_err_t *err)
{
    static const struct { const char *key; int what; } flags[] = {
        {"dense", 0}, {"sparse", 1}, {"real", 2}, {"complex", 3}, {"integer", 4},
        {"rational", 5}, {"floatingpoint", 6}, {"monomial", 7}};
    static const int group[] = {KEY_LAYOUT, KEY_LAYOUT, KEY_FIELD, KEY_FIELD, KEY_NUMBERS, KEY_NUMBERS, KEY_NUMBERS, KEY_BASIS};
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++) {
        if (strcasecmp(key, flags[i].key) != 0) continue;
        if (header_key(h, group[flags[i].what], key, name, line, err)) return -1;
        switch (flags[i].what) {
        case 0: case 1: h->t.sparse = flags[i].what == 1; break;
        case 2: case 3: h->t.complex = flags[i].what == 3; break;
        case 5: h->t.rational = 1; break; /* read as any number: exactly, whatever its declared kind */
        default: break;
        }
        return 1;
    }
    return 0;
}

/* One statement "Key" or "Key = value" (without its ';'). */
static int header_option(header_t *h, const char *s, size_t b, size_t e, const char *name,
                         long line, fiv_err_t *err)
{
    char key[32], val[48], q[48];
    const char *eq = memchr(s + b, '=', e - b);
    size_t kb = b, ke = eq ? (size_t)(eq - s) : e, vb = eq ? ke + 1 : e, ve = e;
    trim_range(s, &kb, &ke);
    trim_range(s, &vb, &ve);
    if (ve - vb >= sizeof val) vb = ve = b; /* too long to be a value we take: refused below */
    snprintf(key, sizeof key, "%.*s", (int)(ke - kb < 31 ? ke - kb : 31), s + kb);
    snprintf(val, sizeof val, "%.*s", (int)(ve - vb < 47 ? ve - vb : 47), s + vb);
    int flag = eq ? 0 : header_flag(h, key, name, line, err);
    if (flag) return flag > 0 ? FIV_OK : FIV_EINPUT;
    if (!strcasecmp(key, "secular") || !strcasecmp(key, "chebyshev"))
        return fail_at(err, FIV_EINPUT, name, line,
                       "MPSolve '%s' input is not supported (only Monomial)", quote(q, key));
    long v;
    int isdeg = !strcasecmp(key, "degree"), isprec = !strcasecmp(key, "precision");
    if (!(isdeg || isprec))
        return fail_at(err, FIV_EINPUT, name, line, "unknown MPSolve option '%s'", quote(q, key));
    if (!eq || parse_long(val, &v) != 0 || v < 0 || (isdeg && v > FIV_DEGREE_MAX))
        return fail_at(err, FIV_EINPUT, name, line, "%s needs an integer value%s, found '%s'",
                       isdeg ? "Degree" : "Precision",
                       isdeg ? " in [0, FIV_DEGREE_MAX = 100000]" : " >= 0", quote(q, val));
    if (header_key(h, isdeg ? KEY_DEGREE : KEY_PRECISION, isdeg ? "Degree" : "Precision", name, line, err))
        return FIV_EINPUT;
    if (isdeg) h->degree = v; /* Precision is ignored: the decimals are exact */
    return FIV_OK;
}

/* The statements of one header line s[b..e), each ending with ';'. */
static int header_line(header_t *h, const char *s, size_t b, size_t e, const char *name, long line,
                       fiv_err_t *err)
{
    for (;;) {
        const char *semi = memchr(s + b, ';', e - b);
        size_t se = semi ? (size_t)(semi - s) : e, tb = b, te = se;
        trim_range(s, &tb, &te);
        if (!semi) {
            if (tb == te) return FIV_OK;
            char q[48], tok[48];
            snprintf(tok, sizeof tok, "%.*s", (int)(te - tb < 47 ? te - tb : 47), s + tb);
            return fail_at(err, FIV_EINPUT, name, line, "expected ';' after '%s'", quote(q, tok));
        }
        if (tb < te) {
            int rc = header_option(h, s, tb, te, name, line, err);
            if (rc) return rc;
        }
        b = se + 1;
    }
}

/* Header lines are those holding a ';' (as MPSolve decides); the first line without one starts
 * the coefficients. A '!' or '#' starts a comment. */
static int read_newer(fiv_qpoly_t *p, const char *s, size_t len, const char *name, fiv_err_t *err)
{
    header_t h = {.degree = -1, .t = {.sparse = 0, .complex = 1, .kind = 'x'}}; /* MPSolve's defaults */
    size_t pos = 0;
    long line = 1, last = 1;
    while (pos < len) {
        size_t e = line_end(s, len, pos), ce = pos;
        while (ce < e && s[ce] != '!' && s[ce] != '#') ce++;
        if (skip_blank(s, pos, ce) < ce) {
            if (!memchr(s + pos, ';', ce - pos)) break;
            int rc = header_line(&h, s, pos, ce, name, line, err);
            if (rc) return rc;
            last = line;
        }
        pos = e < len ? e + 1 : len;
        line++;
    }
    if (h.degree < 0)
        return fail_at(err, FIV_EINPUT, name, last, "MPSolve header without 'Degree = N;'");
    lexer_t lx;
    lex_init(&lx, s, len, pos, line, "!#", name, err);
    lx.tokline = last;
    int rc = read_body(p, &lx, &h.t, h.degree, -1);
    lex_free(&lx);
    return rc;
}

/* ---- fiv coef format --------------------------------------------------------------------- */

/* The fields of coefficient line s[b..e) (trimmed, non-empty): "re" or "re im" (blank separated);
 * under a header "re,im" (csv), exactly "re,im" (blanks allowed around the comma). 1 when the line has
 * that shape, 0 when not, -1 when it has a comma and no header allows one. */
static int coef_fields(const char *s, size_t b, size_t e, int csv, size_t f[4], int *has_im)
{
    if (!csv && memchr(s + b, ',', e - b)) return -1;
    size_t i = b;
    while (i < e && !isspace((unsigned char)s[i]) && s[i] != ',') i++;
    f[0] = b;
    f[1] = i;
    i = skip_blank(s, i, e);
    if (csv) {
        if (i >= e || s[i] != ',') return 0;
        i = skip_blank(s, i + 1, e);
    }
    *has_im = i < e;
    if (!*has_im) return !csv && f[1] > f[0];
    f[2] = i;
    while (i < e && !isspace((unsigned char)s[i]) && s[i] != ',') i++;
    f[3] = i;
    return f[1] > f[0] && f[3] > f[2] && skip_blank(s, i, e) == e;
}

/* Is s[b..e) (trimmed) the header "re,im" (any case, blanks around the comma)? */
static int coef_header(const char *s, size_t b, size_t e)
{
    const char *comma = memchr(s + b, ',', e - b);
    if (!comma) return 0;
    size_t c = (size_t)(comma - s), re_e = c, im_b = skip_blank(s, c + 1, e);
    while (re_e > b && isspace((unsigned char)s[re_e - 1])) re_e--;
    return re_e - b == 2 && !strncasecmp(s + b, "re", 2) && e - im_b == 2 && !strncasecmp(s + im_b, "im", 2);
}

/* "# variable: t = s / 2^M" (blanks optional) sets *m; a remark in parentheses may follow, as in
 * what `fiv poly` writes: "# variable: t = s / 2^13 (w_ref = 2^13 = 8192 1/s)". 0 when the comment
 * is not about the variable, 1 when it is and was read, -1 when it is but is malformed. */
static int variable_line(const char *s, size_t b, size_t e, long *m)
{
    b = skip_blank(s, b + 1, e);
    if (e - b < 8 || strncmp(s + b, "variable", 8) != 0) return 0;
    b = skip_blank(s, b + 8, e);
    if (b >= e || s[b] != ':') return 0;
    char compact[64];
    size_t n = 0;
    for (size_t i = b + 1; i < e && s[i] != '('; i++)
        if (!isspace((unsigned char)s[i])) {
            if (n + 1 >= sizeof compact) return -1;
            compact[n++] = s[i];
        }
    compact[n] = '\0';
    if (strncmp(compact, "t=s/2^", 6) != 0) return -1;
    if (parse_long(compact + 6, m) != 0 || *m < -1000000000L || *m > 1000000000L) return -1;
    return 1;
}

typedef struct {
    const char *s;
    size_t len;
    const char *name;
    fiv_err_t *err;
    fiv_qpoly_t *p; /* NULL on the first pass, which only checks and counts */
    long count, last_line;
    int complex;
    long var_log2;
    int has_var;
    long header_line; /* the line of the header "re,im" (0: none) */
    char *buf;
    size_t cap;
} coef_t;

/* Field s[b..e) as coefficient part v (second pass). */
static int coef_number(coef_t *c, size_t b, size_t e, mpq_t v, long line)
{
    if (e - b + 1 > c->cap) {
        char *t = realloc(c->buf, e - b + 1);
        if (!t) return fail_at(c->err, FIV_ENOMEM, c->name, line, "out of memory");
        c->buf = t;
        c->cap = e - b + 1;
    }
    memcpy(c->buf, c->s + b, e - b);
    c->buf[e - b] = '\0';
    fiv_err_t inner;
    int rc = fiv_q_set_decimal(v, c->buf, &inner);
    return rc ? fail_at(c->err, rc, c->name, line, "%s", inner.msg) : FIV_OK;
}

/* A comment line: the variable line is read (first pass), the rest skipped. */
static int coef_comment(coef_t *c, size_t b, size_t e, long line)
{
    long m;
    int v = c->p ? 0 : variable_line(c->s, b, e, &m);
    if (v < 0 || (v > 0 && c->has_var && m != c->var_log2))
        return fail_at(c->err, FIV_EINPUT, c->name, line, "malformed or conflicting '# variable: t = s / 2^M' line");
    if (v > 0) {
        c->var_log2 = m;
        c->has_var = 1;
    }
    return FIV_OK;
}

/* The first pass's judgement of a line that is not a coefficient of the expected shape. */
static int coef_refuse(coef_t *c, size_t b, size_t e, long line, int shape)
{
    char q[48], text[48];
    snprintf(text, sizeof text, "%.*s", (int)(e - b < 47 ? e - b : 47), c->s + b);
    if (shape < 0)
        return fail_at(c->err, FIV_EINPUT, c->name, line,
                       "'%s': a comma in a coefficient (a decimal comma is not read: write 2.5 for 2,5; "
                       "a complex coefficient is 're im', or 're,im' under a header line 're,im')",
                       quote(q, text));
    if (c->header_line)
        return fail_at(c->err, FIV_EINPUT, c->name, line, "expected 're,im' (as the header on line %ld says), found '%s'",
                       c->header_line, quote(q, text));
    return fail_at(c->err, FIV_EINPUT, c->name, line, "expected 're' or 're im' (blank separated), found '%s'",
                   quote(q, text));
}

/* One line s[b..e) of a coef file. */
static int coef_line(coef_t *c, size_t b, size_t e, long line)
{
    b = skip_blank(c->s, b, e);
    while (e > b && isspace((unsigned char)c->s[e - 1])) e--;
    if (b == e) return FIV_OK;
    if (c->s[b] == '#') return coef_comment(c, b, e, line);
    if (line == c->header_line) return FIV_OK;
    if (!c->p && c->count == 0 && !c->header_line && coef_header(c->s, b, e)) {
        c->header_line = line;
        return FIV_OK;
    }
    size_t f[4];
    int has_im;
    if (!c->p) {
        int shape = coef_fields(c->s, b, e, c->header_line > 0, f, &has_im);
        if (shape != 1) return coef_refuse(c, b, e, line, shape);
        if (c->count > FIV_DEGREE_MAX)
            return fail_at(c->err, FIV_EINPUT, c->name, line,
                           "more than FIV_DEGREE_MAX + 1 = %ld coefficients", FIV_DEGREE_MAX + 1);
        c->complex |= has_im;
    } else {
        coef_fields(c->s, b, e, c->header_line > 0, f, &has_im);
        int rc = coef_number(c, f[0], f[1], c->p->re[c->count], line);
        if (!rc && has_im) rc = coef_number(c, f[2], f[3], c->p->im[c->count], line);
        if (rc) return rc;
    }
    c->count++;
    c->last_line = line;
    return FIV_OK;
}

static int coef_pass(coef_t *c)
{
    size_t pos = 0;
    long line = 1;
    c->count = 0;
    while (pos < c->len) {
        size_t e = line_end(c->s, c->len, pos);
        int rc = coef_line(c, pos, e, line++);
        if (rc) return rc;
        pos = e + 1;
    }
    return FIV_OK;
}

/* Highest power first (numpy's order) to fiv's lowest first. */
static void reverse_coefficients(fiv_qpoly_t *p)
{
    for (long i = 0, j = p->degree; i < j; i++, j--) {
        mpq_swap(p->re[i], p->re[j]);
        if (p->im) mpq_swap(p->im[i], p->im[j]);
    }
}

/* Two passes: the first checks the layout and counts, the second converts the numbers. */
static int read_coef_format(fiv_qpoly_t *p, const char *s, size_t len, const char *name, int order,
                            fiv_err_t *err)
{
    coef_t c = {.s = s, .len = len, .name = name, .err = err, .p = NULL, .last_line = 1};
    int rc = coef_pass(&c);
    if (rc) return rc;
    if (c.count == 0)
        return fail_at(err, FIV_EINPUT, name, line_of(s, len - (s[len - 1] == '\n')),
                       c.header_line ? "no coefficients (only a header)" : "no coefficients (only comments)");
    rc = fiv_qpoly_init(p, c.count - 1, c.complex);
    if (rc) return fail_at(err, rc, name, 1, "out of memory");
    c.p = p;
    rc = coef_pass(&c);
    if (!rc && order == FIV_POLY_DESCENDING) reverse_coefficients(p);
    if (!rc) rc = finish(p, name, c.last_line, err);
    free(c.buf);
    if (rc) {
        fiv_qpoly_clear(p);
        return rc;
    }
    p->var_log2 = c.var_log2;
    return FIV_OK;
}

/* ---- format detection -------------------------------------------------------------------- */

enum { FMT_EMPTY, FMT_COEF, FMT_LEGACY, FMT_NEWER };

/* From the first line that is neither blank nor a comment ('!' or '#'): a ';' means MPSolve's
 * newer header; '!' comments before it, or a three-letter word starting with d, s or u, a legacy
 * .pol (whose type code is then checked); else coef. */
static int detect_format(const char *s, size_t len)
{
    int comments = 0, bang = 0;
    for (size_t pos = 0; pos < len;) {
        size_t e = line_end(s, len, pos), b = skip_blank(s, pos, e);
        if (b < e && (s[b] == '!' || s[b] == '#')) {
            comments = 1;
            bang |= s[b] == '!';
        } else if (b < e) {
            const char *excl = memchr(s + b, '!', e - b);
            size_t ce = excl ? (size_t)(excl - s) : e, te = b;
            if (memchr(s + b, ';', ce - b)) return FMT_NEWER;
            while (te < e && isalpha((unsigned char)s[te])) te++;
            int word3 = te - b == 3 && (te == e || isspace((unsigned char)s[te]));
            return bang || (word3 && strchr("dsuDSU", s[b])) ? FMT_LEGACY : FMT_COEF;
        }
        pos = e + 1;
    }
    return comments ? FMT_COEF : FMT_EMPTY;
}

/* The text after a UTF-8 byte order mark (a UTF-16 or UTF-32 mark refused), NUL bytes refused. */
static int text_start(const char **text, size_t *len, const char *name, fiv_err_t *err)
{
    size_t skip;
    char why[160];
    if (fiv_text_bom(*text, *len, &skip, why, sizeof why)) return fail_at(err, FIV_EINPUT, name, 1, "%s", why);
    *text += skip;
    *len -= skip;
    return check_nul(*text, *len, name, err);
}

int fiv_poly_parse_order(fiv_qpoly_t *p, const char *text, size_t len, const char *name, int order,
                         fiv_err_t *err)
{
    *p = (fiv_qpoly_t){.degree = -1}; /* so that fiv_qpoly_clear is harmless after a failure */
    int rc = text_start(&text, &len, name, err);
    if (rc) return rc;
    if (len == 0) return fail_at(err, FIV_EINPUT, name, 1, "empty file");
    int fmt = detect_format(text, len);
    if (fmt == FMT_EMPTY) return fail_at(err, FIV_EINPUT, name, 1, "empty file");
    if (fmt == FMT_COEF) return read_coef_format(p, text, len, name, order, err);
    if (order == FIV_POLY_DESCENDING)
        return fail_at(err, FIV_EINPUT, name, 1,
                       "an MPSolve .pol file lists its coefficients from degree 0 by definition: descending "
                       "order applies to coef files only");
    if (fmt == FMT_NEWER) return read_newer(p, text, len, name, err);
    lexer_t lx;
    lex_init(&lx, text, len, 0, 1, "!#", name, err);
    rc = read_legacy(p, &lx);
    lex_free(&lx);
    return rc;
}

int fiv_poly_parse(fiv_qpoly_t *p, const char *text, size_t len, const char *name, fiv_err_t *err)
{
    return fiv_poly_parse_order(p, text, len, name, FIV_POLY_ASCENDING, err);
}

int fiv_poly_read_order(fiv_qpoly_t *p, const char *path, int order, fiv_err_t *err)
{
    fiv_text_t t;
    *p = (fiv_qpoly_t){.degree = -1};
    int rc = read_text(&t, path, err);
    if (rc) return rc;
    rc = fiv_poly_parse_order(p, t.buf, t.len, t.name, order, err);
    fiv_text_free(&t);
    return rc;
}

int fiv_poly_read(fiv_qpoly_t *p, const char *path, fiv_err_t *err)
{
    return fiv_poly_read_order(p, path, FIV_POLY_ASCENDING, err);
}

/* ---- MPSolve .res roots ------------------------------------------------------------------ */

/* Field s[b..e) to x, exactly then rounded once (so "0.e-1756" and 1000-digit roots are right). */
static int res_number(mpfr_t x, const char *s, size_t b, size_t e, mpq_t tmp, char **buf,
                      const char *name, long line, fiv_err_t *err)
{
    char *t = realloc(*buf, e - b + 1);
    if (!t) return fail_at(err, FIV_ENOMEM, name, line, "out of memory");
    *buf = t;
    memcpy(t, s + b, e - b);
    t[e - b] = '\0';
    fiv_err_t inner;
    int rc = fiv_q_set_decimal(tmp, t, &inner);
    if (rc) return fail_at(err, rc, name, line, "%s", inner.msg);
    mpfr_set_q(x, tmp, MPFR_RNDN);
    return FIV_OK;
}

static int res_grow(mpc_t **roots, size_t n, size_t *cap)
{
    if (n < *cap) return FIV_OK;
    size_t ncap = *cap ? 2 * *cap : 64;
    mpc_t *r = realloc(*roots, ncap * sizeof *r);
    if (!r) return FIV_ENOMEM;
    *roots = r;
    *cap = ncap;
    return FIV_OK;
}

static int res_parse(mpc_t **roots, size_t *n, const char *s, size_t len, const char *name,
                     mpfr_prec_t prec, fiv_err_t *err)
{
    size_t cap = 0, pos = 0, f[4];
    long line = 1;
    char *buf = NULL;
    mpq_t tmp;
    mpq_init(tmp);
    int rc = text_start(&s, &len, name, err);
    for (; !rc && pos < len; line++) {
        size_t e = line_end(s, len, pos), b = skip_blank(s, pos, e);
        size_t here = pos;
        pos = e + 1;
        if (b == e || s[b] == '!' || s[b] == '#') continue;
        if (!fiv_text_paren_pair(s, here, e, f)) {
            rc = fail_at(err, FIV_EINPUT, name, line, "expected a root '(re, im)'");
        } else if (res_grow(roots, *n, &cap)) {
            rc = fail_at(err, FIV_ENOMEM, name, line, "out of memory");
        } else {
            mpc_init2((*roots)[*n], prec);
            (*n)++;
            rc = res_number(mpc_realref((*roots)[*n - 1]), s, f[0], f[1], tmp, &buf, name, line, err);
            if (!rc)
                rc = res_number(mpc_imagref((*roots)[*n - 1]), s, f[2], f[3], tmp, &buf, name, line,
                                err);
        }
    }
    mpq_clear(tmp);
    free(buf);
    return rc;
}

int fiv_res_read(mpc_t **roots, size_t *n, const char *path, mpfr_prec_t prec, fiv_err_t *err)
{
    fiv_text_t t;
    *roots = NULL;
    *n = 0;
    int rc = read_text(&t, path, err);
    if (rc) return rc;
    rc = res_parse(roots, n, t.buf, t.len, t.name, prec, err);
    fiv_text_free(&t);
    if (rc) {
        fiv_res_free(*roots, *n);
        *roots = NULL;
        *n = 0;
    }
    return rc;
}

void fiv_res_free(mpc_t *roots, size_t n)
{
    for (size_t i = 0; i < n; i++) mpc_clear(roots[i]);
    free(roots);
}
