/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the plain-data entry points (fiv/plain.h) share inside the library. */
#ifndef FIV_PLAIN_INTERNAL_H
#define FIV_PLAIN_INTERNAL_H

#include "fiv/plain.h"
#include "fiv/qpoly.h"
#include "fiv/certify.h"
#include "fiv/model.h"
#include "fiv/region.h"
#include "fiv/solve.h"

struct fiv_plain_poly {
    fiv_qpoly_t q;
};

/* The roots result of a solution s solved at digits (s is left as it was): with a region (not NULL) only the
 * rows fiv roots --region prints, the others counted in region_out. FIV_OK or FIV_ENOMEM. */
int fiv_plain_roots_of(fiv_plain_roots_t **out, const fiv_solution_t *s, long digits, const fiv_region_t *region,
                       fiv_err_t *err);
/* o (NULL: the defaults) as the engine's options and the method, and o's region parsed into *region
 * (*has_region nonzero; ro points at it, so it must outlive the solve); FIV_EINPUT for a bad digits, method
 * or region. */
int fiv_plain_engine_opts(fiv_roots_opts_t *ro, fiv_method_t *method, fiv_region_t *region, int *has_region,
                          const fiv_plain_opts_t *o, fiv_err_t *err);
/* The certify result of c (rows, counts, true roots as doubles). FIV_OK or FIV_ENOMEM. */
int fiv_plain_cert_of(fiv_plain_cert_t **out, const fiv_cert_t *c, fiv_err_t *err);
/* *z: n values as 53-bit mpc numbers (exact). FIV_EINPUT for none or a value not finite, FIV_ENOMEM. */
int fiv_plain_values(mpc_t **z, const double *re, const double *im, long n, fiv_err_t *err);
void fiv_plain_values_free(mpc_t *z, long n);

/* The model of a's options (NULL: the defaults) over m's table, as the program's model options build one,
 * and its characteristic function. */
int fiv_plain_model_of(fiv_model_t *out, fiv_func_t *f, const fiv_plain_model_t *m, const fiv_plain_model_args_t *a,
                       fiv_err_t *err);

#endif
