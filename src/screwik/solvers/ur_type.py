"""All 8 closed-form solutions of UR-type 6R arms: axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting.

The generalisation of NIKA-T that the paper's "Discussion" outlines for the Universal Robots arm
(θ1 from the point where the last two axes meet, the arm without its offsets, the subproblem of
two parallel axes, then the rest by subproblem 1), for the whole
:attr:`~screwik.families.Family.UR_TYPE` family: axes 2, 3, 4 parallel or antiparallel
(ω3 = σ3 ω2, ω4 = σ4 ω2, σ = ±1), axes 5 and 6 meeting at a point c, with any offsets, any
direction of axis 1 not parallel to axis 2 (the two may be skew) and any directions of axes 5
and 6 (not parallel to each other, axis 5 not parallel to axis 4). The UR3 ... UR30 are in it.

Notation: e_i = exp(ξ̂_i θ_i) and R_i its rotation; T = T_base_tool the target, M = T_base_tool(0)
the home pose, g = T M⁻¹ = e1 ⋯ e6, R_g = R_T R_Mᵀ. Because axes 2, 3, 4 are parallel,
R2 R3 R4 = rot(ω2, φ) with φ = θ2 + σ3 θ3 + σ4 θ4, and every rotation about them keeps the
ω2-component of a vector. r2, r3, r4 are points of axes 2, 3, 4 in one plane ⟂ ω2.

1. θ1 (:func:`~screwik.subproblems.sp4`). c lies on axes 5 and 6, so e5 e6 c = c and the target
   puts it at p_c = g c = T M⁻¹ c = e1 e2 e3 e4 c. Joints 2–4 keep its ω2-component, so with
   y = e1⁻¹ p_c = q1 + rot(ω1, −θ1)(p_c − q1):

       ω2ᵀ rot(ω1, −θ1)(p_c − q1) = ω2ᵀ(c − q1) = d   (the lateral offset; d4 of the UR),

   sp4 in −θ1. Two roots where it has them (with axis 1 ⟂ axis 2: p_c outside the cylinder of
   radius |d| about axis 1).
2. The translation transform. With θ1 known, joint 1 is undone exactly: y is where joints 2–6
   must take c, and R1ᵀ R_g the rotation they must make. Nothing else depends on how axis 1
   meets axis 2 (skew, or not perpendicular), so no shifted model is needed.
3. φ and θ5 (:func:`~screwik.subproblems.sp2`, i.e. sp4 in φ, then sp1 in θ5). R6 ω6 = ω6, so

       rot(ω2, φ) rot(ω5, θ5) ω6 = R1ᵀ R_g ω6 =: v.

   Two solutions. (θ5 alone also follows from the sp4 ω2ᵀ rot(ω5, θ5) ω6 = ω2ᵀ v, but that
   loses half the digits near the wrist singularity: for the UR it reads cos θ5 = ω2ᵀ v, and
   θ5 = 1e-9 is invisible in it. sp2 takes θ5 from sp1, an atan2 of a sine and a cosine that
   keeps full accuracy near θ5 = 0, and lets φ carry the ill-conditioning the pose imposes.)
4. θ6 (sp1). For x6 a unit vector ⟂ ω6: rot(ω6, θ6) x6 = R5ᵀ rot(ω2, −φ) R1ᵀ R_g x6.
5. θ3 (sp3; with step 6 the subproblem of two parallel axes, Kong et al., that the paper
   names). Joint 4 turns c about r4, and
   e2 e3 e4 c = e2 e3 r4 + rot(ω2, φ)(c − r4); so axis 4 must pass through

       p4 = y − rot(ω2, φ)(c − r4),

   and since e2 keeps distances from axis 2, ‖e3 r4 − r2‖ = ‖p4 − r2‖ (taken in the plane ⟂ ω2,
   see least squares below): sp3 about axis 3. Two roots.
6. θ2 (sp1): rot(ω2, θ2)(e3 r4 − r2) = p4 − r2.
7. θ4 by difference: θ4 = σ4 (φ − θ2 − σ3 θ3), by the angle-difference formulas.

Slots: solution ``4 i + 2 j + k`` takes root i of θ1, root j of θ3 (the elbow) and solution k
of (φ, θ5) (the wrist): the meaning the slots have for NIKA-T.

Singular cases, flagged ``singular`` and solved deterministically:

* wrist: v ∥ ω2 (within :data:`~screwik.tolerances.SINGULAR_RTOL`): axis 6 is parallel to axes
  2, 3, 4 (θ5 = 0 on the UR: axes 4 and 6 aligned), and the orientation fixes only φ ± θ6. θ5
  comes from sp1 (rot(ω5, θ5) ω6 = v), θ6 from the seed (slot k = 0) and the seed + π (k = 1),
  φ from sp1 (rot(ω2, φ) R5 R6 x6 = R1ᵀ R_g x6), then the arm exactly as above, so the seed
  splits φ ± θ6 between θ4 and θ6 (and, through p4, θ2 and θ3: axes 2, 3, 4, 6 are parallel).
  If the seed's θ6 puts p4 out of the elbow's reach, φ is moved to the nearest angle where the
  elbow reaches it (its stretched or folded limit: sp3 about axis 2), and θ6 follows: the pose
  is solved exactly whenever some θ6 reaches it. Treating axis 6 as exactly parallel when it is
  within SINGULAR_RTOL leaves residuals of about that size (below FK_CHECK_RTOL), so the wrist's
  subproblems are judged exact with that much more tolerance there;
* shoulder: p_c on axis 1 with the lateral equation met for every θ1 (θ1 free: the seed's θ1
  and θ1 + π), or the two θ1 roots within SINGULAR_RTOL × length_scale of each other (p_c on
  the cylinder of radius |d|);
* elbow: stretched or folded (the two θ3 roots coincide), or r4's target on axis 2 (θ2 free:
  the seed's θ2).

Out of reach, flagged ``least_squares`` (a duplicate slot is NaN and invalid), each branch
gives the closest configuration it has, in this exact sense: θ1 minimises the lateral mismatch
|ω2ᵀ(y − c)| when the lateral equation has no root (p_c inside the cylinder of radius |d|
when axis 1 ⟂ axis 2; then one θ1), the wrist minimises sp2's residual
‖rot(ω5, θ5) ω6 − rot(ω2, −φ) v‖ when the orientation is out of its reach (never for the UR
arms), and then the elbow (θ2, θ3, with θ4
keeping φ) minimises the distance of axis 4 from p4, which is the distance of the tool from its
target position with the branch's orientation kept: the in-plane distance ‖p4 − r2‖ is aimed
at, the elbow stretches or folds toward p4, and the lateral mismatch stays. A least-squares
elbow is stretched or folded, so it is flagged singular too.

Every angle is carried as (cos θ, sin θ) from the subproblems to the end; the angles themselves
are computed once per pose, at the end. The kernel is C (``src/screwik/_core/ur_type.c``, with
the subproblems of ``subproblems.h``); this module extracts and packs the robot's geometry.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..families import Family, common_point, require
from ..tolerances import SINGULAR_RTOL, SOLVE_RTOL
from ._base import KernelSolver
from ._slots import pack_fields

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["URTypeGeometry", "URTypeSolver"]

N_SOLUTIONS = 8

# Layout of the packed parameter vector read by the kernel: (name, size) in order.
_FIELDS = (
    ("w1", 3), ("q1", 3), ("w2", 3), ("w3", 3), ("w5", 3), ("w6", 3), ("x6", 3),
    ("r2", 3), ("r3_r2", 3), ("r4_r3", 3), ("r2_r3", 3), ("c_r4", 3), ("c_tool", 3),
    ("w6_tool", 3), ("x6_tool", 3), ("d_lat", 1), ("elbow_min", 1), ("elbow_max", 1),
    ("sign3", 1), ("sign4", 1), ("tol_len", 1), ("sing_len", 1), ("tol_unit", 1),
    ("sing_unit", 1), ("length_scale", 1),
)  # fmt: skip


def _in_plane(x: NDArray[np.float64], origin: NDArray[np.float64], normal: NDArray[np.float64]):
    """The point x moved along ``normal`` (unit) into the plane through ``origin`` ⟂ normal."""
    return x - (normal @ (x - origin)) * normal


@dataclass(frozen=True)
class URTypeGeometry:
    """The geometry of a UR-type arm, extracted once from a robot (base frame, zero joints).

    Attributes
    ----------
    w1, q1 : (3,)  axis 1 and a point on it.
    w2 : (3,)  direction of axis 2; axes 3 and 4 are ``sign3 * w2`` and ``sign4 * w2``.
    sign3, sign4 : float  +1 (parallel to axis 2) or −1 (antiparallel).
    r2, r3, r4 : (3,)  points of axes 2, 3, 4 in one plane ⟂ w2 (r2 the robot's point on axis 2).
    w5, w6 : (3,)  directions of axes 5 and 6; x6 : (3,) a unit vector ⟂ w6.
    wrist_point : (3,)  c, where axes 5 and 6 meet.
    wrist_point_tool : (3,)  M⁻¹ c, that point in the tool frame.
    lateral_offset : float  d = w2ᵀ(c − q1), kept by every pose.
    R_home : (3, 3)  rotation of the home pose M.
    length_scale : float  the robot's length scale.
    """

    w1: NDArray[np.float64]
    q1: NDArray[np.float64]
    w2: NDArray[np.float64]
    sign3: float
    sign4: float
    r2: NDArray[np.float64]
    r3: NDArray[np.float64]
    r4: NDArray[np.float64]
    w5: NDArray[np.float64]
    w6: NDArray[np.float64]
    x6: NDArray[np.float64]
    wrist_point: NDArray[np.float64]
    wrist_point_tool: NDArray[np.float64]
    lateral_offset: float
    R_home: NDArray[np.float64]
    length_scale: float

    @property
    def upper_arm(self) -> float:
        """‖r3 − r2‖: the distance between axes 2 and 3."""
        return float(np.linalg.norm(self.r3 - self.r2))

    @property
    def forearm(self) -> float:
        """‖r4 − r3‖: the distance between axes 3 and 4."""
        return float(np.linalg.norm(self.r4 - self.r3))

    @classmethod
    def from_robot(cls, robot: Robot) -> URTypeGeometry:
        """Extract the geometry; ``ValueError`` naming the unmet conditions if not this family."""
        require(robot, Family.UR_TYPE)
        w, q = robot.axes, robot.points
        w2 = w[1]
        r2 = q[1]
        centre = common_point(q[4:], w[4:])
        M = robot.home
        w6 = w[5]
        helper = np.eye(3)[np.argmin(np.abs(w6))]
        x6 = np.cross(w6, helper)
        x6 /= np.linalg.norm(x6)
        return cls(
            w1=w[0], q1=q[0], w2=w2, sign3=1.0 if w[2] @ w2 > 0.0 else -1.0,
            sign4=1.0 if w[3] @ w2 > 0.0 else -1.0, r2=r2, r3=_in_plane(q[2], r2, w2),
            r4=_in_plane(q[3], r2, w2), w5=w[4], w6=w6, x6=x6, wrist_point=centre,
            wrist_point_tool=M[:3, :3].T @ (centre - M[:3, 3]),
            lateral_offset=float(w2 @ (centre - q[0])), R_home=M[:3, :3].copy(),
            length_scale=robot.length_scale,
        )  # fmt: skip

    def pack(self) -> NDArray[np.float64]:
        """The flat parameter vector the kernel reads, tolerances included."""
        L = self.length_scale
        upper, fore = self.upper_arm, self.forearm
        values = {
            "w1": self.w1, "q1": self.q1, "w2": self.w2, "w3": self.sign3 * self.w2,
            "w5": self.w5, "w6": self.w6, "x6": self.x6, "r2": self.r2,
            "r3_r2": self.r3 - self.r2, "r4_r3": self.r4 - self.r3, "r2_r3": self.r2 - self.r3,
            "c_r4": self.wrist_point - self.r4, "c_tool": self.wrist_point_tool,
            "w6_tool": self.R_home.T @ self.w6, "x6_tool": self.R_home.T @ self.x6,
            "d_lat": self.lateral_offset, "elbow_min": abs(upper - fore),
            "elbow_max": upper + fore, "sign3": self.sign3, "sign4": self.sign4,
            "tol_len": SOLVE_RTOL * L, "sing_len": SINGULAR_RTOL * L, "tol_unit": SOLVE_RTOL,
            "sing_unit": SINGULAR_RTOL, "length_scale": L,
        }  # fmt: skip
        return pack_fields(_FIELDS, values)


# --------------------------------------------------------------------------------------------
# The Python face. The kernel (one pose, all 8 solutions) is C: src/screwik/_core/ur_type.c,
# registered as "ur_type"; it reads P at the offsets of _FIELDS, which setup.py writes to
# _core/ur_type_fields.h from the tuple above (one layout, no second copy).
# --------------------------------------------------------------------------------------------


class URTypeSolver(KernelSolver):
    """The UR-type closed form for one robot of that family; ``solve(T, seed)`` -> IKSolutions."""

    def __init__(self, robot: Robot) -> None:
        self.geometry = URTypeGeometry.from_robot(robot)
        super().__init__(self.geometry.pack(), "ur_type", N_SOLUTIONS)
