#include "plot.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

int plot_available(void) { return system("command -v gnuplot >/dev/null 2>&1") == 0; }

int plot_chart(const plot_t *p, const plot_series_t *series, int nseries)
{
    char gp[4096], png[4096], cmd[8300];
    snprintf(gp, sizeof gp, "%s/%s.gp", p->dir, p->name);
    snprintf(png, sizeof png, "%s/%s.png", p->dir, p->name);
    FILE *g = fopen(gp, "w");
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
        fprintf(g, "set terminal %s\nset output '%s/%s.%s'\nplot ", term[t][0], p->dir, p->name, term[t][1]);
        for (int s = 0; s < nseries; s++)
            fprintf(g, "%s'%s' using %s with %s title \"%s\"", s ? ", \\\n     " : "", series[s].csv, series[s].using,
                    series[s].style, series[s].title);
        fputs("\n", g);
    }
    fclose(g);
    snprintf(cmd, sizeof cmd, "gnuplot '%s' >/dev/null 2>&1", gp);
    if (system(cmd) != 0) return 0;
    struct stat st;
    return stat(png, &st) == 0 && st.st_size > 0;
}
