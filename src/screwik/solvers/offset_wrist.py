"""NIKA-T: all 8 closed-form solutions of 6R arms with a shoulder offset and a spherical wrist.

The method of Liao et al., "A novel solution of inverse kinematic for 6R robot manipulator with
offset joint based on screw theory" (the paper in ``shared/paper``), generalised from the GSK-RB20
to the whole :attr:`~screwik.families.Family.OFFSET_WRIST` family: axis 1 ⟂ axis 2, axes 2 ∥ 3,
axes 4, 5, 6 through the wrist centre c, any shoulder offset (the paper's d1), elbow offset (a3),
lateral offset (the Puma's d3), base placement and tool frame.

With T = T_base_tool the target and M = T_base_tool(0) the home pose, the wrist centre is reached
at p_w = T M⁻¹ c = e1 e2 e3 c (e_i = exp(ξ̂_i θ_i)), and the steps are, one subproblem each:

1. θ1 (the paper's eq. (3), :func:`~screwik.subproblems.sp4`): axes 2, 3 keep the ω2-component of
   e2 e3 c, so (rot(ω1, θ1) ω2)ᵀ (p_w − q1) = ω2ᵀ (c − q1), the lateral offset. Two roots; for a
   zero lateral offset they are atan2(p_y, p_x) and that + π.
2. The translation transform g_t (eq. (4)): o, the common normal from axis 1 to axis 2, rotates
   with joint 1, and p′ = p_w − rot(ω1, θ1) o is reached by the arm whose axes 2..6 are shifted
   by −o. That arm's axis 2 meets axis 1 at q12.
3. θ3 (eqs. (7)-(10), :func:`~screwik.subproblems.sp3`): ‖e3′ c′ − q12‖ = ‖p′ − q12‖. Two roots.
4. θ2 (eqs. (11)-(14), sp1): e2′ (e3′ c′) = e1⁻¹ p′.
5. θ4, θ5 (eqs. (15)-(19), sp2): all wrist axes pass through c, so with
   R_w = (R1 R2 R3)ᵀ R_T R_Mᵀ, rot(ω4, θ4) rot(ω5, θ5) ω6 = R_w ω6. Two solutions.
6. θ6 (eqs. (20)-(22), sp1): rot(ω6, θ6) x = R5ᵀ R4ᵀ R_w x for a unit x ⟂ ω6.

   For the orthogonal wrist of nearly every arm of the family (ω6 = ±ω4 ⟂ ω5 at zero joints,
   the GSK-RB20's included) steps 5 and 6 take a shortcut with the same answers: θ4, θ5 in
   closed form from R_w ω6, θ6 by sp1, the second wrist solution (θ4 + π, −θ5, θ6 + π)
   (:mod:`screwik.solvers._wrist`).

Slots: solution ``4 i + 2 j + k`` takes root i of θ1, root j of θ3 and solution k of the wrist.

Singular cases, flagged and solved deterministically: the wrist centre on axis 1 (θ1 free: the
seed's θ1 and θ1 + π), the arm stretched or folded (the two θ3 roots coincide), axes 4 and 6
aligned (θ4 free: the seed's θ4 and θ4 + π, then θ5, θ6 exact).

Out of reach, each branch that exists gets its closest configuration, flagged least squares, in
this order (lexicographic, not a weighted pose distance):

1. the wrist centre: θ1..θ3 minimise its distance from the target's wrist centre p_w. With θ1
   fixed the closest the arm gets is √((t − d12)² + e²) (t the target's lateral coordinate,
   e how far its in-plane distance lies outside the elbow's range, :func:`_gap`), reached by the
   least-squares sp3 (a stretched or folded elbow) and sp1; θ1 itself starts from the lateral
   equation's root (for a target surely beyond reach, aimed along the line from q12 to it) and
   moves to the nearest local minimum of that distance (:func:`_closest_shoulder`, a 1-D
   safeguarded search), so that the best slot is the closest wrist centre of the whole arm;
2. then the orientation: θ4..θ6 solve the wrist for the target rotation given θ1..θ3 (exact for
   a wrist that reaches every orientation, least squares by sp2/sp1 otherwise).

Two θ1 branches that reach the same minimum are one: the one that moved there is NaN and invalid
(a branch is never a copy of another, exact or least squares). A least-squares elbow is stretched
or folded, so it is flagged singular too.

Every angle is carried as (cos θ, sin θ) from the subproblems to the end; the angles themselves
are computed once per call by the vectorised :func:`screwik._vec3.atan2`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit, prange
from numpy.typing import NDArray

from .. import _vec3 as v3
from .._target import OK, read_target
from ..families import Family, common_point, point_line_distance, require
from ..subproblems import sp1_kernel, sp3_setup, sp3_solve, sp4_kernel
from ..tolerances import SINGULAR_RTOL, SOLVE_RTOL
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
    vec6,
    write_slot,
)
from ._wrist import orthogonal_sign, spherical_wrist

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["OffsetWristGeometry", "OffsetWristSolver"]

N_SOLUTIONS = 8

# Layout of the packed parameter vector read by the kernel: (name, size) in order.
_FIELDS = (
    ("w1", 3), ("q1", 3), ("w2", 3), ("w3", 3), ("offset", 3), ("q2s", 3), ("q3s", 3), ("q12", 3),
    ("cs", 3), ("c_tool", 3), ("w6_tool", 3), ("x6_tool", 3), ("w4", 3), ("w5", 3), ("w6", 3),
    ("x6", 3), ("d_lat", 1), ("d12", 1), ("reach", 1), ("offset_len", 1), ("tol_len", 1),
    ("sing_len", 1), ("tol_unit", 1), ("sing_unit", 1), ("length_scale", 1), ("w1xw2", 3),
    ("w1xo", 3), ("cos12", 1), ("rho_min", 1), ("rho_max", 1), ("sign46", 1),
    ("elbow_sp3", 6),
)  # fmt: skip
_OFFSET = field_offsets(_FIELDS)[0]
# The kernel reads the fields at these module constants (numba compiles them in), in _FIELDS order.
(
    W1, Q1, W2, W3, OFFSET, Q2S, Q3S, Q12, CS, C_TOOL, W6_TOOL, X6_TOOL, W4, W5, W6, X6,
    D_LAT, D12, REACH, OFFSET_LEN, TOL_LEN, SING_LEN, TOL_UNIT, SING_UNIT, LENGTH_SCALE, W1XW2,
    W1XO, COS12, RHO_MIN, RHO_MAX, SIGN46,
    ELBOW_SP3,
) = (_OFFSET[name] for name, _ in _FIELDS)  # fmt: skip


@dataclass(frozen=True)
class OffsetWristGeometry:
    """The geometry NIKA-T needs, extracted once from a robot (base frame, zero joints).

    Attributes
    ----------
    w1, q1 : (3,)  axis 1 and a point on it.
    w2, w3 : (3,)  directions of the parallel axes 2 and 3 (equal or opposite).
    offset : (3,)  the shoulder offset o: common normal from axis 1 to axis 2.
    q2_shifted, q3_shifted : (3,)  points of axes 2 and 3 after the translation by −o.
    q12 : (3,)  where the shifted axis 2 meets axis 1.
    wrist_centre : (3,)  c, the common point of axes 4, 5, 6.
    lateral_offset : float  ω2ᵀ(c − q1), kept by every pose.
    wrist_centre_tool : (3,)  M⁻¹ c, the wrist centre in the tool frame.
    R_home : (3, 3)  rotation of the home pose M.
    w4, w5, w6 : (3,)  wrist axes; x6 : (3,) a unit vector ⟂ w6.
    length_scale : float  the robot's length scale.
    """

    w1: NDArray[np.float64]
    q1: NDArray[np.float64]
    w2: NDArray[np.float64]
    w3: NDArray[np.float64]
    offset: NDArray[np.float64]
    q2_shifted: NDArray[np.float64]
    q3_shifted: NDArray[np.float64]
    q12: NDArray[np.float64]
    wrist_centre: NDArray[np.float64]
    lateral_offset: float
    wrist_centre_tool: NDArray[np.float64]
    R_home: NDArray[np.float64]
    w4: NDArray[np.float64]
    w5: NDArray[np.float64]
    w6: NDArray[np.float64]
    x6: NDArray[np.float64]
    length_scale: float

    def _elbow_lengths(self) -> tuple[float, float]:
        """The distances of c′ (the shifted wrist centre) and of q12 from axis 3: the wrist
        centre's distance from the shifted axis 2, in the arm's plane, runs between their
        difference (folded) and their sum (stretched)."""
        elbow = point_line_distance(self.wrist_centre - self.offset, self.q3_shifted, self.w3)
        shoulder = point_line_distance(self.q12, self.q3_shifted, self.w3)
        return float(elbow), float(shoulder)

    @property
    def reach(self) -> float:
        """Farthest distance of the wrist centre from q12 (without the shoulder offset).

        √(d² + r²): d the lateral offset, r the in-plane reach of the elbow, the sum of the
        distances of c′ and of q12 from axis 3.
        """
        elbow, shoulder = self._elbow_lengths()
        return float(np.hypot(self.lateral_offset, elbow + shoulder))

    @classmethod
    def from_robot(cls, robot: Robot) -> OffsetWristGeometry:
        """Extract the geometry; ``ValueError`` naming the unmet conditions if not this family."""
        require(robot, Family.OFFSET_WRIST)
        w, q = robot.axes, robot.points
        w1, w2 = w[0], w[1]
        normal = np.cross(w1, w2)
        normal /= np.linalg.norm(normal)
        offset = (normal @ (q[1] - q[0])) * normal
        q2s, q3s = q[1] - offset, q[2] - offset
        # Where the shifted axis 2 meets axis 1: the point of axis 1 closest to it (the lines
        # meet, since o is their common normal; axis 1 need not be perpendicular to axis 2).
        cos12 = w1 @ w2
        to_q2s = q2s - q[0]
        q12 = q[0] + ((to_q2s @ w1 - cos12 * (to_q2s @ w2)) / (1.0 - cos12 * cos12)) * w1
        centre = common_point(q[3:], w[3:])
        M = robot.home
        centre_tool = M[:3, :3].T @ (centre - M[:3, 3])
        w6 = w[5]
        helper = np.eye(3)[np.argmin(np.abs(w6))]
        x6 = np.cross(w6, helper)
        x6 /= np.linalg.norm(x6)
        return cls(
            w1=w1, q1=q[0], w2=w2, w3=w[2], offset=offset, q2_shifted=q2s, q3_shifted=q3s,
            q12=q12, wrist_centre=centre, lateral_offset=float(w2 @ (centre - q[0])),
            wrist_centre_tool=centre_tool, R_home=M[:3, :3].copy(), w4=w[3], w5=w[4], w6=w6,
            x6=x6, length_scale=robot.length_scale,
        )  # fmt: skip

    def pack(self) -> NDArray[np.float64]:
        """The flat parameter vector the kernel reads, tolerances included."""
        L = self.length_scale
        elbow, shoulder = self._elbow_lengths()
        cs = self.wrist_centre - self.offset
        values = {
            "w1": self.w1, "q1": self.q1, "w2": self.w2, "w3": self.w3, "offset": self.offset,
            "q2s": self.q2_shifted, "q3s": self.q3_shifted, "q12": self.q12,
            "cs": cs, "c_tool": self.wrist_centre_tool,
            "w6_tool": self.R_home.T @ self.w6, "x6_tool": self.R_home.T @ self.x6,
            "w4": self.w4, "w5": self.w5, "w6": self.w6,
            "x6": self.x6, "d_lat": self.lateral_offset,
            "d12": float(self.w2 @ (self.wrist_centre - self.offset - self.q12)),
            "reach": self.reach,
            "offset_len": float(np.linalg.norm(self.offset)), "tol_len": SOLVE_RTOL * L,
            "sing_len": SINGULAR_RTOL * L, "tol_unit": SOLVE_RTOL, "sing_unit": SINGULAR_RTOL,
            "length_scale": L, "w1xw2": np.cross(self.w1, self.w2),
            "w1xo": np.cross(self.w1, self.offset), "cos12": float(self.w1 @ self.w2),
            "rho_min": abs(elbow - shoulder), "rho_max": elbow + shoulder,
            "sign46": orthogonal_sign(self.w4, self.w5, self.w6),
            "elbow_sp3": sp3_setup(
                v3.as_tuple(cs - self.q3_shifted), v3.as_tuple(self.q12 - self.q3_shifted),
                v3.as_tuple(self.w3),
            ),
        }  # fmt: skip
        return pack_fields(_FIELDS, values)


# --------------------------------------------------------------------------------------------
# The compiled kernel: one pose, all 8 solutions.
# --------------------------------------------------------------------------------------------

_jit = njit(cache=True, nogil=True, error_model="numpy")
# Called in the hot path at several sites: inlined by LLVM (forceinline) rather than called,
# which passes its tuples through memory (measured: 0.03 µs a pose).
_inline = njit(cache=True, nogil=True, error_model="numpy", forceinline=True)


@_inline
def _elbow(P, root1, p_wrist):
    """Steps 2 and 3 for the θ1 root (cos, sin): (p′, root_a, root_b, ls, infinite, margin).

    p′ = p_w − rot(ω1, θ1) o is the target without the shoulder offset; θ3 by sp3 about axis 3:
    ‖e3′ c′ − q12‖ = δ. The arm's wrist centre keeps its lateral offset from q12,
    d12 = ω2ᵀ(c′ − q12) (= d when axis 1 ⟂ axis 2), so δ is the target's in-plane distance with
    that offset: √(‖p′ − q12‖² − t² + d12²), t the target's lateral component (= d12 when θ1 is
    exact).
    """
    c1, s1 = root1
    w1, w2, q12 = vec(P, W1), vec(P, W2), vec(P, Q12)
    p_shift = v3.sub(p_wrist, v3.rotate(w1, c1, s1, vec(P, OFFSET)))
    to_target = v3.sub(p_shift, q12)
    lateral = v3.dot(v3.rotate(w1, c1, s1, w2), to_target)
    d12 = P[D12]
    delta = math.sqrt(max(v3.dot(to_target, to_target) - lateral * lateral + d12 * d12, 0.0))
    # sp3 with p = c′ − q3′, q = q12 − q3′ about ω3, constants of the robot (packed set-up).
    root_a, root_b, ls3, free3, margin3 = sp3_solve(vec6(P, ELBOW_SP3), delta, P[TOL_LEN])
    return p_shift, root_a, root_b, ls3, free3, margin3


@_jit
def _gap(k, d12, rho_min, rho_max, theta):
    """(f, f′) at θ1 = theta: f(θ1) the squared distance from the target wrist centre to the
    nearest wrist centre the arm reaches with joint 1 at θ1.

    With joint 1 fixed, the arm reaches the wrist centres at the lateral coordinate d12 (along
    rot(ω1, θ1) ω2, from q12) whose in-plane distance from the shifted axis 2 lies in
    [rho_min, rho_max] (folded to stretched). With u = p_w − q12, the target's lateral coordinate
    is t(θ1) = uᵀ rot(ω1, θ1) ω2 and its squared distance from q12 after the translation
    transform n(θ1) = ‖u − rot(ω1, θ1) o‖², both a cos θ1 + b sin θ1 + c (``k`` holds
    a_t, b_t, c_t, a_n, b_n, c_n); its in-plane distance is ρ = √(n − t²), and

        f(θ1) = (t − d12)² + e², e = ρ − clamp(ρ, rho_min, rho_max).
    """
    c, s = math.cos(theta), math.sin(theta)
    t = k[0] * c + k[1] * s + k[2]
    dt = k[1] * c - k[0] * s
    n = k[3] * c + k[4] * s + k[5]
    dn = k[4] * c - k[3] * s
    rho = math.sqrt(max(n - t * t, 0.0))
    e = rho - min(max(rho, rho_min), rho_max)
    de = 0.0
    if e != 0.0 and rho > 0.0:
        de = (dn - 2.0 * t * dt) / (2.0 * rho)
    f = (t - d12) * (t - d12) + e * e
    return f, 2.0 * ((t - d12) * dt + e * de)


# Bracketing steps of _closest_shoulder (radians): the first, then doubling up to half a turn.
_FIRST_STEP = 1.0 / 32.0
# Secant-bisection steps at most (superlinear: about 10 are taken).
_MAX_SECANT = 64
# Two θ1 closer than this (radians) after the search are one branch (the minima the search
# converges to are resolved to ~1e-12; distinct ones are far apart).
_SAME_SHOULDER = 1e-7


@_jit
def _closest_shoulder(P, p_wrist, root1):
    """The θ1 root (cos, sin) of the nearest local minimum of :func:`_gap` from ``root1``, and
    whether it moved.

    Downhill steps from θ1 (1/32 rad, doubling, at most half a turn) until f′ changes sign, then
    f′ = 0 by the Illinois variant of regula falsi inside that bracket (a bisection step when it
    stalls): a safeguarded, superlinear 1-D search.
    """
    w1, w2, o = vec(P, W1), vec(P, W2), vec(P, OFFSET)
    u = v3.sub(p_wrist, vec(P, Q12))
    u1 = v3.dot(u, w1) * P[COS12]
    k = (
        v3.dot(u, w2) - u1, v3.dot(u, vec(P, W1XW2)), u1,
        -2.0 * v3.dot(u, o), -2.0 * v3.dot(u, vec(P, W1XO)), v3.dot(u, u) + v3.dot(o, o),
    )  # fmt: skip
    d12, rho_min, rho_max = P[D12], P[RHO_MIN], P[RHO_MAX]
    theta0 = math.atan2(root1[1], root1[0])
    _, g0 = _gap(k, d12, rho_min, rho_max, theta0)
    if g0 == 0.0:
        return root1, False
    direction = -1.0 if g0 > 0.0 else 1.0
    a, ga = theta0, g0
    step = _FIRST_STEP
    travelled = 0.0
    b, gb = a, ga
    while travelled < math.pi:
        b = a + direction * step
        _, gb = _gap(k, d12, rho_min, rho_max, b)
        if (gb > 0.0) != (ga > 0.0) or gb == 0.0:
            break
        a, ga = b, gb
        travelled += step
        step *= 2.0
    else:  # f falls for half a turn (it cannot for a whole one): the last point
        return (math.cos(a), math.sin(a)), True
    # Illinois: f′(a), f′(b) of opposite signs; the end that stays twice in a row has its f′
    # halved, which keeps both ends moving (superlinear convergence).
    side = 0
    m = b
    for _ in range(_MAX_SECANT):
        m = (a * gb - b * ga) / (gb - ga)
        if not (min(a, b) < m < max(a, b)):  # round-off at the end: bisect
            m = 0.5 * (a + b)
        _, gm = _gap(k, d12, rho_min, rho_max, m)
        if gm == 0.0:
            break
        if (gm > 0.0) == (gb > 0.0):
            b, gb = m, gm
            if side == -1:
                ga *= 0.5
            side = -1
        else:
            a, ga = m, gm
            if side == 1:
                gb *= 0.5
            side = 1
        if abs(b - a) <= 4e-16 * (1.0 + abs(m)):
            break
    return (math.cos(m), math.sin(m)), True


@_jit
def _same_root(root_a, root_b):
    """The two angles (cos, sin) are within _SAME_SHOULDER of each other."""
    sin_diff = root_a[1] * root_b[0] - root_a[0] * root_b[1]
    cos_diff = root_a[0] * root_b[0] + root_a[1] * root_b[1]
    return cos_diff > 0.0 and abs(sin_diff) < _SAME_SHOULDER


@_jit
def _solve_pose(P, R_T, p_T, seed, cosines, sines, flags):
    """Fill cos θ, sin θ (8, 6) and flags (4, 8) for the target rotation R_T (a rotation, as
    :func:`screwik._target.read_target` returns it) and position p_T.

    Missing branches get NaN; the caller turns (cos, sin) into angles.
    """
    open_slots(flags)

    w1, q1, w2, w3 = vec(P, W1), vec(P, Q1), vec(P, W2), vec(P, W3)
    q2s, q3s, q12, cs = vec(P, Q2S), vec(P, Q3S), vec(P, Q12), vec(P, CS)
    w4, w5, w6, x6 = vec(P, W4), vec(P, W5), vec(P, W6), vec(P, X6)
    tol_len, sing_len = P[TOL_LEN], P[SING_LEN]
    tol_unit, sing_unit, sign46 = P[TOL_UNIT], P[SING_UNIT], P[SIGN46]
    sign3 = 1.0 if v3.dot(w2, w3) > 0.0 else -1.0  # axes 2, 3 parallel or antiparallel
    # The wrist needs R_target = R_T R_Mᵀ = R1 ⋯ R6 only through R_target ω6 and R_target x6.
    # R_Mᵀ ω6 and R_Mᵀ x6 are constants of the robot (tool frame), packed as W6_TOOL, X6_TOOL.
    target_w6 = v3.mat_vec(R_T, vec(P, W6_TOOL))
    target_x6 = v3.mat_vec(R_T, vec(P, X6_TOOL))

    # 1. θ1 from the wrist centre: ω2ᵀ rot(ω1, −θ1)(p_w − q1) = lateral offset (sp4 in −θ1).
    p_wrist = v3.add(v3.mat_vec(R_T, vec(P, C_TOOL)), p_T)
    d_lat = P[D_LAT]
    distance = v3.norm(v3.sub(p_wrist, q12))
    d_aim = d_lat
    if distance - P[OFFSET_LEN] > P[REACH]:
        # Surely out of reach, whatever θ1: the closest wrist centre lies on the line from q12
        # to the target, so aim the lateral equation at that line's lateral component (exact
        # without a shoulder offset, close with one); the arm stretches and SP3 flags least
        # squares.
        d_aim = d_lat * distance / P[REACH]
    neg_a, neg_b, ls1, free1, margin1 = sp4_kernel(w2, v3.sub(p_wrist, q1), w1, d_aim, tol_len)
    root_a, root_b = (neg_a[0], -neg_a[1]), (neg_b[0], -neg_b[1])  # θ1 = −(the sp4's angle)
    if free1:  # wrist centre on axis 1: θ1 is free
        root_a = free_root(seed[0])
        root_b = turned(root_a)
    sing1 = free1 or margin1 < sing_len

    # 2.-3. The elbow of each θ1 root (the translation transform, then sp3). A branch that cannot
    # reach the wrist centre moves θ1 to the nearest minimum of its distance (_closest_shoulder).
    elbow_a = _elbow(P, root_a, p_wrist)
    elbow_b = _elbow(P, root_b, p_wrist)
    moved_a = moved_b = False
    if not free1 and (ls1 or elbow_a[3]):
        root_a, moved_a = _closest_shoulder(P, p_wrist, root_a)
        elbow_a = _elbow(P, root_a, p_wrist)
    if not (free1 or ls1) and elbow_b[3]:
        root_b, moved_b = _closest_shoulder(P, p_wrist, root_b)
        elbow_b = _elbow(P, root_b, p_wrist)
    # Two θ1 that met are one branch: drop the one that moved (the second when both did).
    exists = (True, not ls1)
    if not ls1 and (moved_a or moved_b) and _same_root(root_a, root_b):
        exists = (not moved_a or moved_b, moved_a and not moved_b)
    shoulder = (root_a, root_b)
    elbows = (elbow_a, elbow_b)
    moved = (moved_a, moved_b)

    for i in range(2):
        if not exists[i]:
            continue
        root1 = shoulder[i]
        c1, s1 = root1
        p_shift, elbow_root_a, elbow_root_b, ls3, free3, margin3 = elbows[i]
        elbow = (elbow_root_a, elbow_root_b)
        sing3 = free3 or margin3 < sing_len
        ls_arm = ls1 or ls3 or moved[i]
        # Undo joint 1 (R1ᵀ): the wrist centre's target and the wrist's two target vectors.
        y = v3.add(q1, v3.rotate(w1, c1, -s1, v3.sub(p_shift, q1)))
        w6_after1 = v3.rotate(w1, c1, -s1, target_w6)
        x6_after1 = v3.rotate(w1, c1, -s1, target_x6)
        for j in range(1 if ls3 else 2):
            root3 = elbow[j]
            c3, s3 = root3
            # 4. θ2 by sp1 about axis 2: e2′ (e3′ c′) = e1⁻¹ p′.
            x = v3.add(q3s, v3.rotate(w3, c3, s3, v3.sub(cs, q3s)))
            root2, ls2, free2 = sp1_kernel(v3.sub(x, q2s), v3.sub(y, q2s), w2, tol_len)
            if free2:  # wrist centre on axis 2: θ2 is free
                root2 = free_root(seed[1])
            c2, s2 = root2
            # R2 R3 = rot(ω2, θ2 ± θ3): undo both at once (angle-sum formulas, no sin/cos).
            c23 = c2 * c3 - sign3 * s2 * s3
            s23 = s2 * c3 + sign3 * c2 * s3
            target6 = v3.rotate(w2, c23, -s23, w6_after1)  # R_w ω6, R_w = (R1 R2 R3)ᵀ R_target
            target_x = v3.rotate(w2, c23, -s23, x6_after1)  # R_w x6
            # 5.-6. The wrist: θ4, θ5 by sp2 (rot(ω4, θ4) rot(ω5, θ5) ω6 = R_w ω6), then θ6
            # by sp1 (rot(ω6, θ6) x6 = R5ᵀ R4ᵀ R_w x6), in the shared spherical-wrist kernel.
            n_wrist, wrists, ls_w, sing_w = spherical_wrist(
                w4, w5, w6, x6, target6, target_x, seed[3], tol_unit, sing_unit, sign46
            )
            for k in range(n_wrist):
                root4, root5, root6 = wrists[k]
                write_slot(
                    cosines, sines, flags, 4 * i + 2 * j + k,
                    (root1, root2, root3, root4, root5, root6),
                    ls_arm or ls2 or ls_w[k],
                    sing1 or sing3 or free2 or sing_w,
                )  # fmt: skip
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

# --------------------------------------------------------------------------------------------
# The Python face.
# --------------------------------------------------------------------------------------------


class OffsetWristSolver(KernelSolver):
    """NIKA-T for one robot of the offset-wrist family; ``solve(T, seed)`` -> IKSolutions."""

    def __init__(self, robot: Robot) -> None:
        self.geometry = OffsetWristGeometry.from_robot(robot)
        super().__init__(self.geometry.pack(), KERNELS, N_SOLUTIONS)
