/* Scalar helpers on 3-vectors and 3x3 matrices for the compiled kernels.
 *
 * A vector is a struct of three doubles passed by value and a matrix a struct of three rows, so a
 * kernel allocates nothing per pose; rotations are applied to vectors by Rodrigues' formula rather
 * than built as matrices. The batched NumPy counterparts for users live in screwik/lie.py.
 */
#ifndef SCREWIK_VEC3_H
#define SCREWIK_VEC3_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

typedef struct {
    double x, y, z;
} vec3;

typedef struct {
    vec3 r[3]; /* rows */
} mat3;

/* A root: (cos θ, sin θ) of an angle, as the kernels carry angles until the last step. */
typedef struct {
    double c, s;
} root2;

static inline vec3 v3(double x, double y, double z) { return (vec3){x, y, z}; }
static inline double v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v3_cross(vec3 a, vec3 b)
{
    return (vec3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static inline vec3 v3_add(vec3 a, vec3 b) { return (vec3){a.x + b.x, a.y + b.y, a.z + b.z}; }
static inline vec3 v3_sub(vec3 a, vec3 b) { return (vec3){a.x - b.x, a.y - b.y, a.z - b.z}; }
static inline vec3 v3_scale(double s, vec3 a) { return (vec3){s * a.x, s * a.y, s * a.z}; }
static inline double v3_norm(vec3 a) { return sqrt(v3_dot(a, a)); }
/* The component of a perpendicular to the unit vector k: a − (k·a) k. */
static inline vec3 v3_reject(vec3 a, vec3 k) { return v3_sub(a, v3_scale(v3_dot(k, a), k)); }
/* rot(k, θ) a by Rodrigues, c = cos θ, s = sin θ, k a unit vector:
 * a cos θ + (k × a) sin θ + k (k·a)(1 − cos θ). */
static inline vec3 v3_rotate(vec3 k, double c, double s, vec3 a)
{
    return v3_add(v3_add(v3_scale(c, a), v3_scale(s, v3_cross(k, a))),
                  v3_scale(v3_dot(k, a) * (1.0 - c), k));
}
static inline vec3 m3_vec(mat3 R, vec3 a)
{
    return (vec3){v3_dot(R.r[0], a), v3_dot(R.r[1], a), v3_dot(R.r[2], a)};
}
static inline mat3 m3_transpose(mat3 R)
{
    mat3 t = {{{R.r[0].x, R.r[1].x, R.r[2].x},
               {R.r[0].y, R.r[1].y, R.r[2].y},
               {R.r[0].z, R.r[1].z, R.r[2].z}}};
    return t;
}
static inline mat3 m3_mul(mat3 A, mat3 B)
{
    mat3 Bt = m3_transpose(B), out;
    for (int i = 0; i < 3; i++) {
        out.r[i] = (vec3){v3_dot(A.r[i], Bt.r[0]), v3_dot(A.r[i], Bt.r[1]), v3_dot(A.r[i], Bt.r[2])};
    }
    return out;
}
/* max and min as Python evaluates them (the semantics the kernels were written in): the first
 * argument unless the second is strictly larger (smaller); a NaN second argument is ignored, a
 * NaN first one kept. */
static inline double py_max(double a, double b) { return b > a ? b : a; }
static inline double py_min(double a, double b) { return b < a ? b : a; }

/* √(a² + b²) (the kernels' numbers are far from overflow, so no libm hypot). */
static inline double length2(double a, double b) { return sqrt(a * a + b * b); }

/* angle in (−π, π] (the solvers' joint angles; the general solver and the calibrated arms' refinement
 * compare and return wrapped angles). */
static inline double wrap_angle(double angle)
{
    const double pi = 3.141592653589793;
    double turns = (angle + pi) / (2.0 * pi);
    double shifted = (angle + pi) - 2.0 * pi * floor(turns); /* in [0, 2π) */
    if (shifted <= 0.0) {
        shifted += 2.0 * pi;
    }
    return shifted - pi;
}

/* The 3-vector packed at P[i .. i + 2]. */
static inline vec3 v3_at(const double *P, intptr_t i) { return (vec3){P[i], P[i + 1], P[i + 2]}; }

/* The angle of (x, y) in (−π, π], without branches, so that loops of it vectorise.
 *
 * With s = min(|x|, |y|) and b = max(|x|, |y|), atan(s/b) is reduced to |u| <= tan(π/12):
 * u = s/b, or u = (√3 s − b)/(√3 b + s) with π/6 added; atan(u) = u + u z f(z), z = u², f's
 * coefficients fitted by least squares at Chebyshev nodes in 60-digit arithmetic (mpmath), the
 * float64 evaluation's largest relative error on that interval 0.52 × 2⁻⁵² (Estrin's scheme); the
 * octant is restored with selects. Agrees with libm's atan2 to 3 units in the last place
 * (tests/test_vec3.py); (0, ±0) gives 0, NaN gives NaN, and unlike libm a −0.0 sine with a
 * negative cosine gives +π (the range is half-open).
 */
static inline double fast_atan2(double y, double x)
{
    static const double f0 = -0.3333333333333333, f1 = 0.1999999999999994,
                        f2 = -0.1428571428568651, f3 = 0.1111111110613332,
                        f4 = -0.09090908637200944, f5 = 0.07692283885942182,
                        f6 = -0.06665903436933499, f7 = 0.05867111087941842,
                        f8 = -0.050768364117292505, f9 = 0.0346025958960378;
    const double sqrt3 = 1.7320508075688772, tan_pi_12 = 0.2679491924311227;
    const double pi = 3.141592653589793;
    double ax = fabs(x), ay = fabs(y);
    bool swap = ay > ax;
    double big = swap ? ay : ax;
    double small = swap ? ax : ay;
    bool reduce = small > tan_pi_12 * big;
    double num = reduce ? sqrt3 * small - big : small;
    double den = reduce ? sqrt3 * big + small : big;
    double u = num / (den != 0.0 ? den : 1.0);
    double z = u * u, z2 = z * z, z4 = z2 * z2;
    double f = ((f0 + f1 * z + (f2 + f3 * z) * z2) + (f4 + f5 * z + (f6 + f7 * z) * z2) * z4)
               + (f8 + f9 * z) * (z4 * z4);
    double angle = (reduce ? pi / 6.0 : 0.0) + (u + u * z * f);
    angle = swap ? 0.5 * pi - angle : angle;
    angle = x < 0.0 ? pi - angle : angle;
    /* A sine just below zero with a negative cosine rounds to π: keep +π. */
    return (y < 0.0 && angle < pi) ? -angle : angle;
}

/* Overwrite cosines[0 .. n − 1] with atan2(sines, cosines), elementwise (vectorised). */
static inline void angles_from_cos_sin(double *cosines, const double *sines, intptr_t n)
{
    for (intptr_t i = 0; i < n; i++) {
        cosines[i] = fast_atan2(sines[i], cosines[i]);
    }
}

#endif
