/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Automatic mode selection (reduce.h): properties first, then the paper's four selections. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/reduce.h"
#include "testutil.h"

static void select_names(char *buf, size_t size, const fiv_model_t *m, double f, long samples)
{
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    o.samples = samples;
    fiv_selection_t s;
    fiv_err_t err;
    if (fiv_reduce_select(&s, m, f, &o, &err)) {
        snprintf(buf, size, "error: %.200s", err.msg);
        return;
    }
    fiv_selection_names(buf, size, &s, m, FIV_ORDER_PAPER);
    fiv_selection_clear(&s);
}

/* Property: the grid of 2n - 1 samples contains the grid of n (same band), so its union of top modes
 * contains the smaller one's; and the selection has between top and samples * top modes. */
static void nested_grids(fiv_test_t *t)
{
    long bad = 0;
    for (int trial = 0; trial < 40; trial++) {
        fiv_model_t m;
        fiv_test_random_model(t, &m, fiv_test_int(t, 4, 12), 1, 1, 1);
        double f = fiv_test_loguniform(t, 50, 15000);
        fiv_reduce_opts_t o;
        fiv_reduce_opts_default(&o);
        o.band = fiv_test_uniform(t, 0, 0.3);
        o.top = fiv_test_int(t, 1, 3);
        o.samples = fiv_test_int(t, 2, 8);
        o.measure = (fiv_measure_t)fiv_test_int(t, 0, 2);
        fiv_selection_t a, b;
        fiv_err_t err;
        int rc = fiv_reduce_select(&a, &m, f, &o, &err);
        o.samples = 2 * o.samples - 1;
        rc |= fiv_reduce_select(&b, &m, f, &o, &err);
        FIV_CHECK(t, rc == 0, "select failed: %s", err.msg);
        if (rc) {
            fiv_model_clear(&m);
            continue;
        }
        int ok = a.n_selected >= a.top && a.n_selected <= a.top * a.samples;
        for (long j = 0; j < a.n_modes; j++) ok &= !a.selected[j] || b.selected[j];
        if (!ok) bad++;
        fiv_selection_clear(&a);
        fiv_selection_clear(&b);
        fiv_model_clear(&m);
    }
    FIV_CHECK(t, bad == 0, "%ld of 40 random models broke the nested-grid property", bad);
}

/* Property: the scan at a frequency gives the same selection as fiv_reduce_select there. */
static void scan_matches_select(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "-0.5", "inf", "0", "0.005");
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    fiv_scan_t sc;
    fiv_err_t err;
    int rc = fiv_reduce_scan(&sc, &m, 0, 15000, 250, &o, &err);
    FIV_CHECK(t, rc == 0 && sc.n_freq == 61, "scan: rc %d, %ld frequencies (%s)", rc, sc.n_freq, rc ? err.msg : "");
    long bad = 0;
    for (long k = 0; !rc && k < sc.n_freq; k++) {
        fiv_selection_t s;
        if (fiv_reduce_select(&s, &m, sc.f_hz[k], &o, &err)) {
            bad++;
            continue;
        }
        for (long j = 0; j < s.n_modes; j++) bad += !s.selected[j] != !sc.selected[k * s.n_modes + j];
        fiv_selection_clear(&s);
    }
    FIV_CHECK(t, bad == 0, "%ld disagreements between the scan and the selection", bad);
    if (!rc) fiv_scan_clear(&sc);
    fiv_model_clear(&m);
}

/* Significance on a mode's own frequency: +inf (D, E2, damped with zeta 0), finite damped with zeta > 0,
 * 0 when the mode has no term; and the selection at that frequency ranks the mode first, no NaN. */
