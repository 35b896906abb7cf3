/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Python objects to the plain-data entry points and back (fivpy.h): coefficients read exactly, values as
 * doubles, errors as exceptions, and the worker thread that lets a solve run with the GIL released and
 * stop on Ctrl-C. */
#include "fivpy.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <time.h>

#define NO_IMPORT_ARRAY
#define PY_ARRAY_UNIQUE_SYMBOL fivpy_ARRAY_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include "fiv/polyio.h"

PyObject *fivpy_raise(int rc, const fiv_err_t *err)
{
    const char *msg = err && err->msg[0] ? err->msg : fiv_strerror(rc);
    PyObject *type = rc == FIV_ENOMEM ? PyExc_MemoryError
                     : rc == FIV_ENUM ? PyExc_ArithmeticError
                     : rc == FIV_ECANCEL ? PyExc_KeyboardInterrupt
                                         : PyExc_ValueError;
    PyErr_SetString(type, msg);
    return NULL;
}

/* ---- the worker ---- */

typedef struct {
    void (*fn)(void *);
    void *arg;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int done;
} job_t;

static void *job_main(void *p)
{
    job_t *j = p;
    j->fn(j->arg);
    pthread_mutex_lock(&j->mu);
    j->done = 1;
    pthread_cond_signal(&j->cv);
    pthread_mutex_unlock(&j->mu);
    return NULL;
}

/* Waits up to 50 ms for the job; 1 when it is done. */
static int wait_a_while(job_t *j)
{
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    t.tv_nsec += 50 * 1000 * 1000;
    if (t.tv_nsec >= 1000000000L) t.tv_sec++, t.tv_nsec -= 1000000000L;
    pthread_mutex_lock(&j->mu);
    if (!j->done) pthread_cond_timedwait(&j->cv, &j->mu, &t);
    int done = j->done;
    pthread_mutex_unlock(&j->mu);
    return done;
}

int fivpy_run(void (*fn)(void *), void *arg, volatile int *cancel)
{
    job_t j = {.fn = fn, .arg = arg, .done = 0};
    pthread_mutex_init(&j.mu, NULL);
    pthread_cond_init(&j.cv, NULL);
    /* the worker (and the OpenMP threads it starts) block every signal, so that Ctrl-C reaches this thread,
     * where Python's handler runs */
    sigset_t all, old;
    sigfillset(&all);
    pthread_t t;
    int started;
    Py_BEGIN_ALLOW_THREADS
    pthread_sigmask(SIG_SETMASK, &all, &old);
    started = pthread_create(&t, NULL, job_main, &j) == 0;
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (!started) fn(arg); /* no thread to spare: run here, the GIL still released, not interruptible */
    Py_END_ALLOW_THREADS
    int interrupted = 0;
    for (int done = !started; !done;) {
        Py_BEGIN_ALLOW_THREADS
        done = wait_a_while(&j);
        Py_END_ALLOW_THREADS
        if (!done && !interrupted && PyErr_CheckSignals() < 0) {
            interrupted = 1;
            *cancel = 1;
        }
    }
    if (started) {
        Py_BEGIN_ALLOW_THREADS
        pthread_join(t, NULL);
        Py_END_ALLOW_THREADS
    }
    pthread_cond_destroy(&j.cv);
    pthread_mutex_destroy(&j.mu);
    if (!interrupted && PyErr_CheckSignals() < 0) interrupted = 1; /* a Ctrl-C in the last 50 ms */
    return interrupted ? -1 : 0;
}

/* ---- coefficients ---- */

