/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV and chart writers for root loci (locus.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/constants.h"
#include "fiv/decimal.h"
#include "fiv/locus.h"


int fiv_locus_write_csv(FILE *out, const fiv_locus_t *l)
{
    fprintf(out, "%s,root,re,im,radius,status,freq_hz,growth,stability,freq_radius\n", l->sweep.name);
    long *order = malloc(sizeof *order * (size_t)(l->n > 0 ? l->n : 1));
    if (!order) return FIV_ENOMEM;
    int rc = FIV_OK;
    for (long k = 0; k < l->steps && !rc; k++) {
        /* each value's roots by frequency, then growth; the root column keeps each one's identity */
        if ((rc = fiv_order_by_frequency(order, l->z + k * l->n, l->n))) break;
        for (long r = 0; r < l->n && !rc; r++) {
            long i = order[r], q = k * l->n + i;
            fiv_decimal_disc_t d;
            fiv_root_status_t st;
            rc = fiv_decimal_row_d(&d, &st, l->z[q], l->radius[q], l->status[q], l->digits);
            if (!rc)
                fprintf(out, "%.10g,%ld,%s,%s,%s,%s,%s,%s,%s,%s\n", l->value[k], i, d.re, d.im, d.radius,
                        fiv_root_status_name(st), d.freq, d.re, fiv_stability_name(d.stability), d.freq_radius);
            fiv_decimal_disc_clear(&d);
        }
    }
    free(order);
    return rc;
}

void fiv_locus_write_paths(FILE *out, const fiv_locus_t *l)
{
    fprintf(out, "freq_hz,growth,%s,root\n", l->sweep.name); /* then one block per root, in sweep order */
    for (long i = 0; i < l->n; i++) {
        for (long k = 0; k < l->ntrace; k++) {
            double complex z = l->trace_z[k * l->n + i];
            fprintf(out, "%.10g,%.10g,%.10g,%ld\n", cimag(z) / FIV_TWO_PI, creal(z), l->trace_value[k], i);
        }
        fputc('\n', out);
    }
}

void fiv_locus_write_points(FILE *out, const fiv_locus_t *l)
{
    fputs("kind,freq_hz,growth\n", out);
    for (long i = 0; i < l->npoles; i++)
        fprintf(out, "pole,%.10g,%.10g\n", cimag(l->poles[i]) / FIV_TWO_PI, creal(l->poles[i]));
    for (long i = 0; i < l->n; i++) {
        double complex z = l->z[(l->steps - 1) * l->n + i];
        fprintf(out, "final,%.10g,%.10g\n", cimag(z) / FIV_TWO_PI, creal(z));
    }
    for (long i = 0; i < l->nrigid; i++)
        fprintf(out, "D,%.10g,%.10g\n", cimag(l->rigid[i]) / FIV_TWO_PI, creal(l->rigid[i]));
}

void fiv_locus_write_checks(FILE *out, const fiv_locus_t *l)
{
    fputs("check,at,roots,limits,matched,worst_rel,tol,left,asymptote,asymptote_err,uncertified,pass\n", out);
    for (long c = 0; c < l->nchecks; c++) {
        const fiv_locus_check_t *k = &l->checks[c];
        fprintf(out, "\"%s\",%.6g,%ld,%ld,%ld,%.3e,%.1e,%ld,", k->what, k->at, k->roots, k->limits, k->matched,
                k->worst, k->tol, k->left);
        if (k->has_asym) fprintf(out, "%.10g,%.3e,", k->asym, k->asym_err);
        else fputs(",,", out);
        fprintf(out, "%ld,%s\n", k->uncertified, k->pass ? "yes" : "no");
    }
}

/* Growth range of the chart. The poles set the scale; the end points of the loci inside the frequency
 * window (zoom), and the paths themselves (full), widen it, except for points more than 50 pole spans
 * away, and real roots (frequency 0, drawn on the left edge: the root running off along the real axis as
 * epsN0 -> 0 or kn -> inf), are clipped, so that the loci near the poles stay readable. */
static void growth_range(const fiv_locus_t *l, double fmax_hz, int zoom, double *lo, double *hi)
{
    double a = 0, b = 0; /* the stability boundary always shows */
    for (long i = 0; i < l->npoles; i++) a = fmin(a, creal(l->poles[i])), b = fmax(b, creal(l->poles[i]));
    double span = fmax(b - a, 1), wlo = a - 50 * span, whi = b + 50 * span;
#define TAKE(z)                                                                       \
    do {                                                                              \
        double f_ = cimag(z) / FIV_TWO_PI, g_ = creal(z);                                 \
        if (f_ > 0 && f_ <= fmax_hz && g_ >= wlo && g_ <= whi) a = fmin(a, g_), b = fmax(b, g_); \
    } while (0)
    for (long i = 0; i < l->n; i++) {
        TAKE(l->z[i]);
        TAKE(l->z[(l->steps - 1) * l->n + i]);
    }
    for (long c = 0; c < l->nchecks; c++)
        if (l->checks[c].has_asym) a = fmin(a, l->checks[c].asym), b = fmax(b, l->checks[c].asym);
    if (!zoom)
        for (long k = 0; k < l->ntrace * l->n; k++) TAKE(l->trace_z[k]);
#undef TAKE
    span = fmax(b - a, 1);
    *lo = a - 0.06 * span;
    *hi = b + 0.06 * span;
}

/* Unstable points the growth range clips (real roots, far outliers) said on the chart itself, so that
 * no instability is hidden by the range: a label with their count and the largest growth. */
static void unstable_off_chart(FILE *out, const fiv_locus_t *l, double fmax_hz, double yhi)
{
    long n = 0;
    double g = 0, f = 0;
    for (long k = 0; k < l->ntrace * l->n; k++) {
        double complex z = l->trace_z[k];
        if (creal(z) <= yhi || creal(z) <= 0 || cimag(z) < 0 || cimag(z) / FIV_TWO_PI > fmax_hz) continue;
        n++;
        if (creal(z) > g) g = creal(z), f = cimag(z) / FIV_TWO_PI;
    }
    if (n) fprintf(out, "set label 1 \"%ld unstable points above the chart, up to %+.4g 1/s at %.4g Hz\" at graph 0.01, "
                        "graph 0.97 front noenhanced tc rgb '#d02020'\n", n, g, f);
    else fputs("unset label 1\n", out);
}

/* 1 when the full chart's growth range is much wider than the zoom's: a zoom is worth drawing. */
static int zoom_differs(const fiv_locus_t *l, double fmax_hz)
{
    double a, b, c, d;
    growth_range(l, fmax_hz, 0, &a, &b);
    growth_range(l, fmax_hz, 1, &c, &d);
    return b - a > 2 * (d - c);
}

void fiv_locus_write_gnuplot(FILE *out, const fiv_locus_t *l, double fmax_hz, const char *dir, const char *base,
                             const char *title)
{
    fprintf(out, "set datafile separator ','\nset key outside top center horizontal\n"
                 "set xlabel 'frequency Im s / 2 pi (Hz)'\nset ylabel 'growth rate Re s (1/s), > 0 unstable'\n"
                 "set grid\nset xrange [0:%.6g]\n"
                 "set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#888888' lw 1 back\n",
            fmax_hz);
    const fiv_locus_check_t *asym = NULL;
    for (long c = 0; c < l->nchecks; c++)
        if (l->checks[c].has_asym) asym = &l->checks[c];
    const char *terms[3][3] = {{"pngcairo size 1100,700 font ',10'", "png", ""},
                               {"svg size 1100,700", "svg", ""},
                               {"pngcairo size 1100,700 font ',10'", "png", "_zoom"}};
    int charts = zoom_differs(l, fmax_hz) ? 3 : 2;
    for (int t = 0; t < charts; t++) {
        double ylo, yhi;
        growth_range(l, fmax_hz, t == 2, &ylo, &yhi);
        fprintf(out, "set yrange [%.6g:%.6g]\nset terminal %s\nset output '%s/%s%s.%s'\nset title \"%s%s\" noenhanced\n",
                ylo, yhi, terms[t][0], dir, base, terms[t][2], terms[t][1], title,
                t == 2 ? " (zoom on the poles and end points)" : "");
        unstable_off_chart(out, l, fmax_hz, yhi);
        fprintf(out,
                "plot '%s/%s_paths.csv' skip 1 using 1:2 with lines lw 1.2 lc rgb '#3060c0' title 'root loci', \\\n"
                "     '%s/%s_points.csv' skip 1 using (strcol(1) eq 'pole' ? $2 : 1/0):3 with points pt 6 ps 1.6 lw 1.5 "
                "lc rgb '#202020' title 'uncoupled poles', \\\n"
                "     '%s/%s_points.csv' skip 1 using (strcol(1) eq 'final' ? $2 : 1/0):3 with points %s "
                "title 'roots at %s = %g'",
                dir, base, dir, base, dir, base,
                l->nrigid ? "pt 4 ps 0.9 lw 1 lc rgb '#808080'" : "pt 2 ps 1.6 lw 2 lc rgb '#d02020'", l->sweep.name,
                l->value[l->steps - 1]);
        if (l->nrigid) /* the paper's Fig. 5 crosses: where the epsN0 sweep starts, D's roots */
            fprintf(out, ", \\\n     '%s/%s_points.csv' skip 1 using (strcol(1) eq 'D' ? $2 : 1/0):3 with points pt 2 "
                         "ps 1.6 lw 2 lc rgb '#d02020' title 'roots of p_D (epsN0 -> 0)'",
                    dir, base);
        /* every proven-unstable root of the sweep's values (its printed disc in Re s > 0), so none is hidden */
        fprintf(out, ", \\\n     '%s/%s.csv' skip 1 using (strcol(9) eq 'unstable' ? $7 : 1/0):8 with points pt 7 ps 1.3 "
                     "lc rgb '#e00000' title 'proven unstable (disc in Re s > 0)'",
                dir, base);
        if (asym)
            fprintf(out, ", \\\n     %.10g with lines dt 2 lw 1.5 lc rgb '#208020' title 'asymptote of the vanishing "
                         "roots, Re s = %.4g (eq. 13)'",
                    asym->asym, asym->asym);
        fputc('\n', out);
    }
    fputs("set output\n", out);
}
