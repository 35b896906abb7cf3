/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What fiv prints is true as printed: the CSV *text* of `fiv roots` (and of fiv certify's discs) read
 * back with exact rational arithmetic (GMP, a decimal parser of this file's own) against polynomials
 * whose roots are known exactly (rational and Gaussian rational roots with multiplicities, close pairs,
 * clusters, zeros of multiplicity 5) or to 2^-290 (roots of unity, by MPFR), and the paper's E1 against
 * a 60-digit reference solve. Properties of every run:
 *  - every true root lies in some printed disc;
 *  - the disc of an ok row holds exactly one true root, a cluster row's exactly cluster_size (with
 *    multiplicity); a decision closer than the truth's own uncertainty fails the check, never passes it;
 *  - a centre printed 0 holds only the root 0; the digits column is no more than the printed disc
 *    certifies; real no / yes, on_axis yes and stability agree with the printed disc and the truth;
 *  - rows sorted by the printed freq_hz, then growth. */
#include <gmp.h>
#include <math.h>
#include <mpfr.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testutil.h"

/* ---- exact decimals ---- */

/* The exact value of a decimal text ("-1.25e+03", "0", "7"); 1 for "inf", -1 when not a decimal. */
static int parse_decimal(mpq_t q, const char *s)
{
    if (!strcmp(s, "inf")) return 1;
    int neg = *s == '-';
    if (*s == '-' || *s == '+') s++;
    mpz_t m, p;
    mpz_inits(m, p, NULL);
    long frac = 0, digits = 0, e = 0;
    int dot = 0;
    for (; *s && *s != 'e' && *s != 'E'; s++) {
        if (*s == '.' && !dot) {
            dot = 1;
            continue;
        }
        if (*s < '0' || *s > '9') {
            mpz_clears(m, p, NULL);
            return -1;
        }
        mpz_mul_ui(m, m, 10);
        mpz_add_ui(m, m, (unsigned long)(*s - '0'));
        frac += dot, digits++;
    }
    if (*s) {
        char *end;
        e = strtol(s + 1, &end, 10);
        if (*end || end == s + 1) digits = 0;
    }
    if (!digits) {
        mpz_clears(m, p, NULL);
        return -1;
    }
    long x = e - frac;
    mpz_ui_pow_ui(p, 10, (unsigned long)labs(x));
    if (x >= 0) {
        mpz_mul(m, m, p);
        mpq_set_z(q, m);
    } else {
        mpq_set_num(q, m);
        mpq_set_den(q, p);
        mpq_canonicalize(q);
    }
    if (neg) mpq_neg(q, q);
    mpz_clears(m, p, NULL);
    return 0;
}

/* ---- the truth: discs D(w, eps) each holding one root (eps = 0: known exactly) ---- */

typedef struct {
    long n;
    mpq_t *re, *im, *eps;
} truth_t;

static void truth_init(truth_t *t, long n)
{
    t->n = n;
    t->re = malloc(sizeof(mpq_t) * (size_t)n);
    t->im = malloc(sizeof(mpq_t) * (size_t)n);
    t->eps = malloc(sizeof(mpq_t) * (size_t)n);
    for (long k = 0; k < n; k++) mpq_inits(t->re[k], t->im[k], t->eps[k], NULL);
}

static void truth_clear(truth_t *t)
{
    for (long k = 0; k < t->n; k++) mpq_clears(t->re[k], t->im[k], t->eps[k], NULL);
    free(t->re), free(t->im), free(t->eps);
}

/* Roots given as "re im" rationals ("1/3", "-7/5", "0"), each with its multiplicity. */
typedef struct {
    const char *re, *im;
    long mult;
} exact_root_t;

static long exact_truth(truth_t *t, const exact_root_t *r, long nr)
{
    long n = 0;
    for (long k = 0; k < nr; k++) n += r[k].mult;
    truth_init(t, n);
    for (long k = 0, i = 0; k < nr; k++)
        for (long j = 0; j < r[k].mult; j++, i++) {
            mpq_set_str(t->re[i], r[k].re, 10);
            mpq_set_str(t->im[i], r[k].im, 10);
            mpq_canonicalize(t->re[i]);
            mpq_canonicalize(t->im[i]);
        }
    return n;
}

/* Writes prod (s - root) with integer coefficients ("re" or "re im" a line, ascending) to path;
 * returns 1 when the coefficients are complex. */
static int write_poly(const char *path, const truth_t *t)
{
    long n = t->n;
    mpq_t *cr = malloc(sizeof(mpq_t) * (size_t)(n + 1)), *ci = malloc(sizeof(mpq_t) * (size_t)(n + 1));
    for (long k = 0; k <= n; k++) mpq_inits(cr[k], ci[k], NULL);
    mpq_set_ui(cr[0], 1, 1);
    mpq_t a, b;
    mpq_inits(a, b, NULL);
    for (long i = 0; i < n; i++) /* times (s - w): c_k <- c_{k-1} - w c_k, from the top */
        for (long k = i + 1; k >= 0; k--) {
            mpq_mul(a, t->re[i], cr[k]);
            mpq_mul(b, t->im[i], ci[k]);
            mpq_sub(a, a, b); /* Re(w c_k) */
            mpq_t c;
            mpq_init(c);
            mpq_mul(c, t->re[i], ci[k]);
            mpq_mul(b, t->im[i], cr[k]);
            mpq_add(c, c, b); /* Im(w c_k) */
            mpq_neg(cr[k], a);
            mpq_neg(ci[k], c);
            if (k > 0) {
                mpq_add(cr[k], cr[k], cr[k - 1]);
                mpq_add(ci[k], ci[k], ci[k - 1]);
            }
            mpq_clear(c);
        }
    mpz_t l;
    mpz_init_set_ui(l, 1);
    int complex_coef = 0;
    for (long k = 0; k <= n; k++) {
        mpz_lcm(l, l, mpq_denref(cr[k]));
        mpz_lcm(l, l, mpq_denref(ci[k]));
        complex_coef |= mpq_sgn(ci[k]) != 0;
    }
    FILE *f = fopen(path, "w");
    for (long k = 0; f && k <= n; k++) {
        mpq_set_z(a, l);
        mpq_mul(a, a, cr[k]);
        mpq_set_z(b, l);
        mpq_mul(b, b, ci[k]);
        if (complex_coef) gmp_fprintf(f, "%Qd %Qd\n", a, b);
        else gmp_fprintf(f, "%Qd\n", a);
    }
    if (f) fclose(f);
    for (long k = 0; k <= n; k++) mpq_clears(cr[k], ci[k], NULL);
    free(cr), free(ci);
    mpq_clears(a, b, NULL);
    mpz_clear(l);
    return complex_coef;
}

/* ---- the CSV ---- */

typedef struct {
    mpq_t re, im, rad, freq, growth;
    int inf;           /* radius "inf": no disc */
    char status[16], real[16], on_axis[8], stability[16];
    long cluster;
    double digits;
    int zero_centre;   /* printed "0,0" */
} row_t;

typedef struct {
    long n;
    row_t *row;
    int bad;           /* a field that does not parse */
} csv_t;

static int column(char **names, int nn, const char *name)
{
    for (int k = 0; k < nn; k++)
        if (!strcmp(names[k], name)) return k;
    return -1;
}

/* Splits a line at commas in place into at most max fields; returns the count. */
static int split(char *line, char **f, int max)
{
    int n = 0;
    f[n++] = line;
    for (char *p = line; *p && n < max; p++)
        if (*p == ',') *p = '\0', f[n++] = p + 1;
    return n;
}

/* Reads the discs of the columns (re, im, radius) named; the other columns when present. */
static void csv_read(csv_t *c, const char *text, const char *cre, const char *cim, const char *crad)
{
    char *copy = strdup(text), *save = NULL, *fields[64], *names[64];
    c->n = 0;
    c->bad = 0;
    c->row = calloc(strlen(text) / 8 + 2, sizeof(row_t));
    char *line = strtok_r(copy, "\n", &save);
    int nn = line ? split(line, names, 64) : 0;
    int i_re = column(names, nn, cre), i_im = column(names, nn, cim), i_rad = column(names, nn, crad),
        i_st = column(names, nn, "status"), i_cl = column(names, nn, "cluster_size"), i_dg = column(names, nn, "digits"),
        i_real = column(names, nn, "real"), i_ax = column(names, nn, "on_axis"), i_stab = column(names, nn, "stability"),
        i_f = column(names, nn, "freq_hz"), i_g = column(names, nn, "growth");
    if (i_re < 0 || i_im < 0 || i_rad < 0) c->bad = 1;
    while (!c->bad && (line = strtok_r(NULL, "\n", &save))) {
        int nf = split(line, fields, 64);
        if (nf != nn) {
            c->bad = 1;
            break;
        }
        row_t *r = &c->row[c->n++];
        mpq_inits(r->re, r->im, r->rad, r->freq, r->growth, NULL);
        if (parse_decimal(r->re, fields[i_re]) || parse_decimal(r->im, fields[i_im])) c->bad = 1;
        int pr = parse_decimal(r->rad, fields[i_rad]);
        r->inf = pr == 1;
        if (pr < 0) c->bad = 1;
        r->zero_centre = !strcmp(fields[i_re], "0") && !strcmp(fields[i_im], "0");
        snprintf(r->status, sizeof r->status, "%s", i_st >= 0 ? fields[i_st] : "");
        snprintf(r->real, sizeof r->real, "%s", i_real >= 0 ? fields[i_real] : "");
        snprintf(r->on_axis, sizeof r->on_axis, "%s", i_ax >= 0 ? fields[i_ax] : "");
        snprintf(r->stability, sizeof r->stability, "%s", i_stab >= 0 ? fields[i_stab] : "");
        r->cluster = i_cl >= 0 ? atol(fields[i_cl]) : 1;
        r->digits = i_dg >= 0 ? atof(fields[i_dg]) : 0;
        if (i_f >= 0 && parse_decimal(r->freq, fields[i_f])) c->bad = 1;
        if (i_g >= 0 && parse_decimal(r->growth, fields[i_g])) c->bad = 1;
    }
    free(copy);
}

static void csv_clear(csv_t *c)
{
    for (long i = 0; i < c->n; i++) mpq_clears(c->row[i].re, c->row[i].im, c->row[i].rad, c->row[i].freq,
                                               c->row[i].growth, NULL);
    free(c->row);
}

/* Where true root k lies against row i's disc: 1 surely inside, 0 surely outside, -1 undecided (the
 * truth's own uncertainty straddles the boundary). */
static int inside(const row_t *r, const truth_t *t, long k)
{
    if (r->inf) return 1;
    mpq_t d, x, lim;
    mpq_inits(d, x, lim, NULL);
    mpq_sub(x, t->re[k], r->re);
    mpq_mul(d, x, x);
    mpq_sub(x, t->im[k], r->im);
    mpq_mul(x, x, x);
    mpq_add(d, d, x); /* |w - c|^2 */
    int out;
    mpq_add(lim, r->rad, t->eps[k]);
    mpq_mul(lim, lim, lim);
    if (mpq_cmp(d, lim) > 0) out = 0;
    else {
        mpq_sub(lim, r->rad, t->eps[k]);
        int sure = mpq_sgn(lim) >= 0;
        mpq_mul(lim, lim, lim);
        out = sure && mpq_cmp(d, lim) <= 0 ? 1 : -1;
    }
    mpq_clears(d, x, lim, NULL);
    return out;
}

/* |Im c| > R (the printed disc misses the real axis), or the same for Re c with stable/unstable. */
static int part_beyond(const mpq_t part, const mpq_t rad, int sign)
{
    mpq_t x;
    mpq_init(x);
    mpq_set(x, part);
    if (sign < 0) mpq_neg(x, x);
    if (sign == 0 && mpq_sgn(x) < 0) mpq_neg(x, x);
    int b = mpq_cmp(x, rad) > 0;
    mpq_clear(x);
    return b;
}

/* The properties of the file comment, for a roots CSV (roots = 1) or the (re, im, radius) discs of any
 * CSV (roots = 0: containment and the zero-centre rule only). */
static void check_csv(fiv_test_t *t, const char *what, const csv_t *c, const truth_t *tr, int roots)
{
    FIV_CHECK(t, !c->bad && c->n > 0, "%s: the CSV does not parse", what);
    if (c->bad) return;
    if (roots) FIV_CHECK(t, c->n == tr->n, "%s: %ld rows for %ld roots", what, c->n, tr->n);
    long missed = 0, undecided = 0, badcount = 0, badzero = 0, baddigits = 0, badreal = 0, badaxis = 0,
         badstab = 0, order = 0;
    for (long k = 0; k < tr->n; k++) {
        int found = 0;
        for (long i = 0; i < c->n && !found; i++) found = inside(&c->row[i], tr, k) == 1;
        missed += !found;
    }
    mpq_t a, b, p;
    mpq_inits(a, b, p, NULL);
    for (long i = 0; i < c->n; i++) {
        const row_t *r = &c->row[i];
        long held = 0, nonzero = 0, nonreal = 0, offaxis = 0;
        for (long k = 0; k < tr->n; k++) {
            int in = inside(r, tr, k);
            if (in < 0) undecided++;
            if (in != 1) continue;
            held++; /* surely nonzero, non-real, off the axis: a part beyond the truth's own error */
            nonzero += part_beyond(tr->re[k], tr->eps[k], 0) || part_beyond(tr->im[k], tr->eps[k], 0);
            nonreal += part_beyond(tr->im[k], tr->eps[k], 0);
            offaxis += part_beyond(tr->re[k], tr->eps[k], 0);
        }
        if (r->zero_centre) badzero += nonzero > 0 || held == 0;
        if (!roots) continue;
        if (!strcmp(r->status, "ok")) badcount += held != 1;
        if (!strcmp(r->status, "cluster")) badcount += held != r->cluster;
        if (r->digits >= 9999) baddigits += mpq_sgn(r->rad) != 0;
        else if (mpq_sgn(r->rad) > 0 && r->digits >= 1) { /* R (10^k + 1) <= |c|, k = floor(digits) */
            mpz_t e;
            mpz_init(e);
            mpz_ui_pow_ui(e, 10, (unsigned long)floor(r->digits));
            mpz_add_ui(e, e, 1);
            mpq_set_z(p, e);
            mpq_mul(p, p, r->rad);
            mpq_mul(p, p, p);
            mpq_mul(a, r->re, r->re);
            mpq_mul(b, r->im, r->im);
            mpq_add(a, a, b);
            baddigits += mpq_cmp(p, a) > 0;
            mpz_clear(e);
        }
        if (!strcmp(r->real, "no")) badreal += !part_beyond(r->im, r->rad, 0);
        if (!strcmp(r->real, "yes")) badreal += nonreal > 0;
        if (!strcmp(r->on_axis, "yes")) badaxis += mpq_sgn(r->re) != 0 || offaxis > 0;
        int unst = part_beyond(r->re, r->rad, 1), stab = part_beyond(r->re, r->rad, -1);
        if (!r->inf && r->stability[0])
            badstab += strcmp(r->stability, unst ? "unstable" : stab ? "stable" : "marginal") != 0;
        if (i > 0) {
            const row_t *q = &c->row[i - 1];
            int cf = mpq_cmp(q->freq, r->freq);
            order += cf > 0 || (cf == 0 && mpq_cmp(q->growth, r->growth) > 0);
        }
    }
    mpq_clears(a, b, p, NULL);
    FIV_CHECK(t, missed == 0, "%s: %ld true roots in no printed disc", what, missed);
    FIV_CHECK(t, undecided == 0, "%s: %ld (root, disc) pairs closer than the truth's own error", what, undecided);
    FIV_CHECK(t, badcount == 0, "%s: %ld ok/cluster discs holding another count of roots", what, badcount);
    FIV_CHECK(t, badzero == 0, "%s: %ld centres printed 0 that hold a nonzero root", what, badzero);
    FIV_CHECK(t, baddigits == 0, "%s: %ld digits columns above what the printed disc certifies", what, baddigits);
    FIV_CHECK(t, badreal == 0, "%s: %ld real columns contradicted", what, badreal);
    FIV_CHECK(t, badaxis == 0, "%s: %ld on_axis rows not on the axis", what, badaxis);
    FIV_CHECK(t, badstab == 0, "%s: %ld stability columns not those of the printed disc", what, badstab);
    FIV_CHECK(t, order == 0, "%s: %ld rows out of (freq_hz, growth) order", what, order);
}

/* Runs cmd; its stdout (malloc'd) and exit status. */
static char *run(const char *cmd, int *rc)
{
    char *out = NULL, *err = NULL;
    *rc = fiv_test_run(cmd, &out, &err);
    free(err);
    return out;
}

static void check_roots_run(fiv_test_t *t, const char *label, const char *args, const truth_t *tr)
{
    char cmd[1024], what[256];
    snprintf(cmd, sizeof cmd, "%s roots %s", FIV_BINARY, args);
    snprintf(what, sizeof what, "%s: fiv roots %s", label, args);
    int rc;
    char *out = run(cmd, &rc);
    FIV_CHECK(t, rc == 0 || rc == 1, "%s: exit %d", what, rc);
    csv_t c;
    csv_read(&c, out ? out : "", "re", "im", "radius");
    check_csv(t, what, &c, tr, 1);
    csv_clear(&c);
    free(out);
}

/* ---- the polynomials ---- */

typedef struct {
    const char *name;
    exact_root_t roots[12];
    long nroots;
} case_t;

static const case_t cases[] = {
    {"rational", {{"1/3", "0", 2}, {"-7/5", "0", 1}, {"22/7", "0", 3}, {"1/1000", "0", 1}, {"-250", "0", 1}}, 5},
    {"gaussian", {{"1/2", "3/4", 1}, {"-2/3", "-1/5", 1}, {"5", "0", 1}, {"0", "1", 1}, {"0", "-1/7", 2}}, 5},
    {"close_pair", {{"1", "0", 1}, {"1000000000001/1000000000000", "0", 1}, {"3", "0", 1}, {"-1/2", "0", 1}}, 4},
    {"cluster", {{"1/7", "0", 4}, {"-2", "0", 1}, {"3", "0", 1}}, 3},
    {"zeros5", {{"0", "0", 5}, {"3/2", "0", 1}, {"-1/4", "0", 1}, {"0", "1", 1}, {"0", "-1", 1}}, 5},
    {"x5_x-1_x+2", {{"0", "0", 5}, {"1", "0", 1}, {"-2", "0", 1}}, 3},
    {"near_axis", {{"2", "1/1000000000000000000000000000000", 1}, {"2", "-1/1000000000000000000000000000000", 1},
                   {"-1", "0", 1}, {"3", "4", 1}, {"3", "-4", 1}}, 5},
    {"even", {{"0", "1", 1}, {"0", "-1", 1}, {"0", "2", 1}, {"0", "-2", 1}, {"1", "2", 1}, {"1", "-2", 1},
              {"-1", "2", 1}, {"-1", "-2", 1}}, 8},
};

static void test_exact_polynomials(fiv_test_t *t, const char *dir)
{
    static const char *const methods[] = {"aberth", "double", "gsl"};
    static const long digits[] = {4, 16, 40};
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        truth_t tr;
        exact_truth(&tr, cases[c].roots, cases[c].nroots);
        char path[512], args[700];
        snprintf(path, sizeof path, "%s/%s.txt", dir, cases[c].name);
        int complex_coef = write_poly(path, &tr);
        for (int m = 0; m < 3; m++) {
            if (complex_coef && m == 2) continue; /* GSL solves real polynomials only */
            for (int d = 0; d < 3; d++) {
                snprintf(args, sizeof args, "--poly %s --method %s --digits %ld", path, methods[m], digits[d]);
                check_roots_run(t, cases[c].name, args, &tr);
            }
        }
        truth_clear(&tr);
    }
}

