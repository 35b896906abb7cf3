/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of model.h: the modal CSV parser, its error messages, mode selection and model building.
 * Error messages have the form "NAME:LINE:COL: problem" (COL = 1-based field number). */
#include "fiv/model.h"
#include "testutil.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define HDR "subsystem,mode,freq_hz,a11,a12,a22\n"

/* ---------------------------------------------------------------------------------------------
 * Helpers */

static int parse(fiv_table_t *t, const char *text, fiv_err_t *err)
{
    return fiv_table_parse(t, text, strlen(text), "bad.csv", err);
}

static int same_mode(const fiv_mode_t *a, const fiv_mode_t *b)
{
    return a->sub == b->sub && a->number == b->number && strcmp(a->name, b->name) == 0 &&
           strcmp(a->f_hz.text, b->f_hz.text) == 0 && strcmp(a->a11.text, b->a11.text) == 0 &&
           strcmp(a->a12.text, b->a12.text) == 0 && strcmp(a->a22.text, b->a22.text) == 0 &&
           a->f_hz.d == b->f_hz.d && a->a12.d == b->a12.d;
}

static const fiv_mode_t *find(const fiv_table_t *t, const char *name)
{
    for (size_t i = 0; i < t->n; i++)
        if (strcmp(t->modes[i].name, name) == 0) return &t->modes[i];
    return NULL;
}

/* A growing string for building CSV texts. */
typedef struct {
    char *s;
    size_t n, cap;
} sbuf_t;