static void infinite_significance(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "0.5", "inf", "0", "0.005");
    const fiv_mode_t *pin3 = NULL, *disc9 = NULL;
    long j3 = -1;
    for (size_t j = 0; j < m.table.n; j++) {
        if (!strcmp(m.table.modes[j].name, "pin3")) pin3 = &m.table.modes[j], j3 = (long)j;
        if (!strcmp(m.table.modes[j].name, "disc9")) disc9 = &m.table.modes[j];
    }
    double f3 = pin3->f_hz.d;
    FIV_CHECK(t, isinf(fiv_significance(pin3, 0.5, f3, FIV_MEASURE_D)), "S_D on pin3's frequency is %g",
              fiv_significance(pin3, 0.5, f3, FIV_MEASURE_D));
    FIV_CHECK(t, isinf(fiv_significance(pin3, 0.5, f3, FIV_MEASURE_E2)), "S_E2 on pin3's frequency not inf%s", "");
    double sd = fiv_significance(pin3, 0.5, f3, FIV_MEASURE_DAMPED);
    FIV_CHECK(t, isfinite(sd) && sd > 0, "damped S on resonance with zeta 0.005: %g", sd);
    fiv_mode_t undamped = *pin3;
    fiv_num_from_double(&undamped.zeta, 0);
    FIV_CHECK(t, isinf(fiv_significance(&undamped, 0.5, f3, FIV_MEASURE_DAMPED)), "damped S, zeta 0: not inf%s", "");
    FIV_CHECK(t, fiv_significance(disc9, 0.5, disc9->f_hz.d, FIV_MEASURE_E2) == 0, "disc9 has a22 = 0: S_E2 %g",
              fiv_significance(disc9, 0.5, disc9->f_hz.d, FIV_MEASURE_E2));
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    fiv_selection_t s;
    fiv_err_t err;
    int rc = fiv_reduce_select(&s, &m, f3, &o, &err);
    FIV_CHECK(t, rc == 0, "select at pin3's frequency failed: %s", err.msg);
    if (!rc) {
        long mid = s.samples / 2, nan = 0;
        for (long k = 0; k < s.samples * s.n_modes; k++) nan += isnan(s.sig[k]);
        FIV_CHECK(t, s.sample_hz[mid] == f3 && isinf(s.sig[mid * s.n_modes + j3]) && s.rank[mid * s.top] == j3,
                  "middle sample %.17g Hz: S(pin3) = %g, first ranked %ld", s.sample_hz[mid], s.sig[mid * s.n_modes + j3],
                  s.rank[mid * s.top]);
        FIV_CHECK(t, nan == 0, "%ld NaN significances", nan);
        fiv_selection_clear(&s);
    }
    fiv_model_clear(&m);
}

/* Property: a local model of every mode is the global model: same roots, zero distances. */
static void full_selection_is_global(fiv_test_t *t)
{
    fiv_model_t m;
    fiv_test_table1_model(&m, "-0.5", "inf", "0", "0.005");
    fiv_reduce_opts_t o;
    fiv_reduce_opts_default(&o);
    o.top = 16;
    o.samples = 1;
    fiv_selection_t s;
    fiv_err_t err;
    fiv_model_t local;
    fiv_compare_t c;
    int rc = fiv_reduce_select(&s, &m, 3000, &o, &err) || fiv_selection_model(&local, &m, &s, &err);
    FIV_CHECK(t, rc == 0 && s.n_selected == 16, "select all: %s", err.msg);
    if (rc) return;
    rc = fiv_reduce_compare(&c, &m, &local, FIV_FUNC_D, 0, 20000, 16, &err);
    FIV_CHECK(t, rc == 0, "compare: %s", err.msg);
    if (!rc) {
        double worst = 0;
        for (long i = 0; i < c.local.n; i++) worst = fmax(worst, cabs(c.local.z[i] - c.global.z[c.local_nearest[i]]));
        FIV_CHECK(t, c.local.n == 30 && c.global.n == 30 && worst == 0, "%ld/%ld roots, worst distance %g", c.local.n,
                  c.global.n, worst);
        fiv_compare_clear(&c);
    }
    fiv_model_clear(&local);
    fiv_selection_clear(&s);
    fiv_model_clear(&m);
}

