/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "study_util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fiv/decimal.h"
#include "fiv/modal.h"

double study_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Progress only on a terminal (as every subcommand's): a redirected stderr holds messages, not chatter. */
void study_progress(const char *what)
{
    if (isatty(STDERR_FILENO)) fprintf(stderr, "fiv study: %s\n", what);
}

int study_model(fiv_model_t *m, const study_t *s, const char *modes, double fmax, double mu, const char *kn,
                const char *epsN0, fiv_err_t *err)
{
    fiv_table_t sel;
    fiv_contact_t c;
    fiv_contact_default(&c);
    int rc = fiv_table_select(&sel, &s->table, modes, -INFINITY, fmax, err);
    if (rc) return rc;
    fiv_num_from_double(&c.mu, mu);
    if (!(rc = fiv_num_parse_or_inf(&c.kn, kn, err)) && !(rc = fiv_num_parse_or_inf(&c.kt, kn, err)) &&
        !(rc = fiv_num_parse(&c.epsN0, epsN0, err)) && !(rc = fiv_num_parse(&c.zeta, s->zeta, err)))
        rc = fiv_model_init(m, &sel, &c, err);
    if (!rc) m->reduced_poles = s->reduced_poles;
    fiv_table_clear(&sel);
    return rc;
}

int study_has_modes(const study_t *s, const char *list)
{
    fiv_table_t sel;
    fiv_err_t err;
    if (fiv_table_select(&sel, &s->table, list, -INFINITY, INFINITY, &err)) return 0;
    fiv_table_clear(&sel);
    return 1;
}

typedef struct {
    double complex z;
    double radius;
    fiv_root_status_t status;
} disc_t;

static int by_freq(const void *a, const void *b)
{
    double x = cimag(((const disc_t *)a)->z), y = cimag(((const disc_t *)b)->z);
    return x < y ? -1 : x > y;
}

long study_roots(fiv_rootset_t *rs, const fiv_model_t *m, fiv_func_t f, long *uncertified)
{
    fiv_err_t err;
    if (fiv_rootset_solve(rs, m, f, 16, NULL, 0, &err)) return -1;
    disc_t *d = malloc(sizeof *d * (size_t)(rs->n + 1));
    if (!d) {
        fiv_rootset_clear(rs);
        return -1;
    }
    for (long i = 0; i < rs->n; i++) d[i] = (disc_t){rs->z[i], rs->radius[i], rs->status[i]};
    qsort(d, (size_t)rs->n, sizeof *d, by_freq);
    for (long i = 0; i < rs->n; i++) rs->z[i] = d[i].z, rs->radius[i] = d[i].radius, rs->status[i] = d[i].status;
    free(d);
    if (uncertified) *uncertified = fiv_rootset_uncertified(rs);
    return rs->n;
}

void study_write_points(const study_t *s, const char *name, const double complex *z, long n)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return;
    fputs("freq_hz,growth\n", f);
    for (long i = 0; i < n; i++) fprintf(f, "%.12g,%.12g\n", cimag(z[i]) / FIV_TWO_PI, creal(z[i]));
    fclose(f);
}

void study_write_discs(const study_t *s, const char *name, const double complex *z, const double *radius,
                       const fiv_root_status_t *status, long n, int positive_only, long digits)
{
    FILE *f = cli_outdir_open(s->out, name);
    if (!f) return;
    fputs("freq_hz,growth,radius,status,stability,freq_radius,digits\n", f);
    for (long i = 0; i < n; i++) {
        if (positive_only && cimag(z[i]) < 0) continue;
        fiv_decimal_disc_t d;
        fiv_root_status_t st;
        if (fiv_decimal_row_d(&d, &st, z[i], radius[i], status[i], digits) == FIV_OK)
            fprintf(f, "%s,%s,%s,%s,%s,%s,%.1f\n", d.freq, d.re, d.radius, fiv_root_status_name(st),
                    fiv_stability_name(d.stability), d.freq_radius, d.digits);
        else cli_outdir_fail(s->out, name, ENOMEM); /* a row left out: the file is not all there */
        fiv_decimal_disc_clear(&d);
    }
    fclose(f);
}

void study_write_roots(const study_t *s, const char *name, const fiv_rootset_t *rs)
{
    study_write_discs(s, name, rs->z, rs->radius, rs->status, rs->n, 0, 16);
}

long study_poles(double complex **z, const fiv_model_t *m)
{
    long n = (long)m->table.n;
    *z = malloc(sizeof(double complex) * (size_t)(2 * n + 1));
    if (!*z) return -1;
    fiv_uncoupled_poles(*z, m);
    return 2 * n;
}

