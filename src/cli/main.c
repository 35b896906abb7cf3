/* fiv: certified roots of the characteristic polynomials of friction-coupled systems. */
#include <gmp.h>
#include <mpfr.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "interrupt.h"

/* GMP (and MPFR and MPC through it) aborts when an allocation fails; these end the run instead with one
 * line, its temporary folder removed (interrupt.h). The program's, not the library's: a library must
 * not decide how a process ends. */
static void *mp_alloc(size_t n)
{
    void *p = malloc(n);
    if (!p) cli_guard_fail("out of memory", EXIT_BAD_INPUT);
    return p;
}

static void *mp_realloc(void *p, size_t old, size_t n)
{
    (void)old;
    void *q = realloc(p, n);
    if (!q) cli_guard_fail("out of memory", EXIT_BAD_INPUT);
    return q;
}

static void mp_free(void *p, size_t n)
{
    (void)n;
    free(p);
}

static void usage(FILE *out)
{
    fputs("usage: fiv COMMAND [options]\n"
          "  poly    write the characteristic polynomial p_D, p_E1 or p_E2 of a model\n"
          "  roots   all roots, each with a certified inclusion radius\n"
          "  study   the paper's study, figure by figure (Table 1, or --model) as out/report.md with charts\n"
          "  perturb clouds of every root under coefficient noise, parameter variation, table rounding\n"
          "  certify judge another program's roots (--roots FILE): certified discs, correct digits\n"
          "  reduce  automatic mode selection at --freq HZ (local model against global), or --scan LO:HI\n"
          "  locus   root loci as --sweep kn|kt|epsN0|mu=LO:HI[:N] varies, with the limit checks\n"
          "  sweep   a design study: --vary NAME=LO:HI... over --samples N, every sample certified (MPI-ready)\n"
          "Model options: --model FILE --modes LIST --fmin HZ --fmax HZ --mu X --kn X --kt X\n"
          "               --epsN0 X --zeta X --function D|E1|E2\n"
          "See CLI.md (shipped as docs in the README) for every option and output column.\n",
          out);
}

/* An option given twice is refused rather than resolved silently (the last --poly winning over the
 * first would certify the wrong file); only --vary is a list. A value that looks like an option
 * ("--modes --mu") is the subcommand's to refuse. Returns 0, or prints the message and returns 1. */
static int refuse_repeated(int argc, char **argv)
{
    for (int i = 2; i < argc; i++) {
        if (strncmp(argv[i], "--", 2) || !strcmp(argv[i], "--vary")) continue;
        for (int j = 2; j < i; j++)
            if (!strcmp(argv[i], argv[j])) {
                fiv_err_t e;
                fiv_err_set(&e, FIV_EINPUT, "fiv %s: %.60s given twice (give each option once)", argv[1], argv[i]);
                fprintf(stderr, "%s\n", e.msg);
                return 1;
            }
    }
    return 0;
}

static int run(int argc, char **argv)
{
    if (argc < 2) {
        fputs("fiv: no command given (expected poly or roots; fiv --help for usage)\n", stderr);
        return EXIT_BAD_INPUT;
    }
    static const struct { const char *name; int (*run)(int, char **); } commands[] = {
        {"poly", cmd_poly},       {"roots", cmd_roots}, {"certify", cmd_certify}, {"perturb", cmd_perturb},
        {"reduce", cmd_reduce},   {"locus", cmd_locus}, {"study", cmd_study},     {"sweep", cmd_sweep}};
    size_t k, count = sizeof commands / sizeof *commands;
    for (k = 0; k < count && strcmp(argv[1], commands[k].name); k++) continue;
    if (k < count) return refuse_repeated(argc, argv) ? EXIT_BAD_INPUT : commands[k].run(argc - 1, argv + 1);
    fiv_err_t e;
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        cli_out_t out;
        cli_out_open(&out);
        usage(out.f);
        if (!cli_out_commit(&out, &e)) return 0;
        fprintf(stderr, "fiv: %s\n", e.msg);
        return EXIT_BAD_INPUT;
    }
    /* one line whatever argv[1] holds */
    fiv_err_set(&e, FIV_EINPUT, "fiv: unknown command '%.40s' (expected poly, roots, certify, perturb, reduce, locus, study or sweep)",
                argv[1]);
    fprintf(stderr, "%s\n", e.msg);
    return EXIT_BAD_INPUT;
}

int main(int argc, char **argv)
{
    cli_guard_install();
    mp_set_memory_functions(mp_alloc, mp_realloc, mp_free);
    int rc = run(argc, argv);
    cli_guard_cleanup(); /* whatever a failed command left registered: its temporary folder, its lock */
    mpfr_free_cache();
    return rc;
}