/* The paper's selections (section 7; doc/model.md): 1/kn = 0, epsN0 = 0, 21 samples over +-10 %, top 3. */
static void paper_selections(fiv_test_t *t)
{
    static const struct {
        const char *mu;
        double f;
        long samples;
        const char *want;
    } cases[] = {
        {"-0.5", 3000, 21, "pin2,pin3,disc4,disc5"},
        {"0.5", 3000, 21, "pin3,disc4,disc5"},
        {"0.5", 1000, 21, "pin2,pin3,disc2,disc3"},
        {"0.5", 11000, 21, "pin3,pin4,disc8,disc10,disc11,disc12"},
        {"0.5", 11000, 3, "pin3,pin4,disc8,disc10,disc12"},  /* too few samples: disc 11 is missed */
        {"0.5", 11000, 11, "pin3,pin4,disc8,disc10,disc12"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        fiv_model_t m;
        fiv_test_table1_model(&m, cases[k].mu, "inf", "0", "0.005");
        char got[512];
        select_names(got, sizeof got, &m, cases[k].f, cases[k].samples);
        FIV_CHECK(t, !strcmp(got, cases[k].want), "mu %s, %g Hz, %ld samples: selected %s, the paper %s", cases[k].mu,
                  cases[k].f, cases[k].samples, got, cases[k].want);
        fiv_model_clear(&m);
    }
}

/* The command line: one CSV on standard output, the modes, with exactly the paper's selection marked
 * selected; the selection as --modes spells it on standard error; and bad arguments (exit 2, one line
 * on stderr, nothing on stdout). */
static void command_line(fiv_test_t *t)
{
    char cmd[1024], *out = NULL, *err = NULL;
    snprintf(cmd, sizeof cmd, "%s reduce --mu -0.5 --freq 3000", FIV_BINARY);
    int rc = fiv_test_run(cmd, &out, &err);
    char selected[256] = "";
    long rows = 0;
    const char *header = "mode,mode_freq_hz,selected,times_in_top,max_significance,significance_at_freq\n";
    int one_csv = out && !strncmp(out, header, strlen(header));
    for (const char *line = out ? strchr(out, '\n') : NULL; line && line[1]; line = strchr(line + 1, '\n')) {
        char name[32], sel[8];
        rows++;
        if (sscanf(line + 1, "%31[^,],%*[^,],%7[^,]", name, sel) != 2) one_csv = 0;
        else if (!strcmp(sel, "yes")) snprintf(selected + strlen(selected), sizeof selected - strlen(selected), "%s%s",
                                               *selected ? "," : "", name);
    }
    FIV_CHECK(t, rc == 0 && one_csv && rows == 16 && !strcmp(selected, "pin2,disc4,pin3,disc5") && err &&
                     strstr(err, "selected: pin2,pin3,disc4,disc5 "),
              "fiv reduce: exit %d, selected '%s' in %ld rows, stderr %s", rc, selected, rows, err ? err : "");
    free(out), free(err);
    static const char *const bad[] = {
        "reduce --freq -3000", "reduce --freq abc", "reduce", "reduce --freq 3000 --scan 0:15000",
        "reduce --scan 15000:0", "reduce --scan 0:", "reduce --scan 0:15000:5", "reduce --scan -1:100",
        "reduce --scan 0:15000 --step 0", "reduce --freq 3000 --band 1.5", "reduce --freq 3000 --top 0",
        "reduce --freq 3000 --measure E1", "reduce --freq 3000 --samples 0", "reduce --freq 3000 --bogus",
    };
    for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
        snprintf(cmd, sizeof cmd, "%s %s", FIV_BINARY, bad[k]);
        out = err = NULL;
        rc = fiv_test_run(cmd, &out, &err);
        int lines = 0;
        for (const char *p = err; p && *p; p++) lines += *p == '\n';
        FIV_CHECK(t, rc == 2 && out && !*out && lines == 1, "'%s': exit %d, %d stderr lines, stdout '%.60s'", bad[k], rc,
                  lines, out ? out : "");
        free(out), free(err);
    }
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_reduce");
    nested_grids(&t);
    scan_matches_select(&t);
    infinite_significance(&t);
    full_selection_is_global(&t);
    paper_selections(&t);
    command_line(&t);
    return fiv_test_end(&t);
}
