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

int main(int argc, char **argv)
{
    int rc;
    cli_handle_interrupts();
    if (argc < 2) {
        fputs("fiv: no command given (expected poly or roots; fiv --help for usage)\n", stderr);
        return EXIT_BAD_INPUT;
    }
    if (!strcmp(argv[1], "poly")) rc = cmd_poly(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "roots")) rc = cmd_roots(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "certify")) rc = cmd_certify(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "perturb")) rc = cmd_perturb(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "reduce")) rc = cmd_reduce(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "locus")) rc = cmd_locus(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "study")) rc = cmd_study(argc - 1, argv + 1);
    else if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        rc = 0;
    } else {
        fprintf(stderr, "fiv: unknown command '%s' (expected poly, roots, certify, perturb, reduce, locus or study)\n", argv[1]);
        rc = EXIT_BAD_INPUT;
    }
    mpfr_free_cache();
    return rc;
}
