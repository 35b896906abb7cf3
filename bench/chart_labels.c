/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Label placement for the frontier charts (chart_labels.h). Greedy, in the order of the points: each
 * label tries a few positions around its point (right, above or below it first, then left, then
 * further out) and takes the first clear of the points and of the labels already placed, else the
 * one with the least overlap. Boxes are measured in the plot's pixels, from the frame's ranges and
 * an estimate of the font's character size: a chart of a dozen points needs no more. */
#include "chart_labels.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    double x0, y0, x1, y1;
} box_t;

static double overlap(box_t a, box_t b)
{
    double w = fmin(a.x1, b.x1) - fmax(a.x0, b.x0), h = fmin(a.y1, b.y1) - fmax(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

/* A point in pixels (y up). */
static void to_px(const chart_frame_t *fr, double x, double y, double *px, double *py)
{
    *px = (x - fr->x0) / (fr->x1 - fr->x0) * fr->width;
    *py = (log10(y) - fr->ly0) / (fr->ly1 - fr->ly0) * fr->height;
}

#define POINT_HALF 5.0 /* a marker's half width, pixels */

long chart_place_labels(const chart_frame_t *fr, const double *x, const double *y, const char *const *text, long n,
                        double *lx, double *ly)
{
    box_t *placed = malloc(sizeof(box_t) * (size_t)(n > 0 ? n : 1));
    box_t *pts = malloc(sizeof(box_t) * (size_t)(n > 0 ? n : 1));
    if (!placed || !pts) {
        free(placed), free(pts);
        return n;
    }
    for (long i = 0; i < n; i++) {
        double px, py;
        to_px(fr, x[i], y[i], &px, &py);
        pts[i] = (box_t){px - POINT_HALF, py - POINT_HALF, px + POINT_HALF, py + POINT_HALF};
    }
    long crowded = 0;
    for (long i = 0; i < n; i++) {
        double px = (pts[i].x0 + pts[i].x1) / 2, py = (pts[i].y0 + pts[i].y1) / 2;
        double w = fr->char_w * (double)strlen(text[i]), h = fr->char_h, g = POINT_HALF + 2;
        /* anchor offsets (left end, vertical middle of the text) */
        const double cand[][2] = {{g, g}, {g, -g}, {g, 0}, {-g - w, g}, {-g - w, -g}, {-w / 2, g + h / 2},
                                  {-w / 2, -g - h / 2}, {g, g + h}, {g, -g - h}, {-g - w, g + h}, {-g - w, -g - h},
                                  {g, g + 2 * h}, {g, -g - 2 * h}};
        const int ncand = (int)(sizeof cand / sizeof cand[0]);
        double best_cost = INFINITY;
        box_t best = {0, 0, 0, 0};
        for (int c = 0; c < ncand && best_cost > 0; c++) {
            box_t b = {px + cand[c][0], py + cand[c][1] - h / 2, px + cand[c][0] + w, py + cand[c][1] + h / 2};
            double cost = 0;
            for (long j = 0; j < i; j++) cost += overlap(b, placed[j]);
            for (long j = 0; j < n; j++) cost += overlap(b, pts[j]);
            /* inside the plot area, or as good as overlapping */
            if (b.x0 < 0 || b.x1 > fr->width || b.y0 < 0 || b.y1 > fr->height) cost += w * h;
            if (cost < best_cost) best_cost = cost, best = b;
        }
        placed[i] = best;
        crowded += best_cost > 0;
        lx[i] = fr->x0 + best.x0 / fr->width * (fr->x1 - fr->x0);
        ly[i] = pow(10, fr->ly0 + (best.y0 + best.y1) / 2 / fr->height * (fr->ly1 - fr->ly0));
    }
    free(placed), free(pts);
    return crowded;
}
