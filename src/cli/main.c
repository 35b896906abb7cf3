/* fiv: certified roots of the characteristic polynomials of friction-coupled systems. */
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void usage(FILE *out)
{
    fputs("usage: fiv COMMAND [options]\n"
          "  poly    write the characteristic polynomial p_D, p_E1 or p_E2 of a model\n"
          "  roots   all roots, each with a certified inclusion radius\n"
          "  study   the paper's whole analysis of Table 1 as out/report.md with charts\n"
          "  perturb clouds of every root under coefficient noise, parameter variation, table rounding\n"
          "  certify judge another program's roots (--roots FILE): certified discs, correct digits\n"
          "  reduce  automatic mode selection at --freq HZ (local model against global), or --scan LO:HI\n"
          "  locus   root loci as --sweep kn|kt|epsN0|mu=LO:HI[:N] varies, with the limit checks\n"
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

int main(int argc, char **argv)
{
    int rc;
    cli_handle_interrupts();
    if (argc < 2) {
        fputs("fiv: no command given (expected poly or roots; fiv --help for usage)\n", stderr);
        return EXIT_BAD_INPUT;
    }
    static const struct { const char *name; int (*run)(int, char **); } commands[] = {
        {"poly", cmd_poly},       {"roots", cmd_roots}, {"certify", cmd_certify}, {"perturb", cmd_perturb},
        {"reduce", cmd_reduce},   {"locus", cmd_locus}, {"study", cmd_study}};
    size_t k, count = sizeof commands / sizeof *commands;
    for (k = 0; k < count && strcmp(argv[1], commands[k].name); k++) continue;
    if (k < count) rc = refuse_repeated(argc, argv) ? EXIT_BAD_INPUT : commands[k].run(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        rc = 0;
    } else {
        fiv_err_t e; /* one line whatever argv[1] holds */
        fiv_err_set(&e, FIV_EINPUT, "fiv: unknown command '%.40s' (expected poly, roots, certify, perturb, reduce, locus or study)",
                    argv[1]);
        fprintf(stderr, "%s\n", e.msg);
        rc = EXIT_BAD_INPUT;
    }
    mpfr_free_cache();
    return rc;
}