/* x^12 - 1: the roots exp(2 pi i k / 12) to 2^-290 by MPFR at 320 bits (each part within 2^-300). */
static void test_roots_of_unity(fiv_test_t *t, const char *dir)
{
    const long n = 12;
    truth_t tr;
    truth_init(&tr, n);
    mpfr_t a, s, c;
    mpfr_inits2(320, a, s, c, (mpfr_ptr)0);
    for (long k = 0; k < n; k++) {
        mpfr_const_pi(a, MPFR_RNDN);
        mpfr_mul_si(a, a, 2 * k, MPFR_RNDN);
        mpfr_div_si(a, a, n, MPFR_RNDN);
        mpfr_sin_cos(s, c, a, MPFR_RNDN);
        mpfr_get_q(tr.re[k], c);
        mpfr_get_q(tr.im[k], s);
        mpq_set_ui(tr.eps[k], 1, 1);
        mpq_div_2exp(tr.eps[k], tr.eps[k], 290);
    }
    mpfr_clears(a, s, c, (mpfr_ptr)0);
    char path[512], args[700];
    snprintf(path, sizeof path, "%s/unity12.txt", dir);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "-1\n");
        for (long k = 1; k < n; k++) fprintf(f, "0\n");
        fprintf(f, "1\n");
        fclose(f);
    }
    static const char *const methods[] = {"aberth", "double", "gsl"};
    static const long digits[] = {4, 16, 40};
    for (int m = 0; m < 3; m++)
        for (int d = 0; d < 3; d++) {
            snprintf(args, sizeof args, "--poly %s --method %s --digits %ld", path, methods[m], digits[d]);
            check_roots_run(t, "unity12", args, &tr);
        }
    truth_clear(&tr);
}

