/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MPSolve as fivbench sees it: a helper program beside it (mpsolve_main.c), present when MPSolve was
 * found at configure time. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "runner.h"

const char *bench_mpsolve_helper(void)
{
    static char path[PATH_MAX + 32];
    if (!path[0]) {
        ssize_t n = readlink("/proc/self/exe", path, PATH_MAX);
        if (n < 0) n = 0;
        path[n] = 0;
        char *slash = strrchr(path, '/');
        if (slash) slash[1] = 0;
        else path[0] = 0;
        strcat(path, "fivbench-mpsolve");
    }
    return path;
}

int bench_mpsolve_available(const char **why)
{
#ifdef BENCH_HAVE_MPSOLVE
    if (access(bench_mpsolve_helper(), X_OK) == 0) {
        *why = "";
        return 1;
    }
    *why = "MPSolve: helper fivbench-mpsolve not built beside fivbench: skipped";
    return 0;
#else
    *why = "MPSolve not found at configure time (Debian package libmps-dev): skipped";
    return 0;
#endif
}

const char *bench_mpsolve_version(void)
{
    static char v[64];
    if (v[0]) return v;
    snprintf(v, sizeof v, "not linked");
    const char *why;
    if (!bench_mpsolve_available(&why)) return v;
    char cmd[PATH_MAX + 64];
    snprintf(cmd, sizeof cmd, "'%s' --version", bench_mpsolve_helper());
    FILE *f = popen(cmd, "r");
    if (f) {
        if (fgets(v, sizeof v, f)) v[strcspn(v, "\n")] = 0;
        pclose(f);
    }
    return v;
}
