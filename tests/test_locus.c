/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Root loci (locus.h): properties of the continuation first, then the paper's limits on Table 1. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/locus.h"
#include "fiv/match.h"
#include "fiv/modal.h"
#include "fiv/model_vary.h"
#include "fiv/params.h"
#include "testutil.h"

static void table_model(fiv_model_t *out, const char *modes, const char *mu, const char *kn, const char *eps)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, mu, kn, eps, "0.005");
    fiv_table_t sel;
    fiv_err_t err;
    if (fiv_table_select(&sel, &m.table, modes, -INFINITY, INFINITY, &err) || fiv_model_init(out, &sel, &m.c, &err)) {
        fprintf(stderr, "table_model: %s\n", err.msg);
        abort();
    }
    fiv_table_clear(&sel);
    fiv_model_clear(&m);
}

/* Property: p_D = P/kn + sum_j (a11 + mu a12)_j prod_{k != j} den_k has s^(2N-1) / s^(2N) = sum 2 zeta w
 * for every finite kn, so the roots' sum is the poles' sum all along the locus (within the certified
 * radii and rounding). And the continuation keeps identities: every solve where a root moved more than
 * a third of the way to another is one the locus reports as ambiguous (a branch point, where two roots
 * meet on the real axis and have no identity to keep). */
static void sum_and_identity(fiv_test_t *t)
{
    long bad_sum = 0, unreported = 0, runs = 0;
    for (int trial = 0; trial < 6; trial++) {
        fiv_model_t m;
        fiv_test_random_model(t, &m, fiv_test_int(t, 2, 5), 1, 1, 1);
        fiv_sweep_t sw;
        fiv_err_t err;
        fiv_sweep_parse(&sw, "kn=1e3:1e9:13", &err);
        fiv_locus_opts_t o;
        fiv_locus_opts_default(&o);
        o.checks = 0;
        fiv_locus_t l;
        if (fiv_locus_run(&l, &m, FIV_FUNC_D, &sw, &o, &err)) {
            FIV_CHECK(t, 0, "locus failed: %s", err.msg);
            fiv_model_clear(&m);
            continue;
        }
        runs++;
        double sp = 0, mag = 0;
        for (long i = 0; i < l.npoles; i++) sp += creal(l.poles[i]), mag += cabs(l.poles[i]);
        for (long k = 0; k < l.steps; k++) {
            double sz = 0, rad = 0;
            for (long i = 0; i < l.n; i++) sz += creal(l.z[k * l.n + i]), rad += l.radius[k * l.n + i];
            if (!(fabs(sz - sp) <= rad + 1e-9 * mag)) bad_sum++;
        }
        long jumps = 0;
        for (long k = 1; k < l.ntrace; k++) {
            const double complex *a = l.trace_z + (k - 1) * l.n, *b = l.trace_z + k * l.n;
            int jump = 0;
            for (long i = 0; i < l.n; i++) {
                double sep = INFINITY;
                for (long j = 0; j < l.n; j++)
                    if (j != i) sep = fmin(sep, cabs(a[i] - a[j]));
                jump |= !(cabs(b[i] - a[i]) <= sep / 3);
            }
            jumps += jump;
        }
        if (jumps > l.ambiguous) unreported += jumps - l.ambiguous;
        fiv_locus_clear(&l);
        fiv_model_clear(&m);
    }
    FIV_CHECK(t, runs == 6 && bad_sum == 0, "%ld values where the roots' sum left the poles' sum", bad_sum);
    FIV_CHECK(t, unreported == 0, "%ld continuation jumps not reported as ambiguous", unreported);
}

/* Property: the locus's first and last rows are the roots an independent solve finds there (as sets). */
static void ends_match_fresh_solves(fiv_test_t *t)
{
    fiv_model_t m;
    table_model(&m, "pin2,pin3,disc4,disc5", "-0.5", "2e6", "10");
    fiv_sweep_t sw;
    fiv_err_t err;
    fiv_sweep_parse(&sw, "epsN0=1e-2:1e2:9", &err);
    fiv_locus_opts_t o;
    fiv_locus_opts_default(&o);
    o.checks = 0;
    fiv_locus_t l;
    int rc = fiv_locus_run(&l, &m, FIV_FUNC_E1, &sw, &o, &err);
    FIV_CHECK(t, rc == 0 && l.n == 17 && l.uncertified == 0, "E1 locus: rc %d, %ld roots, %ld uncertified", rc, l.n,
              rc ? 0 : l.uncertified);
    for (int e = 0; e < 2 && !rc; e++) {
        fiv_model_t mv;
        fiv_model_vary(&mv, &m, "epsN0", e ? 1e2 : 1e-2, &err);
        fiv_rootset_t rs;
        fiv_rootset_solve(&rs, &mv, FIV_FUNC_E1, 16, NULL, 0, &err);
        long *match = malloc(sizeof(long) * (size_t)rs.n);
        double *rel = malloc(sizeof(double) * (size_t)rs.n), worst = 0;
        fiv_match_points(match, rel, l.z + (e ? l.steps - 1 : 0) * l.n, l.n, rs.z, rs.n, 1);
        for (long i = 0; i < l.n; i++) worst = fmax(worst, match[i] < 0 ? INFINITY : rel[i]);
        FIV_CHECK(t, worst < 1e-13, "end %d: locus roots off a fresh solve by %.3e relative", e, worst);
        free(match), free(rel);
        fiv_rootset_clear(&rs);
        fiv_model_clear(&mv);
    }
    if (!rc) fiv_locus_clear(&l);
    fiv_model_clear(&m);
}

