/* Python bindings of selection.h: nearest_many (IKSolutions.nearest) and follow (the path
 * follower of screwik.trajectory). The arrays are checked here (dtype, layout, shapes agreeing);
 * the Python callers build them and name the user's arguments in their own errors. */
#include "pyarrays.h"
#include "selection.h"

#define MAX_JOINTS 16

/* The dimensions of q (n, K, nj), checked: float64, C-contiguous, 1 <= nj <= MAX_JOINTS. */
static int
q_dims(PyObject *q, npy_intp *n, npy_intp *K, npy_intp *nj)
{
    npy_intp shape[3] = {-1, -1, -1};
    if (sk_check_array(q, "q", NPY_DOUBLE, 3, shape, 0) < 0) {
        return -1;
    }
    PyArrayObject *a = (PyArrayObject *)q;
    *n = PyArray_DIM(a, 0);
    *K = PyArray_DIM(a, 1);
    *nj = PyArray_DIM(a, 2);
    if (*nj < 1 || *nj > MAX_JOINTS) {
        PyErr_SetString(PyExc_ValueError, "q must have between 1 and 16 joints");
        return -1;
    }
    return 0;
}

#define DATA(obj, type) ((type *)PyArray_DATA((PyArrayObject *)(obj)))

/* nearest_many(q, valid, exact, ref, lower, upper, weights, out_q, out_rep, out_slot) */
static PyObject *
nearest_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 10) {
        PyErr_SetString(PyExc_TypeError, "nearest_many takes 10 arguments");
        return NULL;
    }
    npy_intp n, K, nj;
    if (q_dims(args[0], &n, &K, &nj) < 0) {
        return NULL;
    }
    npy_intp nK[2] = {n, K}, nJ[2] = {n, nj}, J[1] = {nj}, N[1] = {n};
    if (sk_check_array(args[1], "valid", NPY_BOOL, 2, nK, 0) < 0
        || sk_check_array(args[2], "exact", NPY_BOOL, 2, nK, 0) < 0
        || sk_check_array(args[3], "ref", NPY_DOUBLE, 2, nJ, 0) < 0
        || sk_check_array(args[4], "lower", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[5], "upper", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[6], "weights", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[7], "out_q", NPY_DOUBLE, 2, nJ, 1) < 0
        || sk_check_array(args[8], "out_rep", NPY_INT64, 2, nJ, 1) < 0
        || sk_check_array(args[9], "out_slot", NPY_INT64, 1, N, 1) < 0) {
        return NULL;
    }
    const double *q = DATA(args[0], double), *ref = DATA(args[3], double);
    const bool *valid = DATA(args[1], bool), *exact = DATA(args[2], bool);
    const double *lower = DATA(args[4], double), *upper = DATA(args[5], double);
    const double *weights = DATA(args[6], double);
    double *out_q = DATA(args[7], double);
    int64_t *out_rep = DATA(args[8], int64_t), *out_slot = DATA(args[9], int64_t);
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp m = 0; m < n; m++) {
        out_slot[m] = best_candidate(q + m * K * nj, valid + m * K, exact + m * K, K, nj,
                                     ref + m * nj, lower, upper, weights, out_q + m * nj,
                                     out_rep + m * nj);
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* follow(q, valid, exact, singular, lower, upper, weights, reference, first, reseeded, out_q,
 *        out_slot, free_slot, out_limit) -> the index it stopped at */
static PyObject *
follow(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 14) {
        PyErr_SetString(PyExc_TypeError, "follow takes 14 arguments");
        return NULL;
    }
    npy_intp n, K, nj;
    if (q_dims(args[0], &n, &K, &nj) < 0) {
        return NULL;
    }
    npy_intp nK[2] = {n, K}, nJ[2] = {n, nj}, J[1] = {nj}, N[1] = {n};
    if (sk_check_array(args[1], "valid", NPY_BOOL, 2, nK, 0) < 0
        || sk_check_array(args[2], "exact", NPY_BOOL, 2, nK, 0) < 0
        || sk_check_array(args[3], "singular", NPY_BOOL, 2, nK, 0) < 0
        || sk_check_array(args[4], "lower", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[5], "upper", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[6], "weights", NPY_DOUBLE, 1, J, 0) < 0
        || sk_check_array(args[7], "reference", NPY_DOUBLE, 1, J, 1) < 0
        || sk_check_array(args[9], "reseeded", NPY_BOOL, 1, N, 0) < 0
        || sk_check_array(args[10], "out_q", NPY_DOUBLE, 2, nJ, 1) < 0
        || sk_check_array(args[11], "out_slot", NPY_INT64, 1, N, 1) < 0
        || sk_check_array(args[12], "free_slot", NPY_INT64, 1, N, 1) < 0
        || sk_check_array(args[13], "out_limit", NPY_BOOL, 1, N, 1) < 0) {
        return NULL;
    }
    Py_ssize_t first = PyLong_AsSsize_t(args[8]);
    if (first < 0) {
        if (!PyErr_Occurred()) {
            PyErr_SetString(PyExc_ValueError, "first must be >= 0");
        }
        return NULL;
    }
    int64_t stop;
    Py_BEGIN_ALLOW_THREADS
    stop = follow_path(DATA(args[0], double), DATA(args[1], bool), DATA(args[2], bool),
                       DATA(args[3], bool), n, K, nj, DATA(args[4], double),
                       DATA(args[5], double), DATA(args[6], double), DATA(args[7], double),
                       first, DATA(args[9], bool), DATA(args[10], double),
                       DATA(args[11], int64_t), DATA(args[12], int64_t), DATA(args[13], bool));
    Py_END_ALLOW_THREADS
    return PyLong_FromLongLong((long long)stop);
}

PyMethodDef SK_SELECTION_METHODS[] = {
    {"nearest_many", (PyCFunction)(void (*)(void))nearest_many, METH_FASTCALL,
     "nearest_many(q, valid, exact, ref, lower, upper, weights, out_q, out_rep, out_slot)"},
    {"follow", (PyCFunction)(void (*)(void))follow, METH_FASTCALL,
     "follow(q, valid, exact, singular, lower, upper, weights, reference, first, reseeded, "
     "out_q, out_slot, free_slot, out_limit) -> the index it stopped at"},
    {NULL, NULL, 0, NULL},
};
