/* The report (results.h): results.csv (every row), the charts (gnuplot scripts and their data under
 * charts/, drawn when gnuplot is installed, skipped with a message otherwise) and RESULTS.md, every
 * figure in it taken from this run. The ratio lines go to stdout. */
#include <complex.h>
#include <math.h>
#include <mpc.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_version.h>

#include "results.h"

#ifndef FIV_VERSION_STRING
#define FIV_VERSION_STRING "?"
#endif
#ifndef FIV_SOURCE_DIR
#define FIV_SOURCE_DIR "."
#endif
#ifndef FIV_BUILD_TYPE
#define FIV_BUILD_TYPE "?"
#endif

/* ---- lookups ---- */

const bench_row_t *bench_best(const bench_results_t *res, long pi, const char *family, long digits,
                              int need_claims, int fiv_certified_methods_only)
{
    const bench_row_t *best = NULL;
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (r->poly != pi || strcmp(r->s.family, family) || r->s.digits != digits || r->status != RUN_OK) continue;
        if (need_claims && !r->all_claimed) continue;
        if (fiv_certified_methods_only && !r->s.certifying) continue;
        if (!best || r->t_med < best->t_med) best = r;
    }
    return best;
}

/* MPSolve's or Arb's fastest at these digits: among those that claimed every root, else any that ran. */
static const bench_row_t *peer_best(const bench_results_t *res, long pi, const char *family, long digits)
{
    const bench_row_t *b = bench_best(res, pi, family, digits, 1, 0);
    return b ? b : bench_best(res, pi, family, digits, 0, 0);
}

static const bench_row_t *find_row(const bench_results_t *res, long pi, const char *label)
{
    for (long i = 0; i < res->n; i++)
        if (res->r[i].poly == pi && !strcmp(res->r[i].s.label, label)) return &res->r[i];
    return NULL;
}

static long poly_index(const bench_set_t *set, const char *name)
{
    for (long i = 0; i < set->n; i++)
        if (!strcmp(set->p[i].name, name)) return i;
    return -1;
}

/* ---- formatting ---- */

static const char *fmt_ms(char *b, double s)
{
    double ms = s * 1e3;
    if (!isfinite(ms)) snprintf(b, 32, "—");
    else if (ms >= 100) snprintf(b, 32, "%.0f", ms);
    else if (ms >= 10) snprintf(b, 32, "%.1f", ms);
    else if (ms >= 1) snprintf(b, 32, "%.2f", ms);
    else snprintf(b, 32, "%.3f", ms);
    return b;
}

/* 10^l as "3.9e-34"; exact: "0"; missing roots: "∞" */
static const char *fmt_pow10(char *b, double l)
{
    if (isnan(l)) snprintf(b, 32, "—");
    else if (l == -INFINITY) snprintf(b, 32, "0");
    else if (l == INFINITY) snprintf(b, 32, "∞ (root missing)");
    else {
        double e = floor(l), m = pow(10.0, l - e);
        if (m >= 9.95) m = 1, e += 1;
        snprintf(b, 32, "%.1fe%+03.0f", m, e);
    }
    return b;
}

static const char *fmt_err(char *b, const bench_acc_t *a, double l)
{
    char t[32];
    fmt_pow10(t, l);
    if (isfinite(l) && isfinite(a->lfloor) && l <= a->lfloor + 1e-9) snprintf(b, 48, "≤ %s", t);
    else snprintf(b, 48, "%s", t);
    return b;
}

static const char *status_text(char *b, const bench_row_t *r)
{
    switch (r->status) {
    case RUN_OK: snprintf(b, 300, "%.160s%s%.127s", r->msg, r->msg[0] && r->info[0] ? "; " : "", r->info); break;
    case RUN_ERROR: snprintf(b, 300, "failed: %s", r->msg); break;
    case RUN_TIMEOUT: snprintf(b, 300, "timeout: %s", r->msg); break;
    case RUN_CRASH: snprintf(b, 300, "crashed: %s", r->msg); break;
    default: snprintf(b, 300, "skipped: %s", r->msg);
    }
    for (char *c = b; *c; c++)
        if (*c == '|') *c = '/';
    return b;
}

static const char *fmt_ratio(char *b, double x)
{
    if (!isfinite(x)) snprintf(b, 32, "n/a");
    else snprintf(b, 32, "%.3f", x);
    return b;
}

/* ---- machine ---- */

static void cpu_model(char *out, size_t n)
{
    snprintf(out, n, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return;
    char line[512];
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "model name", 10)) {
            char *c = strchr(line, ':');
            if (c) {
                c++;
                while (*c == ' ') c++;
                c[strcspn(c, "\n")] = 0;
                snprintf(out, n, "%s", c);
            }
            break;
        }
    fclose(f);
}

static void git_rev(char *out, size_t n)
{
    snprintf(out, n, "unknown commit");
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "git -C '%s' rev-parse --short HEAD 2>/dev/null && "
                              "git -C '%s' status --porcelain -- . ':(exclude)bench/RESULTS.md' "
                              "':(exclude)bench/results.csv' ':(exclude)bench/charts' 2>/dev/null | grep -q . && echo dirty",
             FIV_SOURCE_DIR, FIV_SOURCE_DIR); /* the run's own outputs, being rewritten, do not count */
    FILE *f = popen(cmd, "r");
    if (!f) return;
    char a[64] = "", b[64] = "";
    if (fgets(a, sizeof a, f)) a[strcspn(a, "\n")] = 0;
    if (fgets(b, sizeof b, f)) b[strcspn(b, "\n")] = 0;
    pclose(f);
    if (a[0]) snprintf(out, n, "commit %s%s", a, b[0] ? " with uncommitted changes in the work tree" : "");
}

/* ---- CSV ---- */

