"""All 8 closed-form solutions of 6R arms with a spherical wrist and any first three axes.

The family :attr:`~screwik.families.Family.SPHERICAL_WRIST`: axes 4, 5, 6 through one point c,
the first three axes anything that can place c in space (not all parallel, not through one
point, c off axis 3). With T the target, M the home pose and e_i = exp(ξ̂_i θ_i), the wrist centre
is reached at p_w = T M⁻¹ c = e1 e2 e3 c, which fixes θ1..θ3; the wrist then makes the rest of
the rotation.

**Arm** (θ1, θ2, θ3: up to four solutions), by the first of these that the geometry allows,
decided once from the robot (``mode``):

* ``meet12`` — axes 1, 2 meet at q12, which e1 and e2 fix: ‖e3 c − q12‖ = ‖p_w − q12‖ is an sp3
  in θ3 (two roots), then rot(ω1, θ1) rot(ω2, θ2)(e3 c − q12) = p_w − q12 an sp2 (two each);
* ``meet23`` — axes 2, 3 meet at q23: ‖e1⁻¹ p_w − q23‖ = ‖c − q23‖ is an sp3 in θ1, then
  rot(ω2, θ2) rot(ω3, θ3)(c − q23) = e1⁻¹ p_w − q23 an sp2;
* ``parallel12`` — axes 1 ∥ 2 (the mirror of NIKA-T's 2 ∥ 3): e1 e2 keep the ω1-component, so
  ω1ᵀ e3 c = ω1ᵀ p_w is an sp4 in θ3; the distance from axis 1 then gives θ2 (sp3) and the
  direction θ1 (sp1);
* ``general`` — axes 1, 2 and axes 2, 3 skew: p0 + rot(ω1, −θ1) p1 = rot(ω2, θ2)(p2 + rot(ω3,
  θ3) p3) with p0 = q1 − q2, p1 = p_w − q1, p2 = q3 − q2, p3 = c − q3 is Elias and Wen's
  subproblem 5 (:func:`~screwik.subproblems.sp5`, a quartic): up to four solutions, sorted by
  −θ1. (Axes 2 ∥ 3 is the offset-wrist family's NIKA-T; here sp5 solves it too, exactly.)

**Wrist** (θ4, θ5, θ6: two solutions each), with R_w = (R1 R2 R3)ᵀ R_T R_Mᵀ: sp2 and sp1
(:func:`~screwik.solvers._wrist.spherical_wrist`).

Slots: solution ``2 a + k`` takes arm solution a (``meet12``: a = 2 j + i with j the θ3 root and
i the sp2 solution; ``meet23``: j the θ1 root; ``parallel12``: j the θ3 root and i the θ2 root;
``general``: the a-th sp5 solution) and wrist solution k. Missing branches are NaN and invalid.

Singular cases, flagged and solved deterministically: the wrist centre on axis 1 (θ1 free: the
seed's θ1, and θ1 + π in the paired slot), on axis 2 (θ2 free: the seed's), two arm solutions
meeting (the arm at the boundary of its reach: sp3's double root, sp5's margin), axes 4 and 6
aligned (θ4 from the seed). Out of reach: the arm's closest configuration — sp5's least squares
(the globally closest wrist centre, numerically) or sp3/sp2's (the closest distance, then the
closest direction) — flagged least squares, and the wrist solved for it.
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
from ..families import Family, axis_pairs, common_point, point_line_distance, require
from ..subproblems import (
    sp1_kernel,
    sp2_kernel,
    sp3_kernel,
    sp3_setup,
    sp3_solve,
    sp4_kernel,
    sp5_kernel,
)
from ..tolerances import NEAR_FAMILY_RTOL, SINGULAR_RTOL, SOLVE_RTOL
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

__all__ = ["MODES", "SphericalWristGeometry", "SphericalWristSolver"]

N_SOLUTIONS = 8

#: The arm's decomposition, by the code the kernel reads (module docstring).
MODES = ("general", "meet12", "meet23", "parallel12")
GENERAL, MEET12, MEET23, PARALLEL12 = range(4)

_FIELDS = (
    ("mode", 1), ("w1", 3), ("w2", 3), ("w3", 3), ("q1", 3), ("q2", 3), ("q3", 3), ("meet", 3),
    ("c", 3), ("c_tool", 3), ("w6_tool", 3), ("x6_tool", 3), ("w4", 3), ("w5", 3), ("w6", 3),
    ("x6", 3), ("tol_len", 1), ("sing_len", 1), ("tol_unit", 1), ("sing_unit", 1),
    ("length_scale", 1), ("sign46", 1), ("meet12_sp3", 6),
)  # fmt: skip
_OFFSET = field_offsets(_FIELDS)[0]
(
    MODE, W1, W2, W3, Q1, Q2, Q3, MEET, C, C_TOOL, W6_TOOL, X6_TOOL, W4, W5, W6, X6,
    TOL_LEN, SING_LEN, TOL_UNIT, SING_UNIT, LENGTH_SCALE, SIGN46, MEET12_SP3,
) = (_OFFSET[name] for name, _ in _FIELDS)  # fmt: skip


def _feet(
    p_a: NDArray[np.float64], w_a: NDArray[np.float64], p_b: NDArray[np.float64], w_b: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The closest points of two lines (p_a + s w_a, p_b + t w_b), on each; for lines within
    NEAR_FAMILY_RTOL of parallel (the feet run off to 1 / sin of their angle) the points given.
    """
    cos_ab = float(w_a @ w_b)
    d = p_b - p_a
    denominator = float(np.cross(w_a, w_b) @ np.cross(w_a, w_b))  # sin², without cancellation
    if denominator <= NEAR_FAMILY_RTOL**2:
        return p_a.copy(), p_b.copy()
    s = (d @ w_a - cos_ab * (d @ w_b)) / denominator
    t = (cos_ab * (d @ w_a) - d @ w_b) / denominator
    return p_a + s * w_a, p_b + t * w_b


