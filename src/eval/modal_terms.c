/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Each mode's terms of the double modal sums, a block of modes at once (modal_terms.h). Per mode two
 * divisions and some twenty products and sums, independent across modes: written in GCC's and Clang's
 * vector types at the build's own width and, where the toolchain can, in an AVX-512 form taken at run
 * time (never -march=native), as src/engine/aberth_sum.c does. Lanes never meet, so the bits are the
 * scalar ones whatever the width. */
#include "modal_terms.h"
#include "vec_native.h"

#include <math.h>
#include <string.h>

/* mode j's terms into index i, as modal.c's scalar arithmetic forms them */
static inline void one_mode(fiv_modal_terms_t *t, long i, double b, double w2, double sr, double si)
{
    double tr = sr + b, ti = si;                                     /* s + b */
    double dr = tr * sr - ti * si, di = tr * si + ti * sr;           /* (s + b) s */
    dr = dr + w2;                                                    /* den */
    double er = 2 * sr, ei = 2 * si;
    er = er + b;                                                     /* den' = 2 s + b */
    double q = dr * dr + di * di;
    double rr = dr / q, ri = -di / q;                                /* 1/den */
    double ur = er * rr - ei * ri, ui = er * ri + ei * rr;           /* den'/den */
    double vr = ur * rr - ui * ri, vi = ur * ri + ui * rr;           /* u r */
    t->q[i] = q, t->rr[i] = rr, t->ri[i] = ri, t->ur[i] = ur, t->ui[i] = ui, t->r2r[i] = -vr, t->r2i[i] = -vi;
}

void fiv_modal_terms_scalar(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                            double si)
{
    t->lo = lo, t->hi = hi;
    for (long j = lo; j < hi; j++) one_mode(t, j - lo, b[j], w2[j], sr, si);
}

#if defined(__GNUC__)
#define NATIVE_W FIV_NATIVE_W /* the build's own vectors (vec_native.h) */
typedef fiv_native_v native_v;

/* The vector body, one function per width V (type VT): modes lo .. lo + count - 1, count a multiple of V,
 * the same expressions as one_mode lane by lane. */
#define TERMS_BODY(VT, V)                                                                                 \
    VT vsr = sr - (VT){0}, vsi = si - (VT){0};                                                          \
    for (long k = 0; k < count; k += (V)) {                                                             \
        VT b, w2;                                                                                        \
        memcpy(&b, bb + lo + k, sizeof b);                                                               \
        memcpy(&w2, ww + lo + k, sizeof w2);                                                             \
        VT tr = vsr + b, ti = vsi;                                                                       \
        VT dr = tr * vsr - ti * vsi, di = tr * vsi + ti * vsr;                                           \
        dr = dr + w2;                                                                                    \
        VT er = 2 * vsr, ei = 2 * vsi;                                                                   \
        er = er + b;                                                                                     \
        VT q = dr * dr + di * di;                                                                        \
        VT rr = dr / q, ri = -di / q;                                                                    \
        VT ur = er * rr - ei * ri, ui = er * ri + ei * rr;                                               \
        VT vr = ur * rr - ui * ri, vi = ur * ri + ui * rr;                                               \
        vr = -vr, vi = -vi;                                                                              \
        memcpy(t->q + k, &q, sizeof q), memcpy(t->rr + k, &rr, sizeof rr), memcpy(t->ri + k, &ri, sizeof ri); \
        memcpy(t->ur + k, &ur, sizeof ur), memcpy(t->ui + k, &ui, sizeof ui);                            \
        memcpy(t->r2r + k, &vr, sizeof vr), memcpy(t->r2i + k, &vi, sizeof vi);                          \
    }

static void terms_native(fiv_modal_terms_t *t, const double *bb, const double *ww, long lo, long count, double sr,
                         double si)
{
    TERMS_BODY(native_v, NATIVE_W)
}

#if defined(FIV_HAVE_TARGET_AVX512)
typedef double wide_v __attribute__((vector_size(8 * sizeof(double))));
__attribute__((target("avx512f"))) static void terms_avx512(fiv_modal_terms_t *t, const double *bb, const double *ww,
                                                            long lo, long count, double sr, double si)
{
    TERMS_BODY(wide_v, 8)
}
#define HAVE_AVX512() __builtin_cpu_supports("avx512f")
#else
#define terms_avx512 terms_native
#define HAVE_AVX512() 0
#endif

static void terms(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr, double si,
                  int wide)
{
    long count = (hi - lo) - (hi - lo) % 8; /* whole groups of 8 lanes in vectors, the rest one by one */
    t->lo = lo, t->hi = hi;
    if (wide) terms_avx512(t, b, w2, lo, count, sr, si);
    else terms_native(t, b, w2, lo, count, sr, si);
    for (long j = lo + count; j < hi; j++) one_mode(t, j - lo, b[j], w2[j], sr, si);
}

void fiv_modal_terms_d(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                       double si)
{
    terms(t, b, w2, lo, hi, sr, si, HAVE_AVX512());
}

void fiv_modal_terms_native(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                            double si)
{
    terms(t, b, w2, lo, hi, sr, si, 0);
}
#else
void fiv_modal_terms_d(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                       double si)
{
    fiv_modal_terms_scalar(t, b, w2, lo, hi, sr, si);
}

void fiv_modal_terms_native(fiv_modal_terms_t *t, const double *b, const double *w2, long lo, long hi, double sr,
                            double si)
{
    fiv_modal_terms_scalar(t, b, w2, lo, hi, sr, si);
}
#endif
