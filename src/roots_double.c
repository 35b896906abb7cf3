/* The engine's double-precision stage: Aberth's iteration in Gauss-Seidel order with the evaluator's
 * double Newton ratio, then a compensated polish where the evaluator has one. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "roots_internal.h"

/* |z|^2 without hypot's care (the stopping tests compare squares, in range for any root double holds). */
static inline double abs2(double complex z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }

/* A = sum_{j != i} 1 / (z_i - z_j) in double, by hand (C99's complex division is slow). */
static double complex aberth_sum_d(const double complex *z, long n, long i)
{
    double ar = 0, ai = 0, zr = creal(z[i]), zi = cimag(z[i]);
    for (long j = 0; j < n; j++) {
        if (j == i) continue;
        double dr = zr - creal(z[j]), di = zi - cimag(z[j]), q = 1 / (dr * dr + di * di);
        ar += dr * q;
        ai -= di * q;
    }
    return CMPLX(ar, ai);
}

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
static void polish_d(double complex *z, long n, const fiv_eval_t *ev, long *iters)
{
    for (int sweep = 0; sweep < 2; sweep++)
        for (long i = 0; i < n; i++) {
            double complex ratio;
            int ok;
            if (ev->newton_dd(ev->ctx, z[i], &ratio)) continue;
            z[i] = aberth_step(z[i], ratio, aberth_sum_d(z, n, i), &ok);
            *iters += ok;
        }
}

/* One root's step: its new value, and whether it is done (1), or failed (2: double cannot evaluate it
 * there, or the step is not finite; it stays where it is) or goes on (0). z is read, not written. */
typedef struct {
    double complex z;
    int status;
    int stepped;
} step_t;

static step_t step_root(const fiv_eval_t *ev, const double complex *z, long n, long i, unsigned char *noisy)
{
    step_t out = {z[i], 0, 0};
    double complex ratio;
    int noise;
    /* a point double cannot evaluate (an iterate gone far out, a pole) stops that root only: the
     * multiprecision stage takes it from where it is */
    if (ev->newton_d(ev->ctx, z[i], &ratio, &noise)) {
        out.status = 2;
        return out;
    }
    /* At the noise level a root is done once its Newton step is also small, or after a dozen sweeps
     * there: an approximation can reach the noise level anywhere inside the wide pseudo-zero set of an
     * ill-conditioned cluster, and freezing it at once would leave some other root without an
     * approximation; a few more sweeps let the others' repulsion sort them out. */
    if (noise) noisy[i]++;
    if (noise && (abs2(ratio) <= 0x1p-52 * abs2(z[i]) || noisy[i] >= 12)) out.status = 1;
    int ok;
    out.z = aberth_step(z[i], ratio, aberth_sum_d(z, n, i), &ok);
    if (!ok) {
        out.status = 2;
        return out;
    }
    out.stepped = 1;
    if (!out.status && abs2(out.z - z[i]) <= 0x1p-102 * abs2(z[i])) out.status = 1; /* no progress in double */
    return out;
}

/* Gauss-Seidel order (each step sees the roots already moved this sweep) up to JACOBI_DEGREE; from
 * there Jacobi order (every step from the sweep's start), so that the roots' steps, independent, run
 * in threads with a result that does not depend on how many. */
#define JACOBI_DEGREE 512

int fiv_double_stage(double complex *z, long n, const fiv_eval_t *ev, long max_sweeps, int threads, long *iters,
                     int *converged_count)
{
    if (threads <= 0) threads = fiv_default_threads();
    char *done = calloc((size_t)n, 1);
    unsigned char *noisy = calloc((size_t)n, 1); /* sweeps spent at the noise level */
    int jacobi = n >= JACOBI_DEGREE;
    double complex *old = jacobi ? malloc(sizeof(double complex) * (size_t)n) : NULL;
    step_t *st = jacobi ? malloc(sizeof(step_t) * (size_t)n) : NULL;
    if (!done || !noisy || (jacobi && (!old || !st))) {
        free(done), free(noisy), free(old), free(st);
        return -1;
    }
    long left = n, failed = 0;
    for (long sweep = 0; sweep < max_sweeps && left > 0; sweep++) {
        if (jacobi) {
            memcpy(old, z, sizeof(double complex) * (size_t)n);
#pragma omp parallel for schedule(dynamic, 32) num_threads(threads) if (threads != 1)
            for (long i = 0; i < n; i++)
                if (!done[i]) st[i] = step_root(ev, old, n, i, noisy);
        }
        for (long i = 0; i < n; i++) {
            if (done[i]) continue;
            step_t r = jacobi ? st[i] : step_root(ev, z, n, i, noisy);
            z[i] = r.z;
            *iters += r.stepped;
            if (r.status) done[i] = 1, left--;
            failed += r.status == 2;
        }
    }
    *converged_count = (int)(n - left - failed);
    int rc = failed == n ? -1 : 0; /* double cannot work here at all */
    if (rc == 0 && ev->newton_dd) polish_d(z, n, ev, iters);
    free(done), free(noisy), free(old), free(st);
    return rc;
}
