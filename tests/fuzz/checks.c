/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Invariants of the fuzzed readers: see checks.h. */
#include "checks.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "fiv/model.h"
#include "fiv/num.h"
#include "fiv/params.h"
#include "fiv/plain.h"
#include "fiv/polyio.h"
#include "fiv/qpoly.h"
#include "fiv/rootsfile.h"
#include "plain_internal.h"

/* ---- reporting --------------------------------------------------------------------------- */

static int broke(char *why, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static int broke(char *why, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, size, fmt, ap);
    va_end(ap);
    return 1;
}

/* A message as it can be shown inside one line: control bytes as \xNN, at most ~600 bytes. */
static const char *shown(char out[640], const char *msg)
{
    size_t n = 0;
    for (const unsigned char *s = (const unsigned char *)msg; *s && n + 5 < 640; s++) {
        if (*s < 0x20 || *s == 0x7f) n += (size_t)snprintf(out + n, 640 - n, "\\x%02x", *s);
        else out[n++] = (char)*s;
    }
    out[n] = '\0';
    return out;
}

static size_t count_lines(const uint8_t *data, size_t size)
{
    size_t n = 1;
    for (size_t i = 0; i < size; i++) n += data[i] == '\n';
    return n;
}

/* The one-line contract of every message: non-empty, NUL-terminated in its buffer, no line break
 * nor any other control character (a tab is allowed), starting with prefix (when not NULL). When
 * max_line > 0 the prefix is followed by "LINE:" with 1 <= LINE <= max_line; *after (when not
 * NULL) is set to what follows that colon. */
static int check_message(const fiv_err_t *err, const char *prefix, size_t max_line,
                         const char **after, char *why, size_t size)
{
    char s[640];
    const char *m = err->msg;
    if (!memchr(m, '\0', sizeof err->msg)) return broke(why, size, "message not NUL-terminated");
    if (m[0] == '\0') return broke(why, size, "empty message");
    for (const unsigned char *c = (const unsigned char *)m; *c; c++)
        if ((*c < 0x20 && *c != '\t') || *c == 0x7f)
            return broke(why, size, "control character 0x%02x in the message '%s'", *c,
                         shown(s, m));
    if (prefix && strncmp(m, prefix, strlen(prefix)) != 0)
        return broke(why, size, "message '%s' does not start with '%s'", shown(s, m), prefix);
    const char *p = m + (prefix ? strlen(prefix) : 0);
    if (max_line > 0) {
        size_t line = 0, digits = 0;
        for (; isdigit((unsigned char)*p) && digits < 20; p++, digits++)
            line = 10 * line + (size_t)(*p - '0');
        if (digits == 0 || *p != ':')
            return broke(why, size, "message '%s': no 'LINE:' after '%s'", shown(s, m), prefix);
        if (line < 1 || line > max_line)
            return broke(why, size, "message '%s': line %zu outside 1..%zu", shown(s, m), line,
                         max_line);
        p++;
    }
    if (after) *after = p;
    if (*p == '\0')
        return broke(why, size, "message '%s' says nothing after its prefix", shown(s, m));
    return 0;
}

/* ---- numbers ----------------------------------------------------------------------------- */

/* The strict decimal syntax of num.h: [+-] digits [. digits] [(e|E) [+-] digits]. */
static int is_strict_decimal(const char *s)
{
    int digits = 0;
    if (*s == '+' || *s == '-') s++;
    for (; isdigit((unsigned char)*s); s++) digits++;
    if (*s == '.')
        for (s++; isdigit((unsigned char)*s); s++) digits++;
    if (!digits) return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-') s++;
        if (!isdigit((unsigned char)*s)) return 0;
        while (isdigit((unsigned char)*s)) s++;
    }
    return *s == '\0';
}

/* A parsed number is what its text says: text NUL-terminated and short, strict syntax, the double
 * is strtod of the text, zero or normal (num.c refuses what underflows), and the text read by MPFR
 * at 53 bits is the same double. */
static int check_num_value(const fiv_num_t *x, int allow_inf, const char *what, char *why,
                           size_t size)
{
    if (!memchr(x->text, '\0', sizeof x->text))
        return broke(why, size, "%s: text not NUL-terminated", what);
    if (x->is_inf) {
        if (!allow_inf) return broke(why, size, "%s: infinite where not allowed", what);
        if (!(isinf(x->d) && x->d > 0) || strcmp(x->text, "inf") != 0)
            return broke(why, size, "%s: is_inf but d %g text '%.20s'", what, x->d, x->text);
        return 0;
    }
    if (!isfinite(x->d)) return broke(why, size, "%s: value %g not finite", what, x->d);
    if (!is_strict_decimal(x->text))
        return broke(why, size, "%s: text '%.80s' is not a strict decimal", what, x->text);
    if (strtod(x->text, NULL) != x->d)
        return broke(why, size, "%s: text '%.80s' is not the double %.17g", what, x->text, x->d);
    mpfr_t m;
    mpfr_init2(m, 53);
    fiv_num_get_mpfr(m, x);
    double md = mpfr_get_d(m, MPFR_RNDN);
    const char *wrong = !mpfr_number_p(m) ? "not a finite number for MPFR"
                        : md != x->d ? "another double for MPFR"
                        : (x->d == 0) != (mpfr_zero_p(m) != 0) ? "zero for one reader only"
                        : x->d != 0 && !(fabs(x->d) >= DBL_MIN) ? "a subnormal double"
                        : NULL;
    mpfr_clear(m);
    if (wrong)
        return broke(why, size, "%s: text '%.80s' is %s (double %.17g, MPFR at 53 bits %.17g)",
                     what, x->text, wrong, x->d, md);
    return 0;
}

