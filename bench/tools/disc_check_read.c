/* SPDX-License-Identifier: GPL-3.0-or-later */
/* disc_check's readers, written apart from fiv's own (src/poly/polyio.c) so that a reading fault of
 * fiv cannot hide itself: MPSolve .pol files (legacy "dri"-style type codes and the newer
 * "Key = value;" header), fiv's coef format (one coefficient a line, ascending, "re" or "re im", or
 * "re,im" under a header "re,im"; '#' comments, "# variable: t = s / 2^M" and fiv poly's
 * "# precision: B bits, faithful" read), and a `fiv roots` CSV (columns found by their header names). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "disc_check.h"

#define MSG 512
#define MAX_EXP10 1000000L

int dc_parse_exact(fmpq_t out, const char *s)
{
    const char *slash = strchr(s, '/');
    if (slash) { /* p/q, both integers: digits only around the slash */
        for (const char *c = s; *c; c++)
            if (!isdigit((unsigned char)*c) && c != slash && !(c == s && (*c == '-' || *c == '+'))) return 0;
        if (slash == s || !isdigit((unsigned char)slash[-1]) || !isdigit((unsigned char)slash[1])) return 0;
        fmpz_t a, b;
        fmpz_init(a);
        fmpz_init(b);
        char *num = strndup(s + (*s == '+'), (size_t)(slash - s - (*s == '+')));
        int ok = num && fmpz_set_str(a, num, 10) == 0 && fmpz_set_str(b, slash + 1, 10) == 0 && !fmpz_is_zero(b);
        if (ok) fmpq_set_fmpz_frac(out, a, b);
        free(num);
        fmpz_clear(a);
        fmpz_clear(b);
        return ok;
    }
    const char *c = s;
    int neg = 0;
    if (*c == '+' || *c == '-') neg = *c++ == '-';
    size_t len = strlen(c);
    char *digits = malloc(len + 2);
    if (!digits) return 0;
    size_t nd = 0;
    long frac = 0, e10 = 0;
    int dot = 0;
    for (; *c && *c != 'e' && *c != 'E'; c++) {
        if (*c == '.' && !dot) dot = 1;
        else if (isdigit((unsigned char)*c)) { digits[nd++] = *c; frac += dot; }
        else { free(digits); return 0; }
    }
    digits[nd] = 0;
    if (nd == 0) { free(digits); return 0; }
    if (*c) { /* exponent */
        char *end;
        c++;
        if (!*c) { free(digits); return 0; }
        e10 = strtol(c, &end, 10);
        if (*end || end == c || e10 > MAX_EXP10 || e10 < -MAX_EXP10) { free(digits); return 0; }
    }
    fmpz_t m, p10;
    fmpz_init(m);
    fmpz_init(p10);
    int ok = fmpz_set_str(m, digits, 10) == 0;
    free(digits);
    long shift = e10 - frac;
    fmpz_set_ui(p10, 10);
    fmpz_pow_ui(p10, p10, (ulong)(shift < 0 ? -shift : shift));
    if (shift >= 0) { fmpz_mul(m, m, p10); fmpz_one(p10); }
    if (neg) fmpz_neg(m, m);
    fmpq_set_fmpz_frac(out, m, p10);
    fmpz_clear(m);
    fmpz_clear(p10);
    return ok;
}

double dc_to_double(const fmpq *x) { return fmpq_get_d(x); }

/* ---- whole file and tokens ---------------------------------------------------------------- */

static char *slurp(const char *file, char *msg)
{
    FILE *f = strcmp(file, "-") ? fopen(file, "rb") : stdin;
    if (!f) { snprintf(msg, MSG, "%s:0: cannot open", file); return NULL; }
    size_t cap = 1 << 16, n = 0;
    char *s = malloc(cap);
    while (s) {
        size_t got = fread(s + n, 1, cap - n - 1, f);
        n += got;
        if (n + 1 < cap) break;
        char *t = realloc(s, cap *= 2);
        if (!t) { free(s); s = NULL; }
        else s = t;
    }
    int bad = !s || ferror(f);
    if (f != stdin) fclose(f);
    if (bad) { free(s); snprintf(msg, MSG, "%s:0: cannot read (or out of memory)", file); return NULL; }
    s[n] = 0;
    if (strlen(s) != n) { free(s); snprintf(msg, MSG, "%s:0: NUL byte in the file", file); return NULL; }
    return s;
}

