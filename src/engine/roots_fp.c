/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The engine's floating-point certified tier: the double stage's approximations refined in
 * double-double (Aberth corrections from the evaluator's rigorous double-double evaluation) and
 * certified with floating-point discs (roots_radii.c), so that well-conditioned roots reach their
 * digits without MPFR. Each round evaluates the roots not yet final, computes every disc, marks final
 * the isolated discs with the digits asked, and corrects the others once; a root the tier cannot
 * evaluate, or that stops improving, is left to the multiprecision stages. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dd.h"
#include "roots_state.h"
#include "xd.h"

#define LOG10_2 0.30102999566398119521

enum { SWEEPS_MAX = 12 };

typedef struct {
    long n;
    fiv_ddc_t *z;
    fiv_xd_t *ub, *rad;
    fiv_xd_t *dp;   /* |p'| (for cond), its exponent unbounded: at degree 513 it is past double's range */
    char *usable;   /* the evaluator works here (else the root goes to MPFR) */
    char *noise;    /* its value is at the noise level of double-double */
    /* evaluate_all's scratch, made once: the roots it evaluates, their points and results */
    long *idx;
    fiv_ddc_t *pt;
    fiv_eval_dd_t *out;
    int *rc;
} fp_t;

static int fp_init(fp_t *f, long n)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    f->n = n;
    f->z = malloc(sizeof(fiv_ddc_t) * k);
    f->ub = malloc(sizeof(fiv_xd_t) * k);
    f->rad = malloc(sizeof(fiv_xd_t) * k);
    f->dp = malloc(sizeof(fiv_xd_t) * k);
    f->usable = malloc(k);
    f->noise = calloc(k, 1);
    f->idx = malloc(sizeof(long) * k);
    f->pt = malloc(sizeof(fiv_ddc_t) * k);
    f->out = malloc(sizeof(fiv_eval_dd_t) * k);
    f->rc = malloc(sizeof(int) * k);
    return f->z && f->ub && f->rad && f->dp && f->usable && f->noise && f->idx && f->pt && f->out && f->rc
               ? FIV_OK
               : FIV_ENOMEM;
}

static void fp_clear(fp_t *f)
{
    free(f->z);
    free(f->ub);
    free(f->rad);
    free(f->dp);
    free(f->usable);
    free(f->noise);
    free(f->idx);
    free(f->pt);
    free(f->out);
    free(f->rc);
}

/* x as hi + lo exactly, or 0 when it does not fit (more than a double-double holds). */
static int dd_from_mpfr(fiv_dd_t *out, const mpfr_t x)
{
    if (!mpfr_number_p(x)) return 0;
    out->hi = mpfr_get_d(x, MPFR_RNDN);
    if (!isfinite(out->hi)) return 0;
    mpfr_t r;
    mpfr_init2(r, mpfr_get_prec(x) + 64);
    mpfr_sub_d(r, x, out->hi, MPFR_RNDN);
    out->lo = mpfr_get_d(r, MPFR_RNDN);
    int exact = mpfr_sub_d(r, r, out->lo, MPFR_RNDN) == 0 && mpfr_zero_p(r);
    mpfr_clear(r);
    return exact && (out->hi == 0 || fabs(out->hi) > 0x1p-900);
}

/* Bits that hold hi + lo exactly. */
static mpfr_prec_t dd_bits(fiv_dd_t v)
{
    if (v.lo == 0 || v.hi == 0) return 64;
    int eh, el;
    frexp(v.hi, &eh);
    frexp(v.lo, &el);
    mpfr_prec_t p = 53 + (eh - el) + 2;
    return p < 64 ? 64 : p;
}

