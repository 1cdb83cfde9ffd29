/* Python binding of the target check for the reversed solvers: inverse_targets inverts each pose
 * after read_target has made its rotation block exact (target.h), so that a rounded pose read
 * from the tool end is the same pose as read from the base. */
#include "pyarrays.h"
#include "target.h"

/* inverse_targets(T (n, 4, 4), length_scale, out (n, 4, 4), rotation_error (n,),
 * status (n,) int8): out = [R, p]⁻¹ with R the nearest rotation of T's block; rotation_error
 * the input rotation error; status the TARGET_* code (out meaningless where it is not
 * TARGET_OK). */
static PyObject *
inverse_targets(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "inverse_targets(T, length_scale, out, rotation_error, "
                                         "status) takes 5 arguments");
        return NULL;
    }
    npy_intp T_shape[3] = {-1, 4, 4};
    if (sk_check_array(args[0], "T", NPY_DOUBLE, 3, T_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[0], 0);
    double length_scale = PyFloat_AsDouble(args[1]);
    if (length_scale == -1.0 && PyErr_Occurred()) {
        return NULL;
    }
    npy_intp out_shape[3] = {n, 4, 4}, N[1] = {n};
    if (sk_check_array(args[2], "out", NPY_DOUBLE, 3, out_shape, 1) < 0
        || sk_check_array(args[3], "rotation_error", NPY_DOUBLE, 1, N, 1) < 0
        || sk_check_array(args[4], "status", NPY_INT8, 1, N, 1) < 0) {
        return NULL;
    }
    const double *T = (const double *)PyArray_DATA((PyArrayObject *)args[0]);
    double *out = (double *)PyArray_DATA((PyArrayObject *)args[2]);
    double *rotation_error = (double *)PyArray_DATA((PyArrayObject *)args[3]);
    npy_int8 *status = (npy_int8 *)PyArray_DATA((PyArrayObject *)args[4]);
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp m = 0; m < n; m++) {
        target t = read_target(T + 16 * m, length_scale);
        status[m] = (npy_int8)t.status;
        rotation_error[m] = t.status == TARGET_OK ? t.rotation_error : 0.0;
        double *o = out + 16 * m;
        const double *R = &t.R.r[0].x, p[3] = {t.p.x, t.p.y, t.p.z};
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                o[4 * r + c] = R[3 * c + r];
            }
            o[4 * r + 3] = -(R[r] * p[0] + R[3 + r] * p[1] + R[6 + r] * p[2]);
            o[12 + r] = 0.0;
        }
        o[15] = 1.0;
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

PyMethodDef SK_TARGET_METHODS[] = {
    {"inverse_targets", (PyCFunction)(void (*)(void))inverse_targets, METH_FASTCALL,
     "inverse_targets(T, length_scale, out, rotation_error, status): the inverses of checked "
     "poses."},
    {NULL, NULL, 0, NULL},
};
