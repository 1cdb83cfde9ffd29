"""The packed POE chain of a 6R arm, and what is left of its numba kernels.

:func:`pack_chain` packs a robot's chain for the compiled kernels of ``src/screwik/_core/chain.h``
(forward kinematics, the space Jacobian, damped Newton: :meth:`screwik.Robot.fk`,
:meth:`~screwik.Robot.jacobian`, the refinement of calibrated arms and the C solvers), which
read its layout from the constants below (setup.py writes them into ``_core/layout.h``). The numba
kernels here are the ones the three-parallel solver, still compiled by numba, calls (the
Levenberg–Marquardt polish of :mod:`screwik.solvers.three_parallel`): the same operations, in the
same order, as chain.h's.

A chain is packed once per robot into a flat float64 vector (:func:`pack_chain`): per joint the
unit axis ω_i, a point p_i on it and the two vectors ω_i × p_i and ω_i × (ω_i × p_i), then the
home rotation and translation and the length scale. For a unit revolute twist
(Murray, Li and Sastry, eqs. (2.14), (2.36))

    exp(ξ̂_i θ) = [[R, (I − R) p_i], [0, 1]],   R = I + sin θ ω̂_i + (1 − cos θ) ω̂_i²,

and (I − R) p_i = −(sin θ ω_i × p_i + (1 − cos θ) ω_i × (ω_i × p_i)): no matrix is built for a
joint, only its rotation (a tuple of rows, as in :mod:`screwik._vec3`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit
from numpy.typing import NDArray

from . import _vec3 as v3

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["CHAIN_SIZE", "pack_chain"]

# Layout of the packed chain: 12 numbers per joint (ω, p, ω × p, ω × (ω × p)), then the home
# rotation (9, row-major), the home translation (3) and the length scale (1).
_JOINT = 12
_HOME_R = 6 * _JOINT
_HOME_P = _HOME_R + 9
_SCALE = _HOME_P + 3
CHAIN_SIZE = _SCALE + 1


def pack_chain(robot: Robot) -> NDArray[np.float64]:
    """The flat parameter vector of ``robot``'s chain read by the kernels (read-only)."""
    out = np.empty(CHAIN_SIZE)
    w, p = robot.axes, robot.points
    wp = np.cross(w, p)
    wwp = np.cross(w, wp)
    for i in range(6):
        out[_JOINT * i : _JOINT * (i + 1)] = np.concatenate([w[i], p[i], wp[i], wwp[i]])
    out[_HOME_R:_HOME_P] = robot.home[:3, :3].ravel()
    out[_HOME_P:_SCALE] = robot.home[:3, 3]
    out[_SCALE] = robot.length_scale
    out.setflags(write=False)
    return out


_jit = njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _joint(C, i, c, s):
    """Rotation (Mat3) and translation (Vec3) of exp(ξ̂_i θ), given c = cos θ, s = sin θ."""
    b = _JOINT * i
    k = (C[b], C[b + 1], C[b + 2])
    wp = (C[b + 6], C[b + 7], C[b + 8])
    wwp = (C[b + 9], C[b + 10], C[b + 11])
    v = 1.0 - c
    x, y, z = k
    R = (
        (c + v * x * x, v * x * y - s * z, v * x * z + s * y),
        (v * x * y + s * z, c + v * y * y, v * y * z - s * x),
        (v * x * z - s * y, v * y * z + s * x, c + v * z * z),
    )
    t = (
        -(s * wp[0] + v * wwp[0]),
        -(s * wp[1] + v * wwp[1]),
        -(s * wp[2] + v * wwp[2]),
    )
    return R, t


@_jit
def _home(C):
    b = _HOME_R
    R = (
        (C[b], C[b + 1], C[b + 2]),
        (C[b + 3], C[b + 4], C[b + 5]),
        (C[b + 6], C[b + 7], C[b + 8]),
    )
    return R, (C[_HOME_P], C[_HOME_P + 1], C[_HOME_P + 2])


