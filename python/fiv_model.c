/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fiv.Model: a modal table (the paper's Table 1 or a CSV file) and, per call, the program's model options
 * (function, mu, kn, kt, epsN0, zeta, modes, fmin, fmax, reduced_poles), through fiv/plain.h: roots, certify,
 * poly, perturb and boundary. */
#include "fivpy.h"

#include <errno.h>
#include <math.h>
#include <unistd.h>

typedef struct {
    PyObject_HEAD
    fiv_plain_model_t *m;
} model_object_t;

static PyTypeObject model_type;

static void model_dealloc(PyObject *self)
{
    fiv_plain_model_free(((model_object_t *)self)->m);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *model_wrap(PyTypeObject *type, fiv_plain_model_t *m)
{
    model_object_t *o = (model_object_t *)type->tp_alloc(type, 0);
    if (!o) {
        fiv_plain_model_free(m);
        return NULL;
    }
    o->m = m;
    return (PyObject *)o;
}

PyDoc_STRVAR(paper_doc, "paper()\n--\n\nThe paper's Table 1 (compiled into libfiv): 32 pin and disc modes.");

static PyObject *model_paper(PyObject *cls, PyObject *unused)
{
    (void)unused;
    fiv_plain_model_t *m;
    fiv_err_t err;
    int rc = fiv_plain_model_new_paper(&m, &err);
    return rc ? fivpy_raise(rc, &err) : model_wrap((PyTypeObject *)cls, m);
}

PyDoc_STRVAR(from_csv_doc,
"from_csv(path)\n--\n\nA modal table read from a CSV file as fiv --model reads it (columns subsystem, mode,\n"
"freq_hz, a11, a12, a22, optional zeta). A file that cannot be read raises OSError, a bad table ValueError,\n"
"with the library's one line naming file, line and problem.");

static PyObject *model_from_csv(PyObject *cls, PyObject *arg)
{
    PyObject *bytes = NULL;
    if (!PyUnicode_FSConverter(arg, &bytes)) return NULL;
    const char *path = PyBytes_AS_STRING(bytes);
    fiv_plain_model_t *m;
    fiv_err_t err;
    int rc = fiv_plain_model_new_csv(&m, path, &err);
    PyObject *res = NULL;
    if (!rc) res = model_wrap((PyTypeObject *)cls, m);
    else if (rc == FIV_EINPUT && access(path, R_OK) != 0) { /* unreadable: OSError (FileNotFoundError ...) */
        PyObject *e = Py_BuildValue("(is)", errno, err.msg);
        if (e) PyErr_SetObject(PyExc_OSError, e);
        Py_XDECREF(e);
    } else fivpy_raise(rc, &err);
    Py_DECREF(bytes);
    return res;
}

/* ---- the model options ---- */

#define MODEL_KWS "function", "mu", "kn", "kt", "epsN0", "zeta", "modes", "fmin", "fmax", "reduced_poles"
#define MODEL_ARGS_DOC                                                                                                 \
    "Model options (as fiv's): function 'D', 'E1' (default) or 'E2'; mu, kn, kt, epsN0, zeta as str (a decimal\n"   \
    "read exactly, 'inf' for rigid kn or kt), int, Decimal or float (read as its shortest repr, the decimal\n"      \
    "typed); None takes fiv's default (mu 0.5, kn inf, kt = kn, epsN0 0, zeta 0.005); modes 'pin2,pin3,disc5';\n"  \
    "fmin, fmax in Hz; reduced_poles drops the exact factors of rank-one modes from p_E1.\n"

typedef struct {
    fiv_plain_model_args_t a;
    PyObject *keep[6]; /* the texts' owners */
    PyObject *fmin, *fmax;
} model_args_t;

static void model_args_clear(model_args_t *ma)
{
    for (int k = 0; k < 6; k++) Py_CLEAR(ma->keep[k]);
}

/* The options from the parsed objects (function and modes already in ma->a). */
static int model_args_set(model_args_t *ma, PyObject *const *param)
{
    static const char *names[] = {"mu", "kn", "kt", "epsN0", "zeta"};
    const char **texts[] = {&ma->a.mu, &ma->a.kn, &ma->a.kt, &ma->a.epsN0, &ma->a.zeta};
    for (int k = 0; k < 5; k++)
        if (fivpy_param_text(param[k], names[k], texts[k], &ma->keep[k])) return -1;
    PyObject *f[2] = {ma->fmin, ma->fmax};
    double *d[2] = {&ma->a.fmin, &ma->a.fmax};
    for (int k = 0; k < 2; k++)
        if (f[k] && f[k] != Py_None) {
            *d[k] = PyFloat_AsDouble(f[k]);
            if (*d[k] == -1.0 && PyErr_Occurred()) return -1;
        }
    return 0;
}

/* ---- roots ---- */

PyDoc_STRVAR(model_roots_doc,
"roots(function='E1', mu=None, kn=None, kt=None, epsN0=None, zeta=None, modes=None, fmin=None, fmax=None,\n"
"      reduced_poles=False, digits=16, method='auto', region=None)\n--\n\n"
"fiv roots [model options]: every root of the model's characteristic polynomial p_D, p_E1 or p_E2, each with\n"
"its certified disc, as a fiv.Roots (see fiv.roots). method 'auto' (the modal form unless it declines the\n"
"model), 'aberth', 'modal', 'double' or 'gsl'; region as fiv.roots' (fiv roots --region, 'unstable').\n"
MODEL_ARGS_DOC);

static PyObject *model_roots(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {MODEL_KWS, "digits", "method", "region", NULL};
    model_args_t ma = {0};
    fiv_plain_model_args_default(&ma.a);
    PyObject *param[5] = {NULL};
    long digits = 16;
    const char *method = "auto", *region = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sOOOOOzOOplsz:roots", names, &ma.a.function, &param[0], &param[1],
                                     &param[2], &param[3], &param[4], &ma.a.modes, &ma.fmin, &ma.fmax,
                                     &ma.a.reduced_poles, &digits, &method, &region))
        return NULL;
    if (model_args_set(&ma, param)) {
        model_args_clear(&ma);
        return NULL;
    }
    volatile int cancel = 0;
    fivpy_job_t j = {.m = ((model_object_t *)self)->m, .a = &ma.a};
    fiv_plain_opts_default(&j.o);
    j.o.digits = digits, j.o.method = method, j.o.cancel = &cancel, j.o.region = region;
    int interrupted = fivpy_run(fivpy_roots_work, &j, &cancel);
    model_args_clear(&ma);
    return fivpy_roots_finish(interrupted, j.rc, j.roots, &j.err);
}

