/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV and chart writers for the mode selection (reduce.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fiv/decimal.h"
#include "fiv/reduce.h"

static void put_sig(FILE *out, double s)
{
    if (isinf(s)) fputs("inf", out); /* on the mode's own frequency */
    else fprintf(out, "%.6e", s);
}

void fiv_selection_write_ranking(FILE *out, const fiv_selection_t *s, const fiv_model_t *m)
{
    fputs("sample,sample_hz,rank,mode,mode_freq_hz,significance\n", out);
    for (long k = 0; k < s->samples; k++)
        for (long r = 0; r < s->top; r++) {
            long j = s->rank[k * s->top + r];
            fprintf(out, "%ld,%.10g,%ld,%s,%.10g,", k, s->sample_hz[k], r + 1, m->table.modes[j].name,
                    m->table.modes[j].f_hz.d);
            put_sig(out, s->sig[k * s->n_modes + j]);
            fputc('\n', out);
        }
}

void fiv_selection_write_modes(FILE *out, const fiv_selection_t *s, const fiv_model_t *m)
{
    fputs("mode,mode_freq_hz,selected,times_in_top,max_significance,significance_at_freq\n", out);
    for (long j = 0; j < s->n_modes; j++) {
        long times = 0;
        double mx = 0;
        for (long k = 0; k < s->samples; k++) {
            for (long r = 0; r < s->top; r++) times += s->rank[k * s->top + r] == j;
            mx = fmax(mx, s->sig[k * s->n_modes + j]);
        }
        fprintf(out, "%s,%.10g,%s,%ld,", m->table.modes[j].name, m->table.modes[j].f_hz.d,
                s->selected[j] ? "yes" : "no", times);
        put_sig(out, mx);
        fputc(',', out);
        put_sig(out, fiv_significance(&m->table.modes[j], s->mu, s->f_hz, s->measure));
        fputc('\n', out);
    }
}

/* The rows of model a's roots in the band, by frequency, then growth. */
static int compare_rows(FILE *out, const char *what, const fiv_compare_t *c, const fiv_rootset_t *a,
                        const fiv_rootset_t *b, const long *near)
{
    long *ord = malloc(sizeof *ord * (size_t)(a->n > 0 ? a->n : 1));
    if (!ord || fiv_order_by_frequency(ord, a->z, a->n)) {
        free(ord);
        return FIV_ENOMEM;
    }
    int rc = FIV_OK;
    for (long q = 0; q < a->n && !rc; q++) {
        long i = ord[q];
        double complex z = a->z[i];
        if (!fiv_compare_in_band(c, z)) continue;
        fiv_decimal_disc_t d, e;
        fiv_root_status_t st, st_e;
        long j = near[i];
        int have_e = 0;
        rc = fiv_decimal_row_d(&d, &st, z, a->radius[i], a->status[i], c->digits);
        if (!rc && j >= 0) {
            rc = fiv_decimal_row_d(&e, &st_e, b->z[j], b->radius[j], b->status[j], c->digits);
            have_e = 1;
        }
        if (!rc) {
            fprintf(out, "%s,%s,%s,%s,%s,%s,%s", what, d.re, d.im, d.freq, d.re, d.radius, fiv_root_status_name(st));
            if (j < 0) {
                fprintf(out, ",,,,,,,,none,%s,,%s,\n", fiv_stability_name(d.stability), d.freq_radius);
            } else {
                double dist = cabs(z - b->z[j]);
                int same = fiv_stability_same(d.stability, e.stability);
                fprintf(out, ",%s,%s,%s,%s,%s,%.6e,%.3e,%s,%s,%s,%s,%s\n", e.re, e.im, e.freq, e.re, e.radius, dist,
                        dist / cabs(z), same > 0 ? "yes" : same == 0 ? "no" : "unknown",
                        fiv_stability_name(d.stability), fiv_stability_name(e.stability), d.freq_radius,
                        e.freq_radius);
            }
        }
        fiv_decimal_disc_clear(&d);
        if (have_e) fiv_decimal_disc_clear(&e);
    }
    free(ord);
    return rc;
}

int fiv_compare_write(FILE *out, const fiv_compare_t *c)
{
    fputs("model,re,im,freq_hz,growth,radius,status,nearest_re,nearest_im,nearest_freq_hz,nearest_growth,"
          "nearest_radius,distance,rel_distance,same_stability,stability,nearest_stability,freq_radius,"
          "nearest_freq_radius\n",
          out);
    int rc = compare_rows(out, "local", c, &c->local, &c->global, c->local_nearest);
    return rc ? rc : compare_rows(out, "global", c, &c->global, &c->local, c->global_nearest);
}

void fiv_scan_write_csv(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m)
{
    fputs("freq_hz,n_selected,selected\n", out);
    for (long k = 0; k < sc->n_freq; k++) {
        const unsigned char *sel = sc->selected + k * sc->n_modes;
        long count = 0;
        for (long j = 0; j < sc->n_modes; j++) count += sel[j];
        fprintf(out, "%.10g,%ld,", sc->f_hz[k], count);
        int first = 1;
        for (long j = 0; j < sc->n_modes; j++)
            if (sel[j]) {
                fprintf(out, "%s%s", first ? "" : ";", m->table.modes[j].name);
                first = 0;
            }
        fputc('\n', out);
    }
}

void fiv_scan_write_marks(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m)
{
    fputs("freq_hz,mode_index,mode,mode_freq_hz\n", out);
    for (long k = 0; k < sc->n_freq; k++)
        for (long j = 0; j < sc->n_modes; j++)
            if (sc->selected[k * sc->n_modes + j])
                fprintf(out, "%.10g,%ld,%s,%.10g\n", sc->f_hz[k], j, m->table.modes[j].name,
                        m->table.modes[j].f_hz.d);
}

void fiv_scan_write_gnuplot(FILE *out, const fiv_scan_t *sc, const fiv_model_t *m, const char *dir,
                            const char *base, const char *title)
{
    long n = sc->n_modes;
    double lo = sc->f_hz[0], hi = sc->f_hz[sc->n_freq - 1];
    double pad = 0.01 * (hi - lo);
    fprintf(out, "set datafile separator ','\nset key outside top center horizontal\n"
                 "set xlabel 'frequency of interest (Hz)'\nset ylabel 'mode'\n"
                 "set grid xtics\nset xrange [%.6g:%.6g]\nset yrange [-0.7:%ld.7]\n",
            lo - pad, hi + pad, n - 1);
    fputs("set ytics (", out);
    for (long j = 0; j < n; j++)
        fprintf(out, "%s'%s (%.0f Hz)' %ld", j ? ", " : "", m->table.modes[j].name, m->table.modes[j].f_hz.d, j);
    fputs(")\n", out);
    /* one horizontal guide per mode, so a row without marks still reads as a row */
    for (long j = 0; j < n; j++)
        fprintf(out, "set arrow from graph 0, first %ld to graph 1, first %ld nohead lc rgb '#dddddd' lw 1 back\n", j, j);
    /* the data file of the mode frequencies is inline: one point per mode */
    fputs("$modes << EOD\n", out);
    for (long j = 0; j < n; j++) fprintf(out, "%.10g,%ld\n", m->table.modes[j].f_hz.d, j);
    fputs("EOD\n", out);
    const char *terms[2][2] = {{"pngcairo size 1100,650 font ',10'", "png"}, {"svg size 1100,650", "svg"}};
    for (int t = 0; t < 2; t++) {
        fprintf(out, "set terminal %s\nset output '%s/%s.%s'\nset title \"%s\" noenhanced\n", terms[t][0], dir, base,
                terms[t][1], title);
        fprintf(out,
                "plot '%s/%s_marks.csv' skip 1 using 1:2 with points pt 5 ps 0.45 lc rgb '#2050b0' title 'selected', \\\n"
                "     $modes using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb '#c03020' title \"mode's own frequency\"\n",
                dir, base);
    }
    fputs("set output\n", out);
}