@_jit
def fk_and_jacobian(C, q, J):
    """T_base_tool(q) as (R, p), and the space Jacobian written into J (6, 6), rows [v; ω].

    Column i is the twist of joint i at q in the base frame: [−ω′ × p′, ω′] with ω′ = R ω_i and
    p′ = R p_i + t, (R, t) the motion of the joints before i.
    """
    R_acc = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    p_acc = (0.0, 0.0, 0.0)
    for i in range(6):
        b = _JOINT * i
        w_i = v3.mat_vec(R_acc, (C[b], C[b + 1], C[b + 2]))
        p_i = v3.add(v3.mat_vec(R_acc, (C[b + 3], C[b + 4], C[b + 5])), p_acc)
        v_i = v3.cross(p_i, w_i)  # −ω′ × p′
        for r in range(3):
            J[r, i] = v_i[r]
            J[r + 3, i] = w_i[r]
        R_i, t_i = _joint(C, i, math.cos(q[i]), math.sin(q[i]))
        p_acc = v3.add(p_acc, v3.mat_vec(R_acc, t_i))
        R_acc = v3.mat_mul(R_acc, R_i)
    R_home, p_home = _home(C)
    return v3.mat_mul(R_acc, R_home), v3.add(v3.mat_vec(R_acc, p_home), p_acc)


@_jit
def rotation_error(R_target, R):
    """ω with exp(ω̂) R = R_target: the rotation vector of R_target Rᵀ (accurate near 0 and π)."""
    E = v3.mat_mul(R_target, v3.transpose(R))
    u = (0.5 * (E[2][1] - E[1][2]), 0.5 * (E[0][2] - E[2][0]), 0.5 * (E[1][0] - E[0][1]))
    sin_a = v3.norm(u)
    cos_a = 0.5 * (E[0][0] + E[1][1] + E[2][2] - 1.0)
    angle = math.atan2(sin_a, cos_a)
    # A small angle: sin a = a (1 − a²/6 ...) is a to round-off below 1e-7 rad (a numerical
    # switch, not a tolerance).
    if sin_a < 1e-7 and cos_a > 0.0:
        return u
    if cos_a < -0.9:  # near π the skew part vanishes: take the axis from the symmetric part
        # E + Eᵀ = 2 cos a I + 2 (1 − cos a) k kᵀ: the largest diagonal entry gives k robustly.
        d = (E[0][0], E[1][1], E[2][2])
        j = 0 if d[0] >= d[1] and d[0] >= d[2] else (1 if d[1] >= d[2] else 2)
        col = (0.5 * (E[0][j] + E[j][0]), 0.5 * (E[1][j] + E[j][1]), 0.5 * (E[2][j] + E[j][2]))
        col = (col[0] - cos_a * (j == 0), col[1] - cos_a * (j == 1), col[2] - cos_a * (j == 2))
        n = v3.norm(col)
        k = v3.scale(1.0 / n, col)
        if v3.dot(k, u) < 0.0:
            k = v3.scale(-1.0, k)
        return v3.scale(angle, k)
    return v3.scale(angle / sin_a, u)


@_jit
def pose_residual(C, R_target, p_target, R, p):
    """(position error / length scale, rotation error in radians) of (R, p) against the target."""
    dp = v3.sub(p_target, p)
    return v3.norm(dp) / C[_SCALE], v3.norm(rotation_error(R_target, R))


@_jit
def _solve_damped(J, e, mu, dq, A):
    """dq = (JᵀJ + μ I)⁻¹ Jᵀ e by Cholesky; A (6, 7) is workspace. Returns False if not SPD."""
    for r in range(6):
        for c in range(r + 1):
            acc = 0.0
            for k in range(6):
                acc += J[k, r] * J[k, c]
            A[r, c] = acc
        A[r, r] += mu
        acc = 0.0
        for k in range(6):
            acc += J[k, r] * e[k]
        A[r, 6] = acc
    return cholesky_solve6(A, dq)


@_jit
def cholesky_solve6(A, dq):
    """dq = A⁻¹ b for the normal equations assembled in A (6, 7): the symmetric matrix in the
    lower triangle of A[:, :6], b in A[:, 6]; A is overwritten by the factor. Returns False if
    the matrix is not positive definite (dq is then not written)."""
    for r in range(6):  # Cholesky A = L Lᵀ in the lower triangle
        acc = A[r, r]
        for k in range(r):
            acc -= A[r, k] * A[r, k]
        if not acc > 0.0:
            return False
        diag = math.sqrt(acc)
        A[r, r] = diag
        for i in range(r + 1, 6):
            acc = A[i, r]
            for k in range(r):
                acc -= A[i, k] * A[r, k]
            A[i, r] = acc / diag
    for r in range(6):  # L y = b
        acc = A[r, 6]
        for k in range(r):
            acc -= A[r, k] * dq[k]
        dq[r] = acc / A[r, r]
    for r in range(5, -1, -1):  # Lᵀ x = y
        acc = dq[r]
        for k in range(r + 1, 6):
            acc -= A[k, r] * dq[k]
        dq[r] = acc / A[r, r]
    return True