static void to_state(fiv_state_t *s, const fp_t *f, long i)
{
    /* both parts at one precision (mpc_get_prec is 0 otherwise), raised to hold them exactly */
    mpfr_prec_t p = dd_bits(f->z[i].re), q = dd_bits(f->z[i].im), have = mpfr_get_prec(mpc_realref(s->z[i]));
    if (q > p) p = q;
    if (mpfr_get_prec(mpc_imagref(s->z[i])) > have) have = mpfr_get_prec(mpc_imagref(s->z[i]));
    if (have > p) p = have;
    mpc_set_prec(s->z[i], p);
    mpfr_set_d(mpc_realref(s->z[i]), f->z[i].re.hi, MPFR_RNDN);
    mpfr_add_d(mpc_realref(s->z[i]), mpc_realref(s->z[i]), f->z[i].re.lo, MPFR_RNDN); /* exact */
    mpfr_set_d(mpc_imagref(s->z[i]), f->z[i].im.hi, MPFR_RNDN);
    mpfr_add_d(mpc_imagref(s->z[i]), mpc_imagref(s->z[i]), f->z[i].im.lo, MPFR_RNDN);
    fiv_xd_get_mpfr(s->ub[i], f->ub[i]);
    fiv_xd_get_mpfr(s->dpabs[i], f->dp[i]); /* exact at 64 bits */
    s->fresh[i] = 1;
}

/* Certified digits of D(z, r), from below: -log10(r / (|z| - r)), 0 when the disc may hold 0. */
static double digits_dd(const fiv_ddc_t *z, fiv_xd_t r)
{
    if (fiv_xd_is_zero(r)) return INFINITY;
    fiv_xd_t az = fiv_xd_d(fiv_ddc_abs_down(*z)), gap = fiv_xd_sub_down(az, r);
    if (fiv_xd_is_zero(gap) || !fiv_xd_is_finite(r)) return 0;
    double d = -fiv_xd_log2(fiv_xd_div_up(r, gap)) * LOG10_2 - 1e-9;
    return d > 0 ? d : 0;
}

/* The evaluations of the points pt[0..count) of a degree-n polynomial into o, rc: by the evaluator's
 * batch where it has one, in fixed blocks (so that threads change nothing: each result is the point's
 * own), in threads where the rule of roots_threads.h says they pay. */
static void evaluate_points(const fiv_eval_t *ev, const fiv_ddc_t *pt, long count, long n, fiv_eval_dd_t *o, int *rc,
                            int threads)
{
    if (!fiv_threads_pay(threads, fiv_work_dd(count, fiv_eval_terms(ev, n)))) threads = 1;
    if (threads == 1 && ev->eval_dd_many) { /* no parallel region: its set-up is not free */
        ev->eval_dd_many(ev->ctx, pt, count, o, rc);
        return;
    }
    long blocks = (count + FIV_EVAL_BLOCK - 1) / FIV_EVAL_BLOCK;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads != 1)
    for (long b = 0; b < blocks; b++) {
        long lo = b * FIV_EVAL_BLOCK, m = count - lo < FIV_EVAL_BLOCK ? count - lo : FIV_EVAL_BLOCK;
        if (ev->eval_dd_many) ev->eval_dd_many(ev->ctx, pt + lo, m, o + lo, rc + lo);
        else
            for (long j = lo; j < lo + m; j++) rc[j] = ev->eval_dd(ev->ctx, &pt[j], &o[j]);
    }
}

/* One evaluation of every root not final (or of those marked in only, when not NULL; masters only; a
 * slave copies its master's bound, since |p(conj z)| = |p(z)| for real p). ratio receives the Newton
 * ratios. */
static void evaluate_all(fp_t *f, fiv_state_t *s, const fiv_eval_t *ev, double complex *ratio, const char *only,
                         int threads)
{
    long n = f->n, cnt = 0;
    for (long i = 0; i < n; i++)
        if (!(s->final[i] || s->slave[i] || !f->usable[i] || (only && !only[i]))) f->idx[cnt] = i, f->pt[cnt++] = f->z[i];
    evaluate_points(ev, f->pt, cnt, n, f->out, f->rc, threads);
    for (long c = 0; c < cnt; c++) {
        long i = f->idx[c];
        const fiv_eval_dd_t *o = &f->out[c];
        if (f->rc[c]) { /* not refined here; its disc from an MPFR bound, so that it does not join every
                         * other disc into one infinite component (roots_fp_pole.c) */
            f->usable[i] = 0;
            if (fiv_fp_bound_by_mp(ev, &f->pt[c], &f->ub[i])) f->ub[i] = fiv_xd_norm(INFINITY, 0);
        } else {
            f->ub[i] = o->ub;
            f->dp[i] = o->dp;
            f->noise[i] = o->at_noise;
            ratio[i] = o->ratio;
        }
        long j = s->partner[i];
        if (j >= 0 && j != i) {
            f->ub[j] = f->ub[i], f->dp[j] = f->dp[i], f->noise[j] = f->noise[i], f->usable[j] = f->usable[i];
        }
    }
}

