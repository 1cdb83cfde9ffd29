/* The compiled evaluation of a Cartesian path (screwik.trajectory): Bézier positions and
 * quaternion Bézier rotations, and the quaternions of rotation matrices.
 *
 * evaluate_poses fills the poses of n samples: the position by the Bernstein form of the
 * segment's Bézier curve, the rotation by De Casteljau's construction on unit quaternions with
 * every linear interpolation replaced by slerp (Shoemake, "Animating rotation with quaternion
 * curves", SIGGRAPH 1985), then the rotation matrix of the quaternion. */
#include "pyarrays.h"
#include <math.h>

/* Below this angle between two quaternions slerp's sin(Ω) is replaced by the normalised lerp
 * (its error, O(Ω³), is then below the round-off of the rotation matrices). */
#define SLERP_LERP_ANGLE 1e-6
#define MAX_CONTROL 64

/* out = slerp(a, b, t) of unit quaternions (4,), along the shorter arc. */
static void
slerp(const double *a, const double *b, double t, double *out)
{
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double sign = dot >= 0.0 ? 1.0 : -1.0;
    dot = fmin(fabs(dot), 1.0);
    double omega = acos(dot), wa, wb;
    if (omega < SLERP_LERP_ANGLE) {
        wa = 1.0 - t;
        wb = t;
    }
    else {
        double sin_omega = sin(omega);
        wa = sin((1.0 - t) * omega) / sin_omega;
        wb = sin(t * omega) / sin_omega;
    }
    wb *= sign;
    double norm = 0.0;
    for (int c = 0; c < 4; c++) {
        out[c] = wa * a[c] + wb * b[c];
        norm += out[c] * out[c];
    }
    norm = sqrt(norm);
    for (int c = 0; c < 4; c++) {
        out[c] /= norm;
    }
}

/* evaluate_poses(position_control (S, d + 1, 3), rotation_control (S, d + 1, 4), binomial
 * (d + 1,), segment (n,) int64, t (n,), out (n, 4, 4)) */
