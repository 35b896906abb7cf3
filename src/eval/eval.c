/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluator interface's one function (eval.h). */
#include "fiv/eval.h"

#include <string.h>

void fiv_eval_clear(fiv_eval_t *ev)
{
    if (ev->free && ev->ctx) ev->free(ev->ctx);
    memset(ev, 0, sizeof *ev);
}