/* Independent of locus_check.c: every root at kn = 1e-2 within 1e-6 relative of a distinct pole, and at
 * kn = 1e14 every zero of D (1/kn = 0) within 1e-6 of a distinct root; the two left over far off. */
static void limits_by_hand(fiv_test_t *t, const char *mu)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, mu, "2e6", "0", "0.005");
    fiv_err_t err;
    fiv_model_t lo, hi, rigid;
    fiv_model_vary(&lo, &m, "kn", 1e-2, &err);
    fiv_model_vary(&hi, &m, "kn", 1e14, &err);
    fiv_model_vary(&rigid, &m, "kn", INFINITY, &err);
    fiv_rootset_t rl, rh, rz;
    int rc = fiv_rootset_solve(&rl, &lo, FIV_FUNC_D, 16, NULL, 0, &err) ||
             fiv_rootset_solve(&rh, &hi, FIV_FUNC_D, 16, NULL, 0, &err) ||
             fiv_rootset_solve(&rz, &rigid, FIV_FUNC_D, 16, NULL, 0, &err);
    FIV_CHECK(t, rc == 0, "solve: %s", err.msg);
    if (rc) return;
    double complex poles[32];
    fiv_uncoupled_poles(poles, &m);
    long match[32];
    double rel[32], worst = 0;
    fiv_match_points(match, rel, rl.z, rl.n, poles, 32, 0);
    for (long i = 0; i < rl.n; i++) worst = fmax(worst, match[i] < 0 ? INFINITY : rel[i]);
    FIV_CHECK(t, rl.n == 32 && worst <= 1e-6, "mu %s, kn = 1e-2: %ld roots, worst relative distance to a pole %.3e",
              mu, rl.n, worst);
    /* match the zeros to the roots: each zero gets its own root */
    long zm[32];
    double zr[32];
    worst = 0;
    fiv_match_points(zm, zr, rz.z, rz.n, rh.z, rh.n, 0);
    int used[32] = {0};
    for (long i = 0; i < rz.n; i++) {
        worst = fmax(worst, zm[i] < 0 ? INFINITY : zr[i]);
        if (zm[i] >= 0) used[zm[i]] = 1;
    }
    double far = INFINITY;
    for (long j = 0; j < rh.n; j++)
        if (!used[j]) far = fmin(far, cabs(rh.z[j]));
    FIV_CHECK(t, rz.n == 30 && rh.n == 32 && worst <= 1e-6 && far > 1e7,
              "mu %s, kn = 1e14: %ld zeros, worst relative distance %.3e, vanishing roots at |s| >= %.3e", mu, rz.n,
              worst, far);
    fiv_rootset_clear(&rl), fiv_rootset_clear(&rh), fiv_rootset_clear(&rz);
    fiv_model_clear(&lo), fiv_model_clear(&hi), fiv_model_clear(&rigid), fiv_model_clear(&m);
}

/* The built-in checks on the paper's model, both directions: kn -> 0, kn -> inf with the asymptote. */
static void builtin_kn_checks(fiv_test_t *t, const char *mu)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, mu, "2e6", "0", "0.005");
    fiv_sweep_t sw;
    fiv_err_t err;
    fiv_sweep_parse(&sw, "kn=1e2:1e10", &err);
    fiv_locus_opts_t o;
    fiv_locus_opts_default(&o);
    fiv_locus_check_t c[2];
    long n = 0;
    int rc = fiv_locus_checks(c, &n, &m, FIV_FUNC_D, &sw, &o, &err);
    FIV_CHECK(t, rc == 0 && n == 2, "checks: rc %d, %ld of them (%s)", rc, n, rc ? err.msg : "");
    if (!rc && n == 2) {
        FIV_CHECK(t, c[0].pass && c[0].matched == 32 && c[0].left == 0 && c[0].worst <= 1e-6,
                  "mu %s kn -> 0: %ld of 32 matched, worst %.3e", mu, c[0].matched, c[0].worst);
        FIV_CHECK(t, c[1].pass && c[1].matched == 30 && c[1].left == 2 && c[1].has_asym && c[1].asym < 0 &&
                         c[1].asym_err <= 1e-3 * fabs(c[1].asym),
                  "mu %s kn -> inf: %ld of 30 matched (worst %.3e), %ld vanish, asymptote %.6g off by %.3e", mu,
                  c[1].matched, c[1].worst, c[1].left, c[1].asym, c[1].asym_err);
    }
    fiv_model_clear(&m);
}

