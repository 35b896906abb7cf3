#include "fiv/rootsfile.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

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

/* Plain lines: tokens between runs of whitespace and commas. Returns the number of commas. */
static long split_plain(fields_t *f, const char *s, size_t b, size_t e)
{
    long commas = 0;
    f->n = 0;
    size_t p = b;
    while (p < e) {
        while (p < e && (isspace((unsigned char)s[p]) || s[p] == ',')) commas += s[p++] == ',';
        size_t tb = p;
        while (p < e && !isspace((unsigned char)s[p]) && s[p] != ',') p++;
        if (p > tb) fields_push(f, tb, p);
    }
    return commas;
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
    double bits = ceil((double)sig * 3.32192809488736234787) + 2;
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

/* ---- the file ---- */

typedef struct {
    fiv_given_roots_t *g;
    long cap;
} acc_t;

static int add_root(acc_t *a, const char *s, size_t rb, size_t re, size_t ib, size_t ie, long line,
                    const char *name, fiv_err_t *err)
{
    fiv_given_roots_t *g = a->g;
    if (g->n >= FIV_GIVEN_ROOTS_MAX)
        return fail_at(err, name, line, "more than %ld roots", FIV_GIVEN_ROOTS_MAX);
    mpfr_t x[2];
    size_t fb[2] = {rb, ib}, fe[2] = {re, ie};
    for (int k = 0; k < 2; k++) {
        int rc = parse_number(x[k], s, fb[k], fe[k]);
        if (rc) {
            char q[48];
            mpfr_clear(x[k]);
            if (k) mpfr_clear(x[0]);
            if (rc == 3) return fiv_err_set(err, FIV_ENOMEM, "%s:%ld: out of memory", name, line);
            if (fb[k] == fe[k]) return fail_at(err, name, line, "empty %s field", k ? "im" : "re");
            return fail_at(err, name, line, "'%s' is %s", quote(q, s, fb[k], fe[k]),
                           rc == 1 ? "not a number (expected a decimal such as -1.25e+03)"
                                   : "not a finite number");
        }
    }
    if (g->n == a->cap) {
        long cap = a->cap ? 2 * a->cap : 64;
        mpc_t *z = realloc(g->z, sizeof(mpc_t) * (size_t)cap);
        if (z) g->z = z;
        long *l = z ? realloc(g->line, sizeof(long) * (size_t)cap) : NULL;
        if (l) g->line = l;
        if (!l) {
            mpfr_clears(x[0], x[1], (mpfr_ptr)0);
            return fiv_err_set(err, FIV_ENOMEM, "%s:%ld: out of memory after %ld roots", name, line, g->n);
        }
        a->cap = cap;
    }
    mpfr_prec_t p0 = mpfr_get_prec(x[0]), p1 = mpfr_get_prec(x[1]);
    mpc_init2(g->z[g->n], p0 > p1 ? p0 : p1); /* one precision for both parts; exact copy */
    mpc_set_fr_fr(g->z[g->n], x[0], x[1], MPC_RNDNN);
    g->line[g->n++] = line;
    mpfr_clears(x[0], x[1], (mpfr_ptr)0);
    return FIV_OK;
}

static int header_column(const char *s, const fields_t *f, const char *col)
{
    size_t n = strlen(col);
    for (long k = 0; k < f->n; k++)
        if (f->e[k] - f->b[k] == n && !strncasecmp(s + f->b[k], col, n)) return (int)k;
    return -1;
}

int fiv_given_roots_parse(fiv_given_roots_t *g, const char *s, size_t len, const char *name, fiv_err_t *err)
{
    g->n = 0;
    g->z = NULL;
    g->line = NULL;
    acc_t a = {g, 0};
    fields_t f = {NULL, NULL, 0, 0, 0};
    long line = 0, header_fields = 0, header_line = 0;
    int col_re = -1, col_im = -1, header_csv = 0, rc = FIV_OK;
    const char *nul = memchr(s, '\0', len); /* it would silently end every C-string routine */
    if (nul) {
        long l = 1;
        for (const char *p = s; p < nul; p++) l += *p == '\n';
        return fail_at(err, name, l, "NUL byte in the file");
    }
    for (size_t pos = 0; pos < len && rc == FIV_OK;) {
        line++;
        const char *nl = memchr(s + pos, '\n', len - pos);
        size_t b = pos, e = nl ? (size_t)(nl - s) : len;
        pos = nl ? e + 1 : len;
        const char *hash = memchr(s + b, '#', e - b);
        if (hash) e = (size_t)(hash - s);
        trim(s, &b, &e);
        if (b == e) continue;
        if (!header_line && g->n == 0) { /* a header: first field "re" */
            int csv = memchr(s + b, ',', e - b) != NULL; /* else columns split by whitespace */
            if (csv) split_csv(&f, s, b, e);
            else split_plain(&f, s, b, e);
            if (f.oom) rc = fiv_err_set(err, FIV_ENOMEM, "%s:%ld: out of memory", name, line);
            else if (f.n > 0 && f.e[0] - f.b[0] == 2 && !strncasecmp(s + f.b[0], "re", 2)) {
                header_csv = csv;
                header_line = line;
                header_fields = f.n;
                col_re = header_column(s, &f, "re");
                col_im = header_column(s, &f, "im");
                if (col_im < 0) rc = fail_at(err, name, line, "the header has no im column");
                continue;
            }
            if (rc) break;
        }
        if (header_line) {
            if (header_csv) split_csv(&f, s, b, e);
            else split_plain(&f, s, b, e);
            if (f.oom) rc = fiv_err_set(err, FIV_ENOMEM, "%s:%ld: out of memory", name, line);
            else if (f.n != header_fields)
                rc = fail_at(err, name, line, "%ld fields, the header on line %ld has %ld", f.n, header_line,
                             header_fields);
            else
                rc = add_root(&a, s, f.b[col_re], f.e[col_re], f.b[col_im], f.e[col_im], line, name, err);
            continue;
        }
        long commas = split_plain(&f, s, b, e);
        if (f.oom) rc = fiv_err_set(err, FIV_ENOMEM, "%s:%ld: out of memory", name, line);
        else if (f.n != 2 || commas > 1)
            rc = fail_at(err, name, line, "expected two numbers 're im' or 're,im', found %ld field%s%s", f.n,
                         f.n == 1 ? "" : "s", commas > 1 ? " and more than one comma" : "");
        else rc = add_root(&a, s, f.b[0], f.e[0], f.b[1], f.e[1], line, name, err);
    }
    if (rc == FIV_OK && g->n == 0)
        rc = fail_at(err, name, line > 0 ? line : 1, len == 0 ? "empty file (expected 're im' per line)"
                                                               : "no roots given (only comments or a header)");
    free(f.b);
    free(f.e);
    if (rc) fiv_given_roots_clear(g);
    return rc;
}

int fiv_given_roots_read(fiv_given_roots_t *g, const char *path, fiv_err_t *err)
{
    g->n = 0;
    g->z = NULL;
    g->line = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp) return fail_at(err, path, 1, "cannot open: %s", strerror(errno));
    size_t cap = 0, n = 0;
    char *buf = NULL;
    for (;;) {
        if (n == cap) {
            size_t ncap = cap ? 2 * cap : 65536;
            char *nb = ncap <= FILE_MAX ? realloc(buf, ncap) : NULL;
            if (!nb) {
                free(buf);
                fclose(fp);
                return fail_at(err, path, 1, "file too large or out of memory");
            }
            buf = nb, cap = ncap;
        }
        size_t got = fread(buf + n, 1, cap - n, fp);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(fp), saved = errno;
    fclose(fp);
    if (bad) {
        free(buf);
        return fail_at(err, path, 1, "cannot read: %s", strerror(saved));
    }
    int rc = fiv_given_roots_parse(g, buf, n, path, err);
    free(buf);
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
