/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The modal table (CSV), the selection of modes and the contact parameters of model.h.
 *
 * Every parse error is one line "NAME:LINE:COL: problem", LINE and COL 1-based, COL the number of
 * the comma-separated field (not a character position: the fields are what a user edits).
 * Problems about one field start "column NAME:" so the message names the column too;
 * problems about a whole line (NUL byte, length, field count, empty table) use COL 1 or the first
 * missing/extra field. */
#include "fiv/model.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fiv/params.h"
#include "textfile.h"

#define LINE_MAX_CHARS 4096                  /* longer lines are refused, not silently cut */
#define FILE_MAX_BYTES (16u * 1024u * 1024u) /* a modal table is a few kB; this is a typo guard */
#define NO_FIELD SIZE_MAX

enum { COL_SUBSYSTEM, COL_MODE, COL_FREQ, COL_A11, COL_A12, COL_A22, COL_ZETA, NCOLS };
static const char *const col_names[NCOLS] = {"subsystem", "mode", "freq_hz", "a11",
                                             "a12",       "a22",  "zeta"};

typedef struct {
    const char *name;  /* file name for messages */
    fiv_err_t *err;
    size_t line;       /* number of the line being read, 1-based */
    size_t header_line; /* 0 until the header has been read */
    size_t nfields;    /* fields in the header, hence in every data row */
    int *kind;         /* per header field: a COL_* id, or -1 for an ignored column */
    size_t pos[NCOLS]; /* field index of each known column, or NO_FIELD */
    fiv_mode_t *modes;
    size_t *lines;     /* line of each mode, for the duplicate message */
    size_t n, cap;
} parser_t;

/* ---------------------------------------------------------------------------------------------
 * Messages: one line each, so text from the input is shown through `shown` (at most max bytes,
 * then "...", non-printing bytes as '?') and file names through `shown_name` (control bytes as
 * '?', the rest kept: a name may be UTF-8). */

#define SHOWN_MAX 104 /* room for shown(..., 100) */

static const char *shown(char out[SHOWN_MAX], const char *text, size_t max)
{
    size_t n = 0;
    for (; text[n] && n < max && n + 4 < SHOWN_MAX; n++)
        out[n] = isprint((unsigned char)text[n]) ? text[n] : '?';
    out[n] = '\0';
    if (text[n]) strcpy(out + n, "...");
    return out;
}

static const char *shown_name(char out[256], const char *name)
{
    size_t n = 0;
    for (; name[n] && n < 255; n++) {
        unsigned char c = (unsigned char)name[n];
        out[n] = c < 0x20 || c == 0x7f ? '?' : name[n];
    }
    out[n] = '\0';
    return out;
}

