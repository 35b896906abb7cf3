/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluators: the ways to evaluate p that the one Aberth engine asks for p, p' and a bound on the
 * error (eval.h, the interface below both; eval_poly.c, eval_modal.c and the modal sums, the factory
 * evaluator.c). Here the interface's one function. */
#include "fiv/eval.h"

#include <string.h>

void fiv_eval_clear(fiv_eval_t *ev)
{
    if (ev->free && ev->ctx) ev->free(ev->ctx);
    memset(ev, 0, sizeof *ev);
}
