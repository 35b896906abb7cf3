/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The synthetic modal models of the benchmark: tables shaped like the paper's Table 1, with any
 * number of modes, so that p_E1 = E1 P^2 runs through degrees 4N + 1 = 65, 129, 257, 513.
 *
 * How a table of N modes is made (deterministic: xorshift64* from the seed, so every run and every
 * machine benchmarks the same polynomials; `fivbench --gen-modal N` prints the CSV, which
 * `fiv roots --model FILE` reads):
 *  - the band grows with the number of modes at Table 1's modal density: 20 Hz to
 *    f_max = 12.5 kHz * N / 16 (Table 1: 16 modes, 20 Hz .. 12.4 kHz);
 *  - a quarter of the modes (at least one) are pin modes, log-spaced over the band starting at
 *    20 Hz, each jittered within its slot: the pin is stiff, its modes spread out with frequency;
 *  - the others are disc modes, evenly spaced from 150 Hz to f_max, jittered within their slots;
 *  - disc modes at the contact: a11 in [0.05, 2.25], a12 = 0, a22 in [0.01, 0.90] (1/kg), as Table 1's;
 *    a22 >= 0.01 keeps every disc mode of rank two, so E1 keeps its double poles (no exact factors);
 *  - pin modes have one mode shape: a11 in [0.05, 8.30], a22 in [1, 75], a12 = +-sqrt(a11 a22);
 *  - every product is printed with two decimals, as Table 1 prints them, so the pin modes are rank
 *    one only up to that rounding (Table 1's pin2..pin4 are too); frequencies in whole Hz, distinct.
 * The contact parameters are the benchmark's (fivbench.c), the paper's E1: kn = kt = 2e6 N/m,
 * epsN0 = 10 N s/m, zeta = 0.005, mu = 0.5. */
#include "gen_modal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xorshift.h"

typedef struct {
    int pin, number;
    long f;
    double a11, a12, a22;
} mode_t_;

static int cmp_f(const void *a, const void *b)
{
    const mode_t_ *x = a, *y = b;
    return (x->f > y->f) - (x->f < y->f);
}

char *bench_gen_modal_csv(long n, unsigned long seed)
{
    if (n < 2) n = 2;
    bench_rng_t r;
    bench_rng_init(&r, seed);
    long npin = n / 4 > 0 ? n / 4 : 1, ndisc = n - npin;
    double fmax = 12500.0 * (double)n / 16.0, flo = 20.0, fdisc = 150.0;
    mode_t_ *m = calloc((size_t)n, sizeof *m);
    for (long k = 0; k < npin; k++) {
        mode_t_ *x = &m[k];
        x->pin = 1;
        x->f = lround(flo * pow(fmax / flo, ((double)k + (k ? 0.8 * bench_uniform(&r) : 0.0)) / (double)npin));
        x->a11 = 0.05 + 8.25 * bench_uniform(&r);
        x->a22 = 1.0 + 74.0 * bench_uniform(&r);
        x->a12 = (bench_uniform(&r) < 0.5 ? -1 : 1) * sqrt(x->a11 * x->a22);
    }
    for (long k = 0; k < ndisc; k++) {
        mode_t_ *x = &m[npin + k];
        x->pin = 0;
        x->f = lround(fdisc + (fmax - fdisc) * ((double)k + 0.1 + 0.8 * bench_uniform(&r)) / (double)ndisc);
        x->a11 = 0.05 + 2.20 * bench_uniform(&r);
        x->a12 = 0;
        x->a22 = 0.01 + 0.89 * bench_uniform(&r);
    }
    qsort(m, (size_t)n, sizeof *m, cmp_f);
    for (long k = 1; k < n; k++)
        if (m[k].f <= m[k - 1].f) m[k].f = m[k - 1].f + 1; /* distinct, still ascending */
    int pins = 0, discs = 0;
    for (long k = 0; k < n; k++) m[k].number = m[k].pin ? ++pins : ++discs;
    size_t cap = 256 + (size_t)n * 96, len = 0;
    char *out = malloc(cap);
    len += (size_t)snprintf(out + len, cap - len,
                            "# Synthetic modal table for fivbench: %ld modes (%ld pin, %ld disc), seed %lu.\n"
                            "# Made by bench/gen_modal.c (see its header for how); 20 Hz .. %.0f Hz.\n"
                            "subsystem,mode,freq_hz,a11,a12,a22\n",
                            n, npin, ndisc, seed, fmax);
    for (long k = 0; k < n; k++)
        len += (size_t)snprintf(out + len, cap - len, "%s,%d,%ld,%.2f,%.2f,%.2f\n", m[k].pin ? "pin" : "disc",
                                m[k].number, m[k].f, m[k].a11, m[k].a12, m[k].a22);
    free(m);
    return out;
}
