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
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#include <string.h>
#include <math.h>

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

static PyMethodDef methods[] = {
    {"configure", configure, METH_VARARGS,
     "configure(cls, n_flags, messages): the result class, flag rows and refusal messages."},
    {"solve", (PyCFunction)(void (*)(void))solve, METH_FASTCALL,
     "solve(address, params, T, K, seed) -> IKSolutions, or NotImplemented for another input."},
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
    return PyModule_Create(&module);
}
