/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one rule for when the library uses a thread team, below every layer that runs one (the engine's
 * stages, the expansion of the characteristic polynomial). Why the threshold is so high is told in
 * engine/roots_threads.h, with the measured costs the engine estimates its regions' work from: a region
 * must cover the barrier's wait for a second thread on a shared machine, and libgomp's idle spin after
 * it, many times over. */
#ifndef FIV_THREAD_RULE_H
#define FIV_THREAD_RULE_H

#ifdef _OPENMP
#include <omp.h>
#endif

/* the least serial work (ns) a region shares among threads: several scheduler time slices */
#define FIV_THREADS_MIN_NS 20e6

/* Whether a region of about work_ns nanoseconds of serial work pays for `threads` threads. */
static inline int fiv_threads_pay(int threads, double work_ns)
{
    return threads > 1 && work_ns >= FIV_THREADS_MIN_NS;
}

/* The same for the threads OpenMP gives a region now (a caller with no thread option of its own). */
static inline int fiv_threads_pay_now(double work_ns)
{
#ifdef _OPENMP
    return fiv_threads_pay(omp_get_max_threads(), work_ns);
#else
    return fiv_threads_pay(1, work_ns);
#endif
}

#endif