def _x_perp(w: NDArray[np.float64]) -> NDArray[np.float64]:
    """A unit vector perpendicular to the unit w."""
    x = np.cross(w, np.eye(3)[int(np.argmin(np.abs(w)))])
    return x / np.linalg.norm(x)


@dataclass(frozen=True)
class SphericalWristGeometry:
    """What the kernel needs, extracted once from a robot (base frame, zero joints).

    Attributes
    ----------
    mode : str
        The arm's decomposition, one of :data:`MODES`.
    w1, w2, w3 : (3,)  directions of axes 1..3.
    q1, q2, q3 : (3,)  points on them (for ``general``: the feet of the common normals of axes
        1, 2 and of axes 2, 3).
    meet : (3,)  where axes 1, 2 (``meet12``) or 2, 3 (``meet23``) meet; else unused.
    wrist_centre : (3,)  c, the common point of axes 4, 5, 6; ``wrist_centre_tool`` M⁻¹ c.
    R_home : (3, 3)  rotation of the home pose M.
    w4, w5, w6 : (3,)  wrist axes; x6 : (3,) a unit vector ⟂ w6.
    length_scale : float
    """

    mode: str
    w1: NDArray[np.float64]
    w2: NDArray[np.float64]
    w3: NDArray[np.float64]
    q1: NDArray[np.float64]
    q2: NDArray[np.float64]
    q3: NDArray[np.float64]
    meet: NDArray[np.float64]
    wrist_centre: NDArray[np.float64]
    wrist_centre_tool: NDArray[np.float64]
    R_home: NDArray[np.float64]
    w4: NDArray[np.float64]
    w5: NDArray[np.float64]
    w6: NDArray[np.float64]
    x6: NDArray[np.float64]
    length_scale: float

    @classmethod
    def from_robot(cls, robot: Robot) -> SphericalWristGeometry:
        """Extract the geometry.

        Raises
        ------
        ValueError
            If the robot is not exactly in the family, or its first three axes cannot place
            the wrist centre in space (all parallel, through one point, two of them one line,
            the wrist centre on axis 3).
        """
        require(robot, Family.SPHERICAL_WRIST)
        w, q, L = robot.axes, robot.points, robot.length_scale
        name = robot.name or "(unnamed)"
        c = common_point(q[3:], w[3:])
        pairs = {p.joints: p for p in axis_pairs(robot)}
        p12, p13, p23 = pairs[(1, 2)], pairs[(1, 3)], pairs[(2, 3)]
        problems = []
        if p12.parallel and p23.parallel:
            problems.append("axes 1, 2, 3 are parallel (the wrist centre keeps its height)")
        if p12.intersecting and p23.intersecting and p13.intersecting:
            three = np.array([0, 1, 2])
            spread = max(
                point_line_distance(common_point(q[three], w[three]), q[i], w[i]) for i in three
            )
            if spread <= NEAR_FAMILY_RTOL * L:
                problems.append("axes 1, 2, 3 meet in one point (the wrist centre stays on a ball)")
        for pair in (p12, p23):
            if pair.parallel and pair.distance <= NEAR_FAMILY_RTOL:
                problems.append(f"axes {pair.joints[0]}, {pair.joints[1]} are one line")
        if point_line_distance(c, q[2], w[2]) <= NEAR_FAMILY_RTOL * L:
            problems.append("the wrist centre is on axis 3 (θ3 does not move it)")
        if problems:
            raise ValueError(
                f"robot {name} has a spherical wrist but its first three axes cannot place the "
                "wrist centre: " + "; ".join(problems)
            )
        q1, q2, q3 = q[0].copy(), q[1].copy(), q[2].copy()
        meet = np.zeros(3)
        if p12.intersecting:
            mode = "meet12"
            a, b = _feet(q[0], w[0], q[1], w[1])
            meet = 0.5 * (a + b)
        elif p23.intersecting:
            mode = "meet23"
            a, b = _feet(q[1], w[1], q[2], w[2])
            meet = 0.5 * (a + b)
        elif p12.parallel:
            mode = "parallel12"
        else:
            mode = "general"
            q1, q2 = _feet(q[0], w[0], q[1], w[1])
            if not p23.parallel:
                q3 = _feet(q[1], w[1], q[2], w[2])[1]
        M = robot.home
        return cls(
            mode=mode, w1=w[0], w2=w[1], w3=w[2], q1=q1, q2=q2, q3=q3, meet=meet,
            wrist_centre=c, wrist_centre_tool=M[:3, :3].T @ (c - M[:3, 3]),
            R_home=M[:3, :3].copy(), w4=w[3], w5=w[4], w6=w[5], x6=_x_perp(w[5]),
            length_scale=L,
        )  # fmt: skip

    def pack(self) -> NDArray[np.float64]:
        """The flat parameter vector the kernel reads, tolerances included."""
        L = self.length_scale
        values = {
            "mode": float(MODES.index(self.mode)), "w1": self.w1, "w2": self.w2, "w3": self.w3,
            "q1": self.q1, "q2": self.q2, "q3": self.q3, "meet": self.meet, "c": self.wrist_centre,
            "c_tool": self.wrist_centre_tool, "w6_tool": self.R_home.T @ self.w6,
            "x6_tool": self.R_home.T @ self.x6, "w4": self.w4, "w5": self.w5, "w6": self.w6,
            "x6": self.x6, "tol_len": SOLVE_RTOL * L, "sing_len": SINGULAR_RTOL * L,
            "tol_unit": SOLVE_RTOL, "sing_unit": SINGULAR_RTOL, "length_scale": L,
            "sign46": orthogonal_sign(self.w4, self.w5, self.w6),
            "meet12_sp3": sp3_setup(
                v3.as_tuple(self.wrist_centre - self.q3), v3.as_tuple(self.meet - self.q3),
                v3.as_tuple(self.w3),
            ),
        }  # fmt: skip
        return pack_fields(_FIELDS, values)


