/* Python bindings of poly.h and sp56.h: the batched loops of screwik._poly.real_roots and of
 * screwik.subproblems.sp5 and sp6.
 *
 * Each loop solves row i of its inputs (sp5 and sp6 with the tolerance SOLVE_RTOL × the size of
 * that row's input, as subproblems.py states it) and writes the roots or angles (fast_atan2 of
 * the roots, a block at a time: vec3.h's vectorised loop) and the flags; the loops are compiled
 * for several x86-64 levels (multiversion.h), as the solvers' kernels are. The arrays are checked
 * here (dtype, layout, shapes agreeing); the Python callers validate and broadcast the user's
 * arguments and name them in their own errors.
 */
#include "pyarrays.h" /* first: Python.h before any system header */

#include "multiversion.h"
#include "poly.h"
#include "sp56.h"

#define DATA(obj, type) ((type *)PyArray_DATA((PyArrayObject *)(obj)))

/* Rows per block of the angle pass. */
enum { BLOCK = 64 };

/* A float argument >= 0 (touch, rtol); 0 or −1 (error set). */
static int
read_nonnegative(PyObject *obj, const char *name, double *out)
{
    *out = PyFloat_AsDouble(obj);
    if (*out == -1.0 && PyErr_Occurred()) {
        return -1;
    }
    if (!(*out >= 0.0)) {
        PyErr_Format(PyExc_ValueError, "%s must be a number >= 0", name);
        return -1;
    }
    return 0;
}

/* --------------------------------------------------------------------------------------------
 * real_roots
 * ------------------------------------------------------------------------------------------ */

/* Rows of real_roots: coefficients (n, 5) highest degree first, roots (n, 4), count (n,). */
SK_MULTIVERSION static void
real_roots_rows(const double *a, double touch, int path, double *roots, npy_intp *count,
                npy_intp n)
{
    for (npy_intp i = 0; i < n; i++) {
        const double *ai = a + 5 * i;
        const double c[5] = {ai[4], ai[3], ai[2], ai[1], ai[0]};
        poly_roots r = real_roots_path(c, touch, path);
        count[i] = r.count;
        for (int j = 0; j < 4; j++) {
            roots[4 * i + j] = r.roots[j];
        }
    }
}

/* real_roots(coefficients (n, 5), touch, roots (n, 4), count (n,) intp, path): every real root
 * of each polynomial of degree ≤ 4, coefficients highest degree first; path a POLY_PATH_* of
 * poly.h (0 the kernel; 1 and 2 its two algorithms alone, for the tests). */
