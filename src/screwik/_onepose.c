/* screwik._onepose: the one-pose inverse kinematics call, from Python to a compiled kernel.
 *
 * A one-pose `robot.ik(T)` is a microsecond of compiled solve inside a boundary that cost as
 * much again when crossed from Python: numba's dispatch unboxes each array argument, NumPy's
 * `np.empty` parses its arguments, and the result object is built attribute by attribute. This
 * module crosses it once: `solve(address, params, T, K, seed)` checks T, allocates q (K, 6) and
 * the flags (N_FLAGS, K), writes the seed into q's first row, calls the kernel's C entry (a
 * numba `cfunc` at `address`, see screwik/solvers/_base.py) with the GIL released, and returns
 * the IKSolutions.
 *
 * It answers only the case it is made for and returns NotImplemented for every other input, which
 * the Python face then handles as before (conversion, checks, batches, their error messages):
 *   T     exactly an ndarray, float64 in native byte order, shape (4, 4), any strides;
 *   seed  None, or exactly an ndarray, float64 in native byte order, C-contiguous, of the shapes
 *         the Python face takes for one pose (last axis 6, 6 elements), all finite.
 * The kernel's calling convention is that of the compiled solvers:
 *   double one(const double *params, intp n_params, const double *T, double *q, npy_bool *flags)
 * with T C-contiguous (4, 4), q (K, 6) holding the seed in its first row on entry, flags
 * (N_FLAGS, K); it returns the input rotation error (>= 0) or -status, a refusal whose message is
 * messages[status] (ValueError "T <message>").
 *
 * configure(cls, n_flags, messages) is called once by screwik.solvers._base: the result class
 * (its slots q, _flags, _deviation are set here), the number of flag rows and the messages.
 */
#define SCREWIK_IMPORTS_ARRAY
#include "pyarrays.h"
#include <string.h>
#include <math.h>

#include "kernels.h"
#include "parallel.h"

enum { N_FLAGS_MAX = 8 };

typedef double (*one_pose_fn)(const double *, npy_intp, const double *, double *, npy_bool *);

static PyTypeObject *result_type = NULL;
static npy_intp n_flags = 0;
static PyObject *messages = NULL; /* tuple: messages[status] */
static PyObject *name_q, *name_flags, *name_deviation;

static int
is_plain_float64(PyObject *obj)
{
    if (!PyArray_CheckExact(obj)) {
        return 0;
    }
    PyArrayObject *a = (PyArrayObject *)obj;
    return PyArray_TYPE(a) == NPY_DOUBLE && PyArray_ISNOTSWAPPED(a);
}

static PyObject *
configure(PyObject *self, PyObject *args)
{
    PyObject *cls, *msgs;
    Py_ssize_t flags;
    if (!PyArg_ParseTuple(args, "O!nO!", &PyType_Type, &cls, &flags, &PyTuple_Type, &msgs)) {
        return NULL;
    }
    if (flags <= 0) {
        PyErr_SetString(PyExc_ValueError, "n_flags must be positive");
        return NULL;
    }
    Py_INCREF(cls);
    Py_XSETREF(result_type, (PyTypeObject *)cls);
    Py_INCREF(msgs);
    Py_XSETREF(messages, msgs);
    n_flags = flags;
    Py_RETURN_NONE;
}