# --------------------------------------------------------------------------------------------
# The compiled kernel
# --------------------------------------------------------------------------------------------

_jit = njit(cache=True, nogil=True, error_model="numpy")
# Inlined by LLVM (forceinline) rather than called, which passes its tuples through memory.
_inline = njit(cache=True, nogil=True, error_model="numpy", forceinline=True)
_ZERO = (1.0, 0.0)


@_inline
def _two_axes(p, q, k1, k2, tol, sing, seed1, seed2):
    """rot(k1, θ1) rot(k2, θ2) p = q for axes through one point (sp2), with the free angles
    from the seed: q on axis 1 (θ1 = seed1 and seed1 + π, θ2 by sp1), p on axis 2 (θ2 = seed2,
    θ1 by sp1). Returns (count, pairs, least_squares, singular, margin)."""
    if v3.norm(v3.reject(q, k1)) <= sing:
        r1 = free_root(seed1)
        r2, ls, _ = sp1_kernel(p, q, k2, tol)  # rot(k1, ·) keeps q: rot(k2, θ2) p = q
        return 2, ((r1, r2), (turned(r1), r2)), ls, True, 0.0
    if v3.norm(v3.reject(p, k2)) <= sing:
        r2 = free_root(seed2)
        r1, ls, _ = sp1_kernel(p, q, k1, tol)
        return 2, ((r1, r2), (r1, turned(r2))), ls, True, 0.0
    a, b, ls, free, margin = sp2_kernel(p, q, k1, k2, tol)
    return (1 if ls else 2), (a, b), ls, free or margin < sing, margin


