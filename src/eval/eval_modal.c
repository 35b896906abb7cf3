/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator on the modal form (eval_modal.h): p = F Pf from the modal sums (modal_sums.h), in
 * plain double for the double stage, in double-double balls for the floating-point certified tier and
 * in MPC balls for the multiprecision stages, every ball built around the model's exact decimal
 * numbers. Start points come from the poles; the leading coefficient from its closed form in balls.
 * Nothing is expanded unless asked: the coefficient magnitudes for condition numbers, and the
 * faithful expansion for a point on a pole (where the sums cannot be evaluated), are made on first use. */
#include "fiv/eval_modal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ddball.h"
#include "fiv/charpoly.h"
#include "fiv/constants.h"
#include "fiv/eval_poly.h"
#include "fiv/sources.h"
#include "modal_internal.h"
#include "pole_gaps.h"
#include "xd.h"

typedef struct {
    const fiv_model_t *m;
    fiv_func_t f;
    fiv_modal_shape_t sh;
    long *known_mode;        /* known root i: the mode whose den gives it */
    fiv_modal_pd_t pd;
    fiv_modal_pdd_t pdd;
    fiv_modal_pmp_t pmp;     /* at the prepared precision (prec 0: none yet) */
    fiv_modal_work_mp_t w;
    fiv_cball_t s, pb, t;
    mpfr_prec_t prec;
    mpfr_t lead_lo;
    /* made on first use: the model with the known factors left out, whose expansion is F Pf itself */
    fiv_model_t reduced;
    int have_reduced;
    double *log2c;           /* log2 |c_k| of F Pf (condition numbers) */
    fiv_model_source_t ms;
    fiv_coef_source_t src;
    fiv_eval_t fb;           /* Horner on the faithful expansion, for points on a pole */
    int have_fb;
    mpfr_prec_t fb_prec;
    long fallbacks;
} modal_t;

/* ---- double stage ---- */

static int newton_d(void *ctx, double complex z, double complex *ratio, int *at_noise)
{
    modal_t *em = ctx;
    fiv_modal_out_d_t o;
    fiv_dc_t s = {creal(z), cimag(z)};
    if (!fiv_modal_sums_d(&em->pd, s, &o)) return -1;
    double complex F = CMPLX(o.F.re, o.F.im), dF = CMPLX(o.dF.re, o.dF.im), L = CMPLX(o.L.re, o.L.im);
    if (!isfinite(creal(F)) || !isfinite(cimag(F)) || !isfinite(creal(dF)) || !isfinite(cimag(dF))) return -1;
    double bound = 16.0 * (double)(em->sh.n + 2) * 0x1p-53 * o.Fmag;
    *at_noise = creal(F) * creal(F) + cimag(F) * cimag(F) <= bound * bound;
    if (F == 0) {
        *ratio = 0;
        *at_noise = 1;
        return 0;
    }
    double complex q = dF / F + L; /* p'/p = F'/F + Pf'/Pf */
    if (q == 0 || !isfinite(creal(q)) || !isfinite(cimag(q))) return -1;
    *ratio = 1 / q;
    return 0;
}

/* ---- the floating-point certified tier ---- */

static double complex ddb_centre(const fiv_ddb_t *x)
{
    return CMPLX(x->c.re.hi + x->c.re.lo, x->c.im.hi + x->c.im.lo);
}