static void write_csv(const bench_results_t *res, const bench_set_t *set, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "fivbench: cannot write %s\n", path);
        return;
    }
    fprintf(f, "poly,family,degree,solver,method,digits,bits,status,reps,t_med_s,t_min_s,t_max_s,t_q1_s,t_q3_s,"
               "cpu_med_s,log10_max_relerr,log10_median_relerr,log10_ref_floor,wrong_1e-10,unresolved,claimed,all_claimed,"
               "false_claims,outside_own_disc,with_radius,max_err_over_kappa_u,message,info\n");
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        const bench_poly_t *p = &set->p[r->poly];
        static const char *const st[] = {"ok", "error", "timeout", "crash", "skipped"};
        char msg[300], info[128];
        snprintf(msg, sizeof msg, "%s", r->msg);
        snprintf(info, sizeof info, "%s", r->info);
        for (char *c = msg; *c; c++)
            if (*c == ',' || *c == '"') *c = ';';
        for (char *c = info; *c; c++)
            if (*c == ',' || *c == '"') *c = ';';
        fprintf(f, "%s,%s,%ld,%s,%s,%ld,%ld,%s,%ld,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.3f,%.3f,%.3f,%ld,%ld,%ld,%d,%ld,%ld,%ld,%.3e,%s,%s\n",
                p->name, p->family, p->degree, r->s.family, r->s.method, r->s.digits, r->s.bits, st[r->status],
                r->reps, r->t_med, r->t_min, r->t_max, r->t_q1, r->t_q3, r->cpu_med, r->acc.lmax, r->acc.lmed,
                r->acc.lfloor, r->acc.n_wrong, r->acc.n_unresolved, r->acc.claimed, r->all_claimed, r->acc.false_claims, r->acc.outside,
                r->acc.with_radius, r->acc.max_err_ku, msg, info);
    }
    fclose(f);
}

/* ---- charts ---- */

static int have_gnuplot(void) { return system("command -v gnuplot >/dev/null 2>&1") == 0; }

static int run_gnuplot(const char *dir, const char *script)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot '%s' 2>gnuplot.log", dir, script);
    int rc = system(cmd);
    if (rc) fprintf(stderr, "fivbench: gnuplot %s failed (see %s/gnuplot.log)\n", script, dir);
    else {
        snprintf(cmd, sizeof cmd, "cd '%s' && { [ -s gnuplot.log ] || rm -f gnuplot.log; }", dir);
        if (system(cmd)) { /* an empty log left behind is harmless */
        }
    }
    return rc;
}

static const char *const families[] = {"fiv", "mpsolve", "arb", "gsl"};

/* Time against achieved accuracy on one polynomial: a point per setting, the Pareto frontier drawn. */
static int chart_frontier(const bench_results_t *res, const bench_set_t *set, long pi, const char *dir, int draw)
{
    char path[1200], name[128];
    const bench_poly_t *p = &set->p[pi];
    snprintf(name, sizeof name, "frontier_%s", p->name);
    snprintf(path, sizeof path, "%s/%s.dat", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    int npts = 0;
    for (int fam = 0; fam < 4; fam++) {
        fprintf(f, "# %s: correct_digits time_ms label\n", families[fam]);
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->poly != pi || r->status != RUN_OK || strcmp(r->s.family, families[fam])) continue;
            double digits = isfinite(r->acc.lmax) ? -r->acc.lmax : 0;
            if (digits < 0) digits = 0;
            fprintf(f, "%.3f %.6g \"%s\"\n", digits, r->t_med * 1e3, r->s.label);
            npts++;
        }
        fprintf(f, "\n\n");
    }
    /* frontier: no other point is both faster and more accurate */
    fprintf(f, "# frontier\n");
    long *idx = malloc(sizeof(long) * (size_t)(res->n + 1));
    long k = 0;
    for (long i = 0; i < res->n; i++)
        if (res->r[i].poly == pi && res->r[i].status == RUN_OK) idx[k++] = i;
    /* sort by time */
    for (long a = 1; a < k; a++)
        for (long b = a; b > 0 && res->r[idx[b]].t_med < res->r[idx[b - 1]].t_med; b--) {
            long t = idx[b];
            idx[b] = idx[b - 1];
            idx[b - 1] = t;
        }
    double best = -1;
    for (long a = 0; a < k; a++) {
        const bench_row_t *r = &res->r[idx[a]];
        double d = isfinite(r->acc.lmax) ? fmax(0, -r->acc.lmax) : 0;
        if (d > best) {
            fprintf(f, "%.3f %.6g \"%s\"\n", d, r->t_med * 1e3, r->s.label);
            best = d;
        }
    }
    free(idx);
    fclose(f);
    snprintf(path, sizeof path, "%s/%s.gp", dir, name);
    f = fopen(path, "w");
    if (!f) return -1;
    for (int t = 0; t < 2; t++) {
        if (t == 0) fprintf(f, "set terminal pngcairo noenhanced size 1100,720 font 'Sans,10'\nset output '%s.png'\n", name);
        else fprintf(f, "set terminal svg noenhanced size 1100,720 font 'Sans,10'\nset output '%s.svg'\n", name);
        fprintf(f, "set title \"Speed against accuracy: %s (degree %ld), every solver setting, one run\"\n"
                   "set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified reference)'\n"
                   "set ylabel 'median time per solve (ms, log scale)'\n"
                   "set logscale y\nset grid\nset key bottom right box opaque\nset xrange [-5:*]\nset offsets 0, 45, 0, 0\n"
                   "plot '%s.dat' index 4 using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and more accurate)', \\\n"
                   "     '' index 0 using 1:2 with points pt 7 ps 1.3 lc rgb '#1f77b4' title 'fiv', \\\n"
                   "     '' index 1 using 1:2 with points pt 5 ps 1.3 lc rgb '#d62728' title 'MPSolve', \\\n"
                   "     '' index 2 using 1:2 with points pt 9 ps 1.5 lc rgb '#2ca02c' title 'Arb', \\\n"
                   "     '' index 3 using 1:2 with points pt 11 ps 1.5 lc rgb '#9467bd' title 'GSL', \\\n"
                   "     '' index 0 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#1f77b4' notitle, \\\n"
                   "     '' index 1 using 1:2:3 with labels offset 0.8,-0.6 left font 'Sans,8' tc rgb '#d62728' notitle, \\\n"
                   "     '' index 2 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#2ca02c' notitle, \\\n"
                   "     '' index 3 using 1:2:3 with labels offset 0.8,0.6 left font 'Sans,8' tc rgb '#9467bd' notitle\n",
                p->name, p->degree, name);
    }
    fclose(f);
    if (!draw || npts == 0) return npts ? 1 : -1;
    snprintf(path, sizeof path, "%s.gp", name);
    return run_gnuplot(dir, path) ? -1 : 0;
}

typedef struct {
    char label[40];
    long n;
    double x[16], y[16];
    double slope;
} series_t;

