/* Python binding of vec3.h's angle pass, for its tests: angles_from_cos_sin(cosines, sines)
 * overwrites the flat float64 array cosines with fast_atan2(sines, cosines), elementwise, as
 * every solver does with its (cos θ, sin θ) pairs at the end of a pose. */
#include "pyarrays.h"
#include "vec3.h"

static PyObject *
angles_from_cos_sin_py(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "angles_from_cos_sin(cosines, sines) takes 2 arguments");
        return NULL;
    }
    npy_intp any[1] = {-1};
    if (sk_check_array(args[0], "cosines", NPY_DOUBLE, 1, any, 1) < 0) {
        return NULL;
    }
    npy_intp n[1] = {PyArray_DIM((PyArrayObject *)args[0], 0)};
    if (sk_check_array(args[1], "sines", NPY_DOUBLE, 1, n, 0) < 0) {
        return NULL;
    }
    angles_from_cos_sin((double *)PyArray_DATA((PyArrayObject *)args[0]),
                        (const double *)PyArray_DATA((PyArrayObject *)args[1]), n[0]);
    Py_RETURN_NONE;
}

PyMethodDef SK_VEC3_METHODS[] = {
    {"angles_from_cos_sin", (PyCFunction)(void (*)(void))angles_from_cos_sin_py, METH_FASTCALL,
     "angles_from_cos_sin(cosines, sines): cosines := atan2(sines, cosines), in place."},
    {NULL, NULL, 0, NULL},
};