static int perr(const parser_t *p, size_t col, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static int perr(const parser_t *p, size_t col, const char *fmt, ...)
{
    char what[sizeof p->err->msg], name[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return fiv_err_set(p->err, FIV_EINPUT, "%s:%zu:%zu: %s", shown_name(name, p->name),
                       p->line ? p->line : 1, col, what);
}

static int nomem(const parser_t *p)
{
    char name[256];
    return fiv_err_set(p->err, FIV_ENOMEM, "%s: out of memory reading the modal table",
                       shown_name(name, p->name));
}

/* ---------------------------------------------------------------------------------------------
 * Fields */

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

static char *trim(char *s)
{
    while (is_blank(*s)) s++;
    char *e = s + strlen(s);
    while (e > s && is_blank(e[-1])) *--e = '\0';
    return s;
}

static size_t count_fields(const char *s)
{
    size_t n = 1;
    for (; *s; s++) n += (*s == ',');
    return n;
}

/* Cuts the next comma-separated field out of *cur (in place) and returns it trimmed;
 * *cur becomes NULL after the last field. */
static char *next_field(char **cur)
{
    char *s = *cur, *comma = strchr(s, ',');
    if (comma) {
        *comma = '\0';
        *cur = comma + 1;
    } else {
        *cur = NULL;
    }
    return trim(s);
}

static int is_inf_word(const char *s)
{
    if (*s == '+' || *s == '-') s++;
    return strcasecmp(s, "inf") == 0 || strcasecmp(s, "infinity") == 0;
}

/* ---------------------------------------------------------------------------------------------
 * Header */

/* Column names in any case: "Subsystem" can only mean subsystem. */
static int column_id(const char *name)
{
    for (int k = 0; k < NCOLS; k++)
        if (strcasecmp(name, col_names[k]) == 0) return k;
    return -1;
}

static int check_names(const parser_t *p, char **names, size_t nf)
{
    char q[SHOWN_MAX];
    for (size_t i = 0; i < nf; i++) {
        if (names[i][0] == '\0') return perr(p, i + 1, "header: column %zu has no name", i + 1);
        for (size_t j = 0; j < i; j++)
            if (strcasecmp(names[i], names[j]) == 0)
                return perr(p, i + 1, "header: duplicate column '%s' (also column %zu)",
                            shown(q, names[i], 40), j + 1);
    }
    return FIV_OK;
}

/* split: what splits the header line when it is not commas ("';'", "tabs"), or NULL. */
static int check_required(const parser_t *p, const char *split)
{
    char missing[256] = "";
    for (int k = 0; k < COL_ZETA; k++) /* zeta is the only optional column */
        if (p->pos[k] == NO_FIELD) {
            if (missing[0]) strcat(missing, ", ");
            strcat(missing, col_names[k]);
        }
    if (!missing[0]) return FIV_OK;
    if (split)
        return perr(p, 1,
                    "header: missing required column(s) %s: the header is split by %s, and the columns of a modal "
                    "table are split by commas%s",
                    missing, split,
                    split[0] == '\'' ? " (a spreadsheet's CSV export in a decimal-comma locale uses ';': export "
                                       "with ',' separators and '.' decimals)" : "");
    return perr(p, 1,
                "header: missing required column(s) %s (the first line that is not a comment "
                "must name the columns subsystem, mode, freq_hz, a11, a12, a22)",
                missing);
}

static int parse_header(parser_t *p, char *buf)
{
    size_t nf = count_fields(buf);
    char **names = malloc(nf * sizeof *names);
    p->kind = malloc(nf * sizeof *p->kind);
    if (!names || !p->kind) {
        free(names);
        return nomem(p);
    }
    p->nfields = nf;
    p->header_line = p->line;
    const char *split = strchr(buf, ';') ? "';'" : strchr(buf, '\t') ? "tabs" : NULL; /* before the cuts */
    char *cur = buf;
    for (size_t i = 0; i < nf; i++) names[i] = next_field(&cur);
    for (size_t i = 0; i < nf; i++) {
        p->kind[i] = column_id(names[i]);
        if (p->kind[i] >= 0) p->pos[p->kind[i]] = i;
    }
    /* Missing columns first: a data line taken for the header is the likelier mistake. */
    int rc = check_required(p, split);
    if (rc == FIV_OK) rc = check_names(p, names, nf);
    free(names);
    return rc;
}

/* ---------------------------------------------------------------------------------------------
 * Data rows */

static int parse_number(const parser_t *p, fiv_num_t *x, const char *text, size_t i, int k)
{
    fiv_err_t e;
    if (is_inf_word(text))
        return perr(p, i + 1, "column %s: '%s' is not allowed (values must be finite)",
                    col_names[k], text);
    if (fiv_num_parse(x, text, &e) != FIV_OK)
        return perr(p, i + 1, "column %s: %s", col_names[k], e.msg);
    return FIV_OK;
}

/* Letters, digits and '_', starting with a letter and not ending with a digit: its modes' names
 * ("pad" and 3: "pad3") then read back as one subsystem and one number. */
static int subsystem_name_ok(const char *text)
{
    size_t len = strlen(text);
    if (len == 0 || len > FIV_SUBSYSTEM_NAME_MAX || !isalpha((unsigned char)text[0]) ||
        isdigit((unsigned char)text[len - 1]))
        return 0;
    for (size_t i = 0; i < len; i++)
        if (!isalnum((unsigned char)text[i]) && text[i] != '_') return 0;
    return 1;
}

static int parse_subsystem(const parser_t *p, fiv_mode_t *m, const char *text, size_t i)
{
    char q[SHOWN_MAX];
    if (!subsystem_name_ok(text))
        return perr(p, i + 1,
                    "column subsystem: '%s' is not a subsystem name (pin, disc, or any name of letters, digits and "
                    "'_' up to %d characters, starting with a letter and not ending with a digit)",
                    shown(q, text, 40), FIV_SUBSYSTEM_NAME_MAX);
    /* in lower case: "Pin" can only mean pin, and the modes' names are spelled lower-case */
    size_t k = 0;
    for (; text[k]; k++) m->subsystem[k] = (char)tolower((unsigned char)text[k]);
    m->subsystem[k] = '\0';
    m->sub = !strcmp(m->subsystem, "pin") ? FIV_PIN : !strcmp(m->subsystem, "disc") ? FIV_DISC : FIV_OTHER;
    return FIV_OK;
}

static int parse_mode_number(const parser_t *p, fiv_mode_t *m, const char *text, size_t i)
{
    /* Digits only: strtol alone would take signs, blanks and "12abc". */
    size_t len = strlen(text);
    int ok = len > 0 && strspn(text, "0123456789") == len;
    long v = 0;
    if (ok) {
        errno = 0;
        v = strtol(text, NULL, 10);
        ok = errno == 0 && v >= 1 && v <= INT_MAX;
    }
    char q[SHOWN_MAX];
    if (!ok)
        return perr(p, i + 1, "column mode: '%s' is not a positive integer mode number",
                    shown(q, text, 40));
    m->number = (int)v;
    return FIV_OK;
}

static int parse_cell(const parser_t *p, fiv_mode_t *m, int k, const char *text, size_t i)
{
    int rc;
    switch (k) {
    case COL_SUBSYSTEM: return parse_subsystem(p, m, text, i);
    case COL_MODE: return parse_mode_number(p, m, text, i);
    case COL_FREQ:
        rc = parse_number(p, &m->f_hz, text, i, k);
        if (rc == FIV_OK && !(m->f_hz.d > 0))
            return perr(p, i + 1, "column freq_hz: frequency must be positive, got '%s'", text);
        return rc;
    case COL_A11: return parse_number(p, &m->a11, text, i, k);
    case COL_A12: return parse_number(p, &m->a12, text, i, k);
    case COL_A22: return parse_number(p, &m->a22, text, i, k);
    case COL_ZETA:
        if (text[0] == '\0') return FIV_OK; /* empty: the mode takes the uniform zeta */
        rc = parse_number(p, &m->zeta, text, i, k);
        if (rc == FIV_OK && !(m->zeta.d >= 0))
            return perr(p, i + 1, "column zeta: damping factor must be >= 0, got '%s'", text);
        m->has_zeta = rc == FIV_OK;
        return rc;
    default: return FIV_OK;
    }
}

static int push_mode(parser_t *p, const fiv_mode_t *m)
{
    if (p->n == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 16;
        if (cap > SIZE_MAX / sizeof *p->modes) return nomem(p);
        fiv_mode_t *modes = realloc(p->modes, cap * sizeof *modes);
        if (!modes) return nomem(p);
        p->modes = modes;
        size_t *lines = realloc(p->lines, cap * sizeof *lines);
        if (!lines) return nomem(p);
        p->lines = lines;
        p->cap = cap;
    }
    p->modes[p->n] = *m;
    p->modes[p->n].line = p->line;
    p->lines[p->n] = p->line;
    p->n++;
    return FIV_OK;
}

static int parse_row(parser_t *p, char *buf)
{
    size_t nf = count_fields(buf);
    if (nf != p->nfields)
        return perr(p, (nf < p->nfields ? nf : p->nfields) + 1,
                    "%s fields: expected %zu as in the header (line %zu), found %zu",
                    nf < p->nfields ? "too few" : "too many", p->nfields, p->header_line, nf);
    fiv_mode_t m;
    memset(&m, 0, sizeof m);
    fiv_num_parse(&m.zeta, "0", NULL); /* a placeholder until fiv_model_init resolves it */
    char *cur = buf;
    for (size_t i = 0; i < nf; i++) {
        const char *text = next_field(&cur);
        int rc = p->kind[i] >= 0 ? parse_cell(p, &m, p->kind[i], text, i) : FIV_OK;
        if (rc) return rc;
    }
    snprintf(m.name, sizeof m.name, "%s%d", m.subsystem, m.number);
    return push_mode(p, &m);
}

/* ---------------------------------------------------------------------------------------------
 * Lines and the whole table */

static int parse_line(parser_t *p, const char *s, size_t n)
{
    const char *nul = memchr(s, '\0', n);
    if (nul) {
        size_t field = 1;
        for (const char *q = s; q < nul; q++) field += (*q == ',');
        return perr(p, field, "NUL byte in the text (is this a binary file?)");
    }
    if (n > LINE_MAX_CHARS)
        return perr(p, 1, "line longer than %d characters", LINE_MAX_CHARS);
    char buf[LINE_MAX_CHARS + 1];
    memcpy(buf, s, n);
    buf[n] = '\0';
    char *t = trim(buf);
    if (t[0] == '\0' || t[0] == '#') return FIV_OK; /* blank or comment */
    return p->header_line ? parse_row(p, buf) : parse_header(p, buf);
}

static int parse_lines(parser_t *p, const char *text, size_t len)
{
    size_t off = 0;
    while (off < len) {
        const char *s = text + off;
        const char *nl = memchr(s, '\n', len - off);
        size_t n = nl ? (size_t)(nl - s) : len - off;
        off += n + (nl != NULL);
        p->line++;
        if (n > 0 && s[n - 1] == '\r') n--; /* CRLF */
        int rc = parse_line(p, s, n);
        if (rc) return rc;
    }
    return FIV_OK;
}

typedef struct {
    const char *name; /* the mode's name: subsystem and number */
    size_t line;
} mode_key_t;

static int cmp_key(const void *a, const void *b)
{
    const mode_key_t *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    if (c) return c;
    return (x->line > y->line) - (x->line < y->line);
}

/* Sorting finds duplicates in n log n; of all repeated modes the one repeated first in the file
 * is reported, with the line of its first occurrence. */
static int check_duplicates(parser_t *p)
{
    mode_key_t *k = malloc(p->n * sizeof *k);
    if (!k) return nomem(p);
    for (size_t i = 0; i < p->n; i++) k[i] = (mode_key_t){p->modes[i].name, p->lines[i]};
    qsort(k, p->n, sizeof *k, cmp_key);
    size_t dup = NO_FIELD, first = 0, group = 0;
    for (size_t i = 1; i < p->n; i++) {
        if (strcmp(k[i].name, k[group].name)) {
            group = i;
        } else if (i == group + 1 && (dup == NO_FIELD || k[i].line < k[dup].line)) {
            dup = i;
            first = group;
        }
    }
    int rc = FIV_OK;
    if (dup != NO_FIELD) {
        p->line = k[dup].line;
        rc = perr(p, p->pos[COL_MODE] + 1, "column mode: duplicate mode %s (first at line %zu)", k[dup].name,
                  k[first].line);
    }
    free(k);
    return rc;
}

static int finish(parser_t *p)
{
    if (!p->header_line) return perr(p, 1, "empty table: no header line and no modes");
    if (p->n == 0)
        return perr(p, 1, "empty table: no mode after the header (line %zu)", p->header_line);
    return check_duplicates(p);
}

int fiv_table_parse(fiv_table_t *t, const char *text, size_t len, const char *name, fiv_err_t *err)
{
    parser_t p;
    memset(&p, 0, sizeof p);
    p.name = name;
    p.err = err;
    for (int k = 0; k < NCOLS; k++) p.pos[k] = NO_FIELD;
    t->modes = NULL;
    t->n = 0;
    size_t skip;
    char why[160];
    int rc = fiv_text_bom(text, len, &skip, why, sizeof why);
    if (rc) rc = perr(&p, 1, "%s", why);
    else rc = parse_lines(&p, text + skip, len - skip);
    if (rc == FIV_OK) rc = finish(&p);
    free(p.kind);
    free(p.lines);
    if (rc) {
        free(p.modes);
        return rc;
    }
    t->modes = p.modes;
    t->n = p.n;
    return FIV_OK;
}

/* ---------------------------------------------------------------------------------------------
 * Files */

int fiv_table_read(fiv_table_t *t, const char *path, fiv_err_t *err)
{
    t->modes = NULL;
    t->n = 0;
    fiv_text_t text;
    char why[300], name[256];
    int rc = fiv_text_read(&text, path, FILE_MAX_BYTES, why, sizeof why);
    if (rc) return fiv_err_set(err, rc, "%s: %s%s", shown_name(name, text.name), why,
                               strncmp(why, "larger", 6) ? "" : " (a modal table is a few kB)");
    rc = fiv_table_parse(t, text.buf, text.len, text.name, err);
    fiv_text_free(&text);
    return rc;
}

int fiv_table_default(fiv_table_t *t, fiv_err_t *err)
{
    return fiv_table_parse(t, fiv_table1_csv, strlen(fiv_table1_csv), fiv_table1_name, err);
}

void fiv_table_clear(fiv_table_t *t)
{
    free(t->modes);
    t->modes = NULL;
    t->n = 0;
}

int fiv_table_copy(fiv_table_t *dst, const fiv_table_t *src)
{
    dst->modes = NULL;
    dst->n = 0;
    if (src->n == 0) return FIV_OK;
    dst->modes = malloc(src->n * sizeof *dst->modes);
    if (!dst->modes) return FIV_ENOMEM;
    memcpy(dst->modes, src->modes, src->n * sizeof *dst->modes);
    dst->n = src->n;
    return FIV_OK;
}

/* ---------------------------------------------------------------------------------------------
 * Selection (out must not be in: out is overwritten before in is read) */

/* "pin1,disc1,..." into buf, cut with "..." when it does not fit a one-line message. */
static void known_names(char *buf, size_t size, const fiv_table_t *t)
{
    size_t used = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < t->n; i++) {
        size_t need = strlen(t->modes[i].name) + (i > 0);
        if (used + need + 4 >= size) {
            strcat(buf, ",...");
            return;
        }
        if (i > 0) strcat(buf, ",");
        strcat(buf, t->modes[i].name);
        used += need;
    }
}

static int mark_one(unsigned char *keep, const fiv_table_t *in, const char *name, fiv_err_t *err)
{
    for (size_t i = 0; i < in->n; i++) {
        if (strcasecmp(name, in->modes[i].name) != 0) continue;
        if (keep[i]) return fiv_err_set(err, FIV_EINPUT, "--modes: mode '%s' listed twice", name);
        keep[i] = 1;
        return FIV_OK;
    }
    char known[300], q[SHOWN_MAX];
    known_names(known, sizeof known, in);
    return fiv_err_set(err, FIV_EINPUT, "--modes: unknown mode '%s' (known: %s)",
                       shown(q, name, 40), known);
}

static int mark_listed(unsigned char *keep, const fiv_table_t *in, const char *list, fiv_err_t *err)
{
    size_t len = strlen(list);
    char *copy = malloc(len + 1);
    if (!copy) return fiv_err_set(err, FIV_ENOMEM, "--modes: out of memory");
    memcpy(copy, list, len + 1);
    int rc = FIV_OK;
    char q[SHOWN_MAX];
    for (char *cur = copy; cur && rc == FIV_OK;) {
        const char *name = next_field(&cur);
        if (name[0] == '\0')
            rc = fiv_err_set(err, FIV_EINPUT, "--modes: empty name in the list '%s'",
                             shown(q, list, 100));
        else
            rc = mark_one(keep, in, name, err);
    }
    free(copy);
    return rc;
}

typedef struct {
    double f;
    size_t i;
} freq_key_t;

/* Ties keep table order: the index breaks them, which makes qsort stable here. */
static int cmp_freq(const void *a, const void *b)
{
    const freq_key_t *x = a, *y = b;
    if (x->f != y->f) return x->f < y->f ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

static int gather_sorted(fiv_table_t *out, const fiv_table_t *in, const unsigned char *keep,
                         size_t n, fiv_err_t *err)
{
    freq_key_t *k = malloc(n * sizeof *k);
    out->modes = malloc(n * sizeof *out->modes);
    if (!k || !out->modes) {
        free(k);
        fiv_table_clear(out);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory selecting modes");
    }
    size_t j = 0;
    for (size_t i = 0; i < in->n; i++)
        if (keep[i]) k[j++] = (freq_key_t){in->modes[i].f_hz.d, i};
    qsort(k, n, sizeof *k, cmp_freq);
    for (j = 0; j < n; j++) out->modes[j] = in->modes[k[j].i];
    out->n = n;
    free(k);
    return FIV_OK;
}

int fiv_table_select(fiv_table_t *out, const fiv_table_t *in, const char *list, double fmin,
                     double fmax, fiv_err_t *err)
{
    out->modes = NULL;
    out->n = 0;
    if (in->n == 0) return fiv_err_set(err, FIV_EINPUT, "no mode left after selection (empty table)");
    unsigned char *keep = calloc(in->n, 1);
    if (!keep) return fiv_err_set(err, FIV_ENOMEM, "out of memory selecting modes");
    int listed = list && list[0];
    int rc = listed ? mark_listed(keep, in, list, err) : FIV_OK;
    size_t n = 0;
    for (size_t i = 0; i < in->n && rc == FIV_OK; i++) {
        double f = in->modes[i].f_hz.d;
        keep[i] = (keep[i] || !listed) && f >= fmin && f <= fmax;
        n += keep[i];
    }
    char q[SHOWN_MAX];
    if (rc == FIV_OK && n == 0)
        rc = fiv_err_set(err, FIV_EINPUT,
                         "no mode left after selection (--modes '%s', band %g..%g Hz)",
                         listed ? shown(q, list, 100) : "all", fmin, fmax);
    if (rc == FIV_OK) rc = gather_sorted(out, in, keep, n, err);
    free(keep);
    return rc;
}

/* ---------------------------------------------------------------------------------------------
 * Contact parameters and the model */

void fiv_contact_default(fiv_contact_t *c)
{
    /* The table's literal texts (params.h): cannot fail, and keep the exact decimals for the
     * multiprecision code. */
    memset(c, 0, sizeof *c);
    for (size_t k = 0; k < fiv_param_count; k++) {
        fiv_num_t *x = fiv_param_num(&fiv_param_table[k], c);
        if (x) fiv_num_parse_or_inf(x, fiv_param_table[k].default_text, NULL);
    }
}

static int check_contact(const fiv_contact_t *c, fiv_err_t *err)
{
    for (size_t k = 0; k < fiv_param_count; k++) {
        const fiv_num_t *x = fiv_param_num_const(&fiv_param_table[k], c);
        int rc = x ? fiv_param_check(&fiv_param_table[k], x, err) : FIV_OK;
        if (rc) return rc;
    }
    return FIV_OK;
}

int fiv_model_init(fiv_model_t *m, const fiv_table_t *t, const fiv_contact_t *c, fiv_err_t *err)
{
    m->table.modes = NULL;
    m->table.n = 0;
    int rc = check_contact(c, err);
    if (rc) return rc;
    if (t->n == 0) return fiv_err_set(err, FIV_EINPUT, "the model has no mode");
    if (t->n > FIV_MODES_MAX)
        return fiv_err_set(err, FIV_EINPUT, "%zu modes selected; at most %d (select fewer with --modes, --fmin, --fmax)",
                           t->n, FIV_MODES_MAX);
    if (fiv_table_copy(&m->table, t) != FIV_OK)
        return fiv_err_set(err, FIV_ENOMEM, "out of memory building the model");
    m->c = *c;
    m->reduced_poles = 0;
    for (size_t i = 0; i < m->table.n; i++)
        if (!m->table.modes[i].has_zeta) m->table.modes[i].zeta = c->zeta;
    return FIV_OK;
}

void fiv_model_clear(fiv_model_t *m) { fiv_table_clear(&m->table); }

const char *fiv_func_name(fiv_func_t f)
{
    switch (f) {
    case FIV_FUNC_D: return "D";
    case FIV_FUNC_E1: return "E1";
    case FIV_FUNC_E2: return "E2";
    }
    return "?";
}

int fiv_func_parse(fiv_func_t *f, const char *text, fiv_err_t *err)
{
    static const fiv_func_t all[] = {FIV_FUNC_D, FIV_FUNC_E1, FIV_FUNC_E2};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (strcasecmp(text, fiv_func_name(all[i])) == 0) {
            *f = all[i];
            return FIV_OK;
        }
    char q[SHOWN_MAX];
    return fiv_err_set(err, FIV_EINPUT, "--function: unknown '%s' (expected D, E1 or E2)",
                       shown(q, text, 40));
}

/* ---------------------------------------------------------------------------------------------
 * Physical plausibility */

/* Half a unit in the last digit of a decimal such as "-14.37", "0.00", "1.5e-3" (0.005, 0.005, 5e-5). */
static double half_unit(const char *text)
{
    const char *dot = strchr(text, '.'), *e = strpbrk(text, "eE");
    long after = 0;
    if (dot) for (const char *c = dot + 1; c < (e ? e : text + strlen(text)) && isdigit((unsigned char)*c); c++) after++;
    long exp10 = e ? strtol(e + 1, NULL, 10) : 0;
    return 0.5 * pow(10.0, (double)(exp10 - after));
}

int fiv_mode_impossible(const fiv_mode_t *m, char *why, size_t size)
{
    double a11 = m->a11.d, a12 = m->a12.d, a22 = m->a22.d;
    double h11 = half_unit(m->a11.text), h12 = half_unit(m->a12.text), h22 = half_unit(m->a22.text);
    if (a11 + h11 < 0 || a22 + h22 < 0) {
        int first = a11 + h11 < 0;
        snprintf(why, size, "%s = %s < 0 (a diagonal modal product is a square)", first ? "a11" : "a22",
                 first ? m->a11.text : m->a22.text);
        return 1;
    }
    double low12 = fabs(a12) - h12; /* the smallest |a12| and largest a11 a22 the printed digits allow */
    if (low12 > 0 && low12 * low12 > (a11 + h11) * (a22 + h22)) {
        snprintf(why, size, "a12^2 = %.4g > a11 a22 = %.4g beyond the rounding of the printed digits "
                            "(the modal products must make a positive semidefinite matrix)",
                 a12 * a12, a11 * a22);
        return 1;
    }
    return 0;
}