/* ---- certify ---- */

PyDoc_STRVAR(model_certify_doc,
"certify(approx, function='E1', mu=None, kn=None, kt=None, epsN0=None, zeta=None, modes=None, fmin=None,\n"
"        fmax=None, reduced_poles=False)\n--\n\n"
"fiv certify [model options]: approx judged against the model's polynomial as a double-precision program is\n"
"given it (expanded in double) and against the exact model; a fiv.Certificate (see fiv.certify).\n"
MODEL_ARGS_DOC);

static PyObject *model_certify(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"approx", MODEL_KWS, NULL};
    model_args_t ma = {0};
    fiv_plain_model_args_default(&ma.a);
    PyObject *param[5] = {NULL}, *approx;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|$sOOOOOzOOp:certify", names, &approx, &ma.a.function, &param[0],
                                     &param[1], &param[2], &param[3], &param[4], &ma.a.modes, &ma.fmin, &ma.fmax,
                                     &ma.a.reduced_poles))
        return NULL;
    double *re = NULL, *im = NULL;
    long n = 0;
    if (model_args_set(&ma, param) || fivpy_values(approx, &re, &im, &n)) {
        model_args_clear(&ma);
        return NULL;
    }
    volatile int cancel = 0;
    fivpy_job_t j = {.m = ((model_object_t *)self)->m, .a = &ma.a, .re = re, .im = im, .n = n};
    j.o.cancel = &cancel;
    int interrupted = fivpy_run(fivpy_cert_work, &j, &cancel);
    model_args_clear(&ma);
    PyMem_Free(re), PyMem_Free(im);
    return fivpy_cert_finish(interrupted, j.rc, j.cert, &j.err);
}

