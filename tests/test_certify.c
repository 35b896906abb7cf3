/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of certifying given roots (certify.h) and of reading them (rootsfile.h): known roots
 * perturbed by known relative amounts, dropped, duplicated, sign-swapped and extra values, clusters,
 * zero roots, and the paper's E1 with GSL's companion-matrix roots of its double-rounded coefficients. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fiv/certify.h"
#include "fiv/charpoly.h"
#include "fiv/eval_poly.h"
#include "fiv/rootsfile.h"
#include "fiv/sources.h"
#include "testutil.h"

/* Certifies the double values z against prod (s - r_i), taken as exact (no exact model). */
static int certify_roots(fiv_cert_t *c, const double complex *r, long nr, const double complex *z, long n)
{
    fiv_cpoly_t p;
    fiv_test_poly_from_roots(&p, r, nr, 64 * (nr + 2));
    fiv_fixed_source_t fs;
    fiv_coef_source_t src;
    fiv_fixed_source_init(&fs, &src, &p, "roots test");
    fiv_cpoly_clear(&p);
    fiv_eval_t ev;
    fiv_err_t err;
    int rc = fiv_eval_poly_init(&ev, &src, &err);
    mpc_t *g = malloc(sizeof(mpc_t) * (size_t)(n > 0 ? n : 1));
    for (long i = 0; i < n; i++) mpc_init2(g[i], 53), mpc_set_dc(g[i], z[i], MPC_RNDNN);
    fiv_cert_opts_t o;
    fiv_cert_opts_default(&o);
    if (!rc) rc = _fiv_certify(c, &ev, NULL, g, n, &o, &err);
    if (rc) fprintf(stderr, "fiv_certify: %s\n", err.msg);
    for (long i = 0; i < n; i++) mpc_clear(g[i]);
    free(g);
    fiv_eval_clear(&ev);
    fiv_fixed_source_clear(&fs);
    return rc;
}

/* floor(-log10(|z - r| / |r|)) of the double z, exactly enough, clipped to [0, 17]. */
static long true_digits(double complex z, double complex r)
{
    mpc_t a, b;
    mpfr_t e, m;
    mpc_init2(a, 256);
    mpc_init2(b, 256);
    mpfr_inits2(256, e, m, (mpfr_ptr)0);
    mpc_set_dc(a, z, MPC_RNDNN);
    mpc_set_dc(b, r, MPC_RNDNN);
    mpc_sub(a, a, b, MPC_RNDNN);
    mpc_abs(e, a, MPFR_RNDN);
    mpc_abs(m, b, MPFR_RNDN);
    long d = 17;
    if (!mpfr_zero_p(e)) {
        mpfr_div(e, e, m, MPFR_RNDN);
        mpfr_log10(e, e, MPFR_RNDN);
        double x = floor(-mpfr_get_d(e, MPFR_RNDN));
        d = x < 0 ? 0 : x > 17 ? 17 : (long)x;
    }
    mpc_clear(a);
    mpc_clear(b);
    mpfr_clears(e, m, (mpfr_ptr)0);
    return d;
}

/* n roots, moduli log-uniform in [0.1, 100], pairwise at least 5% of the larger modulus apart; with
 * real_coefs, in conjugate pairs (and one real root when n is odd). */
static void random_roots(fiv_test_t *t, double complex *r, long n, int real_coefs)
{
    for (long i = 0; i < n;) {
        double mod = fiv_test_loguniform(t, 0.1, 100), ang = fiv_test_uniform(t, 0, FIV_TWO_PI);
        int pair = real_coefs && i + 1 < n, real = real_coefs && !pair;
        double complex z = real ? (ang < FIV_PI ? mod : -mod) : mod * cexp(I * ang);
        if (pair && fabs(cimag(z)) < 0.05 * mod) continue;
        int far = 1;
        for (long j = 0; j < i && far; j++) far = cabs(z - r[j]) > 0.05 * fmax(mod, cabs(r[j]));
        if (pair) far = far && cabs(z - conj(z)) > 0.05 * mod;
        if (!far) continue;
        r[i++] = z;
        if (pair) r[i++] = conj(z);
    }
}

/* ---- the roots file ---- */

static int parse(fiv_given_roots_t *g, const char *text, fiv_err_t *err)
{
    return fiv_given_roots_parse(g, text, strlen(text), "r.txt", err);
}