/* ---- the modal table --------------------------------------------------------------------- */

static int check_mode(const fiv_mode_t *m, size_t i, char *why, size_t size)
{
    char what[64], name[32];
    snprintf(what, sizeof what, "mode %zu", i);
    if (!memchr(m->subsystem, '\0', sizeof m->subsystem) || !m->subsystem[0])
        return broke(why, size, "%s: subsystem name not a string", what);
    fiv_subsystem_t sub = !strcmp(m->subsystem, "pin") ? FIV_PIN : !strcmp(m->subsystem, "disc") ? FIV_DISC : FIV_OTHER;
    if (m->sub != sub) return broke(why, size, "%s: subsystem %d for '%s'", what, (int)m->sub, m->subsystem);
    if (m->number < 1) return broke(why, size, "%s: number %d < 1", what, m->number);
    snprintf(name, sizeof name, "%s%d", m->subsystem, m->number);
    if (!memchr(m->name, '\0', sizeof m->name) || strcmp(m->name, name) != 0)
        return broke(why, size, "%s: name '%.24s', expected '%s'", what, m->name, name);
    const fiv_num_t *v[] = {&m->f_hz, &m->a11, &m->a12, &m->a22, &m->zeta};
    const char *vn[] = {"freq_hz", "a11", "a12", "a22", "zeta"};
    for (int k = 0; k < 5; k++) {
        char w[96];
        snprintf(w, sizeof w, "%s %s", what, vn[k]);
        if (check_num_value(v[k], 0, w, why, size)) return 1;
    }
    if (!(m->f_hz.d > 0)) return broke(why, size, "%s: frequency %g <= 0", what, m->f_hz.d);
    if (!(m->zeta.d >= 0)) return broke(why, size, "%s: zeta %g < 0", what, m->zeta.d);
    if (!m->has_zeta && m->zeta.d != 0)
        return broke(why, size, "%s: zeta %g without has_zeta", what, m->zeta.d);
    if (m->has_zeta != 0 && m->has_zeta != 1)
        return broke(why, size, "%s: has_zeta %d", what, m->has_zeta);
    return 0;
}

static int cmp_mode_id(const void *a, const void *b)
{
    const fiv_mode_t *x = a, *y = b;
    return strcmp(x->name, y->name);
}

/* A table read successfully: n > 0, sane modes, no mode twice; selecting all modes and building
 * a model from it work. */
static int check_table_ok(const fiv_table_t *t, size_t lines, char *why, size_t size)
{
    if (t->n == 0 || !t->modes) return broke(why, size, "success with n = %zu", t->n);
    if (t->n > lines) return broke(why, size, "%zu modes from %zu lines", t->n, lines);
    for (size_t i = 0; i < t->n; i++)
        if (check_mode(&t->modes[i], i, why, size)) return 1;
    fiv_mode_t *sorted = malloc(t->n * sizeof *sorted);
    if (!sorted) return broke(why, size, "out of memory in the check");
    memcpy(sorted, t->modes, t->n * sizeof *sorted);
    qsort(sorted, t->n, sizeof *sorted, cmp_mode_id);
    int rc = 0;
    for (size_t i = 1; i < t->n && !rc; i++)
        if (cmp_mode_id(&sorted[i - 1], &sorted[i]) == 0)
            rc = broke(why, size, "mode %s twice in the table", sorted[i].name);
    free(sorted);
    if (rc) return rc;

    fiv_table_t all;
    fiv_err_t err = {""};
    char s[640];
    if (fiv_table_select(&all, t, NULL, -INFINITY, INFINITY, &err) != FIV_OK)
        return broke(why, size, "selecting every mode fails: %s", shown(s, err.msg));
    rc = all.n != t->n ? broke(why, size, "selecting every mode keeps %zu of %zu", all.n, t->n) : 0;
    for (size_t i = 1; i < all.n && !rc; i++)
        if (all.modes[i - 1].f_hz.d > all.modes[i].f_hz.d)
            rc = broke(why, size, "selection not in ascending frequency at %zu", i);
    fiv_contact_t c;
    fiv_contact_default(&c);
    fiv_model_t model;
    if (!rc && fiv_model_init(&model, &all, &c, &err) != FIV_OK)
        rc = broke(why, size, "a model of the table fails: %s", shown(s, err.msg));
    else if (!rc) {
        for (size_t i = 0; i < model.table.n && !rc; i++)
            if (!(model.table.modes[i].zeta.d >= 0 && isfinite(model.table.modes[i].zeta.d)))
                rc = broke(why, size, "model mode %zu: zeta %g", i, model.table.modes[i].zeta.d);
        fiv_model_clear(&model);
    }
    fiv_table_clear(&all);
    return rc;
}

