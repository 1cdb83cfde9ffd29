"""The geometric + Paden–Kahan method (the paper's "G-PK", its ref. [22]).

Reference: R. Zhao, Z. Shi, Y. Guan, Z. Shao, Q. Zhang and G. Wang, "Inverse kinematic solution
of 6R robot manipulators based on screw theory and the Paden–Kahan subproblem", International
Journal of Advanced Robotic Systems 15(6), 2018, doi:10.1177/1729881418818297.

What was reconstructed, and from what
-------------------------------------
The paper was not available here; its abstract (DOAJ record of the article) says the POE model
is used and the inverse kinematics "is solved by adopting analytical, geometric, and algebraic
methods combined with the Paden–Kahan subproblem as well as matrix theory", giving eight
solutions. Liao et al. describe it as a new geometric approach for the first three joints, whose
axes are not coplanar, followed by the traditional Paden–Kahan subproblems for the rest, and
note that most of its time is spent on the first three joints. Reconstructed accordingly, for
the offset-wrist family:

* forward kinematics: the POE product, as NIKA-T's (:meth:`screwik.Robot.fk`);
* θ1, geometrically: the wrist centre c moves, under joints 2 and 3, in the *arm plane* (normal
  ω2, at the lateral offset d = ω2ᵀ(c − q1) from axis 1). Seen along axis 1, the target wrist
  centre at polar angle φ and distance ρ from the axis lies on that plane turned by θ1 when
  ρ cos(φ − β0 − θ1) = d, β0 the polar angle of ω2: θ1 = φ − β0 ∓ arccos(d/ρ);
* θ2, θ3, geometrically, in the arm plane (joint 1 undone): the shoulder S (axis 2), the elbow E
  (axis 3) and the wrist centre form a triangle with sides |SE|, |EC| fixed; the law of cosines
  gives the elbow angle ±γ for the target's distance from S, θ3 = ±γ − γ0 (γ0 the angle at
  zero joints), and θ2 is the difference of the polar angles, about S, of the target and of
  the wrist centre after θ3;
* θ4, θ5 by Paden–Kahan subproblem 2: rot(ω4, θ4) rot(ω5, θ5) ω6 = R_w ω6 with
  R_w = (R1 R2 R3)ᵀ R_T R_Mᵀ (the classic α, β, γ formula, :mod:`._paden_kahan`);
* θ6 by subproblem 1 on a vector perpendicular to ω6.

Departures, knowingly: the geometric construction above is the textbook planar one (as for an
elbow manipulator with offsets, e.g. Spong, Hutchinson and Vidyasagar, *Robot Modeling and
Control*, §5.3), written for this family; whether Zhao et al.'s geometric step is the same
construction is not known. At the wrist singularity θ4 is the seed's; unreachable poses get the
clamped (least-squares) angles, flagged.

Branch slots: ``4 i + 2 j + k`` is root i of θ1, root j of θ3 and wrist solution k (this
module's root order, not necessarily NIKA-T's).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ...families import Family, common_point, require
from ...solutions import IKSolutions
from ...tolerances import SINGULAR_RTOL, SOLVE_RTOL
from ._paden_kahan import sp1, sp2
from ._solutions import Branch, solve_poses
from ._vectors import (
    Vec,
    add,
    cross,
    dot,
    mat_t_vec,
    mat_vec,
    norm,
    perpendicular,
    reject,
    rotate,
    sub,
    vec,
)

if TYPE_CHECKING:
    from ...robot import Robot

__all__ = ["GeometricPK"]


class GeometricPK:
    """Geometric first three joints, Paden–Kahan wrist (module docstring).

    Raises
    ------
    ValueError
        If the robot is outside the offset-wrist family (the message names the unmet conditions).
    """

    name = "G-PK"
    n_solutions = 8

    def __init__(self, robot: Robot) -> None:
        require(robot, Family.OFFSET_WRIST)
        self.robot = robot
        w = [vec(a) for a in robot.axes]
        p = [vec(a) for a in robot.points]
        self._w, self._p = w, p
        self._centre = vec(common_point(np.asarray(robot.points)[3:], np.asarray(robot.axes)[3:]))
        self._R_home = np.asarray(robot.home)[:3, :3]
        self._centre_tool = mat_t_vec(self._R_home, sub(self._centre, vec(robot.home[:3, 3])))
        # Polar angles about axis 1 are measured from b1 towards b2 = ω1 × b1.
        self._b1 = perpendicular(w[0])
        self._b2 = cross(w[0], self._b1)
        self._beta0 = self._polar(w[1])
        self._lateral = dot(w[1], sub(self._centre, p[0]))
        # The arm plane (normal ω2 through c), with in-plane axes e_u, e_v = ω2 × e_u.
        self._e_u = perpendicular(w[1])
        self._e_v = cross(w[1], self._e_u)
        self._shoulder = self._in_plane(p[1])
        self._elbow = self._in_plane(p[2])
        wrist = self._in_plane(self._centre)
        self._upper = math.dist(self._shoulder, self._elbow)
        self._fore = math.dist(self._elbow, wrist)
        self._gamma0 = self._angle_at(self._elbow, self._shoulder, wrist)
        self._sign3 = 1.0 if dot(w[1], w[2]) > 0.0 else -1.0  # ω3 = ±ω2
        self._x6 = perpendicular(w[5])
        self._tol_len = SOLVE_RTOL * robot.length_scale
        self._sing_len = SINGULAR_RTOL * robot.length_scale

    # ---------------------------------------------------------------- plane geometry

    def _polar(self, v: Vec) -> float:
        """Polar angle of v about axis 1."""
        return math.atan2(dot(self._b2, v), dot(self._b1, v))

    def _in_plane(self, x: Vec) -> tuple[float, float]:
        """2-D coordinates (along e_u, e_v) of the point x projected on the arm plane."""
        return dot(self._e_u, x), dot(self._e_v, x)

    @staticmethod
    def _angle_at(
        apex: tuple[float, float], a: tuple[float, float], b: tuple[float, float]
    ) -> float:
        """The signed angle at ``apex`` from the direction of a to that of b (about ω2)."""
        ax, ay = a[0] - apex[0], a[1] - apex[1]
        bx, by = b[0] - apex[0], b[1] - apex[1]
        return math.atan2(ax * by - ay * bx, ax * bx + ay * by)

    # ---------------------------------------------------------------- the method

    def fk(self, q: ArrayLike) -> NDArray[np.float64]:
        """Forward kinematics: the POE product (:meth:`screwik.Robot.fk`)."""
        return self.robot.fk(q)

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All 8 solutions of the poses T (..., 4, 4); ``seed`` (..., 6) sets θ1 with the wrist
        centre on axis 1 and θ4 at the wrist singularity (0 without one)."""
        return solve_poses(T, seed, self.n_solutions, self._solve_one)

    def _solve_one(self, T: NDArray[np.float64], seed: NDArray[np.float64]) -> list[Branch | None]:
        w, p = self._w, self._p
        R_T = T[:3, :3]
        p_wrist = add(mat_vec(R_T, self._centre_tool), vec(T[:3, 3]))
        # θ1: the arm plane, turned by θ1, must pass through the target wrist centre.
        to_wrist = sub(p_wrist, p[0])
        rho = norm(reject(to_wrist, w[0]))
        singular1 = rho <= self._sing_len
        ls1 = False
        if singular1:  # on axis 1: θ1 free
            roots1 = [float(seed[0]), float(seed[0]) + math.pi]
        else:
            phi = self._polar(to_wrist)
            ratio = self._lateral / rho
            ls1 = abs(ratio) > 1.0 + SOLVE_RTOL
            spread = math.acos(max(-1.0, min(1.0, ratio)))
            roots1 = [phi - self._beta0 - spread, phi - self._beta0 + spread]
            if ls1:
                roots1 = roots1[:1]
        # The wrist's two target directions, in the base frame: R_T R_Mᵀ ω6 and R_T R_Mᵀ x6.
        target_w6 = mat_vec(R_T, mat_t_vec(self._R_home, w[5]))
        target_x6 = mat_vec(R_T, mat_t_vec(self._R_home, self._x6))
        branches: list[Branch | None] = [None] * self.n_solutions
        for i, theta1 in enumerate(roots1):
            # θ2, θ3: the triangle shoulder–elbow–wrist in the arm plane, joint 1 undone.
            y = add(p[0], rotate(w[0], -theta1, to_wrist))
            target = self._in_plane(y)
            reach = math.dist(self._shoulder, target)
            cosine = (self._upper**2 + self._fore**2 - reach**2) / (2.0 * self._upper * self._fore)
            ls3 = abs(cosine) > 1.0 + SOLVE_RTOL or abs(dot(w[1], sub(y, self._centre))) > (
                self._tol_len
            )
            gamma = math.acos(max(-1.0, min(1.0, cosine)))
            elbows = [gamma - self._gamma0, -gamma - self._gamma0]
            if abs(cosine) > 1.0 + SOLVE_RTOL:
                elbows = elbows[:1]
            for j, elbow_angle in enumerate(elbows):
                theta3 = self._sign3 * elbow_angle
                wrist_now = self._in_plane(add(p[2], rotate(w[2], theta3, sub(self._centre, p[2]))))
                theta2 = self._angle_at(self._shoulder, wrist_now, target)
                # The wrist: R_w = (R1 R2 R3)ᵀ R_T R_Mᵀ applied to ω6 and x6.
                undo = [(w[0], -theta1), (w[1], -theta2), (w[2], -theta3)]
                v6, x6 = target_w6, target_x6
                for axis, angle in undo:
                    v6, x6 = rotate(axis, angle, v6), rotate(axis, angle, x6)
                for k, wrist in enumerate(self._wrist(v6, x6, float(seed[3]))):
                    theta4, theta5, theta6, ls_w, singular_w = wrist
                    branches[4 * i + 2 * j + k] = Branch(
                        (theta1, theta2, theta3, theta4, theta5, theta6),
                        ls1 or ls3 or ls_w,
                        singular1 or singular_w,
                    )
        return branches

    def _wrist(
        self, v6: Vec, x6: Vec, theta4_seed: float
    ) -> list[tuple[float, float, float, bool, bool]]:
        """(θ4, θ5, θ6, least_squares, singular) for R4 R5 R6 ω6 = v6, R4 R5 R6 x6 = x6."""
        w = self._w
        singular = norm(reject(v6, w[3])) <= SINGULAR_RTOL
        if singular:  # axes 4 and 6 aligned: θ4 free
            pairs = []
            for theta4 in (theta4_seed, theta4_seed + math.pi):
                theta5, _ = sp1(w[5], rotate(w[3], -theta4, v6), w[4], SOLVE_RTOL)
                pairs.append((theta4, theta5))
            ls = False
        else:
            pairs, ls = sp2(w[5], v6, w[3], w[4], SOLVE_RTOL)
        solutions = []
        for theta4, theta5 in pairs:
            x_after = rotate(w[4], -theta5, rotate(w[3], -theta4, x6))
            theta6, ls6 = sp1(self._x6, x_after, w[5], SOLVE_RTOL)
            solutions.append((theta4, theta5, theta6, ls or ls6, singular))
        return solutions
