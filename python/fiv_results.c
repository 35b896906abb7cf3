/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The result objects of fiv.roots, fiv.certify, Model.perturb and Model.boundary: named tuples (structseq) of numpy arrays,
 * each field documented, filled from the plain-data results (fiv/plain.h) without computing anything. */
#include "fivpy.h"

#define NO_IMPORT_ARRAY
#define PY_ARRAY_UNIQUE_SYMBOL fivpy_ARRAY_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <string.h>

static PyTypeObject *roots_type, *cert_type, *perturb_type, *boundary_type;

static PyStructSequence_Field roots_fields[] = {
    {"center", "numpy complex128 array: each root's centre, rounded to the nearest double"},
    {"radius", "numpy float64 array: the disc about the double centre holds the root (its cluster's roots): the "
               "certified radius plus the centre's rounding, rounded up; inf when there is none"},
    {"status", "numpy str array: 'ok' (certified to the digits asked), 'cluster' (isolated only as a group) or "
               "'uncertified', as fiv roots prints it"},
    {"digits", "numpy float64 array: certified significant digits of the printed disc (fiv roots' digits column)"},
    {"cluster_size", "numpy int64 array: roots in the disc's connected component"},
    {"stability", "numpy str array: 'unstable' (growth > radius), 'stable' (growth < -radius) or 'marginal', read "
                  "from the printed disc"},
    {"real", "numpy str array: 'yes' (proven real), 'no' (the printed disc misses the real axis) or 'unknown'"},
    {"on_axis", "numpy bool array: proven on the imaginary axis (p(-s) = +-p(s))"},
    {"cond", "numpy float64 array: the coefficient condition number (nan when unknown)"},
    {"count_by", "numpy str array: how cluster_size was established: 'isolated', 'component', "
                 "'component_after_restart' or 'none'"},
    {"re_text", "list of str: the printed real part (fiv roots' re): the disc of the printed centre and radius holds "
                "the root"},
    {"im_text", "list of str: the printed imaginary part (fiv roots' im)"},
    {"radius_text", "list of str: the printed radius, rounded up (fiv roots' radius)"},
    {"freq_text", "list of str: the printed frequency Im / 2 pi, Hz (fiv roots' freq_hz)"},
    {"freq_radius_text", "list of str: a bound on |frequency of the root - freq_text| (fiv roots' freq_radius)"},
    {"method", "str: the method used ('auto' resolved to 'aberth' or 'modal')"},
    {"why", "str: why 'auto' chose it, or 'as asked'"},
    {"what", "str: what was certified ('the exact model', 'the polynomial as given', ...)"},
    {"prec_max", "int: the highest working precision the solve needed, bits"},
    {"region_out", "int: roots left out as proven outside the region asked for (fiv roots --region's count; 0 "
                   "without a region)"},
    {NULL, NULL}};

static PyStructSequence_Desc roots_desc = {
    "fiv.Roots",
    "Every root of a polynomial with its certified disc, in the rows' order of fiv roots (by printed frequency, "
    "then growth). The arrays have one entry per root; the *_text lists are fiv roots' CSV texts, digit for digit.",
    roots_fields, 20};

static PyStructSequence_Field cert_fields[] = {
    {"given", "numpy int64 array: index of the given value; -1 for a true root no value was matched to"},
    {"status", "numpy str array: 'ok', 'cluster', 'wrong' or 'missing', as fiv certify prints it"},
    {"digits", "numpy int64 array: correct significant digits against the polynomial as given"},
    {"digits_exact", "numpy int64 array: correct digits against the exact model (= digits for exact coefficients)"},
    {"isolated", "numpy bool array: the disc about the value holds exactly one root"},
    {"radius", "numpy float64 array: the disc of this radius about the given value holds its true root (rounded "
               "up; inf when none)"},
    {"true_center", "numpy complex128 array: the matched true root, rounded to the nearest double"},
    {"true_radius", "numpy float64 array: the disc of this radius about true_center holds the true root"},
    {"dominant", "numpy str array: 'solver', 'representation' (the coefficients' rounding) or 'none'"},
    {"ok", "int: rows ok"},
    {"cluster", "int: rows cluster"},
    {"wrong", "int: rows wrong"},
    {"missing", "int: true roots no value was matched to"},
    {"truth_uncertified", "int: true roots the solver could not certify (their rows are not proofs)"},
    {"given_what", "str: the polynomial as given"},
    {NULL, NULL}};

