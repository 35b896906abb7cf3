/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Charts by gnuplot from CSV files the program wrote: one call, one chart, PNG and SVG. */
#ifndef FIV_CLI_PLOT_H
#define FIV_CLI_PLOT_H

#include "cli_outdir.h"

typedef struct {
    const char *csv;     /* data file in the folder (comma separated, with a header line) */
    const char *using;   /* gnuplot "using" clause, e.g. "1:2" or "($4>0?$4:1/0):5" */
    const char *style;   /* e.g. "points pt 7 ps 0.5 lc rgb '#d02020'" */
    const char *title;
} plot_series_t;

typedef struct {
    cli_outdir_t *out;   /* output folder */
    const char *name;    /* file stem: NAME.png, NAME.svg, NAME.gp */
    const char *title;
    const char *xlabel, *ylabel;
    const char *xrange, *yrange; /* "[0:5000]" or NULL for automatic */
    double vlines[4];    /* vertical dashed lines (band of validity), NaN-terminated or nvlines */
    int nvlines;
    const char *extra;   /* further gnuplot commands, or NULL */
} plot_t;

/* Writes NAME.gp (its paths relative to the folder) and runs gnuplot there for NAME.png and NAME.svg.
 * Returns 1 when the PNG exists afterwards. */
int plot_chart(const plot_t *p, const plot_series_t *series, int nseries);
/* The same with a second panel under the first, over the y range zoom_yrange ("[-500:300]"; NULL: one
 * panel), for data whose outliers would flatten the rest. */
int plot_chart_panels(const plot_t *p, const plot_series_t *series, int nseries, const char *zoom_yrange);

/* 1 when gnuplot can be run. */
int plot_available(void);

#endif