/* Root i's isolated disc proven outside the options' region: the double disc about the high parts,
 * widened by the low parts (the factor covers the sums' rounding). */
static int region_out_dd(const fiv_state_t *s, const fp_t *f, const fiv_discs_t *d, const fiv_roots_opts_t *o, long i)
{
    const fiv_ddc_t *z = &f->z[i];
    double r = (d->radius_d[i] + fabs(z->re.lo) + fabs(z->im.lo)) * (1 + 0x1p-50);
    return fiv_region_out(o, s, i, z->re.hi, z->im.hi, r);
}

/* Final: isolated with the digits asked (or merely isolated, for goal isolate; or proven outside the
 * region). Returns those left. */
static long judge_fp(fiv_state_t *s, const fp_t *f, const fiv_discs_t *d, const fiv_roots_opts_t *o)
{
    long left = 0;
    for (long i = 0; i < f->n; i++) {
        if (!s->final[i] && d->comp_size[i] == 1 && fiv_xd_is_finite(f->rad[i]) &&
            (o->goal == FIV_GOAL_ISOLATE || digits_dd(&f->z[i], f->rad[i]) >= fiv_want_digits(o, i) ||
             region_out_dd(s, f, d, o, i)))
            s->final[i] = 1;
        left += !s->final[i];
    }
    return left;
}

/* A = sum_{j != i} 1 / (z_i - z_j): it only steers, so in double from the high parts, except for
 * pairs closer than 2^-30 relative, whose difference is taken in double-double first. */
static double complex aberth_sum_dd(const fp_t *f, long i)
{
    double ar = 0, ai = 0, zr = f->z[i].re.hi, zi = f->z[i].im.hi, z2 = zr * zr + zi * zi;
    for (long j = 0; j < f->n; j++) {
        if (j == i) continue;
        double dr = zr - f->z[j].re.hi, di = zi - f->z[j].im.hi, q = dr * dr + di * di;
        if (!(q > 0x1p-60 * z2)) {
            fiv_dd_t er = fiv_dd_sub(f->z[i].re, f->z[j].re), ei = fiv_dd_sub(f->z[i].im, f->z[j].im);
            dr = er.hi + er.lo, di = ei.hi + ei.lo, q = dr * dr + di * di;
        }
        if (!(q > 0) || !isfinite(q)) continue;
        ar += dr / q;
        ai -= di / q;
    }
    return CMPLX(ar, ai);
}

/* One Aberth correction of every root that can still improve: z_i -= N / (1 - N A), Gauss-Seidel,
 * from the Newton ratio of its last evaluation. A root whose correction is below 2^-100 |z| (or whose
 * value is at the noise level) is left where it is, converged: its last bound stays valid. Returns
 * the number corrected (stale[i] = 1 for each: its bound no longer describes it). */
