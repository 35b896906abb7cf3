/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary (boundary.h): brackets against a closed-form threshold and against an independent
 * bisection (certified solves at many values, counting unstable roots), two crossings inside one scan
 * step, marginal ends, bad input, and the CSV read back. */
#define _GNU_SOURCE /* open_memstream */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/boundary.h"
#include "fiv/constants.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"
#include "fiv/rootset.h"
#include "fiv/stability.h"
#include "testutil.h"

/* A model from a table's text and contact parameters (kt = kn). */
static void csv_model(fiv_model_t *m, const char *csv, const char *mu, const char *kn, const char *zeta)
{
    fiv_table_t t;
    fiv_contact_t c;
    fiv_err_t err;
    fiv_contact_default(&c);
    if (fiv_table_parse(&t, csv, strlen(csv), "test", &err) || fiv_num_parse(&c.mu, mu, &err) ||
        fiv_num_parse_or_inf(&c.kn, kn, &err) || fiv_num_parse_or_inf(&c.kt, kn, &err) || fiv_num_parse(&c.zeta, zeta, &err) ||
        fiv_model_init(m, &t, &c, &err)) {
        fprintf(stderr, "csv_model: %s\n", err.msg);
        abort();
    }
    fiv_table_clear(&t);
}

static int find(fiv_test_t *t, fiv_boundary_t *r, const fiv_model_t *m, const char *param, double lo, double hi,
                const fiv_boundary_opts_t *o)
{
    fiv_err_t err;
    int rc = fiv_boundary_find(r, m, param, lo, hi, o, &err);
    FIV_CHECK(t, rc == FIV_OK, "%s = %g..%g: %s", param, lo, hi, rc ? err.msg : "");
    return rc;
}

/* Unstable roots of m with param = x by an independent certified solve (no start points): -1 when
 * some root's disc meets the axis (no count). */
static long unstable_at(const fiv_model_t *m, fiv_func_t f, const char *param, double x)
{
    fiv_model_t mv;
    fiv_rootset_t rs;
    fiv_err_t err;
    if (fiv_model_vary(&mv, m, param, x, &err)) abort();
    long n = -1;
    if (!fiv_rootset_solve(&rs, &mv, f, 16, NULL, 0, &err)) {
        n = 0;
        for (long i = 0; i < rs.n && n >= 0; i++) {
            fiv_stability_t s = fiv_stability_d(creal(rs.z[i]), rs.radius[i]);
            int on_axis = creal(rs.z[i]) == 0 && fiv_model_axis_symmetric(&mv, f); /* proven there */
            if ((s == FIV_MARGINAL && !on_axis) || rs.status[i] != FIV_ROOT_OK) n = -1;
            else n += s == FIV_UNSTABLE;
        }
        fiv_rootset_clear(&rs);
    }
    fiv_model_clear(&mv);
    return n;
}

/* Where the count of unstable roots changes on a grid of g values (log-spaced when lg), each change
 * bisected independently to relative width 1e-9: the thresholds into th (at most max). */
static long independent(double *th, long max, const fiv_model_t *m, fiv_func_t f, const char *param, double lo,
                        double hi, long g, int lg)
{
    long k = 0, prev = -1;
    double xprev = lo;
    for (long j = 0; j < g && k < max; j++) {
        double x = lg ? lo * pow(hi / lo, (double)j / (double)(g - 1)) : lo + (hi - lo) * (double)j / (double)(g - 1);
        long n = unstable_at(m, f, param, x);
        if (n < 0) continue;
        if (prev >= 0 && n != prev) {
            double a = xprev, b = x;
            while (b - a > 1e-9 * fmax(fabs(a), fabs(b))) {
                double mid = (a + b) / 2;
                long q = unstable_at(m, f, param, mid);
                if (q < 0) break;
                if (q == prev) a = mid;
                else b = mid;
            }
            th[k++] = (a + b) / 2;
        }
        prev = n, xprev = x;
    }
    return k;
}

