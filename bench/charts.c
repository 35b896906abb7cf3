/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The charts (report.h): gnuplot scripts and their data under charts/, drawn when gnuplot is
 * installed: speed against accuracy on one polynomial, time against degree over a family. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chart_labels.h"
#include "report.h"

int bench_have_gnuplot(void) { return system("command -v gnuplot >/dev/null 2>&1") == 0; }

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

/* The point groups of the frontier chart: fiv's three tiers-bearing settings apart (the modal form, the
 * expanded coefficients, the double stage with its discs), then the rest of fiv, each peer algorithm. */
enum { G_MODAL, G_ABERTH, G_DOUBLE, G_FIV, G_MPS_S, G_MPS_U, G_ARB, G_GSL, N_GROUPS };
static const struct {
    const char *title, *color;
    int pt;
    double ps;
} groups[N_GROUPS] = {
    {"fiv modal (modal form of the model)", "#08306b", 7, 1.6}, {"fiv aberth (expanded coefficients)", "#1f77b4", 7, 1.3},
    {"fiv double (double Aberth, certified discs)", "#17becf", 13, 1.6}, {"fiv model, fixed, perturb", "#9ecae1", 6, 1.3},
    {"MPSolve secsolve (s)", "#d62728", 5, 1.3}, {"MPSolve unisolve (u)", "#ff7f0e", 4, 1.3},
    {"Arb find+validate", "#2ca02c", 9, 1.5}, {"GSL companion", "#9467bd", 11, 1.5}};

static int group_of(const bench_setting_t *s)
{
    switch (s->solver) {
    case SOLVER_FIV_MODAL: return G_MODAL;
    case SOLVER_FIV_ABERTH: return G_ABERTH;
    case SOLVER_FIV_DOUBLE: return G_DOUBLE;
    case SOLVER_MPS_SECULAR: return G_MPS_S;
    case SOLVER_MPS_STANDARD: return G_MPS_U;
    case SOLVER_ARB: return G_ARB;
    case SOLVER_GSL: return G_GSL;
    default: return G_FIV;
    }
}

/* Correct digits of a row's worst root (0 when it has none right). */
static double row_digits(const bench_row_t *r) { return isfinite(r->acc.lmax) ? fmax(0, -r->acc.lmax) : 0; }

/* The frontier chart's plot area, fixed so that the labels can be placed in its pixels: margins as
 * fractions of the 1200 x 780 canvas. */
#define FRONTIER_L 0.075
#define FRONTIER_R 0.985
#define FRONTIER_B 0.085
#define FRONTIER_T 0.94
#define FRONTIER_PLOT_W ((FRONTIER_R - FRONTIER_L) * 1200)
#define FRONTIER_PLOT_H ((FRONTIER_T - FRONTIER_B) * 780)