int fiv_fuzz_check_table(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    fiv_table_t t;
    fiv_err_t err = {""};
    size_t lines = count_lines(data, size);
    int rc = fiv_table_parse(&t, (const char *)data, size, "fuzz.csv", &err);
    if (rc == FIV_OK) {
        int bad = check_table_ok(&t, lines, why, why_size);
        fiv_table_clear(&t);
        return bad;
    }
    if (rc != FIV_EINPUT && rc != FIV_ENOMEM) return broke(why, why_size, "status %d", rc);
    if (t.modes || t.n) return broke(why, why_size, "failure leaves %zu modes", t.n);
    if (rc == FIV_ENOMEM) return check_message(&err, "fuzz.csv:", 0, NULL, why, why_size);
    /* "fuzz.csv:LINE:COL: problem" */
    const char *after;
    if (check_message(&err, "fuzz.csv:", lines, &after, why, why_size)) return 1;
    size_t digits = strspn(after, "0123456789");
    char s[640];
    if (digits == 0 || after[digits] != ':' || after[digits + 1] != ' ' || after[0] == '0' ||
        after[digits + 2] == '\0')
        return broke(why, why_size, "message '%s' is not NAME:LINE:COL: problem",
                     shown(s, err.msg));
    return 0;
}

/* ---- polynomials ------------------------------------------------------------------------- */

static int q_canonical(const mpq_t q, mpz_t tmp)
{
    if (mpz_sgn(mpq_denref(q)) <= 0) return 0;
    mpz_gcd(tmp, mpq_numref(q), mpq_denref(q));
    return mpz_cmp_ui(tmp, 1) == 0;
}

/* Appends s to the growing buffer *b (of *n used, *cap allocated). */
static int append(char **b, size_t *n, size_t *cap, const char *s)
{
    size_t l = strlen(s);
    if (*n + l + 1 > *cap) {
        size_t c = 2 * (*n + l + 1);
        char *t = realloc(*b, c);
        if (!t) return 0;
        *b = t;
        *cap = c;
    }
    memcpy(*b + *n, s, l + 1);
    *n += l;
    return 1;
}

static int append_q(char **b, size_t *n, size_t *cap, const mpq_t q)
{
    void (*gmp_free)(void *, size_t);
    mp_get_memory_functions(NULL, NULL, &gmp_free);
    char *s = mpq_get_str(NULL, 10, q);
    int ok = append(b, n, cap, s);
    gmp_free(s, strlen(s) + 1);
    return ok;
}

/* Written in fiv's coef format ("p/q" or "p/q p/q" per line, the variable line when scaled) and
 * read again, p comes back exactly. Skipped for huge coefficients (the text would be megabytes). */
static int check_poly_roundtrip(const fiv_qpoly_t *p, char *why, size_t size)
{
    size_t bits = 0;
    for (long k = 0; k <= p->degree; k++) {
        bits += mpz_sizeinbase(mpq_numref(p->re[k]), 2) + mpz_sizeinbase(mpq_denref(p->re[k]), 2);
        if (p->im)
            bits += mpz_sizeinbase(mpq_numref(p->im[k]), 2) +
                    mpz_sizeinbase(mpq_denref(p->im[k]), 2);
    }
    if (bits > 2000000) return 0;
    char *b = NULL, line[64];
    size_t n = 0, cap = 0;
    int ok = 1;
    if (p->var_log2 != 0) {
        snprintf(line, sizeof line, "# variable: t = s / 2^%ld\n", p->var_log2);
        ok = append(&b, &n, &cap, line);
    }
    for (long k = 0; ok && k <= p->degree; k++) {
        ok = append_q(&b, &n, &cap, p->re[k]);
        if (ok && p->im) ok = append(&b, &n, &cap, " ") && append_q(&b, &n, &cap, p->im[k]);
        if (ok) ok = append(&b, &n, &cap, "\n");
    }
    if (!ok) {
        free(b);
        return broke(why, size, "out of memory in the check");
    }
    fiv_qpoly_t q;
    fiv_err_t err = {""};
    char s[640];
    int rc = fiv_poly_parse(&q, b, n, "fuzz-roundtrip.coef", &err);
    free(b);
    if (rc != FIV_OK) return broke(why, size, "coef round trip fails: %s", shown(s, err.msg));
    int bad = 0;
    if (q.degree != p->degree || q.is_complex != p->is_complex || q.var_log2 != p->var_log2 ||
        q.trimmed != 0)
        bad = broke(why, size,
                    "coef round trip: degree %ld/%ld complex %d/%d var %ld/%ld trimmed %ld", q.degree,
                    p->degree, q.is_complex, p->is_complex, q.var_log2, p->var_log2, q.trimmed);
    for (long k = 0; !bad && k <= p->degree; k++)
        if (!mpq_equal(q.re[k], p->re[k]) || (p->im && !mpq_equal(q.im[k], p->im[k])))
            bad = broke(why, size, "coef round trip: coefficient %ld differs", k);
    fiv_qpoly_clear(&q);
    return bad;
}

