/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The build's own vector of doubles in GCC's and Clang's vector types (two doubles, four with AVX), for
 * the kernels that also carry an AVX-512 form taken at run time (src/engine/aberth_sum.c,
 * src/eval/modal_terms.c). A type wider than the registers would be split by the compiler through
 * memory, several times slower than the plain loop. */
#ifndef FIV_VEC_NATIVE_H
#define FIV_VEC_NATIVE_H

#if defined(__GNUC__)
#if defined(__AVX__)
#define FIV_NATIVE_W 4
#else
#define FIV_NATIVE_W 2
#endif
typedef double fiv_native_v __attribute__((vector_size(FIV_NATIVE_W * sizeof(double))));
#endif

#endif