static PyStructSequence_Desc cert_desc = {
    "fiv.Certificate",
    "fiv certify's judgement of approximate roots: one row per given value in its order, then one per missing root.",
    cert_fields, 15};

static PyStructSequence_Field perturb_fields[] = {
    {"center", "numpy complex128 array: each nominal root's centre (double), rows by frequency then growth"},
    {"radius", "numpy float64 array: the disc about center holds the nominal root"},
    {"numerical_spread", "numpy float64 array: largest |z - nominal| under coefficient noise, 1/s"},
    {"physical_spread", "numpy float64 array: largest |z - nominal| under the parameter variation, 1/s"},
    {"table_spread", "numpy float64 array: largest |z - nominal| under the table's rounding, 1/s"},
    {"kappa", "numpy float64 array: coefficient condition numbers"},
    {"kappa_modal", "numpy float64 array: the modal form's condition numbers"},
    {"pred_numerical", "numpy float64 array: first-order numerical spread, kappa noise |z|"},
    {"pred_physical", "numpy float64 array: first-order physical spread, sum |dz/dtheta| (hi - lo) / 2"},
    {"verdict", "numpy str array: 'resolved', 'marginal', 'numerically-limited' or 'no-physical-cloud'"},
    {"stable_certain", "numpy bool array: every member of every cloud keeps the nominal root's proven stability"},
    {"trials", "tuple of 3 ints: members of the numerical, physical and table clouds"},
    {NULL, NULL}};

static PyStructSequence_Desc perturb_desc = {
    "fiv.Perturbation",
    "fiv perturb's per-root summary: the numerical (coefficient noise) against the physical (parameter) cloud, "
    "and the verdict.",
    perturb_fields, 12};

static PyObject *doubles(const double *x, long n)
{
    npy_intp d = n;
    PyObject *a = PyArray_SimpleNew(1, &d, NPY_FLOAT64);
    if (a && n) memcpy(PyArray_DATA((PyArrayObject *)a), x, sizeof(double) * (size_t)n);
    return a;
}

static PyObject *complexes(const double *re, const double *im, long n)
{
    npy_intp d = n;
    PyObject *a = PyArray_SimpleNew(1, &d, NPY_COMPLEX128);
    double *z = a ? PyArray_DATA((PyArrayObject *)a) : NULL;
    for (long i = 0; z && i < n; i++) z[2 * i] = re[i], z[2 * i + 1] = im[i];
    return a;
}

static PyObject *longs(const long *x, long n)
{
    npy_intp d = n;
    PyObject *a = PyArray_SimpleNew(1, &d, NPY_INT64);
    npy_int64 *v = a ? PyArray_DATA((PyArrayObject *)a) : NULL;
    for (long i = 0; v && i < n; i++) v[i] = x[i];
    return a;
}

static PyObject *bools(const int *x, long n)
{
    npy_intp d = n;
    PyObject *a = PyArray_SimpleNew(1, &d, NPY_BOOL);
    npy_bool *v = a ? PyArray_DATA((PyArrayObject *)a) : NULL;
    for (long i = 0; v && i < n; i++) v[i] = x[i] != 0;
    return a;
}

static PyObject *text_list(const char *const *t, long n)
{
    PyObject *l = PyList_New(n);
    for (long i = 0; l && i < n; i++) {
        PyObject *s = PyUnicode_FromString(t[i] ? t[i] : "");
        if (!s) {
            Py_CLEAR(l);
            break;
        }
        PyList_SET_ITEM(l, i, s);
    }
    return l;
}