static int eval_dd(void *ctx, const fiv_ddc_t *z, fiv_eval_dd_t *out)
{
    modal_t *em = ctx;
    fiv_ddb_t s = fiv_ddb_exact(*z);
    fiv_modal_out_dd_t o;
    if (!fiv_modal_sums_dd(&em->pdd, &s, &o)) return -1;
    fiv_ddb_t p = fiv_ddb_mul(o.F, o.Pm); /* p = F Pf, Pf = Pm 2^Pe */
    if (!fiv_ddb_is_finite(&p)) return -1;
    double ap = fiv_ddc_abs_up(p.c);
    out->p = p.c;
    out->p_exp = o.Pe;
    out->err = fiv_xd_mul_up(fiv_xd_d(p.r), fiv_xd_norm(0.5, o.Pe + 1));
    out->ub = fiv_xd_mul_up(fiv_xd_d((ap + p.r) * (1 + 0x1p-50)), fiv_xd_norm(0.5, o.Pe + 1));
    out->at_noise = ap <= p.r;
    double complex F = ddb_centre(&o.F), dF = ddb_centre(&o.dF), L = ddb_centre(&o.L), Pm = ddb_centre(&o.Pm);
    double complex dlog = F != 0 ? dF / F + L : INFINITY;
    out->dp = fiv_xd_mul_up(fiv_xd_d(cabs((dF + F * L) * Pm)), fiv_xd_norm(0.5, o.Pe + 1));
    if (F == 0) {
        out->ratio = 0;
        out->at_noise = 1;
        return 0;
    }
    if (dlog == 0 || !isfinite(creal(dlog)) || !isfinite(cimag(dlog))) return -1;
    out->ratio = 1 / dlog;
    return 0;
}

/* ---- what is made on first use ---- */

/* The model without its known factors: inert modes left out, E1's rank-one modes with a simple pole
 * (reduced_poles); its characteristic polynomial is F Pf. */
static int make_reduced(modal_t *em, fiv_err_t *err)
{
    if (em->have_reduced) return FIV_OK;
    fiv_table_t t;
    t.n = 0;
    t.modes = malloc(sizeof(fiv_mode_t) * (em->m->table.n > 0 ? em->m->table.n : 1));
    if (!t.modes) return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form)");
    for (size_t j = 0; j < em->m->table.n; j++)
        if (!em->sh.inert[j]) t.modes[t.n++] = em->m->table.modes[j];
    int rc = fiv_model_init(&em->reduced, &t, &em->m->c, err);
    free(t.modes);
    if (rc) return rc;
    em->reduced.reduced_poles = em->m->reduced_poles || em->f == FIV_FUNC_E1;
    em->have_reduced = 1;
    return FIV_OK;
}

static int make_fallback(modal_t *em, fiv_err_t *err)
{
    if (em->have_fb) return FIV_OK;
    int rc = make_reduced(em, err);
    if (!rc) rc = fiv_model_source_init(&em->ms, &em->src, &em->reduced, em->f, err);
    if (!rc) rc = fiv_eval_poly_init(&em->fb, &em->src, err);
    if (!rc) em->have_fb = 1;
    return rc;
}

/* sum |c_k| r^k of F Pf, from the |c_k| of fiv_charpoly_log2abs (an estimate: cond to a few digits). */
static fiv_xd_t abs_eval(void *ctx, fiv_xd_t r)
{
    modal_t *em = ctx;
    if (!em->log2c) {
        fiv_err_t e;
        long degree;
        if (make_reduced(em, &e) || fiv_charpoly_log2abs(&em->log2c, &degree, NULL, &em->reduced, em->f, &e))
            return fiv_xd_norm(NAN, 0);
        if (degree != em->sh.degree) {
            free(em->log2c);
            em->log2c = NULL;
            return fiv_xd_norm(NAN, 0);
        }
    }
    fiv_xd_t acc = fiv_xd_d(0);
    for (long k = em->sh.degree; k >= 0; k--) {
        fiv_xd_t ck = fiv_xd_d(0);
        if (isfinite(em->log2c[k])) {
            double fl = floor(em->log2c[k]);
            ck = fiv_xd_norm(exp2(em->log2c[k] - fl), (long)fl);
        }
        acc = fiv_xd_add_up(fiv_xd_mul_up(acc, r), ck);
    }
    return acc;
}

/* ---- multiprecision ---- */

/* The multiprecision form and its scratch, at em->prec (then 0). */
static void mp_clear(modal_t *em)
{
        fiv_modal_pmp_clear(&em->pmp);
        fiv_modal_work_mp_clear(&em->w);
        fiv_cball_clear(&em->s);
        fiv_cball_clear(&em->pb);
        fiv_cball_clear(&em->t);
    em->prec = 0;
}

