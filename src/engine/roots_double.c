/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The engine's double-precision stage: Aberth's iteration in Gauss-Seidel order with the evaluator's
 * double Newton ratio, then a compensated polish where the evaluator has one. */
#include <math.h>
#include <stdlib.h>

#include "aberth_sum.h"
#include "roots_state.h"

/* |z|^2 without hypot's care (the stopping tests compare squares, in range for any root double holds). */
static inline double abs2(double complex z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }

/* z_i - N / (1 - N A), or z_i itself when that is not finite. */
static double complex aberth_step(double complex zi, double complex ratio, double complex A, int *ok)
{
    double nr = creal(ratio), ni = cimag(ratio), ar = creal(A), ai = cimag(A);
    double wr = 1 - (nr * ar - ni * ai), wi = -(nr * ai + ni * ar); /* 1 - N A */
    double q = wr * wr + wi * wi;
    double cr = (nr * wr + ni * wi) / q, ci = (ni * wr - nr * wi) / q;
    *ok = isfinite(cr) && isfinite(ci);
    return *ok ? CMPLX(creal(zi) - cr, cimag(zi) - ci) : zi;
}

/* Two Aberth sweeps with p from the evaluator's compensated double evaluation: the double stage stops
 * anywhere in a root's pseudo-zero set, up to about 4 (n + 2) kappa 2^-53 away; with p evaluated as in
 * twice the precision the approximations move to the roots of the double data themselves, which the
 * coefficients' own rounding places within about kappa 2^-53 of the exact ones. */
static void polish_d(double complex *z, long n, const fiv_eval_t *ev, long *iters, double complex *ratio, int *erc,
                     fiv_aberth_pts_t *pts)
{
    fiv_aberth_pts_set_all(pts, z);
    for (int sweep = 0; sweep < 2; sweep++) {
        /* every ratio at the sweep's start: z[i] does not move before its own step */
        if (ev->newton_dd_many) ev->newton_dd_many(ev->ctx, z, n, ratio, erc);
        else
            for (long i = 0; i < n; i++) erc[i] = ev->newton_dd(ev->ctx, z[i], &ratio[i]);
        for (long i = 0; i < n; i++) {
            int ok;
            if (erc[i]) continue;
            z[i] = aberth_step(z[i], ratio[i], fiv_aberth_sum_d(pts, i), &ok);
            fiv_aberth_pts_set(pts, i, z[i]);
            *iters += ok;
        }
    }
}

/* One root's step from its Newton ratio (erc: the evaluation's return, noise its at_noise): its new
 * value, and whether it is done (1), or failed (2: double cannot evaluate it there, or the step is
 * not finite; it stays where it is) or goes on (0), from the points pts (read, not written). */
typedef struct {
    double complex z;
    int status;
    int stepped;
} step_t;

static step_t step_root(const fiv_aberth_pts_t *pts, long i, double complex ratio, int erc, int noise,
                        unsigned char *noisy)
{
    double complex zi = fiv_aberth_pts_get(pts, i);
    step_t out = {zi, 0, 0};
    /* a point double cannot evaluate (an iterate gone far out, a pole) stops that root only: the
     * multiprecision stage takes it from where it is */
    if (erc) {
        out.status = 2;
        return out;
    }
    /* At the noise level a root is done once its Newton step is also small, or after a dozen sweeps
     * there: an approximation can reach the noise level anywhere inside the wide pseudo-zero set of an
     * ill-conditioned cluster, and freezing it at once would leave some other root without an
     * approximation; a few more sweeps let the others' repulsion sort them out. */
    if (noise) noisy[i]++;
    if (noise && (abs2(ratio) <= 0x1p-52 * abs2(zi) || noisy[i] >= 12)) out.status = 1;
    int ok;
    out.z = aberth_step(zi, ratio, fiv_aberth_sum_d(pts, i), &ok);
    if (!ok) {
        out.status = 2;
        return out;
    }
    out.stepped = 1;
    if (!out.status && abs2(out.z - zi) <= 0x1p-102 * abs2(zi)) out.status = 1; /* no progress in double */
    return out;
}

/* The Newton ratios at the points pt[0..count): by the evaluator's batch where it has one, else point
 * by point (a point's result is its own either way: blocks and threads change nothing). */
static void evaluate_points(const fiv_eval_t *ev, const double complex *pt, long count, double complex *ratio,
                            int *noise, int *erc)
{
    if (ev->newton_d_many) ev->newton_d_many(ev->ctx, pt, count, ratio, noise, erc);
    else
        for (long j = 0; j < count; j++) erc[j] = ev->newton_d(ev->ctx, pt[j], &ratio[j], &noise[j]);
}

