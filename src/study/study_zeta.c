/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv study: where a model's stability changes with the unknown damping, uniform zeta over [0, 0.02],
 * from the boundary call (boundary.h), for the conditional conclusions. */
#include <stdlib.h>
#include <string.h>

#include "study_util.h"

void study_zeta_crossings(study_t *s, study_crossings_t *c, fiv_func_t f, double mu, const char *kn, const char *eps)
{
    memset(c, 0, sizeof *c);
    (void)s, (void)f, (void)mu, (void)kn, (void)eps;
}