static int check_poly_ok(const fiv_qpoly_t *p, char *why, size_t size)
{
    if (p->degree < 0 || p->degree > FIV_DEGREE_MAX)
        return broke(why, size, "degree %ld outside 0..FIV_DEGREE_MAX", p->degree);
    if (p->trimmed < 0 || p->degree + p->trimmed > FIV_DEGREE_MAX)
        return broke(why, size, "degree %ld with %ld trimmed", p->degree, p->trimmed);
    if (!p->re) return broke(why, size, "no coefficient array");
    if ((p->is_complex != 0) != (p->im != NULL) || (p->is_complex != 0 && p->is_complex != 1))
        return broke(why, size, "is_complex %d with im %s", p->is_complex, p->im ? "set" : "NULL");
    if (p->var_log2 < -1000000000L || p->var_log2 > 1000000000L)
        return broke(why, size, "var_log2 %ld", p->var_log2);
    mpz_t tmp;
    mpz_init(tmp);
    int bad = 0;
    for (long k = 0; k <= p->degree && !bad; k++) /* every entry 0..degree is readable */
        if (!q_canonical(p->re[k], tmp) || (p->im && !q_canonical(p->im[k], tmp)))
            bad = broke(why, size, "coefficient %ld is not a canonical rational", k);
    mpz_clear(tmp);
    if (bad) return bad;
    if (mpq_sgn(p->re[p->degree]) == 0 && (!p->im || mpq_sgn(p->im[p->degree]) == 0))
        return broke(why, size, "leading coefficient (degree %ld) is zero", p->degree);
    mpc_t c;
    mpc_init2(c, 64);
    fiv_qpoly_get_mpc(c, p, p->degree);
    int finite = mpfr_number_p(mpc_realref(c)) && mpfr_number_p(mpc_imagref(c)) &&
                 mpc_cmp_si_si(c, 0, 0) != 0;
    mpc_clear(c);
    if (!finite) return broke(why, size, "leading coefficient at 64 bits is zero or not finite");
    return check_poly_roundtrip(p, why, size);
}

int fiv_fuzz_check_poly(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    fiv_qpoly_t p;
    fiv_err_t err = {""};
    int rc = fiv_poly_parse(&p, (const char *)data, size, "fuzz.pol", &err);
    if (rc == FIV_OK) {
        int bad = check_poly_ok(&p, why, why_size);
        fiv_qpoly_clear(&p);
        return bad;
    }
    if (rc != FIV_EINPUT && rc != FIV_ENOMEM) return broke(why, why_size, "status %d", rc);
    if (p.re || p.im) return broke(why, why_size, "failure leaves coefficient arrays");
    const char *after;
    if (check_message(&err, "fuzz.pol:", count_lines(data, size), &after, why, why_size)) return 1;
    char s[640];
    if (after[0] != ' ' || after[1] == '\0')
        return broke(why, why_size, "message '%s' is not NAME:LINE: problem", shown(s, err.msg));
    fiv_qpoly_clear(&p); /* harmless after a failure */
    return 0;
}

/* ---- MPSolve .res roots ------------------------------------------------------------------ */

#define RES_PREC 64

static char res_dir[256], res_path[300];

static void res_cleanup(void)
{
    if (res_path[0]) unlink(res_path);
    if (res_dir[0]) rmdir(res_dir);
}

/* A private folder holding the file "fuzz.res" (the reader takes a path, and messages must name
 * it). Created once per process, removed at exit. */
static const char *res_file(void)
{
    if (res_path[0]) return res_path;
    const char *tmp = getenv("TMPDIR");
    snprintf(res_dir, sizeof res_dir, "%s/fiv-fuzz-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    if (!mkdtemp(res_dir)) {
        res_dir[0] = '\0';
        return NULL;
    }
    snprintf(res_path, sizeof res_path, "%s/fuzz.res", res_dir);
    atexit(res_cleanup);
    return res_path;
}

int fiv_fuzz_check_res(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    const char *path = res_file();
    if (!path) return broke(why, why_size, "cannot make a temporary folder");
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0)
        return broke(why, why_size, "cannot write %s", path);
    mpc_t *roots = (mpc_t *)&roots; /* anything but NULL: the reader must set it */
    size_t n = (size_t)-1;
    fiv_err_t err = {""};
    int rc = fiv_res_read(&roots, &n, path, RES_PREC, &err);
    if (rc == FIV_OK) {
        int bad = 0;
        if (n > count_lines(data, size)) bad = broke(why, why_size, "%zu roots from %zu lines", n,
                                                     count_lines(data, size));
        else if (n > 0 && !roots) bad = broke(why, why_size, "%zu roots, array NULL", n);
        for (size_t i = 0; i < n && !bad; i++) {
            mpfr_srcptr re = mpc_realref(roots[i]), im = mpc_imagref(roots[i]);
            if (mpfr_get_prec(re) != RES_PREC || mpfr_get_prec(im) != RES_PREC)
                bad = broke(why, why_size, "root %zu at precision %ld/%ld, asked %d", i,
                            (long)mpfr_get_prec(re), (long)mpfr_get_prec(im), RES_PREC);
            else if (!mpfr_number_p(re) || !mpfr_number_p(im))
                bad = broke(why, why_size, "root %zu is not finite", i);
        }
        fiv_res_free(roots, n);
        return bad;
    }
    if (rc != FIV_EINPUT && rc != FIV_ENOMEM) return broke(why, why_size, "status %d", rc);
    if (roots || n) return broke(why, why_size, "failure leaves %zu roots", n);
    char prefix[320], s[640];
    snprintf(prefix, sizeof prefix, "%s:", path);
    const char *after;
    if (check_message(&err, prefix, count_lines(data, size), &after, why, why_size)) return 1;
    if (after[0] != ' ' || after[1] == '\0')
        return broke(why, why_size, "message '%s' is not NAME:LINE: problem", shown(s, err.msg));
    return 0;
}

