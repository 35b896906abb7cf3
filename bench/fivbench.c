/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fivbench: fiv's root finders against MPSolve, Arb and GSL, same polynomials, same run, same machine.
 *
 *   fivbench [--quick] [--out DIR] [--shared DIR] [--only NAME,...] [--pol FILE,...] [--budget S] [--timeout S] [--progress]
 *     --only: polynomial names or family names (paper, synthetic, classic, hostile, peer)
 *     --pol: polynomial files (coef or MPSolve .pol) added to the hostile family (run.sh: D_inf_cw.pol)
 *     --progress: progress on stderr even when it is not a terminal
 *   fivbench --gen-modal N     prints the synthetic N-mode table (gen_modal.c) as CSV
 *   fivbench --gen-dense N V   prints the dense N-mode table of variant V (gen_dense.c) as CSV; V may mix
 *                              variants (digits40+near), options --seed, --band, --pins, --zeta
 *
 * For every polynomial of the set (polyset.c; --quick: the paper's and the synthetic models, the latter
 * with only the settings issue 14's goals read) a certified reference is computed first (fiv at 40+
 * digits, more when the settings ask for more), then every solver setting
 * runs in a child process (runner.c): timed repeatedly in that process, its roots of the first run
 * compared with the reference (accuracy.c). The report (report.c) writes results.csv, RESULTS.md and
 * the charts. Progress goes to stderr when it is a terminal. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "gen_dense.h"
#include "gen_modal.h"
#include "results.h"

static int progress;

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void setting(bench_setting_t *out, bench_solver_t solver, long digits, long bits)
{
    memset(out, 0, sizeof *out);
    out->solver = solver;
    out->digits = digits;
    out->bits = bits;
    static const char *const fam[] = {"fiv", "fiv", "fiv", "fiv", "fiv", "mpsolve", "mpsolve", "arb", "gsl", "fiv"};
    static const char *const meth[] = {"aberth",   "model",    "modal",         "double",    "fixed",
                                       "secular",  "standard", "find+validate", "companion", "perturb"};
    out->family = fam[solver];
    snprintf(out->method, sizeof out->method, "%s", meth[solver]);
    out->certifying = solver != SOLVER_FIV_DOUBLE && solver != SOLVER_FIV_FIXED && solver != SOLVER_GSL &&
                      solver != SOLVER_FIV_PERTURB;
    switch (solver) {
    case SOLVER_FIV_DOUBLE: snprintf(out->label, sizeof out->label, "fiv double"); break;
    case SOLVER_GSL: snprintf(out->label, sizeof out->label, "gsl companion"); break;
    case SOLVER_FIV_PERTURB: snprintf(out->label, sizeof out->label, "fiv perturb %d", BENCH_PERTURB_TRIALS); break;
    case SOLVER_FIV_FIXED: snprintf(out->label, sizeof out->label, "fiv fixed %ldb", bits); break;
    case SOLVER_MPS_SECULAR: snprintf(out->label, sizeof out->label, "mpsolve s %ldd", digits); break;
    case SOLVER_MPS_STANDARD: snprintf(out->label, sizeof out->label, "mpsolve u %ldd", digits); break;
    case SOLVER_ARB: snprintf(out->label, sizeof out->label, "arb %ldd", digits); break;
    default: snprintf(out->label, sizeof out->label, "fiv %s %ldd", meth[solver], digits);
    }
}

/* The settings run on a polynomial: digits levels and fixed precisions by family.
 *  - paper: 16, 32, 64 digits, every method, fixed 64..1024 bits, fiv perturb on E1;
 *  - synthetic: 16 and 32 digits up to degree 513 (fixed runs up to 257: at 513 they cost seconds each);
 *    above 513 16 digits, without the expanded iterations and Arb (BENCH_EXPANDED_MAX_DEGREE);
 *    in a quick run only what issue 14's goals read: fiv modal and MPSolve secsolve at 16 digits;
 *  - peer (MPSolve's suite): 16 and 100 digits (issue 15: MPSolve's own two check levels), Arb at 16;
 *  - classic, hostile: 16 digits. */