static void sb_add(sbuf_t *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sb_add(sbuf_t *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int need = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (b->n + (size_t)need + 1 > b->cap) {
        b->cap = 2 * (b->n + (size_t)need + 1);
        b->s = realloc(b->s, b->cap);
    }
    va_start(ap, fmt);
    vsnprintf(b->s + b->n, b->cap - b->n, fmt, ap);
    va_end(ap);
    b->n += (size_t)need;
}

/* ---------------------------------------------------------------------------------------------
 * The compiled-in Table 1 */

/* Property: the default table is the paper's Table 1: 16 modes, 4 pin and 12 disc, named as
 * --modes spells them, in ascending frequency, with the exact decimals of the file. */
static void test_default_table(fiv_test_t *T)
{
    fiv_table_t t;
    fiv_err_t err;
    int rc = fiv_table_default(&t, &err);
    FIV_CHECK(T, rc == FIV_OK, "rc %d: %s", rc, err.msg);
    if (rc) return;
    FIV_CHECK(T, t.n == 16, "n = %zu", t.n);
    size_t pins = 0;
    for (size_t i = 0; i < t.n; i++) {
        pins += t.modes[i].sub == FIV_PIN;
        FIV_CHECK(T, !t.modes[i].has_zeta, "%s has zeta", t.modes[i].name);
        if (i) FIV_CHECK(T, t.modes[i - 1].f_hz.d < t.modes[i].f_hz.d, "order at %zu", i);
    }
    FIV_CHECK(T, pins == 4, "pins = %zu", pins);
    const char *names[16] = {"pin1", "disc1", "disc2",  "pin2", "disc3",  "disc4",
                             "pin3", "disc5", "disc6",  "disc7", "disc8", "disc9",
                             "disc10", "pin4", "disc11", "disc12"};
    for (size_t i = 0; i < 16 && i < t.n; i++)
        FIV_CHECK(T, strcmp(t.modes[i].name, names[i]) == 0, "mode %zu is %s", i, t.modes[i].name);
    const fiv_mode_t *p3 = find(&t, "pin3");
    FIV_CHECK(T, p3 && p3->sub == FIV_PIN && p3->number == 3, "pin3");
    if (p3) {
        FIV_CHECK(T, p3->f_hz.d == 2656 && strcmp(p3->f_hz.text, "2656") == 0, "pin3 f %s",
                  p3->f_hz.text);
        FIV_CHECK(T, p3->a12.d == 16.89 && strcmp(p3->a12.text, "16.89") == 0, "pin3 a12");
        FIV_CHECK(T, p3->a11.d == 5.72 && p3->a22.d == 49.85, "pin3 a11 a22");
    }
    const fiv_mode_t *p2 = find(&t, "pin2"), *d12 = find(&t, "disc12");
    FIV_CHECK(T, p2 && p2->a12.d == -14.37 && strcmp(p2->a12.text, "-14.37") == 0, "pin2 a12");
    FIV_CHECK(T, d12 && d12->sub == FIV_DISC && d12->f_hz.d == 12365 && d12->a22.d == 0.90,
              "disc12");
    fiv_table_clear(&t);
    FIV_CHECK(T, t.modes == NULL && t.n == 0, "clear empties");
}

/* Property: CRLF line ends give the same table as LF. */
static void test_crlf(fiv_test_t *T)
{
    fiv_table_t a, b;
    fiv_err_t err;
    fiv_table_default(&a, &err);
    sbuf_t sb = {0};
    for (const char *p = fiv_table1_csv; *p; p++) sb_add(&sb, *p == '\n' ? "\r\n" : "%c", *p);
    int rc = fiv_table_parse(&b, sb.s, sb.n, "crlf.csv", &err);
    FIV_CHECK(T, rc == FIV_OK, "%s", err.msg);
    FIV_CHECK(T, rc || b.n == a.n, "n %zu", b.n);
    for (size_t i = 0; rc == FIV_OK && i < a.n; i++)
        FIV_CHECK(T, same_mode(&a.modes[i], &b.modes[i]), "mode %zu", i);
    free(sb.s);
    fiv_table_clear(&a);
    fiv_table_clear(&b);
}

/* Property: a UTF-8 byte order mark (what spreadsheets write) gives the same table, with the same line
 * numbers; UTF-16 text is refused naming its mark, not as a NUL byte or a missing column. */
static void test_byte_order_mark(fiv_test_t *T)
{
    fiv_table_t a, b;
    fiv_err_t err;
    fiv_table_default(&a, &err);
    sbuf_t sb = {0};
    sb_add(&sb, "\xEF\xBB\xBF%s", fiv_table1_csv);
    int rc = fiv_table_parse(&b, sb.s, sb.n, "bom.csv", &err);
    FIV_CHECK(T, rc == FIV_OK, "UTF-8 byte order mark: %s", err.msg);
    FIV_CHECK(T, rc || b.n == a.n, "n %zu", b.n);
    for (size_t i = 0; rc == FIV_OK && i < a.n; i++)
        FIV_CHECK(T, same_mode(&a.modes[i], &b.modes[i]) && a.modes[i].line == b.modes[i].line, "mode %zu", i);
    if (!rc) fiv_table_clear(&b);
    free(sb.s);
    FIV_CHECK(T, a.n > 0 && a.modes[0].line == 7 && a.modes[a.n - 1].line == 22,
              "Table 1's modes on lines 7..22: %zu..%zu", a.modes[0].line, a.modes[a.n - 1].line);
    fiv_table_clear(&a);
    static const char bom_header[] = "\xEF\xBB\xBF" HDR "pin,1,20,1,2,3\n";
    rc = fiv_table_parse(&b, bom_header, strlen(bom_header), "bom.csv", &err);
    FIV_CHECK(T, rc == FIV_OK && b.n == 1, "a byte order mark before the header: %s", rc ? err.msg : "");
    if (!rc) fiv_table_clear(&b);
    static const char utf16[] = "\xFF\xFEs\0u\0b\0";
    rc = fiv_table_parse(&b, utf16, sizeof utf16 - 1, "u16.csv", &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strstr(err.msg, "u16.csv:1:1: the text is UTF-16 (little-endian)"),
              "UTF-16: '%s'", err.msg);
}

/* Property: rows no mode can have are told apart from rows the printed rounding allows: Table 1 (whose
 * rank-one modes pin3 and pin4 have a12^2 a little above a11 a22 as printed) has none; a11 < 0,
 * a22 < 0 and a12^2 > a11 a22 beyond half a unit of the last digit are each reported. */
static void test_impossible_rows(fiv_test_t *T)
{
    fiv_table_t t;
    fiv_err_t err;
    char why[256];
    fiv_table_default(&t, &err);
    for (size_t i = 0; i < t.n; i++)
        FIV_CHECK(T, !fiv_mode_impossible(&t.modes[i], why, sizeof why), "Table 1 %s: %s", t.modes[i].name, why);
    fiv_table_clear(&t);
    static const struct { const char *row; int bad; const char *says; } rows[] = {
        {"pin,1,20,-0.5,0,1", 1, "a11 = -0.5 < 0"},
        {"pin,1,20,1,0,-2e-3", 1, "a22 = -2e-3 < 0"},
        {"pin,1,20,-0.00,0,1", 0, ""},           /* zero as printed */
        {"pin,1,20,-0.004,0,1", 1, "a11 = -0.004 < 0"}, /* three digits: -0.004 +- 0.0005 */
        {"pin,1,20,1,3,1", 1, "a12^2 = 9 > a11 a22 = 1"},
        {"pin,1,20,1.00,1.02,1.00", 1, "a12^2"}, /* 1.015^2 > 1.005^2 */
        {"pin,1,20,1.00,1.00,1.00", 0, ""},      /* rank one as printed */
        {"pin,1,20,1.00,1.005,1.00", 0, ""},     /* 1.0045^2 < 1.005 1.005: within the rounding */
        {"pin,1,20,1.00,1.006,1.00", 1, "a12^2"}, /* 1.0055^2 > 1.005 1.005 */
        {"pin,1,20,0.05,-2.00,73.68", 0, ""},    /* Table 1's pin4 */
        {"pin,1,20,1.0,1.50e1,2.00e2", 1, "a12^2 = 225 > a11 a22 = 200"}, /* 14.95^2 > 1.05 200.5 */
        {"pin,1,20,1,1.5e1,2e2", 0, ""},           /* 14.5^2 < 1.5 250: one digit each */
    };
    for (size_t k = 0; k < sizeof rows / sizeof *rows; k++) {
        sbuf_t sb = {0};
        sb_add(&sb, HDR "%s\n", rows[k].row);
        int rc = fiv_table_parse(&t, sb.s, sb.n, "r.csv", &err);
        free(sb.s);
        FIV_CHECK(T, rc == FIV_OK, "%s parses: %s", rows[k].row, err.msg);
        if (rc) continue;
        why[0] = '\0';
        int bad = fiv_mode_impossible(&t.modes[0], why, sizeof why);
        FIV_CHECK(T, bad == rows[k].bad && strstr(why, rows[k].says), "%s: %d '%s', expected %d '%s'", rows[k].row,
                  bad, why, rows[k].bad, rows[k].says);
        FIV_CHECK(T, t.modes[0].line == 2, "line %zu", t.modes[0].line);
        fiv_table_clear(&t);
    }
}

/* Property: a fixed table with columns in another order, blanks around fields, comments anywhere
 * and a zeta column (empty = uniform) parses to the same modes. */
static void test_other_column_order(fiv_test_t *T)
{
    const char *text = "  # comment before the header\n"
                       "\n"
                       " a22 , zeta,freq_hz,mode , subsystem,a12,a11,extra\n"
                       "0.00,0.01,20,1,pin,0.01,0.21,\n"
                       "# comment between rows\n"
                       "  24.92 , , 896 , 2 , pin , -14.37 , 8.29 , anything\n";
    fiv_table_t t;
    fiv_err_t err;
    int rc = parse(&t, text, &err);
    FIV_CHECK(T, rc == FIV_OK, "%s", err.msg);
    if (rc) return;
    FIV_CHECK(T, t.n == 2, "n %zu", t.n);
    if (t.n == 2) {
        FIV_CHECK(T, strcmp(t.modes[0].name, "pin1") == 0 && t.modes[0].f_hz.d == 20, "pin1");
        FIV_CHECK(T, t.modes[0].has_zeta && t.modes[0].zeta.d == 0.01, "pin1 zeta");
        FIV_CHECK(T, strcmp(t.modes[1].name, "pin2") == 0 && !t.modes[1].has_zeta, "pin2");
        FIV_CHECK(T, strcmp(t.modes[1].a12.text, "-14.37") == 0 && t.modes[1].a11.d == 8.29,
                  "pin2 values");
    }
    fiv_table_clear(&t);
}

/* Property (randomised): Table 1 written with its columns in a random order, with an extra zeta
 * column (some entries empty), ignored columns, random blank padding, comments and CRLF, parses to
 * exactly the default table; has_zeta is set exactly where a zeta value was written. */
static void test_random_layouts(fiv_test_t *T)
{
    fiv_table_t ref;
    fiv_err_t err;
    fiv_table_default(&ref, &err);
    const char *cols[9] = {"subsystem", "mode", "freq_hz", "a11", "a12", "a22", "zeta", "nd", "nc"};
    for (int trial = 0; trial < 50; trial++) {
        int order[9];
        for (int i = 0; i < 9; i++) order[i] = i;
        for (int i = 8; i > 0; i--) {
            int j = (int)fiv_test_int(T, 0, i), tmp = order[i];
            order[i] = order[j];
            order[j] = tmp;
        }
        const char *eol = fiv_test_int(T, 0, 1) ? "\r\n" : "\n";
        int zeta_set[16];
        sbuf_t sb = {0};
        sb_add(&sb, "# layout %d%s", trial, eol);
        for (int c = 0; c < 9; c++) sb_add(&sb, "%s %s", c ? "," : "", cols[order[c]]);
        sb_add(&sb, "%s", eol);
        for (size_t i = 0; i < ref.n; i++) {
            const fiv_mode_t *m = &ref.modes[i];
            zeta_set[i] = (int)fiv_test_int(T, 0, 1);
            if (fiv_test_int(T, 0, 3) == 0) sb_add(&sb, "  # a comment%s%s", eol, eol);
            for (int c = 0; c < 9; c++) {
                const char *pad = fiv_test_int(T, 0, 1) ? " \t" : "";
                sb_add(&sb, "%s%s", c ? "," : "", pad);
                switch (order[c]) {
                case 0: sb_add(&sb, "%s", m->sub == FIV_PIN ? "pin" : "disc"); break;
                case 1: sb_add(&sb, "%d", m->number); break;
                case 2: sb_add(&sb, "%s", m->f_hz.text); break;
                case 3: sb_add(&sb, "%s", m->a11.text); break;
                case 4: sb_add(&sb, "%s", m->a12.text); break;
                case 5: sb_add(&sb, "%s", m->a22.text); break;
                case 6: if (zeta_set[i]) sb_add(&sb, "%.3f", 0.001 * (double)(i + 1)); break;
                default: break; /* nd, nc: left empty */
                }
                sb_add(&sb, "%s", pad);
            }
            sb_add(&sb, "%s", eol);
        }
        fiv_table_t t;
        int rc = fiv_table_parse(&t, sb.s, sb.n, "layout.csv", &err);
        FIV_CHECK(T, rc == FIV_OK, "trial %d: %s", trial, err.msg);
        for (size_t i = 0; rc == FIV_OK && i < ref.n && i < t.n; i++) {
            FIV_CHECK(T, same_mode(&t.modes[i], &ref.modes[i]), "trial %d mode %zu", trial, i);
            FIV_CHECK(T, t.modes[i].has_zeta == zeta_set[i], "trial %d mode %zu zeta", trial, i);
            if (zeta_set[i])
                FIV_CHECK(T, fabs(t.modes[i].zeta.d - 0.001 * (double)(i + 1)) < 1e-12,
                          "trial %d zeta %g", trial, t.modes[i].zeta.d);
        }
        FIV_CHECK(T, rc || t.n == ref.n, "trial %d n %zu", trial, t.n);
        fiv_table_clear(&t);
        free(sb.s);
    }
    fiv_table_clear(&ref);
}

/* Property: a data line of exactly 4096 characters is accepted (the limit is inclusive). */
static void test_line_limit_inclusive(fiv_test_t *T)
{
    sbuf_t sb = {0};
    sb_add(&sb, HDR "pin,1,20,1,2,3");
    size_t start = sb.n - strlen("pin,1,20,1,2,3");
    while (sb.n - start < 4096) sb_add(&sb, " ");
    sb_add(&sb, "\n");
    fiv_table_t t;
    fiv_err_t err;
    int rc = fiv_table_parse(&t, sb.s, sb.n, "long.csv", &err);
    FIV_CHECK(T, rc == FIV_OK && t.n == 1, "rc %d %s", rc, err.msg);
    fiv_table_clear(&t);
    free(sb.s);
}

/* ---------------------------------------------------------------------------------------------
 * Bad input: every case gives FIV_EINPUT, a one-line message with the file name, line and column,
 * the words of the problem, and leaves the table empty. */

typedef struct {
    const char *what;  /* the case, for failure output */
    const char *text;
    size_t len;        /* 0: strlen(text) (set for texts holding a NUL byte) */
    const char *loc;   /* "bad.csv:LINE:COL:" */
    const char *words[3];
} bad_case_t;

static const bad_case_t bad_cases[] = {
    {"not a number", HDR "pin,1,abc,1,2,3\n", 0, "bad.csv:2:3:", {"freq_hz", "'abc' is not a number"}},
    {"number with junk", HDR "pin,1,20,1.5x,2,3\n", 0, "bad.csv:2:4:", {"a11", "'1.5x' is not a number"}},
    {"NaN", HDR "pin,1,20,NaN,2,3\n", 0, "bad.csv:2:4:", {"a11", "NaN"}},
    {"inf", HDR "pin,1,20,1,2,inf\n", 0, "bad.csv:2:6:", {"a22", "'inf'", "finite"}},
    {"-infinity", HDR "pin,1,20,1,-Infinity,3\n", 0, "bad.csv:2:5:", {"a12", "finite"}},
    {"overflow", HDR "pin,1,1e999,1,2,3\n", 0, "bad.csv:2:3:", {"freq_hz", "overflows"}},
    {"hex", HDR "pin,1,0x10,1,2,3\n", 0, "bad.csv:2:3:", {"freq_hz", "not a number"}},
    {"empty required", HDR "pin,1,20,1,,3\n", 0, "bad.csv:2:5:", {"a12", "empty value"}},
    {"zero frequency", HDR "pin,1,0,1,2,3\n", 0, "bad.csv:2:3:", {"freq_hz", "frequency must be positive", "'0'"}},
    {"negative frequency", HDR "disc,4,-2083,1,2,3\n", 0, "bad.csv:2:3:", {"frequency must be positive", "'-2083'"}},
    {"negative zeta", "subsystem,mode,freq_hz,a11,a12,a22,zeta\npin,1,20,1,2,3,0.01\npin,2,30,1,2,3,-0.5\n",
     0, "bad.csv:3:7:", {"zeta", "must be >= 0", "'-0.5'"}},
    {"NaN zeta", "zeta,subsystem,mode,freq_hz,a11,a12,a22\nnan,pin,1,20,1,2,3\n", 0, "bad.csv:2:1:", {"zeta", "NaN"}},
    {"duplicate mode", HDR "pin,1,20,1,2,3\ndisc,1,30,1,2,3\n# c\npin,1,40,1,2,3\n", 0, "bad.csv:5:2:",
     {"duplicate mode pin1", "first at line 2"}},
    {"duplicate mode, leading zero", HDR "disc,2,20,1,2,3\ndisc,02,30,1,2,3\n", 0, "bad.csv:3:2:",
     {"duplicate mode disc2", "line 2"}},
    {"earliest duplicate reported", HDR "pin,1,1,1,2,3\ndisc,1,2,1,2,3\ndisc,1,3,1,2,3\npin,1,4,1,2,3\n",
     0, "bad.csv:4:2:", {"duplicate mode disc1", "first at line 3"}},
    {"subsystem no name", HDR "brake2,1,20,1,2,3\n", 0, "bad.csv:2:1:",
     {"subsystem", "'brake2' is not a subsystem name", "not ending with a digit"}},
    {"subsystem with a blank", HDR "brake pad,1,20,1,2,3\n", 0, "bad.csv:2:1:", {"'brake pad' is not a subsystem name"}},
    {"duplicate mode, another subsystem in another case", HDR "pad,1,20,1,2,3\nPad,1,30,1,2,3\n", 0, "bad.csv:3:2:",
     {"duplicate mode pad1", "first at line 2"}},
    {"mode zero", HDR "pin,0,20,1,2,3\n", 0, "bad.csv:2:2:", {"mode", "'0'", "positive integer"}},
    {"mode negative", HDR "pin,-1,20,1,2,3\n", 0, "bad.csv:2:2:", {"'-1'", "positive integer"}},
    {"mode fraction", HDR "pin,1.5,20,1,2,3\n", 0, "bad.csv:2:2:", {"'1.5'", "positive integer"}},
    {"mode empty", HDR "pin,,20,1,2,3\n", 0, "bad.csv:2:2:", {"mode", "positive integer"}},
    {"mode too large", HDR "pin,99999999999,20,1,2,3\n", 0, "bad.csv:2:2:", {"positive integer"}},
    {"too few fields", HDR "pin,1,20,1,2\n", 0, "bad.csv:2:6:", {"too few fields", "expected 6", "found 5"}},
    {"too many fields", HDR "pin,1,20,1,2,3,4\n", 0, "bad.csv:2:7:", {"too many fields", "expected 6", "found 7"}},
    {"missing column", "# c\n\nsubsystem,mode,freq_hz,a11,a12\npin,1,20,1,2\n", 0, "bad.csv:3:1:",
     {"header", "missing required column", "a22"}},
    {"no header", "pin,1,20,1,2,3\n", 0, "bad.csv:1:1:", {"missing required column", "subsystem, mode"}},
    {"header split by ';'", "subsystem;mode;freq_hz;a11;a12;a22\n", 0, "bad.csv:1:1:", {"missing", "split by ';'"}},
    {"header split by tabs", "subsystem\tmode\tfreq_hz\ta11\ta12\ta22\n", 0, "bad.csv:1:1:", {"missing", "split by tabs"}},
    {"case-insensitive names, duplicate", "subsystem,Mode,MODE,freq_hz,a11,a12,a22\n", 0, "bad.csv:1:3:",
     {"duplicate column 'MODE'", "column 2"}},
    {"duplicate column", "subsystem,mode,freq_hz,mode,a11,a12,a22\n", 0, "bad.csv:1:4:",
     {"duplicate column 'mode'", "column 2"}},
    {"duplicate ignored column", "subsystem,mode,freq_hz,a11,a12,a22,nd,nd\n", 0, "bad.csv:1:8:",
     {"duplicate column 'nd'"}},
    {"unnamed column", "subsystem,mode,,freq_hz,a11,a12,a22\n", 0, "bad.csv:1:3:", {"column 3 has no name"}},
    {"empty table: header only", "# c\n" HDR "\n# end\n", 0, "bad.csv:4:1:", {"empty table", "line 2"}},
    {"empty table: comments only", "# a\n\n# b\n", 0, "bad.csv:3:1:", {"empty table"}},
    {"empty table: empty text", "", 0, "bad.csv:1:1:", {"empty table"}},
    {"NUL byte", HDR "pin,1,2\0" "0,1,2,3\n", sizeof(HDR "pin,1,2\0" "0,1,2,3\n") - 1, "bad.csv:2:3:",
     {"NUL byte"}},
    {"NUL byte in a comment", "# a\0b\n" HDR, sizeof("# a\0b\n" HDR) - 1, "bad.csv:1:1:", {"NUL byte"}},
    {"line counting across blanks and CRLF", "# c\r\n\r\n  \r\n" HDR "pin,1,20,1,2,3\r\npin,2,x,1,2,3\r\n",
     0, "bad.csv:6:3:", {"'x' is not a number"}},
    {"error in the last line without newline", HDR "pin,1,20,1,2,3\npin,2,20,1,2,q", 0, "bad.csv:3:6:",
     {"a22", "'q'"}},
};

static void check_bad(fiv_test_t *T, const bad_case_t *c)
{
    fiv_table_t t = {(fiv_mode_t *)1, 99}; /* garbage in: an output parameter, not read */
    fiv_err_t err = {""};
    size_t len = c->len ? c->len : strlen(c->text);
    int rc = fiv_table_parse(&t, c->text, len, "bad.csv", &err);
    FIV_CHECK(T, rc == FIV_EINPUT, "%s: rc %d", c->what, rc);
    FIV_CHECK(T, strncmp(err.msg, c->loc, strlen(c->loc)) == 0, "%s: '%s' does not start '%s'",
              c->what, err.msg, c->loc);
    FIV_CHECK(T, strchr(err.msg, '\n') == NULL, "%s: not one line: '%s'", c->what, err.msg);
    for (int i = 0; i < 3 && c->words[i]; i++)
        FIV_CHECK(T, strstr(err.msg, c->words[i]) != NULL, "%s: '%s' lacks '%s'", c->what, err.msg,
                  c->words[i]);
    FIV_CHECK(T, t.modes == NULL && t.n == 0, "%s: table not left empty", c->what);
}

/* Property: every malformed input of bad_cases is refused with its location and reason. */
static void test_bad_inputs(fiv_test_t *T)
{
    for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) check_bad(T, &bad_cases[i]);
}

