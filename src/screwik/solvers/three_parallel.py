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

Near a double root of sp6 (margin below ``POLISH_MARGIN``) the closed form loses accuracy —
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

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .._chain import CHAIN_SIZE, pack_chain
from ..families import Family, axis_pairs, require
from ..tolerances import NEAR_FAMILY_RTOL, SINGULAR_RTOL, SOLVE_RTOL
from ._base import KernelSolver
from ._slots import pack_fields

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["ThreeParallelGeometry", "ThreeParallelSolver"]

N_SOLUTIONS = 8

# The packed parameter vector. The compiled kernel (src/screwik/_core/three_parallel.c) reads its
# fields at the offsets THREE_PARALLEL_* of _core/layout.h, which setup.py writes from this tuple
# (CHAIN_SIZE from _chain.py); the numerical switches of its double-root refinement
# (POLISH_MARGIN, ...) are defined in three_parallel.c.
_FIELDS = (
    ("k", 3), ("w1", 3), ("q1", 3), ("q2", 3), ("q3", 3), ("q4", 3), ("w5", 3), ("q5", 3),
    ("w6", 3), ("q6", 3), ("k_perp", 3), ("q6_tool", 3), ("w6_tool", 3), ("R_home", 9),
    ("sign3", 1), ("sign4", 1), ("reach_out", 1), ("reach_in", 1), ("tol_len", 1),
    ("sing_len", 1), ("tol_unit", 1), ("sing_unit", 1), ("length_scale", 1),
    ("chain", CHAIN_SIZE),
)  # fmt: skip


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


class ThreeParallelSolver(KernelSolver):
    """All 8 solutions of a robot of the three-parallel family; ``solve(T, seed)``."""

    def __init__(self, robot: Robot) -> None:
        self.geometry = ThreeParallelGeometry.from_robot(robot)
        super().__init__(self.geometry.pack(), "three_parallel", N_SOLUTIONS)