/* Gauss-Seidel order (each step sees the roots already moved this sweep) up to JACOBI_DEGREE; from
 * there Jacobi order (every step from the sweep's start), so that the roots' steps, independent, run
 * in threads with a result that does not depend on how many. */
#define JACOBI_DEGREE 512

typedef struct {
    char *done;
    unsigned char *noisy; /* sweeps spent at the noise level */
    long *open;           /* the open roots' indices this sweep */
    double complex *pt, *ratio;
    int *noise, *erc;
    step_t *st;
    fiv_aberth_pts_t pts; /* the points the Aberth sums read: z itself in Gauss-Seidel order, the
                           * sweep's starting points in Jacobi order */
} stage_mem_t;

static void stage_mem_free(stage_mem_t *m)
{
    free(m->done), free(m->noisy), free(m->open), free(m->pt), free(m->ratio);
    free(m->noise), free(m->erc), free(m->st);
    fiv_aberth_pts_clear(&m->pts);
}

static int stage_mem_alloc(stage_mem_t *m, long n, int jacobi)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    m->done = calloc(k, 1);
    m->noisy = calloc(k, 1);
    m->open = malloc(sizeof(long) * k);
    m->pt = malloc(sizeof(double complex) * k);
    m->ratio = malloc(sizeof(double complex) * k);
    m->noise = malloc(sizeof(int) * k);
    m->erc = malloc(sizeof(int) * k);
    m->st = jacobi ? malloc(sizeof(step_t) * k) : NULL;
    int pts_rc = fiv_aberth_pts_init(&m->pts, n);
    if (m->done && m->noisy && m->open && m->pt && m->ratio && m->noise && m->erc && (!jacobi || m->st) && !pts_rc)
        return 0;
    stage_mem_free(m);
    return -1;
}

/* A Jacobi sweep's evaluations and steps in one region, block by block (a root's step needs only its
 * own ratio and the sweep's starting points), so that a team, where the rule says it pays, is woken
 * once a sweep and shares both; the steps go to m->st. */
static void jacobi_sweep(const fiv_eval_t *ev, stage_mem_t *m, const double complex *z, long n, long cnt,
                         int threads)
{
    fiv_aberth_pts_set_all(&m->pts, z);
    long blocks = (cnt + FIV_EVAL_BLOCK - 1) / FIV_EVAL_BLOCK;
    int par = fiv_threads_pay(threads, fiv_work_double(cnt, fiv_eval_terms(ev, n)) + fiv_work_aberth(cnt, n));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (par)
    for (long b = 0; b < blocks; b++) {
        long lo = b * FIV_EVAL_BLOCK, hi = cnt - lo < FIV_EVAL_BLOCK ? cnt : lo + FIV_EVAL_BLOCK;
        evaluate_points(ev, m->pt + lo, hi - lo, m->ratio + lo, m->noise + lo, m->erc + lo);
        for (long j = lo; j < hi; j++)
            m->st[j] = step_root(&m->pts, m->open[j], m->ratio[j], m->erc[j], m->noise[j], m->noisy);
    }
}

int fiv_double_stage(double complex *z, long n, const fiv_eval_t *ev, long max_sweeps, int threads, long *iters,
                     int *converged_count)
{
    if (threads <= 0) threads = fiv_default_threads();
    int jacobi = n >= JACOBI_DEGREE;
    stage_mem_t m;
    if (stage_mem_alloc(&m, n, jacobi)) return -1;
    long left = n, failed = 0;
    if (!jacobi) fiv_aberth_pts_set_all(&m.pts, z);
    for (long sweep = 0; sweep < max_sweeps && left > 0; sweep++) {
        long cnt = 0;
        for (long i = 0; i < n; i++)
            if (!m.done[i]) m.open[cnt] = i, m.pt[cnt++] = z[i];
        if (jacobi) jacobi_sweep(ev, &m, z, n, cnt, threads);
        else evaluate_points(ev, m.pt, cnt, m.ratio, m.noise, m.erc);
        for (long j = 0; j < cnt; j++) {
            long i = m.open[j];
            step_t r = jacobi ? m.st[j] : step_root(&m.pts, i, m.ratio[j], m.erc[j], m.noise[j], m.noisy);
            z[i] = r.z;
            if (!jacobi) fiv_aberth_pts_set(&m.pts, i, r.z);
            *iters += r.stepped;
            if (r.status) m.done[i] = 1, left--;
            failed += r.status == 2;
        }
    }
    *converged_count = (int)(n - left - failed);
    int rc = failed == n ? -1 : 0; /* double cannot work here at all */
    if (rc == 0 && ev->newton_dd) polish_d(z, n, ev, iters, m.ratio, m.erc, &m.pts);
    stage_mem_free(&m);
    return rc;
}
