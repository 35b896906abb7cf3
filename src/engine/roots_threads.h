/* SPDX-License-Identifier: GPL-3.0-or-later */
/* When the engine's stages use a thread team: the costs the rule (core/thread_rule.h) estimates work from.
 *
 * A parallel region is not free, and on a machine whose cores are shared with other processes it can
 * cost far more than its set-up. Its end is a barrier that every thread of the team must reach: when
 * another process holds the second core, the first thread waits for the second to be scheduled (a
 * scheduler time slice, milliseconds). After the region libgomp's idle thread spins, by default,
 * before it sleeps (measured here: about 5.6 ms of CPU after each region; libgomp reads its wait
 * policy from the environment at load time, so a library cannot change it). Measured on MPSolve's
 * kir1_10 (degree 44, 320 bits) on a 2-core machine under a load of about 2.5: 14 regions of about
 * 1.6 ms of work each took 18 ms each with two threads, and the whole process 5x its one-thread time.
 *
 * So a team is used only for a region whose serial work covers those costs many times over: at least
 * FIV_THREADS_MIN_NS estimated nanoseconds. The regions that reach it are few (the large degrees'
 * sweeps, fused so that one region holds a sweep's evaluations and steps), and the idle spin after
 * each is then a few per cent of the work it shared. Work is estimated from the terms a region
 * evaluates (points x degree) and a measured cost per term in each arithmetic; the estimates are
 * deliberately round: the rule needs the order of magnitude, not the digits. */
#ifndef FIV_ROOTS_THREADS_H
#define FIV_ROOTS_THREADS_H

#include <mpfr.h>

#include "fiv/eval.h"
#include "thread_rule.h"

/* measured costs of one term (one point x one coefficient, or one point x one other root) */
#define FIV_NS_TERM_DOUBLE 3.0   /* complex double: an evaluator's term (a Horner step with its noise sum,
                                  * 3.4 ns; the modal form, per unit of degree, 3.0) */
#define FIV_NS_TERM_ABERTH 0.3   /* one term of the double Aberth sum (aberth_sum.c: 0.15 with AVX-512) */
#define FIV_NS_TERM_DISC 5.0     /* a disc radius's product term (a distance's lower bound, frexp) */
#define FIV_NS_TERM_DD 20.0      /* double-double ball Horner step, disc product term */
#define FIV_NS_TERM_MP_LIMB 80.0 /* MPC Horner step, per 64-bit limb (about 100 ns at 64 bits, 400 at 384) */

/* The serial work of points x terms in double (evaluations; Aberth sums), double-double, or MPFR at
 * prec bits. */
static inline double fiv_work_double(long points, long terms)
{
    return (double)points * (double)terms * FIV_NS_TERM_DOUBLE;
}
static inline double fiv_work_aberth(long points, long terms)
{
    return (double)points * (double)terms * FIV_NS_TERM_ABERTH;
}
static inline double fiv_work_disc(long points, long terms)
{
    return (double)points * (double)terms * FIV_NS_TERM_DISC;
}
static inline double fiv_work_dd(long points, long terms)
{
    return (double)points * (double)terms * FIV_NS_TERM_DD;
}
static inline double fiv_work_mp(long points, long terms, mpfr_prec_t prec)
{
    return (double)points * (double)terms * (double)((prec + 63) / 64) * FIV_NS_TERM_MP_LIMB;
}

/* The terms one double or double-double evaluation of ev costs at degree n (its eval_terms, else n). */
static inline long fiv_eval_terms(const fiv_eval_t *ev, long n)
{
    return ev->eval_terms > 0 ? ev->eval_terms : n;
}

#endif
