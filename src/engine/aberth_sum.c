/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Aberth's correction sum in double over split arrays (aberth_sum.h): the double stage's O(n^2) part.
 * The loop is division-bound (one reciprocal a term), so it is written in GCC's and Clang's vector
 * types: the build's own width, and where the toolchain can, an AVX-512 form beside it taken when the
 * processor has it (never -march=native: the build runs on other machines). The same bits either way,
 * the lanes' order being fixed. */
#include "aberth_sum.h"
#include "vec_native.h"

#include <stdlib.h>
#include <string.h>

int fiv_aberth_pts_init(fiv_aberth_pts_t *p, long n)
{
    size_t k = (size_t)(n > 0 ? n : 1);
    p->n = n;
    p->re = malloc(sizeof(double) * k);
    p->im = malloc(sizeof(double) * k);
    if (p->re && p->im) return 0;
    free(p->re), free(p->im);
    p->re = p->im = NULL;
    return -1;
}

void fiv_aberth_pts_clear(fiv_aberth_pts_t *p)
{
    free(p->re), free(p->im);
    p->re = p->im = NULL;
}

void fiv_aberth_pts_set_all(fiv_aberth_pts_t *p, const double complex *z)
{
    for (long j = 0; j < p->n; j++) fiv_aberth_pts_set(p, j, z[j]);
}

/* the term of z_j in lane (j mod AB_LANES), as the vector form forms it */
static inline void lane_term(const fiv_aberth_pts_t *p, long j, double zr, double zi, double *ar, double *ai)
{
    double dr = zr - p->re[j], di = zi - p->im[j], q = 1 / (dr * dr + di * di);
    ar[j % AB_LANES] += dr * q;
    ai[j % AB_LANES] -= di * q;
}

_Static_assert(AB_LANES == 8, "lanes_total adds eight lanes");

static inline double lanes_total(const double *a)
{
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

double complex fiv_aberth_sum_lanes(const fiv_aberth_pts_t *p, long i)
{
    double ar[AB_LANES] = {0}, ai[AB_LANES] = {0}, zr = p->re[i], zi = p->im[i];
    for (long j = 0; j < p->n; j++)
        if (j != i) lane_term(p, j, zr, zi, ar, ai);
    return CMPLX(lanes_total(ar), lanes_total(ai));
}

#if defined(__GNUC__)
#define NATIVE_W FIV_NATIVE_W /* the build's own vectors (vec_native.h) */
typedef fiv_native_v native_v;
#define NATIVE_PARTS (AB_LANES / NATIVE_W)

/* the terms of z_j, lo <= j < hi (both multiples of AB_LANES), into the lanes ar, ai */
static inline void lanes_add(const fiv_aberth_pts_t *p, long lo, long hi, double zr, double zi, double *ar,
                             double *ai)
{
    native_v sr[NATIVE_PARTS], si[NATIVE_PARTS], vr = zr - (native_v){0}, vi = zi - (native_v){0};
    memcpy(sr, ar, sizeof sr), memcpy(si, ai, sizeof si);
    for (long j = lo; j < hi; j += AB_LANES)
        for (int h = 0; h < NATIVE_PARTS; h++) {
            native_v xr, xi;
            memcpy(&xr, p->re + j + h * NATIVE_W, sizeof xr);
            memcpy(&xi, p->im + j + h * NATIVE_W, sizeof xi);
            native_v dr = vr - xr, di = vi - xi, q = 1 / (dr * dr + di * di);
            sr[h] += dr * q;
            si[h] -= di * q;
        }
    memcpy(ar, sr, sizeof sr), memcpy(ai, si, sizeof si);
}

#if defined(FIV_HAVE_TARGET_AVX512)
typedef double wide_v __attribute__((vector_size(AB_LANES * sizeof(double))));

/* the same in one AVX-512 register of eight lanes (0.15 ns a term here, against 0.31 with AVX) */
__attribute__((target("avx512f"))) static void lanes_add_avx512(const fiv_aberth_pts_t *p, long lo, long hi,
                                                                double zr, double zi, double *ar, double *ai)
{
    wide_v sr, si, vr = zr - (wide_v){0}, vi = zi - (wide_v){0};
    memcpy(&sr, ar, sizeof sr), memcpy(&si, ai, sizeof si);
    for (long j = lo; j < hi; j += AB_LANES) {
        wide_v xr, xi;
        memcpy(&xr, p->re + j, sizeof xr);
        memcpy(&xi, p->im + j, sizeof xi);
        wide_v dr = vr - xr, di = vi - xi, q = 1 / (dr * dr + di * di);
        sr += dr * q;
        si -= di * q;
    }
    memcpy(ar, &sr, sizeof sr), memcpy(ai, &si, sizeof si);
}
#define HAVE_AVX512() __builtin_cpu_supports("avx512f")
#else
#define lanes_add_avx512 lanes_add
#define HAVE_AVX512() 0
#endif

double complex fiv_aberth_sum_d(const fiv_aberth_pts_t *p, long i)
{
    int wide = HAVE_AVX512();
    long n = p->n, full = n - n % AB_LANES, own = i - i % AB_LANES; /* own: the block holding i */
    /* in increasing j for every lane: the blocks before i's, i's block term by term (without i), the
     * blocks after it, then the last partial block term by term */
    long a = own < full ? own : full, b = own < full ? own + AB_LANES : n;
    double zr = p->re[i], zi = p->im[i], ar[AB_LANES] = {0}, ai[AB_LANES] = {0};
    if (wide) lanes_add_avx512(p, 0, a, zr, zi, ar, ai);
    else lanes_add(p, 0, a, zr, zi, ar, ai);
    for (long j = a; j < b; j++)
        if (j != i) lane_term(p, j, zr, zi, ar, ai);
    if (b < full && wide) lanes_add_avx512(p, b, full, zr, zi, ar, ai);
    else if (b < full) lanes_add(p, b, full, zr, zi, ar, ai);
    for (long j = b > full ? b : full; j < n; j++)
        if (j != i) lane_term(p, j, zr, zi, ar, ai);
    return CMPLX(lanes_total(ar), lanes_total(ai));
}
#else
double complex fiv_aberth_sum_d(const fiv_aberth_pts_t *p, long i) { return fiv_aberth_sum_lanes(p, i); }
#endif