static void test_rootsfile(fiv_test_t *t)
{
    fiv_given_roots_t g;
    fiv_err_t err;
    int rc = parse(&g, "# roots\n1.5 -2\n\n  3e2,4  # a comment\n-0.25\t0.125\n", &err);
    FIV_CHECK(t, rc == 0 && g.n == 3, "plain file: rc %d n %ld", rc, g.n);
    if (!rc) {
        FIV_CHECK(t, mpfr_cmp_d(mpc_realref(g.z[1]), 300) == 0 && mpfr_cmp_d(mpc_imagref(g.z[1]), 4) == 0,
                  "re,im read");
        FIV_CHECK(t, g.line[0] == 2 && g.line[1] == 4 && g.line[2] == 5, "lines %ld %ld %ld", g.line[0],
                  g.line[1], g.line[2]);
        /* a double printed with 17 digits comes back exactly */
        FIV_CHECK(t, mpfr_cmp_d(mpc_realref(g.z[2]), -0.25) == 0, "exact");
        fiv_given_roots_clear(&g);
    }
    rc = parse(&g, "0.1000000000000000055511151231257827 0.1\n", &err);
    FIV_CHECK(t, rc == 0 && mpfr_get_prec(mpc_realref(g.z[0])) > 53, "long decimals keep their precision");
    if (!rc) fiv_given_roots_clear(&g);
    /* what fiv roots writes: a header, ten columns, 0 for a part within the radius */
    rc = parse(&g, "re,im,radius,cond,freq_hz,growth,status,digits,cluster_size,real\n"
                   "-1.5,0,1e-20,1,0,-1.5,ok,20.0,1,yes\n0,4.0e+04,1.3e+02,3e11,6.3e+03,0,cluster,2.5,2,no\n",
               &err);
    FIV_CHECK(t, rc == 0 && g.n == 2, "fiv roots CSV: rc %d %s", rc, rc ? err.msg : "");
    if (!rc) {
        FIV_CHECK(t, mpfr_cmp_d(mpc_imagref(g.z[1]), 4e4) == 0 && mpfr_zero_p(mpc_realref(g.z[1])), "CSV values");
        fiv_given_roots_clear(&g);
    }
    /* one real root a line (np.savetxt of a real array): imaginary parts 0 */
    rc = parse(&g, "7\n-2.5e-3\n", &err);
    FIV_CHECK(t, rc == 0 && g.n == 2 && mpfr_cmp_si(mpc_realref(g.z[0]), 7) == 0 && mpfr_zero_p(mpc_imagref(g.z[0])) &&
                     mpfr_cmp_d(mpc_realref(g.z[1]), -2.5e-3) == 0 && mpfr_zero_p(mpc_imagref(g.z[1])),
              "one column: real roots");
    if (!rc) fiv_given_roots_clear(&g);
    rc = parse(&g, "re im\n1 2\n3 4\n", &err);
    FIV_CHECK(t, rc == 0 && g.n == 2, "whitespace header");
    if (!rc) fiv_given_roots_clear(&g);

    static const struct { const char *text, *msg; } bad[] = {
        {"1 2\n3 abc\n", "r.txt:2: 'abc' is not a number"},
        {"1 2\n\n1 2 3\n", "r.txt:3: expected two numbers"},
        {"7\n8 1\n", "r.txt:2: expected one real root per line, as line 1 has"}, /* one column, one form */
        {"1,2,3\n", "r.txt:1: expected two numbers"},
        {"1 nan\n", "r.txt:1: 'nan' is not a number"},
        {"1 1e999999999999\n", "r.txt:1: '1e999999999999' is not a finite number"},
        {"re,im,x\n1,2,3\n1,2\n", "r.txt:3: 2 fields, the header on line 1 has 3"},
        {"re,im\n,2\n", "r.txt:2: empty re field"},
        {"re,x\n1,2\n", "r.txt:1: the header has no im column"},
        {"", "r.txt:1: empty file"},
        {"# only\n\n# comments\n", "r.txt:3: no roots given"},
        {"1 2\nre,im\n", "r.txt:2: 're' is not a number"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        rc = parse(&g, bad[k].text, &err);
        FIV_CHECK(t, rc == FIV_EINPUT && !strncmp(err.msg, bad[k].msg, strlen(bad[k].msg)) &&
                         !strchr(err.msg, '\n'),
                  "bad input %zu: got rc %d '%s', expected '%s'", k, rc, rc ? err.msg : "", bad[k].msg);
    }
    rc = fiv_given_roots_parse(&g, "1 2\n3\0 4\n", 8, "r.txt", &err);
    FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "r.txt:2: NUL"), "NUL byte: %s", err.msg);
    rc = fiv_given_roots_read(&g, "/nonexistent/roots.txt", &err);
    FIV_CHECK(t, rc == FIV_EINPUT && strstr(err.msg, "/nonexistent/roots.txt:1: cannot open"), "%s", err.msg);
}

