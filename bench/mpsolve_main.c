/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fivbench-mpsolve: the MPSolve side of fivbench, a program of its own because libmps exports its own
 * mpc_init2, mpc_clear, ... which collide with GNU MPC's in one process. fivbench's runner forks,
 * sets the limits and execs it:
 *   fivbench-mpsolve FD SOLVER DIGITS BUDGET TIMEOUT MIN_REPS MAX_REPS LONG_BUDGET < polynomial (polytext.c)
 * and reads the run's results from FD (runner_child.c's protocol). --version prints MPSolve's version. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "runner.h"

const char *bench_mpsolve_helper(void) { return "fivbench-mpsolve"; }

int main(int argc, char **argv)
{
    if (argc == 2 && !strcmp(argv[1], "--version")) {
        puts(bench_mpsolve_version());
        return 0;
    }
    if (argc != 9) {
        fprintf(stderr, "usage: fivbench-mpsolve FD SOLVER DIGITS BUDGET TIMEOUT MIN_REPS MAX_REPS LONG_BUDGET < POLY\n");
        return 2;
    }
    int fd = atoi(argv[1]);
    bench_setting_t s;
    memset(&s, 0, sizeof s);
    s.solver = (bench_solver_t)atoi(argv[2]);
    s.digits = atol(argv[3]);
    s.family = "mpsolve";
    bench_run_opts_t o = {atof(argv[4]), atof(argv[5]), atoi(argv[6]), atoi(argv[7]), 0, atof(argv[8])};
    bench_poly_t p;
    if (bench_poly_read(&p, stdin)) {
        FILE *w = fdopen(fd, "w");
        fprintf(w, "E fivbench-mpsolve: cannot read the polynomial\n");
        fclose(w);
        return 0;
    }
    bench_child_loop(fd, bench_solve_mpsolve, &p, &s, &o);
}
