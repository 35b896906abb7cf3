/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv: certified roots of the characteristic polynomials of friction-coupled systems. The subcommands
 * and their options are tables (optable.h); this reads argv[1], then the subcommand's options into its
 * arguments, and runs it. */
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

const cli_command_t *const cli_commands[] = {&cli_cmd_poly,   &cli_cmd_roots, &cli_cmd_certify, &cli_cmd_perturb,
                                             &cli_cmd_reduce, &cli_cmd_locus, &cli_cmd_boundary, &cli_cmd_study,
                                             &cli_cmd_sweep};
const size_t cli_command_count = sizeof cli_commands / sizeof *cli_commands;

const cli_command_t *cli_command_find(const char *name)
{
    for (size_t k = 0; k < cli_command_count; k++)
        if (!strcmp(cli_commands[k]->name, name)) return cli_commands[k];
    return NULL;
}

/* Help or version text written through the checked standard output: exit 0, or 2 when it could not be
 * written. */
static int print(void (*text)(FILE *), const cli_command_t *c)
{
    cli_out_t out;
    fiv_err_t e;
    cli_out_open(&out);
    if (c) cli_help_command(out.f, c);
    else text(out.f);
    if (!cli_out_commit(&out, &e)) return EXIT_CERTIFIED;
    fprintf(stderr, "fiv: %s\n", e.msg);
    return EXIT_BAD_INPUT;
}

static int run_command(const cli_command_t *c, int argc, char **argv)
{
    if (c->run_argv) return c->run_argv(argc, argv); /* it reads its options itself */
    void *args = calloc(1, c->args_size); /* zero: every option not given, then the defaults */
    if (!args) cli_guard_fail("out of memory", EXIT_BAD_INPUT);
    if (c->model) cli_model_opts_default(args);
    if (c->defaults) c->defaults(args);
    fiv_err_t e;
    int rc = cli_parse(c, argc, argv, args, &e);
    if (rc == CLI_PARSE_HELP) rc = print(NULL, c);
    else if (rc) {
        fprintf(stderr, "fiv %s: %s\n", c->name, e.msg);
        rc = EXIT_BAD_INPUT;
    } else rc = c->run(args);
    free(args);
    return rc;
}

static int run(int argc, char **argv)
{
    fiv_err_t e;
    if (argc < 2) {
        fputs("fiv: no command given (fiv --help lists the commands:", stderr);
        for (size_t k = 0; k < cli_command_count; k++) fprintf(stderr, "%s %s", k ? "," : "", cli_commands[k]->name);
        fputs(")\n", stderr);
        return EXIT_BAD_INPUT;
    }
    const char *a = argv[1];
    const cli_command_t *c = cli_command_find(a);
    if (c) return run_command(c, argc - 1, argv + 1);
    if (!strcmp(a, "--help") || !strcmp(a, "-h") || !strcmp(a, "help")) {
        if (argc > 2 && (c = cli_command_find(argv[2]))) return print(NULL, c); /* fiv help roots */
        return print(cli_help_program, NULL);
    }
    if (!strcmp(a, "--help-all")) return print(cli_help_all, NULL);
    if (!strcmp(a, "--version")) return print(cli_version, NULL);
    /* one line whatever argv[1] holds */
    if (!strncmp(a, "--", 2))
        fiv_err_set(&e, FIV_EINPUT, "fiv: %.40s: unknown option (fiv --help lists the commands and options)", a);
    else fiv_err_set(&e, FIV_EINPUT, "fiv: unknown command '%.40s' (fiv --help lists the commands)", a);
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