static PyObject *
solve(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "solve(address, params, T, K, seed) takes 5 arguments");
        return NULL;
    }
    if (result_type == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "screwik._onepose is not configured");
        return NULL;
    }
    PyObject *T_obj = args[2], *seed_obj = args[4];
    if (!is_plain_float64(T_obj)) {
        Py_RETURN_NOTIMPLEMENTED;
    }
    PyArrayObject *T = (PyArrayObject *)T_obj;
    if (PyArray_NDIM(T) != 2 || PyArray_DIM(T, 0) != 4 || PyArray_DIM(T, 1) != 4) {
        Py_RETURN_NOTIMPLEMENTED;
    }
    const double *seed = NULL;
    if (seed_obj != Py_None) {
        if (!is_plain_float64(seed_obj)) {
            Py_RETURN_NOTIMPLEMENTED;
        }
        PyArrayObject *s = (PyArrayObject *)seed_obj;
        /* The shapes check_seed takes for one pose: the last axis 6 and 6 numbers in all, (6,),
         * (1, 6), ...; any other shape ((2, 3), (6, 1)) goes to the Python face, which refuses it. */
        int ndim = PyArray_NDIM(s);
        if (ndim < 1 || PyArray_DIM(s, ndim - 1) != 6 || PyArray_SIZE(s) != 6
            || !PyArray_IS_C_CONTIGUOUS(s) || !PyArray_ISALIGNED(s)) {
            Py_RETURN_NOTIMPLEMENTED;
        }
        seed = (const double *)PyArray_DATA(s);
        for (int j = 0; j < 6; j++) {
            if (!isfinite(seed[j])) {
                Py_RETURN_NOTIMPLEMENTED; /* the Python face names the problem */
            }
        }
    }
    PyObject *params_obj = args[1];
    if (!is_plain_float64(params_obj)
        || !PyArray_IS_C_CONTIGUOUS((PyArrayObject *)params_obj)
        || !PyArray_ISALIGNED((PyArrayObject *)params_obj)) {
        PyErr_SetString(PyExc_TypeError, "params must be a C-contiguous float64 array");
        return NULL;
    }
    PyArrayObject *params = (PyArrayObject *)params_obj;
    one_pose_fn kernel = (one_pose_fn)PyLong_AsVoidPtr(args[0]);
    if (kernel == NULL) {
        if (!PyErr_Occurred()) {
            PyErr_SetString(PyExc_ValueError, "the kernel address is null");
        }
        return NULL;
    }
    Py_ssize_t K = PyLong_AsSsize_t(args[3]);
    if (K <= 0) {
        if (!PyErr_Occurred()) {
            PyErr_SetString(PyExc_ValueError, "K must be positive");
        }
        return NULL;
    }

    /* T as the kernel reads it: C-contiguous, copied element by element (any strides, any
     * alignment). */
    double pose[16];
    const char *base = PyArray_BYTES(T);
    npy_intp s0 = PyArray_STRIDE(T, 0), s1 = PyArray_STRIDE(T, 1);
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            memcpy(&pose[4 * r + c], base + r * s0 + c * s1, sizeof(double));
        }
    }

    npy_intp q_shape[2] = {K, 6}, flags_shape[2] = {n_flags, K};
    PyObject *q = PyArray_SimpleNew(2, q_shape, NPY_DOUBLE);
    if (q == NULL) {
        return NULL;
    }
    PyObject *flags = PyArray_SimpleNew(2, flags_shape, NPY_BOOL);
    if (flags == NULL) {
        Py_DECREF(q);
        return NULL;
    }
    double *q_data = (double *)PyArray_DATA((PyArrayObject *)q);
    if (seed == NULL) {
        memset(q_data, 0, 6 * sizeof(double));
    }
    else {
        memcpy(q_data, seed, 6 * sizeof(double));
    }
    const double *params_data = (const double *)PyArray_DATA(params);
    npy_intp n_params = PyArray_SIZE(params);
    npy_bool *flags_data = (npy_bool *)PyArray_DATA((PyArrayObject *)flags);
    double error;
    /* The kernel touches no Python object (its inputs are copied or owned here, params is held by
     * the caller): other threads run meanwhile, as numba's entry of a nogil kernel lets them. */
    Py_BEGIN_ALLOW_THREADS
    error = kernel(params_data, n_params, pose, q_data, flags_data);
    Py_END_ALLOW_THREADS

    PyObject *result = NULL, *deviation = NULL;
    if (!(error >= 0.0)) {
        double code = -error; /* NaN fails both comparisons */
        if (code >= 1.0 && code < (double)PyTuple_GET_SIZE(messages)) {
            PyErr_Format(PyExc_ValueError, "T %U",
                         PyTuple_GET_ITEM(messages, (Py_ssize_t)code));
        }
        else {
            /* never for screwik's kernels, which return -status with a known status */
            PyErr_Format(PyExc_RuntimeError,
                         "the one-pose kernel at address %R returned an unknown refusal", args[0]);
        }
        goto done;
    }
    deviation = PyFloat_FromDouble(error);
    if (deviation == NULL) {
        goto done;
    }
    result = result_type->tp_alloc(result_type, 0);
    if (result == NULL) {
        goto done;
    }
    if (PyObject_GenericSetAttr(result, name_q, q) < 0
        || PyObject_GenericSetAttr(result, name_flags, flags) < 0
        || PyObject_GenericSetAttr(result, name_deviation, deviation) < 0) {
        Py_CLEAR(result);
    }
done:
    Py_DECREF(q);
    Py_DECREF(flags);
    Py_XDECREF(deviation);
    return result;
}


/* solve_many(address, params, T, seed, q, flags, deviation, status, n_threads): the one batch
 * driver of every family. T (n, 4, 4), seed (n, 6) or (1, 6), q (n, K, 6), flags (N_FLAGS, n, K),
 * deviation (n,) float64 and status (n,) int8, all C-contiguous, the outputs writable (checked
 * here). Each pose is solved by the one-pose kernel at address, on n_threads threads (the calling
 * one among them) with the GIL released; a pose is a unit of work taken in chunks from a shared
 * counter, so that poses of uneven cost (the general solver's) spread over the threads. A refused
 * pose gets its status, NaN angles, no flags and deviation 0. */

