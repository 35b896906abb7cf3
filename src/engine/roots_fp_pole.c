/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The floating-point tier's bound at a point its double-double evaluation cannot take (issue 29).
 *
 * A root next to an uncoupled pole (a pin mode of rank one but for the table's last digits: E1 keeps a
 * double pole there whose residue is a tiny fraction of the others', and one root sits within 1e-40 of
 * the pole) has a double-double centre at which the modal form's den_j ball holds 0: eval_dd returns -1.
 * That root's disc was then infinite, and an infinite disc joins every disc into one component: no root
 * was isolated and the whole tier went to MPFR (the dense family's degree 513 at 320 bits, every root).
 * Here the bound at that same double-double point comes from the evaluator's MPFR form instead, which
 * resolves den_j; the disc is as rigorous as any other (ub >= |p(z)| from a rigorous evaluation at the
 * exact point), and the other roots' discs are judged as they stand. The root itself is not refined in
 * double-double: if its disc is not good enough it goes to MPFR as before. */
#include "roots_state.h"
#include "xd.h"

/* bits for such an evaluation: the point holds 106 bits, and den_j at it must be resolved after the
 * cancellation z - s_j of up to those 106 bits */
#define FP_POLE_PREC 320

int fiv_fp_bound_by_mp(const fiv_eval_t *ev, const fiv_ddc_t *z, fiv_xd_t *ub)
{
    if (!ev->prepare || !ev->eval_mp) return -1;
    fiv_err_t err;
    if (ev->prepare(ev->ctx, FP_POLE_PREC, &err)) return -1;
    mpc_t x, p, dp;
    mpfr_t e, a;
    mpc_init2(x, FP_POLE_PREC);
    mpc_init2(p, FP_POLE_PREC);
    mpc_init2(dp, FP_POLE_PREC);
    mpfr_inits2(64, e, a, (mpfr_ptr)0);
    /* the point exactly (a hi + lo whose gap passes the bits is not taken: -1) */
    int inexact = mpfr_set_d(mpc_realref(x), z->re.hi, MPFR_RNDN) || mpfr_add_d(mpc_realref(x), mpc_realref(x), z->re.lo, MPFR_RNDN) ||
                  mpfr_set_d(mpc_imagref(x), z->im.hi, MPFR_RNDN) || mpfr_add_d(mpc_imagref(x), mpc_imagref(x), z->im.lo, MPFR_RNDN);
    int rc = inexact || ev->eval_mp(ev->ctx, x, p, dp, e) ? -1 : 0;
    if (!rc) {
        fiv_abs_bound64(a, p, 1);
        mpfr_add(a, a, e, MPFR_RNDU);
        *ub = fiv_xd_from_mpfr(a, 1);
        if (!fiv_xd_is_finite(*ub)) rc = -1;
    }
    mpc_clear(x);
    mpc_clear(p);
    mpc_clear(dp);
    mpfr_clears(e, a, (mpfr_ptr)0);
    return rc;
}