static PyObject *
real_roots(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError,
                        "real_roots(coefficients, touch, roots, count, path) takes 5 arguments");
        return NULL;
    }
    npy_intp any5[2] = {-1, 5};
    if (sk_check_array(args[0], "coefficients", NPY_DOUBLE, 2, any5, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[0], 0);
    double touch;
    npy_intp roots_shape[2] = {n, 4}, count_shape[1] = {n};
    if (read_nonnegative(args[1], "touch", &touch) < 0
        || sk_check_array(args[2], "roots", NPY_DOUBLE, 2, roots_shape, 1) < 0
        || sk_check_array(args[3], "count", NPY_INTP, 1, count_shape, 1) < 0) {
        return NULL;
    }
    long path = PyLong_AsLong(args[4]);
    if (path == -1 && PyErr_Occurred()) {
        return NULL;
    }
    if (path < POLY_PATH_KERNEL || path > POLY_PATH_ISOLATION) {
        PyErr_SetString(PyExc_ValueError, "path must be 0, 1 or 2");
        return NULL;
    }
    const double *a = DATA(args[0], double);
    double *roots = DATA(args[2], double);
    npy_intp *count = DATA(args[3], npy_intp);
    Py_BEGIN_ALLOW_THREADS
    real_roots_rows(a, touch, (int)path, roots, count, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* --------------------------------------------------------------------------------------------
 * sp5, sp6
 * ------------------------------------------------------------------------------------------ */

/* The outputs theta (n, 4, m), count (n,) intp, ls and inf (n,) bool at args[0 .. 3]. */
static int
counted_outputs(PyObject *const *args, npy_intp n, npy_intp m)
{
    npy_intp theta_shape[3] = {n, 4, m}, N[1] = {n};
    return sk_check_array(args[0], "theta", NPY_DOUBLE, 3, theta_shape, 1) < 0
                   || sk_check_array(args[1], "count", NPY_INTP, 1, N, 1) < 0
                   || sk_check_array(args[2], "ls", NPY_BOOL, 1, N, 1) < 0
                   || sk_check_array(args[3], "inf", NPY_BOOL, 1, N, 1) < 0
               ? -1
               : 0;
}

/* Rows of sp5: p0 + rot(k1, θ1) p1 = rot(k2, θ2)(p2 + rot(k3, θ3) p3), v[0 .. 6] = p0 .. p3,
 * k1 .. k3 (n, 3); tolerance rtol × the largest ‖p_i‖; theta (n, 4, 3), NaN beyond count; the
 * free angles 0. */
SK_MULTIVERSION static void
sp5_rows(const double *const v[7], double rtol, double *theta, npy_intp *count, bool *ls,
         bool *inf, npy_intp n)
{
    double sines[12 * BLOCK];
    const root2 zero = {1.0, 0.0};
    for (npy_intp start = 0; start < n; start += BLOCK) {
        npy_intp stop = start + BLOCK < n ? start + BLOCK : n;
        for (npy_intp i = start; i < stop; i++) {
            vec3 a = v3_at(v[0], 3 * i), b = v3_at(v[1], 3 * i), c = v3_at(v[2], 3 * i);
            vec3 q = v3_at(v[3], 3 * i);
            double size = max_py(max_py(max_py(v3_norm(a), v3_norm(b)), v3_norm(c)), v3_norm(q));
            sp5_result r = sp5_kernel(a, b, c, q, v3_at(v[4], 3 * i), v3_at(v[5], 3 * i),
                                      v3_at(v[6], 3 * i), rtol * size, zero, zero, zero);
            count[i] = r.count;
            ls[i] = r.least_squares;
            inf[i] = r.infinite;
            for (int j = 0; j < 4; j++) { /* NaN roots beyond count give NaN angles */
                for (int m = 0; m < 3; m++) {
                    theta[12 * i + 3 * j + m] = r.triples[j][m].c;
                    sines[12 * (i - start) + 3 * j + m] = r.triples[j][m].s;
                }
            }
        }
        angles_from_cos_sin(theta + 12 * start, sines, 12 * (stop - start));
    }
}

/* sp5_many(p0, p1, p2, p3, k1, k2, k3, rtol, theta (n, 4, 3), count, ls, inf) */
static PyObject *
sp5_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 12) {
        PyErr_SetString(PyExc_TypeError, "sp5_many(p0, p1, p2, p3, k1, k2, k3, rtol, theta, "
                                         "count, ls, inf) takes 12 arguments");
        return NULL;
    }
    static const char *const names[7] = {"p0", "p1", "p2", "p3", "k1", "k2", "k3"};
    npy_intp shape[2] = {-1, 3}, n = 0;
    const double *v[7];
    for (int i = 0; i < 7; i++) {
        if (sk_check_array(args[i], names[i], NPY_DOUBLE, 2, shape, 0) < 0) {
            return NULL;
        }
        shape[0] = n = PyArray_DIM((PyArrayObject *)args[i], 0);
        v[i] = DATA(args[i], double);
    }
    double rtol;
    if (read_nonnegative(args[7], "rtol", &rtol) < 0 || counted_outputs(args + 8, n, 3) < 0) {
        return NULL;
    }
    double *theta = DATA(args[8], double);
    npy_intp *count = DATA(args[9], npy_intp);
    bool *ls = DATA(args[10], bool), *inf = DATA(args[11], bool);
    Py_BEGIN_ALLOW_THREADS
    sp5_rows(v, rtol, theta, count, ls, inf, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* Rows of sp6: h, k, p (n, 4, 3) the rows of the two equations, d (n, 2); tolerance rtol × the
 * largest of |d_i| and ‖h_i‖ ‖p_i‖; theta (n, 4, 2), NaN beyond count; the free angles 0. */
SK_MULTIVERSION static void
sp6_rows(const double *h, const double *k, const double *p, const double *d, double rtol,
         double *theta, npy_intp *count, bool *ls, bool *inf, npy_intp n)
{
    double sines[8 * BLOCK];
    const root2 zero = {1.0, 0.0};
    for (npy_intp start = 0; start < n; start += BLOCK) {
        npy_intp stop = start + BLOCK < n ? start + BLOCK : n;
        for (npy_intp i = start; i < stop; i++) {
            vec3 hi[4], ki[4], pi[4];
            double size = max_py(fabs(d[2 * i]), fabs(d[2 * i + 1]));
            for (int j = 0; j < 4; j++) {
                hi[j] = v3_at(h, 12 * i + 3 * j);
                ki[j] = v3_at(k, 12 * i + 3 * j);
                pi[j] = v3_at(p, 12 * i + 3 * j);
                size = max_py(size, v3_norm(hi[j]) * v3_norm(pi[j]));
            }
            circles_result r =
                sp6_kernel(hi, ki, pi, d[2 * i], d[2 * i + 1], rtol * size, zero, zero);
            count[i] = r.count;
            ls[i] = r.least_squares;
            inf[i] = r.infinite;
            for (int j = 0; j < 4; j++) { /* NaN pairs beyond count give NaN angles */
                theta[8 * i + 2 * j] = r.pairs[j].u.c;
                theta[8 * i + 2 * j + 1] = r.pairs[j].w.c;
                sines[8 * (i - start) + 2 * j] = r.pairs[j].u.s;
                sines[8 * (i - start) + 2 * j + 1] = r.pairs[j].w.s;
            }
        }
        angles_from_cos_sin(theta + 8 * start, sines, 8 * (stop - start));
    }
}

/* sp6_many(h, k, p, d, rtol, theta (n, 4, 2), count, ls, inf) */
static PyObject *
sp6_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 9) {
        PyErr_SetString(PyExc_TypeError,
                        "sp6_many(h, k, p, d, rtol, theta, count, ls, inf) takes 9 arguments");
        return NULL;
    }
    npy_intp rows_shape[3] = {-1, 4, 3};
    if (sk_check_array(args[0], "h", NPY_DOUBLE, 3, rows_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[0], 0);
    rows_shape[0] = n;
    npy_intp d_shape[2] = {n, 2};
    double rtol;
    if (sk_check_array(args[1], "k", NPY_DOUBLE, 3, rows_shape, 0) < 0
        || sk_check_array(args[2], "p", NPY_DOUBLE, 3, rows_shape, 0) < 0
        || sk_check_array(args[3], "d", NPY_DOUBLE, 2, d_shape, 0) < 0
        || read_nonnegative(args[4], "rtol", &rtol) < 0 || counted_outputs(args + 5, n, 2) < 0) {
        return NULL;
    }
    const double *h = DATA(args[0], double), *k = DATA(args[1], double);
    const double *p = DATA(args[2], double), *d = DATA(args[3], double);
    double *theta = DATA(args[5], double);
    npy_intp *count = DATA(args[6], npy_intp);
    bool *ls = DATA(args[7], bool), *inf = DATA(args[8], bool);
    Py_BEGIN_ALLOW_THREADS
    sp6_rows(h, k, p, d, rtol, theta, count, ls, inf, n);
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

PyMethodDef SK_SP56_METHODS[] = {
    {"real_roots", (PyCFunction)(void (*)(void))real_roots, METH_FASTCALL,
     "real_roots(coefficients, touch, roots, count, path): the real roots of polynomials."},
    {"sp5_many", (PyCFunction)(void (*)(void))sp5_many, METH_FASTCALL,
     "sp5_many(p0, p1, p2, p3, k1, k2, k3, rtol, theta, count, ls, inf): subproblem 5."},
    {"sp6_many", (PyCFunction)(void (*)(void))sp6_many, METH_FASTCALL,
     "sp6_many(h, k, p, d, rtol, theta, count, ls, inf): subproblem 6."},
    {NULL, NULL, 0, NULL},
};
