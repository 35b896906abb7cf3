/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A program that links fiv_perturb_run (the part of libfiv that runs OpenMP threads): statically
 * linked, it needs OpenMP's flags, which fiv.pc (Libs.private) and fiv::fiv_static carry. */
#include <fiv.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    int (*volatile run)(fiv_perturb_t *, const fiv_model_t *, fiv_func_t, const fiv_perturb_opts_t *, fiv_err_t *) =
        fiv_perturb_run;
    int same = strcmp(fiv_version(), FIV_VERSION_STRING) == 0;
    printf("fiv %s (headers %d.%d.%d), fiv_perturb_run %s\n", fiv_version(), FIV_VERSION_MAJOR, FIV_VERSION_MINOR,
           FIV_VERSION_PATCH, run ? "linked" : "missing");
    return same && run ? 0 : 1;
}
