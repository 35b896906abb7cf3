/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A block of samples computed by threads (sweep.h): each sample alone, in any order, checkpointed as
 * it completes; the slots keep sample order. */
#include <stdlib.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sweep_internal.h"

int fiv_sweep_threads(int threads)
{
#ifdef _OPENMP
    return threads > 0 ? threads : omp_get_max_threads();
#else
    (void)threads;
    return 1;
#endif
}

int fiv_sweep_run_block(fiv_sweep_sample_t *slots, long lo, long hi, const fiv_sweep_plan_t *p, int threads,
                        fiv_sweep_ckpt_t *ck, fiv_sweep_progress_t progress, void *ctx, fiv_err_t *err)
{
    long todo = 0, done = 0;
    for (long k = lo; k < hi; k++) todo += slots[k - lo].n < 0;
    int rc = FIV_OK; /* the first failure, kept under the critical section */
    int nt = fiv_sweep_threads(threads);
#pragma omp parallel num_threads(nt)
    {
#pragma omp for schedule(dynamic, 1)
        for (long k = lo; k < hi; k++) {
            int stop;
#pragma omp atomic read
            stop = rc;
            if (stop || slots[k - lo].n >= 0) continue;
            fiv_err_t e;
            fiv_sweep_sample_t s;
            char *line = NULL;
            size_t len = 0;
            int r = fiv_sweep_sample_run(&s, p, k, &e);
            if (!r) {
                r = fiv_sweep_record_format(&line, &len, &s, &e);
                if (r) fiv_sweep_sample_clear(&s);
            }
#pragma omp critical(fiv_sweep_block)
            {
                if (!r && ck) r = fiv_sweep_ckpt_append(ck, line, len, &e);
                if (r && !rc) {
                    *err = e;
#pragma omp atomic write
                    rc = r;
                }
                if (!r) {
                    slots[k - lo] = s;
                    done++;
                    if (progress) progress(ctx, done, todo);
                } else if (line) {
                    fiv_sweep_sample_clear(&s);
                }
            }
            free(line);
        }
        mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    }
    return rc;
}
