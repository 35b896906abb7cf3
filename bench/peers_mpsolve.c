/* SPDX-License-Identifier: GPL-3.0-or-later */
/* MPSolve 3 through its C API: the exact rational coefficients (mps_monomial_poly_set_coefficient_q),
 * goal MPS_OUTPUT_GOAL_APPROXIMATE at the digits asked (output precision in bits), either algorithm,
 * then the multiprecision roots and their inclusion radii (mps_context_get_roots_m). MPSolve's own
 * mpc_t is not GNU MPC's (and libmps exports mpc_* functions of the same names as GNU MPC's): this
 * file is built only into the fivbench-mpsolve helper (mpsolve_main.c), which links no fiv code. MPSolve may print, hang or die on some
 * inputs (issue 3): the runner calls it in a child process with a time and memory limit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

#ifdef BENCH_HAVE_MPSOLVE
#include <mps/mps.h>

const char *bench_mpsolve_version(void)
{
    static char v[32];
    snprintf(v, sizeof v, "%d.%d.%d", MPS_MAJOR_VERSION, MPS_MINOR_VERSION, MPS_PATCH_VERSION);
    return v;
}

int bench_solve_mpsolve(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    long n = p->degree;
    mps_context *ctx = mps_context_new();
    mps_monomial_poly *mp = mps_monomial_poly_new(ctx, n);
    mpq_t zero;
    mpq_init(zero);
    for (long k = 0; k <= n; k++)
        mps_monomial_poly_set_coefficient_q(ctx, mp, k, p->re[k], p->im ? p->im[k] : zero);
    mpq_clear(zero);
    mps_context_select_algorithm(ctx, s->solver == SOLVER_MPS_STANDARD ? MPS_ALGORITHM_STANDARD_MPSOLVE
                                                                       : MPS_ALGORITHM_SECULAR_GA);
    mps_context_set_input_poly(ctx, MPS_POLYNOMIAL(mp));
    mps_context_set_output_goal(ctx, MPS_OUTPUT_GOAL_APPROXIMATE);
    long bits = (long)ceil((double)s->digits * BENCH_LOG2_10);
    mps_context_set_output_prec(ctx, bits);
    mps_mpsolve(ctx);
    if (mps_context_has_errors(ctx)) {
        const char *e = mps_context_error_msg(ctx);
        snprintf(msg, 256, "MPSolve: %s", e ? e : "error");
        mps_context_free(ctx);
        return 4;
    }
    long got = mps_context_get_degree(ctx);
    if (got < 0 || got > n) got = 0;
    mpc_t *roots = NULL;
    rdpe_t *radii = NULL;
    if (got > 0) mps_context_get_roots_m(ctx, &roots, &radii);
    bench_roots_init(out, n, 64);
    snprintf(out->info, sizeof out->info, "data precision up to %ld bits", mps_context_get_data_prec_max(ctx));
    double tol = pow(10.0, -(double)s->digits);
    mpfr_t az, rel;
    mpfr_inits2(64, az, rel, (mpfr_ptr)0);
    for (long i = 0; i < got; i++) {
        long prec = (long)mpf_get_prec(mpc_Re(roots[i]));
        mpfr_set_prec(out->re[i], prec);
        mpfr_set_prec(out->im[i], prec);
        mpfr_set_f(out->re[i], mpc_Re(roots[i]), MPFR_RNDN);
        mpfr_set_f(out->im[i], mpc_Im(roots[i]), MPFR_RNDN);
        double d;
        long e;
        rdpe_get_2dl(&d, &e, radii[i]);
        mpfr_set_d(out->rad[i], d, MPFR_RNDU);
        mpfr_mul_2si(out->rad[i], out->rad[i], e, MPFR_RNDU);
        mps_root_status st = mps_context_get_root_status(ctx, (int)i);
        /* claimed: MPSolve says approximated, and its radius gives the digits asked */
        mpfr_hypot(az, out->re[i], out->im[i], MPFR_RNDD);
        mpfr_div(rel, out->rad[i], az, MPFR_RNDU);
        out->claimed[i] = (st == MPS_ROOT_STATUS_APPROXIMATED || st == MPS_ROOT_STATUS_APPROXIMATED_IN_CLUSTER) &&
                          mpfr_number_p(rel) && mpfr_get_d(rel, MPFR_RNDU) <= tol;
    }
    mpfr_clears(az, rel, (mpfr_ptr)0);
    /* zero roots MPSolve deflated exactly */
    for (long i = got; i < n; i++) {
        mpfr_set_zero(out->rad[i], 1);
        out->claimed[i] = got + mps_context_get_zero_roots(ctx) >= n;
    }
    if (roots) {
        mpc_vclear(roots, got);
        free(roots);
    }
    free(radii);
    mps_context_free(ctx); /* frees the polynomial too */
    return 0;
}

#endif
