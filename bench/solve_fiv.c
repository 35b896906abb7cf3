/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv's own methods, driven as `fiv roots` drives them (src/cli/cmd_roots.c): one engine
 * (fiv_roots_find) behind an evaluator on expanded coefficients (the exact polynomial as given, or
 * the model expanded again at each precision) or on the modal form. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "fiv/evaluator.h"
#include "fiv/eval_poly.h"
#include "fiv/qpoly.h"
#include "fiv/roots.h"
#include "fiv/sources.h"

int bench_solve_fiv(bench_roots_t *out, const bench_poly_t *p, const bench_setting_t *s, char *msg)
{
    fiv_err_t err;
    fiv_qpoly_t q; /* a view of p's coefficients: never cleared here */
    memset(&q, 0, sizeof q);
    q.degree = p->degree;
    q.re = p->re;
    q.im = p->im;
    q.is_complex = p->is_complex;
    fiv_coef_source_t src;
    fiv_eval_t ev;
    memset(&ev, 0, sizeof ev);
    int rc;
    if ((s->solver == SOLVER_FIV_MODEL || s->solver == SOLVER_FIV_MODAL) && !p->model) {
        snprintf(msg, 256, "needs a model");
        return 2;
    }
    if (s->solver == SOLVER_FIV_MODAL || s->solver == SOLVER_FIV_MODEL) {
        fiv_eval_kind_t kind = s->solver == SOLVER_FIV_MODAL ? FIV_EVAL_MODAL : FIV_EVAL_EXPANDED;
        rc = fiv_eval_model_init(&ev, p->model, (fiv_func_t)p->func, kind, NULL, NULL, &err);
    } else {
        fiv_qpoly_source_init(&src, &q);
        rc = fiv_eval_poly_init(&ev, &src, &err);
    }
    if (rc) goto done;
    fiv_roots_opts_t o;
    fiv_roots_opts_default(&o);
    long claim_digits = s->digits > 0 ? s->digits : 16;
    o.digits = claim_digits;
    if (s->solver == SOLVER_FIV_DOUBLE) o.double_only = 1;
    /* condition numbers (for the accuracy notes) only in the reference, and only on the expansion,
     * where they cost a Horner on magnitudes per root; the modal form would need an expansion of p.
     * The timed settings do not ask for them. */
    o.want_cond = s->want_cond && s->solver == SOLVER_FIV_ABERTH;
    if (s->solver == SOLVER_FIV_FIXED) { /* one stage at the cap: digits beyond reach, cap = bits */
        o.digits = 100000;
        o.max_prec = s->bits;
        o.no_fp_tier = 1;
    }
    fiv_roots_t res;
    rc = fiv_roots_find(&res, &ev, &o, &err);
    if (rc) goto done;
    bench_roots_init(out, res.n, 64);
    long restarted = 0, clustered = 0; /* how the counts were established: issue 15 */
    for (long i = 0; i < res.n; i++) restarted += res.r[i].gon > 0, clustered += res.r[i].status == FIV_ROOT_CLUSTER;
    int k = snprintf(out->info, sizeof out->info, "up to %ld bits; %ld Aberth steps; %d/%ld roots converged in the double stage; %ld fp-certified",
                     (long)res.prec_max, res.iterations, res.double_converged, ev.degree, res.fp_certified);
    /* a cut tail is fine (info is a note): the return value is looked at only so that GCC's
     * -Wformat-truncation, an error in a -DFIV_WERROR bench build, knows the cut is seen */
    if (clustered && k > 0 && (size_t)k < sizeof out->info &&
        snprintf(out->info + k, sizeof out->info - (size_t)k, "; %ld in clusters (counted by the discs' components), %ld placed by a cluster restart",
                 clustered, restarted) < 0)
        out->info[k] = 0;
    for (long i = 0; i < res.n; i++) {
        const fiv_root_t *r = &res.r[i];
        /* fiv double's approximations themselves: a cluster's row holds its disc's centre, which is
         * not what the double iteration computed (its disc is still the cluster's) */
        mpc_srcptr v = s->solver == SOLVER_FIV_DOUBLE ? r->approx : r->z;
        mpfr_set_prec(out->re[i], mpc_get_prec(v));
        mpfr_set_prec(out->im[i], mpc_get_prec(v));
        mpfr_set(out->re[i], mpc_realref(v), MPFR_RNDN);
        mpfr_set(out->im[i], mpc_imagref(v), MPFR_RNDN);
        mpfr_set(out->rad[i], r->radius, MPFR_RNDU);
        out->cond[i] = r->cond;
        out->claimed[i] = r->status != FIV_ROOT_UNCERTIFIED && r->digits >= (double)claim_digits;
        if (s->solver == SOLVER_FIV_FIXED || s->solver == SOLVER_FIV_DOUBLE)
            out->claimed[i] = mpfr_number_p(r->radius) && r->digits >= (double)claim_digits;
    }
    fiv_roots_clear(&res);
done:
    if (rc) snprintf(msg, 256, "%.250s", err.msg);
    fiv_eval_clear(&ev);
    return rc;
}