/* Time against achieved accuracy on one polynomial: a point per setting, the Pareto frontier drawn. */
int bench_chart_frontier(const bench_results_t *res, const bench_set_t *set, long pi, const char *dir, int draw)
{
    char path[1200], name[128];
    const bench_poly_t *p = &set->p[pi];
    snprintf(name, sizeof name, "frontier_%s", p->name);
    snprintf(path, sizeof path, "%s/%s.dat", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    /* the points in the order of their groups, and each label's place beside its point (clear of the
     * others: chart_labels.c) in a frame whose ranges the script then states */
    long cap = res->n > 0 ? res->n : 1, m = 0;
    long *row = malloc(sizeof(long) * (size_t)cap);
    double *px = malloc(sizeof(double) * (size_t)cap * 4), *py = px ? px + cap : NULL;
    double *lx = px ? px + 2 * cap : NULL, *ly = px ? px + 3 * cap : NULL;
    const char **text = malloc(sizeof(char *) * (size_t)cap);
    if (!row || !px || !text) {
        free(row), free(px), free(text);
        fclose(f);
        return -1;
    }
    chart_frame_t fr = {-5, 0, INFINITY, -INFINITY, FRONTIER_PLOT_W, FRONTIER_PLOT_H, 5.6, 11};
    for (int g = 0; g < N_GROUPS; g++)
        for (long i = 0; i < res->n; i++) {
            const bench_row_t *r = &res->r[i];
            if (r->poly != pi || r->status != RUN_OK || group_of(&r->s) != g || !(r->t_med > 0)) continue;
            row[m] = i, px[m] = row_digits(r), py[m] = r->t_med * 1e3, text[m] = r->s.label;
            fr.x1 = fmax(fr.x1, px[m]);
            fr.ly0 = fmin(fr.ly0, log10(py[m])), fr.ly1 = fmax(fr.ly1, log10(py[m]));
            m++;
        }
    /* room on the right for the last labels; whole decades with a margin */
    fr.x1 = 50 * ceil((fr.x1 + 45) / 50);
    fr.ly0 = m ? floor(fr.ly0 - 0.1) : 0, fr.ly1 = m ? ceil(fr.ly1 + 0.1) : 1;
    chart_place_labels(&fr, px, py, text, m, lx, ly);
    /* one data block per group that ran (gnuplot numbers the blocks it sees: an empty one would not
     * count), block[g] its index, -1 for a group with no point; the frontier is the last block */
    int npts = 0, block[N_GROUPS], nblocks = 0;
    for (int g = 0; g < N_GROUPS; g++) {
        block[g] = -1;
        for (long q = 0; q < m; q++) {
            const bench_row_t *r = &res->r[row[q]];
            if (group_of(&r->s) != g) continue;
            if (block[g] < 0) {
                block[g] = nblocks++;
                fprintf(f, "# %s: correct_digits time_ms label label_x label_y\n", groups[g].title);
            }
            fprintf(f, "%.3f %.6g \"%s\" %.4f %.6g\n", px[q], py[q], r->s.label, lx[q], ly[q]);
            npts++;
        }
        if (block[g] >= 0) fprintf(f, "\n\n");
    }
    free(row), free(px), free(text);
    /* frontier: no other point is both faster and more accurate */
    fprintf(f, "# frontier\n");
    long *idx = malloc(sizeof(long) * (size_t)(res->n + 1));
    if (!idx) {
        fclose(f);
        return -1;
    }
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
        double d = row_digits(r);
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
        if (t == 0) fprintf(f, "set terminal pngcairo noenhanced size 1200,780 font 'Sans,10'\nset output '%s.png'\n", name);
        else fprintf(f, "set terminal svg noenhanced size 1200,780 font 'Sans,10'\nset output '%s.svg'\n", name);
        fprintf(f, "set title \"Speed against accuracy: %s (degree %ld), every solver setting, one run (further right: more "
                   "correct digits; lower: faster)\"\n"
                   "set xlabel 'correct significant digits of the worst root: -log10(max relative error against the certified "
                   "reference)'\n"
                   "set ylabel 'median wall time per solve (ms, log scale)'\n"
                   "set logscale y\nset grid\nset key bottom right box opaque\n"
                   "set lmargin at screen %.4f\nset rmargin at screen %.4f\nset bmargin at screen %.4f\nset tmargin at screen %.4f\n"
                   "set xrange [%g:%g]\nset yrange [1e%g:1e%g]\n"
                   "plot '%s.dat' index %d using 1:2 with fsteps lw 2 lc rgb '#bbbbbb' title 'frontier (no setting faster and "
                   "more accurate)'",
                p->name, p->degree, FRONTIER_L, FRONTIER_R, FRONTIER_B, FRONTIER_T, fr.x0, fr.x1, fr.ly0, fr.ly1, name,
                nblocks);
        for (int g = 0; g < N_GROUPS; g++)
            if (block[g] >= 0) /* a group that did not run gets no legend entry */
                fprintf(f, ", \\\n     '' index %d using 1:2 with points pt %d ps %.1f lc rgb '%s' title '%s'", block[g], groups[g].pt,
                    groups[g].ps, groups[g].color, groups[g].title);
        for (int g = 0; g < N_GROUPS; g++)
            if (block[g] >= 0)
                fprintf(f, ", \\\n     '' index %d using 4:5:3 with labels left font 'Sans,8' tc rgb '%s' notitle", block[g],
                        groups[g].color);
        fprintf(f, "\n");
    }
    fclose(f);
    if (!draw || npts == 0) return npts ? 1 : -1;
    snprintf(path, sizeof path, "%s.gp", name);
    return run_gnuplot(dir, path) ? -1 : 0;
}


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
#define BENCH_N_SERIES 8

