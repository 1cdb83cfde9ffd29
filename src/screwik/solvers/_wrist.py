"""The spherical wrist, compiled: θ4, θ5, θ6 of three axes through one point.

:func:`spherical_wrist` solves θ4, θ5, θ6 of three axes through one point once the arm's
rotation is known: NIKA-T's steps 5 and 6 (:mod:`screwik.solvers.offset_wrist`) and the
spherical-wrist family's last step. With R_w the rotation the wrist must make,

1. θ4, θ5 by sp2: rot(ω4, θ4) rot(ω5, θ5) ω6 = R_w ω6 (two solutions);
2. θ6 by sp1: rot(ω6, θ6) x6 = R5ᵀ R4ᵀ R_w x6, x6 a unit vector ⟂ ω6.

Axes 4 and 6 aligned (R_w ω6 on axis 4) is the wrist singularity: θ4 is free and taken from the
seed (θ4 and θ4 + π fill the two slots), θ5 then by sp1 and θ6 as above, all flagged singular.

**The orthogonal wrist** of nearly every industrial arm — ω6 = σ ω4 (σ = ±1) and ω5 ⟂ ω4 at zero
joints — takes a shortcut (:func:`orthogonal_sign` decides it once per robot, to
:data:`~screwik.tolerances.SHORTCUT_ATOL`). In the frame (ω4, ω5, ω4 × ω5), rot(ω4, θ4) rot(ω5, θ5)
ω4 = (cos θ5, sin θ4 sin θ5, −cos θ4 sin θ5), so with a = σ ω4ᵀ R_w ω6, b = ω5ᵀ R_w ω6, c = (ω4 ×
ω5)ᵀ R_w ω6 and r = √(b² + c²) = |sin θ5|, the first solution — the one sp2 returns first — is (cos
θ4, sin θ4) = (−c, b) / r, (cos θ5, sin θ5) = (a, σ r) (normalised), and the second is (θ4 + π, −θ5,
θ6 + π): rot(ω4, π) flips ω5 and, ω6 being ±ω4, cancels rot(ω6, π). θ6 is still solved by sp1 (in
that frame's coordinates) for the computed θ4, θ5, so that its error compensates theirs (near the
singularity θ4 and θ6 are each ill-conditioned, their sum is not). That is half the arithmetic of
sp2 and two sp1; near the singularity (r ≤ ``sing``) the general route above is taken.

Angles are carried as roots (cos θ, sin θ), the convention of :mod:`screwik.subproblems`.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

from .. import _vec3 as v3
from ..subproblems import sp1_kernel, sp2_kernel
from ..tolerances import SHORTCUT_ATOL
from ._slots import free_root, turned

__all__ = ["orthogonal_sign", "spherical_wrist"]


def orthogonal_sign(
    w4: NDArray[np.float64], w5: NDArray[np.float64], w6: NDArray[np.float64]
) -> float:
    """σ = ±1 when ω6 = σ ω4 and ω5 ⟂ ω4 to :data:`~screwik.tolerances.SHORTCUT_ATOL` (unit
    vectors at zero joints): the wrist takes the orthogonal shortcut. 0.0 otherwise."""
    sign = 1.0 if float(w4 @ w6) > 0.0 else -1.0
    if abs(float(w4 @ w5)) <= SHORTCUT_ATOL and np.max(np.abs(w6 - sign * w4)) <= SHORTCUT_ATOL:
        return sign
    return 0.0


_jit = njit(cache=True, nogil=True, error_model="numpy")


@_jit
def spherical_wrist(w4, w5, w6, x6, target6, target_x, seed4, tol, sing, sign46):
    """θ4, θ5, θ6 with rot(ω4, θ4) rot(ω5, θ5) rot(ω6, θ6) = R_w, given R_w ω6 = ``target6`` and
    R_w x6 = ``target_x`` (axes through one point, unit vectors; ``tol``, ``sing`` the
    dimensionless exactness and singularity tolerances; ``sign46`` the robot's
    :func:`orthogonal_sign`).

    Returns (count, solutions, least_squares, singular): ``count`` 1 (least squares: the
    closest wrist) or 2 solutions, each (root4, root5, root6) with its own least-squares flag.
    """
    if sign46 != 0.0:  # the orthogonal wrist (module docstring), in the frame (ω4, ω5, ω4 × ω5)
        e3 = v3.cross(w4, w5)
        b = v3.dot(w5, target6)
        c = v3.dot(e3, target6)
        r = v3.length2(b, c)
        if r > sing:
            a = sign46 * v3.dot(w4, target6)
            n5 = v3.length2(a, r)
            c4, s4 = -c / r, b / r
            c5, s5 = a / n5, sign46 * r / n5
            # θ6 by sp1 on v = R5ᵀ R4ᵀ R_w x6, its two rotations about frame axes done in
            # frame coordinates: about ω4 by −θ4, then about ω5 by −θ5.
            x, y, z = v3.dot(w4, target_x), v3.dot(w5, target_x), v3.dot(e3, target_x)
            y, z = c4 * y + s4 * z, c4 * z - s4 * y
            x, z = c5 * x - s5 * z, s5 * x + c5 * z
            # rot(ω6, θ6) x6 = v, ω6 = σ ω4, x6 = (0, p, q) and v = (x, y, z) in the frame.
            p, q = v3.dot(w5, x6), v3.dot(e3, x6)
            n_p, n_v = v3.length2(p, q), v3.length2(y, z)
            ls6 = abs(n_p - n_v) > tol or abs(x) > tol
            rho = n_p * n_v
            root6 = (1.0, 0.0)
            if rho > 0.0:
                root6 = ((p * y + q * z) / rho, sign46 * (p * z - q * y) / rho)
            root4, root5 = (c4, s4), (c5, s5)
            second = (turned(root4), (c5, -s5), turned(root6))
            return 2, ((root4, root5, root6), second), (ls6, ls6), False
    wrist_a, wrist_b, ls_w, free_w, margin_w = sp2_kernel(w6, target6, w4, w5, tol)
    free4 = free_w or v3.norm(v3.reject(target6, w4)) <= sing
    if free4:  # axes 4 and 6 aligned: θ4 from the seed, θ5 by sp1 below
        root4 = free_root(seed4)
        pairs = ((root4, wrist_a[1]), (turned(root4), wrist_a[1]))
    else:
        pairs = (wrist_a, wrist_b)
    singular = free4 or margin_w < sing
    zero = (1.0, 0.0)
    solutions = ((zero, zero, zero), (zero, zero, zero))
    flags = (False, False)
    count = 1 if ls_w else 2
    for k in range(count):
        root4, root5 = pairs[k]
        ls5 = False
        if free4:
            root5, ls5, _ = sp1_kernel(w6, v3.rotate(w4, root4[0], -root4[1], target6), w5, tol)
        x_after4 = v3.rotate(w4, root4[0], -root4[1], target_x)
        x6_target = v3.rotate(w5, root5[0], -root5[1], x_after4)
        root6, ls6, _ = sp1_kernel(x6, x6_target, w6, tol)
        solution = (root4, root5, root6)
        ls = ls_w or ls5 or ls6
        if k == 0:
            solutions = (solution, solutions[1])
            flags = (ls, flags[1])
        else:
            solutions = (solutions[0], solution)
            flags = (flags[0], ls)
    return count, solutions, flags, singular
