/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Properties of the sweep module (sweep.h): designs, records, families, the summary, the block runner. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/match.h"
#include "fiv/model_vary.h"
#include "fiv/perturb.h"
#include "fiv/rootset.h"
#include "fiv/sweep.h"
#include "testutil.h"

/* Property: the quasi-random designs are evenly spread (every 1/16 slice of every coordinate holds 16 +- 2
 * of 256 points, where independent uniform points would miss that band about a third of the time, slice
 * by slice) and their coordinates are not copies of one another; the random design is the same for the
 * same seed and different for another; every point lies in the unit cube. */
static void designs_spread(fiv_test_t *t)
{
    const long n = 256, d = 3;
    for (int kind = FIV_DESIGN_SOBOL; kind <= FIV_DESIGN_NIEDERREITER; kind++) {
        fiv_design_t g;
        fiv_err_t err;
        FIV_CHECK(t, fiv_design_init(&g, (fiv_design_kind_t)kind, d, n, 1, &err) == FIV_OK, "%s", err.msg);
        long worst = 0, outside = 0;
        for (long j = 0; j < d; j++) {
            long bins[16] = {0};
            for (long k = 0; k < n; k++) {
                double u = g.u[k * d + j];
                if (!(u >= 0 && u <= 1)) outside++;
                else bins[u >= 1 ? 15 : (int)(u * 16)]++;
            }
            for (int b = 0; b < 16; b++) worst = labs(bins[b] - 16) > worst ? labs(bins[b] - 16) : worst;
        }
        double same = 0;
        for (long k = 0; k < n; k++) same += g.u[k * d] == g.u[k * d + 1];
        FIV_CHECK(t, outside == 0 && worst <= 2 && same < n / 4, "%s: %ld outside, bins off by %ld, %g copies",
                  fiv_design_name((fiv_design_kind_t)kind), outside, worst, same);
        fiv_design_clear(&g);
    }
    fiv_design_t a, b, c;
    fiv_err_t err;
    fiv_design_init(&a, FIV_DESIGN_RANDOM, 2, 50, 7, &err);
    fiv_design_init(&b, FIV_DESIGN_RANDOM, 2, 50, 7, &err);
    fiv_design_init(&c, FIV_DESIGN_RANDOM, 2, 50, 8, &err);
    FIV_CHECK(t, !memcmp(a.u, b.u, sizeof(double) * 100) && memcmp(a.u, c.u, sizeof(double) * 100),
              "random design: seed 7 twice differs, or seed 8 repeats it");
    fiv_design_clear(&a), fiv_design_clear(&b), fiv_design_clear(&c);
    /* a grid of 4^2: the last parameter fastest, both ends exactly */
    fiv_vary_t v = {"mu", 0.3, 0.7};
    fiv_design_init(&a, FIV_DESIGN_GRID, 2, 16, 0, &err);
    FIV_CHECK(t, fiv_design_value(&a, &v, 0, 1) == 0.3 && fiv_design_value(&a, &v, 3, 1) == 0.7 &&
                     fiv_design_value(&a, &v, 3, 0) == 0.3 && fiv_design_value(&a, &v, 15, 0) == 0.7,
              "grid ends not exact or not in order");
    fiv_design_clear(&a);
    FIV_CHECK(t, fiv_design_init(&a, FIV_DESIGN_GRID, 2, 15, 0, &err) == FIV_EINPUT && strstr(err.msg, "9 or 16"),
              "grid of 15 over 2: %s", err.msg);
}

/* E1's Table 1 model (kn = 2e6, epsN0 = 10) and sweep options over mu and f.pin3. */
static void inputs_of(fiv_model_t *m, fiv_sweep_opts_t *o, fiv_func_t *f, const char *func, fiv_design_kind_t kind,
                      long samples, long trials)
{
    fiv_err_t err;
    fiv_table_t tab;
    fiv_table_default(&tab, &err);
    fiv_contact_t c;
    fiv_contact_default(&c);
    fiv_num_parse(&c.kn, "2e6", &err);
    c.kt = c.kn;
    fiv_num_parse(&c.epsN0, "10", &err);
    fiv_model_init(m, &tab, &c, &err);
    fiv_table_clear(&tab);
    fiv_sweep_opts_default(o);
    fiv_vary_parse(&o->vary[0], "mu=0.4:0.6", &err);
    fiv_vary_parse(&o->vary[1], "f.pin3=0.95:1.05", &err);
    o->nvary = 2;
    o->design = kind;
    o->samples = samples;
    o->trials = trials;
    fiv_func_parse(f, func, &err);
}