static double fit_slope(const double *x, const double *y, long n)
{
    if (n < 2) return NAN;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (long i = 0; i < n; i++) {
        double a = log(x[i]), b = log(y[i]);
        sx += a, sy += b, sxx += a * a, sxy += a * b;
    }
    double d = (double)n * sxx - sx * sx;
    return d != 0 ? ((double)n * sxy - sx * sy) / d : NAN;
}

static const char *const degree_labels[] = {"fiv aberth 16d", "fiv model 16d", "fiv modal 16d", "fiv double",
                                            "mpsolve s 16d", "mpsolve u 16d", "arb 16d", "gsl companion"};
#define N_DEGREE_LABELS 8

/* Time against degree over one family of polynomials (synthetic; the paper's in a quick run). */
static long degree_series(series_t *S, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    long ns = 0;
    for (int l = 0; l < N_DEGREE_LABELS; l++) {
        series_t *s = &S[ns];
        memset(s, 0, sizeof *s);
        snprintf(s->label, sizeof s->label, "%s", degree_labels[l]);
        for (long pi = 0; pi < set->n && s->n < 16; pi++) {
            if (strcmp(set->p[pi].family, family)) continue;
            if (!strcmp(family, "paper") && strstr(set->p[pi].name, "_acw")) continue; /* one per degree */
            const bench_row_t *r = find_row(res, pi, degree_labels[l]);
            if (!r || r->status != RUN_OK || !(r->t_med > 0)) continue;
            s->x[s->n] = (double)set->p[pi].degree;
            s->y[s->n] = r->t_med * 1e3;
            s->n++;
        }
        s->slope = fit_slope(s->x, s->y, s->n);
        if (s->n > 0) ns++;
    }
    return ns;
}

static int chart_degree(series_t *S, long ns, const char *family, const char *dir, int draw)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/degree.dat", dir);
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    for (long i = 0; i < ns; i++) {
        fprintf(f, "# %s (slope %.2f)\n", S[i].label, S[i].slope);
        for (long k = 0; k < S[i].n; k++) fprintf(f, "%.0f %.6g\n", S[i].x[k], S[i].y[k]);
        fprintf(f, "\n\n");
    }
    fclose(f);
    snprintf(path, sizeof path, "%s/degree.gp", dir);
    f = fopen(path, "w");
    if (!f) return -1;
    char xtics[160] = "";
    double xlo = INFINITY, xhi = 0;
    for (long i = 0; i < ns; i++)
        for (long j = 0; j < S[i].n; j++) xlo = fmin(xlo, S[i].x[j]), xhi = fmax(xhi, S[i].x[j]);
    if (!(xhi > 0)) xlo = 1, xhi = 1000;
    { /* a tic at each degree present */
        size_t k = 0;
        double seen[32];
        int ns2 = 0;
        for (long i = 0; i < ns; i++)
            for (long j = 0; j < S[i].n; j++) {
                int dup = 0;
                for (int q = 0; q < ns2; q++) dup |= seen[q] == S[i].x[j];
                if (dup || ns2 == 32) continue;
                seen[ns2++] = S[i].x[j];
                k += (size_t)snprintf(xtics + k, sizeof xtics - k, "%s%.0f", k ? ", " : "", S[i].x[j]);
            }
    }
    static const char *const colors[] = {"#1f77b4", "#17becf", "#08306b", "#7f7f7f", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd"};
    for (int t = 0; t < 2; t++) {
        if (t == 0) fprintf(f, "set terminal pngcairo noenhanced size 1000,700 font 'Sans,10'\nset output 'degree.png'\n");
        else fprintf(f, "set terminal svg noenhanced size 1000,700 font 'Sans,10'\nset output 'degree.svg'\n");
        fprintf(f, "set title \"Time against degree, 16 digits asked (%s), log-log; slope = least-squares fit of log t on log n\"\n"
                   "set xlabel 'degree n'\nset ylabel 'median time per solve (ms)'\n"
                   "set logscale xy\nset grid\nset key top left box opaque\n"
                   "set xtics (%s)\nset xrange [%.0f:%.0f]\nplot ",
                !strcmp(family, "synthetic") ? "synthetic p_E1, 16 to 128 modes"
                                             : "quick run: the paper's p_D, p_E2, p_E1, clockwise",
                xtics, 0.85 * xlo, 1.15 * xhi);
        for (long i = 0; i < ns; i++) {
            int c = 0;
            for (int l = 0; l < N_DEGREE_LABELS; l++)
                if (!strcmp(S[i].label, degree_labels[l])) c = l;
            fprintf(f, "%s'degree.dat' index %ld using 1:2 with linespoints lw 2 pt %d lc rgb '%s' title '%s (slope %.2f)'",
                    i ? ", \\\n     " : "", i, 5 + (int)i, colors[c], S[i].label, S[i].slope);
        }
        fprintf(f, "\n");
    }
    fclose(f);
    if (!draw || ns == 0) return ns ? 1 : -1;
    return run_gnuplot(dir, "degree.gp") ? -1 : 0;
}

/* ---- RESULTS.md sections ---- */