/* ---- numeric options --------------------------------------------------------------------- */

static int is_inf_text(const char *s)
{
    return !strcasecmp(s, "inf") || !strcasecmp(s, "+inf") || !strcasecmp(s, "infinity");
}

/* The bytes as an option value (a C string: what follows a NUL byte is not part of it). */
int fiv_fuzz_check_num(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    char *text = malloc(size + 1);
    if (!text) return broke(why, why_size, "out of memory in the check");
    memcpy(text, data, size);
    text[size] = '\0';
    fiv_num_t x, y;
    fiv_err_t err = {""}, err2 = {""};
    char s[640], s2[640];
    int rc = fiv_num_parse(&x, text, &err), rc2 = fiv_num_parse_or_inf(&y, text, &err2), bad = 0;
    if (rc == FIV_OK) {
        if (x.is_inf) bad = broke(why, why_size, "fiv_num_parse gives infinity");
        else if (strcmp(x.text, text) != 0)
            bad = broke(why, why_size, "text '%.80s' kept as '%.80s'", text, x.text);
        else if (strlen(text) >= FIV_NUM_TEXT_MAX)
            bad = broke(why, why_size, "text of %zu characters accepted", strlen(text));
        else bad = check_num_value(&x, 0, "fiv_num_parse", why, why_size);
        if (!bad && (rc2 != FIV_OK || y.d != x.d || y.is_inf || strcmp(y.text, x.text) != 0))
            bad = broke(why, why_size, "fiv_num_parse_or_inf disagrees with fiv_num_parse");
    } else {
        if (rc != FIV_EINPUT) bad = broke(why, why_size, "status %d", rc);
        else bad = check_message(&err, NULL, 0, NULL, why, why_size);
        if (!bad && is_inf_text(text)) {
            if (rc2 != FIV_OK)
                bad = broke(why, why_size, "'%s' refused by fiv_num_parse_or_inf", text);
            else bad = check_num_value(&y, 1, "fiv_num_parse_or_inf", why, why_size);
            if (!bad && !y.is_inf) bad = broke(why, why_size, "'%s' is not infinity", text);
        } else if (!bad) {
            if (rc2 != rc)
                bad = broke(why, why_size, "or_inf accepts what fiv_num_parse refuses");
            else if (strcmp(err.msg, err2.msg) != 0)
                bad = broke(why, why_size, "messages differ: '%s' / '%s'", shown(s, err.msg),
                            shown(s2, err2.msg));
        }
    }
    free(text);
    return bad;
}

/* ---- --modes ----------------------------------------------------------------------------- */

static fiv_table_t table1;
static int table1_read;

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/* The list's names: its comma-separated fields without surrounding blanks. */
static int list_has(const char *list, const char *name)
{
    for (const char *b = list;;) {
        const char *e = strchr(b, ',');
        if (!e) e = b + strlen(b);
        const char *fb = b, *fe = e;
        while (fb < fe && is_blank(*fb)) fb++;
        while (fe > fb && is_blank(fe[-1])) fe--;
        if ((size_t)(fe - fb) == strlen(name) && strncasecmp(fb, name, strlen(name)) == 0) return 1;
        if (!*e) return 0;
        b = e + 1;
    }
}

static int same_num(const fiv_num_t *a, const fiv_num_t *b)
{
    return a->d == b->d && a->is_inf == b->is_inf && strcmp(a->text, b->text) == 0;
}

/* Field by field: memcmp would also compare padding, which an assignment need not copy. */
static int same_mode(const fiv_mode_t *a, const fiv_mode_t *b)
{
    return a->sub == b->sub && a->number == b->number && strcmp(a->name, b->name) == 0 &&
           same_num(&a->f_hz, &b->f_hz) && same_num(&a->a11, &b->a11) &&
           same_num(&a->a12, &b->a12) && same_num(&a->a22, &b->a22) &&
           same_num(&a->zeta, &b->zeta) && a->has_zeta == b->has_zeta;
}

/* A successful selection from Table 1: table modes, unchanged, in the band, each once, in
 * ascending frequency; every mode in the band when the list is empty, else only listed ones and,
 * when the band holds every mode, exactly one per name listed. */
static int check_selection(const fiv_table_t *out, const char *list, double fmin, double fmax,
                           char *why, size_t size)
{
    if (out->n == 0 || !out->modes || out->n > table1.n)
        return broke(why, size, "selection of %zu modes", out->n);
    size_t fields = 1, in_band = 0;
    for (const char *c = list; *c; c++) fields += *c == ',';
    for (size_t i = 0; i < table1.n; i++)
        in_band += table1.modes[i].f_hz.d >= fmin && table1.modes[i].f_hz.d <= fmax;
    int everything = in_band == table1.n;
    if (!list[0] ? out->n != in_band : (everything ? out->n != fields : out->n > fields))
        return broke(why, size, "%zu modes from a list of %zu names (%zu in the band)", out->n,
                     list[0] ? fields : 0, in_band);
    for (size_t i = 0; i < out->n; i++) {
        const fiv_mode_t *m = &out->modes[i];
        size_t j = 0;
        while (j < table1.n && !same_mode(&table1.modes[j], m)) j++;
        if (j == table1.n) return broke(why, size, "selected mode %zu is not a table mode", i);
        if (!(m->f_hz.d >= fmin && m->f_hz.d <= fmax))
            return broke(why, size, "mode %s outside the band", m->name);
        if (i > 0 && out->modes[i - 1].f_hz.d > m->f_hz.d)
            return broke(why, size, "selection not in ascending frequency at %zu", i);
        for (size_t k = 0; k < i; k++)
            if (strcmp(out->modes[k].name, m->name) == 0)
                return broke(why, size, "mode %s selected twice", m->name);
        if (list[0] && !list_has(list, m->name))
            return broke(why, size, "mode %s is not in the list", m->name);
    }
    return 0;
}