typedef struct {
    char *s;
    size_t pos;
    long line, tokline;
    char tok[8192];
} lexer_t;

/* Next blank-separated token ('!' and '#' start comments to the end of the line); 0 at the end. */
static int next_tok(lexer_t *lx)
{
    for (;;) {
        char ch = lx->s[lx->pos];
        if (!ch) return 0;
        if (ch == '\n') lx->line++;
        if (ch == '!' || ch == '#') {
            while (lx->s[lx->pos] && lx->s[lx->pos] != '\n') lx->pos++;
            continue;
        }
        if (!isspace((unsigned char)ch)) break;
        lx->pos++;
    }
    size_t n = 0;
    lx->tokline = lx->line;
    while (lx->s[lx->pos] && !isspace((unsigned char)lx->s[lx->pos]) && n + 1 < sizeof lx->tok)
        lx->tok[n++] = lx->s[lx->pos++];
    lx->tok[n] = 0;
    return 1;
}

static int tok_long(lexer_t *lx, long *v, long lo, long hi)
{
    char *end;
    if (!next_tok(lx)) return 0;
    *v = strtol(lx->tok, &end, 10);
    return !*end && *v >= lo && *v <= hi;
}

static int alloc_poly(dc_poly_t *p, long n)
{
    p->degree = n;
    p->alloc = n + 1;
    p->re = _fmpq_vec_init(n + 1);
    p->im = _fmpq_vec_init(n + 1);
    return 1;
}

/* One coefficient part: kind 'q' reads two integer tokens num den, otherwise one exact number. */
static int read_part(lexer_t *lx, fmpq_t v, char kind)
{
    if (!next_tok(lx) || !dc_parse_exact(v, lx->tok)) return 0;
    if (kind != 'q') return 1;
    fmpq_t d;
    fmpq_init(d);
    int ok = next_tok(lx) && dc_parse_exact(d, lx->tok) && !fmpq_is_zero(d);
    if (ok) fmpq_div(v, v, d);
    fmpq_clear(d);
    return ok;
}

static int read_coef(lexer_t *lx, dc_poly_t *p, long k, char kind)
{
    if (!read_part(lx, p->re + k, kind)) return 0;
    return !p->complex || read_part(lx, p->im + k, kind);
}

/* dense: degree + 1 coefficients; sparse: count entries "power coefficient" (count < 0: to the end) */
static int read_coefs(lexer_t *lx, dc_poly_t *p, int sparse, long count, char kind, const char *file, char *msg)
{
    if (!sparse) {
        for (long k = 0; k <= p->degree; k++)
            if (!read_coef(lx, p, k, kind)) goto bad;
    } else {
        for (long e = 0; count < 0 || e < count; e++) {
            long k;
            size_t save = lx->pos;
            long saveline = lx->line;
            if (count < 0 && !next_tok(lx)) break;
            if (count < 0) { lx->pos = save; lx->line = saveline; }
            if (!tok_long(lx, &k, 0, p->degree) || !read_coef(lx, p, k, kind)) goto bad;
        }
    }
    if (next_tok(lx)) {
        snprintf(msg, MSG, "%s:%ld: more numbers than the degree needs ('%.40s')", file, lx->tokline, lx->tok);
        return 2;
    }
    return 0;
bad:
    snprintf(msg, MSG, "%s:%ld: expected a coefficient, found '%.40s'", file, lx->tokline, lx->tok);
    return 2;
}