static void row_table_header(FILE *md)
{
    fprintf(md, "| method | median ms | min–max ms | IQR ms | CPU ms | runs | max rel. error | median rel. error | "
                "roots > 1e-10 | claimed | outside own disc | note |\n"
                "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
}

static void row_table_line(FILE *md, const bench_row_t *r, long degree)
{
    char a[32], b[32], c[32], d[32], e[32], cpu[32], g[48], h[48], st[300];
    if (r->status != RUN_OK) {
        fprintf(md, "| %s | — | — | — | — | 0 | — | — | %ld of %ld | — | — | %s |\n", r->s.label, degree, degree,
                status_text(st, r));
        return;
    }
    char claimed[40], outside[40], wrong[48];
    if (r->acc.n_unresolved) snprintf(wrong, sizeof wrong, "%ld (+%ld unresolved)", r->acc.n_wrong, r->acc.n_unresolved);
    else snprintf(wrong, sizeof wrong, "%ld", r->acc.n_wrong);
    if (!strcmp(r->s.family, "gsl")) snprintf(claimed, sizeof claimed, "none (no error bound)");
    else snprintf(claimed, sizeof claimed, "%ld/%ld", r->acc.claimed, degree);
    if (r->acc.with_radius == 0) snprintf(outside, sizeof outside, "—");
    else snprintf(outside, sizeof outside, "%ld", r->acc.outside);
    fprintf(md, "| %s | %s | %s–%s | %s–%s | %s | %ld | %s | %s | %s | %s | %s | %s |\n", r->s.label, fmt_ms(a, r->t_med),
            fmt_ms(b, r->t_min), fmt_ms(c, r->t_max), fmt_ms(d, r->t_q1), fmt_ms(e, r->t_q3), fmt_ms(cpu, r->cpu_med),
            r->reps, fmt_err(g, &r->acc, r->acc.lmax), fmt_err(h, &r->acc, r->acc.lmed), wrong, claimed, outside,
            status_text(st, r));
}

/* Rows of polynomial pi at one digits level (plus the runs that ask none: double, GSL). */
static void poly_table(FILE *md, const bench_results_t *res, const bench_set_t *set, long pi, long digits, int with_fixed)
{
    row_table_header(md);
    for (long i = 0; i < res->n; i++) {
        const bench_row_t *r = &res->r[i];
        if (r->poly != pi) continue;
        int fixed = r->s.solver == SOLVER_FIV_FIXED;
        if (r->s.digits != digits && !(r->s.digits == 0 && (!fixed || with_fixed))) continue;
        row_table_line(md, r, set->p[pi].degree);
    }
    fprintf(md, "\n");
}

/* Best against best: fiv's fastest certified method over MPSolve's and Arb's fastest, and the range
 * the spreads allow (fiv min / peer max .. fiv max / peer min). */
typedef struct {
    double r_mps, r_arb, lo_mps, hi_mps, lo_arb, hi_arb;
    const bench_row_t *fiv, *mps, *arb;
} ratio_t;

static void ratios(ratio_t *q, const bench_results_t *res, long pi, long digits)
{
    memset(q, 0, sizeof *q);
    q->r_mps = q->r_arb = q->lo_mps = q->hi_mps = q->lo_arb = q->hi_arb = NAN;
    q->fiv = bench_best(res, pi, "fiv", digits, 1, 1);
    q->mps = peer_best(res, pi, "mpsolve", digits);
    q->arb = peer_best(res, pi, "arb", digits);
    if (q->fiv && q->mps) {
        q->r_mps = q->fiv->t_med / q->mps->t_med;
        q->lo_mps = q->fiv->t_min / q->mps->t_max;
        q->hi_mps = q->fiv->t_max / q->mps->t_min;
    }
    if (q->fiv && q->arb) {
        q->r_arb = q->fiv->t_med / q->arb->t_med;
        q->lo_arb = q->fiv->t_min / q->arb->t_max;
        q->hi_arb = q->fiv->t_max / q->arb->t_min;
    }
}

/* Does polynomial pi have runs at this digits level? */
static int has_rows(const bench_results_t *res, long pi, long digits)
{
    for (long i = 0; i < res->n; i++)
        if (res->r[i].poly == pi && res->r[i].s.digits == digits) return 1;
    return 0;
}

static void ratio_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    fprintf(md, "| polynomial | n | digits | fiv's fastest certified | ms | MPSolve's fastest | ms | fiv/MPSolve (range) | "
                "Arb | ms | fiv/Arb (range) |\n|---|---:|---:|---|---:|---|---:|---:|---|---:|---:|\n");
    static const long dl[] = {16, 32, 64};
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        for (int d = 0; d < 3; d++) {
            if (!has_rows(res, pi, dl[d])) continue;
            ratio_t q;
            ratios(&q, res, pi, dl[d]);
            char a[32], b[32], c[32], e[32], f2[32], g[32], h[32], k[32], m[32];
            fprintf(md, "| %s | %ld | %ld | %s | %s | %s | %s | **%s** (%s–%s) | %s | %s | **%s** (%s–%s) |\n", set->p[pi].name,
                    set->p[pi].degree, dl[d], q.fiv ? q.fiv->s.label : "none certified every root",
                    q.fiv ? fmt_ms(a, q.fiv->t_med) : "—", q.mps ? q.mps->s.label : "—", q.mps ? fmt_ms(b, q.mps->t_med) : "—",
                    fmt_ratio(c, q.r_mps), fmt_ratio(e, q.lo_mps), fmt_ratio(f2, q.hi_mps), q.arb ? q.arb->s.label : "—",
                    q.arb ? fmt_ms(g, q.arb->t_med) : "—", fmt_ratio(h, q.r_arb), fmt_ratio(k, q.lo_arb),
                    fmt_ratio(m, q.hi_arb));
        }
    }
    fprintf(md, "\n");
}

/* Each fiv certified method at each digits level against MPSolve's and Arb's fastest at those digits. */
static void pair_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    fprintf(md, "| polynomial | fiv method | ms | all certified | / MPSolve s | / MPSolve u | / Arb |\n"
                "|---|---|---:|---|---:|---:|---:|\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->poly != pi || strcmp(r->s.family, "fiv") || !r->s.certifying || r->status != RUN_OK) continue;
            char ls[40], lu[40], la[40], a[32], b[32], c[32], d[32];
            snprintf(ls, sizeof ls, "mpsolve s %ldd", r->s.digits);
            snprintf(lu, sizeof lu, "mpsolve u %ldd", r->s.digits);
            snprintf(la, sizeof la, "arb %ldd", r->s.digits);
            const bench_row_t *s = find_row(res, pi, ls), *u = find_row(res, pi, lu), *A = find_row(res, pi, la);
            double xs = s && s->status == RUN_OK ? r->t_med / s->t_med : NAN;
            double xu = u && u->status == RUN_OK ? r->t_med / u->t_med : NAN;
            double xa = A && A->status == RUN_OK ? r->t_med / A->t_med : NAN;
            fprintf(md, "| %s | %s | %s | %s | %s | %s | %s |\n", set->p[pi].name, r->s.label, fmt_ms(a, r->t_med),
                    r->all_claimed ? "yes" : "no", fmt_ratio(b, xs), fmt_ratio(c, xu), fmt_ratio(d, xa));
        }
    }
    fprintf(md, "\n");
}

