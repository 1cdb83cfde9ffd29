"""The target pose as every compiled solver reads it: checked, and its rotation made exact.

A pose handed to inverse kinematics is often rounded: printed to 6–9 digits, read from a JSON or
CSV file, cast to float32 on a GPU. Its rotation block is then a rotation only to ~1e-7, and a
solver that trusts it gets no exact solution at all. :func:`read_target` accepts a rotation block
within :data:`~screwik.tolerances.INPUT_RTOL` of orthonormal (and det > 0) and replaces it by the
nearest rotation, its orthogonal polar factor, computed by Björck's iteration
X ← X (3I − XᵀX) / 2 (Björck and Bowie 1971; Higham, *Functions of Matrices*, §8.3), which
converges quadratically from there: 2e-6 → 4e-12 → round-off in two steps. The solver then solves
that rotation exactly, and reports how far the input was from it (``max |R_in − R|`` entrywise).

The rules, in order (each a status code the Python face turns into a ``ValueError``):

1. every entry finite;
2. bottom row [0, 0, 0, 1] to ``INPUT_RTOL``;
3. the rotation block orthonormal to ``INPUT_RTOL`` (max |RᵀR − I|) with det > 0;
4. the position within :data:`~screwik.tolerances.MAX_DISTANCE_RATIO` × length_scale of the
   base origin: farther is surely a unit mistake (millimetres given to a robot in metres) or
   garbage, and is refused rather than answered (float64 cannot solve a pose 1e155 away).
"""

from __future__ import annotations

import math

from numba import njit

from . import _vec3 as v3
from .tolerances import INPUT_RTOL, MAX_DISTANCE_RATIO

__all__ = ["STATUS_MESSAGES", "read_target"]

OK, NOT_FINITE, BAD_BOTTOM_ROW, NOT_ROTATION, TOO_FAR = 0, 1, 2, 3, 4

STATUS_MESSAGES = {
    NOT_FINITE: "contains NaN or infinity",
    BAD_BOTTOM_ROW: "does not have bottom row [0, 0, 0, 1]",
    NOT_ROTATION: (
        f"has a rotation block that is not a rotation (|R^T R - I| > {INPUT_RTOL:g} or det <= 0); "
        "for a rounded matrix, screwik.poses.nearest_rotation gives the rotation it stands for"
    ),
    TOO_FAR: (
        f"is more than {MAX_DISTANCE_RATIO:g} times the robot's length scale from its base: "
        "check the unit of length (millimetres for a robot in metres?)"
    ),
}

_jit = njit(cache=True, nogil=True, error_model="numpy")
# read_target returns 14 numbers: inlined by LLVM into each kernel rather than called (a call
# passes them through memory).
_inline = njit(cache=True, nogil=True, error_model="numpy", forceinline=True)

# Below this Gram error the block is a rotation to round-off and is used as it is.
_ROUND_OFF = 4e-16


@_jit
def _gram_error(X):
    """max |XᵀX − I| entrywise, X a Mat3 (tuple of rows)."""
    err = 0.0
    for a in range(3):
        for b in range(3):
            g = X[0][a] * X[0][b] + X[1][a] * X[1][b] + X[2][a] * X[2][b]
            err = max(err, abs(g - (1.0 if a == b else 0.0)))
    return err


@_jit
def _det(X):
    return v3.dot(X[0], v3.cross(X[1], X[2]))


@_inline
def read_target(T, length_scale):
    """Check the pose T (4, 4) and return (status, R, p, deviation).

    R (Mat3) is the nearest rotation to T's rotation block, p (Vec3) its translation, deviation
    the largest entrywise change made to the rotation block (0 when it was a rotation to
    round-off). When status is not OK, R, p and deviation are meaningless.
    """
    identity = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    zero = (0.0, 0.0, 0.0)
    for r in range(4):
        for c in range(4):
            if not math.isfinite(T[r, c]):
                return NOT_FINITE, identity, zero, 0.0
    if (
        abs(T[3, 0]) > INPUT_RTOL
        or abs(T[3, 1]) > INPUT_RTOL
        or abs(T[3, 2]) > INPUT_RTOL
        or abs(T[3, 3] - 1.0) > INPUT_RTOL
    ):
        return BAD_BOTTOM_ROW, identity, zero, 0.0
    R_in = ((T[0, 0], T[0, 1], T[0, 2]), (T[1, 0], T[1, 1], T[1, 2]), (T[2, 0], T[2, 1], T[2, 2]))
    p = (T[0, 3], T[1, 3], T[2, 3])
    err = _gram_error(R_in)
    if err > INPUT_RTOL or not _det(R_in) > 0.0:
        return NOT_ROTATION, identity, zero, 0.0
    if v3.norm(p) > MAX_DISTANCE_RATIO * length_scale:
        return TOO_FAR, identity, zero, 0.0
    X = R_in
    for _ in range(4):  # quadratic: from INPUT_RTOL to round-off in 2, at most 3 steps
        if err <= _ROUND_OFF:
            break
        G = v3.mat_mul(v3.transpose(X), X)
        H = (
            (1.5 - 0.5 * G[0][0], -0.5 * G[0][1], -0.5 * G[0][2]),
            (-0.5 * G[1][0], 1.5 - 0.5 * G[1][1], -0.5 * G[1][2]),
            (-0.5 * G[2][0], -0.5 * G[2][1], 1.5 - 0.5 * G[2][2]),
        )
        X = v3.mat_mul(X, H)
        err = _gram_error(X)
    deviation = 0.0
    for r in range(3):
        for c in range(3):
            deviation = max(deviation, abs(X[r][c] - R_in[r][c]))
    return OK, X, p, deviation