static int prepare(void *ctx, mpfr_prec_t prec, fiv_err_t *err)
{
    modal_t *em = ctx;
    if (em->prec == prec) return FIV_OK;
    if (em->prec) mp_clear(em);
    if (fiv_modal_pmp_init(&em->pmp, em->m, em->f, em->sh.pole, em->sh.inert, prec))
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form at %ld bits)", (long)prec);
    fiv_modal_work_mp_init(&em->w, prec);
    fiv_cball_init(&em->s, prec);
    fiv_cball_init(&em->pb, prec);
    fiv_cball_init(&em->t, prec);
    em->prec = prec;
    return FIV_OK;
}

static int eval_fallback(modal_t *em, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    fiv_err_t e;
    int rc = make_fallback(em, &e);
    if (!rc && em->fb_prec != em->prec) {
        rc = em->fb.prepare(em->fb.ctx, em->prec, &e);
        if (!rc) em->fb_prec = em->prec;
    }
    if (rc) return rc;
    em->fallbacks++;
    return em->fb.eval_mp(em->fb.ctx, z, p, dp, err);
}

static int eval_mp(void *ctx, const mpc_t z, mpc_t p, mpc_t dp, mpfr_t err)
{
    modal_t *em = ctx;
    fiv_cball_set_mpc(&em->s, z);
    if (!fiv_modal_sums_mp(&em->pmp, &em->s, &em->w)) return eval_fallback(em, z, p, dp, err);
    fiv_modal_work_mp_t *w = &em->w;
    fiv_cball_mul(&em->pb, &w->F, &w->P);
    mpc_set(p, em->pb.c, MPC_RNDNN);
    mpfr_set(err, em->pb.r, MPFR_RNDU);
    if (mpc_cmp(p, em->pb.c) != 0) { /* p narrower than the ball's centre: its rounding too */
        mpfr_t a;
        mpfr_init2(a, 64);
        mpc_abs(a, em->pb.c, MPFR_RNDU);
        mpfr_mul_2si(a, a, 1 - (long)mpc_get_prec(p), MPFR_RNDU);
        mpfr_add(err, err, a, MPFR_RNDU);
        mpfr_clear(a);
    }
    /* p' = Pf (F' + F Pf'/Pf): only steers the iteration, so plain centres */
    mpc_mul(dp, w->F.c, w->L.c, MPC_RNDNN);
    mpc_add(dp, dp, w->dF.c, MPC_RNDNN);
    mpc_mul(dp, dp, w->P.c, MPC_RNDNN);
    return FIV_OK;
}

static void lead_lower(void *ctx, mpfr_t out)
{
    const modal_t *em = ctx;
    mpfr_set(out, em->lead_lo, MPFR_RNDD);
}

static int known_root(void *ctx, long i, mpc_t z, mpfr_t radius, long *multiplicity)
{
    const modal_t *em = ctx;
    long j = em->known_mode[i];
    fiv_modal_pole_mp(z, radius, &em->m->table.modes[j], i % 2 == 0);
    *multiplicity = em->sh.known[j];
    return FIV_OK;
}

/* ---- start points ---- */

/* Each pole of Pf, as often as its order, a little off the pole itself (where the sums have no value)
 * and each copy in its own direction; then as many points as F's order at infinity adds (on the
 * negative real axis beyond the poles, where E1's and E2's contact root lies), or fewer, the
 * outermost left out, when F vanishes there. Off by 2 %, or by half the gap to the next pole where
 * that is less: from further out the approximations start among their neighbours' roots, and Aberth
 * spends dozens of sweeps sorting them (2500 modes in 20 Hz-20 kHz: 78 sweeps at 2 %, 18 so). */
