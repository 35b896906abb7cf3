#include "plot.h"

#include <stdio.h>
#include <sys/stat.h>

#include "cli_files.h"

int plot_available(void) { return cli_on_path("gnuplot"); }

int plot_chart(const plot_t *p, const plot_series_t *series, int nseries)
{
    char gp[512], png[4096];
    snprintf(gp, sizeof gp, "%s.gp", p->name);
    FILE *g = cli_outdir_open(p->out, gp);
    if (!g) return 0;
    fprintf(g, "set datafile separator ','\nset key outside top center horizontal\nset grid\n");
    fprintf(g, "set title \"%s\"\nset xlabel \"%s\"\nset ylabel \"%s\"\n", p->title, p->xlabel, p->ylabel);
    if (p->xrange) fprintf(g, "set xrange %s\n", p->xrange);
    if (p->yrange) fprintf(g, "set yrange %s\n", p->yrange);
    for (int k = 0; k < p->nvlines; k++)
        fprintf(g, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lc rgb '#808080'\n", p->vlines[k],
                p->vlines[k]);
    if (p->extra) fprintf(g, "%s\n", p->extra);
    const char *term[2][2] = {{"pngcairo size 1100,700", "png"}, {"svg size 1100,700", "svg"}};
    for (int t = 0; t < 2; t++) {
        fprintf(g, "set terminal %s\nset output '%s.%s'\nplot ", term[t][0], p->name, term[t][1]);
        for (int s = 0; s < nseries; s++)
            fprintf(g, "%s'%s' using %s with %s title \"%s\"", s ? ", \\\n     " : "", series[s].csv, series[s].using,
                    series[s].style, series[s].title);
        fputs("\n", g);
    }
    if (fclose(g) || !cli_gnuplot(p->out, gp, "fiv study")) return 0;
    snprintf(png, sizeof png, "%s.png", p->name);
    char path[4096];
    struct stat st;
    return cli_outdir_path(path, sizeof path, p->out, png) == 0 && stat(path, &st) == 0 && st.st_size > 0;
}