static PyObject *
evaluate_poses(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError, "evaluate_poses takes 6 arguments");
        return NULL;
    }
    npy_intp pc_shape[3] = {-1, -1, 3};
    if (sk_check_array(args[0], "position_control", NPY_DOUBLE, 3, pc_shape, 0) < 0) {
        return NULL;
    }
    npy_intp S = PyArray_DIM((PyArrayObject *)args[0], 0);
    npy_intp n_ctrl = PyArray_DIM((PyArrayObject *)args[0], 1);
    if (n_ctrl < 1 || n_ctrl > MAX_CONTROL) {
        PyErr_SetString(PyExc_ValueError, "a segment must have between 1 and 64 control points");
        return NULL;
    }
    npy_intp rc_shape[3] = {S, n_ctrl, 4}, b_shape[1] = {n_ctrl}, n_shape[1] = {-1};
    if (sk_check_array(args[1], "rotation_control", NPY_DOUBLE, 3, rc_shape, 0) < 0
        || sk_check_array(args[2], "binomial", NPY_DOUBLE, 1, b_shape, 0) < 0
        || sk_check_array(args[3], "segment", NPY_INT64, 1, n_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[3], 0);
    npy_intp t_shape[1] = {n}, out_shape[3] = {n, 4, 4};
    if (sk_check_array(args[4], "t", NPY_DOUBLE, 1, t_shape, 0) < 0
        || sk_check_array(args[5], "out", NPY_DOUBLE, 3, out_shape, 1) < 0) {
        return NULL;
    }
    const double *pc = (const double *)PyArray_DATA((PyArrayObject *)args[0]);
    const double *rc = (const double *)PyArray_DATA((PyArrayObject *)args[1]);
    const double *binomial = (const double *)PyArray_DATA((PyArrayObject *)args[2]);
    const int64_t *segment = (const int64_t *)PyArray_DATA((PyArrayObject *)args[3]);
    const double *t = (const double *)PyArray_DATA((PyArrayObject *)args[4]);
    double *out = (double *)PyArray_DATA((PyArrayObject *)args[5]);
    for (npy_intp m = 0; m < n; m++) {
        if (segment[m] < 0 || segment[m] >= S) {
            PyErr_Format(PyExc_ValueError, "segment %zd of sample %zd is out of range",
                         (Py_ssize_t)segment[m], (Py_ssize_t)m);
            return NULL;
        }
    }
    npy_intp degree = n_ctrl - 1;
    Py_BEGIN_ALLOW_THREADS
    double work[MAX_CONTROL][4], tmp[4];
    for (npy_intp m = 0; m < n; m++) {
        npy_intp s = segment[m];
        double u = t[m];
        double *o = out + 16 * m;
        for (int i = 0; i < 16; i++) {
            o[i] = 0.0;
        }
        for (npy_intp k = 0; k < n_ctrl; k++) {
            double weight = binomial[k] * pow(u, (double)k) * pow(1.0 - u, (double)(degree - k));
            for (int c = 0; c < 3; c++) {
                o[4 * c + 3] += weight * pc[(s * n_ctrl + k) * 3 + c];
            }
        }
        for (npy_intp k = 0; k < n_ctrl; k++) {
            for (int c = 0; c < 4; c++) {
                work[k][c] = rc[(s * n_ctrl + k) * 4 + c];
            }
        }
        for (npy_intp level = degree; level > 0; level--) {
            for (npy_intp k = 0; k < level; k++) {
                slerp(work[k], work[k + 1], u, tmp);
                for (int c = 0; c < 4; c++) {
                    work[k][c] = tmp[c];
                }
            }
        }
        double w = work[0][0], x = work[0][1], y = work[0][2], z = work[0][3];
        o[0] = 1.0 - 2.0 * (y * y + z * z);
        o[1] = 2.0 * (x * y - w * z);
        o[2] = 2.0 * (x * z + w * y);
        o[4] = 2.0 * (x * y + w * z);
        o[5] = 1.0 - 2.0 * (x * x + z * z);
        o[6] = 2.0 * (y * z - w * x);
        o[8] = 2.0 * (x * z - w * y);
        o[9] = 2.0 * (y * z + w * x);
        o[10] = 1.0 - 2.0 * (x * x + y * y);
        o[15] = 1.0;
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* quaternions_from_matrices(R (n, 3, 3), out (n, 4)): unit quaternions, w ≥ 0 (Shepperd's
 * method: the largest of 4w², 4x², 4y², 4z² is the pivot, so the division is by a number ≥ 1/2
 * and every rotation is converted accurately). */
static PyObject *
quaternions_from_matrices(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "quaternions_from_matrices(R, out) takes 2 arguments");
        return NULL;
    }
    npy_intp R_shape[3] = {-1, 3, 3};
    if (sk_check_array(args[0], "R", NPY_DOUBLE, 3, R_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = PyArray_DIM((PyArrayObject *)args[0], 0);
    npy_intp out_shape[2] = {n, 4};
    if (sk_check_array(args[1], "out", NPY_DOUBLE, 2, out_shape, 1) < 0) {
        return NULL;
    }
    const double *Rs = (const double *)PyArray_DATA((PyArrayObject *)args[0]);
    double *out = (double *)PyArray_DATA((PyArrayObject *)args[1]);
    for (npy_intp m = 0; m < n; m++) {
        const double *r = Rs + 9 * m;
        double trace = r[0] + r[4] + r[8];
        double pivots[4] = {1.0 + trace, 1.0 + 2.0 * r[0] - trace, 1.0 + 2.0 * r[4] - trace,
                            1.0 + 2.0 * r[8] - trace};
        int best = 0;
        for (int k = 1; k < 4; k++) {
            if (pivots[k] > pivots[best]) {
                best = k;
            }
        }
        double q[4];
        if (best == 0) {
            q[0] = 1.0 + trace; q[1] = r[7] - r[5]; q[2] = r[2] - r[6]; q[3] = r[3] - r[1];
        }
        else if (best == 1) {
            q[0] = r[7] - r[5]; q[1] = pivots[1]; q[2] = r[1] + r[3]; q[3] = r[2] + r[6];
        }
        else if (best == 2) {
            q[0] = r[2] - r[6]; q[1] = r[1] + r[3]; q[2] = pivots[2]; q[3] = r[5] + r[7];
        }
        else {
            q[0] = r[3] - r[1]; q[1] = r[2] + r[6]; q[2] = r[5] + r[7]; q[3] = pivots[3];
        }
        double norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        double sign = q[0] >= 0.0 ? 1.0 : -1.0;
        for (int c = 0; c < 4; c++) {
            out[4 * m + c] = sign * q[c] / norm;
        }
    }
    Py_RETURN_NONE;
}

PyMethodDef SK_PATH_METHODS[] = {
    {"evaluate_poses", (PyCFunction)(void (*)(void))evaluate_poses, METH_FASTCALL,
     "evaluate_poses(position_control, rotation_control, binomial, segment, t, out)"},
    {"quaternions_from_matrices", (PyCFunction)(void (*)(void))quaternions_from_matrices,
     METH_FASTCALL, "quaternions_from_matrices(R, out): unit quaternions, w >= 0."},
    {NULL, NULL, 0, NULL},
};