/* x^5 (x - 1)(x + 2): the five zero rows one cluster of five, as the 5-fold root x = 1 of (x - 1)^5 is. */
static void test_zero_cluster(fiv_test_t *t, const char *dir)
{
    char cmd[1024], path[512];
    snprintf(path, sizeof path, "%s/x5_x-1_x+2.txt", dir);
    static const char *const methods[] = {"aberth", "double", "gsl"};
    for (int m = 0; m < 3; m++) {
        snprintf(cmd, sizeof cmd, "%s roots --poly %s --method %s", FIV_BINARY, path, methods[m]);
        int rc;
        char *out = run(cmd, &rc);
        csv_t c;
        csv_read(&c, out ? out : "", "re", "im", "radius");
        long zeros = 0, consistent = 0;
        for (long i = 0; i < c.n; i++)
            if (c.row[i].zero_centre) zeros++, consistent += !strcmp(c.row[i].status, "cluster") && c.row[i].cluster == 5;
        FIV_CHECK(t, rc == 0 && zeros == 5 && consistent == 5,
                  "x^5 (x-1)(x+2), %s: exit %d, %ld zero rows, %ld of them cluster of 5", methods[m], rc, zeros, consistent);
        csv_clear(&c);
        free(out);
    }
}

/* prod (x - 10^k), k = -30..30, integer coefficients: GSL cannot take it in double (it used to crash
 * fiv); the run ends with an honest one-line message, or with rows whose discs hold. */