/* Time against degree over one family of polynomials (synthetic; the paper's in a quick run). */
long bench_degree_series(bench_series_t *S, const bench_results_t *res, const bench_set_t *set, const char *family)
{
    long ns = 0;
    for (int l = 0; l < BENCH_N_SERIES; l++) {
        bench_series_t *s = &S[ns];
        memset(s, 0, sizeof *s);
        snprintf(s->label, sizeof s->label, "%s", degree_labels[l]);
        for (long pi = 0; pi < set->n && s->n < 16; pi++) {
            if (strcmp(set->p[pi].family, family)) continue;
            if (!strcmp(family, "paper") && strstr(set->p[pi].name, "_acw")) continue; /* one per degree */
            const bench_row_t *r = bench_find_row(res, pi, degree_labels[l]);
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

int bench_chart_degree(const bench_series_t *S, long ns, const char *family, const char *dir, int draw)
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
    /* issue 14's two goals on this chart: fiv modal's slope 2.1 (drawn through its first point) and 2 s at degree 2001 */
    const bench_series_t *m = bench_series_of(S, ns, "fiv modal 16d");
    int guides = !strcmp(family, "synthetic") && m && m->n > 0;
    char xtics[160] = "";
    double xlo = INFINITY, xhi = guides ? 2001 : 0;
    for (long i = 0; i < ns; i++)
        for (long j = 0; j < S[i].n; j++) xlo = fmin(xlo, S[i].x[j]), xhi = fmax(xhi, S[i].x[j]);
    if (!(xhi > 0) || !isfinite(xlo)) xlo = 1, xhi = 1000;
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
        int has2001 = 0;
        for (int q = 0; q < ns2; q++) has2001 |= seen[q] == 2001;
        if (guides && !has2001) snprintf(xtics + k, sizeof xtics - k, "%s2001", k ? ", " : "");
    }
    static const char *const colors[] = {"#1f77b4", "#9ecae1", "#08306b", "#17becf", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd"};
    for (int t = 0; t < 2; t++) {
        if (t == 0) fprintf(f, "set terminal pngcairo noenhanced size 1000,700 font 'Sans,10'\nset output 'degree.png'\n");
        else fprintf(f, "set terminal svg noenhanced size 1000,700 font 'Sans,10'\nset output 'degree.svg'\n");
        fprintf(f, "set title \"Time against degree, 16 digits asked (%s), log-log; slope = least-squares fit of log t on log n\"\n"
                   "set xlabel 'degree n'\nset ylabel 'median wall time per solve (ms)'\n"
                   "set logscale xy\nset grid\nset key top left box opaque\n"
                   "set xtics (%s)\nset xrange [%.0f:%.0f]\nplot ",
                !strcmp(family, "synthetic") ? "synthetic p_E1, 16 to 500 modes"
                                             : "quick run: the paper's p_D, p_E2, p_E1, clockwise",
                xtics, 0.85 * xlo, 1.15 * xhi);
        for (long i = 0; i < ns; i++) {
            int c = 0;
            for (int l = 0; l < BENCH_N_SERIES; l++)
                if (!strcmp(S[i].label, degree_labels[l])) c = l;
            fprintf(f, "%s'degree.dat' index %ld using 1:2 with linespoints lw %d pt %d lc rgb '%s' title '%s (slope %.2f)'",
                    i ? ", \\\n     " : "", i, c == 2 ? 3 : 2, 5 + (int)i, colors[c], S[i].label, S[i].slope);
        }
        if (guides)
            fprintf(f, ", \\\n     %.6g * (x / %.0f)**2.1 with lines dt 2 lw 1.5 lc rgb '#08306b' title 'goal: slope 2.1 "
                       "(drawn through fiv modal at degree %.0f)', \\\n     '+' using (2001):(2000) every ::0::0 with points pt 3 "
                       "ps 3 lw 2 lc rgb '#000000' title 'goal: every root of degree 2001 certified in 2 s'",
                    m->y[0], m->x[0], m->x[0]);
        fprintf(f, "\n");
    }
    fclose(f);
    if (!draw || ns == 0) return ns ? 1 : -1;
    return run_gnuplot(dir, "degree.gp") ? -1 : 0;
}

const bench_series_t *bench_series_of(const bench_series_t *S, long ns, const char *label)
{
    for (long i = 0; i < ns; i++)
        if (!strcmp(S[i].label, label)) return &S[i];
    return NULL;
}