static long settings_for(bench_setting_t *out, const bench_poly_t *p, int have_mps, int have_arb, int quick)
{
    static const long paper_digits[] = {16, 32, 64}, one_digit[] = {16}, peer_digits[] = {16, 100};
    static const long paper_bits[] = {64, 128, 256, 512, 1024}, synth_bits[] = {64, 128, 256};
    const long *dl = one_digit, *bl = NULL;
    long nd = 1, nb = 0;
    int synth = !strcmp(p->family, "synthetic"), big = p->degree > BENCH_EXPANDED_MAX_DEGREE;
    if (!strcmp(p->family, "paper")) dl = paper_digits, nd = 3, bl = paper_bits, nb = 5;
    else if (!strcmp(p->family, "peer")) dl = peer_digits, nd = 2;
    else if (synth && !big && !quick) dl = paper_digits, nd = 2, bl = synth_bits, nb = p->degree <= 257 ? 3 : 0;
    int quick_synth = synth && quick, expanded = !big && !quick_synth;
    long k = 0;
    for (long i = 0; i < nd; i++) {
        if (expanded) setting(&out[k++], SOLVER_FIV_ABERTH, dl[i], 0);
        if (p->model) {
            if (expanded) setting(&out[k++], SOLVER_FIV_MODEL, dl[i], 0);
            setting(&out[k++], SOLVER_FIV_MODAL, dl[i], 0);
        }
        if (have_mps && !(quick_synth && big)) { /* quick: MPSolve takes minutes above 513 */
            setting(&out[k++], SOLVER_MPS_SECULAR, dl[i], 0);
            /* issue 14 reads MPSolve secsolve's time at degrees 513 and 2001: run it, with its time limit */
            out[k - 1].goal = synth && p->degree >= 513;
            if (!quick_synth) setting(&out[k++], SOLVER_MPS_STANDARD, dl[i], 0);
        }
        if (have_arb && expanded && dl[i] <= 64) setting(&out[k++], SOLVER_ARB, dl[i], 0);
    }
    if (quick_synth) return k;
    setting(&out[k++], SOLVER_FIV_DOUBLE, 0, 0);
    for (long i = 0; i < nb; i++) setting(&out[k++], SOLVER_FIV_FIXED, 0, bl[i]);
    if (!p->is_complex) setting(&out[k++], SOLVER_GSL, 0, 0);
    /* the perturbation experiment on the paper's E1 (issue 14: 100 trials and 21 samples in 0.1 s) */
    if (p->model && !strcmp(p->family, "paper") && !strncmp(p->name, "E1_", 3))
        setting(&out[k++], SOLVER_FIV_PERTURB, 0, 0);
    return k;
}

/* A setting not worth running, and why (in why, size 256): the same solver (at these digits or fewer)
 * timed out on this polynomial, or, in the synthetic family (ascending degrees), on a smaller one, or
 * its time there, grown as degree^3 to this degree, passes the time limit (not for a setting a goal
 * reads: that one runs until its time limit). */
static int skip_reason(char *why, const bench_results_t *res, const bench_set_t *set, long pi,
                       const bench_setting_t *s, double timeout)
{
    const bench_poly_t *p = &set->p[pi];
    int synth = !strcmp(p->family, "synthetic");
    const bench_row_t *prev = NULL; /* this setting on the largest smaller synthetic model it ran on */
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (r->s.solver != s->solver) continue;
        const bench_poly_t *q = &set->p[r->poly];
        int same = r->poly == pi && r->s.digits <= s->digits;
        int smaller = synth && !strcmp(q->family, "synthetic") && q->degree < p->degree;
        if (r->status == RUN_TIMEOUT && (same || smaller)) {
            snprintf(why, 256, "not run: %s timed out on %s (degree %ld)", r->s.label, q->name, q->degree);
            return 1;
        }
        if (smaller && r->status == RUN_OK && r->s.digits == s->digits && r->s.bits == s->bits &&
            (!prev || q->degree > set->p[prev->poly].degree))
            prev = r;
    }
    if (!prev || s->goal) return 0;
    const bench_poly_t *q = &set->p[prev->poly];
    double t = prev->t_med > 0 ? prev->t_med : prev->first_med; /* medians come after the rounds */
    double grown = t * pow((double)p->degree / (double)q->degree, 3);
    if (!(grown > timeout)) return 0;
    snprintf(why, 256, "not run: %.3g s on %s (degree %ld) grown as degree^3 gives %.3g s, over the %.3g s limit", t,
             q->name, q->degree, grown, timeout);
    return 1;
}