/* Property: lines longer than 4096 characters are refused (data or comment), naming the line. */
static void test_long_lines(fiv_test_t *T)
{
    for (int comment = 0; comment <= 1; comment++) {
        sbuf_t sb = {0};
        sb_add(&sb, HDR "%s", comment ? "#" : "pin,1,20,1,2,3");
        while (sb.n - strlen(HDR) < 4097) sb_add(&sb, " ");
        sb_add(&sb, "\n");
        bad_case_t c = {comment ? "long comment" : "long line", sb.s, sb.n, "bad.csv:2:1:",
                        {"longer than 4096"}};
        check_bad(T, &c);
        free(sb.s);
    }
}

/* ---------------------------------------------------------------------------------------------
 * Files */

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

/* Property: fiv_table_read reads a file as fiv_table_parse reads its text, names the path in
 * its messages, and refuses unreadable and oversized files with FIV_EINPUT. */
static void test_read(fiv_test_t *T)
{
    char path[] = "/tmp/fiv_test_model_XXXXXX";
    int fd = mkstemp(path);
    FIV_CHECK(T, fd >= 0, "mkstemp");
    if (fd < 0) return;
    close(fd);
    fiv_table_t t, ref;
    fiv_err_t err;

    write_file(path, fiv_table1_csv);
    int rc = fiv_table_read(&t, path, &err);
    fiv_table_default(&ref, &err);
    FIV_CHECK(T, rc == FIV_OK && t.n == ref.n, "read rc %d: %s", rc, err.msg);
    for (size_t i = 0; rc == FIV_OK && i < t.n; i++)
        FIV_CHECK(T, same_mode(&t.modes[i], &ref.modes[i]), "mode %zu", i);
    fiv_table_clear(&t);
    fiv_table_clear(&ref);

    write_file(path, HDR "pin,1,20,1,2,3\npin,2,-1,1,2,3\n");
    char want[64];
    snprintf(want, sizeof want, "%s:3:3:", path);
    rc = fiv_table_read(&t, path, &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strncmp(err.msg, want, strlen(want)) == 0, "parse error: %s",
              err.msg);
    FIV_CHECK(T, t.n == 0 && t.modes == NULL, "empty after error");

    /* A sparse file just over the limit: refused by size, without parsing. */
    rc = truncate(path, 16L * 1024 * 1024 + 1);
    FIV_CHECK(T, rc == 0, "truncate");
    rc = fiv_table_read(&t, path, &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strstr(err.msg, path) && strstr(err.msg, "larger than 16 MiB"),
              "too large: rc %d %s", rc, err.msg);
    remove(path);

    rc = fiv_table_read(&t, path, &err);
    snprintf(want, sizeof want, "%s: cannot open: ", path);
    FIV_CHECK(T, rc == FIV_EINPUT && strncmp(err.msg, want, strlen(want)) == 0 &&
                     strstr(err.msg, "No such file"),
              "missing file: %s", err.msg);
    write_file(path, HDR "pin,1,20,1,2,3\n");
    FIV_CHECK(T, freopen(path, "rb", stdin) != NULL, "standard input from %s", path);
    rc = fiv_table_read(&t, "-", &err);
    FIV_CHECK(T, rc == FIV_OK && t.n == 1, "\"-\" reads standard input: %s", rc ? err.msg : "");
    if (!rc) fiv_table_clear(&t);
    rc = fiv_table_read(&t, "-", &err); /* at its end now: named <stdin> */
    FIV_CHECK(T, rc == FIV_EINPUT && !strncmp(err.msg, "<stdin>:1:1: empty table", 24), "stdin: '%s'", err.msg);
    remove(path);

    rc = fiv_table_read(&t, "/tmp", &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strncmp(err.msg, "/tmp: cannot read: ", 19) == 0,
              "directory: rc %d %s", rc, err.msg);
    FIV_CHECK(T, t.n == 0 && t.modes == NULL, "empty after error");
}

