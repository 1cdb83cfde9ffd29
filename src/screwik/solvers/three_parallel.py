"""All 8 closed-form solutions of 6R arms with three consecutive parallel axes 2 ∥ 3 ∥ 4.

The family :attr:`~screwik.families.Family.THREE_PARALLEL`: axes 2, 3, 4 parallel to one
direction k, axis 1 and axis 5 not parallel to k, any offsets, and no other special pair (the
UR's meeting wrist axes 5, 6 are the special case :attr:`~screwik.families.Family.UR_TYPE`,
which this solver solves too). After Elias and Wen ("IK-Geo", 2022, the three-parallel case),
with T the target, M the home pose, R_t = R_T R_Mᵀ = R1 ⋯ R6 and e_i = exp(ξ̂_i θ_i):

1. θ1 and θ5 (:func:`~screwik.subproblems.sp6`, a quartic, up to four pairs). Rotations about
   axes parallel to k keep k-components, so R2 R3 R4 drops out of two equations:

   * orientation, kᵀ R1ᵀ R_t ω6 = kᵀ R5 R6 ω6: (R_t ω6)ᵀ rot(ω1, θ1) k − kᵀ rot(ω5, θ5) ω6 = 0;
   * position of the point q6 on axis 6 (the foot of the common normal with axis 5, so that
     the two equations are as independent as the geometry allows), p6 = T M⁻¹ q6 =
     e1 e2 e3 e4 e5 q6: (p6 − q1)ᵀ rot(ω1, θ1) k − kᵀ rot(ω5, θ5)(q6 − q5) = kᵀ(q5 − q1),
     divided by the length scale.

   For the UR (axes 5, 6 meet, q6 = q5) the second equation has no θ5: sp6 then solves it as
   an sp4 in θ1 and the first as an sp4 in θ5 — the UR closed form.
2. θ6 by sp1: rot(ω6, θ6)(R_tᵀ R1 k) = R5ᵀ k (the transpose of the first equation's identity).
3. θ2 + θ3 + θ4 by sp1 about k: R2 R3 R4 = R1ᵀ R_t R6ᵀ R5ᵀ applied to a vector ⟂ k.
4. θ3 by sp3: with y = e1⁻¹ p6 and z = e5 q6, e2 e3 e4 z = y gives e2 e3 q4 = y − R2R3R4 (z − q4)
   =: y′, a planar two-link problem: ‖e3 q4 − q2‖ = the in-plane distance of y′ from axis 2.
5. θ2 by sp1: rot(ω2, θ2)(e3 q4 − q2) = y′ − q2; then θ4 = θ234 − θ2 − θ3 (signs for axes
   antiparallel to axis 2).

Slots: solution ``2 i + j`` takes sp6 solution i (sorted by θ1) and θ3 root j. Missing branches
are NaN and invalid.

Singular cases, flagged and solved deterministically:

* axis 6 parallel to k (R_tᵀ R1 k on axis 6): θ6 is free — the seed's θ6 — and θ2 + θ3 + θ4
  then absorbs the rest (for the UR this is θ5 = 0);
* two sp6 solutions meeting (its Jacobian singular: |det J| / ‖J‖² < SINGULAR_RTOL), or an
  angle dropping out of both sp6 equations (the seed's);
* the arm stretched or folded (θ3's two roots coincide), or e3 q4 on axis 2 (θ2 free: the
  seed's).

Near a double root of sp6 (margin below ``_POLISH_MARGIN``) the closed form loses accuracy —
θ1 and θ5 come out only to about ε / margin, √ε at the root, and sp6's equations are only two
of the pose's six. There the pair is refined on more of the pose: Levenberg–Marquardt in
(θ1, θ5, θ6) on the whole vector identity rot(ω6, θ6) R_tᵀ R1 k = R5ᵀ k (sp6 uses only its
ω6-component, a maximum at the singularity, where the whole vector still fixes θ1 and θ5 to
first order) and the position equation. The slot is then checked on the robot's chain and, if
still off, polished by Levenberg–Marquardt on :mod:`screwik._chain`'s forward kinematics; one
that does not converge is flagged ``unconverged``. This is where axis 6 joins the parallel
axes (the UR's θ5 = 0).

Out of reach: sp6 without an exact pair returns its least-squares pair (the minimiser of the
two equations' residual, numerically); an unreachable in-plane distance gives θ3's stretched or
folded elbow (sp3's least squares), both flagged least squares, and the remaining joints are
solved for them. So a least-squares slot is a configuration close to the pose, not in general
the closest one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit, prange
from numpy.typing import NDArray

from .. import _vec3 as v3
from .._chain import (
    CHAIN_SIZE,
    _solve_damped,
    fk_and_jacobian,
    pack_chain,
    pose_residual,
    rotation_error,
)
from .._target import OK, read_target
from ..families import Family, axis_pairs, require
from ..solutions import UNCONVERGED
from ..subproblems import sp1_kernel, sp3_kernel, sp6_kernel
from ..tolerances import FK_CHECK_RTOL, NEAR_FAMILY_RTOL, SINGULAR_RTOL, SOLVE_RTOL
from ._base import Kernels, KernelSolver
from ._slots import (
    c_arrays,
    clear_slots,
    close_slots,
    field_offsets,
    free_root,
    open_slots,
    pack_fields,
    seed_row,
    turned,
    vec,
    write_slot,
)

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["ThreeParallelGeometry", "ThreeParallelSolver"]

N_SOLUTIONS = 8

_FIELDS = (
    ("k", 3), ("w1", 3), ("q1", 3), ("q2", 3), ("q3", 3), ("q4", 3), ("w5", 3), ("q5", 3),
    ("w6", 3), ("q6", 3), ("k_perp", 3), ("q6_tool", 3), ("w6_tool", 3), ("R_home", 9),
    ("sign3", 1), ("sign4", 1), ("reach_out", 1), ("reach_in", 1), ("tol_len", 1),
    ("sing_len", 1), ("tol_unit", 1), ("sing_unit", 1), ("length_scale", 1),
    ("chain", CHAIN_SIZE),
)  # fmt: skip
_OFFSET = field_offsets(_FIELDS)[0]
(
    K, W1, Q1, Q2, Q3, Q4, W5, Q5, W6, Q6, K_PERP, Q6_TOOL, W6_TOOL, R_HOME,
    SIGN3, SIGN4, REACH_OUT, REACH_IN, TOL_LEN, SING_LEN, TOL_UNIT, SING_UNIT, LENGTH_SCALE,
    CHAIN,
) = (_OFFSET[name] for name, _ in _FIELDS)  # fmt: skip

#: A slot whose sp6 pair has a margin below this (two pairs nearly meeting) has its pose
#: checked on the robot's chain and, if it is off by more than _POLISH_RESIDUAL, polished by
#: Levenberg–Marquardt (at most _NEWTON_STEPS steps): near such a double root sp6 gives θ1 and
#: θ5 only to about ε / margin (√ε at the root), which the later subproblems cannot undo; the
#: pair is refined first (_refine_pair, _PAIR_STEPS steps). Numerical switches,
#: not tolerances: the flags still come from SOLVE_RTOL, SINGULAR_RTOL and FK_CHECK_RTOL.
_POLISH_MARGIN = 1e-4
_POLISH_RESIDUAL = 64.0 * float(np.finfo(np.float64).eps)
_NEWTON_STEPS = 40
_PAIR_STEPS = 12


@dataclass(frozen=True)
class ThreeParallelGeometry:
    """What the kernel needs, extracted once from a robot (base frame, zero joints).

    Attributes
    ----------
    k : (3,)  direction of axis 2 (axes 3, 4 are ±k: ``sign3``, ``sign4``).
    w1, q1 : (3,)  axis 1 and a point on it.
    q2, q3, q4 : (3,)  points on axes 2, 3, 4.
    w5, q5, w6, q6 : (3,)  axes 5, 6 and the feet of their common normal (q6 the projection of
        q5 on axis 6 when they are parallel; q5 = q6 where they meet).
    k_perp : (3,)  a unit vector ⟂ k.
    q6_tool, w6_tool : (3,)  M⁻¹ q6 and R_Mᵀ ω6, in the tool frame.
    R_home : (3, 3)  rotation of the home pose M.
    sign3, sign4 : float  ±1, ω3 = sign3 k, ω4 = sign4 k.
    length_scale : float
    """

    k: NDArray[np.float64]
    w1: NDArray[np.float64]
    q1: NDArray[np.float64]
    q2: NDArray[np.float64]
    q3: NDArray[np.float64]
    q4: NDArray[np.float64]
    w5: NDArray[np.float64]
    q5: NDArray[np.float64]
    w6: NDArray[np.float64]
    q6: NDArray[np.float64]
    k_perp: NDArray[np.float64]
    q6_tool: NDArray[np.float64]
    w6_tool: NDArray[np.float64]
    R_home: NDArray[np.float64]
    sign3: float
    sign4: float
    length_scale: float
    chain: NDArray[np.float64]

    @property
    def elbow_reach(self) -> tuple[float, float]:
        """The nearest and farthest distance, in the plane ⟂ k, of e3 q4 from axis 2:
        |r3 − r2| and r3 + r2 with r2 = ‖(q3 − q2)⊥‖, r3 = ‖(q4 − q3)⊥‖."""
        k = self.k
        r2 = float(np.linalg.norm((self.q3 - self.q2) - ((self.q3 - self.q2) @ k) * k))
        r3 = float(np.linalg.norm((self.q4 - self.q3) - ((self.q4 - self.q3) @ k) * k))
        return abs(r3 - r2), r3 + r2

    @classmethod
    def from_robot(cls, robot: Robot) -> ThreeParallelGeometry:
        """Extract the geometry.

        Raises
        ------
        ValueError
            If the robot is not exactly in the family, or axes 5 and 6 are one line.
        """
        require(robot, Family.THREE_PARALLEL)
        w, q, L = robot.axes, robot.points, robot.length_scale
        pair56 = next(p for p in axis_pairs(robot) if p.joints == (5, 6))
        if pair56.parallel and pair56.distance <= NEAR_FAMILY_RTOL:
            raise ValueError(
                f"robot {robot.name or '(unnamed)'} has three parallel axes but axes 5, 6 are "
                "one line (θ5 and θ6 turn the same way)"
            )
        k = w[1]
        if pair56.parallel:
            q5 = q[4]
            q6 = q[5] + ((q5 - q[5]) @ w[5]) * w[5]
        else:
            cos56 = float(w[4] @ w[5])
            d = q[5] - q[4]
            den = 1.0 - cos56 * cos56
            q5 = q[4] + ((d @ w[4] - cos56 * (d @ w[5])) / den) * w[4]
            q6 = q[5] + ((cos56 * (d @ w[4]) - d @ w[5]) / den) * w[5]
            if pair56.intersecting:  # one point, so that the UR's equation drops θ5 exactly
                q5 = q6 = 0.5 * (q5 + q6)
        k_perp = np.cross(k, np.eye(3)[int(np.argmin(np.abs(k)))])
        k_perp /= np.linalg.norm(k_perp)
        M = robot.home
        R_M = M[:3, :3]
        return cls(
            k=k, w1=w[0], q1=q[0], q2=q[1], q3=q[2], q4=q[3], w5=w[4], q5=q5, w6=w[5], q6=q6,
            k_perp=k_perp, q6_tool=R_M.T @ (q6 - M[:3, 3]), w6_tool=R_M.T @ w[5],
            R_home=R_M.copy(), sign3=1.0 if w[2] @ k > 0.0 else -1.0,
            sign4=1.0 if w[3] @ k > 0.0 else -1.0, length_scale=L, chain=pack_chain(robot),
        )  # fmt: skip

    def pack(self) -> NDArray[np.float64]:
        """The flat parameter vector the kernel reads, tolerances included."""
        L = self.length_scale
        values: dict[str, float | NDArray[np.float64]] = {
            "k": self.k, "w1": self.w1, "q1": self.q1, "q2": self.q2, "q3": self.q3,
            "q4": self.q4, "w5": self.w5, "q5": self.q5, "w6": self.w6, "q6": self.q6,
            "k_perp": self.k_perp, "q6_tool": self.q6_tool, "w6_tool": self.w6_tool,
            "R_home": self.R_home, "sign3": self.sign3, "sign4": self.sign4,
            "tol_len": SOLVE_RTOL * L, "sing_len": SINGULAR_RTOL * L, "tol_unit": SOLVE_RTOL,
            "reach_out": self.elbow_reach[1], "reach_in": self.elbow_reach[0],
            "sing_unit": SINGULAR_RTOL, "length_scale": L, "chain": self.chain,
        }  # fmt: skip
        return pack_fields(_FIELDS, values)


# --------------------------------------------------------------------------------------------
# The compiled kernel
# --------------------------------------------------------------------------------------------

_jit = njit(cache=True, nogil=True, error_model="numpy")
_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")


@_jit
def _minus(a, b):
    """The root of θa − θb."""
    return (a[0] * b[0] + a[1] * b[1], a[1] * b[0] - a[0] * b[1])


@_jit
def _twist_error(C, R_T, p_T, R, p, J, e):
    """e = [(p_t − p − ω × p) / L, ω] (ω the rotation vector of R_T Rᵀ) and J's position rows
    divided by L, in place; returns ‖e‖²."""
    L = C[CHAIN_SIZE - 1]
    w = rotation_error(R_T, R)
    v = v3.sub(v3.sub(p_T, p), v3.cross(w, p))
    cost = 0.0
    for r in range(3):
        e[r] = v[r] / L
        e[r + 3] = w[r]
        cost += e[r] * e[r] + e[r + 3] * e[r + 3]
        for c in range(6):
            J[r, c] /= L
    return cost


@_jit
def _polish(C, R_T, p_T, roots):
    """The roots of a slot checked on the chain C and, if off, polished by Levenberg–Marquardt
    (a step is kept only if it lowers the error, the damping grows tenfold when it does not:
    near θ5 = 0 undamped Newton overshoots along the nearly singular direction).

    Returns (roots, reached): the polished roots when they reproduce the pose to FK_CHECK_RTOL
    (reached), else the roots given (not reached).
    """
    q = np.empty(6)
    for j in range(6):
        q[j] = math.atan2(roots[j][1], roots[j][0])
    J = np.empty((6, 6))
    R, p = fk_and_jacobian(C, q, J)
    pos, rot = pose_residual(C, R_T, p_T, R, p)
    if max(pos, rot) <= _POLISH_RESIDUAL:
        return roots, True
    J_try, A = np.empty((6, 6)), np.empty((6, 7))
    e, e_try, dq, q_try = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    cost = _twist_error(C, R_T, p_T, R, p, J, e)
    mu = cost
    for _ in range(_NEWTON_STEPS):
        if not _solve_damped(J, e, mu, dq, A):
            break
        for k in range(6):
            q_try[k] = q[k] + dq[k]
        R_try, p_try = fk_and_jacobian(C, q_try, J_try)
        cost_try = _twist_error(C, R_T, p_T, R_try, p_try, J_try, e_try)
        if cost_try < cost:
            q[:] = q_try
            J[:, :] = J_try
            e[:] = e_try
            R, p, cost = R_try, p_try, cost_try
            mu = max(0.1 * mu, cost)
            pos, rot = pose_residual(C, R_T, p_T, R, p)
            if max(pos, rot) <= _POLISH_RESIDUAL:
                break
        else:
            mu = 10.0 * mu + _POLISH_RESIDUAL**2
    if max(pos, rot) > FK_CHECK_RTOL:
        return roots, False
    polished = (
        (math.cos(q[0]), math.sin(q[0])), (math.cos(q[1]), math.sin(q[1])),
        (math.cos(q[2]), math.sin(q[2])), (math.cos(q[3]), math.sin(q[3])),
        (math.cos(q[4]), math.sin(q[4])), (math.cos(q[5]), math.sin(q[5])),
    )  # fmt: skip
    return polished, True


@_jit
def _pair_residual(P, R_t, p6, root1, root5, root6):
    """(r, J): r (4) = [rot(ω6, θ6) R_tᵀ R1 k − R5ᵀ k; the position equation / L] and its
    Jacobian in (θ1, θ5, θ6), J as three column 4-tuples."""
    k, w1, q1 = vec(P, K), vec(P, W1), vec(P, Q1)
    w5, q5, w6, q6 = vec(P, W5), vec(P, Q5), vec(P, W6), vec(P, Q6)
    L = P[LENGTH_SCALE]
    R_tt = v3.transpose(R_t)
    r1k = v3.rotate(w1, root1[0], root1[1], k)
    x = v3.mat_vec(R_tt, r1k)
    dx = v3.mat_vec(R_tt, v3.cross(w1, r1k))
    r6x = v3.rotate(w6, root6[0], root6[1], x)
    y = v3.rotate(w5, root5[0], -root5[1], k)  # R5ᵀ k
    mismatch = v3.sub(r6x, y)
    offset = v3.rotate(w5, root5[0], root5[1], v3.sub(q6, q5))
    pos = (v3.dot(v3.sub(p6, q1), r1k) - v3.dot(k, offset) - v3.dot(k, v3.sub(q5, q1))) / L
    d1 = v3.rotate(w6, root6[0], root6[1], dx)
    d5 = v3.cross(w5, y)  # d/dθ5 of −rot(ω5, −θ5) k
    d6 = v3.cross(w6, r6x)
    col1 = (d1[0], d1[1], d1[2], v3.dot(v3.sub(p6, q1), v3.cross(w1, r1k)) / L)
    col5 = (d5[0], d5[1], d5[2], -v3.dot(k, v3.cross(w5, offset)) / L)
    col6 = (d6[0], d6[1], d6[2], 0.0)
    return (mismatch[0], mismatch[1], mismatch[2], pos), (col1, col5, col6)


@_inline
def _dot4(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]


@_jit
def _refine_pair(P, R_t, p6, root1, root5, root6):
    """(θ1, θ5) refined by Levenberg–Marquardt in (θ1, θ5, θ6) on :func:`_pair_residual`."""
    r, J = _pair_residual(P, R_t, p6, root1, root5, root6)
    cost = _dot4(r, r)
    mu = cost
    for _ in range(_PAIR_STEPS):
        if cost <= _POLISH_RESIDUAL * _POLISH_RESIDUAL:
            break
        a11, a12, a13 = _dot4(J[0], J[0]) + mu, _dot4(J[0], J[1]), _dot4(J[0], J[2])
        a22, a23, a33 = _dot4(J[1], J[1]) + mu, _dot4(J[1], J[2]), _dot4(J[2], J[2]) + mu
        g1, g2, g3 = -_dot4(J[0], r), -_dot4(J[1], r), -_dot4(J[2], r)
        # (JᵀJ + μ I) δ = −Jᵀ r by Cramer's rule (symmetric 3 × 3).
        c11, c12, c13 = a22 * a33 - a23 * a23, a13 * a23 - a12 * a33, a12 * a23 - a13 * a22
        det = a11 * c11 + a12 * c12 + a13 * c13
        if not det > 0.0:
            break
        c22, c23, c33 = a11 * a33 - a13 * a13, a12 * a13 - a11 * a23, a11 * a22 - a12 * a12
        d1 = (c11 * g1 + c12 * g2 + c13 * g3) / det
        d5 = (c12 * g1 + c22 * g2 + c23 * g3) / det
        d6 = (c13 * g1 + c23 * g2 + c33 * g3) / det
        t1 = _turn(root1, d1)
        t5 = _turn(root5, d5)
        t6 = _turn(root6, d6)
        r_try, J_try = _pair_residual(P, R_t, p6, t1, t5, t6)
        cost_try = _dot4(r_try, r_try)
        if cost_try < cost:
            root1, root5, root6, r, J, cost = t1, t5, t6, r_try, J_try, cost_try
            mu = max(0.1 * mu, cost)
        else:
            mu = 10.0 * mu + _POLISH_RESIDUAL * _POLISH_RESIDUAL
    return root1, root5


@_inline
def _turn(root, delta):
    """The root of θ + δ."""
    c, s = math.cos(delta), math.sin(delta)
    return (root[0] * c - root[1] * s, root[1] * c + root[0] * s)


@_jit
def _arm_target(P, y, z, root234):
    """y′ − q2 for y′ = y − R234 (z − q4) (what e2 e3 q4 must reach, from axis 2's point), its
    in-plane distance from axis 2, and the distance δ that sp3 aims θ3 at (the in-plane
    distance with the arm's own height, kᵀ(q4 − q2))."""
    k, q2, q4 = vec(P, K), vec(P, Q2), vec(P, Q4)
    y_arm = v3.sub(y, v3.rotate(k, root234[0], root234[1], v3.sub(z, q4)))
    to_target = v3.sub(y_arm, q2)
    height = v3.dot(k, to_target)
    in_plane = math.sqrt(max(v3.dot(to_target, to_target) - height * height, 0.0))
    return to_target, in_plane, v3.length2(in_plane, v3.dot(k, v3.sub(q4, q2)))


@_jit
def _solve_pose(P, R_T, p_T, seed, cosines, sines, flags):
    """Fill cos θ, sin θ (8, 6) and flags (4, 8) for the target rotation R_T and position p_T."""
    open_slots(flags)
    k, w1, q1 = vec(P, K), vec(P, W1), vec(P, Q1)
    q2, q3, q4 = vec(P, Q2), vec(P, Q3), vec(P, Q4)
    w5, q5, w6, q6 = vec(P, W5), vec(P, Q5), vec(P, W6), vec(P, Q6)
    R_M = (vec(P, R_HOME), vec(P, R_HOME + 3), vec(P, R_HOME + 6))
    sign3, sign4 = P[SIGN3], P[SIGN4]
    L = P[LENGTH_SCALE]
    tol_len, sing_len, tol_unit, sing_unit = P[TOL_LEN], P[SING_LEN], P[TOL_UNIT], P[SING_UNIT]
    R_t = v3.mat_mul(R_T, v3.transpose(R_M))
    p6 = v3.add(v3.mat_vec(R_T, vec(P, Q6_TOOL)), p_T)
    h_orient = v3.mat_vec(R_T, vec(P, W6_TOOL))  # R_t ω6
    w3 = v3.scale(sign3, k)

    # 1. θ1, θ5 by sp6 (the second equation divided by L).
    minus_k = v3.scale(-1.0, k)
    h = (h_orient, minus_k, v3.scale(1.0 / L, v3.sub(p6, q1)), v3.scale(-1.0 / L, k))
    axes = (w1, w5, w1, w5)
    rotated = (k, w6, k, v3.sub(q6, q5))
    n6, pairs, margins, ls6, free6 = sp6_kernel(
        h, axes, rotated, 0.0, v3.dot(k, v3.sub(q5, q1)) / L, tol_unit,
        free_root(seed[0]), free_root(seed[4]),
    )  # fmt: skip
    for i in range(n6):
        root1, root5 = pairs[i]
        sing_pair = free6 or margins[i] < sing_unit
        # 2. θ6: rot(ω6, θ6)(R_tᵀ R1 k) = R5ᵀ k.
        x6 = v3.mat_vec(v3.transpose(R_t), v3.rotate(w1, root1[0], root1[1], k))
        y6 = v3.rotate(w5, root5[0], -root5[1], k)
        root6, ls_6, free_6 = sp1_kernel(x6, y6, w6, tol_unit)
        if margins[i] < _POLISH_MARGIN and not ls6:  # near an sp6 double root: refine the pair
            root1, root5 = _refine_pair(P, R_t, p6, root1, root5, root6)
            x6 = v3.mat_vec(v3.transpose(R_t), v3.rotate(w1, root1[0], root1[1], k))
            y6 = v3.rotate(w5, root5[0], -root5[1], k)
            root6, ls_6, free_6 = sp1_kernel(x6, y6, w6, tol_unit)
        c1, s1 = root1
        c5, s5 = root5
        if free_6 or v3.norm(v3.reject(x6, w6)) <= sing_unit:  # axis 6 ∥ k: θ6 free
            root6 = free_root(seed[5])
            free_6 = True
        # 3. θ2 + θ3 + θ4 about k: R234 u = R1ᵀ R_t R6ᵀ R5ᵀ u for u ⟂ k.
        u = vec(P, K_PERP)
        image = v3.rotate(w6, root6[0], -root6[1], v3.rotate(w5, c5, -s5, u))
        image = v3.rotate(w1, c1, -s1, v3.mat_vec(R_t, image))
        root234, ls234, _ = sp1_kernel(u, image, k, tol_unit)
        # 4. θ3: e2 e3 q4 = y′ = e1⁻¹ p6 − R234 (e5 q6 − q4), a planar two-link problem.
        y = v3.add(q1, v3.rotate(w1, c1, -s1, v3.sub(p6, q1)))
        z = v3.add(q5, v3.rotate(w5, c5, s5, v3.sub(q6, q5)))
        to_target, in_plane, delta = _arm_target(P, y, z, root234)
        if free_6 and (in_plane > P[REACH_OUT] + tol_len or in_plane < P[REACH_IN] - tol_len):
            # Axis 6 along k: only θ234 + s θ6 is fixed by the orientation (s = ±1, the sense
            # of R5 ω6 along k), and the seed's θ6 leaves y′ out of the two links' reach. Take
            # the θ234 nearest the seed's that brings it to the edge of the reach (sp3 about k,
            # in the plane), and θ6 to match.
            edge = P[REACH_OUT] if in_plane > P[REACH_OUT] else P[REACH_IN]
            moved = v3.reject(v3.sub(z, q4), k)
            ra, rb, _, _, _ = sp3_kernel(moved, v3.reject(v3.sub(y, q2), k), k, edge, tol_len)
            new234 = (
                ra
                if ra[0] * root234[0] + ra[1] * root234[1]
                >= (rb[0] * root234[0] + rb[1] * root234[1])
                else rb
            )
            sense = 1.0 if v3.dot(k, v3.rotate(w5, c5, s5, w6)) > 0.0 else -1.0
            shift = _minus(root234, new234)  # θ6 moves by s (θ234_seed − θ234_new)
            root6 = _minus(root6, (shift[0], -sense * shift[1]))
            root234 = new234
            to_target, in_plane, delta = _arm_target(P, y, z, root234)
        ea, eb, ls3, free3, margin3 = sp3_kernel(v3.sub(q4, q3), v3.sub(q2, q3), w3, delta, tol_len)
        sing3 = free3 or margin3 < sing_len
        for j in range(1 if ls3 else 2):
            root3 = ea if j == 0 else eb
            # 5. θ2 by sp1, θ4 from the sum.
            x = v3.add(q3, v3.rotate(w3, root3[0], root3[1], v3.sub(q4, q3)))
            root2, ls2, free2 = sp1_kernel(v3.sub(x, q2), to_target, k, tol_len)
            if free2:
                root2 = free_root(seed[1]) if j == 0 else turned(free_root(seed[1]))
            # R2 R3 R4 = rot(k, θ2 + sign3 θ3 + sign4 θ4).
            signed3 = (root3[0], sign3 * root3[1])
            rest = _minus(_minus(root234, root2), signed3)
            root4 = (rest[0], sign4 * rest[1])
            roots = (root1, root2, root3, root4, root5, root6)
            least_squares = ls6 or ls_6 or ls234 or ls3 or ls2
            unconverged = False
            if margins[i] < _POLISH_MARGIN and not ls6:
                # Near an sp6 double root the later steps' least-squares flags reflect sp6's
                # √ε, not the pose: the chain decides.
                roots, reached = _polish(P[CHAIN:], R_T, p_T, roots)
                if reached:
                    least_squares = False
                elif not least_squares:
                    unconverged = True
            write_slot(
                cosines, sines, flags, 2 * i + j, roots, least_squares,
                sing_pair or free_6 or sing3 or free2,
            )  # fmt: skip
            flags[UNCONVERGED, 2 * i + j] = unconverged
    close_slots(cosines, sines, flags)


@_jit
def _solve_one(P, T, q, flags):
    """One pose T (4, 4): q (8, 6) holds the seed in its first row and receives the angles;
    returns the input rotation error, or −status when T is refused (the calling convention of
    :mod:`screwik.solvers._base`)."""
    seed = seed_row(q)
    status, R_T, p_T, deviation = read_target(T, P[LENGTH_SCALE])
    if status != OK:
        return -float(status)
    sines = np.empty((N_SOLUTIONS, 6))
    _solve_pose(P, R_T, p_T, seed, q, sines, flags)
    v3.angles_from_cos_sin(q.reshape(-1), sines.reshape(-1))
    return deviation


def _solve_one_c(P, n, T, q, flags):
    """:func:`_solve_one` with C arguments (pointers): compiled as a C function on first use
    (:func:`~screwik.solvers._base.c_entry`), the kernel a one-pose call reaches from Python."""
    return _solve_one(*c_arrays(P, n, T, q, flags, N_SOLUTIONS))


_CHUNK = 256  # poses per task: the angle pass of a chunk runs vectorised, in cache


@_jit
def _solve_block(P, T, seed, q, flags, deviation, status, start, stop):
    """Poses start..stop of T (n, 4, 4); q (n, 8, 6) receives the angles."""
    seed_stride = 1 if seed.shape[0] > 1 else 0  # one seed per pose, or one for all
    sines = np.empty((stop - start, N_SOLUTIONS, 6))
    for m in range(start, stop):
        code, R_T, p_T, deviation[m] = read_target(T[m], P[LENGTH_SCALE])
        status[m] = code
        if code != OK:
            clear_slots(q[m], sines[m - start], flags[:, m])
            continue
        _solve_pose(P, R_T, p_T, seed[m * seed_stride], q[m], sines[m - start], flags[:, m])
    v3.angles_from_cos_sin(q[start:stop].reshape(-1), sines.reshape(-1))


@njit(cache=True, nogil=True, parallel=True, error_model="numpy")
def _solve_many(P, T, seed, q, flags, deviation, status):
    """Poses T (n, 4, 4) in parallel chunks of ``_CHUNK``."""
    n = T.shape[0]
    for chunk in prange((n + _CHUNK - 1) // _CHUNK):
        start = chunk * _CHUNK
        _solve_block(P, T, seed, q, flags, deviation, status, start, min(start + _CHUNK, n))


@_jit
def _solve_serial(P, T, seed, q, flags, deviation, status):
    """Poses T (n, 4, 4) on the calling thread (small batches: no thread pool to wake)."""
    n = T.shape[0]
    for start in range(0, n, _CHUNK):
        _solve_block(P, T, seed, q, flags, deviation, status, start, min(start + _CHUNK, n))


KERNELS = Kernels(_solve_one, _solve_many, _solve_serial, _solve_one_c)


class ThreeParallelSolver(KernelSolver):
    """All 8 solutions of a robot of the three-parallel family; ``solve(T, seed)``."""

    def __init__(self, robot: Robot) -> None:
        self.geometry = ThreeParallelGeometry.from_robot(robot)
        super().__init__(self.geometry.pack(), KERNELS, N_SOLUTIONS)