/* A numpy str array of the words (the width the longest needs). */
static PyObject *words(const char *const *t, long n)
{
    PyObject *l = text_list(t, n);
    if (!l) return NULL;
    PyObject *a = PyArray_FromAny(l, PyArray_DescrFromType(NPY_UNICODE), 1, 1, 0, NULL);
    Py_DECREF(l);
    return a;
}

/* The struct sequence of type with its count values (stolen); NULL when any is NULL. */
static PyObject *fill(PyTypeObject *type, PyObject **v, int count)
{
    PyObject *s = NULL;
    int ok = 1;
    for (int k = 0; k < count; k++) ok &= v[k] != NULL;
    if (ok) s = PyStructSequence_New(type);
    for (int k = 0; k < count; k++) {
        if (s) PyStructSequence_SET_ITEM(s, k, v[k]);
        else Py_XDECREF(v[k]);
    }
    return s;
}

PyObject *fivpy_roots_result(const fiv_plain_roots_t *r)
{
    long n = r->n;
    const char **real = PyMem_Calloc((size_t)(n > 0 ? n : 1), sizeof *real);
    if (!real) return PyErr_NoMemory();
    for (long i = 0; i < n; i++) real[i] = r->real[i] > 0 ? "yes" : r->real[i] == 0 ? "no" : "unknown";
    PyObject *v[20] = {complexes(r->re, r->im, n), doubles(r->radius, n), words(r->status_text, n),
                       doubles(r->digits, n), longs(r->cluster_size, n), words(r->stability_text, n), words(real, n),
                       bools(r->on_axis, n), doubles(r->cond, n), words(r->count_by, n),
                       text_list((const char *const *)r->re_text, n), text_list((const char *const *)r->im_text, n),
                       text_list((const char *const *)r->radius_text, n), text_list((const char *const *)r->freq_text, n),
                       text_list((const char *const *)r->freq_radius_text, n), PyUnicode_FromString(r->method),
                       PyUnicode_FromString(r->why ? r->why : ""), PyUnicode_FromString(r->what ? r->what : ""),
                       PyLong_FromLong(r->prec_max), PyLong_FromLong(r->region_out)};
    PyMem_Free(real);
    return fill(roots_type, v, 20);
}

PyObject *fivpy_cert_result(const fiv_plain_cert_t *c)
{
    long n = c->n_rows;
    PyObject *v[15] = {longs(c->given, n), words(c->status_text, n), longs(c->digits, n), longs(c->digits_exact, n),
                       bools(c->isolated, n), doubles(c->radius, n), complexes(c->true_re, c->true_im, n),
                       doubles(c->true_radius, n), words(c->dominant, n), PyLong_FromLong(c->ok),
                       PyLong_FromLong(c->cluster), PyLong_FromLong(c->wrong), PyLong_FromLong(c->missing),
                       PyLong_FromLong(c->truth_uncertified), PyUnicode_FromString(c->given_what ? c->given_what : "")};
    return fill(cert_type, v, 15);
}

PyObject *fivpy_perturb_result(const fiv_plain_perturb_t *p)
{
    long n = p->n;
    PyObject *v[12] = {complexes(p->re, p->im, n), doubles(p->radius, n), doubles(p->numerical_spread, n),
                       doubles(p->physical_spread, n), doubles(p->table_spread, n), doubles(p->kappa, n),
                       doubles(p->kappa_modal, n), doubles(p->pred_numerical, n), doubles(p->pred_physical, n),
                       words(p->verdict, n), bools(p->stable_certain, n),
                       Py_BuildValue("(lll)", p->trials[0], p->trials[1], p->trials[2])};
    return fill(perturb_type, v, 12);
}