/* ---------------------------------------------------------------------------------------------
 * Selection */

static int names_are(const fiv_table_t *t, const char *want)
{
    char got[512] = "";
    for (size_t i = 0; i < t->n; i++) {
        if (i) strcat(got, ",");
        strcat(got, t->modes[i].name);
    }
    return strcmp(got, want) == 0;
}

/* Property: selection by names (any case, blanks, any order) keeps exactly those modes, in
 * ascending frequency; a band keeps the modes within it, bounds included; both combine. */
static void test_select(fiv_test_t *T)
{
    fiv_table_t t, s;
    fiv_err_t err;
    fiv_table_default(&t, &err);

    int rc = fiv_table_select(&s, &t, " disc5, PIN3 ,pin2", -INFINITY, INFINITY, &err);
    FIV_CHECK(T, rc == FIV_OK && names_are(&s, "pin2,pin3,disc5"), "names: %s", err.msg);
    fiv_table_clear(&s);

    rc = fiv_table_select(&s, &t, NULL, 613, 2083, &err);
    FIV_CHECK(T, rc == FIV_OK && names_are(&s, "disc2,pin2,disc3,disc4"), "band: %s", err.msg);
    fiv_table_clear(&s);

    rc = fiv_table_select(&s, &t, "pin1,pin2,pin3,pin4", 0, 3000, &err);
    FIV_CHECK(T, rc == FIV_OK && names_are(&s, "pin1,pin2,pin3"), "names and band: %s", err.msg);
    fiv_table_clear(&s);

    rc = fiv_table_select(&s, &t, "", -INFINITY, INFINITY, &err);
    FIV_CHECK(T, rc == FIV_OK && s.n == t.n, "empty list keeps all");
    for (size_t i = 0; rc == FIV_OK && i < s.n; i++)
        FIV_CHECK(T, same_mode(&s.modes[i], &t.modes[i]), "all, mode %zu", i);
    fiv_table_clear(&s);
    fiv_table_clear(&t);
}