/* legacy .pol: type code [ds][rc][iqf], precision, degree, [count,] coefficients */
static int read_pol_legacy(dc_poly_t *p, lexer_t *lx, const char *file, char *msg)
{
    const char *t = lx->tok;
    long prec, n, count = 0;
    if (strlen(t) != 3 || !strchr("ds", t[0]) || !strchr("rc", t[1]) || !strchr("iqf", t[2])) {
        snprintf(msg, MSG, "%s:%ld: type code '%.40s' not read (dense or sparse, real or complex, integer, rational or float only)", file, lx->tokline, t);
        return 2;
    }
    int sparse = t[0] == 's';
    char kind = t[2];
    p->complex = t[1] == 'c';
    if (!tok_long(lx, &prec, 0, 1L << 40) || !tok_long(lx, &n, 1, 1000000)) {
        snprintf(msg, MSG, "%s:%ld: expected the precision and the degree, found '%.40s'", file, lx->tokline, lx->tok);
        return 2;
    }
    if (sparse && !tok_long(lx, &count, 1, n + 1)) {
        snprintf(msg, MSG, "%s:%ld: expected the number of terms, found '%.40s'", file, lx->tokline, lx->tok);
        return 2;
    }
    alloc_poly(p, n);
    return read_coefs(lx, p, sparse, count, kind, file, msg);
}

/* newer .pol: header lines holding ';' with statements Key or Key = value */
static int read_pol_keys(dc_poly_t *p, lexer_t *lx, const char *file, char *msg)
{
    long n = -1;
    int sparse = 0;
    p->complex = 1;
    for (;;) {
        size_t b = lx->pos, e = b;
        while (lx->s[e] && lx->s[e] != '\n') e++;
        char *line = strndup(lx->s + b, e - b);
        if (!line) { snprintf(msg, MSG, "%s:%ld: out of memory", file, lx->line); return 2; }
        char *hash = strpbrk(line, "!#");
        if (hash) *hash = 0;
        if (!strchr(line, ';')) {
            int blank = 1;
            for (char *c = line; *c; c++) blank &= isspace((unsigned char)*c) != 0;
            free(line);
            if (!blank || !lx->s[e]) break;
            lx->pos = e + 1;
            lx->line++;
            continue;
        }
        for (char *st = strtok(line, ";"); st; st = strtok(NULL, ";")) {
            char key[64] = "", val[64] = "";
            if (sscanf(st, " %63[A-Za-z] = %63s", key, val) < 1) continue;
            if (!strcasecmp(key, "Degree")) n = strtol(val, NULL, 10);
            else if (!strcasecmp(key, "Real")) p->complex = 0;
            else if (!strcasecmp(key, "Complex")) p->complex = 1;
            else if (!strcasecmp(key, "Sparse")) sparse = 1;
            else if (!strcasecmp(key, "Dense")) sparse = 0;
            else if (strcasecmp(key, "Monomial") && strcasecmp(key, "Precision") && strcasecmp(key, "Integer") &&
                     strcasecmp(key, "Rational") && strcasecmp(key, "FloatingPoint")) {
                snprintf(msg, MSG, "%s:%ld: header key '%.40s' not read (monomial polynomials only)", file, lx->line, key);
                free(line);
                return 2;
            }
        }
        free(line);
        if (!lx->s[e]) break;
        lx->pos = e + 1;
        lx->line++;
    }
    if (n < 1 || n > 1000000) { snprintf(msg, MSG, "%s:%ld: no Degree (1..10^6) in the header", file, lx->line); return 2; }
    alloc_poly(p, n);
    return read_coefs(lx, p, sparse, -1, 'x', file, msg);
}

/* ---- fiv's coef format -------------------------------------------------------------------- */

typedef struct {
    fmpq *re, *im;
    long n, cap;
    int complex, header;
} coefs_t;