static void plan_of(fiv_test_t *t, fiv_sweep_plan_t *p, const char *func, fiv_design_kind_t kind, long samples,
                    long trials)
{
    fiv_model_t m;
    fiv_sweep_opts_t o;
    fiv_func_t f;
    fiv_err_t err;
    inputs_of(&m, &o, &f, func, kind, samples, trials);
    int rc = fiv_sweep_plan_init(p, &m, f, &o, &err);
    FIV_CHECK(t, rc == FIV_OK, "plan: %s", err.msg);
    fiv_model_clear(&m);
}

/* Property: the plan's sensitivities computed in blocks, as MPI ranks share them (rows [0, k) on one
 * thread in one plan, [k, n) on two threads in another, merged), are the very bits of the plan made in
 * one go, each row also the bits of fiv_root_dz_dtheta for that root alone; plan_dz writes only its
 * own rows; and the rows are real sensitivities (finite, not all zero). */
static void plan_in_blocks(fiv_test_t *t, const fiv_sweep_plan_t *whole)
{
    fiv_model_t m;
    fiv_sweep_opts_t o;
    fiv_func_t f;
    fiv_err_t err;
    inputs_of(&m, &o, &f, "E1", whole->o.design, whole->o.samples, whole->o.trials);
    fiv_sweep_plan_t a, b;
    int rc = fiv_sweep_plan_begin(&a, &m, f, &o, &err) || fiv_sweep_plan_begin(&b, &m, f, &o, &err);
    FIV_CHECK(t, rc == FIV_OK, "plan_begin: %s", err.msg);
    fiv_model_clear(&m);
    if (rc) return;
    long n = a.nfam, d = a.o.nvary, k = n / 3;
    FIV_CHECK(t, fiv_sweep_plan_dz(&a, 0, k, 1, &err) == FIV_OK && fiv_sweep_plan_dz(&b, k, n, 2, &err) == FIV_OK,
              "plan_dz: %s", err.msg);
    long outside = 0, nonzero = 0, alone = 0;
    for (long i = k * d; i < n * d; i++) outside += a.fam_dz[i] != 0; /* a's rows past its block untouched */
    for (long i = 0; i < k * d; i++) outside += b.fam_dz[i] != 0;
    memcpy(b.fam_dz, a.fam_dz, sizeof(double complex) * (size_t)(k * d)); /* the exchange */
    for (long i = 0; i < n * d; i++) nonzero += b.fam_dz[i] != 0 && isfinite(creal(b.fam_dz[i]));
    for (long i = 0; i < n; i += 7)
        for (long q = 0; q < d; q++) {
            const char *name = a.o.vary[q].name;
            double complex g = fiv_root_dz_dtheta(&a.centre_model, f, name, fiv_model_param(&a.centre_model, name),
                                                  a.fam_z[i]);
            alone += memcmp(&g, &b.fam_dz[i * d + q], sizeof g) != 0;
        }
    FIV_CHECK(t, n == whole->nfam && !memcmp(b.fam_dz, whole->fam_dz, sizeof(double complex) * (size_t)(n * d)),
              "sensitivities in blocks differ from the plan's in one go");
    FIV_CHECK(t, outside == 0 && alone == 0 && nonzero >= n * d - 2,
              "%ld rows written outside the block, %ld differ from one root alone, %ld of %ld nonzero", outside,
              alone, nonzero, n * d);
    fiv_sweep_plan_clear(&a);
    fiv_sweep_plan_clear(&b);
}

/* Property: fiv_match_points says when it cannot hold its na x nb pairs (FIV_ENOMEM, every match -1),
 * instead of returning no matches as if there were none; and matches a small case exactly. */
static void match_out_of_memory(fiv_test_t *t)
{
    double complex a[3] = {1, 2 * I, -3}, b[3] = {-3.001, 1.001, 2.001 * I};
    long match[3];
    double rel[3];
    FIV_CHECK(t, fiv_match_points(match, rel, a, 3, b, 3, 1) == FIV_OK && match[0] == 1 && match[1] == 2 &&
                     match[2] == 0, "3 points: matched %ld %ld %ld", match[0], match[1], match[2]);
    /* more pairs than memory can address: b is never read (the pairs cannot be held) */
    long nb = (long)(SIZE_MAX / 16 / 2);
    FIV_CHECK(t, fiv_match_points(match, rel, a, 3, b, nb, 1) == FIV_ENOMEM && match[0] == -1 && match[1] == -1 &&
                     match[2] == -1, "an impossible pair count not refused");
}

/* Property: a record reads back to the same sample (formatting the parsed sample gives the same bytes),
 * and a record damaged anywhere (one byte changed) or torn (cut short) is refused, never misread. */
