/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv boundary: every value of one parameter at which a root's certified stability changes, each as a
 * bracket of two certified values (boundary.h). */
#include <errno.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fiv/boundary.h"
#include "fiv/params.h"

typedef struct {
    cli_model_opts_t mo;
    const char *vary;
    double tol;
    long digits, threads, scan;
    int conjugates;
} boundary_args_t;

static void defaults(void *p)
{
    boundary_args_t *a = p;
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    a->tol = o.tol;
    a->digits = o.digits;
    a->scan = o.scan;
}

#define A(field) offsetof(boundary_args_t, field)
static const cli_opt_t opts[] = {
    {.name = "vary", .metavar = "PARAM=LO:HI", .kind = CLI_TEXT, .offset = A(vary),
     .domain = "required; PARAM mu, kn, kt, epsN0, zeta or f.MODE; LO < HI, both in its domain",
     .help = "the parameter varied and its range"},
    {.name = "tol", .metavar = "REL", .kind = CLI_REAL, .offset = A(tol), .range = CLI_FRACTION, .def = "1e-06",
     .help = "each bracket's width: hi - lo <= REL min(|lo|, |hi|), REL not 0"},
    {.name = "digits", .metavar = "N", .kind = CLI_INT, .offset = A(digits), .lo = 1, .hi = 1000, .def = "16",
     .help = "digits each root is certified to (twice that where a root is not certified)"},
    {.name = "scan", .metavar = "N", .kind = CLI_INT, .offset = A(scan), .lo = 2, .hi = 100000, .def = "33",
     .help = "values of the initial scan, both ends included (refined where a root may cross)"},
    {.name = "threads", .metavar = "T", .kind = CLI_INT, .offset = A(threads), .lo = 0, .hi = 4096,
     .def = "0 (OpenMP's default)", .help = "threads for the initial scan's solves (this run's only)"},
    {.name = "conjugates", .kind = CLI_FLAG, .offset = A(conjugates),
     .help = "a row for both members of a conjugate pair (default: the member with Im s >= 0)"},
    {0}};

/* The run's summary on stderr, after the output. */
static void summary(const fiv_boundary_t *r, const fiv_model_t *m, const cli_model_opts_t *mo)
{
    char lo[32], hi[32], lo_used[32], hi_used[32]; /* the values as solved, in their shortest decimals */
    fiv_shortest_decimal(lo, r->lo), fiv_shortest_decimal(hi, r->hi);
    fiv_shortest_decimal(lo_used, r->lo_used), fiv_shortest_decimal(hi_used, r->hi_used);
    fprintf(stderr, "fiv boundary: %s = %s..%s, p_%s, tol %g, %ld digits\n", r->param, lo, hi, fiv_func_name(r->f),
            r->tol, r->digits);
    cli_model_describe(stderr, "fiv boundary: ", m, mo);
    fprintf(stderr, "fiv boundary: (the model's %s above is the value the options give; the search varies it over %s..%s)\n",
            r->param, lo, hi);
    if (r->marginal_lo || r->marginal_hi)
        fprintf(stderr,
                "fiv boundary: ends narrowed where a root is marginal (its disc meets the imaginary axis): %ld %s at "
                "%s (searched from %s), %ld at %s (searched to %s); not crossings\n",
                r->marginal_lo, cli_plural(r->marginal_lo, "root", "roots"), lo, lo_used, r->marginal_hi, hi, hi_used);
    else if (r->lo_used != r->lo || r->hi_used != r->hi)
        fprintf(stderr, "fiv boundary: searched %s..%s: the number of roots at an end differs from the rest\n",
                lo_used, hi_used);
    fprintf(stderr,
            "fiv boundary: %ld %s of %ld roots (%ld on the imaginary axis at %s), %ld %s wider than tol, %ld "
            "unresolved %s (a crossing and recrossing within the finest step not excluded), %ld uncertified %s "
            "skipped; %ld certified %s at %ld values; %.2f s\n",
            r->n, cli_plural(r->n, "crossing", "crossings"), r->roots, r->on_axis, lo_used, r->unnarrowed,
            cli_plural(r->unnarrowed, "bracket", "brackets"), r->unresolved, cli_plural(r->unresolved, "step", "steps"),
            r->uncertified, cli_plural(r->uncertified, "value", "values"), r->solves,
            cli_plural(r->solves, "solve", "solves"), r->points, r->seconds);
}