/* Property: the result is in ascending frequency for any row order of the table, and modes of
 * equal frequency keep their table order (stable). */
static void test_select_order(fiv_test_t *T)
{
    const char *text = HDR "disc,1,500,1,0,1\npin,1,100,1,2,3\ndisc,2,100,1,0,1\npin,2,50,1,2,3\n"
                           "disc,3,100,1,0,1\n";
    fiv_table_t t, s;
    fiv_err_t err;
    parse(&t, text, &err);
    int rc = fiv_table_select(&s, &t, NULL, -INFINITY, INFINITY, &err);
    FIV_CHECK(T, rc == FIV_OK && names_are(&s, "pin2,pin1,disc2,disc3,disc1"), "stable: %s",
              err.msg);
    fiv_table_clear(&s);
    fiv_table_clear(&t);

    fiv_table_t ref;
    fiv_table_default(&ref, &err);
    for (int trial = 0; trial < 20; trial++) {
        fiv_table_copy(&t, &ref);
        for (size_t i = t.n - 1; i > 0; i--) {
            size_t j = (size_t)fiv_test_int(T, 0, (long)i);
            fiv_mode_t tmp = t.modes[i];
            t.modes[i] = t.modes[j];
            t.modes[j] = tmp;
        }
        rc = fiv_table_select(&s, &t, NULL, -INFINITY, INFINITY, &err);
        FIV_CHECK(T, rc == FIV_OK && s.n == ref.n, "trial %d", trial);
        for (size_t i = 0; rc == FIV_OK && i < s.n; i++)
            FIV_CHECK(T, same_mode(&s.modes[i], &ref.modes[i]), "trial %d mode %zu", trial, i);
        fiv_table_clear(&s);
        fiv_table_clear(&t);
    }
    fiv_table_clear(&ref);
}