@_jit
def _arm(P, p_w, seed):
    """Up to four (root1, root2, root3) with e1 e2 e3 c = p_w. Returns (arms, valid, ls,
    singular), each a 4-tuple indexed by the arm solution a of the module docstring."""
    mode = int(P[MODE])
    w1, w2, w3 = vec(P, W1), vec(P, W2), vec(P, W3)
    q1, q2, q3, meet, c = vec(P, Q1), vec(P, Q2), vec(P, Q3), vec(P, MEET), vec(P, C)
    tol, sing = P[TOL_LEN], P[SING_LEN]
    zero3 = (_ZERO, _ZERO, _ZERO)
    arms = (zero3, zero3, zero3, zero3)
    none = (False, False, False, False)
    valid, lss, sings = none, none, none
    if mode == GENERAL:
        # sp5 in (−θ1, θ2, θ3): p0 + rot(ω1, −θ1) p1 = rot(ω2, θ2)(p2 + rot(ω3, θ3) p3).
        free1 = (math.cos(seed[0]), -math.sin(seed[0]))
        n, triples, margins, ls, infinite = sp5_kernel(
            v3.sub(q1, q2), v3.sub(p_w, q1), v3.sub(q3, q2), v3.sub(c, q3), w1, w2, w3, tol,
            free1, free_root(seed[1]), free_root(seed[2]),
        )  # fmt: skip
        on_axis1 = v3.norm(v3.reject(v3.sub(p_w, q1), w1)) <= sing
        for a in range(n):
            r1, r2, r3 = triples[a]
            arms = v3.put4(arms, a, ((r1[0], -r1[1]), r2, r3))
            valid = v3.put4(valid, a, True)
            lss = v3.put4(lss, a, ls)
            sings = v3.put4(sings, a, infinite or on_axis1 or margins[a] < P[SING_UNIT])
        return arms, valid, lss, sings
    if mode == MEET12:
        distance = v3.norm(v3.sub(p_w, meet))
        # sp3 with p = c − q3, q = meet − q3 about ω3, constants of the robot (packed set-up).
        ra, rb, ls3, free3, margin3 = sp3_solve(vec6(P, MEET12_SP3), distance, tol)
        for j in range(1 if ls3 else 2):
            r3 = ra if j == 0 else rb
            x = v3.add(q3, v3.rotate(w3, r3[0], r3[1], v3.sub(c, q3)))
            n2, pairs, ls2, sing2, _ = _two_axes(
                v3.sub(x, meet), v3.sub(p_w, meet), w1, w2, tol, sing, seed[0], seed[1]
            )
            for i in range(n2):
                r1, r2 = pairs[i]
                a = 2 * j + i
                arms = v3.put4(arms, a, (r1, r2, r3))
                valid = v3.put4(valid, a, True)
                lss = v3.put4(lss, a, ls3 or ls2)
                sings = v3.put4(sings, a, free3 or margin3 < sing or sing2)
        return arms, valid, lss, sings
    if mode == MEET23:
        # sp3 in −θ1: ‖q1 + rot(ω1, −θ1)(p_w − q1) − q23‖ = ‖c − q23‖.
        to_target = v3.sub(p_w, q1)
        if v3.norm(v3.reject(to_target, w1)) <= sing:  # p_w on axis 1: θ1 free
            r_seed = free_root(seed[0])
            roots1 = ((r_seed[0], -r_seed[1]), (-r_seed[0], r_seed[1]))
            ls1, sing1 = abs(v3.norm(v3.sub(p_w, meet)) - v3.norm(v3.sub(c, meet))) > tol, True
        else:
            ra, rb, ls1, free1, margin1 = sp3_kernel(
                to_target, v3.sub(meet, q1), w1, v3.norm(v3.sub(c, meet)), tol
            )
            roots1 = (ra, rb)
            sing1 = free1 or margin1 < sing
        for j in range(1 if ls1 else 2):
            neg1 = roots1[j]  # the root of −θ1
            y = v3.add(q1, v3.rotate(w1, neg1[0], neg1[1], to_target))
            n2, pairs, ls2, sing2, _ = _two_axes(
                v3.sub(c, meet), v3.sub(y, meet), w2, w3, tol, sing, seed[1], seed[2]
            )
            for i in range(n2):
                r2, r3 = pairs[i]
                a = 2 * j + i
                arms = v3.put4(arms, a, ((neg1[0], -neg1[1]), r2, r3))
                valid = v3.put4(valid, a, True)
                lss = v3.put4(lss, a, ls1 or ls2)
                sings = v3.put4(sings, a, sing1 or sing2)
        return arms, valid, lss, sings
    # PARALLEL12: ω1ᵀ e3 c = ω1ᵀ p_w (sp4 in θ3), then the distance from axis 1 (sp3 in θ2),
    # then the direction about axis 1 (sp1 in θ1).
    height = v3.dot(w1, v3.sub(p_w, q3))
    ra, rb, ls3, free3, margin3 = sp4_kernel(w1, v3.sub(c, q3), w3, height, tol)
    to_target = v3.sub(p_w, q1)
    reach = v3.norm(v3.reject(to_target, w1))
    for j in range(1 if ls3 else 2):
        r3 = ra if j == 0 else rb
        x = v3.add(q3, v3.rotate(w3, r3[0], r3[1], v3.sub(c, q3)))
        foot = v3.add(q1, v3.scale(v3.dot(w1, v3.sub(x, q1)), w1))  # on axis 1, x's height
        ea, eb, ls2, free2, margin2 = sp3_kernel(v3.sub(x, q2), v3.sub(foot, q2), w2, reach, tol)
        if free2:  # x on axis 2: θ2 free
            ea = free_root(seed[1])
            eb = turned(ea)
        for i in range(1 if ls2 else 2):
            r2 = ea if i == 0 else eb
            x2 = v3.add(q2, v3.rotate(w2, r2[0], r2[1], v3.sub(x, q2)))
            r1, ls1, free1 = sp1_kernel(v3.sub(x2, q1), to_target, w1, tol)
            if free1:  # the wrist centre on axis 1
                r1 = free_root(seed[0]) if i == 0 else turned(free_root(seed[0]))
            a = 2 * j + i
            arms = v3.put4(arms, a, (r1, r2, r3))
            valid = v3.put4(valid, a, True)
            lss = v3.put4(lss, a, ls3 or ls2 or ls1)
            sings = v3.put4(sings, a, free3 or free2 or free1 or margin3 < sing or margin2 < sing)
    return arms, valid, lss, sings