/* One selection, checked; *failed says whether it failed, and msg (fiv_err_t-sized) gets its
 * message. */
static int check_select_once(const char *list, double fmin, double fmax, int *failed, char *msg,
                             char *why, size_t size)
{
    fiv_table_t out;
    fiv_err_t err = {""};
    int rc = fiv_table_select(&out, &table1, list, fmin, fmax, &err);
    *failed = rc != FIV_OK;
    if (rc == FIV_OK) {
        int bad = check_selection(&out, list, fmin, fmax, why, size);
        fiv_table_clear(&out);
        return bad;
    }
    strcpy(msg, err.msg);
    if (rc != FIV_EINPUT && rc != FIV_ENOMEM) return broke(why, size, "status %d", rc);
    if (out.modes || out.n) return broke(why, size, "failure leaves %zu modes", out.n);
    if (check_message(&err, NULL, 0, NULL, why, size)) return 1;
    char s[640];
    if (strncmp(err.msg, "--modes: ", 9) != 0 && strncmp(err.msg, "no mode left", 12) != 0)
        return broke(why, size, "message '%s' names neither --modes nor the empty selection",
                     shown(s, err.msg));
    return 0;
}

/* The bytes as the --modes list (a C string), on Table 1, with every frequency and with a band. */
int fiv_fuzz_check_modes(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    if (!table1_read) {
        fiv_err_t err = {""};
        if (fiv_table_default(&table1, &err) != FIV_OK)
            return broke(why, why_size, "Table 1 does not read: %s", err.msg);
        table1_read = 1;
    }
    char *list = malloc(size + 1);
    if (!list) return broke(why, why_size, "out of memory in the check");
    memcpy(list, data, size);
    list[size] = '\0';
    char msg_all[sizeof(fiv_err_t)] = "", msg_band[sizeof(fiv_err_t)] = "";
    int failed_all, failed_band;
    int bad = check_select_once(list, -INFINITY, INFINITY, &failed_all, msg_all, why, why_size);
    if (!bad) bad = check_select_once(list, 500, 5000, &failed_band, msg_band, why, why_size);
    /* The list is checked before the band: a bad list fails both alike. */
    if (!bad && failed_all && (!failed_band || strcmp(msg_all, msg_band) != 0))
        bad = broke(why, why_size,
                    "a list refused with every frequency is not refused alike in a band");
    free(list);
    return bad;
}

/* ---- the roots file of fiv certify ------------------------------------------------------- */

/* Success: at least one root, no more than lines (or, for an array, which may hold several roots on
 * a line, no more than bytes), every root finite at a precision of 53 to FIV_GIVEN_PREC_MAX bits (one
 * precision for both parts), its line in 1..lines and after the previous root's (an array's: not
 * before). Failure: nothing left, and "fuzz.roots:LINE: problem". */
int fiv_fuzz_check_roots(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    fiv_given_roots_t g;
    fiv_err_t err = {""};
    size_t lines = count_lines(data, size);
    int rc = fiv_given_roots_parse(&g, (const char *)data, size, "fuzz.roots", &err), bad = 0;
    int array = memchr(data, '[', size) != NULL; /* only an array puts several roots on a line */
    if (rc == FIV_OK) {
        if (g.n < 1 || (size_t)g.n > (array ? size : lines) || !g.z || !g.line)
            bad = broke(why, why_size, "success with %ld roots from %zu lines", g.n, lines);
        for (long i = 0; i < g.n && !bad; i++) {
            mpfr_srcptr re = mpc_realref(g.z[i]), im = mpc_imagref(g.z[i]);
            mpfr_prec_t p = mpfr_get_prec(re);
            if (p != mpfr_get_prec(im) || p < 53 || p > FIV_GIVEN_PREC_MAX)
                bad = broke(why, why_size, "root %ld at precision %ld/%ld", i, (long)p, (long)mpfr_get_prec(im));
            else if (!mpfr_number_p(re) || !mpfr_number_p(im))
                bad = broke(why, why_size, "root %ld is not finite", i);
            else if (g.line[i] < 1 || (size_t)g.line[i] > lines ||
                     (i > 0 && (g.line[i] < g.line[i - 1] || (!array && g.line[i] == g.line[i - 1]))))
                bad = broke(why, why_size, "root %ld on line %ld (previous %ld, %zu lines)", i, g.line[i],
                            i ? g.line[i - 1] : 0L, lines);
        }
        fiv_given_roots_clear(&g);
        return bad;
    }
    if (rc != FIV_EINPUT && rc != FIV_ENOMEM) return broke(why, why_size, "status %d", rc);
    if (g.n || g.z || g.line) return broke(why, why_size, "failure leaves %ld roots", g.n);
    const char *after;
    if (check_message(&err, "fuzz.roots:", lines, &after, why, why_size)) return 1;
    char s[640];
    if (after[0] != ' ' || after[1] == '\0')
        return broke(why, why_size, "message '%s' is not NAME:LINE: problem", shown(s, err.msg));
    return 0;
}