/* Properties of every crossing row: the bracket's width, verdicts certified and different, each
 * re-solved independently at lo and hi (a root near z_lo at lo with the row's verdict there, and at hi);
 * and, per bracket, the change in the count of unstable roots equals the rows' net change. */
static void check_rows(fiv_test_t *t, const fiv_boundary_t *r, const fiv_model_t *m, fiv_func_t f, double tol)
{
    for (long k = 0; k < r->n; k++) {
        const fiv_crossing_t *x = &r->crossing[k];
        double w = x->hi - x->lo, ref = x->lo <= 0 && x->hi >= 0 ? tol * fmax(fabs(r->lo), fabs(r->hi)) : tol * fabs(x->hi);
        FIV_CHECK(t, w > 0 && w <= ref, "%s bracket [%.17g, %.17g] wider than tol %g", x->param, x->lo, x->hi, tol);
        FIV_CHECK(t, x->stability_lo != x->stability_hi, "row %ld: equal verdicts at its ends", k);
        FIV_CHECK(t, k == 0 || r->crossing[k - 1].lo <= x->lo, "rows not sorted by lo at %ld", k);
        for (int end = 0; end < 2; end++) {
            fiv_model_t mv;
            fiv_rootset_t rs;
            fiv_err_t err;
            double at = end ? x->hi : x->lo;
            double complex z = end ? x->z_hi : x->z_lo;
            fiv_stability_t want = end ? x->stability_hi : x->stability_lo;
            if (fiv_model_vary(&mv, m, x->param, at, &err) || fiv_rootset_solve(&rs, &mv, f, 16, NULL, 0, &err)) abort();
            long best = -1;
            for (long i = 0; i < rs.n; i++)
                if (best < 0 || cabs(rs.z[i] - z) < cabs(rs.z[best] - z)) best = i;
            fiv_stability_t got = fiv_stability_d(creal(rs.z[best]), rs.radius[best]);
            FIV_CHECK(t, cabs(rs.z[best] - z) <= 1e-9 * cabs(z) + 1e-9, "row %ld: no root near z at %.17g", k, at);
            FIV_CHECK(t, got == want || (want == FIV_MARGINAL && fiv_model_axis_symmetric(&mv, f)),
                      "row %ld at %.17g: independent verdict %s, the row says %s", k, at, fiv_stability_name(got),
                      fiv_stability_name(want));
            fiv_rootset_clear(&rs);
            fiv_model_clear(&mv);
        }
        if (k > 0 && r->crossing[k - 1].lo == x->lo) continue; /* the bracket's net change once */
        long net = 0;
        for (long q = k; q < r->n && r->crossing[q].lo == x->lo; q++)
            net += (r->crossing[q].stability_hi == FIV_UNSTABLE) - (r->crossing[q].stability_lo == FIV_UNSTABLE);
        long a = unstable_at(m, f, x->param, x->lo), b = unstable_at(m, f, x->param, x->hi);
        FIV_CHECK(t, a >= 0 && b >= 0 && b - a == net, "bracket at %.17g: unstable %ld -> %ld, the rows say %+ld", x->lo,
                  a, b, net);
    }
}

/* Every independent threshold lies in a reported bracket (to the independent bisection's width). */
static void check_thresholds(fiv_test_t *t, const fiv_boundary_t *r, const double *th, long nth, const char *what)
{
    FIV_CHECK(t, nth > 0 || what[0] == '~', "%s: the independent scan found no threshold (the test would prove nothing)",
              what);
    for (long j = 0; j < nth; j++) {
        int in = 0;
        for (long k = 0; k < r->n && !in; k++) {
            double slack = 2e-9 * fabs(th[j]);
            in = r->crossing[k].lo - slack <= th[j] && th[j] <= r->crossing[k].hi + slack;
        }
        FIV_CHECK(t, in, "%s: independent threshold %.12g in no bracket", what, th[j]);
    }
}

