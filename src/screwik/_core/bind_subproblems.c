/* Python bindings of subproblems.h: the batched loops of screwik.subproblems.sp1 .. sp4, and
 * sp3_setup for the solvers' set-up (screwik/solvers/offset_wrist.py packs its elbow's sp3).
 *
 * Each loop solves row i of its (n, 3) inputs with the tolerance SOLVE_RTOL × the size of that
 * row's input (as subproblems.py states it) and writes the angles (fast_atan2 of the roots) and
 * the flags; the loops are compiled for several x86-64 levels (multiversion.h), as the solvers'
 * kernels are. The arrays are checked here (dtype, layout, shapes agreeing); the Python callers
 * validate and broadcast the user's arguments and name them in their own errors.
 */
#include "pyarrays.h" /* first: Python.h before any system header */

#include "multiversion.h"
#include "subproblems.h"

#define DATA(obj, type) ((type *)PyArray_DATA((PyArrayObject *)(obj)))

/* Check `count` (n, 3) float64 inputs at args[0 ..], n from the first; 0 or −1 (error set). */
static int
vectors(PyObject *const *args, int count, const char *const *names, npy_intp *n)
{
    npy_intp shape[2] = {-1, 3};
    for (int i = 0; i < count; i++) {
        if (sk_check_array(args[i], names[i], NPY_DOUBLE, 2, shape, 0) < 0) {
            return -1;
        }
        shape[0] = *n = PyArray_DIM((PyArrayObject *)args[i], 0);
    }
    return 0;
}

/* The outputs theta (n, tail...) float64, ls (n,) and inf (n,) bool at args[0 .. 2]. */
static int
outputs(PyObject *const *args, npy_intp n, int tail)
{
    npy_intp theta_shape[3] = {n, 2, 2}, N[1] = {n};
    return sk_check_array(args[0], "theta", NPY_DOUBLE, 1 + tail, theta_shape, 1) < 0
                   || sk_check_array(args[1], "ls", NPY_BOOL, 1, N, 1) < 0
                   || sk_check_array(args[2], "inf", NPY_BOOL, 1, N, 1) < 0
               ? -1
               : 0;
}