static void test_gsl_hostile(fiv_test_t *t, const char *dir)
{
    exact_root_t r[61];
    char text[61][80];
    for (int k = -30; k <= 30; k++) {
        snprintf(text[k + 30], sizeof text[0], k >= 0 ? "1%0*d" : "1/1%0*d", abs(k), 0);
        if (k == 0) snprintf(text[30], sizeof text[0], "1");
        r[k + 30] = (exact_root_t){text[k + 30], "0", 1};
    }
    truth_t tr;
    exact_truth(&tr, r, 61);
    char path[512], cmd[1024];
    snprintf(path, sizeof path, "%s/pow10.txt", dir);
    write_poly(path, &tr);
    snprintf(cmd, sizeof cmd, "%s roots --poly %s --method gsl", FIV_BINARY, path);
    char *out = NULL, *err = NULL;
    int rc = fiv_test_run(cmd, &out, &err);
    FIV_CHECK(t, rc >= 0 && rc <= 2, "GSL on prod (x - 10^k): exit %d (a signal is > 128)", rc);
    if (out && out[0]) {
        csv_t c;
        csv_read(&c, out, "re", "im", "radius");
        check_csv(t, "GSL on prod (x - 10^k)", &c, &tr, 1);
        csv_clear(&c);
    } else {
        long lines = 0;
        for (const char *p = err ? err : ""; *p; p++) lines += *p == '\n';
        FIV_CHECK(t, rc == 1 && lines == 1 && strstr(err, "GSL"), "GSL on prod (x - 10^k): exit %d, message '%s'",
                  rc, err ? err : "");
    }
    free(out), free(err);
    snprintf(cmd, sizeof cmd, "--poly %s --method aberth", path);
    check_roots_run(t, "pow10", cmd, &tr);
    truth_clear(&tr);
}

