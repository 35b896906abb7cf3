/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A model with one named parameter changed (model_vary.h): the parameter found in the table (params.c), the
 * model built again (model.c). Above both, so that the table need not know how a model is built. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "fiv/model_vary.h"

/* f.MODE, a factor on one mode's frequency, has no number in the contact (its offset is -1). */
static int mode_factor(const fiv_param_t *p) { return p->offset < 0; }
#define ZETA_OFFSET ((long)offsetof(fiv_contact_t, zeta))

int fiv_model_vary(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, fiv_err_t *err)
{
    const fiv_param_t *p = fiv_param_find(name);
    if (!p) return fiv_err_set(err, FIV_EINPUT, "--vary: unknown parameter '%.40s'", name);
    fiv_contact_t c = src->c;
    size_t j = 0;
    if (mode_factor(p)) {
        while (j < src->table.n && strcmp(src->table.modes[j].name, name + 2)) j++;
        if (j == src->table.n) return fiv_err_set(err, FIV_EINPUT, "--vary: no mode '%.30s' in the model", name + 2);
    } else {
        fiv_num_from_double(fiv_param_num(p, &c), value);
    }
    int rc = fiv_model_init(dst, &src->table, &c, err);
    if (rc) return rc;
    dst->reduced_poles = src->reduced_poles;
    if (mode_factor(p)) fiv_num_from_double(&dst->table.modes[j].f_hz, dst->table.modes[j].f_hz.d * value);
    else if (p->offset == ZETA_OFFSET) /* the uniform damping varied is every mode's */
        for (size_t q = 0; q < dst->table.n; q++) dst->table.modes[q].zeta = c.zeta;
    return FIV_OK;
}

int fiv_model_vary_tied(fiv_model_t *dst, const fiv_model_t *src, const char *name, double value, int tie,
                        fiv_err_t *err)
{
    int rc = fiv_model_vary(dst, src, name, value, err);
    const fiv_param_t *follower = tie ? fiv_param_follower(name) : NULL;
    if (!rc && follower) fiv_num_from_double(fiv_param_num(follower, &dst->c), value);
    return rc;
}

double fiv_model_param(const fiv_model_t *m, const char *name)
{
    const fiv_param_t *p = fiv_param_find(name);
    if (!p) return NAN;
    if (mode_factor(p)) return 1;
    if (p->offset == ZETA_OFFSET) return m->table.n ? m->table.modes[0].zeta.d : m->c.zeta.d;
    return fiv_param_num_const(p, &m->c)->d;
}
