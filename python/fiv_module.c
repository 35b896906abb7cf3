/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Python module fiv: certified roots of polynomials and of the friction models of Butlin & Woodhouse,
 * through the library's plain-data entry points (fiv/plain.h). fiv.roots and fiv.certify here, the Model
 * type in fiv_model.c, the solves both run in fiv_jobs.c, the result types in fiv_results.c. */
#include "fivpy.h"

#define PY_ARRAY_UNIQUE_SYMBOL fivpy_ARRAY_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include "fiv/version.h"

/* ---- fiv.roots ---- */

PyDoc_STRVAR(roots_doc,
"roots(coeffs, digits=16, method='auto', descending=False, region=None)\n"
"--\n\n"
"Every root of the polynomial with these coefficients, each with a certified disc.\n\n"
"coeffs: a sequence or 1-D numpy array, ascending powers (descending=True: highest power first, numpy's\n"
"order as np.poly and np.polyfit give it). Each coefficient is read exactly: int, fractions.Fraction,\n"
"decimal.Decimal, a decimal or 'p/q' str ('1.25e-3', '1/3'), float at its exact binary value, or complex\n"
"(its parts as floats); the polynomial is complex when some imaginary part is nonzero.\n"
"digits: significant digits each root is certified to (status 'ok'), 1..100000.\n"
"method: 'auto' (the exact coefficients), 'aberth', 'double' (the double-precision stage alone, its discs\n"
"still certified) or 'gsl' (GSL's companion-matrix roots, certified the same way).\n"
"region: None (every root), or only the roots whose disc meets a closed region of the s-plane, as fiv roots\n"
"--region R: 'right' (Re s >= 0), 'left', 'upper' (Im s >= 0), 'lower', 'inside' (|s| <= 1), 'outside',\n"
"'real', 'box:RE0,RE1,F0,F1' (RE0 <= Re s <= RE1, F0 <= Im s / 2 pi <= F1 Hz), or 'unstable' (fiv roots\n"
"--unstable: 'right', the roots not proven stable). The others, proven outside, are left out and counted in\n"
"the result's region_out. A bad region raises ValueError.\n\n"
"Returns a fiv.Roots: numpy arrays center (complex128), radius (float64: the disc about the double centre\n"
"holds the root), status, digits, cluster_size, stability, ... and the exact decimal texts of fiv roots'\n"
"CSV (re_text, im_text, radius_text, ...), rows in fiv roots' order. Bad input raises ValueError (or\n"
"TypeError for a wrong type) with the library's one-line message. The solve releases the GIL; Ctrl-C\n"
"stops it and raises KeyboardInterrupt.");

static PyObject *fiv_roots(PyObject *self, PyObject *args, PyObject *kw)
{
    (void)self;
    static char *names[] = {"coeffs", "digits", "method", "descending", "region", NULL};
    PyObject *coeffs;
    long digits = 16;
    const char *method = "auto", *region = NULL;
    int descending = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|lspz:roots", names, &coeffs, &digits, &method, &descending, &region))
        return NULL;
    fiv_plain_poly_t *p = fivpy_poly(coeffs, descending);
    if (!p) return NULL;
    volatile int cancel = 0;
    fivpy_job_t j = {.p = p};
    fiv_plain_opts_default(&j.o);
    j.o.digits = digits, j.o.method = method, j.o.cancel = &cancel, j.o.region = region;
    int interrupted = fivpy_run(fivpy_roots_work, &j, &cancel);
    fiv_plain_poly_free(p);
    return fivpy_roots_finish(interrupted, j.rc, j.roots, &j.err);
}

/* ---- fiv.certify ---- */

PyDoc_STRVAR(certify_doc,
"certify(coeffs, approx, descending=False)\n"
"--\n\n"
"fiv certify: judges another program's roots approx (a sequence or array of complex or real numbers, each\n"
"taken at its exact double value) against the certified roots of the polynomial coeffs (read exactly, as\n"
"for fiv.roots). Each value is matched to a true root of its own, closest pairs first; status 'ok',\n"
"'cluster', 'wrong' (fewer than 6 correct digits, or left over) or 'missing' (a root no value was matched\n"
"to). Returns a fiv.Certificate. Releases the GIL; Ctrl-C raises KeyboardInterrupt.");