static void check_select_error(fiv_test_t *T, const fiv_table_t *t, const char *list, double fmin,
                               double fmax, const char *w1, const char *w2)
{
    fiv_table_t s;
    fiv_err_t err = {""};
    int rc = fiv_table_select(&s, t, list, fmin, fmax, &err);
    FIV_CHECK(T, rc == FIV_EINPUT, "'%s': rc %d", list ? list : "(null)", rc);
    FIV_CHECK(T, strstr(err.msg, w1) && (!w2 || strstr(err.msg, w2)), "'%s': message '%s'",
              list ? list : "(null)", err.msg);
    FIV_CHECK(T, s.n == 0 && s.modes == NULL, "empty after error");
    fiv_table_clear(&s);
}

/* Property: unknown, repeated and empty names and an empty result are FIV_EINPUT with a message
 * naming --modes (or the empty selection) and the offending name. */
static void test_select_errors(fiv_test_t *T)
{
    fiv_table_t t;
    fiv_err_t err;
    fiv_table_default(&t, &err);
    check_select_error(T, &t, "pin2,pin9", -INFINITY, INFINITY, "--modes: unknown mode 'pin9'",
                       "known: pin1,disc1,disc2,pin2");
    check_select_error(T, &t, "pin2,disc5,PIN2", -INFINITY, INFINITY, "--modes: mode 'PIN2'",
                       "twice");
    check_select_error(T, &t, "pin2,,pin3", -INFINITY, INFINITY, "--modes: empty name", NULL);
    check_select_error(T, &t, "pin2,", -INFINITY, INFINITY, "--modes: empty name", NULL);
    check_select_error(T, &t, " , ", -INFINITY, INFINITY, "--modes: empty name", NULL);
    check_select_error(T, &t, NULL, 13000, INFINITY, "no mode left after selection", NULL);
    check_select_error(T, &t, "pin4", 0, 10000, "no mode left after selection", "pin4");
    check_select_error(T, &t, NULL, 3000, 1000, "no mode left after selection", NULL);
    fiv_table_clear(&t);
}

