"""The D-H transformation method (the paper's "DH", its ref. [18]): algebraic IK in link frames.

Reference: H. Liu, W. Zhou, X. Lai and S. Zhu, "An efficient inverse kinematic algorithm for a
PUMA560-structured robot manipulator", International Journal of Advanced Robotic Systems 10
(2013), doi:10.5772/56403.

What was reconstructed, and from what
-------------------------------------
The paper itself was not available here. What is known of it (its abstract, and how Liao et al.
describe it: "the complex inverse kinematic matrix equations are transformed into eight algebraic
equations") is that it writes the D-H forward kinematics T_06 = A_1 ⋯ A_6 of a PUMA560-type arm,
uses the orthogonality of rotations (Rᵀ for R⁻¹) rather than inverting 4 × 4 link matrices, and
reduces the matrix equation to eight scalar algebraic equations in the six angles, solved in
closed form without extraneous roots, wrist singularity handled. That is the classical algebraic
(Paul-style) solution of the Puma, written out here for any arm whose D-H table has the PUMA560
structure — the paper's GSK-RB20 and the other offset-wrist arms of the catalog:

* the D-H frames are built from the POE model (:class:`~screwik.paper.baselines.dh_frames.DHModel`);
* T_06 = T_base_frame0ᵀ-style inverses of the fixed frames applied to the target (transposes, no
  4 × 4 inversion); its translation is the wrist centre o_4 = o_5 = o_6 (a_4 = a_5 = d_5 = d_6 = 0);
* three position equations: with p the wrist centre and
  r = Rx(α1)ᵀ (Rz(θ1)ᵀ p − (a1, 0, d1)) = Rz(θ2) [(a2, 0, d2) + Rz(θ3) (a3, −sin α3 d4,
  d3 + cos α3 d4)] (α2 = 0 because axes 2 and 3 are parallel),
  (1) r_z is constant (the lateral offset): (−sα1 p_y) cos θ1 + (sα1 p_x) sin θ1 = d2 + d3 +
  cos α3 d4 − cos α1 (p_z − d1), two roots θ1;
  (2) r_x² + r_y² = a2² + a3² + (sin α3 d4)² + 2 a2 (a3 cos θ3 + sin α3 d4 sin θ3), two roots θ3;
  (3) θ2 = atan2(r_y, r_x) − atan2(u_y, u_x) with u the bracket's in-plane part;
* five orientation equations, the entries r13, r23, r33, r31, r32 of R_36 = R_03ᵀ R_06 =
  Rz(θ4) Rx(α4) Rz(θ5) Rx(α5) Rz(θ6), for α4, α5 = ±π/2 (σ4, σ5 their sines):
  r13 = σ5 cos θ4 sin θ5, r23 = σ5 sin θ4 sin θ5, r33 = −σ4 σ5 cos θ5, r31 = σ4 sin θ5 cos θ6,
  r32 = −σ4 sin θ5 sin θ6: two wrist solutions (sin θ5 of either sign).

3 + 5 = 8 scalar equations; whether they are Liu et al.'s eight is not known. Where this departs
from the cited paper, knowingly: the table comes from the POE model (Liu et al. start from the
Puma's D-H table), the structure is the general PUMA560 one (shoulder offset a1 and elbow offset
a3 allowed, as the GSK-RB20 needs; the Puma has a1 = 0), and unreachable poses get the
least-squares root of each equation instead of complex numbers. At the wrist singularity
(sin θ5 = 0) θ4 is the seed's and θ6 takes the rest, like :mod:`screwik.solvers.offset_wrist`.

Branch slots: ``4 i + 2 j + k`` is root i of θ1, root j of θ3 and wrist solution k (this
module's root order, not necessarily NIKA-T's).
Plain Python and NumPy, one pose at a time: a reference, not a fast path.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...families import Family, require
from ...solutions import IKSolutions
from ...tolerances import GEOMETRY_RTOL, SINGULAR_RTOL, SOLVE_RTOL
from ._paden_kahan import trig_roots
from ._solutions import Branch, solve_poses
from .dh_frames import DHModel

if TYPE_CHECKING:
    from ...robot import Robot

__all__ = ["DHMethod"]

FloatArray = NDArray[np.float64]


def _rot_z(theta: float) -> FloatArray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rot_x(alpha: float) -> FloatArray:
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


class DHMethod:
    """Closed-form IK of a PUMA560-structured arm in its D-H frames (module docstring).

    Parameters
    ----------
    robot : screwik.Robot
        An arm of the offset-wrist family whose wrist axes are mutually perpendicular
        (α4, α5 = ±π/2).

    Raises
    ------
    ValueError
        If the robot is outside the offset-wrist family, or its D-H table lacks the PUMA560
        structure (the message names the parameter).
    """

    name = "DH"
    n_solutions = 8

    def __init__(self, robot: Robot) -> None:
        require(robot, Family.OFFSET_WRIST)
        self.model = DHModel.from_robot(robot)
        m = self.model
        scale = robot.length_scale
        checks = (
            ("a4", m.a[3] / scale),
            ("a5", m.a[4] / scale),
            ("d5", m.d[4] / scale),
            ("alpha2", m.alpha[1]),
            ("|alpha4| - pi/2", abs(m.alpha[3]) - math.pi / 2),
            ("|alpha5| - pi/2", abs(m.alpha[4]) - math.pi / 2),
        )
        for what, value in checks:
            if abs(value) > GEOMETRY_RTOL:
                raise ValueError(
                    f"robot {robot.name or '(unnamed)'} lacks the PUMA560 structure the D-H method "
                    f"solves: its D-H table has {what} = {value:.3g}, not 0"
                )
        self._tol_len = SOLVE_RTOL * scale
        self._R_base0 = m.T_base_frame0[:3, :3]
        self._p_base0 = m.T_base_frame0[:3, 3]
        self._R_6tool = m.T_frame6_tool[:3, :3]
        self._p_6tool = m.T_frame6_tool[:3, 3]
        a, d, al = m.a, m.d, m.alpha
        self._w = (a[2], -math.sin(al[2]) * d[3])  # in-plane part of the forearm, frame 2
        self._lateral = d[1] + d[2] + math.cos(al[2]) * d[3]
        self._sigma4 = math.copysign(1.0, math.sin(al[3]))
        self._sigma5 = math.copysign(1.0, math.sin(al[4]))

    def fk(self, q: ArrayLike) -> FloatArray:
        """Forward kinematics as the D-H product (:meth:`DHModel.fk`), (..., 6) -> (..., 4, 4)."""
        return self.model.fk(q)

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All 8 solutions of the poses T (..., 4, 4); ``seed`` (..., 6) sets θ4 at the wrist
        singularity (0 without one)."""
        return solve_poses(T, seed, self.n_solutions, self._solve_one)

    def _solve_one(self, T: FloatArray, seed: FloatArray) -> list[Branch | None]:
        m = self.model
        a, d, al = m.a, m.d, m.alpha
        # T_06 = F0⁻¹ T Tool⁻¹, with transposes for the inverses of the rotations.
        R_06 = self._R_base0.T @ T[:3, :3] @ self._R_6tool.T
        p = self._R_base0.T @ (
            T[:3, 3] - T[:3, :3] @ self._R_6tool.T @ self._p_6tool - self._p_base0
        )
        px, py, pz = float(p[0]), float(p[1]), float(p[2])
        s_a1, c_a1 = math.sin(al[0]), math.cos(al[0])
        # (1) the lateral equation in θ1.
        roots1, ls1 = trig_roots(
            -s_a1 * py, s_a1 * px, self._lateral - c_a1 * (pz - d[0]), SOLVE_RTOL
        )
        wx, wy = self._w
        seed_theta = m.dh_angles(seed)
        branches: list[Branch | None] = [None] * self.n_solutions
        for i, theta1 in enumerate(roots1):
            c1, s1 = math.cos(theta1), math.sin(theta1)
            rx = c1 * px + s1 * py - a[0]
            ry0 = -s1 * px + c1 * py
            rz0 = pz - d[0]
            X, Y = rx, c_a1 * ry0 + s_a1 * rz0
            # (2) the distance equation in θ3.
            K = (X * X + Y * Y - a[1] * a[1] - wx * wx - wy * wy) / (2.0 * a[1])
            roots3, ls3 = trig_roots(wx, -wy, K, SOLVE_RTOL)
            for j, theta3 in enumerate(roots3):
                c3, s3 = math.cos(theta3), math.sin(theta3)
                # (3) θ2 from the in-plane direction.
                ux, uy = a[1] + wx * c3 - wy * s3, wx * s3 + wy * c3
                theta2 = math.atan2(Y, X) - math.atan2(uy, ux)
                R_03 = _rot_z(theta1) @ _rot_x(al[0]) @ _rot_z(theta2 + theta3) @ _rot_x(al[2])
                R_36 = R_03.T @ R_06
                for k, wrist in enumerate(self._wrist(R_36, seed_theta[3])):
                    theta4, theta5, theta6, singular = wrist
                    angles = m.joints(np.array([theta1, theta2, theta3, theta4, theta5, theta6]))
                    branches[4 * i + 2 * j + k] = Branch(angles, ls1 or ls3, singular)
        return branches

    def _wrist(
        self, R_36: FloatArray, theta4_seed: float
    ) -> list[tuple[float, float, float, bool]]:
        """(θ4, θ5, θ6, singular) from the five orientation equations; two solutions."""
        s4, s5 = self._sigma4, self._sigma5
        r13, r23, r33 = float(R_36[0, 2]), float(R_36[1, 2]), float(R_36[2, 2])
        r31, r32 = float(R_36[2, 0]), float(R_36[2, 1])
        if math.hypot(r13, r23) <= SINGULAR_RTOL:  # sin θ5 = 0: axes 4 and 6 aligned
            solutions = []
            for theta4 in (theta4_seed, theta4_seed + math.pi):
                theta5 = math.atan2(0.0, -s4 * s5 * r33)
                M = (_rot_z(theta4) @ _rot_x(self.model.alpha[3]) @ _rot_z(theta5)
                     @ _rot_x(self.model.alpha[4])).T @ R_36  # fmt: skip
                solutions.append((theta4, theta5, math.atan2(M[1, 0], M[0, 0]), True))
            return solutions
        solutions = []
        for branch in (1.0, -1.0):  # sin θ5 > 0, then < 0
            theta4 = math.atan2(branch * s5 * r23, branch * s5 * r13)
            c4, s4_ = math.cos(theta4), math.sin(theta4)
            theta5 = math.atan2(s5 * (c4 * r13 + s4_ * r23), -s4 * s5 * r33)
            sin5 = math.sin(theta5)
            theta6 = math.atan2(-s4 * r32 * sin5, s4 * r31 * sin5)
            solutions.append((theta4, theta5, theta6, abs(sin5) <= SINGULAR_RTOL))
        return solutions