/* fiv certify's discs: the given values' (re, im, radius) and the true roots' (true_re, true_im,
 * true_radius) each hold a true root, as printed. */
static void test_certify_columns(fiv_test_t *t, const char *dir)
{
    static const size_t which[] = {0, 1, 2, 3, 4};
    for (size_t w = 0; w < sizeof which / sizeof *which; w++) {
        const case_t *cs = &cases[which[w]];
        truth_t tr;
        exact_truth(&tr, cs->roots, cs->nroots);
        char poly[512], given[512], cmd[1400], what[200];
        snprintf(poly, sizeof poly, "%s/%s.txt", dir, cs->name);
        snprintf(given, sizeof given, "%s/%s_given.csv", dir, cs->name);
        write_poly(poly, &tr);
        snprintf(cmd, sizeof cmd, "%s roots --poly %s --method aberth --digits 4", FIV_BINARY, poly);
        int rc;
        char *roots = run(cmd, &rc); /* 6 digits of each root: values a program might give */
        FILE *f = fopen(given, "w");
        if (f) fputs(roots ? roots : "", f), fclose(f);
        free(roots);
        snprintf(cmd, sizeof cmd, "%s certify --poly %s --roots %s", FIV_BINARY, poly, given);
        char *out = run(cmd, &rc);
        FIV_CHECK(t, rc == 0 || rc == 1, "certify %s: exit %d", cs->name, rc);
        csv_t c;
        snprintf(what, sizeof what, "certify %s: true_re, true_im, true_radius", cs->name);
        csv_read(&c, out ? out : "", "true_re", "true_im", "true_radius");
        check_csv(t, what, &c, &tr, 0);
        csv_clear(&c);
        snprintf(what, sizeof what, "certify %s: re, im, radius", cs->name);
        csv_read(&c, out ? out : "", "re", "im", "radius");
        check_csv(t, what, &c, &tr, 0);
        csv_clear(&c);
        free(out);
        truth_clear(&tr);
    }
}