/* One mode, finite kn, D: p = den / kn + (a11 + mu a12), whose constant term w^2 / kn + a11 + mu a12
 * vanishes at mu* = -(w^2 / kn + a11) / a12: a real root crosses s = 0 there, and only there. The
 * bracket holds mu*, at every tolerance asked. */
static void closed_form(fiv_test_t *t)
{
    const char *csv = "subsystem,mode,freq_hz,a11,a12,a22\npin,1,1000,0.2,0.5,0.3\n";
    fiv_model_t m;
    csv_model(&m, csv, "0.5", "1e6", "0.005");
    double w = 2 * FIV_PI * 1000, mustar = -(w * w / 1e6 + 0.2) / 0.5;
    const double tols[] = {1e-6, 1e-10, 1e-3};
    for (int k = 0; k < 3; k++) {
        fiv_boundary_opts_t o;
        fiv_boundary_opts_default(&o);
        o.tol = tols[k];
        fiv_boundary_t r;
        if (find(t, &r, &m, "mu", -200, 10, &o)) continue;
        FIV_CHECK(t, r.n == 1, "tol %g: %ld crossings, expected one (mu* = %.12g)", tols[k], r.n, mustar);
        if (r.n == 1) {
            const fiv_crossing_t *x = &r.crossing[0];
            FIV_CHECK(t, x->lo <= mustar * (1 - 1e-14) && mustar * (1 + 1e-14) <= x->hi,
                      "tol %g: mu* = %.17g not in [%.17g, %.17g]", tols[k], mustar, x->lo, x->hi);
            FIV_CHECK(t, x->stability_lo == FIV_UNSTABLE && x->stability_hi == FIV_STABLE,
                      "below mu* p(0) < 0: a positive real root; got %s -> %s", fiv_stability_name(x->stability_lo),
                      fiv_stability_name(x->stability_hi));
            check_rows(t, &r, &m, FIV_FUNC_D, tols[k]);
        }
        fiv_boundary_clear(&r);
    }
    fiv_model_clear(&m);
}

/* Table 1: mu over [-1, 1] (D); the case, zeta over [0, 0.02] of the global p_E1 with rigid
 * contact, epsN0 = 10, anticlockwise; and undamped mu over [0, 1] with only its ends scanned (every
 * root on the axis at mu = 0, four leaving it in pairs further in: the marginal end is not narrowed
 * past them): brackets against an independent bisection. */
static void table1(fiv_test_t *t)
{
    struct {
        const char *mu, *eps, *zeta, *param;
        fiv_func_t f;
        double lo, hi;
        int lg;
        long scan;
    } cases[] = {{"0.5", "0", "0.005", "mu", FIV_FUNC_D, -1, 1, 0, 33},
                 {"-0.5", "10", "0.005", "zeta", FIV_FUNC_E1, 1e-7, 0.02, 1, 33},
                 {"0.5", "0", "0", "mu", FIV_FUNC_D, 0, 1, 0, 2}};
    for (int c = 0; c < 3; c++) {
        fiv_model_t m;
        fiv_test_table1_model(&m, cases[c].mu, "inf", cases[c].eps, cases[c].zeta);
        fiv_boundary_opts_t o;
        fiv_boundary_opts_default(&o);
        o.f = cases[c].f;
        o.conjugates = 1;
        o.scan = cases[c].scan;
        fiv_boundary_t r;
        double lo = cases[c].param[0] == 'z' ? 0 : cases[c].lo;
        if (!find(t, &r, &m, cases[c].param, lo, cases[c].hi, &o)) {
            double th[64];
            long nth = independent(th, 64, &m, cases[c].f, cases[c].param, cases[c].lo, cases[c].hi, 161, cases[c].lg);
            check_thresholds(t, &r, th, nth, cases[c].param);
            check_rows(t, &r, &m, cases[c].f, o.tol);
            FIV_CHECK(t, r.unresolved == 0 && r.unnarrowed == 0, "%s: %ld unresolved, %ld unnarrowed", cases[c].param,
                      r.unresolved, r.unnarrowed);
            if (c == 1) { /* the issue: 11154.07 Hz, +1.37 1/s at zeta = 0, stable by zeta = 0.0005 */
                int seen = 0;
                for (long k = 0; k < r.n; k++)
                    seen |= fabs(r.crossing[k].freq_hz - 11154.07) < 0.01 && r.crossing[k].hi < 5e-4 &&
                            r.crossing[k].stability_lo == FIV_UNSTABLE;
                FIV_CHECK(t, seen, "the 11154.07 Hz root's stabilising zeta is not bracketed below 0.0005");
            }
        }
        fiv_boundary_clear(&r);
        fiv_model_clear(&m);
    }
}