static int push_coef(coefs_t *c, const char *re, const char *im)
{
    if (c->n == c->cap) {
        long cap = c->cap ? 2 * c->cap : 64;
        fmpq *r = _fmpq_vec_init(cap), *i = _fmpq_vec_init(cap);
        for (long k = 0; k < c->n; k++) {
            fmpq_swap(r + k, c->re + k);
            fmpq_swap(i + k, c->im + k);
        }
        if (c->cap) { _fmpq_vec_clear(c->re, c->cap); _fmpq_vec_clear(c->im, c->cap); }
        c->re = r;
        c->im = i;
        c->cap = cap;
    }
    if (!dc_parse_exact(c->re + c->n, re)) return 0;
    if (im && !dc_parse_exact(c->im + c->n, im)) return 0;
    c->complex |= im != NULL;
    c->n++;
    return 1;
}

/* A '#' line: the scaled variable and fiv poly's precision statement are read, the rest skipped. */
static int coef_comment(dc_poly_t *p, const char *line, long lineno, const char *file, char *msg)
{
    const char *v = strstr(line, "variable:"), *pr = strstr(line, "precision:");
    if (v) {
        const char *e = strstr(v, "2^");
        char *end;
        long m = e ? strtol(e + 2, &end, 10) : 0;
        if (!e || end == e + 2) { snprintf(msg, MSG, "%s:%ld: variable line without 2^M", file, lineno); return 2; }
        p->scale_exp = m;
    }
    if (pr) {
        long bits = strtol(pr + 10, NULL, 10);
        if (!strstr(pr, "faithful") || bits < 2) {
            snprintf(msg, MSG, "%s:%ld: the coefficients are neither exact nor faithful to a stated precision", file, lineno);
            return 2;
        }
        p->faithful_bits = bits;
    }
    return 0;
}

static int coef_line(coefs_t *c, char *line)
{
    char *f1, *f2, *f3, *save;
    if (c->header) {
        char *comma = strchr(line, ',');
        if (!comma) return 0;
        *comma = 0;
        f1 = strtok_r(line, " \t\r", &save);
        f3 = strtok_r(NULL, " \t\r", &save);
        f2 = strtok_r(comma + 1, " \t\r", &save);
        return f1 && f2 && !f3 && !strtok_r(NULL, " \t\r", &save) && push_coef(c, f1, f2);
    }
    if (strchr(line, ',')) return 0;
    f1 = strtok_r(line, " \t\r", &save);
    f2 = strtok_r(NULL, " \t\r", &save);
    return f1 && !strtok_r(NULL, " \t\r", &save) && push_coef(c, f1, f2);
}

static int read_coef_format(dc_poly_t *p, char *s, const char *file, char *msg)
{
    coefs_t c = {0};
    long lineno = 0;
    int rc = 0;
    for (char *line = s, *next; line && !rc; line = next) {
        next = strchr(line, '\n');
        if (next) *next++ = 0;
        lineno++;
        while (isspace((unsigned char)*line)) line++;
        if (!*line) continue;
        if (*line == '#') { rc = coef_comment(p, line, lineno, file, msg); continue; }
        char low[16];
        if (!c.n && !c.header && sscanf(line, " %3[reREiImM] , %3[reREiImM]", low, low + 8) == 2 &&
            !strcasecmp(low, "re") && !strcasecmp(low + 8, "im")) { c.header = 1; continue; }
        char *copy = strdup(line);
        if (!copy || !coef_line(&c, line)) {
            snprintf(msg, MSG, "%s:%ld: expected a coefficient (re, re im%s), found '%.40s'", file, lineno,
                     c.header ? ", re,im" : "", copy ? copy : "?");
            rc = 2;
        }
        free(copy);
    }
    if (!rc && c.n < 2) { snprintf(msg, MSG, "%s:%ld: fewer than two coefficients", file, lineno); rc = 2; }
    if (!rc) {
        alloc_poly(p, c.n - 1);
        p->complex = c.complex;
        for (long k = 0; k < c.n; k++) {
            fmpq_swap(p->re + k, c.re + k);
            fmpq_swap(p->im + k, c.im + k);
        }
    }
    if (c.cap) { _fmpq_vec_clear(c.re, c.cap); _fmpq_vec_clear(c.im, c.cap); }
    return rc;
}