static PyObject *fiv_certify(PyObject *self, PyObject *args, PyObject *kw)
{
    (void)self;
    static char *names[] = {"coeffs", "approx", "descending", NULL};
    PyObject *coeffs, *approx;
    int descending = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OO|p:certify", names, &coeffs, &approx, &descending)) return NULL;
    fiv_plain_poly_t *p = fivpy_poly(coeffs, descending);
    if (!p) return NULL;
    double *re, *im;
    long n;
    if (fivpy_values(approx, &re, &im, &n)) {
        fiv_plain_poly_free(p);
        return NULL;
    }
    volatile int cancel = 0;
    fivpy_job_t j = {.p = p, .re = re, .im = im, .n = n};
    j.o.cancel = &cancel;
    int interrupted = fivpy_run(fivpy_cert_work, &j, &cancel);
    fiv_plain_poly_free(p);
    PyMem_Free(re), PyMem_Free(im);
    return fivpy_cert_finish(interrupted, j.rc, j.cert, &j.err);
}

PyDoc_STRVAR(strerror_doc,
"strerror(code)\n--\n\nWhat a libfiv status code means (fiv_strerror): 0 success, 2 bad input, 3 out of memory,\n"
"4 a numerical limit, 5 cancelled.");

static PyObject *fiv_strerror_py(PyObject *self, PyObject *arg)
{
    (void)self;
    long code = PyLong_AsLong(arg);
    if (code == -1 && PyErr_Occurred()) return NULL;
    return PyUnicode_FromString(fiv_strerror((int)code));
}

static PyMethodDef methods[] = {
    {"roots", (PyCFunction)(void (*)(void))fiv_roots, METH_VARARGS | METH_KEYWORDS, roots_doc},
    {"certify", (PyCFunction)(void (*)(void))fiv_certify, METH_VARARGS | METH_KEYWORDS, certify_doc},
    {"strerror", fiv_strerror_py, METH_O, strerror_doc},
    {NULL, NULL, 0, NULL}};

PyDoc_STRVAR(module_doc,
"fiv: certified roots of polynomials and of friction-coupled systems (Butlin & Woodhouse's pin-on-disc\n"
"model), from libfiv. Every root comes with a disc proven to hold it.\n\n"
"  fiv.roots(coeffs, digits=16, ...)    every root of a polynomial given exactly\n"
"  fiv.certify(coeffs, approx)          another program's roots judged\n"
"  fiv.Model.paper(), Model.from_csv()  a modal table; model.roots(), .poly(), .certify(), .perturb(),\n"
"                                       .boundary()\n");

static struct PyModuleDef module_def = {PyModuleDef_HEAD_INIT, "fiv", module_doc, -1, methods, NULL, NULL, NULL, NULL};

/* The NumPy the module was built against (FIV_NUMPY_SITE, the folder that holds it) made importable where
 * the importing interpreter has none of its own: e.g. a pyenv python3 of the same version on PATH beside
 * Debian's python3-numpy. The folder goes last on sys.path, so an interpreter's own packages win. */
static int numpy_reachable(void)
{
    PyObject *np = PyImport_ImportModule("numpy");
    if (np) {
        Py_DECREF(np);
        return 0;
    }
    if (!PyErr_ExceptionMatches(PyExc_ImportError)) return -1;
    PyErr_Clear();
    PyObject *path = PySys_GetObject("path"); /* borrowed */
    PyObject *dir = PyUnicode_FromString(FIV_NUMPY_SITE);
    int rc = path && dir && PyList_Check(path) ? PyList_Append(path, dir) : -1;
    Py_XDECREF(dir);
    if (rc < 0 && !PyErr_Occurred()) PyErr_SetString(PyExc_ImportError, "fiv: sys.path is not a list");
    return rc;
}

PyMODINIT_FUNC PyInit_fiv(void)
{
    if (numpy_reachable() < 0) return NULL;
    import_array();
    PyObject *m = PyModule_Create(&module_def);
    if (!m) return NULL;
    if (PyModule_AddStringConstant(m, "__version__", FIV_VERSION_STRING) < 0 || fivpy_results_init(m) < 0 ||
        fivpy_model_init(m) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