/* Other tables: random models (2 to 5 modes, finite contact stiffness, D and E1 with epsN0 > 0), mu
 * over [-1, 1]: every threshold the independent bisection finds is bracketed, every row re-solved. */
static void random_tables(fiv_test_t *t)
{
    long found = 0;
    for (int trial = 0; trial < 6; trial++) {
        fiv_model_t m;
        fiv_test_random_model(t, &m, fiv_test_int(t, 2, 5), 0, 0, trial % 2 == 0);
        fiv_boundary_opts_t o;
        fiv_boundary_opts_default(&o);
        o.f = trial % 2 ? FIV_FUNC_E1 : FIV_FUNC_D;
        o.conjugates = 1;
        fiv_boundary_t r;
        if (!find(t, &r, &m, "mu", -1, 1, &o)) {
            double th[64];
            long nth = independent(th, 64, &m, o.f, "mu", -1, 1, 201, 0);
            found += nth;
            check_thresholds(t, &r, th, nth, "~random mu");
            check_rows(t, &r, &m, o.f, o.tol);
        }
        fiv_boundary_clear(&r);
        fiv_model_clear(&m);
    }
    FIV_CHECK(t, found > 0, "no random model had a threshold: the check proved nothing");
}

/* Two crossings of one root inside one scan step: with scan = 3 only kn = 5e7, 1.58e8 and 5e8 are
 * scanned (kt rigid), where every root of Table 1's p_E1 (mu 0.5, zeta 0.056) has the same verdict;
 * between the first two a root near 11 kHz is unstable from kn ~ 1.392e8 to ~ 1.522e8 (a bubble 9 %
 * wide, which zeta 0.057 closes). Only the curvature rule finds it (planted: without it, 0 crossings);
 * the independent bisection confirms where. */
static void recrossing_in_one_step(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "inf", "0", "0.056");
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.f = FIV_FUNC_E1;
    o.scan = 3;
    o.conjugates = 1;
    fiv_boundary_t r;
    long a = unstable_at(&m, o.f, "kn", 5e7), b = unstable_at(&m, o.f, "kn", sqrt(5e7 * 5e8));
    FIV_CHECK(t, a >= 0 && a == b, "planted case: kn = 5e7 and 1.58e8 not alike (%ld, %ld unstable)", a, b);
    if (!find(t, &r, &m, "kn", 5e7, 5e8, &o)) {
        FIV_CHECK(t, r.n == 4, "%ld crossings where one conjugate pair crosses and recrosses (4 rows)", r.n);
        double th[8];
        long nth = independent(th, 8, &m, o.f, "kn", 5e7, 5e8, 81, 1);
        FIV_CHECK(t, nth == 2, "the independent scan found %ld thresholds, expected 2", nth);
        check_thresholds(t, &r, th, nth, "kn");
        check_rows(t, &r, &m, o.f, o.tol);
    }
    fiv_boundary_clear(&r);
    fiv_model_clear(&m);
}

/* A marginal end: at zeta = 0 every root of an undamped D model is proven on the imaginary axis; the
 * end is narrowed and nothing is reported (one mode at finite kn, and Table 1). */