/* ---- poly ---- */

typedef struct {
    const fiv_plain_model_t *m;
    const fiv_plain_model_args_t *a;
    long prec;
    fiv_plain_coefs_t *out;
    fiv_err_t err;
    int rc;
} poly_job_t;

static void poly_work(void *arg)
{
    poly_job_t *j = arg;
    j->rc = fiv_plain_model_poly(&j->out, j->m, j->a, j->prec, &j->err);
}

PyDoc_STRVAR(model_poly_doc,
"poly(function='E1', mu=None, kn=None, kt=None, epsN0=None, zeta=None, modes=None, fmin=None, fmax=None,\n"
"     reduced_poles=False, prec=128)\n--\n\n"
"fiv poly --prec BITS: the characteristic polynomial's coefficients in ascending powers of s, each faithful\n"
"to prec bits (within one unit in the last place), as a list of decimal str with the digits prec bits hold\n"
"(what fiv poly writes). fiv.roots(model.poly(...)) solves that rounded polynomial exactly.\n" MODEL_ARGS_DOC);

static PyObject *model_poly(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {MODEL_KWS, "prec", NULL};
    model_args_t ma = {0};
    fiv_plain_model_args_default(&ma.a);
    PyObject *param[5] = {NULL};
    long prec = 128;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sOOOOOzOOpl:poly", names, &ma.a.function, &param[0], &param[1],
                                     &param[2], &param[3], &param[4], &ma.a.modes, &ma.fmin, &ma.fmax,
                                     &ma.a.reduced_poles, &prec))
        return NULL;
    if (model_args_set(&ma, param)) {
        model_args_clear(&ma);
        return NULL;
    }
    poly_job_t j = {.m = ((model_object_t *)self)->m, .a = &ma.a, .prec = prec};
    volatile int cancel = 0; /* the expansion is not interruptible: a Ctrl-C is raised when it ends */
    int interrupted = fivpy_run(poly_work, &j, &cancel);
    model_args_clear(&ma);
    PyObject *res = NULL;
    if (!interrupted && j.rc) fivpy_raise(j.rc, &j.err);
    else if (!interrupted) {
        res = PyList_New(j.out->degree + 1);
        for (long k = 0; res && k <= j.out->degree; k++) {
            PyObject *s = PyUnicode_FromString(j.out->coef[k]);
            if (!s) Py_CLEAR(res);
            else PyList_SET_ITEM(res, k, s);
        }
    }
    fiv_plain_coefs_free(j.out);
    return res;
}

/* ---- perturb ---- */

typedef struct {
    const fiv_plain_model_t *m;
    const fiv_plain_model_args_t *a;
    fiv_plain_perturb_args_t p;
    fiv_plain_perturb_t *out;
    fiv_err_t err;
    int rc;
} perturb_job_t;

static void perturb_work(void *arg)
{
    perturb_job_t *j = arg;
    j->rc = fiv_plain_model_perturb(&j->out, j->m, j->a, &j->p, &j->err);
}

/* vary: None, a str or a sequence of str ("mu=0.4:0.6"), into texts (owned by *keep). */
static int vary_texts(PyObject *vary, const char ***texts, long *n, PyObject **keep)
{
    *texts = NULL, *n = 0, *keep = NULL;
    if (!vary || vary == Py_None) return 0;
    *keep = PyUnicode_Check(vary) ? PyTuple_Pack(1, vary) : PySequence_Tuple(vary);
    if (!*keep) return -1;
    Py_ssize_t m = PyTuple_GET_SIZE(*keep);
    *texts = PyMem_Calloc((size_t)(m > 0 ? m : 1), sizeof **texts);
    if (!*texts) return PyErr_NoMemory(), -1;
    for (Py_ssize_t k = 0; k < m; k++) {
        PyObject *s = PyTuple_GET_ITEM(*keep, k);
        if (!PyUnicode_Check(s)) return PyErr_SetString(PyExc_TypeError, "vary: texts such as 'mu=0.4:0.6'"), -1;
        if (!((*texts)[k] = PyUnicode_AsUTF8(s))) return -1;
    }
    *n = (long)m;
    return 0;
}