/* ---- the polynomial ----------------------------------------------------------------------- */

/* q(t), t = s / 2^M, to p(s): coefficient j divided by 2^(M j); leading zeros dropped. */
static int finish_poly(dc_poly_t *p, const char *file, char *msg)
{
    for (long j = 0; j <= p->degree && p->scale_exp; j++) {
        long sh = p->scale_exp * j;
        if (sh >= 0) { fmpq_div_2exp(p->re + j, p->re + j, (ulong)sh); fmpq_div_2exp(p->im + j, p->im + j, (ulong)sh); }
        else { fmpq_mul_2exp(p->re + j, p->re + j, (ulong)-sh); fmpq_mul_2exp(p->im + j, p->im + j, (ulong)-sh); }
    }
    while (p->degree > 0 && fmpq_is_zero(p->re + p->degree) && fmpq_is_zero(p->im + p->degree)) p->degree--;
    if (p->degree < 1) { snprintf(msg, MSG, "%s:0: the polynomial is constant (or zero)", file); return 2; }
    return 0;
}

int dc_read_poly(dc_poly_t *p, const char *file, char *msg)
{
    memset(p, 0, sizeof *p);
    p->degree = -1;
    char *s = slurp(file, msg);
    if (!s) return 2;
    lexer_t *lx = calloc(1, sizeof *lx);
    if (!lx) { free(s); snprintf(msg, MSG, "%s:0: out of memory", file); return 2; }
    lx->s = s;
    lx->line = 1;
    int rc;
    /* the first line that is not blank or a comment decides the form */
    if (!next_tok(lx)) { snprintf(msg, MSG, "%s:%ld: no coefficients", file, lx->line); rc = 2; }
    else {
        size_t b = lx->pos - strlen(lx->tok), e = lx->pos;
        while (b > 0 && s[b - 1] != '\n') b--;
        while (s[e] && s[e] != '\n') e++;
        int keys = memchr(s + b, ';', e - b) != NULL;
        int code = strlen(lx->tok) == 3 && isalpha((unsigned char)lx->tok[0]) && isalpha((unsigned char)lx->tok[2]);
        if (keys) {
            lx->pos = b;
            lx->line = lx->tokline;
            rc = read_pol_keys(p, lx, file, msg);
        } else if (code) rc = read_pol_legacy(p, lx, file, msg);
        else rc = read_coef_format(p, s, file, msg);
    }
    free(lx);
    free(s);
    if (!rc) rc = finish_poly(p, file, msg);
    return rc;
}

void dc_poly_clear(dc_poly_t *p)
{
    if (p->alloc) {
        _fmpq_vec_clear(p->re, p->alloc);
        _fmpq_vec_clear(p->im, p->alloc);
    }
    p->alloc = 0;
}

/* ---- fiv roots CSV ------------------------------------------------------------------------ */

enum { COL_RE, COL_IM, COL_RADIUS, COL_STATUS, COL_CLUSTER, COL_COUNT };

/* Splits line at commas into f (at most max fields); the field count. */
static int split_csv(char *line, char **f, int max)
{
    int n = 0;
    for (char *c = line; n < max;) {
        f[n++] = c;
        c = strchr(c, ',');
        if (!c) break;
        *c++ = 0;
    }
    for (int k = 0; k < n; k++) {
        char *e = f[k] + strlen(f[k]);
        while (e > f[k] && isspace((unsigned char)e[-1])) *--e = 0;
        while (isspace((unsigned char)*f[k])) f[k]++;
    }
    return n;
}

static int table_header(int *col, char *line, const char *file, long lineno, char *msg)
{
    static const char *names[COL_COUNT] = {"re", "im", "radius", "status", "cluster_size"};
    char *f[64];
    int n = split_csv(line, f, 64);
    for (int c = 0; c < COL_COUNT; c++) {
        col[c] = -1;
        for (int k = 0; k < n; k++)
            if (!strcmp(f[k], names[c])) col[c] = k;
        if (col[c] < 0) {
            snprintf(msg, MSG, "%s:%ld: the header names no column '%s' (a fiv roots CSV is expected)", file, lineno, names[c]);
            return 2;
        }
    }
    return 0;
}

