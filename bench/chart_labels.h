/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Label placement for the frontier charts (chart_labels.c): each point's label beside it, clear of the
 * other labels and points where a few nearby positions allow. */
#ifndef BENCH_CHART_LABELS_H
#define BENCH_CHART_LABELS_H

/* The plot's geometry: data ranges (y on a log10 scale) and the plot area's size in pixels, with the
 * labels' character size in pixels. */
typedef struct {
    double x0, x1, ly0, ly1; /* x range; log10 of the y range */
    double width, height;    /* the plot area, pixels */
    double char_w, char_h;   /* a label character, pixels */
} chart_frame_t;

/* Places the labels of n points (x[i], y[i] > 0, text[i]) left-aligned and vertically centred on an
 * anchor; lx[i], ly[i] receive the anchors in data coordinates. Returns how many labels still overlap
 * another label or a point (0 when every one found a clear place). */
long chart_place_labels(const chart_frame_t *fr, const double *x, const double *y, const char *const *text, long n,
                        double *lx, double *ly);

#endif
