/* Python bindings of chain.h for screwik.Robot: forward kinematics and the space Jacobian of a
 * packed chain (screwik/_chain.py: pack_chain), one pose or a batch.
 *
 *   fk_one(C, q) -> T (4, 4), or None when q holds NaN or infinity (the Python face names it);
 *                   q a float64 (6,) array of any strides; on the calling thread, GIL held (a
 *                   tenth of a microsecond of work: releasing the GIL would cost more).
 *   fk_batch(C, q, n_threads) -> T (n, 4, 4)        q (n, 6) C-contiguous float64
 *   jacobian_batch(C, q, n_threads) -> J (n, 6, 6)  rows [v; ω]
 *   least_sensitive_direction(J, out) -> σ_min      J (6, 6), out (6,) (tests: against LAPACK)
 *
 * The batches run on n_threads threads (the caller chooses 1 below PARALLEL_MIN poses) with the
 * GIL released. C is checked once per call (float64, C-contiguous, CHAIN_SIZE numbers).
 */
#include "pyarrays.h"
#include <string.h>

#include "chain.h"
#include "parallel.h"

#define DATA(obj, type) ((type *)PyArray_DATA((PyArrayObject *)(obj)))

static int
check_chain(PyObject *C)
{
    npy_intp shape[1] = {CHAIN_SIZE};
    return sk_check_array(C, "C", NPY_DOUBLE, 1, shape, 0);
}

/* T (4, 4) row-major from (R, p). */
static inline void
write_pose(double *T, mat3 R, vec3 p)
{
    const double *r = &R.r[0].x, t[3] = {p.x, p.y, p.z};
    for (int i = 0; i < 3; i++) {
        T[4 * i] = r[3 * i];
        T[4 * i + 1] = r[3 * i + 1];
        T[4 * i + 2] = r[3 * i + 2];
        T[4 * i + 3] = t[i];
        T[12 + i] = 0.0;
    }
    T[15] = 1.0;
}

static PyObject *
fk_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "fk_one(C, q) takes 2 arguments");
        return NULL;
    }
    if (check_chain(args[0]) < 0) {
        return NULL;
    }
    PyObject *q_obj = args[1];
    if (!PyArray_CheckExact(q_obj) || PyArray_TYPE((PyArrayObject *)q_obj) != NPY_DOUBLE
        || !PyArray_ISNOTSWAPPED((PyArrayObject *)q_obj) || PyArray_NDIM((PyArrayObject *)q_obj) != 1
        || PyArray_DIM((PyArrayObject *)q_obj, 0) != 6) {
        PyErr_SetString(PyExc_TypeError, "q must be a float64 ndarray of shape (6,)");
        return NULL;
    }
    PyArrayObject *qa = (PyArrayObject *)q_obj;
    const char *base = PyArray_BYTES(qa);
    npy_intp stride = PyArray_STRIDE(qa, 0);
    double q[6];
    for (int j = 0; j < 6; j++) {
        memcpy(&q[j], base + j * stride, sizeof(double));
        if (!isfinite(q[j])) {
            Py_RETURN_NONE;
        }
    }
    npy_intp shape[2] = {4, 4};
    PyObject *T = PyArray_SimpleNew(2, shape, NPY_DOUBLE);
    if (T == NULL) {
        return NULL;
    }
    mat3 R;
    vec3 p;
    fk_tuple(DATA(args[0], const double), q, &R, &p);
    write_pose(DATA(T, double), R, p);
    return T;
}

typedef struct {
    const double *C, *q;
    double *out;
} chain_job;

/* flatten: fk_tuple and write_pose inlined into the loop (R and p stay in registers). */
__attribute__((flatten)) static void
fk_range(void *ctx, intptr_t start, intptr_t stop)
{
    chain_job *job = (chain_job *)ctx;
    mat3 R;
    vec3 p;
    for (intptr_t m = start; m < stop; m++) {
        fk_tuple(job->C, job->q + 6 * m, &R, &p);
        write_pose(job->out + 16 * m, R, p);
    }
}

__attribute__((flatten)) static void
jacobian_range(void *ctx, intptr_t start, intptr_t stop)
{
    chain_job *job = (chain_job *)ctx;
    mat3 R;
    vec3 p;
    for (intptr_t m = start; m < stop; m++) {
        fk_and_jacobian(job->C, job->q + 6 * m, (double(*)[6])(job->out + 36 * m), &R, &p);
    }
}

/* Poses per unit of work, about 0.3 ms: a batch of fewer stays on the calling thread, where it
 * is faster than with a second thread started for it (measured on a busy 2-core machine, as
 * numba's FK batches were serial below 2048 poses). */
enum { CHAIN_CHUNK = 2048 };

/* The shared body of fk_batch and jacobian_batch: out (n, rows, cols) from q (n, 6). */
static PyObject *
chain_batch(PyObject *const *args, Py_ssize_t nargs, const char *name, npy_intp rows,
            npy_intp cols, batch_body body)
{
    if (nargs != 3) {
        PyErr_Format(PyExc_TypeError, "%s(C, q, n_threads) takes 3 arguments", name);
        return NULL;
    }
    npy_intp q_shape[2] = {-1, 6};
    if (check_chain(args[0]) < 0 || sk_check_array(args[1], "q", NPY_DOUBLE, 2, q_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[1], 0);
    npy_intp shape[3] = {n, rows, cols};
    PyObject *out = PyArray_SimpleNew(3, shape, NPY_DOUBLE);
    if (out == NULL) {
        return NULL;
    }
    chain_job job = {DATA(args[0], const double), DATA(args[1], const double), DATA(out, double)};
    if (sk_run_batch(args[2], body, &job, n, CHAIN_CHUNK) < 0) {
        Py_DECREF(out);
        return NULL;
    }
    return out;
}

static PyObject *
fk_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    return chain_batch(args, nargs, "fk_batch", 4, 4, fk_range);
}

static PyObject *
jacobian_batch(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    return chain_batch(args, nargs, "jacobian_batch", 6, 6, jacobian_range);
}

static PyObject *
least_sensitive(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "least_sensitive_direction(J, out) takes 2 arguments");
        return NULL;
    }
    npy_intp J_shape[2] = {6, 6}, out_shape[1] = {6};
    if (sk_check_array(args[0], "J", NPY_DOUBLE, 2, J_shape, 0) < 0
        || sk_check_array(args[1], "out", NPY_DOUBLE, 1, out_shape, 1) < 0) {
        return NULL;
    }
    double sigma = least_sensitive_direction((const double(*)[6])DATA(args[0], double),
                                             DATA(args[1], double));
    return PyFloat_FromDouble(sigma);
}

PyMethodDef SK_CHAIN_METHODS[] = {
    {"fk_one", (PyCFunction)(void (*)(void))fk_one, METH_FASTCALL,
     "fk_one(C, q) -> T (4, 4), or None when q is not finite."},
    {"fk_batch", (PyCFunction)(void (*)(void))fk_batch, METH_FASTCALL,
     "fk_batch(C, q, n_threads) -> T (n, 4, 4) for q (n, 6)."},
    {"jacobian_batch", (PyCFunction)(void (*)(void))jacobian_batch, METH_FASTCALL,
     "jacobian_batch(C, q, n_threads) -> J (n, 6, 6) for q (n, 6), rows [v; ω]."},
    {"least_sensitive_direction", (PyCFunction)(void (*)(void))least_sensitive, METH_FASTCALL,
     "least_sensitive_direction(J, out) -> the smallest singular value of J (6, 6); out (6,) "
     "its right singular vector."},
    {NULL, NULL, 0, NULL},
};