static void records_round_trip(fiv_test_t *t, const fiv_sweep_plan_t *p)
{
    fiv_sweep_sample_t s, back;
    fiv_err_t err;
    FIV_CHECK(t, fiv_sweep_sample_run(&s, p, 3, &err) == FIV_OK && s.n == p->nfam, "sample 3: %s", err.msg);
    char *line, *again;
    size_t len, len2;
    fiv_sweep_record_format(&line, &len, &s, &err);
    FIV_CHECK(t, fiv_sweep_record_parse(&back, line, len, p->o.samples) == FIV_OK, "record refused");
    fiv_sweep_record_format(&again, &len2, &back, &err);
    FIV_CHECK(t, len == len2 && !memcmp(line, again, len), "record does not read back to itself");
    long accepted = 0;
    for (size_t i = 0; i < len; i += 1 + len / 50) {
        char keep = line[i];
        line[i] = keep == '7' ? '8' : '7';
        fiv_sweep_sample_t x;
        if (fiv_sweep_record_parse(&x, line, len, p->o.samples) == FIV_OK) accepted++, fiv_sweep_sample_clear(&x);
        line[i] = keep;
    }
    for (size_t cut = 1; cut < len; cut += 1 + len / 20) {
        fiv_sweep_sample_t x;
        if (fiv_sweep_record_parse(&x, line, cut, p->o.samples) == FIV_OK) accepted++, fiv_sweep_sample_clear(&x);
    }
    FIV_CHECK(t, accepted == 0, "%ld damaged or torn records accepted", accepted);
    free(line), free(again);
    fiv_sweep_sample_clear(&s), fiv_sweep_sample_clear(&back);
}

/* Property: at the centre of the design (a grid of one point is the centre) every root is its own
 * family: each family once, at distance 0, its interval holding that family's centre root. */
static void centre_is_itself(fiv_test_t *t)
{
    fiv_sweep_plan_t p;
    plan_of(t, &p, "E1", FIV_DESIGN_GRID, 1, 0);
    fiv_sweep_sample_t s;
    fiv_err_t err;
    FIV_CHECK(t, fiv_sweep_sample_run(&s, &p, 0, &err) == FIV_OK, "%s", err.msg);
    char *seen = calloc((size_t)p.nfam + 1, 1);
    long bad = 0;
    for (long i = 0; i < s.n; i++) {
        long f = s.roots[i].family;
        if (f < 0 || f >= p.nfam || seen[f]++ || strncmp(strchr(s.roots[i].row, ',') + 1, "0.000e+00,", 10) ||
            !(s.roots[i].growth_lo <= creal(p.fam_z[f]) && creal(p.fam_z[f]) <= s.roots[i].growth_hi) ||
            !(s.roots[i].freq_lo <= cimag(p.fam_z[f]) / (FIV_TWO_PI) && cimag(p.fam_z[f]) / (FIV_TWO_PI) <= s.roots[i].freq_hi))
            bad++;
    }
    FIV_CHECK(t, s.n == p.nfam && p.nfam == 65 && bad == 0, "%ld of %ld roots not their own family", bad, s.n);
    free(seen);
    fiv_sweep_sample_clear(&s);
    fiv_sweep_plan_clear(&p);
}

/* Property: the summary counts every matched root once (stable + marginal + unstable = matched = the
 * samples, when every root is matched), and its growth range holds every sample's growth interval. The
 * block runner gives the same records with 1 and 2 threads. */
static void summary_and_threads(fiv_test_t *t, const fiv_sweep_plan_t *p)
{
    long n = p->o.samples;
    fiv_sweep_sample_t *a = malloc(sizeof *a * (size_t)n), *b = malloc(sizeof *b * (size_t)n);
    for (long k = 0; k < n; k++) a[k] = b[k] = (fiv_sweep_sample_t){k, 0, -1, NULL};
    fiv_err_t err;
    FIV_CHECK(t, fiv_sweep_run_block(a, 0, n, p, 1, NULL, NULL, NULL, &err) == FIV_OK, "%s", err.msg);
    FIV_CHECK(t, fiv_sweep_run_block(b, 0, n, p, 2, NULL, NULL, NULL, &err) == FIV_OK, "%s", err.msg);
    long differ = 0;
    fiv_sweep_summary_t sum;
    fiv_sweep_summary_init(&sum, p, &err);
    for (long k = 0; k < n; k++) {
        char *x, *y;
        size_t lx, ly;
        fiv_sweep_record_format(&x, &lx, &a[k], &err);
        fiv_sweep_record_format(&y, &ly, &b[k], &err);
        differ += lx != ly || memcmp(x, y, lx);
        free(x), free(y);
        fiv_sweep_summary_add(&sum, &a[k]);
    }
    FIV_CHECK(t, differ == 0, "%ld samples differ between 1 and 2 threads", differ);
    long bad = 0;
    for (long i = 0; i < sum.nfam; i++) {
        const fiv_sweep_family_t *f = &sum.fam[i];
        if (f->matched != n || f->stable + f->marginal + f->unstable != f->matched) bad++;
    }
    for (long k = 0; k < n; k++)
        for (long i = 0; i < a[k].n; i++) {
            const fiv_sweep_root_t *r = &a[k].roots[i];
            const fiv_sweep_family_t *f = &sum.fam[r->family];
            if (!(f->growth_lo <= r->growth_lo && f->growth_hi >= r->growth_hi && r->growth_lo <= r->growth_hi)) bad++;
        }
    FIV_CHECK(t, bad == 0 && sum.unmatched_roots == 0, "%ld families miscounted or ranges not held", bad);
    fiv_sweep_summary_clear(&sum);
    for (long k = 0; k < n; k++) fiv_sweep_sample_clear(&a[k]), fiv_sweep_sample_clear(&b[k]);
    free(a), free(b);
}

