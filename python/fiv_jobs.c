/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The solves behind fiv.roots, fiv.certify and Model's methods: the work a job does without the GIL
 * (fivpy_run), and what becomes of its result: the Python object, the library's error, or nothing after
 * an interrupt. Below both fiv_module.c and fiv_model.c, which share them. */
#include "fivpy.h"

void fivpy_roots_work(void *arg)
{
    fivpy_job_t *j = arg;
    j->rc = j->m ? fiv_plain_model_roots(&j->roots, j->m, j->a, &j->o, &j->err) : fiv_plain_roots(&j->roots, j->p, &j->o, &j->err);
}

void fivpy_cert_work(void *arg)
{
    fivpy_job_t *j = arg;
    j->rc = j->m ? fiv_plain_model_certify(&j->cert, j->m, j->a, j->re, j->im, j->n, j->o.cancel, &j->err)
                 : fiv_plain_certify(&j->cert, j->p, j->re, j->im, j->n, j->o.cancel, &j->err);
}

/* The result of a job: the Python object, or the library's error, or the interrupt (freeing out). */
PyObject *fivpy_roots_finish(int interrupted, int rc, fiv_plain_roots_t *out, const fiv_err_t *err)
{
    PyObject *res = NULL;
    if (!interrupted && rc) fivpy_raise(rc, err);
    else if (!interrupted) res = fivpy_roots_result(out);
    fiv_plain_roots_free(out);
    return res;
}

PyObject *fivpy_cert_finish(int interrupted, int rc, fiv_plain_cert_t *out, const fiv_err_t *err)
{
    PyObject *res = NULL;
    if (!interrupted && rc) fivpy_raise(rc, err);
    else if (!interrupted) res = fivpy_cert_result(out);
    fiv_plain_cert_free(out);
    return res;
}