static int table_row(dc_table_t *t, char *line, const int *col, const char *file, long lineno, char *msg)
{
    char *f[64];
    int n = split_csv(line, f, 64);
    for (int c = 0; c < COL_COUNT; c++)
        if (col[c] >= n) { snprintf(msg, MSG, "%s:%ld: %d fields, fewer than the header's", file, lineno, n); return 2; }
    const char *status = f[col[COL_STATUS]];
    if (!strcmp(status, "uncertified")) { t->uncertified++; return 0; }
    if (strcmp(status, "ok") && strcmp(status, "cluster")) {
        snprintf(msg, MSG, "%s:%ld: status '%.40s' (ok, cluster or uncertified expected)", file, lineno, status);
        return 2;
    }
    dc_row_t *r = t->rows + t->count;
    fmpq_init(r->re);
    fmpq_init(r->im);
    fmpq_init(r->radius);
    t->count++;
    r->line = lineno;
    r->cluster = status[0] == 'c';
    char *end;
    r->cluster_size = strtol(f[col[COL_CLUSTER]], &end, 10);
    const char *bad = !dc_parse_exact(r->re, f[col[COL_RE]]) ? "re" : !dc_parse_exact(r->im, f[col[COL_IM]]) ? "im"
                      : !dc_parse_exact(r->radius, f[col[COL_RADIUS]]) || fmpq_sgn(r->radius) < 0 ? "radius"
                      : *end || r->cluster_size < 1 || (!r->cluster && r->cluster_size != 1) ? "cluster_size" : NULL;
    if (bad) { snprintf(msg, MSG, "%s:%ld: %s is not a number as fiv prints it", file, lineno, bad); return 2; }
    size_t len = strlen(f[col[COL_RE]]) + strlen(f[col[COL_IM]]) + strlen(f[col[COL_RADIUS]]) + 3;
    r->text = malloc(len);
    if (!r->text) { snprintf(msg, MSG, "%s:%ld: out of memory", file, lineno); return 2; }
    snprintf(r->text, len, "%s,%s,%s", f[col[COL_RE]], f[col[COL_IM]], f[col[COL_RADIUS]]);
    return 0;
}

int dc_read_table(dc_table_t *t, const char *file, char *msg)
{
    memset(t, 0, sizeof *t);
    char *s = slurp(file, msg);
    if (!s) return 2;
    long lines = 1;
    for (char *c = s; *c; c++) lines += *c == '\n';
    t->rows = calloc((size_t)lines, sizeof *t->rows);
    if (!t->rows) { free(s); snprintf(msg, MSG, "%s:0: out of memory", file); return 2; }
    int col[COL_COUNT], have_header = 0, rc = 0;
    long lineno = 0;
    for (char *line = s, *next; line && !rc; line = next) {
        next = strchr(line, '\n');
        if (next) *next++ = 0;
        lineno++;
        char *c = line;
        while (isspace((unsigned char)*c)) c++;
        if (!*c || *c == '#') continue;
        if (!have_header) { rc = table_header(col, line, file, lineno, msg); have_header = 1; }
        else rc = table_row(t, line, col, file, lineno, msg);
    }
    if (!rc && !have_header) { snprintf(msg, MSG, "%s:%ld: no header line (a fiv roots CSV is expected)", file, lineno); rc = 2; }
    free(s);
    return rc;
}

void dc_table_clear(dc_table_t *t)
{
    for (long k = 0; k < t->count; k++) {
        fmpq_clear(t->rows[k].re);
        fmpq_clear(t->rows[k].im);
        fmpq_clear(t->rows[k].radius);
        free(t->rows[k].text);
    }
    free(t->rows);
    t->rows = NULL;
}