PyDoc_STRVAR(model_perturb_doc,
"perturb(function='E1', mu=None, kn=None, kt=None, epsN0=None, zeta=None, modes=None, fmin=None, fmax=None,\n"
"        reduced_poles=False, noise=2**-53, trials=100, seed=1, vary=None, samples=21, table_rounding=False,\n"
"        digits=20, threads=0, no_physical=False, gaussian=False)\n--\n\n"
"fiv perturb: clouds of every root under coefficient noise (relative noise, trials of them), under the\n"
"physical variation of the parameters vary ('NAME=LO:HI' texts, NAME mu, kn, kt, epsN0, zeta or f.MODE;\n"
"default mu over +-20 %, samples values each) and, with table_rounding, of the table's printed digits;\n"
"every perturbed polynomial certified to digits. Returns a fiv.Perturbation (spreads, condition numbers,\n"
"the verdict). Releases the GIL; a Ctrl-C is raised once the trials end.\n" MODEL_ARGS_DOC);

static PyObject *model_perturb(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {MODEL_KWS, "noise", "trials", "seed", "vary", "samples", "table_rounding",
                            "digits", "threads", "no_physical", "gaussian", NULL};
    model_args_t ma = {0};
    fiv_plain_model_args_default(&ma.a);
    perturb_job_t j = {.m = ((model_object_t *)self)->m, .a = &ma.a};
    fiv_plain_perturb_args_default(&j.p);
    PyObject *param[5] = {NULL}, *vary = NULL, *keep = NULL;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|$sOOOOOzOOpdlkOlplipp:perturb", names, &ma.a.function, &param[0],
                                     &param[1], &param[2], &param[3], &param[4], &ma.a.modes, &ma.fmin, &ma.fmax,
                                     &ma.a.reduced_poles, &j.p.noise, &j.p.trials, &j.p.seed, &vary, &j.p.samples,
                                     &j.p.table_rounding, &j.p.digits, &j.p.threads, &j.p.no_physical, &j.p.gaussian))
        return NULL;
    const char **texts = NULL;
    PyObject *res = NULL;
    if (!model_args_set(&ma, param) && !vary_texts(vary, &texts, &j.p.nvary, &keep)) {
        j.p.vary = texts;
        volatile int cancel = 0;
        int interrupted = fivpy_run(perturb_work, &j, &cancel);
        if (!interrupted && j.rc) fivpy_raise(j.rc, &j.err);
        else if (!interrupted) res = fivpy_perturb_result(j.out);
        fiv_plain_perturb_free(j.out);
    }
    PyMem_Free(texts);
    Py_XDECREF(keep);
    model_args_clear(&ma);
    return res;
}

/* ---- boundary ---- */

typedef struct {
    const fiv_plain_model_t *m;
    const fiv_plain_model_args_t *a;
    fiv_plain_boundary_args_t b;
    fiv_plain_boundary_t *out;
    fiv_err_t err;
    int rc;
} boundary_job_t;

static void boundary_work(void *arg)
{
    boundary_job_t *j = arg;
    j->rc = fiv_plain_model_boundary(&j->out, j->m, j->a, &j->b, &j->err);
}

PyDoc_STRVAR(model_boundary_doc,
"boundary(vary, function='E1', mu=None, kn=None, kt=None, epsN0=None, zeta=None, modes=None, fmin=None,\n"
"         fmax=None, reduced_poles=False, tol=1e-6, digits=16, scan=33, threads=0, conjugates=False)\n--\n\n"
"fiv boundary --vary PARAM=LO:HI: every value of the parameter (mu, kn, kt, epsN0, zeta or f.MODE) at which a\n"
"root's certified stability changes, each as a bracket [lo, hi] narrower than tol relative, found by a scan\n"
"of scan values and bisection (kt follows a varied kn unless kt is given). Returns a fiv.Boundary with the\n"
"crossings and fiv boundary's CSV. Releases the GIL; a Ctrl-C is raised once the search ends.\n" MODEL_ARGS_DOC);