/* The paper's p_E1 (Table 1, kn = kt = 2e6, epsN0 = 10) at 16 digits, each method, against a 60-digit
 * solve: its discs, widened by 1e-50 of each root so that even a reference misprinted in its last
 * digits decides nothing wrongly, are the truth. */
static void test_e1_reference(fiv_test_t *t)
{
    const char *model = "--function E1 --mu 0.5 --kn 2e6 --epsN0 10";
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s roots %s --digits 60", FIV_BINARY, model);
    int rc;
    char *out = run(cmd, &rc);
    csv_t ref;
    csv_read(&ref, out ? out : "", "re", "im", "radius");
    free(out);
    FIV_CHECK(t, rc == 0 && !ref.bad && ref.n == 65, "E1 reference: exit %d, %ld rows", rc, ref.n);
    if (rc || ref.bad || ref.n != 65) {
        csv_clear(&ref);
        return;
    }
    truth_t tr;
    truth_init(&tr, ref.n);
    mpq_t m;
    mpq_init(m);
    for (long k = 0; k < ref.n; k++) {
        mpq_set(tr.re[k], ref.row[k].re);
        mpq_set(tr.im[k], ref.row[k].im);
        mpq_abs(m, tr.re[k]); /* |re| + |im| >= |c| */
        mpq_set(tr.eps[k], tr.im[k]);
        mpq_abs(tr.eps[k], tr.eps[k]);
        mpq_add(m, m, tr.eps[k]);
        mpq_set_str(tr.eps[k], "1/100000000000000000000000000000000000000000000000000", 10);
        mpq_mul(tr.eps[k], tr.eps[k], m);
        mpq_add(tr.eps[k], tr.eps[k], ref.row[k].rad);
    }
    mpq_clear(m);
    csv_clear(&ref);
    static const char *const methods[] = {"aberth", "modal", "double", "gsl"};
    for (int k = 0; k < 4; k++) {
        char args[300];
        snprintf(args, sizeof args, "%s --method %s --digits 16", model, methods[k]);
        check_roots_run(t, "E1", args, &tr);
    }
    truth_clear(&tr);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_printed");
    char dir[] = "/tmp/fiv_printed_XXXXXX";
    if (!mkdtemp(dir)) return fiv_test_skip(&t, "no temporary folder");
    test_exact_polynomials(&t, dir);
    test_roots_of_unity(&t, dir);
    test_zero_cluster(&t, dir);
    test_gsl_hostile(&t, dir);
    test_certify_columns(&t, dir);
    test_e1_reference(&t);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) fprintf(stderr, "test_printed: could not remove %s\n", dir);
    return fiv_test_end(&t);
}