static int run(void *p)
{
    boundary_args_t *a = p;
    fiv_err_t err;
    fiv_vary_t v;
    fiv_model_t m;
    if (!a->vary) {
        fiv_err_set(&err, FIV_EINPUT, "--vary PARAM=LO:HI is required (PARAM mu, kn, kt, epsN0, zeta or f.MODE)");
        goto bad;
    }
    if (fiv_vary_parse(&v, a->vary, &err)) goto bad;
    if (v.lo == v.hi) {
        fiv_err_set(&err, FIV_EINPUT, "--vary: '%.100s': LO = HI (the range has zero width)", a->vary);
        goto bad;
    }
    if (!(a->tol > 0)) {
        fiv_err_set(&err, FIV_EINPUT, "--tol: must be > 0 and < 1, got %g", a->tol);
        goto bad;
    }
    if (cli_model_build(&m, &a->mo, &err)) goto bad;
    fiv_boundary_opts_t o;
    fiv_boundary_opts_default(&o);
    o.tol = a->tol, o.digits = a->digits, o.scan = a->scan, o.threads = (int)a->threads, o.f = a->mo.f;
    o.conjugates = a->conjugates;
    const fiv_param_t *follower = fiv_param_follower(v.name); /* kt follows kn unless --kt fixes it */
    o.tie = follower && !(a->mo.given & (1u << (follower - fiv_param_table)));
    cli_progress_t pg;
    cli_progress_start(&pg, "fiv boundary", "scanning and bisecting");
    fiv_boundary_t r;
    int rc = fiv_boundary_find(&r, &m, v.name, v.lo, v.hi, &o, &err);
    cli_progress_stop(&pg);
    if (rc) {
        fiv_model_clear(&m);
        goto bad;
    }
    cli_out_t out;
    cli_out_open(&out);
    if (fiv_boundary_write_csv(out.f, &r)) out.error = EIO;
    if (cli_out_commit(&out, &err)) {
        fiv_boundary_clear(&r);
        fiv_model_clear(&m);
        goto bad;
    }
    summary(&r, &m, &a->mo);
    int status = r.unresolved || r.unnarrowed ? EXIT_UNCERTIFIED : EXIT_CERTIFIED;
    fiv_boundary_clear(&r);
    fiv_model_clear(&m);
    return status;
bad:
    fprintf(stderr, "fiv boundary: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

const cli_command_t cli_cmd_boundary = {
    .name = "boundary",
    .summary = "every value of --vary PARAM=LO:HI at which a root's certified stability changes, as brackets",
    .usage = "[model options] --vary PARAM=LO:HI [--tol REL] [--digits N] [options]",
    .about = "Finds every value of one parameter in [LO, HI] at which a root's certified stability changes (the "
             "critical friction coefficient, the damping a design needs): an adaptive scan, refined where a root's "
             "growth may reach zero between two values, then bisection of certified verdicts. Each answer is a "
             "bracket [lo, hi]: at lo and at hi every root is certified, the root's verdicts differ, and hi - lo <= "
             "REL min(|lo|, |hi|). A root marginal at LO or HI (its disc meets the imaginary axis, or it is proven on "
             "it, as every root of an undamped model at zeta = 0) that is no longer marginal REL max(|LO|, |HI|) from it is "
             "narrowed (the end moves inward), not reported as a crossing; a root proven on the axis is marginal, so "
             "the onset of flutter in an undamped model reads marginal,unstable.\n"
             "CSV on standard output: param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi, one row per "
             "root that crosses (of a conjugate pair the member with Im s >= 0), sorted by lo. lo and hi are the "
             "shortest decimals of the values solved (the solve used exactly those decimals; for f.MODE the "
             "frequency is the double product); freq_hz is within one unit of its last digit; each growth is a "
             "certified bound rounded toward zero (an unstable root grows, a stable one decays, at least as fast as "
             "printed). A summary on standard error: crossings, solves, wall time, and what could not be resolved "
             "(exit status 1 then).",
    .opts = opts,
    .model = 1,
    .args_size = sizeof(boundary_args_t),
    .defaults = defaults,
    .run = run,
};
