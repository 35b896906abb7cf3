/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pieces of the sweep module shared by its files (sweep.h), not part of the public API. */
#ifndef FIV_SWEEP_INTERNAL_H
#define FIV_SWEEP_INTERNAL_H

#include <stddef.h>
#include "fiv/model_vary.h"
#include "fiv/sweep.h"

/* FNV-1a, 64 bits: the plan's fingerprint and each record's checksum (against torn or damaged lines,
 * not against an adversary). */
unsigned long long fiv_sweep_hash(unsigned long long h, const void *data, size_t n);
#define FIV_SWEEP_HASH_INIT 0xcbf29ce484222325ULL

/* The model with parameter p of the plan at values[p] for every p (fiv_model_vary in turn). */
int fiv_sweep_model_at(fiv_model_t *out, const fiv_sweep_plan_t *p, const double *values, fiv_err_t *err);

/* How far parameter q of the plan is from the centre at value v, in the units of its dz/dtheta (for
 * f.MODE, a factor relative to the centre's frequency). */
double fiv_sweep_offset(const fiv_sweep_plan_t *p, long q, double v);

#endif