/* Property: each form other programs write is read as the roots it prints, each value exact to its
 * digits, with the line it came from: MPSolve's default output and .res "(re, im)", its -Ob and -Og
 * columns, Python's and numpy's complex repr, numpy's printed arrays and repr (padded, wrapped,
 * real), Python's lists, Octave's and MATLAB's a + bi; a UTF-8 byte order mark is skipped. */
static void test_rootsfile_forms(fiv_test_t *t)
{
    static const struct {
        const char *what, *text;
        long n;
        double re[6], im[6];
        long line[6];
    } good[] = {
        {"MPSolve default", "(0.1e1, 0.e-32)\n(-0.15e2, -0.48e1)\n", 2, {1, -15}, {0, -4.8}, {1, 2}},
        {"MPSolve -Og", " 1.00000000000000e+000\t 0.59811973756280e-032\n-2.5e+000\t-1e+000\n", 2, {1, -2.5},
         {0.59811973756280e-32, -1}, {1, 2}},
        {"Python repr", "(1+2j)\n2j\n(-0-0j)\n(1e+20-1e-05j)\n-0j\n(1.5+0J)\n", 6, {1, 0, 0, 1e20, 0, 1.5},
         {2, 2, 0, -1e-5, 0, 0}, {1, 2, 3, 4, 5, 6}},
        {"numpy savetxt", " (1.000000000000000000e+00+2.000000000000000000e+00j)\n"
                          " (-3.500000000000000000e+00-1.000000000000000000e+01j)\n",
         2, {1, -3.5}, {2, -10}, {1, 2}},
        {"numpy printed, wrapped", "[ 1.0e+00+2.e+00j -3.5e+00-1.e+01j  0.0e+00+2.e+00j\n  1.0e+20+1.e-05j]\n", 4,
         {1, -3.5, 0, 1e20}, {2, -10, 2, 1e-5}, {1, 1, 1, 2}},
        {"numpy printed, padded", "[-100. +0.j           50.+86.60254038j   50.-86.60254038j]\n", 3, {-100, 50, 50},
         {0, 86.60254038, -86.60254038}, {1, 1, 1}},
        {"numpy repr", "array([ 1.0e+00+2.e+00j, -3.5e+00-1.e+01j,\n       -0.0e+00+0.e+00j])\n", 3,
         {1, -3.5, 0}, {2, -10, 0}, {1, 1, 2}},
        {"numpy repr with dtype", "array([1.+0.j, 2.5-1.j], dtype=complex64)\n", 2, {1, 2.5}, {0, -1}, {1, 1}},
        {"numpy real array", "[3. 2. -1.]\n", 3, {3, 2, -1}, {0, 0, 0}, {1, 1, 1}},
        {"numpy real repr", "array([-2., -1.])\n", 2, {-2, -1}, {0, 0}, {1, 1}},
        {"Python list", "[(1+2j), 2j,\n (-3-4j)]\n", 3, {1, 0, -3}, {2, 2, -4}, {1, 1, 2}},
        {"Octave format long", "  -1.000000000000000 + 1.414213562373095i\n  -1.000000000000000 - 1.414213562373095i\n",
         2, {-1, -1}, {1.414213562373095, -1.414213562373095}, {1, 2}},
        {"Octave short and dlmwrite", "  -0 + 1i\n   2.5000e+00 - 1.0000e-03i\n3i\n-2+1i\n1.5+ 2I\n", 5,
         {0, 2.5, 0, -2, 1.5}, {1, -1e-3, 3, 1, 2}, {1, 2, 3, 4, 5}},
        {"byte order mark", "\xEF\xBB\xBF# r\n1 2\n", 1, {1}, {2}, {2}},
        {"byte order mark, header", "\xEF\xBB\xBFre,im\n1,2\n", 1, {1}, {2}, {2}},
        {"byte order mark, MPSolve", "\xEF\xBB\xBF(0.1e1, 0.2e1)\n", 1, {1}, {2}, {1}},
    };
    for (size_t k = 0; k < sizeof good / sizeof *good; k++) {
        fiv_given_roots_t g;
        fiv_err_t err = {""};
        int rc = parse(&g, good[k].text, &err);
        FIV_CHECK(t, rc == 0 && g.n == good[k].n, "%s: rc %d n %ld: %s", good[k].what, rc, rc ? 0L : g.n, err.msg);
        if (rc) continue;
        for (long i = 0; i < g.n && i < good[k].n; i++) {
            /* each value is the decimal as written, correctly rounded: compare with the double as written */
            int same = mpfr_get_d(mpc_realref(g.z[i]), MPFR_RNDN) == good[k].re[i] &&
                       mpfr_get_d(mpc_imagref(g.z[i]), MPFR_RNDN) == good[k].im[i];
            FIV_CHECK(t, same && g.line[i] == good[k].line[i], "%s: root %ld = %.17g%+.17gi on line %ld", good[k].what, i,
                      mpfr_get_d(mpc_realref(g.z[i]), MPFR_RNDN), mpfr_get_d(mpc_imagref(g.z[i]), MPFR_RNDN), g.line[i]);
        }
        fiv_given_roots_clear(&g);
    }

    static const struct { const char *text, *msg; } bad[] = {
        {"(1, 2)\n1 2\n", "r.txt:2: '1 2' is 're im' or 're,im', line 1 MPSolve's '(re, im)': one form per file"},
        {"(1+2j)\n1 + 2i\n", "r.txt:2: '1 + 2i' is Octave's and MATLAB's form such as -1.5 - 2i, line 1 Python's"},
        {"1 2\n(1+2j)\n", "r.txt:2: '(1+2j)' is Python's complex form such as (1.5-2j), line 1 're im'"},
        {"1 2i\n", "r.txt:1: expected a complex number such as -1.5 - 2i or 3i, found '1 2i'"},
        {"1+2j\n3 4 5j\n", "r.txt:2: expected a complex number such as (1.5-2j) or 2j"},
        {"(nan+1j)\n", "r.txt:1: 'nan' is not a number"},
        {"[1.+2.j\n", "r.txt:1: the array opened on line 1 has no closing ']'"},
        {"[1.+0.j ... 5.+0.j]\n", "r.txt:1: numpy summarised the array ('...')"},
        {"[1.+0.j]\n2 0\n", "r.txt:2: '2 0' after the array closed on line 1"},
        {"[[1.+0.j]]\n", "r.txt:1: a nested array"},
        {"[1.+0.j] x\n", "r.txt:1: ' x' after the array's ']'"},
        {"array(1.+0.j)\n", "r.txt:1: expected '[' after 'array('"},
        {"[1. +2.i]\n", "r.txt:1: '+2.i' is not a number"},
        {"[(1+2j), 8-5.j)]\n", "r.txt:1: expected an array element such as 1.5-2.j or (1.5-2j), found '8-5.j)'"},
        {"   1.0e+03 *\n  -1.0000 + 0.0000i\n", "r.txt:1: a common scale factor line"},
        {"Root(0) = 0.1e1 + I * 0.e-32\n", "r.txt:1: MPSolve's verbose output (-Ov)"},
        {"(0.1e1, 0.5e-32)\n 0.88839526013462x-015\nStatus: Approximated\n", "r.txt:2: MPSolve's full output (-Of)"},
        {"# MPSolve output for GNUPLOT\nset pointsize 0.3\n", "r.txt:2: MPSolve's gnuplot script"},
        {"ans =\n\n  -1 + 2i\n", "r.txt:1: Octave's or MATLAB's 'ans =' line"},
        {"(1, 2) x\n", "r.txt:1: expected a root '(re, im)' as MPSolve writes it"},
        {"\xFF\xFE" "1\0 \0" "2\0", "r.txt:1: the text is UTF-16 (little-endian)"},
        {"\xEF\xBB\xBF", "r.txt:1: empty file"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        fiv_given_roots_t g;
        fiv_err_t err = {""};
        size_t len = k == sizeof bad / sizeof *bad - 2 ? 8 : strlen(bad[k].text);
        int rc = fiv_given_roots_parse(&g, bad[k].text, len, "r.txt", &err);
        FIV_CHECK(t, rc == FIV_EINPUT && !strncmp(err.msg, bad[k].msg, strlen(bad[k].msg)) && !strchr(err.msg, '\n'),
                  "bad form %zu: got rc %d '%s', expected '%s'", k, rc, rc ? err.msg : "", bad[k].msg);
        FIV_CHECK(t, g.n == 0 && !g.z && !g.line, "bad form %zu leaves nothing", k);
    }

    /* "-": standard input, named <stdin> */
    char path[] = "/tmp/fiv_test_roots_XXXXXX";
    int fd = mkstemp(path);
    FIV_CHECK(t, fd >= 0 && write(fd, "(1+2j)\n", 7) == 7, "temp file");
    if (fd >= 0) close(fd);
    FIV_CHECK(t, freopen(path, "rb", stdin) != NULL, "standard input from %s", path);
    fiv_given_roots_t g;
    fiv_err_t err = {""};
    int rc = fiv_given_roots_read(&g, "-", &err);
    FIV_CHECK(t, rc == 0 && g.n == 1, "\"-\" reads standard input: %s", err.msg);
    if (!rc) fiv_given_roots_clear(&g);
    rc = fiv_given_roots_read(&g, "-", &err);
    FIV_CHECK(t, rc == FIV_EINPUT && !strncmp(err.msg, "<stdin>:1: empty file", 21), "stdin: '%s'", err.msg);
    remove(path);
}

/* ---- properties ---- */

/* Known roots perturbed by known relative amounts 1e-3 .. 1e-15: digits within one of the truth;
 * ok when clearly above 6 digits, wrong when clearly below; each value keeps its own root. */
static void test_perturbed(fiv_test_t *t)
{
    for (int trial = 0; trial < 40; trial++) {
        long n = fiv_test_int(t, 2, 14);
        double complex r[14], z[14];
        random_roots(t, r, n, trial % 2);
        for (long i = 0; i < n; i++) {
            double delta = pow(10, -fiv_test_uniform(t, 3, 15));
            z[i] = r[i] * (1 + delta * cexp(I * fiv_test_uniform(t, 0, FIV_TWO_PI)));
        }
        fiv_cert_t c;
        if (certify_roots(&c, r, n, z, n)) {
            FIV_CHECK(t, 0, "trial %d: certify failed", trial);
            continue;
        }
        FIV_CHECK(t, c.n_rows == n && c.missing == 0 && c.given_set_discs, "trial %d: rows %ld missing %ld",
                  trial, c.n_rows, c.missing);
        for (long i = 0; i < n && i < c.n_rows; i++) {
            const fiv_cert_row_t *w = &c.row[i];
            long d = true_digits(z[i], r[i]);
            FIV_CHECK(t, labs(w->digits - d) <= 1, "trial %d root %ld: digits %ld, truly %ld", trial, i,
                      w->digits, d);
            FIV_CHECK(t, w->digits_exact == w->digits, "no exact model: the same digits");
            fiv_cert_status_t want = d >= 7 ? FIV_CERT_OK : d <= 4 ? FIV_CERT_WRONG : w->status;
            FIV_CHECK(t, w->status == want, "trial %d root %ld (%ld digits): status %s, expected %s", trial, i, d,
                      fiv_cert_status_name(w->status), fiv_cert_status_name(want));
            /* its true root is the one it was made from */
            double complex tr = mpc_get_dc(c.truth.r[w->truth].z, MPC_RNDNN);
            FIV_CHECK(t, cabs(tr - r[i]) <= 1e-14 * cabs(r[i]), "trial %d root %ld: matched the wrong root", trial, i);
            FIV_CHECK(t, w->isolated, "trial %d root %ld: separated roots give isolated discs", trial, i);
        }
        fiv_cert_clear(&c);
    }
}

/* Exact values: all ok with 17 digits, discs from the given set. */
static void test_exact(fiv_test_t *t)
{
    double complex r[6] = {1, -2, 3 + 4 * I, 3 - 4 * I, 0.5 * I, -0.5 * I};
    fiv_cert_t c;
    if (certify_roots(&c, r, 6, r, 6)) {
        FIV_CHECK(t, 0, "certify failed");
        return;
    }
    FIV_CHECK(t, c.ok == 6 && c.n_rows == 6, "exact: %ld ok of %ld", c.ok, c.n_rows);
    for (long i = 0; i < c.n_rows; i++) {
        FIV_CHECK(t, c.row[i].digits == 17, "exact root %ld: %ld digits", i, c.row[i].digits);
        FIV_CHECK(t, c.row[i].disc_from == FIV_DISC_GIVEN_SET && c.row[i].isolated,
                  "exact root %ld: the given set's own disc, isolated", i);
        /* the double-double tier's bounds (2^-96 relative per operation): far below a double's resolution */
        FIV_CHECK(t, mpfr_cmp_d(c.row[i].radius, 1e-24) < 0, "exact root %ld: tiny disc", i);
    }
    fiv_cert_clear(&c);
}

/* A dropped root is a missing row; a duplicated value is matched to the root it left (one-to-one, as
 * MPSolve's check) and is wrong there, nothing missing; a sign-swapped real root is wrong; an extra value
 * is wrong. */
static void test_defects(fiv_test_t *t)
{
    for (int trial = 0; trial < 20; trial++) {
        long n = fiv_test_int(t, 3, 12);
        double complex r[13], z[13];
        random_roots(t, r, n, 1);
        for (long i = 0; i < n; i++) z[i] = r[i] * (1 + 1e-12);
        long j = fiv_test_int(t, 0, n - 1), k = (j + 1) % n;
        fiv_cert_t c;

        /* dropped: j removed */
        double complex d[13];
        for (long i = 0, m = 0; i < n; i++)
            if (i != j) d[m++] = z[i];
        if (!certify_roots(&c, r, n, d, n - 1)) {
            FIV_CHECK(t, c.missing == 1 && c.ok == n - 1 && c.n_rows == n && !c.given_set_discs,
                      "dropped: %ld missing, %ld ok", c.missing, c.ok);
            const fiv_cert_row_t *w = &c.row[c.n_rows - 1];
            FIV_CHECK(t, w->status == FIV_CERT_MISSING && w->given == -1 &&
                             cabs(mpc_get_dc(c.truth.r[w->truth].z, MPC_RNDNN) - r[j]) <= 1e-14 * cabs(r[j]),
                      "dropped: the missing row is the dropped root");
            fiv_cert_clear(&c);
        }

        /* duplicated: j's value replaced by k's, slightly moved */
        memcpy(d, z, sizeof(double complex) * (size_t)n);
        d[j] = r[k] * (1 + 3e-11);
        if (!certify_roots(&c, r, n, d, n)) {
            FIV_CHECK(t, c.row[j].status == FIV_CERT_WRONG && c.row[k].status == FIV_CERT_OK,
                      "duplicate: %s (the nearer value keeps %s)", fiv_cert_status_name(c.row[j].status),
                      fiv_cert_status_name(c.row[k].status));
            FIV_CHECK(t, c.missing == 0 && c.wrong == 1 && c.n_rows == n, "duplicate: %ld missing %ld wrong",
                      c.missing, c.wrong);
            FIV_CHECK(t, cabs(mpc_get_dc(c.truth.r[c.row[j].truth].z, MPC_RNDNN) - r[j]) <= 1e-14 * cabs(r[j]),
                      "duplicate: judged against the root it left");
            fiv_cert_clear(&c);
        }

        /* sign-swapped: a real root, or a pair's real part */
        memcpy(d, z, sizeof(double complex) * (size_t)n);
        long s = n % 2 ? n - 1 : j; /* n odd: the last root is real */
        d[s] = -creal(z[s]) + I * cimag(z[s]);
        if (!certify_roots(&c, r, n, d, n)) {
            int want_wrong = cabs(d[s] - r[s]) > 1e-6 * cabs(r[s]);
            FIV_CHECK(t, !want_wrong || (c.row[s].status == FIV_CERT_WRONG && c.row[s].digits < 6),
                      "sign swap: %s, %ld digits", fiv_cert_status_name(c.row[s].status), c.row[s].digits);
            FIV_CHECK(t, !want_wrong || c.ok < c.n_rows, "sign swap: reported");
            fiv_cert_clear(&c);
        }

        /* extra: one more value than roots */
        memcpy(d, z, sizeof(double complex) * (size_t)n);
        d[n] = r[j] * (1 + 1e-5);
        if (!certify_roots(&c, r, n, d, n + 1)) {
            FIV_CHECK(t, c.row[n].status == FIV_CERT_WRONG && c.wrong == 1 && c.missing == 0 && c.ok == n,
                      "extra: %s, %ld wrong, %ld ok", fiv_cert_status_name(c.row[n].status), c.wrong, c.ok);
            /* the value left over describes itself: none of the root another value was matched to */
            const fiv_cert_row_t *x = &c.row[n];
            FIV_CHECK(t, x->left_over && x->truth == -1 && x->exact == -1 && x->digits == 0 && x->digits_exact == 0 &&
                             mpfr_inf_p(x->radius) && !x->isolated && mpfr_nan_p(x->solver_err),
                      "extra: left over, no root, disc or digits of its own (truth %ld, digits %ld)", x->truth, x->digits);
            for (long q = 0; q < n; q++) FIV_CHECK(t, !c.row[q].left_over, "extra: row %ld not left over", q);
            fiv_cert_clear(&c);
        }
    }
}

/* A double root is one target for two values (cluster, not wrong); exact zero roots are matched too. */
static void test_cluster_and_zero(fiv_test_t *t)
{
    double complex r[3] = {1, 1, 3}, z[3] = {1 + 1e-8, 1 - 1e-8, 3};
    fiv_cert_t c;
    if (!certify_roots(&c, r, 3, z, 3)) {
        FIV_CHECK(t, c.row[0].status == FIV_CERT_CLUSTER && c.row[1].status == FIV_CERT_CLUSTER &&
                         c.row[2].status == FIV_CERT_OK && c.missing == 0,
                  "double root: %s %s %s, %ld missing", fiv_cert_status_name(c.row[0].status),
                  fiv_cert_status_name(c.row[1].status), fiv_cert_status_name(c.row[2].status), c.missing);
        FIV_CHECK(t, labs(c.row[0].digits - 8) <= 1 && labs(c.row[1].digits - 8) <= 1, "double root digits %ld %ld",
                  c.row[0].digits, c.row[1].digits);
        fiv_cert_clear(&c);
    }
    double complex r0[4] = {0, 0, 2, -5}, z0[4] = {-5, 0, 2, 0};
    if (!certify_roots(&c, r0, 4, z0, 4)) {
        FIV_CHECK(t, c.ok == 4 && c.n_rows == 4 && c.given_set_discs, "zero roots: %ld ok of %ld", c.ok, c.n_rows);
        fiv_cert_clear(&c);
    }
    z0[1] = 1e-10; /* a root at 0 has no significant digits to get right but 0 itself */
    if (!certify_roots(&c, r0, 4, z0, 4)) {
        FIV_CHECK(t, c.row[1].status == FIV_CERT_WRONG && c.row[1].digits == 0, "near zero: %s",
                  fiv_cert_status_name(c.row[1].status));
        fiv_cert_clear(&c);
    }
}

/* Two values -2, -2 for the close pair -2 +- 1e-10 i: matched one-to-one (as MPSolve's check pairs
 * roots), each takes one root of the pair, both right to 10 digits, nothing missing (nearest-only
 * claims gave one cluster, one wrong and one missing). */
static void test_duplicate_close_pair(fiv_test_t *t)
{
    double complex r[2] = {-2 + 1e-10 * I, -2 - 1e-10 * I}, z[2] = {-2, -2};
    fiv_cert_t c;
    if (!certify_roots(&c, r, 2, z, 2)) {
        FIV_CHECK(t, c.n_rows == 2 && c.missing == 0 && c.wrong == 0 && c.row[0].truth != c.row[1].truth,
                  "-2, -2: %ld rows, %ld missing, %ld wrong, roots %ld and %ld", c.n_rows, c.missing, c.wrong,
                  c.row[0].truth, c.row[1].truth);
        FIV_CHECK(t, c.row[0].digits == 10 && c.row[1].digits == 10, "-2, -2: %ld and %ld digits", c.row[0].digits,
                  c.row[1].digits);
        fiv_cert_clear(&c);
    }
}

/* ---- the paper's E1 with GSL's roots of its double-rounded coefficients ---- */

/* Relative distance from z to the nearest root of ref (double: errors above 1e-6 matter). */
static double rel_to_nearest(const mpc_t z, const fiv_roots_t *ref)
{
    double best = INFINITY;
    mpc_t d;
    mpfr_t a, m;
    mpc_init2(d, 256);
    mpfr_inits2(64, a, m, (mpfr_ptr)0);
    for (long k = 0; k < ref->n; k++) {
        mpc_sub(d, z, ref->r[k].z, MPC_RNDNN);
        mpc_abs(a, d, MPFR_RNDN);
        mpc_abs(m, ref->r[k].z, MPFR_RNDN);
        mpfr_div(a, a, m, MPFR_RNDN);
        double e = mpfr_get_d(a, MPFR_RNDN);
        if (e < best) best = e;
    }
    mpc_clear(d);
    mpfr_clears(a, m, (mpfr_ptr)0);
    return best;
}

static long digits_from(double e) { return e == 0 ? 17 : e >= 1 ? 0 : fmin(17, floor(-log10(e))); }

static void test_e1_gsl(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "2e6", "10", "0.005");
    fiv_err_t err;
    fiv_xpoly_t x;
    if (fiv_charpoly_double(&x, &m, FIV_FUNC_E1, &err)) {
        FIV_CHECK(t, 0, "charpoly_double: %s", err.msg);
        fiv_model_clear(&m);
        return;
    }
    long n = x.degree;
    FIV_CHECK(t, n == 65, "E1 degree %ld", n);
    /* the doubles `fiv poly --prec double` writes (they fit a double here), given to GSL as they are */
    double *a = malloc(sizeof(double) * (size_t)(n + 1)), *zz = malloc(sizeof(double) * (size_t)(2 * n));
    fiv_cpoly_t cp;
    fiv_cpoly_init(&cp, n, 53);
    for (long k = 0; k <= n; k++) {
        a[k] = ldexp(x.mant[k], (int)x.exp2[k]);
        FIV_CHECK(t, isfinite(a[k]) && a[k] != 0, "coefficient %ld fits a double", k);
        mpc_set_d(cp.c[k], a[k], MPC_RNDNN);
    }
    cp.is_real = 1;
    cp.coef_relerr = 0;
    fiv_xpoly_clear(&x);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc((size_t)(n + 1));
    int st = gsl_poly_complex_solve(a, (size_t)(n + 1), w, zz);
    gsl_poly_complex_workspace_free(w);
    gsl_set_error_handler(old);
    FIV_CHECK(t, st == GSL_SUCCESS, "GSL solved");

    fiv_fixed_source_t fs;
    fiv_coef_source_t src_g, src_e;
    fiv_model_source_t ms;
    fiv_eval_t evg, eve;
    memset(&evg, 0, sizeof evg), memset(&eve, 0, sizeof eve);
    fiv_fixed_source_init(&fs, &src_g, &cp, "E1 rounded to double");
    fiv_cpoly_clear(&cp);
    int rc = fiv_eval_poly_init(&evg, &src_g, &err);
    if (!rc) rc = fiv_model_source_init(&ms, &src_e, &m, FIV_FUNC_E1, &err);
    if (!rc) rc = fiv_eval_poly_init(&eve, &src_e, &err);
    mpc_t *z = malloc(sizeof(mpc_t) * (size_t)n);
    for (long i = 0; i < n; i++) mpc_init2(z[i], 53), mpc_set_d_d(z[i], zz[2 * i], zz[2 * i + 1], MPC_RNDNN);
    fiv_cert_t c;
    fiv_cert_opts_t o;
    fiv_cert_opts_default(&o);
    if (!rc) rc = _fiv_certify(&c, &evg, &eve, z, n, &o, &err);
    /* independent references at 40 digits: the exact model and the polynomial GSL saw */
    fiv_roots_t ref_e, ref_g;
    fiv_roots_opts_t ro;
    fiv_roots_opts_default(&ro);
    ro.digits = 40;
    if (!rc) rc = fiv_roots_find(&ref_e, &eve, &ro, &err);
    if (!rc) rc = fiv_roots_find(&ref_g, &evg, &ro, &err);
    FIV_CHECK(t, rc == 0, "E1 certify: %s", rc ? err.msg : "");
    if (!rc) {
        long wrong_1e6 = 0, below_6 = 0, mismatch = 0, not_ok = 0, ok_but_wrong = 0;
        for (long i = 0; i < n; i++) {
            const fiv_cert_row_t *r = &c.row[i];
            double e = rel_to_nearest(z[i], &ref_e), eg = rel_to_nearest(z[i], &ref_g);
            int wrong = e > 1e-6, few = r->digits_exact < 6;
            wrong_1e6 += wrong, below_6 += few, mismatch += wrong != few;
            not_ok += r->status != FIV_CERT_OK;
            ok_but_wrong += (e > 1e-6 || eg > 1e-6) && r->status == FIV_CERT_OK;
            FIV_CHECK(t, labs(r->digits_exact - digits_from(e)) <= 1, "root %ld: exact-model digits %ld, truly %ld",
                      i, r->digits_exact, digits_from(e));
            FIV_CHECK(t, labs(r->digits - digits_from(eg)) <= 1, "root %ld: as-given digits %ld, truly %ld", i,
                      r->digits, digits_from(eg));
        }
        FIV_CHECK(t, mismatch == 0, "E1/GSL: %ld roots wrong by > 1e-6 but %ld with < 6 digits (%ld differ)",
                  wrong_1e6, below_6, mismatch);
        FIV_CHECK(t, ok_but_wrong == 0, "E1/GSL: %ld roots wrong by > 1e-6 are ok", ok_but_wrong);
        FIV_CHECK(t, wrong_1e6 > 0 && wrong_1e6 < n, "E1/GSL: some but not all GSL roots are wrong (%ld)", wrong_1e6);
        printf("E1/GSL: %ld of %ld GSL roots wrong by > 1e-6 against the exact model, %ld reported with < 6 "
               "digits; status: %ld ok, %ld cluster, %ld wrong, %ld missing\n",
               wrong_1e6, n, below_6, c.ok, c.cluster, c.wrong, c.missing);
        (void)not_ok;
        fiv_roots_clear(&ref_e);
        fiv_roots_clear(&ref_g);
        fiv_cert_clear(&c);
    }
    for (long i = 0; i < n; i++) mpc_clear(z[i]);
    free(z);
    free(a);
    free(zz);
    fiv_eval_clear(&evg);
    fiv_eval_clear(&eve);
    fiv_fixed_source_clear(&fs);
    fiv_model_clear(&m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_certify");
    test_rootsfile(&t);
    test_rootsfile_forms(&t);
    test_exact(&t);
    test_perturbed(&t);
    test_defects(&t);
    test_cluster_and_zero(&t);
    test_duplicate_close_pair(&t);
    test_e1_gsl(&t);
    mpfr_free_cache();
    return fiv_test_end(&t);
}