static bench_solve_fn solver_fn(bench_solver_t s)
{
    switch (s) {
    case SOLVER_MPS_SECULAR:
    case SOLVER_MPS_STANDARD: return NULL; /* run by the fivbench-mpsolve helper (runner.c) */
    case SOLVER_ARB: return bench_solve_arb;
    case SOLVER_GSL: return bench_solve_gsl;
    case SOLVER_FIV_PERTURB: return bench_solve_perturb;
    default: return bench_solve_fiv;
    }
}

static void stamp(char *buf, size_t n)
{
    time_t t = time(NULL);
    strftime(buf, n, "%Y-%m-%d %H:%M:%S %Z", localtime(&t));
}

static void loadavg(double *l)
{
    FILE *f = fopen("/proc/loadavg", "r");
    l[0] = l[1] = l[2] = NAN;
    if (f) {
        if (fscanf(f, "%lf %lf %lf", &l[0], &l[1], &l[2]) != 3) l[0] = NAN;
        fclose(f);
    }
}

static double wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void usage(void)
{
    fprintf(stderr, "usage: fivbench [--quick] [--out DIR] [--shared DIR] [--only NAME,...] [--pol FILE,...] [--budget S] [--timeout S] [--progress]\n"
                    "       fivbench --gen-modal N\n"
                    "       fivbench --gen-dense N exact|rounded|digits40|zeta0|near|doublets[+zeta0|+near|+doublets...]\n"
                    "                [--seed S] [--band LO HI] [--pins FRACTION] [--zeta LO HI]\n");
}

/* fivbench --gen-dense N SPEC [--seed S] [--band LO HI] [--pins F] [--zeta LO HI]: argv[0] is N */
static int gen_dense(int argc, char **argv)
{
    bench_dense_opts_t o;
    bench_dense_opts_default(&o);
    long n = atol(argv[0]);
    int bad = n < 4 || bench_dense_spec_parse(&o, argv[1]) != 0;
    for (int i = 2; i < argc && !bad; i++) {
        if (!strcmp(argv[i], "--seed") && i + 1 < argc) o.seed = strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--band") && i + 2 < argc) o.flo = atof(argv[i + 1]), o.fhi = atof(argv[i + 2]), i += 2;
        else if (!strcmp(argv[i], "--pins") && i + 1 < argc) o.pin_frac = atof(argv[++i]);
        else if (!strcmp(argv[i], "--zeta") && i + 2 < argc) o.zeta_lo = atof(argv[i + 1]), o.zeta_hi = atof(argv[i + 2]), i += 2;
        else bad = 1;
    }
    bad = bad || !(o.flo > 0 && o.fhi > 7.5 * o.flo) || !(o.pin_frac >= 0 && o.pin_frac < 1) ||
          (o.zeta_hi > 0 && !(o.zeta_lo > 0 && o.zeta_lo <= o.zeta_hi && o.zeta_hi < 1));
    if (bad) {
        fprintf(stderr, "fivbench: --gen-dense N SPEC [--seed S] [--band LO HI] [--pins F] [--zeta LO HI]: N at least 4; "
                        "SPEC exact, rounded or digits40, then any of +zeta0, +near, +doublets (or one of those alone); "
                        "HI > 7.5 LO > 0; F in [0, 1); 0 < zeta LO <= HI < 1\n");
        return 2;
    }
    char *csv = bench_gen_dense_table(n, &o);
    if (!csv || fputs(csv, stdout) == EOF || fflush(stdout)) {
        free(csv);
        return 1;
    }
    free(csv);
    return 0;
}

