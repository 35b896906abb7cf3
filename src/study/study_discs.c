/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Discs of several clouds on one chart (study_parts.h): the superimposed figures of the parts beyond
 * the paper's figures (every single-mode model, the split doublets). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study_parts.h"

static int in_band(double complex z, double lo, double hi)
{
    double f = cimag(z) / FIV_TWO_PI;
    return cimag(z) >= 0 && f >= lo && f <= hi;
}

int study_discs_add(study_discs_t *d, const fiv_cloud_t *c, double lo, double hi)
{
    long add = 0, total = c->points * c->n;
    for (long q = 0; q < total; q++) add += in_band(c->z[q], lo, hi);
    size_t want = (size_t)(d->n + add + 1);
    double complex *z = realloc(d->z, sizeof *z * want);
    if (z) d->z = z;
    double *r = realloc(d->radius, sizeof *r * want);
    if (r) d->radius = r;
    fiv_root_status_t *st = realloc(d->status, sizeof *st * want);
    if (st) d->status = st;
    if (!z || !r || !st) return FIV_ENOMEM;
    for (long q = 0; q < total; q++)
        if (in_band(c->z[q], lo, hi)) d->z[d->n] = c->z[q], d->radius[d->n] = c->radius[q], d->status[d->n++] = c->status[q];
    return FIV_OK;
}

void study_discs_free(study_discs_t *d)
{
    free(d->z), free(d->radius), free(d->status);
    memset(d, 0, sizeof *d);
}

void study_discs_chart(study_t *s, const char *stem, const study_discs_t *global, const study_discs_t *local,
                       double lo, double hi, const char *title, const char *caption, const char *global_name,
                       const char *local_name, long digits)
{
    char gcsv[128], lcsv[128];
    snprintf(gcsv, sizeof gcsv, "%s_global.csv", stem);
    snprintf(lcsv, sizeof lcsv, "%s_local.csv", stem);
    study_write_discs(s, gcsv, global->z, global->radius, global->status, global->n, 1, digits);
    study_write_discs(s, lcsv, local->z, local->radius, local->status, local->n, 1, digits);
    study_pts_t pts[2];
    study_pts_of(&pts[0], global->z, global->n);
    study_pts_of(&pts[1], local->z, local->n);
    study_range_t r;
    study_range(&r, pts, 2, lo, hi, 1);
    study_pts_free(&pts[0]), study_pts_free(&pts[1]);
    plot_t p = {.out = s->out, .name = stem, .title = title, .xlabel = "frequency Im s / 2 pi (Hz)",
                .ylabel = "growth rate Re s (1/s)"};
    const char *unstable = "1:(strcol(5) eq \"unstable\" ? $2 : 1/0)";
    plot_series_t ser[4] = {{gcsv, "1:2", "points pt 6 ps 1.1 lc rgb '#808080'", global_name},
                            {lcsv, "1:2", "points pt 7 ps 0.5 lc rgb '#d02020'", local_name},
                            {gcsv, unstable, "points pt 9 ps 1.2 lc rgb 'black'", "proven unstable (circles)"},
                            {lcsv, unstable, "points pt 8 ps 1.0 lc rgb 'black'", "proven unstable (dots)"}};
    study_figure(s, &p, ser, 4, caption, &r);
}