static int
read_double(PyObject *obj, double *out)
{
    *out = PyFloat_AsDouble(obj);
    return (*out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

static vec3 row(const double *a, npy_intp i) { return v3_at(a, 3 * i); }

/* The loops write each row's roots, the cosines to theta and the sines to a block's buffer, then
 * turn a block of them into angles at once (vec3.h's vectorised loop, as the solvers do).
 * BLOCK rows of up to 4 angles each. */
enum { BLOCK = 256 };

/* Rows [start, stop) of sp1: rot(k, θ) p = q, tolerance rtol × max(‖p‖, ‖q‖). */
SK_MULTIVERSION static void
sp1_rows(const double *p, const double *q, const double *k, double rtol, double *theta, bool *ls,
         bool *inf, npy_intp n)
{
    double sines[BLOCK];
    for (npy_intp start = 0; start < n; start += BLOCK) {
        npy_intp stop = start + BLOCK < n ? start + BLOCK : n;
        for (npy_intp i = start; i < stop; i++) {
            vec3 pi = row(p, i), qi = row(q, i);
            sp1_result r = sp1_kernel(pi, qi, row(k, i), rtol * py_max(v3_norm(pi), v3_norm(qi)));
            theta[i] = r.root.c;
            sines[i - start] = r.root.s;
            ls[i] = r.least_squares;
            inf[i] = r.infinite;
        }
        angles_from_cos_sin(theta + start, sines, stop - start);
    }
}

/* sp1_many(p, q, k, rtol, theta (n,), ls, inf) */
static PyObject *
sp1_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *const names[] = {"p", "q", "k"};
    npy_intp n = 0;
    double rtol;
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "sp1_many(p, q, k, rtol, theta, ls, inf) takes 7 arguments");
        return NULL;
    }
    if (vectors(args, 3, names, &n) < 0 || read_double(args[3], &rtol) < 0
        || outputs(args + 4, n, 0) < 0) {
        return NULL;
    }
    const double *p = DATA(args[0], double), *q = DATA(args[1], double);
    const double *k = DATA(args[2], double);
    double *theta = DATA(args[4], double);
    bool *ls = DATA(args[5], bool), *inf = DATA(args[6], bool);
    Py_BEGIN_ALLOW_THREADS
    sp1_rows(p, q, k, rtol, theta, ls, inf, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* Rows [start, stop) of sp2: rot(k1, θ1) rot(k2, θ2) p = q, tolerance rtol × max(‖p‖, ‖q‖);
 * theta (n, 2, 2) row-major, (θ1, θ2) of each solution. */
SK_MULTIVERSION static void
sp2_rows(const double *p, const double *q, const double *k1, const double *k2, double rtol,
         double *theta, bool *ls, bool *inf, npy_intp n)
{
    double sines[4 * BLOCK];
    for (npy_intp start = 0; start < n; start += BLOCK) {
        npy_intp stop = start + BLOCK < n ? start + BLOCK : n;
        for (npy_intp i = start; i < stop; i++) {
            vec3 pi = row(p, i), qi = row(q, i);
            sp2_result r = sp2_kernel(pi, qi, row(k1, i), row(k2, i),
                                      rtol * py_max(v3_norm(pi), v3_norm(qi)));
            const root2 roots[4] = {r.a[0], r.a[1], r.b[0], r.b[1]};
            for (int j = 0; j < 4; j++) {
                theta[4 * i + j] = roots[j].c;
                sines[4 * (i - start) + j] = roots[j].s;
            }
            ls[i] = r.least_squares;
            inf[i] = r.infinite;
        }
        angles_from_cos_sin(theta + 4 * start, sines, 4 * (stop - start));
    }
}

/* sp2_many(p, q, k1, k2, rtol, theta (n, 2, 2), ls, inf) */
static PyObject *
sp2_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    static const char *const names[] = {"p", "q", "k1", "k2"};
    npy_intp n = 0;
    double rtol;
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError,
                        "sp2_many(p, q, k1, k2, rtol, theta, ls, inf) takes 8 arguments");
        return NULL;
    }
    if (vectors(args, 4, names, &n) < 0 || read_double(args[4], &rtol) < 0
        || outputs(args + 5, n, 2) < 0) {
        return NULL;
    }
    const double *p = DATA(args[0], double), *q = DATA(args[1], double);
    const double *k1 = DATA(args[2], double), *k2 = DATA(args[3], double);
    double *theta = DATA(args[5], double);
    bool *ls = DATA(args[6], bool), *inf = DATA(args[7], bool);
    Py_BEGIN_ALLOW_THREADS
    sp2_rows(p, q, k1, k2, rtol, theta, ls, inf, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* Rows of sp3 (is_sp3: ‖rot(k, θ) a − b‖ = d, tolerance rtol × max(‖a‖, ‖b‖, |d|)) or sp4
 * (aᵀ rot(k, θ) b = d, tolerance rtol × max(‖a‖ ‖b‖, |d|)); theta (n, 2). */
SK_MULTIVERSION static void
two_roots_rows(bool is_sp3, const double *a, const double *b, const double *k, const double *d,
               double rtol, double *theta, bool *ls, bool *inf, npy_intp n)
{
    double sines[2 * BLOCK];
    for (npy_intp start = 0; start < n; start += BLOCK) {
        npy_intp stop = start + BLOCK < n ? start + BLOCK : n;
        for (npy_intp i = start; i < stop; i++) {
            vec3 ai = row(a, i), bi = row(b, i);
            sp4_result r;
            if (is_sp3) {
                double size = py_max(py_max(v3_norm(ai), v3_norm(bi)), fabs(d[i]));
                r = sp3_kernel(ai, bi, row(k, i), d[i], rtol * size);
            }
            else {
                double size = py_max(v3_norm(ai) * v3_norm(bi), fabs(d[i]));
                r = sp4_kernel(ai, bi, row(k, i), d[i], rtol * size);
            }
            theta[2 * i] = r.a.c;
            theta[2 * i + 1] = r.b.c;
            sines[2 * (i - start)] = r.a.s;
            sines[2 * (i - start) + 1] = r.b.s;
            ls[i] = r.least_squares;
            inf[i] = r.infinite;
        }
        angles_from_cos_sin(theta + 2 * start, sines, 2 * (stop - start));
    }
}

/* sp3_many(p, q, k, delta (n,), rtol, theta (n, 2), ls, inf) and
 * sp4_many(h, p, k, d (n,), rtol, theta (n, 2), ls, inf): two roots of one angle. */
static PyObject *
two_roots_many(PyObject *const *args, Py_ssize_t nargs, bool is_sp3)
{
    static const char *const sp3_names[] = {"p", "q", "k"}, *const sp4_names[] = {"h", "p", "k"};
    npy_intp n = 0;
    double rtol;
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError, is_sp3
                            ? "sp3_many(p, q, k, delta, rtol, theta, ls, inf) takes 8 arguments"
                            : "sp4_many(h, p, k, d, rtol, theta, ls, inf) takes 8 arguments");
        return NULL;
    }
    if (vectors(args, 3, is_sp3 ? sp3_names : sp4_names, &n) < 0) {
        return NULL;
    }
    npy_intp N[1] = {n};
    if (sk_check_array(args[3], is_sp3 ? "delta" : "d", NPY_DOUBLE, 1, N, 0) < 0
        || read_double(args[4], &rtol) < 0 || outputs(args + 5, n, 1) < 0) {
        return NULL;
    }
    const double *a = DATA(args[0], double), *b = DATA(args[1], double);
    const double *k = DATA(args[2], double), *d = DATA(args[3], double);
    double *theta = DATA(args[5], double);
    bool *ls = DATA(args[6], bool), *inf = DATA(args[7], bool);
    Py_BEGIN_ALLOW_THREADS
    two_roots_rows(is_sp3, a, b, k, d, rtol, theta, ls, inf, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

static PyObject *
sp3_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    return two_roots_many(args, nargs, true);
}