static int start_points(void *ctx, double *log2r, double *angle)
{
    const modal_t *em = ctx;
    long n = em->sh.degree, k = 0, nm = em->sh.n > 0 ? em->sh.n : 1;
    double rmax = 1, *gap = malloc(sizeof(double) * (size_t)nm);
    /* each mode's two poles computed once (fiv_modal_pole_d works in MPFR from the decimals): upper
     * ones at [0, n), lower at [n, 2n) */
    double complex *poles = malloc(sizeof(double complex) * (size_t)(2 * nm));
    for (long j = 0; poles && j < em->sh.n; j++) {
        poles[j] = fiv_modal_pole_d(&em->m->table.modes[j], 1);
        poles[em->sh.n + j] = fiv_modal_pole_d(&em->m->table.modes[j], 0);
    }
    int rc = gap && poles ? fiv_pole_gaps(poles, em->sh.n, gap) : FIV_ENOMEM;
    for (long j = 0; !rc && j < em->sh.n && k < n; j++) {
        double off = fmax(fmin(0.02, 0.5 * gap[j]), 0x1p-20); /* coincident poles: still off the pole */
        for (int side = 0; side < 2 && k < n; side++) {
            double complex pole = poles[side == 0 ? j : em->sh.n + j];
            if (cabs(pole) > rmax) rmax = cabs(pole);
            for (int q = 0; q < em->sh.pole[j] && k < n; q++) {
                double th = 0.7 + 2.3 * (double)q + 0.1 * (double)j;
                double complex z = pole * (1 + off * CMPLX(cos(th), sin(th)));
                log2r[k] = log2(cabs(z));
                angle[k] = carg(z);
                k++;
            }
        }
    }
    for (long extra = 0; k < n; k++, extra++) {
        log2r[k] = log2(2 * rmax) + (double)extra;
        angle[k] = FIV_PI - 0.01 * (double)(extra + 1);
    }
    free(gap);
    free(poles);
    return rc;
}

/* ---- set-up ---- */

static void modal_free(void *ctx)
{
    modal_t *em = ctx;
    if (!em) return;
    if (em->prec) mp_clear(em);
    if (em->have_fb) fiv_eval_clear(&em->fb);
    if (em->have_reduced) fiv_model_clear(&em->reduced);
    fiv_modal_pd_clear(&em->pd);
    fiv_modal_pdd_clear(&em->pdd);
    mpfr_clear(em->lead_lo);
    free(em->log2c);
    free(em->known_mode);
    fiv_modal_shape_clear(&em->sh);
    free(em);
}

static inline fiv_ddr_t ddr_add(fiv_ddr_t x, fiv_ddr_t y)
{
    fiv_dd_t c = fiv_dd_add(x.c, y.c);
    return fiv_ddr_make(c, fiv_ddb_round_up(x.r + y.r + FIV_DD_EPS * fiv_dd_abs_up(c)));
}

/* The leading coefficient of F P (P is monic) in its closed form (charpoly.h), as a ball:
 * D 1/kn (rigid: sum(a11 + mu a12)); E2 epsN0/kt (rigid kt or epsN0 = 0: 1); E1 epsN0/(kn kt), epsN0
 * sum(a11)/kt when kn is rigid, and D's when kt is rigid or epsN0 = 0. */
static fiv_ddr_t lead_ball(const fiv_modal_pdd_t *p, const fiv_model_t *m, fiv_func_t f)
{
    fiv_ddr_t sD = fiv_ddr_make(fiv_dd_d(0), 0), s11 = sD, one = fiv_ddr_make(fiv_dd_d(1), 0);
    for (long j = 0; j < p->n; j++) {
        s11 = ddr_add(s11, p->a11[j]);
        sD = ddr_add(sD, ddr_add(p->a11[j], fiv_ddr_mul(p->mu, p->a12[j])));
    }
    int kn_fin = !m->c.kn.is_inf, kt_fin = !m->c.kt.is_inf, has_eps = m->c.epsN0.d != 0;
    if (f == FIV_FUNC_E2) return has_eps && kt_fin ? fiv_ddr_mul(p->eps, p->inv_kt) : one;
    if (f == FIV_FUNC_D || !has_eps || !kt_fin) return kn_fin ? p->inv_kn : sD;
    return fiv_ddr_mul(fiv_ddr_mul(p->eps, p->inv_kt), kn_fin ? p->inv_kn : s11);
}