enum { CHUNK = 64, MAX_K = 64 };

typedef struct {
    one_pose_fn kernel;
    const double *params;
    npy_intp n_params, n, K, seed_stride;
    const double *T, *seed;
    double *q, *deviation;
    npy_bool *flags;
    npy_int8 *status;
} batch_job;

/* Poses start .. stop − 1 of the job (a run_batch body, parallel.h). */
static void
solve_range(void *ctx, intptr_t start, intptr_t stop)
{
    batch_job *job = (batch_job *)ctx;
    npy_intp K = job->K, n = job->n;
    npy_bool local[N_FLAGS_MAX * MAX_K];
    for (npy_intp m = start; m < stop; m++) {
        double *q = job->q + m * K * 6;
        memcpy(q, job->seed + m * job->seed_stride * 6, 6 * sizeof(double));
        double error = job->kernel(job->params, job->n_params, job->T + 16 * m, q, local);
        if (error >= 0.0) {
            job->status[m] = 0;
            job->deviation[m] = error;
            for (npy_intp f = 0; f < n_flags; f++) {
                memcpy(job->flags + (f * n + m) * K, local + f * K, K * sizeof(npy_bool));
            }
        }
        else {
            double code = -error;
            job->status[m] = (code >= 1.0 && code < 127.0) ? (npy_int8)code : (npy_int8)127;
            job->deviation[m] = 0.0;
            for (npy_intp i = 0; i < K * 6; i++) {
                q[i] = NAN;
            }
            for (npy_intp f = 0; f < n_flags; f++) {
                memset(job->flags + (f * n + m) * K, 0, K * sizeof(npy_bool));
            }
        }
    }
}

int
sk_check_array(PyObject *obj, const char *name, int type, int ndim, const npy_intp *shape,
            int writable)
{
    if (!PyArray_CheckExact(obj)) {
        PyErr_Format(PyExc_TypeError, "%s must be an ndarray", name);
        return -1;
    }
    PyArrayObject *a = (PyArrayObject *)obj;
    if (PyArray_TYPE(a) != type || !PyArray_ISNOTSWAPPED(a) || !PyArray_IS_C_CONTIGUOUS(a)
        || !PyArray_ISALIGNED(a) || (writable && !PyArray_ISWRITEABLE(a))) {
        PyErr_Format(PyExc_TypeError, "%s must be a C-contiguous%s array of its dtype", name,
                     writable ? ", writable" : "");
        return -1;
    }
    if (PyArray_NDIM(a) != ndim) {
        PyErr_Format(PyExc_ValueError, "%s must have %d dimensions", name, ndim);
        return -1;
    }
    for (int i = 0; i < ndim; i++) {
        if (shape[i] >= 0 && PyArray_DIM(a, i) != shape[i]) {
            PyErr_Format(PyExc_ValueError, "%s has the wrong shape", name);
            return -1;
        }
    }
    return 0;
}