/* Property: a checkpoint keeps every record appended, also one appended after a torn record (a process
 * killed mid-write): reopening cuts the torn tail, and loading finds each sample once; a checkpoint of
 * another plan is refused. */
static void checkpoint_torn_tail(fiv_test_t *t, const fiv_sweep_plan_t *p, const fiv_sweep_plan_t *other)
{
    char dir[] = "/tmp/fiv_test_sweep.XXXXXX";
    if (!mkdtemp(dir)) {
        FIV_CHECK(t, 0, "mkdtemp failed");
        return;
    }
    fiv_err_t err;
    fiv_sweep_ckpt_t c;
    fiv_sweep_sample_t s[3];
    char *line[3];
    size_t len[3];
    for (int k = 0; k < 3; k++) {
        fiv_sweep_sample_run(&s[k], p, k, &err);
        fiv_sweep_record_format(&line[k], &len[k], &s[k], &err);
    }
    FIV_CHECK(t, fiv_sweep_ckpt_open(&c, dir, 0, p, &err) == FIV_OK, "%s", err.msg);
    fiv_sweep_ckpt_append(&c, line[0], len[0], &err);
    fiv_sweep_ckpt_append(&c, line[1], len[1] / 2, &err); /* torn */
    fiv_sweep_ckpt_close(&c, &err);
    FIV_CHECK(t, fiv_sweep_ckpt_open(&c, dir, 0, p, &err) == FIV_OK, "%s", err.msg);
    fiv_sweep_ckpt_append(&c, line[2], len[2], &err);
    fiv_sweep_ckpt_close(&c, &err);
    fiv_sweep_sample_t slots[3];
    for (long k = 0; k < 3; k++) slots[k] = (fiv_sweep_sample_t){k, 0, -1, NULL};
    long found = 0;
    FIV_CHECK(t, fiv_sweep_ckpt_load(slots, 0, 3, &found, dir, p, &err) == FIV_OK, "%s", err.msg);
    FIV_CHECK(t, found == 2 && slots[0].n == s[0].n && slots[1].n < 0 && slots[2].n == s[2].n,
              "found %ld records (want samples 0 and 2)", found);
    for (int k = 0; k < 3; k++) fiv_sweep_sample_clear(&slots[k]), fiv_sweep_sample_clear(&s[k]), free(line[k]);
    FIV_CHECK(t, fiv_sweep_ckpt_load(slots, 0, 3, &found, dir, other, &err) == FIV_EINPUT, "another plan's checkpoint read");
    FIV_CHECK(t, fiv_sweep_ckpt_count(dir) == 1, "one checkpoint file");
    char path[sizeof dir + 20];
    snprintf(path, sizeof path, "%s/rank-0.ckpt", dir);
    remove(path);
    remove(dir);
}

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_sweep");
    designs_spread(&t);
    centre_is_itself(&t);
    fiv_sweep_plan_t p;
    plan_of(&t, &p, "E1", FIV_DESIGN_SOBOL, 6, 0);
    records_round_trip(&t, &p);
    summary_and_threads(&t, &p);
    plan_in_blocks(&t, &p);
    match_out_of_memory(&t);
    fiv_sweep_plan_t q;
    plan_of(&t, &q, "D", FIV_DESIGN_HALTON, 4, 2); /* with noise trials: verdicts in the records */
    records_round_trip(&t, &q);
    summary_and_threads(&t, &q);
    checkpoint_torn_tail(&t, &p, &q);
    fiv_sweep_plan_clear(&p);
    fiv_sweep_plan_clear(&q);
    return fiv_test_end(&t);
}
