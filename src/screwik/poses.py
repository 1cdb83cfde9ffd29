"""Poses as position + fixed-axis xyz angles: the convention of the paper's Table 3.

Table 3 lists each pose as x, y, z and Rx, Ry, Rz: rotations about the *fixed* (base) axes x, then
y, then z (extrinsic x-y-z, equivalently intrinsic z-y'-x''), so

    R = Rz(rz) · Ry(ry) · Rx(rx).

Checked against the paper: pose 3 of Table 3 (37.39°, 88.7°, −4.57°) gives the rotation printed in
eq. (23) to its printed digits (``tests/test_poses.py``). Angles are radians, as everywhere in the
API; convert degrees at the edges.

Gimbal lock
-----------
:func:`xyz_fixed_from_rotation` returns ry ∈ [−π/2, π/2] and rx, rz ∈ (−π, π]. When cos ry (the
sine of the angle between the base z axis and the x axis after the ry turn) is at most
``tolerances.SINGULAR_RTOL``, only rz − rx (ry = +π/2) or rz + rx (ry = −π/2) is defined; screwik
then chooses rx = 0 deterministically and puts the whole turn in rz.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._validation import FloatArray, as_float_array, as_poses, broadcast_batch, check_rotation
from .tolerances import SINGULAR_RTOL


def _rotation_from_xyz_fixed(angles: FloatArray) -> FloatArray:
    cx, cy, cz = np.cos(angles[..., 0]), np.cos(angles[..., 1]), np.cos(angles[..., 2])
    sx, sy, sz = np.sin(angles[..., 0]), np.sin(angles[..., 1]), np.sin(angles[..., 2])
    R = np.empty((*angles.shape[:-1], 3, 3))
    R[..., 0, 0] = cz * cy
    R[..., 0, 1] = cz * sy * sx - sz * cx
    R[..., 0, 2] = cz * sy * cx + sz * sx
    R[..., 1, 0] = sz * cy
    R[..., 1, 1] = sz * sy * sx + cz * cx
    R[..., 1, 2] = sz * sy * cx - cz * sx
    R[..., 2, 0] = -sy
    R[..., 2, 1] = cy * sx
    R[..., 2, 2] = cy * cx
    return R


def _xyz_fixed_from_rotation(R: FloatArray) -> FloatArray:
    # Row 3 of Rz·Ry·Rx is [−sin ry, cos ry sin rx, cos ry cos rx].
    cos_ry = np.hypot(R[..., 2, 1], R[..., 2, 2])
    ry = np.arctan2(-R[..., 2, 0], cos_ry)
    locked = cos_ry <= SINGULAR_RTOL
    rx = np.where(locked, 0.0, np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    # rz from N = R · Rx(rx)ᵀ = Rz(rz) · Ry(ry), whose column 2 is [−sin rz, cos rz, 0]: taking rz
    # relative to the rx found keeps R reproduced to round-off even close to gimbal lock.
    cx, sx = np.cos(rx), np.sin(rx)
    n01 = R[..., 0, 1] * cx - R[..., 0, 2] * sx
    n11 = R[..., 1, 1] * cx - R[..., 1, 2] * sx
    rz = np.arctan2(-n01, n11)
    return np.stack([rx, ry, rz], axis=-1)


def rotation_from_xyz_fixed(angles: ArrayLike) -> FloatArray:
    """Rotation of fixed-axis xyz angles: ``R = Rz(rz) · Ry(ry) · Rx(rx)``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        ``[rx, ry, rz]`` in radians: turns about the fixed x, then y, then z axis.

    Returns
    -------
    ndarray, shape (..., 3, 3)
    """
    return _rotation_from_xyz_fixed(as_float_array(angles, "angles", (3,)))


def xyz_fixed_from_rotation(R: ArrayLike) -> FloatArray:
    """Fixed-axis xyz angles of a rotation, the inverse of :func:`rotation_from_xyz_fixed`.

    ``ry = atan2(−R₃₁, hypot(R₃₂, R₃₃)) ∈ [−π/2, π/2]``, ``rx = atan2(R₃₂, R₃₃)``, and rz from
    ``R · Rx(rx)ᵀ = Rz(rz) · Ry(ry)``. At gimbal lock (cos ry ≤ ``tolerances.SINGULAR_RTOL``)
    rx = 0 is chosen and rz carries the whole turn about the vertical; R is then reproduced to
    within cos ry.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthonormal with det +1 within ``tolerances.INPUT_RTOL``).

    Returns
    -------
    ndarray, shape (..., 3)
        ``[rx, ry, rz]`` in radians; rx, rz in (−π, π].

    Raises
    ------
    ValueError
        If ``R`` has the wrong shape, non-finite entries or is not a rotation.
    """
    R = as_float_array(R, "R", (3, 3))
    check_rotation(R, "R")
    return _xyz_fixed_from_rotation(R)


def pose_from_xyz_fixed(position: ArrayLike, angles: ArrayLike) -> FloatArray:
    """Pose of a position and fixed-axis xyz angles (a row of Table 3, angles in radians).

    Parameters
    ----------
    position : array_like, shape (..., 3)
        Translation [x, y, z].
    angles : array_like, shape (..., 3)
        ``[rx, ry, rz]`` in radians, ``R = Rz(rz) · Ry(ry) · Rx(rx)``. Broadcasts with ``position``.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``[[R, position], [0, 1]]``.
    """
    p = as_float_array(position, "position", (3,))
    a = as_float_array(angles, "angles", (3,))
    batch = broadcast_batch({"position": p, "angles": a}, {"position": 1, "angles": 1})
    T = np.zeros((*batch, 4, 4))
    T[..., :3, :3] = _rotation_from_xyz_fixed(a)
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def xyz_fixed_from_pose(T: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Position and fixed-axis xyz angles of a pose, the inverse of :func:`pose_from_xyz_fixed`.

    Parameters
    ----------
    T : array_like, shape (..., 4, 4)
        Poses.

    Returns
    -------
    position : ndarray, shape (..., 3)
    angles : ndarray, shape (..., 3)
        ``[rx, ry, rz]`` in radians, as :func:`xyz_fixed_from_rotation` (same gimbal-lock rule).
    """
    T = as_poses(T, "T")
    return T[..., :3, 3].copy(), _xyz_fixed_from_rotation(T[..., :3, :3])


def nearest_rotation(M: ArrayLike) -> FloatArray:
    """The rotation nearest to ``M`` in the Frobenius norm: U diag(1, 1, det(U Vᵀ)) Vᵀ.

    For a matrix that is a rotation up to printing or measurement error (eq. (23) of the paper,
    printed to five significant figures, is off by 1e-5), this gives the rotation it stands for;
    screwik's inputs are checked to ``tolerances.INPUT_RTOL`` and never corrected silently.
    The solution of the orthogonal Procrustes problem, from the SVD M = U S Vᵀ.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Proper rotations (det = +1).

    Raises
    ------
    ValueError
        If ``M`` has the wrong shape or non-finite entries.
    """
    M = as_float_array(M, "M", (3, 3))
    U, _, Vt = np.linalg.svd(M)
    sign = np.sign(np.linalg.det(U @ Vt))
    sign = np.where(sign == 0.0, 1.0, sign)
    D = np.ones((*M.shape[:-2], 3))
    D[..., 2] = sign
    return (U * D[..., None, :]) @ Vt


__all__ = [
    "nearest_rotation",
    "pose_from_xyz_fixed",
    "rotation_from_xyz_fixed",
    "xyz_fixed_from_pose",
    "xyz_fixed_from_rotation",
]