static PyObject *
solve_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 9) {
        PyErr_SetString(PyExc_TypeError, "solve_many(address, params, T, seed, q, flags, "
                                         "deviation, status, n_threads) takes 9 arguments");
        return NULL;
    }
    if (result_type == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "screwik._onepose is not configured");
        return NULL;
    }
    one_pose_fn kernel = (one_pose_fn)PyLong_AsVoidPtr(args[0]);
    if (kernel == NULL) {
        if (!PyErr_Occurred()) {
            PyErr_SetString(PyExc_ValueError, "the kernel address is null");
        }
        return NULL;
    }
    npy_intp any1[1] = {-1};
    if (sk_check_array(args[1], "params", NPY_DOUBLE, 1, any1, 0) < 0) {
        return NULL;
    }
    npy_intp T_shape[3] = {-1, 4, 4};
    if (sk_check_array(args[2], "T", NPY_DOUBLE, 3, T_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[2], 0);
    npy_intp seed_shape[2] = {-1, 6};
    if (sk_check_array(args[3], "seed", NPY_DOUBLE, 2, seed_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n_seed = PyArray_DIM((PyArrayObject *)args[3], 0);
    if (n_seed != 1 && n_seed != n) {
        PyErr_SetString(PyExc_ValueError, "seed must have one row or one row per pose");
        return NULL;
    }
    if (!PyArray_CheckExact(args[4]) || PyArray_NDIM((PyArrayObject *)args[4]) != 3) {
        PyErr_SetString(PyExc_ValueError, "q must be an ndarray (n, K, 6)");
        return NULL;
    }
    npy_intp K = PyArray_DIM((PyArrayObject *)args[4], 1);
    if (K <= 0 || K > MAX_K || n_flags > N_FLAGS_MAX) {
        PyErr_SetString(PyExc_ValueError, "K must be between 1 and 64");
        return NULL;
    }
    npy_intp q_shape[3] = {n, K, 6}, flags_shape[3] = {n_flags, n, K}, vec_shape[1] = {n};
    if (sk_check_array(args[4], "q", NPY_DOUBLE, 3, q_shape, 1) < 0
        || sk_check_array(args[5], "flags", NPY_BOOL, 3, flags_shape, 1) < 0
        || sk_check_array(args[6], "deviation", NPY_DOUBLE, 1, vec_shape, 1) < 0
        || sk_check_array(args[7], "status", NPY_INT8, 1, vec_shape, 1) < 0) {
        return NULL;
    }
    Py_ssize_t n_threads = PyLong_AsSsize_t(args[8]);
    if (n_threads < 1) {
        if (!PyErr_Occurred()) {
            PyErr_SetString(PyExc_ValueError, "n_threads must be at least 1");
        }
        return NULL;
    }
    batch_job job;
    job.kernel = kernel;
    job.params = (const double *)PyArray_DATA((PyArrayObject *)args[1]);
    job.n_params = PyArray_SIZE((PyArrayObject *)args[1]);
    job.n = n;
    job.K = K;
    job.seed_stride = n_seed > 1 ? 1 : 0;
    job.T = (const double *)PyArray_DATA((PyArrayObject *)args[2]);
    job.seed = (const double *)PyArray_DATA((PyArrayObject *)args[3]);
    job.q = (double *)PyArray_DATA((PyArrayObject *)args[4]);
    job.flags = (npy_bool *)PyArray_DATA((PyArrayObject *)args[5]);
    job.deviation = (double *)PyArray_DATA((PyArrayObject *)args[6]);
    job.status = (npy_int8 *)PyArray_DATA((PyArrayObject *)args[7]);
    int failed;
    Py_BEGIN_ALLOW_THREADS
    failed = run_batch(solve_range, &job, n, CHUNK, n_threads) != 0;
    Py_END_ALLOW_THREADS
    if (failed) {
        PyErr_SetString(PyExc_RuntimeError, "a batch thread could not be joined");
        return NULL;
    }
    Py_RETURN_NONE;
}

/* kernels: {name: (address, K)} of every compiled family kernel (kernels.c). */
static PyObject *
kernel_table(void)
{
    PyObject *table = PyDict_New();
    if (table == NULL) {
        return NULL;
    }
    for (const kernel_entry *e = SCREWIK_KERNELS; e->name != NULL; e++) {
        PyObject *entry = Py_BuildValue("(Ni)", PyLong_FromVoidPtr((void *)e->one), e->K);
        if (entry == NULL || PyDict_SetItemString(table, e->name, entry) < 0) {
            Py_XDECREF(entry);
            Py_DECREF(table);
            return NULL;
        }
        Py_DECREF(entry);
    }
    return table;
}

static PyMethodDef methods[] = {
    {"configure", configure, METH_VARARGS,
     "configure(cls, n_flags, messages): the result class, flag rows and refusal messages."},
    {"solve", (PyCFunction)(void (*)(void))solve, METH_FASTCALL,
     "solve(address, params, T, K, seed) -> IKSolutions, or NotImplemented for another input."},
    {"solve_many", (PyCFunction)(void (*)(void))solve_many, METH_FASTCALL,
     "solve_many(address, params, T, seed, q, flags, deviation, status, n_threads): a batch."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_onepose",
    "The one-pose inverse kinematics call, from Python to a compiled kernel (see _onepose.c).",
    -1, methods,
};

PyMODINIT_FUNC
PyInit__onepose(void)
{
    import_array();
    name_q = PyUnicode_InternFromString("q");
    name_flags = PyUnicode_InternFromString("_flags");
    name_deviation = PyUnicode_InternFromString("_deviation");
    if (name_q == NULL || name_flags == NULL || name_deviation == NULL) {
        return NULL;
    }
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) {
        return NULL;
    }
    if (PyModule_AddFunctions(m, SK_SELECTION_METHODS) < 0
        || PyModule_AddFunctions(m, SK_TARGET_METHODS) < 0
        || PyModule_AddFunctions(m, SK_PATH_METHODS) < 0
        || PyModule_AddFunctions(m, SK_SUBPROBLEM_METHODS) < 0
        || PyModule_AddFunctions(m, SK_CHAIN_METHODS) < 0
        || PyModule_AddFunctions(m, SK_REFINED_METHODS) < 0
        || PyModule_AddFunctions(m, SK_SP56_METHODS) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    PyObject *table = kernel_table();
    if (table == NULL || PyModule_AddObject(m, "kernels", table) < 0) {
        Py_XDECREF(table);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
