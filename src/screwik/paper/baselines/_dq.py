"""Unit dual quaternions and Plücker lines, plain Python, for the dual-quaternion method.

A quaternion is a tuple (w, x, y, z); a dual quaternion σ = r + ε d a pair (r, d) of them. A rigid
motion "rotate by the unit quaternion r, then translate by t" is σ = r + ε ½ t r (t as the pure
quaternion (0, t)); it moves a point p to r p r* + t, with t = 2 d r* (vector part).

The motion of a revolute joint, angle θ about the line with unit direction l through the point p,
is the screw (Clifford's / Study's form, zero pitch)

    σ(θ) = cos(θ/2) + sin(θ/2) (l + ε m),      m = p × l,

where (l, m) are the Plücker coordinates of the axis. A line L = l + ε m (pure dual quaternion) is
carried by σ to σ L σ̄ (σ̄ = r* + ε d*, the quaternion conjugate of both parts): direction R l,
moment R m + t × R l.

References: J. M. McCarthy, *Introduction to Theoretical Kinematics* (1990), ch. 7 (dual
quaternions, the screw of a line); the same formulas as used by Sariyildiz and Temeltas
(:mod:`screwik.paper.baselines.dual_quaternion`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ._vectors import Vec, add, cross, scale

Quaternion = tuple[float, float, float, float]
DualQuaternion = tuple[Quaternion, Quaternion]


def qmul(a: Quaternion, b: Quaternion) -> Quaternion:
    """The Hamilton product a b."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def qconj(a: Quaternion) -> Quaternion:
    return (a[0], -a[1], -a[2], -a[3])


def qrotate(r: Quaternion, v: Vec) -> Vec:
    """r v r* for a unit quaternion r: v + 2w (u × v) + 2 u × (u × v), u the vector part."""
    w, u = r[0], (r[1], r[2], r[3])
    uv = cross(u, v)
    return add(add(v, scale(2.0 * w, uv)), scale(2.0, cross(u, uv)))


def dq_mul(a: DualQuaternion, b: DualQuaternion) -> DualQuaternion:
    """(a_r + ε a_d)(b_r + ε b_d) = a_r b_r + ε (a_r b_d + a_d b_r)."""
    real = qmul(a[0], b[0])
    d1, d2 = qmul(a[0], b[1]), qmul(a[1], b[0])
    return real, (d1[0] + d2[0], d1[1] + d2[1], d1[2] + d2[2], d1[3] + d2[3])


def dq_conj(a: DualQuaternion) -> DualQuaternion:
    """σ̄ = r* + ε d*: for a unit dual quaternion, the inverse motion."""
    return qconj(a[0]), qconj(a[1])


def dq_screw(direction: Vec, moment: Vec, theta: float) -> DualQuaternion:
    """The zero-pitch screw by θ about the line with Plücker coordinates (direction, moment)."""
    c, s = math.cos(0.5 * theta), math.sin(0.5 * theta)
    return (
        (c, s * direction[0], s * direction[1], s * direction[2]),
        (0.0, s * moment[0], s * moment[1], s * moment[2]),
    )


def dq_translation(sigma: DualQuaternion) -> Vec:
    """t = 2 d r* (vector part): the translation of the motion σ."""
    t = qmul(sigma[1], qconj(sigma[0]))
    return (2.0 * t[1], 2.0 * t[2], 2.0 * t[3])


def dq_point(sigma: DualQuaternion, p: Vec) -> Vec:
    """The point p moved by σ: r p r* + t."""
    return add(qrotate(sigma[0], p), dq_translation(sigma))


def dq_line(sigma: DualQuaternion, direction: Vec, moment: Vec) -> tuple[Vec, Vec]:
    """The Plücker line (direction, moment) moved by σ: σ L σ̄, as (direction, moment)."""
    line = ((0.0, *direction), (0.0, *moment))
    moved = dq_mul(dq_mul(sigma, line), dq_conj(sigma))
    real, dual = moved
    return (real[1], real[2], real[3]), (dual[1], dual[2], dual[3])


def dq_from_pose(T: NDArray[np.float64]) -> DualQuaternion:
    """The unit dual quaternion of the pose T (4, 4) (rotation by Shepperd's method)."""
    R = T[:3, :3]
    trace = float(R[0, 0] + R[1, 1] + R[2, 2])
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        r = (0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s)
    elif R[0, 0] >= R[1, 1] and R[0, 0] >= R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        r = ((R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s)
    elif R[1, 1] >= R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        r = ((R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        r = ((R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s)
    rotation = tuple(float(x) for x in r)
    t = (0.0, float(T[0, 3]), float(T[1, 3]), float(T[2, 3]))
    half = qmul(t, rotation)  # type: ignore[arg-type]
    return rotation, (0.5 * half[0], 0.5 * half[1], 0.5 * half[2], 0.5 * half[3])  # type: ignore[return-value]


def dq_to_pose(sigma: DualQuaternion) -> NDArray[np.float64]:
    """The pose (4, 4) of the unit dual quaternion σ."""
    w, x, y, z = sigma[0]
    T = np.eye(4)
    T[:3, :3] = (
        (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)),
        (2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)),
        (2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)),
    )
    T[:3, 3] = dq_translation(sigma)
    return T
