/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the files of the Python module fiv share (python/): the conversions between Python objects and the
 * plain-data entry points (fiv/plain.h), the result types, and the runner that releases the GIL. */
#ifndef FIVPY_H
#define FIVPY_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "fiv/plain.h"

/* The library's failure as a Python exception: ValueError for bad input, MemoryError for memory,
 * ArithmeticError for a numerical limit, KeyboardInterrupt for a cancelled solve; the message is the
 * library's one line. Returns NULL. */
PyObject *fivpy_raise(int rc, const fiv_err_t *err);

/* fn(arg) on a thread of its own, the GIL released, while this thread waits and looks at Python's signal
 * handlers every 50 ms: on Ctrl-C *cancel is set (the engine then stops at its next sweep), the work is
 * waited for, and -1 is returned with KeyboardInterrupt (or the handler's exception) set. 0 when fn ran
 * to its end uninterrupted. */
int fivpy_run(void (*fn)(void *), void *arg, volatile int *cancel);

/* A polynomial from a Python sequence or numpy array of coefficients (int, Fraction, Decimal, decimal
 * str, float at its exact value, complex). NULL with an exception set. */
fiv_plain_poly_t *fivpy_poly(PyObject *coeffs, int descending);
/* Values (complex, floats) as doubles: *re and *im malloc'ed, n of them; -1 with an exception set. */
int fivpy_values(PyObject *obj, double **re, double **im, long *n);
/* A model parameter's text: str as given, int exactly, float as its shortest repr (the decimal typed),
 * Decimal as str; None gives NULL text and 0. -1 with an exception set (keep: a reference to free). */
int fivpy_param_text(PyObject *obj, const char *name, const char **text, PyObject **keep);

/* The result objects. */
PyObject *fivpy_roots_result(const fiv_plain_roots_t *r);
PyObject *fivpy_cert_result(const fiv_plain_cert_t *c);
PyObject *fivpy_perturb_result(const fiv_plain_perturb_t *p);
PyObject *fivpy_boundary_result(const fiv_plain_boundary_t *b);
int fivpy_results_init(PyObject *module);

/* A roots or certify job on the worker thread: of the polynomial p, or of the model m with its options a. */
typedef struct {
    const fiv_plain_poly_t *p;
    const fiv_plain_model_t *m;
    const fiv_plain_model_args_t *a;
    fiv_plain_opts_t o;          /* roots: digits, method, cancel */
    const double *re, *im;       /* certify: the n values */
    long n;
    fiv_plain_roots_t *roots;
    fiv_plain_cert_t *cert;
    fiv_err_t err;
    int rc;
} fivpy_job_t;
void fivpy_roots_work(void *job);
void fivpy_cert_work(void *job);

/* A roots or certify job's end: the result object, the library's error raised, or NULL after an interrupt;
 * out is freed either way. */
PyObject *fivpy_roots_finish(int interrupted, int rc, fiv_plain_roots_t *out, const fiv_err_t *err);
PyObject *fivpy_cert_finish(int interrupted, int rc, fiv_plain_cert_t *out, const fiv_err_t *err);

/* The Model type. */
int fivpy_model_init(PyObject *module);

#endif