/* ---------------------------------------------------------------------------------------------
 * Contact parameters and the model */

/* Property: the defaults are those of doc/model.md, with exact texts. */
static void test_contact_default(fiv_test_t *T)
{
    fiv_contact_t c;
    fiv_contact_default(&c);
    FIV_CHECK(T, c.mu.d == 0.5 && strcmp(c.mu.text, "0.5") == 0, "mu");
    FIV_CHECK(T, c.kn.is_inf && c.kt.is_inf && isinf(c.kn.d) && isinf(c.kt.d), "kn kt");
    FIV_CHECK(T, c.epsN0.d == 0 && !c.epsN0.is_inf, "epsN0");
    FIV_CHECK(T, c.zeta.d == 0.005 && strcmp(c.zeta.text, "0.005") == 0, "zeta");
}

/* Property: a mode without its own zeta takes the uniform zeta; a mode with one keeps it;
 * the model owns a copy of the table and of the contact. */
static void test_model_zeta(fiv_test_t *T)
{
    const char *text = "subsystem,mode,freq_hz,a11,a12,a22,zeta\n"
                       "pin,1,20,1,2,3,0.02\npin,2,30,1,2,3,\ndisc,1,40,1,0,1,0\n";
    fiv_table_t t;
    fiv_err_t err;
    int rc = parse(&t, text, &err);
    FIV_CHECK(T, rc == FIV_OK, "%s", err.msg);
    fiv_contact_t c;
    fiv_contact_default(&c);
    fiv_num_parse(&c.zeta, "0.01", &err);
    fiv_model_t m;
    rc = fiv_model_init(&m, &t, &c, &err);
    FIV_CHECK(T, rc == FIV_OK && m.table.n == 3, "init: %s", err.msg);
    if (rc == FIV_OK && m.table.n == 3) {
        FIV_CHECK(T, m.table.modes != t.modes, "copied");
        FIV_CHECK(T, strcmp(m.table.modes[0].zeta.text, "0.02") == 0, "own zeta kept");
        FIV_CHECK(T, strcmp(m.table.modes[1].zeta.text, "0.01") == 0 && !m.table.modes[1].has_zeta,
                  "uniform zeta given");
        FIV_CHECK(T, m.table.modes[2].zeta.d == 0 && m.table.modes[2].has_zeta, "own zero kept");
        FIV_CHECK(T, strcmp(m.c.zeta.text, "0.01") == 0 && m.c.mu.d == 0.5, "contact copied");
        FIV_CHECK(T, !t.modes[1].has_zeta && t.modes[1].zeta.d == 0, "input table untouched");
    }
    fiv_model_clear(&m);
    FIV_CHECK(T, m.table.modes == NULL && m.table.n == 0, "clear empties");
    fiv_table_clear(&t);

    fiv_table_default(&t, &err);
    fiv_contact_default(&c);
    rc = fiv_model_init(&m, &t, &c, &err);
    for (size_t i = 0; rc == FIV_OK && i < m.table.n; i++)
        FIV_CHECK(T, strcmp(m.table.modes[i].zeta.text, "0.005") == 0, "default zeta, mode %zu", i);
    fiv_model_clear(&m);
    fiv_table_clear(&t);
}

static void check_contact_error(fiv_test_t *T, const fiv_table_t *t, const fiv_contact_t *c,
                                const char *want)
{
    fiv_model_t m;
    fiv_err_t err = {""};
    int rc = fiv_model_init(&m, t, c, &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strstr(err.msg, want), "want '%s', got rc %d '%s'", want, rc,
              err.msg);
    FIV_CHECK(T, m.table.modes == NULL && m.table.n == 0, "model empty after error");
    fiv_model_clear(&m);
}