const char *study_verdict_name(study_verdict_t v)
{
    /* the claims table marks in bold what is not fully reproduced; the words are verdict.h's */
    switch (v) {
    case STUDY_PARTLY: return "**partly reproduced**";
    case STUDY_NOT: return "**not reproduced**";
    default: return fiv_claim_name(v);
    }
}

/* Appends text to buf (of size, holding len) with each '|' written as "\|": a table cell's own bars. */
static size_t cell(char *buf, size_t size, size_t len, const char *text)
{
    for (const char *p = text; *p && len + 3 < size; p++) {
        if (*p == '|') buf[len++] = '\\';
        buf[len++] = *p;
    }
    buf[len] = 0;
    return len;
}

void study_answer(study_t *s, int slot, const char *fmt, ...)
{
    if (slot < 0 || slot >= STUDY_ANSWERS) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->answer[slot], sizeof s->answer[slot], fmt, ap);
    va_end(ap);
}

void study_claim(study_t *s, const char *claim, const char *paper, const char *found, study_verdict_t v)
{
    if (s->nclaims >= STUDY_CLAIMS_MAX) return;
    study_claim_t *c = &s->claims[s->nclaims++];
    size_t n = 0, size = sizeof c->text;
    /* every finding is computed at the study's damping: one that does not state its own range of zeta
     * says so (the conditional conclusions state theirs) */
    char dated[sizeof c->text];
    if (v != STUDY_NA && !strstr(found, "zeta") && !strstr(found, "does not depend on the damping"))
        snprintf(dated, sizeof dated, "%s; at zeta = %s only", found, s->zeta), found = dated;
    const char *cells[3] = {claim, paper, found};
    for (int k = 0; k < 3 && n + 3 < size; k++) {
        memcpy(c->text + n, "| ", 3); /* the separator itself, unescaped */
        n = cell(c->text, size, n + 2, cells[k]);
        if (n + 2 < size) c->text[n++] = ' ', c->text[n] = 0;
    }
    snprintf(c->text + n, size - n, "| %s |", study_verdict_name(v));
    c->v = v;
}

void study_claim_table1(study_t *s, const char *claim, const char *paper, const char *found, study_verdict_t v)
{
    study_claim(s, claim, paper, found, s->paper_table ? v : STUDY_NA);
}

long study_unstable(const fiv_rootset_t *rs, long *marginal, double *max_growth, double *at_freq)
{
    long c[3] = {0, 0, 0};
    *max_growth = -INFINITY;
    *at_freq = NAN;
    for (long i = 0; i < rs->n; i++) {
        double complex z = rs->z[i];
        if (cimag(z) < 0) continue;
        c[fiv_stability_d(creal(z), rs->radius[i])]++;
        if (creal(z) > *max_growth) *max_growth = creal(z), *at_freq = cimag(z) / FIV_TWO_PI;
    }
    if (marginal) *marginal = c[FIV_MARGINAL];
    return c[FIV_UNSTABLE];
}