/* One line per polynomial of a family: the 16-digit rows of each solver in a compact cell. */
static void compact_table(FILE *md, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    static const char *const cols[] = {"fiv aberth 16d", "fiv double", "mpsolve s 16d", "mpsolve u 16d", "arb 16d", "gsl companion"};
    fprintf(md, "Each cell: median ms · max relative error · roots wrong by > 1e-10 · claimed (✓ = the solver claimed every "
                "root to 16 digits).\n\n| polynomial | n |");
    for (int c = 0; c < 6; c++) fprintf(md, " %s |", cols[c]);
    fprintf(md, "\n|---|---:|");
    for (int c = 0; c < 6; c++) fprintf(md, "---|");
    fprintf(md, "\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, family)) continue;
        fprintf(md, "| %s | %ld |", set->p[pi].name, set->p[pi].degree);
        for (int c = 0; c < 6; c++) {
            const bench_row_t *r = find_row(res, pi, cols[c]);
            char a[32], e[48], st[300];
            if (!r) fprintf(md, " n/a |");
            else if (r->status != RUN_OK) {
                status_text(st, r);
                st[60] = 0;
                fprintf(md, " **%s** |", st);
            } else
                fprintf(md, " %s · %s · %ld%s%s |", fmt_ms(a, r->t_med), fmt_err(e, &r->acc, r->acc.lmax), r->acc.n_wrong,
                        r->all_claimed ? " · ✓" : "", r->acc.outside ? " · **disc missed root**" : "");
        }
        fprintf(md, "\n");
    }
    fprintf(md, "\n");
}

/* Where each method fails, from the rows: did not finish, wrong roots, not every root certified,
 * claims broken. */
static void failures(FILE *md, const bench_results_t *res, const bench_set_t *set)
{
    /* group by label */
    char labels[128][40];
    int nl = 0;
    for (long i = 0; i < res->n && nl < 128; i++) {
        int seen = 0;
        for (int l = 0; l < nl; l++) seen |= !strcmp(labels[l], res->r[i].s.label);
        if (!seen) snprintf(labels[nl++], 40, "%s", res->r[i].s.label);
    }
    for (int l = 0; l < nl; l++) {
        int first = 1;
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (strcmp(r->s.label, labels[l])) continue;
            const bench_poly_t *p = &set->p[r->poly];
            char what[400] = "", e[48], st[300];
            if (r->status != RUN_OK) snprintf(what, sizeof what, "%s", status_text(st, r));
            else {
                size_t k = 0;
                if (r->acc.n_wrong)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%ld/%ld roots wrong by > 1e-10 (worst %s)", r->acc.n_wrong,
                                          p->degree, fmt_err(e, &r->acc, r->acc.lmax));
                if (r->acc.n_unresolved)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s%ld/%ld roots farther than 1e-10 from a reference root "
                                          "the reference could not resolve (a cluster)", k ? "; " : "",
                                          r->acc.n_unresolved, p->degree);
                if (r->s.certifying && !r->all_claimed)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%scertified only %ld/%ld to %ld digits", k ? "; " : "",
                                          r->acc.claimed, p->degree, r->s.digits);
                if (r->acc.false_claims)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s**%ld roots claimed to %ld digits but wrong**", k ? "; " : "",
                                          r->acc.false_claims, r->s.digits ? r->s.digits : 16);
                if (r->acc.outside)
                    k += (size_t)snprintf(what + k, sizeof what - k, "%s**%ld reference roots outside the solver's own discs**",
                                          k ? "; " : "", r->acc.outside);
            }
            if (!what[0]) continue;
            if (first) fprintf(md, "- **%s**: ", labels[l]);
            fprintf(md, "%s%s (n = %ld): %s", first ? "" : "; ", p->name, p->degree, what);
            first = 0;
        }
        if (!first) fprintf(md, ".\n");
    }
    fprintf(md, "\n");
}

/* ---- the report ---- */