int main(int argc, char **argv)
{
    int quick = 0;
    const char *out_dir = ".", *shared = NULL, *only = NULL, *pol_files = NULL;
    double budget = -1, timeout = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) quick = 1;
        else if (!strcmp(argv[i], "--out") && i + 1 < argc) out_dir = argv[++i];
        else if (!strcmp(argv[i], "--shared") && i + 1 < argc) shared = argv[++i];
        else if (!strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
        else if (!strcmp(argv[i], "--pol") && i + 1 < argc) pol_files = argv[++i];
        else if (!strcmp(argv[i], "--progress")) progress = 1;
        else if (!strcmp(argv[i], "--budget") && i + 1 < argc) budget = atof(argv[++i]);
        else if (!strcmp(argv[i], "--timeout") && i + 1 < argc) timeout = atof(argv[++i]);
        else if (!strcmp(argv[i], "--gen-modal") && i + 1 < argc) {
            long n = atol(argv[++i]);
            if (n < 2) {
                fprintf(stderr, "fivbench: --gen-modal: N must be at least 2\n");
                return 2;
            }
            char *csv = bench_gen_modal_csv(n, BENCH_SYNTH_SEED);
            fputs(csv, stdout);
            free(csv);
            return 0;
        } else if (!strcmp(argv[i], "--gen-dense") && i + 2 < argc) {
            return gen_dense(argc - i - 1, argv + i + 1);
        } else {
            usage();
            return 2;
        }
    }
    if (isatty(2)) progress = 1;
    if (budget < 0) budget = quick ? 0.5 : 1.0;
    if (timeout < 0) timeout = quick ? 20 : 60;
    const char *why;
    int have_mps = bench_mpsolve_available(&why);
    if (!have_mps) fprintf(stderr, "fivbench: %s\n", why);
    int have_arb = bench_arb_available(&why);
    if (!have_arb) fprintf(stderr, "fivbench: %s\n", why);

    bench_set_t set;
    if (bench_set_build(&set, quick, shared, only, pol_files)) {
        fprintf(stderr, "fivbench: no polynomial to run\n");
        return 2;
    }
    bench_results_t res;
    memset(&res, 0, sizeof res);
    res.quick = quick;
    res.budget = budget;
    res.timeout = timeout;
    stamp(res.started, sizeof res.started);
    loadavg(res.load_start);
    double t_start = wall();
    /* runs longer than the budget: repeated within long_budget s; the large synthetic models get five
     * times the time limit (MPSolve's time at degree 2001 is a goal's figure) */
    double long_budget = quick ? 6 : 20;
    res.long_budget = long_budget;
    bench_run_opts_t ro = {budget, timeout, 5, 25, 8192, long_budget};
    bench_run_opts_t ref_opts = {0, timeout * 5, 1, 1, 8192, 0};
    bench_setting_t st[64];
    for (long pi = 0; pi < set.n && pi < 1024; pi++) {
        const bench_poly_t *p = &set.p[pi];
        long ns = settings_for(st, p, have_mps, have_arb, quick);
        /* the reference: fiv at 16 digits beyond the most any setting asks or any fixed run can give */
        long ref_d = 40;
        for (long k = 0; k < ns; k++) {
            long d = st[k].digits + 16;
            if (st[k].solver == SOLVER_FIV_FIXED) d = (long)ceil((double)st[k].bits / BENCH_LOG2_10) + 16;
            if (d > ref_d) ref_d = d;
        }
        res.ref_digits[pi] = (double)ref_d;
        /* the expanded evaluator (independent of the modal form) where fiv aberth runs, else the modal form */
        bench_solver_t ref_solver = SOLVER_FIV_ABERTH;
        if (p->model) {
            ref_solver = SOLVER_FIV_MODAL;
            for (long k = 0; k < ns; k++)
                if (st[k].solver == SOLVER_FIV_ABERTH) ref_solver = SOLVER_FIV_ABERTH;
        }
        res.ref_solver[pi] = ref_solver;
        bench_setting_t rs;
        setting(&rs, ref_solver, ref_d, 0);
        rs.want_cond = 1;
        if (progress) fprintf(stderr, "[%ld/%ld] %s (degree %ld): reference at %ld digits...\n", pi + 1, set.n,
                              p->name, p->degree, ref_d);
        bench_run_t ref;
        bench_run(&ref, bench_solve_fiv, p, &rs, &ref_opts);
        /* a reference with roots it could not certify (clusters) is retried at 2.5 times the digits, twice,
         * up to 250 digits or 2.5 times its first digits (a multiple root never separates: 725 digits on
         * MPSolve's clustered polynomials cost minutes and certified nothing more) */
        long ref_d_max = (long)fmax(250, 2.5 * (double)ref_d);
        for (int retry = 0; retry < 2 && ref.status == RUN_OK; retry++) {
            long unc = 0;
            for (long i = 0; i < ref.roots.n; i++) unc += !ref.roots.claimed[i];
            long d2 = (long)(2.5 * (double)rs.digits);
            if (!unc || d2 > ref_d_max) break;
            bench_setting_t rs2;
            setting(&rs2, ref_solver, d2, 0);
            rs2.want_cond = 1;
            if (progress) fprintf(stderr, "    %ld reference roots not certified: again at %ld digits...\n", unc, d2);
            bench_run_t ref2;
            bench_run(&ref2, bench_solve_fiv, p, &rs2, &ref_opts);
            if (ref2.status != RUN_OK) {
                bench_run_clear(&ref2);
                break;
            }
            bench_run_clear(&ref);
            ref = ref2;
            rs = rs2;
            ref_d = d2;
            res.ref_digits[pi] = (double)ref_d;
        }
        if (ref.status != RUN_OK) {
            fprintf(stderr, "fivbench: %s: reference failed (%s): polynomial skipped\n", p->name, ref.msg);
            if (res.n_ref_note < 64)
                snprintf(res.ref_note[res.n_ref_note++], 400, "%s: no reference (%s); not measured", p->name, ref.msg);
            bench_run_clear(&ref);
            continue;
        }
        long unc = 0;
        for (long i = 0; i < ref.roots.n; i++) unc += !ref.roots.claimed[i];
        if (unc && res.n_ref_note < 64)
            snprintf(res.ref_note[res.n_ref_note++], 400,
                     "%s: %ld of %ld reference roots not certified to %ld digits (clusters or multiple roots); "
                     "errors there are measured against the reference's disc", p->name, unc, ref.roots.n, ref_d);
        /* rounds: every setting once per round, so that load drifting on a shared machine hits all alike;
         * the roots (accuracy) come from the first round, the times from all of them. On the models (the
         * paper's and the synthetic ones, where the goals are); a setting whose single run takes longer
         * than a round's share of long_budget runs in the first round only. */
        int rounds = !strcmp(p->family, "paper") || !strcmp(p->family, "synthetic") ? BENCH_ROUNDS : 1;
        bench_run_opts_t rro = ro;
        rro.budget = ro.budget / rounds;
        rro.long_budget = ro.long_budget / rounds;
        /* the model polynomials get the full time limit; the rest, where peers are known to hang, 30 s */
        if (strcmp(p->family, "paper") && strcmp(p->family, "synthetic") && rro.timeout > 30) rro.timeout = 30;
        if (p->degree > BENCH_EXPANDED_MAX_DEGREE) rro.timeout = 5 * ro.timeout;
        rro.min_reps = rounds > 1 ? 3 : ro.min_reps;
        long row0 = res.n;
        for (int round = 0; round < rounds; round++) {
            for (long k = 0; k < ns; k++) {
                bench_row_t *row;
                if (round == 0) {
                    if (res.n == res.cap) {
                        res.cap = res.cap ? 2 * res.cap : 256;
                        res.r = realloc(res.r, sizeof(bench_row_t) * (size_t)res.cap);
                    }
                    row = &res.r[res.n++];
                    memset(row, 0, sizeof *row);
                    row->poly = pi;
                    row->s = st[k];
                    row->limit = rro.timeout;
                    if (skip_reason(row->msg, &res, &set, pi, &st[k], rro.timeout)) {
                        row->status = RUN_SKIPPED;
                        row->acc.lmax = row->acc.lmed = INFINITY;
                        row->acc.n_wrong = p->degree;
                        if (progress) fprintf(stderr, "    %-18s %s\n", st[k].label, row->msg);
                        continue;
                    }
                } else {
                    row = &res.r[row0 + k];
                    if (row->status != RUN_OK || row->msg[0]) continue; /* failed or cut short: once is enough */
                    if (!(row->first_med < rro.long_budget)) continue;  /* long runs: the first round is enough */
                }
                bench_run_t run;
                if (progress) fprintf(stderr, "    %-18s ", st[k].label);
                bench_run(&run, solver_fn(st[k].solver), p, &st[k], &rro);
                if (round == 0) {
                    row->status = run.status;
                    snprintf(row->msg, sizeof row->msg, "%s", run.msg);
                    if (run.have_roots) {
                        snprintf(row->info, sizeof row->info, "%s", run.roots.info);
                        bench_accuracy(&row->acc, &run.roots, &ref.roots, st[k].digits > 0 ? st[k].digits : 16);
                        row->all_claimed = row->acc.claimed == p->degree && row->acc.n_got == p->degree;
                    } else {
                        row->acc.lmax = row->acc.lmed = INFINITY;
                        row->acc.n_wrong = p->degree;
                    }
                }
                if (round == 0) row->first_med = run.reps ? bench_quantile(run.wall, run.reps, 0.5) : NAN;
                if (run.reps > 0) {
                    row->rounds++;
                    row->wall = realloc(row->wall, sizeof(double) * (size_t)(row->reps + run.reps));
                    row->cpu = realloc(row->cpu, sizeof(double) * (size_t)(row->reps + run.reps));
                    memcpy(row->wall + row->reps, run.wall, sizeof(double) * (size_t)run.reps);
                    memcpy(row->cpu + row->reps, run.cpu, sizeof(double) * (size_t)run.reps);
                    row->reps += run.reps;
                }
                if (progress) {
                    if (run.status == RUN_OK)
                        fprintf(stderr, "%9.4f s  max err 1e%-7.1f wrong %-4ld claimed %ld/%ld%s\n",
                                run.reps ? bench_quantile(run.wall, run.reps, 0.5) : NAN, row->acc.lmax,
                                row->acc.n_wrong, row->acc.claimed, p->degree, round ? " (again)" : "");
                    else
                        fprintf(stderr, "%s\n", run.msg);
                }
                bench_run_clear(&run);
            }
        }
        for (long k = row0; k < res.n; k++) {
            bench_row_t *row = &res.r[k];
            if (row->reps == 0) continue;
            qsort(row->wall, (size_t)row->reps, sizeof(double), cmp_d);
            qsort(row->cpu, (size_t)row->reps, sizeof(double), cmp_d);
            row->t_med = bench_quantile(row->wall, row->reps, 0.5);
            row->t_q1 = bench_quantile(row->wall, row->reps, 0.25);
            row->t_q3 = bench_quantile(row->wall, row->reps, 0.75);
            row->t_min = row->wall[0];
            row->t_max = row->wall[row->reps - 1];
            row->cpu_med = bench_quantile(row->cpu, row->reps, 0.5);
        }
        bench_run_clear(&ref);
    }
    stamp(res.finished, sizeof res.finished);
    loadavg(res.load_end);
    res.wall_total = wall() - t_start;
    int rc = bench_report(&res, &set, out_dir);
    for (long i = 0; i < res.n; i++) free(res.r[i].wall), free(res.r[i].cpu);
    free(res.r);
    bench_set_clear(&set);
    return rc;
}