static PyObject *model_boundary(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"vary", MODEL_KWS, "tol", "digits", "scan", "threads", "conjugates", NULL};
    model_args_t ma = {0};
    fiv_plain_model_args_default(&ma.a);
    boundary_job_t j = {.m = ((model_object_t *)self)->m, .a = &ma.a};
    fiv_plain_boundary_args_default(&j.b);
    PyObject *param[5] = {NULL};
    if (!PyArg_ParseTupleAndKeywords(args, kw, "s|$sOOOOOzOOpdllip:boundary", names, &j.b.vary, &ma.a.function,
                                     &param[0], &param[1], &param[2], &param[3], &param[4], &ma.a.modes, &ma.fmin,
                                     &ma.fmax, &ma.a.reduced_poles, &j.b.tol, &j.b.digits, &j.b.scan, &j.b.threads,
                                     &j.b.conjugates))
        return NULL;
    PyObject *res = NULL;
    if (!model_args_set(&ma, param)) {
        volatile int cancel = 0;
        int interrupted = fivpy_run(boundary_work, &j, &cancel);
        if (!interrupted && j.rc) fivpy_raise(j.rc, &j.err);
        else if (!interrupted) res = fivpy_boundary_result(j.out);
        fiv_plain_boundary_free(j.out);
    }
    model_args_clear(&ma);
    return res;
}

/* ---- the modes ---- */

static PyObject *model_modes(PyObject *self, void *unused)
{
    (void)unused;
    const fiv_plain_model_t *m = ((model_object_t *)self)->m;
    long n = fiv_plain_model_modes(m);
    PyObject *l = PyList_New(n);
    for (long i = 0; l && i < n; i++) {
        PyObject *t = Py_BuildValue("(sd)", fiv_plain_model_mode_name(m, i), fiv_plain_model_mode_freq(m, i));
        if (!t) Py_CLEAR(l);
        else PyList_SET_ITEM(l, i, t);
    }
    return l;
}

static PyObject *model_repr(PyObject *self)
{
    return PyUnicode_FromFormat("<fiv.Model of %ld modes>", fiv_plain_model_modes(((model_object_t *)self)->m));
}

static PyMethodDef model_methods[] = {
    {"paper", model_paper, METH_NOARGS | METH_CLASS, paper_doc},
    {"from_csv", model_from_csv, METH_O | METH_CLASS, from_csv_doc},
    {"roots", (PyCFunction)(void (*)(void))model_roots, METH_VARARGS | METH_KEYWORDS, model_roots_doc},
    {"certify", (PyCFunction)(void (*)(void))model_certify, METH_VARARGS | METH_KEYWORDS, model_certify_doc},
    {"poly", (PyCFunction)(void (*)(void))model_poly, METH_VARARGS | METH_KEYWORDS, model_poly_doc},
    {"perturb", (PyCFunction)(void (*)(void))model_perturb, METH_VARARGS | METH_KEYWORDS, model_perturb_doc},
    {"boundary", (PyCFunction)(void (*)(void))model_boundary, METH_VARARGS | METH_KEYWORDS, model_boundary_doc},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef model_getset[] = {
    {"modes", model_modes, NULL, "list of (name, natural frequency in Hz) of the table's modes, in table order", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

PyDoc_STRVAR(model_doc,
"A modal table of the pin-on-disc model (Butlin & Woodhouse): Model.paper() for the paper's Table 1,\n"
"Model.from_csv(path) for a file. Each method takes fiv's model options as keywords.");

static PyTypeObject model_type = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "fiv.Model",
    .tp_basicsize = sizeof(model_object_t),
    .tp_dealloc = model_dealloc,
    .tp_repr = model_repr,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = model_doc,
    .tp_methods = model_methods,
    .tp_getset = model_getset,
};

int fivpy_model_init(PyObject *module)
{
    if (PyType_Ready(&model_type) < 0) return -1;
    return PyModule_AddObjectRef(module, "Model", (PyObject *)&model_type);
}