/* ---- --vary and --sweep ------------------------------------------------------------------ */

static char *c_string(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text) {
        memcpy(text, data, size);
        text[size] = '\0';
    }
    return text;
}

/* Success: a known name, finite LO <= HI in the parameter's domain, and the same range read back
 * from "%s=%.17g:%.17g". Failure: one line starting "--vary: ". */
int fiv_fuzz_check_vary(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    char *text = c_string(data, size);
    if (!text) return broke(why, why_size, "out of memory in the check");
    fiv_vary_t v, w;
    fiv_err_t err = {""};
    int rc = fiv_vary_parse(&v, text, &err), bad = 0;
    if (rc == FIV_OK) {
        const char *n = v.name;
        const fiv_param_t *p = fiv_param_find(n);
        double low = p && p->domain == FIV_DOMAIN_POSITIVE ? nextafter(0, 1) : 0;
        if (!memchr(n, '\0', sizeof v.name) || !p) bad = broke(why, why_size, "name '%.40s' accepted", n);
        else if (strncmp(text, n, strlen(n)) || text[strlen(n)] != '=')
            bad = broke(why, why_size, "name '%s' is not the text's", n);
        else if (!isfinite(v.lo) || !isfinite(v.hi) || v.lo > v.hi)
            bad = broke(why, why_size, "range %g:%g accepted", v.lo, v.hi);
        else if (p->domain != FIV_DOMAIN_FINITE && v.lo < low)
            bad = broke(why, why_size, "%s from %g accepted (%s)", n, v.lo, fiv_param_domain_text(p));
        if (!bad) {
            char again[128];
            fiv_err_t e2;
            snprintf(again, sizeof again, "%s=%.17g:%.17g", n, v.lo, v.hi);
            if (fiv_vary_parse(&w, again, &e2) != FIV_OK || strcmp(w.name, v.name) || w.lo != v.lo || w.hi != v.hi)
                bad = broke(why, why_size, "'%s' does not read back as itself", again);
        }
    } else if (rc != FIV_EINPUT) bad = broke(why, why_size, "status %d", rc);
    else bad = check_message(&err, "--vary: ", 0, NULL, why, why_size);
    free(text);
    return bad;
}

/* Success: a known name, finite LO != HI (both > 0 on a log scale), 2..100000 steps, values from LO
 * exactly to HI exactly, finite and monotone. Failure: one line starting "--sweep: ". */
int fiv_fuzz_check_sweep(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    char *text = c_string(data, size);
    if (!text) return broke(why, why_size, "out of memory in the check");
    fiv_sweep_t s;
    fiv_err_t err = {""};
    int rc = fiv_sweep_parse(&s, text, &err), bad = 0;
    if (rc == FIV_OK) {
        const fiv_param_t *p = fiv_param_find(s.name);
        double low = p && p->domain == FIV_DOMAIN_POSITIVE ? nextafter(0, 1) : 0;
        if (!p) bad = broke(why, why_size, "name '%.40s' accepted", s.name);
        else if (s.log != p->sweep_log) bad = broke(why, why_size, "%s with log = %d", s.name, s.log);
        else if (!isfinite(s.lo) || !isfinite(s.hi) || s.lo == s.hi || (s.log && !(s.lo > 0 && s.hi > 0)) ||
                 (p->domain != FIV_DOMAIN_FINITE && fmin(s.lo, s.hi) < low))
            bad = broke(why, why_size, "%s range %g:%g accepted", s.name, s.lo, s.hi);
        else if (s.steps < 2 || s.steps > 100000) bad = broke(why, why_size, "%ld steps", s.steps);
        else if (fiv_sweep_value(&s, 0) != s.lo || fiv_sweep_value(&s, s.steps - 1) != s.hi)
            bad = broke(why, why_size, "the ends are not LO and HI");
        double dir = s.hi > s.lo ? 1 : -1, prev = s.lo;
        for (long i = 1; i < s.steps && !bad; i++) {
            double x = fiv_sweep_value(&s, i);
            if (!isfinite(x) || dir * (x - prev) < 0)
                bad = broke(why, why_size, "value %ld = %.17g after %.17g (%g to %g)", i, x, prev, s.lo, s.hi);
            prev = x;
        }
    } else if (rc != FIV_EINPUT) bad = broke(why, why_size, "status %d", rc);
    else bad = check_message(&err, "--sweep: ", 0, NULL, why, why_size);
    free(text);
    return bad;
}

/* ---- the plain-data entry point's coefficients ------------------------------------------------ */

/* The texts path: the input's lines (at most 4096), each "RE" or "RE|IM", descending when the first byte is
 * odd; p from fiv_plain_poly_new. On success p is a sane polynomial (check_poly_ok) whose coefficient at each
 * power is the line's exact value, zero above its degree; on failure nothing is returned and the message is
 * one line. */