@_jit
def _solve_pose(P, R_T, p_T, seed, cosines, sines, flags):
    """Fill cos θ, sin θ (8, 6) and flags (4, 8) for the target rotation R_T and position p_T."""
    open_slots(flags)
    w1, w2, w3 = vec(P, W1), vec(P, W2), vec(P, W3)
    w4, w5, w6, x6 = vec(P, W4), vec(P, W5), vec(P, W6), vec(P, X6)
    p_w = v3.add(v3.mat_vec(R_T, vec(P, C_TOOL)), p_T)
    target_w6 = v3.mat_vec(R_T, vec(P, W6_TOOL))  # R_T R_Mᵀ ω6
    target_x6 = v3.mat_vec(R_T, vec(P, X6_TOOL))
    arms, valid, lss, sings = _arm(P, p_w, seed)
    for a in range(4):
        if not valid[a]:
            continue
        r1, r2, r3 = arms[a]
        # R_w ω6 and R_w x6, R_w = R3ᵀ R2ᵀ R1ᵀ R_T R_Mᵀ.
        t6 = v3.rotate(w1, r1[0], -r1[1], target_w6)
        tx = v3.rotate(w1, r1[0], -r1[1], target_x6)
        t6 = v3.rotate(w3, r3[0], -r3[1], v3.rotate(w2, r2[0], -r2[1], t6))
        tx = v3.rotate(w3, r3[0], -r3[1], v3.rotate(w2, r2[0], -r2[1], tx))
        n, wrists, ls_w, sing_w = spherical_wrist(
            w4, w5, w6, x6, t6, tx, seed[3], P[TOL_UNIT], P[SING_UNIT], P[SIGN46]
        )
        for k in range(n):
            r4, r5, r6 = wrists[k]
            write_slot(
                cosines, sines, flags, 2 * a + k, (r1, r2, r3, r4, r5, r6),
                lss[a] or ls_w[k], sings[a] or sing_w,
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


class SphericalWristSolver(KernelSolver):
    """All 8 solutions of a robot of the spherical-wrist family; ``solve(T, seed)``."""

    def __init__(self, robot: Robot) -> None:
        self.geometry = SphericalWristGeometry.from_robot(robot)
        super().__init__(self.geometry.pack(), KERNELS, N_SOLUTIONS)