/* "p/q" of a number with as_integer_ratio (float at its exact value, Fraction, Decimal), new reference. */
static PyObject *ratio_text(PyObject *x, Py_ssize_t k, const char *part)
{
    if (PyFloat_Check(x) && !isfinite(PyFloat_AS_DOUBLE(x))) {
        double v = PyFloat_AS_DOUBLE(x);
        return PyErr_Format(PyExc_ValueError, "coefficient %zd (%s part): %s is not a finite number", k, part,
                            isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    }
    PyObject *r = PyObject_CallMethod(x, "as_integer_ratio", NULL);
    if (!r) {
        if (PyErr_ExceptionMatches(PyExc_ValueError) || PyErr_ExceptionMatches(PyExc_OverflowError)) {
            PyErr_Clear();
            return PyErr_Format(PyExc_ValueError, "coefficient %zd (%s part): %R is not a finite number", k, part, x);
        }
        return NULL;
    }
    PyObject *text = NULL;
    if (PyTuple_Check(r) && PyTuple_GET_SIZE(r) == 2)
        text = PyUnicode_FromFormat("%S/%S", PyTuple_GET_ITEM(r, 0), PyTuple_GET_ITEM(r, 1));
    else PyErr_Format(PyExc_TypeError, "coefficient %zd: as_integer_ratio() did not give two integers", k);
    Py_DECREF(r);
    return text;
}

/* The exact text of one real number (int, str, float, Fraction, Decimal, numpy scalar), new reference. */
static PyObject *real_text(PyObject *x, Py_ssize_t k, const char *part)
{
    if (PyBool_Check(x))
        return PyErr_Format(PyExc_TypeError, "coefficient %zd: a bool is not a coefficient", k);
    if (PyUnicode_Check(x)) return Py_NewRef(x);
    if (PyLong_Check(x)) return PyObject_Str(x);
    if (!PyFloat_Check(x) && PyIndex_Check(x)) { /* numpy's integers */
        PyObject *i = PyNumber_Index(x);
        PyObject *t = i ? PyObject_Str(i) : NULL;
        Py_XDECREF(i);
        return t;
    }
    if (PyObject_HasAttrString(x, "as_integer_ratio")) return ratio_text(x, k, part);
    return PyErr_Format(PyExc_TypeError,
                        "coefficient %zd: %.80s is not a number fiv reads exactly (int, Fraction, Decimal, a decimal "
                        "str, float or complex)",
                        k, Py_TYPE(x)->tp_name);
}

/* Coefficient k into re[k], im[k] (new references; im[k] NULL when real), *nonzero_im set by a complex
 * one with a nonzero imaginary part. */
static int coef_texts(PyObject *x, Py_ssize_t k, PyObject **re, PyObject **im, int *nonzero_im)
{
    *im = NULL;
    if (PyComplex_Check(x) || PyArray_IsScalar(x, ComplexFloating)) {
        Py_complex c = PyComplex_AsCComplex(x);
        if (PyErr_Occurred()) return -1;
        PyObject *r = PyFloat_FromDouble(c.real), *i = PyFloat_FromDouble(c.imag);
        *re = r ? ratio_text(r, k, "real") : NULL;
        *im = *re && i ? ratio_text(i, k, "imaginary") : NULL;
        Py_XDECREF(r);
        Py_XDECREF(i);
        if (!*re || !*im) {
            Py_CLEAR(*re);
            Py_CLEAR(*im);
            return -1;
        }
        *nonzero_im |= c.imag != 0;
        return 0;
    }
    *re = real_text(x, k, "real");
    return *re ? 0 : -1;
}

/* The texts of a list of coefficients, then the library's polynomial of them. */
static fiv_plain_poly_t *poly_of(PyObject *seq, int descending)
{
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    fiv_err_t err;
    fiv_plain_poly_t *p = NULL;
    PyObject **ro = PyMem_Calloc((size_t)n, sizeof *ro), **io = PyMem_Calloc((size_t)n, sizeof *io);
    const char **re = PyMem_Calloc((size_t)n, sizeof *re), **im = PyMem_Calloc((size_t)n, sizeof *im);
    int ok = ro && io && re && im, nonzero_im = 0;
    if (!ok) PyErr_NoMemory();
    for (Py_ssize_t k = 0; ok && k < n; k++) {
        ok = coef_texts(PySequence_Fast_GET_ITEM(seq, k), k, &ro[k], &io[k], &nonzero_im) == 0;
        if (ok) ok = (re[k] = PyUnicode_AsUTF8(ro[k])) != NULL;
        if (ok && io[k]) ok = (im[k] = PyUnicode_AsUTF8(io[k])) != NULL;
    }
    if (ok) {
        int rc = fiv_plain_poly_new(&p, re, nonzero_im ? im : NULL, (long)n, descending, &err);
        if (rc) fivpy_raise(rc, &err);
    }
    for (Py_ssize_t k = 0; ro && io && k < n; k++) {
        Py_XDECREF(ro[k]);
        Py_XDECREF(io[k]);
    }
    PyMem_Free(ro), PyMem_Free(io), PyMem_Free(re), PyMem_Free(im);
    return p;
}

fiv_plain_poly_t *fivpy_poly(PyObject *coeffs, int descending)
{
    if (PyUnicode_Check(coeffs) || PyBytes_Check(coeffs) || PyByteArray_Check(coeffs)) {
        PyErr_SetString(PyExc_TypeError, "coeffs: a sequence of coefficients, not a string");
        return NULL;
    }
    if (PyArray_Check(coeffs) && PyArray_NDIM((PyArrayObject *)coeffs) != 1) {
        PyErr_SetString(PyExc_TypeError, "coeffs: a one-dimensional array of coefficients");
        return NULL;
    }
    if (!PySequence_Check(coeffs)) { /* a dict or a set would give its keys in some order */
        PyErr_Format(PyExc_TypeError, "coeffs: a sequence or numpy array of coefficients, not %.80s",
                     Py_TYPE(coeffs)->tp_name);
        return NULL;
    }
    Py_ssize_t n = PySequence_Size(coeffs);
    if (n < 0) return NULL;
    if (n == 0 || n > FIV_DEGREE_MAX + 1) { /* the library's refusal, before any item is looked at */
        fiv_err_t err;
        fiv_plain_poly_t *none = NULL;
        fivpy_raise(fiv_plain_poly_new(&none, NULL, NULL, (long)n, descending, &err), &err);
        return NULL;
    }
    PyObject *seq = PySequence_Fast(coeffs, "coeffs: a sequence or numpy array of coefficients");
    if (!seq) return NULL;
    fiv_plain_poly_t *p = poly_of(seq, descending);
    Py_DECREF(seq);
    return p;
}

int fivpy_values(PyObject *obj, double **re, double **im, long *n)
{
    *re = *im = NULL;
    if (PyUnicode_Check(obj) || PyBytes_Check(obj)) {
        PyErr_SetString(PyExc_TypeError, "approx: a sequence of numbers, not a string");
        return -1;
    }
    PyArrayObject *a = (PyArrayObject *)PyArray_FROM_OTF(obj, NPY_COMPLEX128, NPY_ARRAY_IN_ARRAY | NPY_ARRAY_FORCECAST);
    if (!a) return -1;
    if (PyArray_NDIM(a) != 1) {
        Py_DECREF(a);
        PyErr_SetString(PyExc_TypeError, "approx: a one-dimensional sequence of numbers");
        return -1;
    }
    npy_intp m = PyArray_DIM(a, 0);
    const double *z = PyArray_DATA(a);
    *re = PyMem_Malloc(sizeof(double) * (size_t)(m > 0 ? m : 1));
    *im = PyMem_Malloc(sizeof(double) * (size_t)(m > 0 ? m : 1));
    if (!*re || !*im) {
        PyMem_Free(*re), PyMem_Free(*im);
        Py_DECREF(a);
        PyErr_NoMemory();
        return -1;
    }
    for (npy_intp i = 0; i < m; i++) (*re)[i] = z[2 * i], (*im)[i] = z[2 * i + 1];
    *n = (long)m;
    Py_DECREF(a);
    return 0;
}

int fivpy_param_text(PyObject *obj, const char *name, const char **text, PyObject **keep)
{
    *text = NULL;
    *keep = NULL;
    if (!obj || obj == Py_None) return 0;
    if (PyBool_Check(obj)) {
        PyErr_Format(PyExc_TypeError, "%s: a bool is not a parameter value", name);
        return -1;
    }
    if (PyUnicode_Check(obj)) *keep = Py_NewRef(obj);
    else if (PyFloat_Check(obj)) { /* the shortest decimal that reads back as this float: what was typed */
        char *r = PyOS_double_to_string(PyFloat_AS_DOUBLE(obj), 'r', 0, 0, NULL);
        *keep = r ? PyUnicode_FromString(r) : PyErr_NoMemory();
        PyMem_Free(r);
    } else if (PyLong_Check(obj) || PyIndex_Check(obj)) {
        PyObject *i = PyNumber_Index(obj);
        *keep = i ? PyObject_Str(i) : NULL;
        Py_XDECREF(i);
    } else if (PyObject_HasAttrString(obj, "as_tuple")) *keep = PyObject_Str(obj); /* decimal.Decimal */
    else {
        PyErr_Format(PyExc_TypeError, "%s: %.80s is not a number (str, int, float or Decimal)", name, Py_TYPE(obj)->tp_name);
        return -1;
    }
    if (!*keep || !(*text = PyUnicode_AsUTF8(*keep))) {
        Py_CLEAR(*keep);
        return -1;
    }
    return 0;
}