static int check_plain_texts(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    char *buf = malloc(size + 1);
    const char **re = calloc(4096, sizeof *re), **im = calloc(4096, sizeof *im);
    if (!buf || !re || !im) {
        free(buf), free(re), free(im);
        return 0;
    }
    memcpy(buf, data, size);
    buf[size] = '\0';
    long n = 0;
    int any_im = 0;
    for (char *line = buf; line && n < 4096; n++) {
        char *nl = strchr(line, '\n');
        if (nl) *nl = '\0';
        char *bar = strchr(line, '|');
        if (bar) *bar = '\0', any_im = 1;
        re[n] = line, im[n] = bar ? bar + 1 : NULL;
        line = nl ? nl + 1 : NULL;
    }
    int descending = size > 0 && (data[0] & 1);
    fiv_plain_poly_t *p = (fiv_plain_poly_t *)1;
    fiv_err_t err;
    memset(err.msg, 'x', sizeof err.msg);
    int rc = fiv_plain_poly_new(&p, re, any_im ? im : NULL, n, descending, &err), bad = 0;
    if (rc) {
        if (p) bad = broke(why, why_size, "failed (%d) but returned a polynomial", rc);
        else if (rc != FIV_EINPUT && rc != FIV_ENOMEM) bad = broke(why, why_size, "status %d", rc);
        else bad = check_message(&err, NULL, 0, NULL, why, why_size);
    } else if (!(bad = check_poly_ok(&p->q, why, why_size))) {
        if (p->q.degree > n - 1) bad = broke(why, why_size, "degree %ld from %ld coefficients", p->q.degree, n);
        mpq_t q;
        mpq_init(q);
        for (long k = 0; k < n && !bad; k++) {
            long power = descending ? n - 1 - k : k;
            for (int part = 0; part < 1 + any_im && !bad; part++) {
                const char *t = part ? im[k] : re[k];
                if (!t) mpq_set_ui(q, 0, 1);
                else if (fiv_q_set_decimal(q, t, &err)) bad = broke(why, why_size, "line %ld refused alone, read here", k + 1);
                if (bad) break;
                const mpq_t *have = power > p->q.degree ? NULL : part ? &p->q.im[power] : &p->q.re[power];
                if (have ? !mpq_equal(q, *have) : mpq_sgn(q) != 0)
                    bad = broke(why, why_size, "coefficient of power %ld (%s) is not line %ld's value", power,
                                part ? "im" : "re", k + 1);
            }
        }
        mpq_clear(q);
    }
    if (!rc) fiv_plain_poly_free(p);
    free(buf), free(re), free(im);
    return bad;
}

/* The doubles path: the input as doubles (8 bytes each), the second half the imaginary parts when the last
 * byte is odd. Success exactly when every double is finite and one is nonzero; then each coefficient is its
 * double's exact value. */
static int check_plain_doubles(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    long n = (long)(size / 8);
    double *d = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
    if (!d) return 0;
    if (n) memcpy(d, data, sizeof(double) * (size_t)n);
    int cplx = size > 0 && (data[size - 1] & 1) && n >= 2;
    long m = cplx ? n / 2 : n;
    const double *im = cplx ? d + m : NULL;
    int finite = 1, nonzero = 0;
    for (long k = 0; k < m; k++) {
        finite &= isfinite(d[k]) && (!im || isfinite(im[k]));
        nonzero |= d[k] != 0 || (im && im[k] != 0);
    }
    fiv_plain_poly_t *p = NULL;
    fiv_err_t err;
    int rc = fiv_plain_poly_new_d(&p, d, im, m, 0, &err), bad = 0;
    if ((rc == FIV_OK) != (m > 0 && finite && nonzero))
        bad = broke(why, why_size, "status %d for %ld doubles (finite %d, nonzero %d)", rc, m, finite, nonzero);
    else if (rc) bad = check_message(&err, NULL, 0, NULL, why, why_size);
    else if (!(bad = check_poly_ok(&p->q, why, why_size))) {
        mpq_t q;
        mpq_init(q);
        for (long k = 0; k <= p->q.degree && !bad; k++) {
            mpq_set_d(q, d[k]);
            if (!mpq_equal(q, p->q.re[k])) bad = broke(why, why_size, "coefficient %ld is not its double", k);
        }
        mpq_clear(q);
    }
    fiv_plain_poly_free(p);
    free(d);
    return bad;
}

int fiv_fuzz_check_plain(const uint8_t *data, size_t size, char *why, size_t why_size)
{
    return check_plain_texts(data, size, why, why_size) || check_plain_doubles(data, size, why, why_size);
}

fiv_fuzz_check_fn fiv_fuzz_check_by_name(const char *target)
{
    static const struct { const char *name; fiv_fuzz_check_fn fn; } all[] = {
        {"table", fiv_fuzz_check_table}, {"poly", fiv_fuzz_check_poly},
        {"res", fiv_fuzz_check_res},     {"num", fiv_fuzz_check_num},
        {"modes", fiv_fuzz_check_modes}, {"roots", fiv_fuzz_check_roots},
        {"vary", fiv_fuzz_check_vary},   {"sweep", fiv_fuzz_check_sweep},
        {"plain", fiv_fuzz_check_plain}};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (strcmp(all[i].name, target) == 0) return all[i].fn;
    return NULL;
}