int bench_report(const bench_results_t *res, const bench_set_t *set, const char *out_dir)
{
    char path[1200], charts[1100];
    snprintf(charts, sizeof charts, "%s/charts", out_dir);
    mkdir(out_dir, 0777);
    mkdir(charts, 0777);
    snprintf(path, sizeof path, "%s/results.csv", out_dir);
    write_csv(res, set, path);

    /* the ratio lines, read by the outside check */
    static const long dl[] = {16, 32, 64};
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "paper") && strcmp(set->p[pi].family, "synthetic")) continue;
        for (int d = 0; d < 3; d++) {
            if (!has_rows(res, pi, dl[d])) continue;
            ratio_t q;
            ratios(&q, res, pi, dl[d]);
            char a[32], b[32];
            printf("ratio fiv/mpsolve %s %ld digits: %s\n", set->p[pi].name, dl[d], fmt_ratio(a, q.r_mps));
            printf("ratio fiv/arb %s %ld digits: %s\n", set->p[pi].name, dl[d], fmt_ratio(b, q.r_arb));
        }
    }
    fflush(stdout);

    int draw = have_gnuplot();
    if (!draw) fprintf(stderr, "fivbench: gnuplot not found (Debian package gnuplot-nox): charts skipped (their data and scripts are in %s)\n", charts);
    long e1 = poly_index(set, "E1_cw"), s64 = poly_index(set, "synth64_E1");
    int fr_e1 = e1 >= 0 ? chart_frontier(res, set, e1, charts, draw) : -1;
    int fr_s64 = s64 >= 0 ? chart_frontier(res, set, s64, charts, draw) : -1;
    const char *deg_family = poly_index(set, "synth16_E1") >= 0 ? "synthetic" : "paper";
    series_t S[N_DEGREE_LABELS];
    long ns = degree_series(S, res, set, deg_family);
    int dg = chart_degree(S, ns, deg_family, charts, draw);

    snprintf(path, sizeof path, "%s/RESULTS.md", out_dir);
    FILE *md = fopen(path, "w");
    if (!md) {
        fprintf(stderr, "fivbench: cannot write %s\n", path);
        return 1;
    }
    char cpu[256], rev[160], a[32], b[32], c[32];
    cpu_model(cpu, sizeof cpu);
    git_rev(rev, sizeof rev);
    const char *why;
    fprintf(md, "# Benchmarks: fiv against MPSolve, Arb and GSL\n\n"
                "*Written by `./bench/run.sh%s` (fivbench), %s to %s, %.0f s. Every figure below is from that one run on one "
                "machine; the run rewrites this file, charts and `bench/results.csv` (every row, more columns).*\n\n",
            res->quick ? " --quick" : "", res->started, res->finished, res->wall_total);
    if (res->quick) fprintf(md, "*This is a quick run: the paper's polynomials only. `./bench/run.sh` runs the whole set.*\n\n");

    /* headline */
    ratio_t q;
    memset(&q, 0, sizeof q);
    q.r_mps = q.r_arb = NAN;
    if (e1 >= 0) ratios(&q, res, e1, 16);
    fprintf(md, "## Headline\n\n```\nratio fiv/mpsolve E1_cw 16 digits: %s\n```\n\n", fmt_ratio(a, q.r_mps));
    if (q.fiv && q.mps)
        fprintf(md, "fiv's fastest method that certified every root of p_E1 (clockwise, degree 65) to 16 digits was **%s** "
                    "(median %s ms); MPSolve's fastest at 16 digits was **%s** (median %s ms). With the spreads, the ratio "
                    "lies in %.3f–%.3f (fiv's fastest run over MPSolve's slowest, and the reverse).\n\n",
                q.fiv->s.label, fmt_ms(b, q.fiv->t_med), q.mps->s.label, fmt_ms(c, q.mps->t_med), q.lo_mps, q.hi_mps);
    if (q.fiv && q.mps && q.mps->cpu_med > 0)
        fprintf(md, "In CPU time (all threads: MPSolve runs a thread pool, fiv one thread) the same pair gives %.3f "
                    "(%.1f ms against %.1f ms).\n\n",
                q.fiv->cpu_med / q.mps->cpu_med, q.fiv->cpu_med * 1e3, q.mps->cpu_med * 1e3);

    /* goals */
    fprintf(md, "### The issue's goals, as measured in this run\n\n| goal | measured | met |\n|---|---|---|\n");
    {
        double worst = 0;
        char txt[400] = "";
        size_t k = 0;
        for (long pi = 0; pi < set->n; pi++) {
            if (strncmp(set->p[pi].name, "E1_", 3)) continue;
            ratio_t g;
            ratios(&g, res, pi, 16);
            k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s: %s", k ? "; " : "", set->p[pi].name, fmt_ratio(a, g.r_mps));
            worst = isfinite(g.r_mps) ? fmax(worst, g.r_mps) : INFINITY;
        }
        fprintf(md, "| fiv certified to 16 digits on the paper's E1 at least as fast as MPSolve (fiv/MPSolve ≤ 1.0) | %s | %s |\n",
                txt, worst <= 1.0 ? "yes" : "**no**");
        k = 0, worst = 0, txt[0] = 0;
        for (long pi = 0; pi < set->n; pi++) {
            if (strncmp(set->p[pi].name, "E1_", 3)) continue;
            ratio_t g;
            ratios(&g, res, pi, 16);
            k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s: fiv/Arb = %s", k ? "; " : "", set->p[pi].name, fmt_ratio(a, g.r_arb));
            worst = isfinite(g.r_arb) ? fmax(worst, g.r_arb) : INFINITY;
        }
        fprintf(md, "| ... and at least 3x faster than Arb's find+validate loop (fiv/Arb ≤ 0.333) | %s | %s |\n", txt,
                worst <= 1.0 / 3.0 ? "yes" : "**no**");
        /* double: componentwise accuracy and against GSL */
        /* per family: the largest error / (kappa u) of fiv double */
        static const char *const fams[] = {"paper", "synthetic", "classic"};
        double kmax = 0;
        k = 0, txt[0] = 0;
        for (int fi = 0; fi < 3; fi++) {
            double ku = -1;
            const char *where = "";
            for (long i = 0; i < res->n; i++) {
                const bench_row_t *r = &res->r[i];
                if (r->s.solver != SOLVER_FIV_DOUBLE || r->status != RUN_OK || strcmp(set->p[r->poly].family, fams[fi])) continue;
                if (r->acc.max_err_ku > ku) ku = r->acc.max_err_ku, where = set->p[r->poly].name;
            }
            if (ku < 0) continue;
            kmax = fmax(kmax, ku);
            k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s: %.3g (worst: %s)", k ? "; " : "", fams[fi], ku, where);
        }
        fprintf(md, "| fiv double: each root's error within a small factor of kappa * 2^-53 | largest error / (kappa u) by "
                    "family, %s | %s |\n",
                txt, kmax <= 16 ? "yes (factor ≤ 16)" : "**no** (see *fiv's double Aberth* below)");
        k = 0, txt[0] = 0;
        int all_faster = 1, n64 = 0;
        for (long pi = 0; pi < set->n; pi++) {
            if (set->p[pi].degree < 64) continue;
            const char *fam = set->p[pi].family;
            if (strcmp(fam, "paper") && strcmp(fam, "synthetic") && strcmp(fam, "classic")) continue;
            const bench_row_t *d = find_row(res, pi, "fiv double"), *g = find_row(res, pi, "gsl companion");
            if (!d || !g || d->status != RUN_OK) continue;
            double x = g->status == RUN_OK ? d->t_med / g->t_med : NAN;
            if (k < sizeof txt - 60) k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s %s", k ? "; " : "", set->p[pi].name, fmt_ratio(a, x));
            if (isfinite(x) && x > 1) all_faster = 0;
            n64++;
        }
        fprintf(md, "| fiv double faster than GSL's companion solver from degree 64 up (time ratio double/GSL) | %s | %s |\n",
                n64 ? txt : "no polynomial of degree ≥ 64 in this run", n64 ? (all_faster ? "yes" : "**no**") : "not measured");
        double slope = NAN;
        for (long i = 0; i < ns && i < N_DEGREE_LABELS; i++)
            if (!strcmp(S[i].label, "fiv aberth 16d")) slope = S[i].slope;
        double slope_m = NAN;
        for (long i = 0; i < ns && i < N_DEGREE_LABELS; i++)
            if (!strcmp(S[i].label, "fiv modal 16d")) slope_m = S[i].slope;
        if (!strcmp(deg_family, "synthetic"))
            fprintf(md, "| fiv's certified time grows no faster than degree^2.2 from 65 to 513 (fitted slope, synthetic p_E1) | "
                        "fiv aberth: %.2f; fiv modal: %.2f | %s |\n",
                    slope, slope_m, slope <= 2.2 ? "yes" : "**no**");
        else
            fprintf(md, "| fiv's certified time grows no faster than degree^2.2 from 65 to 513 | not measured in a quick run "
                        "(the synthetic models run in the full run) | not measured |\n");
        /* the perturbation experiment: absolute goal (the 2 s) and against MPSolve doing its solves */
        k = 0, txt[0] = 0;
        int perturb_rows = 0, perturb_met = 1;
        for (long pi = 0; pi < set->n; pi++) {
            const bench_row_t *pr = find_row(res, pi, "fiv perturb 100");
            if (!pr) continue;
            perturb_rows++;
            if (pr->status != RUN_OK) {
                perturb_met = 0;
                k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s: did not run", k ? "; " : "", set->p[pi].name);
                continue;
            }
            ratio_t g;
            ratios(&g, res, pi, 16);
            /* 100 noise trials + 21 mu samples + the nominal solve */
            double solves = BENCH_PERTURB_TRIALS + 21 + 1;
            char peer[96] = "";
            if (g.mps) snprintf(peer, sizeof peer, "; %.2f times the time of %.0f MPSolve 16-digit solves", pr->t_med / (solves * g.mps->t_med), solves);
            k += (size_t)snprintf(txt + k, sizeof txt - k, "%s%s: %.2f s (%.2f–%.2f, CPU %.2f s)%s", k ? "; " : "",
                                  set->p[pi].name, pr->t_med, pr->t_min, pr->t_max, pr->cpu_med, peer);
            if (!(pr->t_med < 2.0)) perturb_met = 0;
            if (k >= sizeof txt - 120) break;
        }
        if (perturb_rows)
            fprintf(md, "| fiv perturb: 100 noise trials and 21 mu samples of the paper's E1, every root certified, in under 2 s "
                        "(median wall time; the time of the same number of MPSolve solves beside it) | %s | %s |\n",
                    txt, perturb_met ? "yes" : "**no**");
    }
    fprintf(md, "\n");

    /* machine */
    fprintf(md, "## Machine, versions, method\n\n"
                "- Machine: %s, %ld cores, shared with other jobs during the run: load average %.2f %.2f %.2f at the start, "
                "%.2f %.2f %.2f at the end. Times are wall-clock medians; read them with that load in mind (the spreads show it).\n"
                "- fiv %s (%s), built %s; MPSolve %s (run in its own process, `fivbench-mpsolve`, since libmps exports "
                "functions named like GNU MPC's; MPSolve runs a thread pool of its own, so its CPU time can exceed its wall "
                "time); %s; GSL %s; MPFR %s, GMP %s, MPC %s.\n",
            cpu, sysconf(_SC_NPROCESSORS_ONLN), res->load_start[0], res->load_start[1], res->load_start[2], res->load_end[0],
            res->load_end[1], res->load_end[2], FIV_VERSION_STRING, rev, FIV_BUILD_TYPE, bench_mpsolve_version(),
            bench_arb_available(&why) ? bench_arb_version() : why, GSL_VERSION, mpfr_get_version(), gmp_version,
            mpc_get_version());
    fprintf(md,
            "- **Input.** Every solver gets the same exact polynomial: rational coefficients. A model's polynomial is its faithful "
            "2048-bit expansion, taken as exact; `fiv model` (coefficients expanded again from the model at each precision) and "
            "`fiv modal` (the modal form, never expanded) start from the model itself, whose roots differ from that polynomial's by "
            "at most cond * 2^-2047 relatively. MPSolve gets the rationals (`mps_monomial_poly_set_coefficient_q`), output goal "
            "`MPS_OUTPUT_GOAL_APPROXIMATE` at the digits asked, both of its algorithms (`s` secular, its default; `u` standard "
            "MPSolve). Arb: `acb_poly_find_roots` then `_acb_poly_validate_roots` from 64 bits, precision doubled until every root "
            "is isolated and its ball gives the digits asked (capped by the rule fiv uses for its own cap: 8 d log2(10) + 64 log2(n + 2) "
            "bits, at least 4096), after exact zero roots are deflated and the variable "
            "scaled by a power of two (s = 2^M t) so that its start circle fits the roots. GSL: the same scaling, coefficients "
            "rounded to double, `gsl_poly_complex_solve`. fiv: `fiv_roots_solve` as `fiv roots` calls it (`aberth`: expanded "
            "coefficients, adaptive precision; `double`: `opts.double_only`, the double Aberth stage, whose discs are then computed "
            "at 128 bits, inside the timed call; `fixed Nb`: one MPC stage at N bits after the double stage).\n"
            "- **Time.** Each setting runs in a child process (a time limit, an address-space limit of 8 GiB, so a hang or a crash "
            "costs one row): repeated in that one process (about %.1f s of runs, 5 to 25 of them; runs over the budget 1 to 5 times), "
            "a cheap first call discarded as a warm-up. On the paper's polynomials the settings run in 3 interleaved rounds (every "
            "setting once, then again, then again; the times of the three pooled), so that load drifting on the shared machine "
            "falls on every solver alike. Reported: the median, min–max and interquartile range of the wall-clock "
            "time of one complete solve (input conversion, solve, roots out), and the median CPU time.\n"
            "- **Accuracy.** Against a certified reference computed first in the same run: fiv at 16 digits beyond the most any "
            "setting on that polynomial asks (%s), every root in a certified disc. Each reference root is matched to a distinct "
            "computed root (nearest pairs first); relative error |z - r| / |r|. `≤` marks an error at the reference's own "
            "resolution. *Roots > 1e-10*: relative error above 1e-10 (missing roots count). *Claimed*: roots the solver itself "
            "says are correct to the digits asked (16 for runs that ask none): fiv's status ok or cluster with the digits; "
            "MPSolve's status approximated and radius/|z| ≤ 10^-d; Arb's ball isolated with radius/|z| ≤ 10^-d; GSL claims nothing. "
            "*Outside own disc*: reference roots that lie outside the disc the solver gave for them (a broken certificate: "
            "should be 0 wherever a solver gives radii). *Unresolved*: roots whose reference root could only be placed in a "
            "cluster disc wider than 1e-10 (the reference is retried at 2.5 times the digits, twice, before that is accepted); "
            "they are not counted as wrong.\n\n",
            res->budget, "40 digits at least; 325 on the polynomials with 1024-bit fixed runs");
    if (res->n_ref_note) {
        fprintf(md, "References that did not certify every root:\n\n");
        for (int i = 0; i < res->n_ref_note; i++) fprintf(md, "- %s\n", res->ref_note[i]);
        fprintf(md, "\n");
    }

    /* the paper */
    fprintf(md, "## The paper's polynomials\n\n"
                "Table 1 of Butlin & Woodhouse (16 modes): p_D with a rigid contact (kn = inf, epsN0 = 0), p_E1 = E1 P^2 and "
                "p_E2 = E2 P with kn = kt = 2e6 N/m, epsN0 = 10 N s/m, zeta = 0.005, mu = +0.5 (`_cw`) and -0.5 (`_acw`).\n\n");
    for (long pi = 0; pi < set->n; pi++) {
        if (strcmp(set->p[pi].family, "paper")) continue;
        fprintf(md, "### %s (degree %ld): %s\n\n", set->p[pi].name, set->p[pi].degree, set->p[pi].desc);
        poly_table(md, res, set, pi, 16, 0);
    }
    fprintf(md, "### Ratios, best against best (same run)\n\nfiv's fastest setting that certified every root, over MPSolve's and "
                "Arb's fastest at the same digits (those that claimed every root, else the fastest that finished). "
                "Range: fiv's fastest run over the peer's slowest, to fiv's slowest over the peer's fastest.\n\n");
    ratio_table(md, res, set, "paper");
    fprintf(md, "### Pair by pair\n\nEach fiv method against each MPSolve algorithm and Arb at the same digits (ratio of medians).\n\n");
    pair_table(md, res, set, "paper");

    /* frontier */
    fprintf(md, "## Speed against accuracy\n\n");
    if (e1 >= 0) {
        if (fr_e1 == 0) fprintf(md, "![time against achieved accuracy, E1_cw](charts/frontier_E1_cw.png)\n\n");
        else fprintf(md, "*(chart skipped: gnuplot was not found; data and script in charts/frontier_E1_cw.*)*\n\n");
        fprintf(md, "Every setting on E1_cw (SVG: charts/frontier_E1_cw.svg). x: digits actually correct on the worst root; "
                    "y: median time. The grey steps are the frontier: the settings no other beats on both.\n\n");
        row_table_header(md);
        for (long i = 0; i < res->n; i++)
            if (res->r[i].poly == e1) row_table_line(md, &res->r[i], set->p[e1].degree);
        fprintf(md, "\n");
    }
    if (s64 >= 0) {
        if (fr_s64 == 0) fprintf(md, "![time against achieved accuracy, synth64_E1](charts/frontier_synth64_E1.png)\n\n");
        fprintf(md, "The same for the synthetic 64-mode p_E1 (degree %ld).\n\n", set->p[s64].degree);
    }

    /* degree */
    fprintf(md, "## Time against degree\n\n");
    if (dg == 0) fprintf(md, "![time against degree](charts/degree.png)\n\n");
    else fprintf(md, "*(chart skipped: gnuplot was not found or no data; data and script in charts/degree.*)*\n\n");
    fprintf(md, "%s polynomials, 16 digits asked (the double and GSL runs ask none). Slope: least-squares fit of log(time) "
                "on log(degree) over the points that finished.\n\n| method | degrees | slope |\n|---|---|---:|\n",
            !strcmp(deg_family, "synthetic") ? "Synthetic p_E1 (gen_modal.c: 16, 32, 64, 128 modes)"
                                              : "The paper's (quick run: p_D, p_E2, p_E1 of Table 1, clockwise)");
    for (long i = 0; i < ns; i++) {
        char degs[128] = "";
        size_t k = 0;
        for (long j = 0; j < S[i].n; j++) k += (size_t)snprintf(degs + k, sizeof degs - k, "%s%.0f", j ? ", " : "", S[i].x[j]);
        fprintf(md, "| %s | %s | %.2f |\n", S[i].label, degs, S[i].slope);
    }
    fprintf(md, "\n");

    /* the rest of the set */
    static const struct { const char *family, *title, *text; } sec[] = {
        {"synthetic", "Synthetic modal models",
         "p_E1 of synthetic tables made by bench/gen_modal.c (Table 1's modal density and products, the band growing with "
         "the number of modes; `fivbench --gen-modal N` prints one), same contact parameters as E1_cw."},
        {"classic", "Classic hard cases", "Wilkinson 20 and 40, Chebyshev T_64, a Mignotte polynomial."},
        {"hostile", "Issue 3's hostile inputs",
         "The cubic and the quadratic on which MPSolve 3.2.1 fails on this machine (issue 3)."},
        {"peer", "MPSolve's own test suite", "The polynomials of ../shared/peer-tests/mpsolve (MPSolve's unisolve tests), "
                                             "16 digits; the decimals of each file taken as exact."},
    };
    for (int k = 0; k < 4; k++) {
        int any = 0;
        for (long pi = 0; pi < set->n; pi++) any |= !strcmp(set->p[pi].family, sec[k].family);
        if (!any) continue;
        fprintf(md, "## %s\n\n%s\n\n", sec[k].title, sec[k].text);
        if (!strcmp(sec[k].family, "peer")) {
            compact_table(md, res, set, "peer");
            if (set->n_skipped) {
                fprintf(md, "Not used:\n\n");
                for (int i = 0; i < set->n_skipped; i++) fprintf(md, "- %s\n", set->skipped[i]);
                fprintf(md, "\n");
            }
            continue;
        }
        for (long pi = 0; pi < set->n; pi++) {
            if (strcmp(set->p[pi].family, sec[k].family)) continue;
            fprintf(md, "### %s (degree %ld): %s\n\n", set->p[pi].name, set->p[pi].degree, set->p[pi].desc);
            poly_table(md, res, set, pi, 16, 0);
        }
        if (!strcmp(sec[k].family, "synthetic")) {
            fprintf(md, "Ratios, best against best:\n\n");
            ratio_table(md, res, set, "synthetic");
        }
    }
    if (!res->quick) {
        int any = 0;
        for (long pi = 0; pi < set->n; pi++) any |= !strcmp(set->p[pi].family, "peer");
        if (!any) fprintf(md, "## MPSolve's own test suite\n\nSkipped: %s was not found.\n\n", set->peer_dir);
    }

    /* failures */
    fprintf(md, "## Where each method fails\n\nEvery row of this run where a method did not finish, got roots wrong by more "
                "than 1e-10, did not certify every root it was asked to, or broke its own claim.\n\n");
    failures(md, res, set);
    bench_report_notes(md, res, set);
    fclose(md);
    fprintf(stderr, "fivbench: wrote %s/RESULTS.md, %s/results.csv and %s/\n", out_dir, out_dir, charts);
    return 0;
}