static long correct_all(fp_t *f, fiv_state_t *s, const double complex *ratio, char *converged, char *stale)
{
    long moved = 0;
    for (long i = 0; i < f->n; i++) {
        if (s->final[i] || s->slave[i] || !f->usable[i] || converged[i]) continue;
        double complex N = ratio[i], A = aberth_sum_dd(f, i), w = 1 - N * A;
        double complex c = w != 0 ? N / w : N;
        double az = fabs(f->z[i].re.hi) + fabs(f->z[i].im.hi);
        if (f->noise[i] || !isfinite(creal(c)) || !isfinite(cimag(c)) || cabs(c) <= 0x1p-100 * az) {
            converged[i] = 1;
            continue;
        }
        f->z[i].re = fiv_dd_add_d(f->z[i].re, -creal(c));
        long j = s->partner[i];
        if (j == i) f->z[i].im = fiv_dd_d(0); /* kept on the real axis */
        else f->z[i].im = fiv_dd_add_d(f->z[i].im, -cimag(c));
        if (j >= 0 && j != i) f->z[j] = fiv_ddc_make(f->z[i].re, fiv_dd_neg(f->z[i].im));
        stale[i] = 1;
        moved++;
        s->iterations++;
    }
    return moved;
}

static int discs_and_judge(const fiv_stage_t *st, fp_t *f, fiv_xd_t lead_lo)
{
    int rc = fiv_discs_compute_dd(st->d, f->rad, f->z, f->ub, lead_lo, st->o->threads);
    if (rc) return fiv_stage_fail(st, rc, "computing the discs of %ld roots", f->n);
    st->s->left = judge_fp(st->s, f, st->d, st->o);
    return FIV_OK;
}

int fiv_fp_stage(const fiv_stage_t *st, int refine)
{
    fiv_state_t *s = st->s;
    const fiv_eval_t *ev = st->ev;
    const fiv_roots_opts_t *o = st->o;
    s->fp_done = 0;
    if (!ev->eval_dd) return FIV_OK;
    long n = s->n;
    size_t k = (size_t)(n > 0 ? n : 1);
    fp_t f;
    double complex *ratio = malloc(sizeof(double complex) * k);
    char *converged = calloc(k, 1), *stale = calloc(k, 1);
    if (fp_init(&f, n) || !ratio || !converged || !stale) {
        fp_clear(&f);
        free(ratio), free(converged), free(stale);
        return fiv_err_set(st->err, FIV_ENOMEM, "out of memory (%ld roots)", n);
    }
    int rc = FIV_OK, ran = 0;
    int threads = fiv_opts_threads(o);
    for (long i = 0; i < n; i++) {
        f.usable[i] = dd_from_mpfr(&f.z[i].re, mpc_realref(s->z[i])) && dd_from_mpfr(&f.z[i].im, mpc_imagref(s->z[i]));
        if (!f.usable[i] && !s->final[i]) goto done; /* an approximation beyond double-double: MPFR judges them all */
        f.ub[i] = fiv_xd_norm(INFINITY, 0);
        f.dp[i] = fiv_xd_d(0);
    }
    mpfr_t lead;
    mpfr_init2(lead, 64);
    ev->lead_lower(ev->ctx, lead);
    fiv_xd_t lead_lo = fiv_xd_from_mpfr(lead, 0);
    mpfr_clear(lead);
    /* the approximations as they stand; then, for the roots left, double-double Aberth sweeps until each
     * has converged (every bound then describes its root as it stands), and the discs again */
    evaluate_all(&f, s, ev, ratio, NULL, threads);
    /* a double approximation has at best about 15 digits: asked for more, its discs would be computed
     * for nothing (the rule only saves time; the discs after refinement decide) */
    int hopeless = refine && o->goal == FIV_GOAL_DIGITS;
    for (long i = 0; i < n && hopeless; i++) hopeless = fiv_want_digits(o, i) > 14;
    s->left = -1;
    if (!hopeless && (rc = discs_and_judge(st, &f, lead_lo))) goto done;
    if (hopeless || (s->left > 0 && refine)) {
        for (int sweep = 0; sweep < SWEEPS_MAX; sweep++) {
            memset(stale, 0, k);
            if (correct_all(&f, s, ratio, converged, stale) == 0) break;
            evaluate_all(&f, s, ev, ratio, stale, threads);
        }
        if ((rc = discs_and_judge(st, &f, lead_lo))) goto done;
    }
    for (long i = 0; i < n; i++) to_state(s, &f, i);
    ran = 1;
done:
    fp_clear(&f);
    free(ratio), free(converged), free(stale);
    s->fp_done = ran;
    return rc;
}
