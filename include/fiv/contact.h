/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The contact's parameters and the characteristic functions: the types that both the model (model.h)
 * and the parameter table (params.h) are written in, in their own header below both. */
#ifndef FIV_CONTACT_H
#define FIV_CONTACT_H

#include "fiv/num.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { FIV_FUNC_D = 0, FIV_FUNC_E1 = 1, FIV_FUNC_E2 = 2 } fiv_func_t;

typedef struct {
    fiv_num_t mu;        /* friction coefficient: > 0 clockwise, < 0 anticlockwise */
    fiv_num_t kn, kt;    /* contact stiffness, N/m, > 0; is_inf means rigid (1/k = 0) */
    fiv_num_t epsN0;     /* velocity gradient of friction times preload, N s/m, >= 0 */
    fiv_num_t zeta;      /* uniform damping factor for modes without their own */
} fiv_contact_t;

#ifdef __cplusplus
}
#endif

#endif