const char *study_growth_at(char *buf, size_t size, double growth, double f_hz)
{
    if (!isfinite(growth) || !isfinite(f_hz)) snprintf(buf, size, "no root");
    else snprintf(buf, size, "%+.4g 1/s at %.1f Hz", growth, f_hz);
    return buf;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

void study_range(study_range_t *r, const study_pts_t *sets, int nsets, double x_lo, double x_hi, int widen)
{
    memset(r, 0, sizeof *r);
    long total = 0;
    for (int k = 0; k < nsets; k++) total += sets[k].n;
    double *g = malloc(sizeof(double) * (size_t)(total + 1));
    if (widen)
        for (int k = 0; k < nsets; k++)
            for (long i = 0; i < sets[k].n; i++)
                if (sets[k].g[i] > 0) x_lo = fmin(x_lo, sets[k].f[i]), x_hi = fmax(x_hi, sets[k].f[i]);
    double pad = 0.03 * (x_hi - x_lo) + 1;
    x_lo -= pad, x_hi += pad;
    long m = 0;
    double gmax = -INFINITY;
    for (int k = 0; k < nsets; k++)
        for (long i = 0; i < sets[k].n; i++) {
            if (sets[k].f[i] < x_lo || sets[k].f[i] > x_hi) {
                r->off_x++;
                continue;
            }
            if (g) g[m] = sets[k].g[i];
            m++;
            gmax = fmax(gmax, sets[k].g[i]);
        }
    double lo = -1, hi = 1, p10 = -1, p90 = 1;
    if (g && m > 0) {
        qsort(g, (size_t)m, sizeof *g, cmp_double);
        p10 = g[m / 10], p90 = g[(9 * m) / 10];
        double bulk = fmax(fmax(fabs(p10), fabs(p90)), 1);
        /* the lower cut: strongly damped outliers (a real root at -kt/epsN0) would flatten the rest */
        r->y_cut = fmin(p10, 0) - 3 * bulk;
        r->y_cut = fmin(r->y_cut, -1.1 * fmax(gmax, 0)); /* an unstable root's stable mirror stays on it */
        for (long i = 0; i < m; i++) r->off_below += g[i] < r->y_cut;
        lo = r->off_below < m ? g[r->off_below] : r->y_cut; /* the lowest point kept */
        hi = fmax(gmax, 0);
        if (hi > 8 * bulk + fmax(p90, 0)) { /* a second panel on the bulk */
            double ztop = fmax(p90, 0) + 2 * bulk, zlo = fmax(lo, fmin(p10, 0) - 2 * bulk);
            snprintf(r->zoom, sizeof r->zoom, "[%.6g:%.6g]", zlo - 0.05 * (ztop - zlo), ztop);
            for (long i = 0; i < m; i++) r->off_zoom += g[i] > ztop || g[i] < zlo - 0.05 * (ztop - zlo);
        }
    }
    r->shown = m - r->off_below;
    double ypad = 0.06 * (hi - lo) + 1e-9;
    snprintf(r->xr, sizeof r->xr, "[%.6g:%.6g]", x_lo, x_hi);
    snprintf(r->yr, sizeof r->yr, "[%.6g:%.6g]", lo - ypad, hi + ypad);
    free(g);
}

void study_embed(study_t *s, const char *base, const char *caption, int drawn, const char *data)
{
    if (drawn) {
        s->nfig++;
        fprintf(s->report, "\n![%s](%s.png)\n\n*%s* ([SVG](%s.svg); data: [%s](%s))\n", caption, base, caption, base,
                data, data);
    } else {
        fprintf(s->report, "\n*%s*: chart skipped (gnuplot not available); data: [%s](%s)\n", caption, data, data);
    }
}

void study_figure(study_t *s, plot_t *p, const plot_series_t *ser, int nser, const char *caption,
                  const study_range_t *r)
{
    char offs[300] = "";
    if (r) {
        p->xrange = r->xr, p->yrange = r->yr;
        if (r->off_x || r->off_below)
            snprintf(offs, sizeof offs, " Off the chart: %ld points at other frequencies (all with growth <= 0), %ld "
                     "strongly damped below growth %.4g 1/s; every root with growth > 0 is on it.", r->off_x, r->off_below, r->y_cut);
        else snprintf(offs, sizeof offs, " Every point is on the chart.");
        if (r->zoom[0])
            snprintf(offs + strlen(offs), sizeof offs - strlen(offs), " Lower panel: growth %s 1/s (%ld points above "
                     "or below it, shown in the upper panel).", r->zoom, r->off_zoom);
    }
    if (s->charts && plot_chart_panels(p, ser, nser, r && r->zoom[0] ? r->zoom : NULL)) {
        s->nfig++;
        fprintf(s->report, "\n![%s](%s.png)\n\n*%s*%s ([SVG](%s.svg); data:", caption, p->name, caption, offs, p->name);
        for (int k = 0; k < nser; k++) {
            int seen = 0; /* each file once */
            for (int q = 0; q < k; q++) seen |= !strcmp(ser[q].csv, ser[k].csv);
            if (!seen) fprintf(s->report, " [%s](%s)", ser[k].csv, ser[k].csv);
        }
        fprintf(s->report, ")\n");
    } else {
        fprintf(s->report, "\n*%s*: chart skipped (gnuplot not available); the data are in", caption);
        for (int k = 0; k < nser; k++) fprintf(s->report, " [%s](%s)", ser[k].csv, ser[k].csv);
        fprintf(s->report, ".\n");
    }
}

void study_pts_of(study_pts_t *p, const double complex *z, long n)
{
    double *f = malloc(sizeof(double) * (size_t)(n + 1)), *g = malloc(sizeof(double) * (size_t)(n + 1));
    p->n = 0;
    for (long i = 0; f && g && i < n; i++)
        if (cimag(z[i]) >= 0) f[p->n] = cimag(z[i]) / FIV_TWO_PI, g[p->n++] = creal(z[i]);
    p->f = f, p->g = g;
}

void study_pts_free(study_pts_t *p)
{
    free((void *)p->f), free((void *)p->g);
    p->f = p->g = NULL, p->n = 0;
}