static PyObject *
sp4_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    return two_roots_many(args, nargs, false);
}

/* sp3_setup(p, q, k) with 3-tuples of floats -> (n_p, n_q, d_min, d_max, cos φ, sin φ). */
static PyObject *
sp3_setup_py(PyObject *self, PyObject *args)
{
    (void)self;
    vec3 p, q, k;
    if (!PyArg_ParseTuple(args, "(ddd)(ddd)(ddd)", &p.x, &p.y, &p.z, &q.x, &q.y, &q.z, &k.x, &k.y,
                          &k.z)) {
        return NULL;
    }
    sp3_consts s = sp3_setup(p, q, k);
    return Py_BuildValue("(dddddd)", s.n_p, s.n_q, s.d_min, s.d_max, s.cos_phi, s.sin_phi);
}

PyMethodDef SK_SUBPROBLEM_METHODS[] = {
    {"sp1_many", (PyCFunction)(void (*)(void))sp1_many, METH_FASTCALL,
     "sp1_many(p, q, k, rtol, theta, ls, inf): sp1 of each row."},
    {"sp2_many", (PyCFunction)(void (*)(void))sp2_many, METH_FASTCALL,
     "sp2_many(p, q, k1, k2, rtol, theta, ls, inf): sp2 of each row."},
    {"sp3_many", (PyCFunction)(void (*)(void))sp3_many, METH_FASTCALL,
     "sp3_many(p, q, k, delta, rtol, theta, ls, inf): sp3 of each row."},
    {"sp4_many", (PyCFunction)(void (*)(void))sp4_many, METH_FASTCALL,
     "sp4_many(h, p, k, d, rtol, theta, ls, inf): sp4 of each row."},
    {"sp3_setup", sp3_setup_py, METH_VARARGS,
     "sp3_setup(p, q, k) -> (n_p, n_q, d_min, d_max, cos_phi, sin_phi), the constants of an sp3."},
    {NULL, NULL, 0, NULL},
};