/* Property: invalid contact parameters are refused naming the option; kn = kt = inf is valid. */
static void test_model_validation(fiv_test_t *T)
{
    fiv_table_t t;
    fiv_err_t err;
    fiv_table_default(&t, &err);
    fiv_contact_t c;
    struct {
        const char *opt, *val, *want;
    } cases[] = {
        {"kn", "0", "--kn: must be positive"},   {"kn", "-2e6", "--kn: must be positive"},
        {"kt", "0", "--kt: must be positive"},   {"epsN0", "-1", "--epsN0: must be"},
        {"epsN0", "inf", "--epsN0: must be"},    {"zeta", "-0.001", "--zeta: must be"},
        {"zeta", "inf", "--zeta: must be"},      {"mu", "inf", "--mu: must be a finite"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fiv_contact_default(&c);
        fiv_num_t *x = strcmp(cases[i].opt, "kn") == 0     ? &c.kn
                       : strcmp(cases[i].opt, "kt") == 0   ? &c.kt
                       : strcmp(cases[i].opt, "mu") == 0   ? &c.mu
                       : strcmp(cases[i].opt, "zeta") == 0 ? &c.zeta
                                                           : &c.epsN0;
        fiv_num_parse_or_inf(x, cases[i].val, &err);
        check_contact_error(T, &t, &c, cases[i].want);
    }
    fiv_contact_default(&c);
    c.mu.d = NAN;
    check_contact_error(T, &t, &c, "--mu");
    fiv_contact_default(&c);
    c.kt.d = NAN;
    c.kt.is_inf = 0;
    check_contact_error(T, &t, &c, "--kt");

    fiv_contact_default(&c);
    fiv_num_parse(&c.kn, "2e6", &err);
    fiv_num_parse(&c.kt, "2e6", &err);
    fiv_num_parse(&c.epsN0, "10", &err);
    fiv_num_parse(&c.mu, "-0.5", &err);
    fiv_model_t m;
    int rc = fiv_model_init(&m, &t, &c, &err);
    FIV_CHECK(T, rc == FIV_OK, "nominal contact refused: %s", err.msg);
    fiv_model_clear(&m);

    fiv_table_t empty = {NULL, 0};
    fiv_contact_default(&c);
    check_contact_error(T, &empty, &c, "no mode");
    fiv_table_clear(&t);
}

/* Property: fiv_func_name and fiv_func_parse are inverse, parsing ignores case, and an unknown
 * name is FIV_EINPUT naming --function and the choices. */
static void test_func(fiv_test_t *T)
{
    fiv_func_t all[3] = {FIV_FUNC_D, FIV_FUNC_E1, FIV_FUNC_E2};
    const char *lower[3] = {"d", "e1", "e2"};
    fiv_err_t err;
    for (int i = 0; i < 3; i++) {
        fiv_func_t f = FIV_FUNC_D;
        int rc = fiv_func_parse(&f, fiv_func_name(all[i]), &err);
        FIV_CHECK(T, rc == FIV_OK && f == all[i], "round trip %d", i);
        f = (fiv_func_t)-1;
        rc = fiv_func_parse(&f, lower[i], &err);
        FIV_CHECK(T, rc == FIV_OK && f == all[i], "lower case %s", lower[i]);
    }
    FIV_CHECK(T, strcmp(fiv_func_name(FIV_FUNC_E1), "E1") == 0, "E1 name");
    fiv_func_t f;
    int rc = fiv_func_parse(&f, "E3", &err);
    FIV_CHECK(T, rc == FIV_EINPUT && strstr(err.msg, "--function: unknown 'E3'") &&
                     strstr(err.msg, "expected D, E1 or E2"),
              "bad function: %s", err.msg);
    rc = fiv_func_parse(&f, "", &err);
    FIV_CHECK(T, rc == FIV_EINPUT, "empty function name");
}

/* Property: a copy is deep (changing it leaves the source alone); an empty table copies empty. */
static void test_copy(fiv_test_t *T)
{
    fiv_table_t t, c;
    fiv_err_t err;
    fiv_table_default(&t, &err);
    int rc = fiv_table_copy(&c, &t);
    FIV_CHECK(T, rc == FIV_OK && c.n == t.n && c.modes != t.modes, "copy");
    if (rc == FIV_OK) {
        c.modes[0].number = 77;
        FIV_CHECK(T, t.modes[0].number == 1, "deep");
    }
    fiv_table_clear(&c);
    fiv_table_t empty = {NULL, 0};
    rc = fiv_table_copy(&c, &empty);
    FIV_CHECK(T, rc == FIV_OK && c.n == 0 && c.modes == NULL, "empty copy");
    fiv_table_clear(&t);
}

int main(void)
{
    fiv_test_t T;
    fiv_test_begin(&T, "test_model");
    test_default_table(&T);
    test_crlf(&T);
    test_byte_order_mark(&T);
    test_impossible_rows(&T);
    test_other_column_order(&T);
    test_random_layouts(&T);
    test_line_limit_inclusive(&T);
    test_bad_inputs(&T);
    test_long_lines(&T);
    test_read(&T);
    test_select(&T);
    test_select_order(&T);
    test_select_errors(&T);
    test_contact_default(&T);
    test_model_zeta(&T);
    test_model_validation(&T);
    test_func(&T);
    test_copy(&T);
    return fiv_test_end(&T);
}