static void marginal_end(fiv_test_t *t)
{
    const char *csv = "subsystem,mode,freq_hz,a11,a12,a22\npin,1,1000,0.2,0.5,0.3\n";
    fiv_model_t one, tab;
    csv_model(&one, csv, "0.5", "1e6", "0");
    fiv_test_table1_model(&tab, "0.5", "inf", "0", "0");
    const fiv_model_t *ms[] = {&one, &tab};
    long roots[] = {2, 30};
    for (int k = 0; k < 2; k++) {
        fiv_boundary_opts_t o;
        fiv_boundary_opts_default(&o);
        fiv_boundary_t r;
        if (find(t, &r, ms[k], "zeta", 0, 0.02, &o)) continue;
        FIV_CHECK(t, r.n == 0, "model %d: %ld crossings reported at a marginal end", k, r.n);
        FIV_CHECK(t, r.marginal_lo == roots[k], "model %d: %ld roots narrowed at zeta = 0, expected %ld", k, r.marginal_lo,
                  roots[k]);
        FIV_CHECK(t, r.lo_used > 0 && r.lo_used <= o.tol * 0.02, "model %d: zeta = 0 narrowed to %g", k, r.lo_used);
        fiv_boundary_clear(&r);
    }
    fiv_model_clear(&one);
    fiv_model_clear(&tab);
}

/* An end where the degree differs: p_E1 at epsN0 = 0 is p_D's degree (E1 = D), above it 4N + 1; the
 * end is narrowed to within the finest step, the search goes on above it. */
static void degree_end(fiv_test_t *t)
{
    fiv_model_t m;
    csv_model(&m, "subsystem,mode,freq_hz,a11,a12,a22\npin,2,1000,0.2,0.5,0.3\ndisc,5,1200,0.3,0.1,0.2\n", "0.5", "1e7",
              "0.005");
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.f = FIV_FUNC_E1;
    fiv_boundary_t r;
    if (!find(t, &r, &m, "epsN0", 0, 30, &o)) {
        FIV_CHECK(t, r.lo_used > 0 && r.lo_used <= o.tol * 30 && r.hi_used == 30, "epsN0 0..30 searched %g..%g", r.lo_used,
                  r.hi_used);
        FIV_CHECK(t, r.roots == 9 && r.marginal_lo == 0, "%ld roots (4N + 1 = 9 expected), %ld counted marginal", r.roots,
                  r.marginal_lo);
    }
    fiv_boundary_clear(&r);
    fiv_model_clear(&m);
}

/* Refused with one line: zero width, LO > HI, outside the domain, unknown names, bad options. */
static void bad_input(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "inf", "0", "0.005");
    struct {
        const char *param;
        double lo, hi, tol;
    } bad[] = {{"mu", 0.3, 0.3, 1e-6}, {"mu", 0.6, 0.3, 1e-6}, {"zeta", -0.01, 0.02, 1e-6}, {"kn", 0, 1e6, 1e-6},
               {"nu", 0, 1, 1e-6},    {"f.pin9", 0.9, 1.1, 1e-6}, {"mu", 0, INFINITY, 1e-6}, {"mu", 0, 1, 0},
               {"mu", 0, 1, 1}};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        fiv_boundary_opts_t o;
        fiv_boundary_opts_default(&o);
        o.tol = bad[k].tol;
        fiv_boundary_t r;
        fiv_err_t err;
        int rc = fiv_boundary_find(&r, &m, bad[k].param, bad[k].lo, bad[k].hi, &o, &err);
        FIV_CHECK(t, rc == FIV_EINPUT, "%s = %g..%g tol %g: rc %d, expected FIV_EINPUT", bad[k].param, bad[k].lo,
                  bad[k].hi, bad[k].tol, rc);
        FIV_CHECK(t, rc != FIV_EINPUT || (err.msg[0] && !strchr(err.msg, '\n')), "message not one line: '%s'", err.msg);
        FIV_CHECK(t, r.n == 0 && r.crossing == NULL, "a refused call left crossings");
        fiv_boundary_clear(&r);
    }
    fiv_model_clear(&m);
}

