/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "plot.h"

#include <stdio.h>
#include <sys/stat.h>

#include "cli_files.h"

int plot_available(void) { return cli_on_path("gnuplot"); }

int plot_chart(const plot_t *p, const plot_series_t *series, int nseries)
{
    return plot_chart_panels(p, series, nseries, NULL);
}

int plot_chart_panels(const plot_t *p, const plot_series_t *series, int nseries, const char *zoom_yrange)
{
    char gp[512], png[4096];
    snprintf(gp, sizeof gp, "%s.gp", p->name);
    FILE *g = cli_outdir_open(p->out, gp);
    if (!g) return 0;
    /* noenhanced: names such as p_E1 print as written, not as subscripts */
    fprintf(g, "set datafile separator ','\nset key outside top center horizontal\nset grid\n");
    if (zoom_yrange) fprintf(g, "set key font \",9\"\n");
    fprintf(g, "set title \"%s\"\nset xlabel \"%s\"\nset ylabel \"%s\"\n", p->title, p->xlabel, p->ylabel);
    if (p->xrange) fprintf(g, "set xrange %s\n", p->xrange);
    if (p->yrange) fprintf(g, "set yrange %s\n", p->yrange);
    for (int k = 0; k < p->nvlines; k++)
        fprintf(g, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lc rgb '#808080'\n", p->vlines[k],
                p->vlines[k]);
    if (p->extra) fprintf(g, "%s\n", p->extra);
    int height = zoom_yrange ? 1050 : 700; /* two panels get the height of one and a half */
    char png_term[64], svg_term[64];
    snprintf(png_term, sizeof png_term, "pngcairo noenhanced size 1100,%d", height);
    snprintf(svg_term, sizeof svg_term, "svg noenhanced size 1100,%d", height);
    const char *term[2][2] = {{png_term, "png"}, {svg_term, "svg"}};
    for (int t = 0; t < 2; t++) {
        fprintf(g, "set terminal %s\nset output '%s.%s'\n", term[t][0], p->name, term[t][1]);
        if (zoom_yrange) fprintf(g, "set multiplot layout 2,1\n");
        for (int panel = 0; panel < (zoom_yrange ? 2 : 1); panel++) {
            if (panel) /* the zoom: same data, the bulk's growth range, the key once */
                fprintf(g, "set title \"detail: growth %s 1/s\"\nset yrange %s\nunset key\n", zoom_yrange, zoom_yrange);
            fputs("plot ", g);
            for (int s = 0; s < nseries; s++)
                fprintf(g, "%s'%s' using %s with %s title \"%s\"", s ? ", \\\n     " : "", series[s].csv,
                        series[s].using, series[s].style, series[s].title);
            fputs("\n", g);
        }
        if (zoom_yrange)
            fprintf(g, "unset multiplot\nset title \"%s\"\nset key outside top center horizontal\n%s%s%s\n", p->title,
                    p->yrange ? "set yrange " : "", p->yrange ? p->yrange : "", p->yrange ? "" : "set autoscale y");
    }
    if (fclose(g) || !cli_gnuplot(p->out, gp, "fiv study")) return 0;
    snprintf(png, sizeof png, "%s.png", p->name);
    char path[4096];
    struct stat st;
    return cli_outdir_path(path, sizeof path, p->out, png) == 0 && stat(path, &st) == 0 && st.st_size > 0;
}
