/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The frontier charts' label placement (bench/chart_labels.c): for points as crowded as E1_cw's
 * frontier chart (two settings within a pixel of each other, rows of neighbours, one in a corner),
 *  - every label is placed clear of every other label and of every point (the boxes recomputed here
 *    from the anchors returned, not taken from the placer), and the placer says so (0 crowded);
 *  - each label's box lies within two label heights of its point and inside the plot area.
 * A placer that ignores the labels already placed, mixes up the y scale's decades, or leaves the
 * plot puts two boxes on top of each other or one out of bounds. */
#include <math.h>
#include <string.h>

#include "../bench/chart_labels.h"
#include "testutil.h"

typedef struct {
    double x0, y0, x1, y1;
} box_t;

static box_t label_box(const chart_frame_t *fr, double lx, double ly, const char *text)
{
    double px = (lx - fr->x0) / (fr->x1 - fr->x0) * fr->width;
    double py = (log10(ly) - fr->ly0) / (fr->ly1 - fr->ly0) * fr->height;
    double w = fr->char_w * (double)strlen(text);
    return (box_t){px, py - fr->char_h / 2, px + w, py + fr->char_h / 2};
}

static int meet(box_t a, box_t b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

int main(void)
{
    fiv_test_t t;
    fiv_test_begin(&t, "test_chart_labels");
    chart_frame_t fr = {-5, 350, -1, 4, 1092, 667, 5.6, 11};
    /* E1_cw's crowded middle: MPSolve's 16- and 32-digit settings side by side, fiv's beside them */
    static const double x[] = {44.1, 44.3, 32.5, 67.5, 47.9, 70.7, 37.0, 20.9, 37.4, 72.9, 2.1, 3.0, 31.2, 290.0};
    static const double y[] = {20.3, 21.4, 15.9, 28.0, 16.9, 13.6, 13.2, 2.03, 5.39, 29.8, 0.64, 0.48, 0.668, 25.0};
    static const char *const text[] = {"mpsolve u 16d", "mpsolve u 32d", "mpsolve s 16d", "mpsolve s 32d",
                                       "fiv modal 32d", "fiv modal 64d", "fiv model 32d", "fiv aberth 16d",
                                       "fiv aberth 32d", "fiv aberth 64d", "gsl companion", "fiv double",
                                       "fiv modal 16d", "fiv fixed 1024b"};
    enum { N = sizeof x / sizeof x[0] };
    double lx[N], ly[N];
    long crowded = chart_place_labels(&fr, x, y, text, N, lx, ly);
    FIV_CHECK(&t, crowded == 0, "%ld of %d labels left crowded", crowded, N);
    long clashes = 0, far = 0, outside = 0;
    for (long i = 0; i < N; i++) {
        box_t b = label_box(&fr, lx[i], ly[i], text[i]);
        for (long j = 0; j < i; j++) clashes += meet(b, label_box(&fr, lx[j], ly[j], text[j]));
        for (long j = 0; j < N; j++) { /* each point as a marker 10 pixels wide */
            double px = (x[j] - fr.x0) / (fr.x1 - fr.x0) * fr.width;
            double py = (log10(y[j]) - fr.ly0) / (fr.ly1 - fr.ly0) * fr.height;
            clashes += meet(b, (box_t){px - 5, py - 5, px + 5, py + 5});
        }
        double px = (x[i] - fr.x0) / (fr.x1 - fr.x0) * fr.width;
        double py = (log10(y[i]) - fr.ly0) / (fr.ly1 - fr.ly0) * fr.height;
        double dx = fmax(0, fmax(b.x0 - px, px - b.x1)), dy = fmax(0, fmax(b.y0 - py, py - b.y1));
        far += hypot(dx, dy) > 2 * fr.char_h + 5;
        outside += b.x0 < 0 || b.x1 > fr.width || b.y0 < 0 || b.y1 > fr.height;
    }
    FIV_CHECK(&t, clashes == 0, "%ld label boxes meet another label or a point", clashes);
    FIV_CHECK(&t, far == 0, "%ld labels further than two label heights from their points", far);
    FIV_CHECK(&t, outside == 0, "%ld labels outside the plot area", outside);
    return fiv_test_end(&t);
}