/* The CSV read back: the header; lo and hi read back to the doubles solved; freq_hz within one unit of
 * its last digit (plus the radius); each growth a bound toward zero: 0 < printed <= growth - radius
 * for an unstable root, growth + radius <= printed < 0 for a stable one. */
static void csv_read_back(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "-0.5", "inf", "10", "0.005");
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.f = FIV_FUNC_E1;
    fiv_boundary_t r;
    if (find(t, &r, &m, "zeta", 0, 0.02, &o)) return;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    FIV_CHECK(t, fiv_boundary_write_csv(f, &r) == FIV_OK, "write failed");
    fclose(f);
    char *line = strtok(buf, "\n");
    FIV_CHECK(t, line && !strcmp(line, "param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi"), "header '%s'",
              line ? line : "");
    long k = 0;
    while ((line = strtok(NULL, "\n")) && k < r.n) {
        const fiv_crossing_t *x = &r.crossing[k++];
        char param[40], slo[16], shi[16], flo[40], fhi[40], ff[40], glo[40], ghi[40];
        int got = sscanf(line, "%39[^,],%39[^,],%39[^,],%39[^,],%39[^,],%39[^,],%15[^,],%15s", param, flo, fhi, ff, glo, ghi,
                         slo, shi);
        FIV_CHECK(t, got == 8, "row '%s' has %d fields", line, got);
        if (got != 8) continue;
        FIV_CHECK(t, strtod(flo, NULL) == x->lo && strtod(fhi, NULL) == x->hi, "lo/hi '%s' '%s' do not read back", flo, fhi);
        const char *e = strchr(ff, 'e');
        int places = 0; /* the unit of the last digit: 10^(exponent - digits after the point) */
        const char *dot = strchr(ff, '.');
        if (dot) places = (int)((e ? e : ff + strlen(ff)) - dot - 1);
        double unit = pow(10, (e ? atoi(e + 1) : 0) - places);
        FIV_CHECK(t, fabs(strtod(ff, NULL) - x->freq_hz) <= unit + x->radius_lo / (2 * FIV_PI) + 1e-15 * fabs(x->freq_hz),
                  "freq_hz %s vs %.17g (unit %g)", ff, x->freq_hz, unit);
        const char *g[2] = {glo, ghi};
        double cz[2] = {creal(x->z_lo), creal(x->z_hi)}, rad[2] = {x->radius_lo, x->radius_hi};
        fiv_stability_t s[2] = {x->stability_lo, x->stability_hi};
        for (int q = 0; q < 2; q++) {
            double p = strtod(g[q], NULL);
            if (s[q] == FIV_UNSTABLE) FIV_CHECK(t, p > 0 && p <= cz[q] - rad[q], "unstable growth %s vs %.17g +- %g", g[q], cz[q], rad[q]);
            if (s[q] == FIV_STABLE) FIV_CHECK(t, p < 0 && p >= cz[q] + rad[q], "stable growth %s vs %.17g +- %g", g[q], cz[q], rad[q]);
        }
        FIV_CHECK(t, !strcmp(slo, fiv_stability_name(x->stability_lo)) && !strcmp(shi, fiv_stability_name(x->stability_hi)),
                  "stabilities '%s' '%s'", slo, shi);
    }
    FIV_CHECK(t, k == r.n && r.n > 0, "%ld rows read of %ld", k, r.n);
    free(buf);
    fiv_boundary_clear(&r);
    fiv_model_clear(&m);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_boundary");
    closed_form(&t);
    table1(&t);
    random_tables(&t);
    recrossing_in_one_step(&t);
    marginal_end(&t);
    degree_end(&t);
    bad_input(&t);
    csv_read_back(&t);
    return fiv_test_end(&t);
}