/* epsN0 -> 0 and -> inf on a small E1 model with contact stiffness. */
static void builtin_eps_checks(fiv_test_t *t)
{
    fiv_model_t m;
    table_model(&m, "pin2,pin3,disc5", "0.5", "2e6", "10");
    fiv_sweep_t sw;
    fiv_err_t err;
    fiv_sweep_parse(&sw, "epsN0=1e-4:1e4", &err);
    fiv_locus_opts_t o;
    fiv_locus_opts_default(&o);
    fiv_locus_check_t c[2];
    long n = 0;
    int rc = fiv_locus_checks(c, &n, &m, FIV_FUNC_E1, &sw, &o, &err);
    FIV_CHECK(t, rc == 0 && n == 2, "eps checks: rc %d, %ld (%s)", rc, n, rc ? err.msg : "");
    if (!rc && n == 2) {
        /* -> 0: 6 zeros of D + 6 poles, one root near -kt/epsN0 = -2e14 */
        FIV_CHECK(t, c[0].pass && c[0].limits == 12 && c[0].left == 1 &&
                         fabs(creal(c[0].left_z[0]) + 2e14) < 1e-3 * 2e14,
                  "epsN0 -> 0: %ld of %ld, left %ld at %g", c[0].matched, c[0].limits, c[0].left, creal(c[0].left_z[0]));
        /* -> inf: 13 zeros of s[...] P Q, one at the origin */
        FIV_CHECK(t, c[1].pass && c[1].limits == 13 && c[1].left == 0, "epsN0 -> inf: %ld of %ld (worst %.3e)",
                  c[1].matched, c[1].limits, c[1].worst);
    }
    fiv_model_clear(&m);
}

static void sweep_parsing(fiv_test_t *t)
{
    fiv_sweep_t s;
    fiv_err_t err;
    FIV_CHECK(t, fiv_sweep_parse(&s, "kn=1e2:1e10", &err) == 0 && s.steps == 81 && s.log &&
                     fiv_sweep_value(&s, 0) == 1e2 && fiv_sweep_value(&s, 80) == 1e10 &&
                     fabs(fiv_sweep_value(&s, 40) / 1e6 - 1) < 1e-12,
              "kn=1e2:1e10: %ld steps", s.steps);
    FIV_CHECK(t, fiv_sweep_parse(&s, "mu=-0.6:0.6:5", &err) == 0 && !s.log && s.steps == 5 && fiv_sweep_value(&s, 2) == 0,
              "mu sweep%s", "");
    static const char *const bad[] = {"kn=1e2", "kn=0:1e3", "foo=1:2", "kn=1e2:1e10:1", "kn=inf:1e3", "mu=0.5:0.5",
                                      "kn=1e2:1e10:x", "kn=1:2:3:4", "kn", "=1:2", "epsN0=-1:1", "kn=nan:1"};
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++)
        FIV_CHECK(t, fiv_sweep_parse(&s, bad[k], &err) == FIV_EINPUT, "'%s' accepted", bad[k]);
    char cmd[512], *out, *er;
    for (size_t k = 0; k < 4; k++) {
        snprintf(cmd, sizeof cmd, "%s locus --sweep '%s'", FIV_BINARY, bad[k]);
        out = er = NULL;
        int rc = fiv_test_run(cmd, &out, &er);
        int lines = 0;
        for (const char *p = er; p && *p; p++) lines += *p == '\n';
        FIV_CHECK(t, rc == 2 && out && !*out && lines == 1, "'%s': exit %d, %d lines", cmd, rc, lines);
        free(out), free(er);
    }
}

/* The command: one CSV on standard output (its header the first line, no comment lines), the checks
 * reported on standard error, all passed. */
static void command_line(fiv_test_t *t)
{
    char cmd[512], *out = NULL, *er = NULL;
    snprintf(cmd, sizeof cmd, "%s locus --modes pin2,pin3,disc5 --mu -0.5 --sweep kn=1e4:1e8:9", FIV_BINARY);
    int rc = fiv_test_run(cmd, &out, &er);
    const char *header = "kn,root,re,im,radius,status,freq_hz,growth,stability,freq_radius\n";
    FIV_CHECK(t, rc == 0 && out && !strncmp(out, header, strlen(header)) &&
                     !strchr(out, '#') && er && strstr(er, "fiv locus: check: kn -> 0") &&
                     strstr(er, "fiv locus: check: kn -> inf") && !strstr(er, "FAIL"),
              "fiv locus: exit %d: %s", rc, er ? er : "");
    free(out), free(er);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_locus");
    sum_and_identity(&t);
    ends_match_fresh_solves(&t);
    limits_by_hand(&t, "0.5");
    limits_by_hand(&t, "-0.5");
    builtin_kn_checks(&t, "0.5");
    builtin_kn_checks(&t, "-0.5");
    builtin_eps_checks(&t);
    sweep_parsing(&t);
    command_line(&t);
    return fiv_test_end(&t);
}
