"""Compiled scalar helpers on 3-vectors, for the numba kernels.

A vector is a tuple ``(x, y, z)`` of floats and a 3x3 matrix (the target rotation, read once per
pose) a tuple of three row vectors, so the kernels allocate nothing per pose; rotations are
applied to vectors by Rodrigues' formula rather than built as matrices. These are the building
blocks of :mod:`screwik.subproblems` and the solvers; the batched NumPy counterparts for users
live in :mod:`screwik.lie`.
"""

from __future__ import annotations

import math

from numba import njit

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]

# error_model="numpy": float division by zero gives inf/NaN instead of a Python exception check
# on every division (the kernels guard their divisions themselves).
_jit = njit(cache=True, nogil=True, error_model="numpy")


def as_tuple(a: object) -> Vec3:
    """A 3-vector (array_like, from Python) as the kernels' tuple of floats."""
    x, y, z = (float(v) for v in a)  # type: ignore[attr-defined]
    return (x, y, z)


@_jit
def dot(a: Vec3, b: Vec3) -> float:
    """a · b."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@_jit
def cross(a: Vec3, b: Vec3) -> Vec3:
    """a × b."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@_jit
def add(a: Vec3, b: Vec3) -> Vec3:
    """a + b."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@_jit
def sub(a: Vec3, b: Vec3) -> Vec3:
    """a − b."""
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@_jit
def scale(s: float, a: Vec3) -> Vec3:
    """s a."""
    return (s * a[0], s * a[1], s * a[2])


@_jit
def norm(a: Vec3) -> float:
    """‖a‖."""
    return math.sqrt(dot(a, a))


@_jit
def reject(a: Vec3, k: Vec3) -> Vec3:
    """Component of ``a`` perpendicular to the unit vector ``k``: a − (k·a) k."""
    return sub(a, scale(dot(k, a), k))


@_jit
def rotate(k: Vec3, c: float, s: float, a: Vec3) -> Vec3:
    """rot(k, θ) a by Rodrigues, given c = cos θ and s = sin θ, k a unit vector:
    a cos θ + (k × a) sin θ + k (k·a)(1 − cos θ)."""
    return add(add(scale(c, a), scale(s, cross(k, a))), scale(dot(k, a) * (1.0 - c), k))


@_jit
def mat_vec(R: Mat3, a: Vec3) -> Vec3:
    """R a."""
    return (dot(R[0], a), dot(R[1], a), dot(R[2], a))


@_jit
def transpose(R: Mat3) -> Mat3:
    """Rᵀ."""
    return ((R[0][0], R[1][0], R[2][0]), (R[0][1], R[1][1], R[2][1]), (R[0][2], R[1][2], R[2][2]))


@_jit
def mat_mul(A: Mat3, B: Mat3) -> Mat3:
    """A B."""
    Bt = transpose(B)
    return (
        (dot(A[0], Bt[0]), dot(A[0], Bt[1]), dot(A[0], Bt[2])),
        (dot(A[1], Bt[0]), dot(A[1], Bt[1]), dot(A[1], Bt[2])),
        (dot(A[2], Bt[0]), dot(A[2], Bt[1]), dot(A[2], Bt[2])),
    )


# atan(u) = u + u z f(z), z = u², |u| <= tan(π/12): the coefficients of f, lowest order first,
# fitted by least squares at Chebyshev nodes in 60-digit arithmetic (mpmath); the float64
# evaluation's largest relative error on that interval is 0.52 × 2⁻⁵².
_ATAN_F = (
    -0.3333333333333333,
    0.1999999999999994,
    -0.1428571428568651,
    0.1111111110613332,
    -0.09090908637200944,
    0.07692283885942182,
    -0.06665903436933499,
    0.05867111087941842,
    -0.050768364117292505,
    0.0346025958960378,
)
_SQRT3 = 1.7320508075688772
_TAN_PI_12 = 0.2679491924311227


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def atan2(y: float, x: float) -> float:
    """The angle of (x, y) in (−π, π], without branches, so that loops of it vectorise.

    With s = min(|x|, |y|) and b = max(|x|, |y|), atan(s/b) is reduced to |u| <= tan(π/12):
    u = s/b, or u = (√3 s − b)/(√3 b + s) with π/6 added; atan(u) = u + u z f(z) (``_ATAN_F``,
    Estrin's scheme); the octant is restored with selects. Agrees with ``math.atan2`` to 3 units
    in the last place (tests/test_vec3.py); (0, ±0) gives 0, NaN gives NaN, and unlike
    ``math.atan2`` a −0.0 sine with a negative cosine gives +π (the range is half-open).
    Inlined into its callers; compiled with their flags (the angle loops allow FMA contraction).
    """
    ax = abs(x)
    ay = abs(y)
    swap = ay > ax
    big = ay if swap else ax
    small = ax if swap else ay
    reduce = small > _TAN_PI_12 * big
    num = _SQRT3 * small - big if reduce else small
    den = _SQRT3 * big + small if reduce else big
    u = num / (den if den != 0.0 else 1.0)
    z = u * u
    z2 = z * z
    z4 = z2 * z2
    c = _ATAN_F
    f = (
        (c[0] + c[1] * z + (c[2] + c[3] * z) * z2)
        + (c[4] + c[5] * z + (c[6] + c[7] * z) * z2) * z4
        + (c[8] + c[9] * z) * (z4 * z4)
    )
    angle = (math.pi / 6.0 if reduce else 0.0) + (u + u * z * f)
    angle = 0.5 * math.pi - angle if swap else angle
    angle = math.pi - angle if x < 0.0 else angle
    # A sine just below zero with a negative cosine rounds to π: keep +π (the range is (−π, π]).
    return -angle if y < 0.0 and angle < math.pi else angle


@njit(cache=True, nogil=True, error_model="numpy", fastmath={"contract"})
def angles_from_cos_sin(cosines, sines):
    """Overwrite the flat array ``cosines`` with atan2(sines, cosines), elementwise (vectorised)."""
    for i in range(cosines.shape[0]):
        cosines[i] = atan2(sines[i], cosines[i])


@_jit
def put4(t: tuple, i: int, v: object) -> tuple:  # type: ignore[type-arg]
    """The 4-tuple t with entry i set to v (tuples are immutable; the kernels keep up to four
    roots or branches in them, so that nothing is allocated per pose)."""
    return (
        v if i == 0 else t[0],
        v if i == 1 else t[1],
        v if i == 2 else t[2],
        v if i == 3 else t[3],
    )


@_jit
def length2(a: float, b: float) -> float:
    """√(a² + b²) (the kernels' numbers are far from overflow, so no libm hypot)."""
    return math.sqrt(a * a + b * b)
