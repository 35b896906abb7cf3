/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmark's deterministic generator (xorshift64*): the same numbers from the same seed on every
 * machine, so that every run benchmarks the same inputs. */
#ifndef FIV_BENCH_XORSHIFT_H
#define FIV_BENCH_XORSHIFT_H

#include <stdint.h>

typedef struct {
    uint64_t s;
} bench_rng_t;

static inline double bench_uniform(bench_rng_t *r) /* [0, 1) */
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return (double)((r->s * 2685821657736338717ULL) >> 11) * 0x1p-53;
}

static inline void bench_rng_init(bench_rng_t *r, unsigned long seed)
{
    r->s = seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL;
    for (int i = 0; i < 8; i++) bench_uniform(r);
}

#endif
