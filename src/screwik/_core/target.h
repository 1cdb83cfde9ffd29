/* The target pose as every compiled solver reads it: checked, and its rotation made exact.
 *
 * A pose handed to inverse kinematics is often rounded (printed to 6–9 digits, read from a file,
 * cast to float32): its rotation block is then a rotation only to ~1e-7, and a solver that trusts
 * it finds no exact solution. read_target accepts a rotation block within INPUT_RTOL of
 * orthonormal (and det > 0) and replaces it by the nearest rotation, its orthogonal polar factor,
 * by Björck's iteration X ← X (3I − XᵀX) / 2 (Björck and Bowie 1971; Higham, Functions of
 * Matrices, §8.3), quadratic from there: 2e-6 → 4e-12 → round-off in two steps. The rules, in
 * order, each a status the Python face turns into a ValueError (screwik/_target.py holds the
 * messages): every entry finite; bottom row [0, 0, 0, 1] to INPUT_RTOL; the rotation block
 * orthonormal to INPUT_RTOL (max |RᵀR − I|) with det > 0; the position within
 * MAX_DISTANCE_RATIO × length_scale of the base origin.
 */
#ifndef SCREWIK_TARGET_H
#define SCREWIK_TARGET_H

#include "tolerances.h"
#include "vec3.h"

enum { TARGET_OK = 0, TARGET_NOT_FINITE = 1, TARGET_BAD_BOTTOM_ROW = 2, TARGET_NOT_ROTATION = 3,
       TARGET_TOO_FAR = 4 };

typedef struct {
    int status;
    mat3 R;           /* the nearest rotation to T's rotation block */
    vec3 p;           /* T's translation */
    double rotation_error; /* the largest entrywise change made to the rotation block */
} target;

static inline double target_gram_error(mat3 X)
{
    const double *x = &X.r[0].x;
    double err = 0.0;
    for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++) {
            double g = x[a] * x[b] + x[3 + a] * x[3 + b] + x[6 + a] * x[6 + b];
            double e = fabs(g - (a == b ? 1.0 : 0.0));
            err = e > err ? e : err;
        }
    }
    return err;
}

/* Check the pose T (4, 4), C-contiguous (row stride 4), and read it. When status is not
 * TARGET_OK, R, p and rotation_error are meaningless. */
static inline target read_target(const double *T, double length_scale)
{
    target t = {TARGET_OK, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0}, 0.0};
    for (int i = 0; i < 16; i++) {
        if (!isfinite(T[i])) {
            t.status = TARGET_NOT_FINITE;
            return t;
        }
    }
    if (fabs(T[12]) > INPUT_RTOL || fabs(T[13]) > INPUT_RTOL || fabs(T[14]) > INPUT_RTOL
        || fabs(T[15] - 1.0) > INPUT_RTOL) {
        t.status = TARGET_BAD_BOTTOM_ROW;
        return t;
    }
    mat3 R_in = {{{T[0], T[1], T[2]}, {T[4], T[5], T[6]}, {T[8], T[9], T[10]}}};
    vec3 p = {T[3], T[7], T[11]};
    double err = target_gram_error(R_in);
    if (err > INPUT_RTOL || !(v3_dot(R_in.r[0], v3_cross(R_in.r[1], R_in.r[2])) > 0.0)) {
        t.status = TARGET_NOT_ROTATION;
        return t;
    }
    if (v3_norm(p) > MAX_DISTANCE_RATIO * length_scale) {
        t.status = TARGET_TOO_FAR;
        return t;
    }
    const double round_off = 4e-16; /* below this Gram error the block is used as it is */
    mat3 X = R_in;
    for (int step = 0; step < 4 && err > round_off; step++) {
        mat3 G = m3_mul(m3_transpose(X), X);
        mat3 H = {{{1.5 - 0.5 * G.r[0].x, -0.5 * G.r[0].y, -0.5 * G.r[0].z},
                   {-0.5 * G.r[1].x, 1.5 - 0.5 * G.r[1].y, -0.5 * G.r[1].z},
                   {-0.5 * G.r[2].x, -0.5 * G.r[2].y, 1.5 - 0.5 * G.r[2].z}}};
        X = m3_mul(X, H);
        err = target_gram_error(X);
    }
    const double *x = &X.r[0].x, *r = &R_in.r[0].x;
    double rotation_error = 0.0;
    for (int i = 0; i < 9; i++) {
        double d = fabs(x[i] - r[i]);
        rotation_error = d > rotation_error ? d : rotation_error;
    }
    t.R = X;
    t.p = p;
    t.rotation_error = rotation_error;
    return t;
}

#endif