int fiv_eval_modal_init(fiv_eval_t *ev, const fiv_model_t *m, fiv_func_t f, fiv_err_t *err)
{
    memset(ev, 0, sizeof *ev);
    modal_t *em = calloc(1, sizeof *em);
    if (!em) return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form)");
    em->m = m;
    em->f = f;
    mpfr_init2(em->lead_lo, 64);
    int rc = fiv_modal_shape_init(&em->sh, m, f, err);
    if (rc) {
        mpfr_clear(em->lead_lo);
        free(em);
        return rc;
    }
    em->known_mode = malloc(sizeof(long) * (size_t)(em->sh.known_roots + 1));
    if (!em->known_mode || fiv_modal_pd_init(&em->pd, m, f, em->sh.pole, em->sh.inert)) {
        free(em->known_mode);
        fiv_modal_shape_clear(&em->sh);
        mpfr_clear(em->lead_lo);
        free(em);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form)");
    }
    if (fiv_modal_pdd_init(&em->pdd, m, f, em->sh.pole, em->sh.inert)) {
        fiv_modal_pd_clear(&em->pd);
        free(em->known_mode);
        fiv_modal_shape_clear(&em->sh);
        mpfr_clear(em->lead_lo);
        free(em);
        return fiv_err_set(err, FIV_ENOMEM, "out of memory (modal form)");
    }
    long k = 0;
    for (long j = 0; j < em->sh.n; j++)
        for (int r = 0; r < 2 * em->sh.known[j]; r++) em->known_mode[k++] = j;
    /* |c_n| from below; a ball that holds 0 means the closed form's leading terms may cancel, and with
     * them the degree the shape counts: the modal form then declines (the expansion knows the degree) */
    fiv_ddr_t lead = lead_ball(&em->pdd, m, f);
    double lo = (fabs(lead.c.hi) - fabs(lead.c.lo)) * (1 - 0x1p-50) - lead.r * (1 + 0x1p-50);
    /* p(0) = F(0) Pf(0) with Pf(0) != 0: the modal form cannot deflate a root at 0 */
    fiv_ddb_t zero = fiv_ddb_exact(fiv_ddc_d(0, 0));
    fiv_modal_out_dd_t at0;
    int p0_nonzero = fiv_modal_sums_dd(&em->pdd, &zero, &at0) && fiv_ddc_abs_down(at0.F.c) > at0.F.r * (1 + 0x1p-50);
    if (!(lo > 0) || !p0_nonzero || em->sh.degree < 1) {
        const char *why = !(lo > 0) ? "its leading coefficient may cancel"
                          : !p0_nonzero ? "p(0) = 0 for this model (a root at 0)"
                                        : "nothing to iterate";
        modal_free(em);
        return fiv_err_set(err, FIV_EINPUT, "the modal form cannot take this model: %s; use the expansion", why);
    }
    mpfr_set_d(em->lead_lo, lo, MPFR_RNDD);
    ev->ctx = em;
    ev->degree = em->sh.degree;
    ev->zero_roots = 0;
    ev->known_roots = em->sh.known_roots;
    ev->known_root = known_root;
    ev->is_real = 1;
    ev->what = "the exact model (modal form, never expanded)";
    ev->start_points = start_points;
    ev->newton_d = newton_d;
    ev->newton_dd = NULL; /* its double evaluation is already as accurate as the modal form allows */
    ev->eval_dd = eval_dd;
    ev->prepare = prepare;
    ev->eval_mp = eval_mp;
    ev->lead_lower = lead_lower;
    ev->abs_eval = abs_eval;
    ev->free = modal_free;
    return FIV_OK;
}

long fiv_eval_modal_fallbacks(const fiv_eval_t *ev)
{
    const modal_t *em = ev->ctx;
    return em->fallbacks;
}