static PyStructSequence_Field boundary_fields[] = {
    {"lo", "numpy float64 array: each crossing's bracket [lo, hi], the exact doubles at which the model was solved"},
    {"hi", "numpy float64 array: the bracket's upper end"},
    {"freq_hz", "numpy float64 array: the crossing root's frequency at lo, Hz (a double, not a certified decimal)"},
    {"growth_lo", "numpy float64 array: the root's growth Re z at lo, 1/s"},
    {"growth_hi", "numpy float64 array: its growth at hi"},
    {"center_lo", "numpy complex128 array: the root's certified disc centre at lo"},
    {"center_hi", "numpy complex128 array: its disc centre at hi"},
    {"radius_lo", "numpy float64 array: the disc's radius at lo (rounded up)"},
    {"radius_hi", "numpy float64 array: the disc's radius at hi"},
    {"stability_lo", "numpy str array: the root's certified stability at lo"},
    {"stability_hi", "numpy str array: at hi (different from stability_lo)"},
    {"narrowed", "numpy bool array: the bracket met the tolerance"},
    {"lo_used", "float: the range's lower end after narrowing marginal discs"},
    {"hi_used", "float: the upper end after narrowing"},
    {"marginal_lo", "int: roots marginal at the lower end, for which it was narrowed"},
    {"marginal_hi", "int: roots marginal at the upper end"},
    {"on_axis", "int: roots marginal at lo_used (proven on the imaginary axis, exact zeros)"},
    {"roots", "int: roots per solve"},
    {"solves", "int: certified solves"},
    {"points", "int: values at which every root was certified"},
    {"uncertified", "int: values skipped because a root could not be certified"},
    {"unresolved", "int: finest steps where a crossing and recrossing could not be excluded"},
    {"unnarrowed", "int: crossings whose bracket is wider than the tolerance"},
    {"csv", "str: fiv boundary's CSV (param,lo,hi,freq_hz,growth_lo,growth_hi,stability_lo,stability_hi)"},
    {NULL, NULL}};

static PyStructSequence_Desc boundary_desc = {
    "fiv.Boundary",
    "fiv boundary: every value of one parameter at which a root's certified stability changes, one entry per "
    "crossing, each a bracket [lo, hi] of two certified values.",
    boundary_fields, 24};

PyObject *fivpy_boundary_result(const fiv_plain_boundary_t *b)
{
    long n = b->n;
    PyObject *v[24] = {doubles(b->lo, n), doubles(b->hi, n), doubles(b->freq_hz, n), doubles(b->growth_lo, n),
                       doubles(b->growth_hi, n), complexes(b->re_lo, b->im_lo, n), complexes(b->re_hi, b->im_hi, n),
                       doubles(b->radius_lo, n), doubles(b->radius_hi, n), words(b->stability_lo, n),
                       words(b->stability_hi, n), bools(b->narrowed, n), PyFloat_FromDouble(b->lo_used),
                       PyFloat_FromDouble(b->hi_used), PyLong_FromLong(b->marginal_lo), PyLong_FromLong(b->marginal_hi),
                       PyLong_FromLong(b->on_axis), PyLong_FromLong(b->roots), PyLong_FromLong(b->solves),
                       PyLong_FromLong(b->points), PyLong_FromLong(b->uncertified), PyLong_FromLong(b->unresolved),
                       PyLong_FromLong(b->unnarrowed), PyUnicode_FromString(b->csv ? b->csv : "")};
    return fill(boundary_type, v, 24);
}

int fivpy_results_init(PyObject *module)
{
    roots_type = PyStructSequence_NewType(&roots_desc);
    cert_type = PyStructSequence_NewType(&cert_desc);
    perturb_type = PyStructSequence_NewType(&perturb_desc);
    boundary_type = PyStructSequence_NewType(&boundary_desc);
    if (!roots_type || !cert_type || !perturb_type || !boundary_type) return -1;
    if (PyModule_AddObjectRef(module, "Roots", (PyObject *)roots_type) < 0) return -1;
    if (PyModule_AddObjectRef(module, "Certificate", (PyObject *)cert_type) < 0) return -1;
    if (PyModule_AddObjectRef(module, "Perturbation", (PyObject *)perturb_type) < 0) return -1;
    if (PyModule_AddObjectRef(module, "Boundary", (PyObject *)boundary_type) < 0) return -1;
    return 0;
}
