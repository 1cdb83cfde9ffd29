"""Calibrated arms: solve the ideal model in closed form, then refine every branch on the truth.

A real arm is measured, not drawn: its axes are off ideal by micro- to milliradians and its
offsets by micrometres to a millimetre, so it is only *nearly* in its family
(:func:`screwik.families.classify`). Its closed form does not apply as it is — applied anyway it
would be wrong by about the deviation times the reach, unflagged. Instead:

1. the family's closed form solves the pose on :func:`screwik.families.ideal_model` (the
   nearest ideal arm), giving every branch within about the deviation of the true one;
2. every branch is refined on the robot's **true** model by damped Newton on its POE
   forward kinematics (:func:`screwik._chain.newton`, quadratic: 3–4 steps from 1e-3);
3. a branch that does not converge, or converges onto an earlier branch's solution, is retried
   from points along the direction its Jacobian is least sensitive to (near a singularity the
   true solutions sit along it, up to a radian away from the ideal model's);
4. what is returned: the refined joints, exact, when they reproduce the pose to
   :data:`~screwik.tolerances.FK_CHECK_RTOL`; a least-squares branch of the ideal model that the
   true model does not reach either keeps the ideal model's closest configuration, flagged
   ``least_squares`` (one the true model does reach becomes exact), and from it the free slots
   are searched for a second solution close by (the true model may reach twice what the ideal
   one misses); a branch that only met others is dropped (NaN, not valid); one that never
   converged keeps the ideal model's joints, flagged ``unconverged`` (never ``exact``);
5. an unconverged branch is first retried by compensation: the ideal model solved again for
   the target corrected by the two models' difference at the current joints, then Newton;
6. a pose still in doubt — a branch unconverged or lost, one that moved farther than
   :data:`FALLBACK_MOVE` from the ideal model's, or no exact solution — is solved again by the
   general 6R solver (:mod:`screwik.solvers.general`) on the true model, which finds every
   solution: what it finds that the slots miss fills free ones, and the unconverged branches
   it does not confirm are dropped. With the general solver behind it the result has
   :data:`GENERAL_SLOTS` (16) slots, the family's branches first: near a singularity a
   calibrated arm can have more solutions than its ideal model. The general solver is built
   on the first pose in doubt (about half a second, once per robot: it measures which
   arrangement suits the arm).

``singular`` is the ideal model's flag. Angles are wrapped to (−π, π].
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numba import njit, prange
from numpy.typing import ArrayLike, NDArray

from .._chain import (
    CHAIN_SIZE,
    fk_and_jacobian,
    fk_tuple,
    least_sensitive_direction,
    newton,
    pack_chain,
    pose_residual,
)
from .._parallel import launch
from .._target import OK, read_target
from ..solutions import LEAST_SQUARES, N_FLAGS, SINGULAR, UNCONVERGED, VALID, IKSolutions
from ..tolerances import FK_CHECK_RTOL
from ._base import PARALLEL_MIN, Solver, as_pose_array, check_seed
from .reversed import inverse_poses

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = [
    "CHUNK_POSES",
    "COMPENSATION_STEPS",
    "FALLBACK_MOVE",
    "GENERAL_SLOTS",
    "MAX_NEWTON_STEPS",
    "REACH_GAP_FACTOR",
    "RefinedSolver",
]

#: Newton steps at most per branch (quadratic convergence needs 3–4 from the ideal model's
#: solution; a branch a few milliradians from a wrist singularity takes ~13: damped steps
#: until the error is below the distance to the singularity, then quadratic).
MAX_NEWTON_STEPS = 24

#: A least-squares branch of the ideal model is searched on the true model only when it misses
#: the pose by at most this many deviations (the models' FK differ by a few deviations × reach).
REACH_GAP_FACTOR = 20.0

#: A refined branch that moved farther than this (radians, any joint) from the ideal model's
#: sends its pose to the general solver (when there is one): there the two models' solution
#: structures part, near singularities.
FALLBACK_MOVE = 0.1

#: Slots of a refined arm's result when the general solver backs it: the family's branches
#: first (their closed-form layout), the true model's further solutions after them.
GENERAL_SLOTS = 16

#: Poses per part of a large batch on the general-backed refined path: each part is solved,
#: refined and widened into the preallocated 16-slot result in turn, so that a batch needs
#: about its result's memory (measured: 1.89x of it at 1e6 poses in one piece).
CHUNK_POSES = 65_536

#: Fixed-point steps of the compensation pass (each one solves the ideal model again): linear
#: convergence at a rate of about the deviation, then Newton finishes.
COMPENSATION_STEPS = 4

# Steps (radians) along the near-null direction tried when a branch does not converge on its
# own or lands on another branch's solution.
# Near a fold (a stretched elbow, the wrist centre near axis 1) the true model's two solutions
# split by about √deviation around the ideal one, hence the small steps; the large ones reach
# the far side of a near-singular wrist.
_RETRY_STEPS = (0.03, -0.03, 0.1, -0.1, 0.3, -0.3, 0.5 * math.pi, -0.5 * math.pi, math.pi)

# Two refined branches closer than this (radians, every joint, after wrapping) are one solution.
_SAME_SOLUTION = 1e-9


@njit(cache=True, nogil=True, error_model="numpy")
def _wrap(angle):
    """angle in (−π, π]."""
    turns = (angle + math.pi) / (2.0 * math.pi)
    shifted = (angle + math.pi) - 2.0 * math.pi * math.floor(turns)  # in [0, 2π)
    if shifted <= 0.0:
        shifted += 2.0 * math.pi
    return shifted - math.pi


@njit(cache=True, nogil=True, error_model="numpy")
def _same(a, b):
    for j in range(6):  # noqa: SIM110 (numba compiles no generator expressions)
        if abs(_wrap(a[j] - b[j])) > _SAME_SOLUTION:
            return False
    return True


@njit(cache=True, nogil=True, error_model="numpy")
def _converged(pos_err, rot_err):
    return pos_err <= FK_CHECK_RTOL and rot_err <= FK_CHECK_RTOL


@njit(cache=True, nogil=True, error_model="numpy")
def _is_new(q, flags, k, every):
    """q[k] differs from every accepted (exact) branch: those before slot k while the branches
    are refined in order, every other one (``every``) once they all are."""
    for i in range(q.shape[0] if every else k):
        if i == k:
            continue
        exact = flags[VALID, i] and not (flags[LEAST_SQUARES, i] or flags[UNCONVERGED, i])
        if exact and _same(q[i], q[k]):
            return False
    return True


@njit(cache=True, nogil=True, error_model="numpy")
def _null_direction(C, q, J, A, out):
    """The unit joint direction the Jacobian at q (position rows / length scale) is least
    sensitive to: where a nearly singular branch's true solutions lie."""
    fk_and_jacobian(C, q, J)
    L = C[CHAIN_SIZE - 1]
    for r in range(3):
        for c in range(6):
            J[r, c] /= L
    least_sensitive_direction(J, A, np.empty((6, 6)), out)


@njit(cache=True, nogil=True, error_model="numpy")
def _search(C, R_T, p_T, q, flags, k, origin, J, A, e, dq, direction, every):
    """Look for a new solution into slot k from points along the near-null direction at
    ``origin``; True when one was found (q[k] holds it). ``every``: as in :func:`_is_new`."""
    _null_direction(C, origin, J, A, direction)
    for t in _RETRY_STEPS:
        for j in range(6):
            q[k, j] = origin[j] + t * direction[j]
        pos_err, rot_err = newton(C, R_T, p_T, q[k], MAX_NEWTON_STEPS, J, A, e, dq)
        if _converged(pos_err, rot_err) and _is_new(q, flags, k, every):
            return True
    return False


@njit(cache=True, nogil=True, error_model="numpy")
def _near_miss(C, R_T, p_T, q, reach_gap):
    """The ideal model's closest configuration q misses the target by at most ``reach_gap``
    on the true model (position / length scale, rotation): the true model may reach it."""
    R, p = fk_tuple(C, q)
    pos_err, rot_err = pose_residual(C, R_T, p_T, R, p)
    return pos_err <= reach_gap and rot_err <= reach_gap


@njit(cache=True, nogil=True, error_model="numpy")
def _refine_pose(C, reach_gap, T, q, flags, met, J, A, e, dq, starts, direction):
    """Refine every branch of one pose on the true model: q (K, 6), flags (4, K) in place;
    starts (K, 6) is workspace. A branch that did not converge, or converged onto an earlier
    one (``met[k]`` set), is left at the ideal model's joints, flagged unconverged: the
    compensation pass (:meth:`RefinedSolver._compensate`) takes it from there."""
    status, R_T, p_T, _ = read_target(T, C[CHAIN_SIZE - 1])
    if status != OK:
        return
    K = q.shape[0]
    was_least_squares = np.zeros(K, dtype=np.bool_)
    for k in range(K):
        if flags[VALID, k] and flags[LEAST_SQUARES, k]:
            # Out of the ideal model's reach by more than the models differ: out of the true
            # model's too; keep the ideal model's closest configuration, not worth a search.
            was_least_squares[k] = _near_miss(C, R_T, p_T, q[k], reach_gap)
        for j in range(6):
            starts[k, j] = q[k, j]
    for k in range(K):
        if not flags[VALID, k] or (flags[LEAST_SQUARES, k] and not was_least_squares[k]):
            continue
        pos_err, rot_err = newton(C, R_T, p_T, q[k], MAX_NEWTON_STEPS, J, A, e, dq)
        converged = _converged(pos_err, rot_err)
        found = converged and _is_new(q, flags, k, False)
        if not found:  # a nearly singular branch: its true solutions lie along the null direction
            found = _search(C, R_T, p_T, q, flags, k, starts[k], J, A, e, dq, direction, False)
        if found:
            flags[LEAST_SQUARES, k] = False
            flags[UNCONVERGED, k] = False
        elif flags[LEAST_SQUARES, k]:  # out of reach of the true model too: the ideal answer
            for j in range(6):
                q[k, j] = starts[k, j]
        else:
            met[k] = converged
            flags[UNCONVERGED, k] = True
            for j in range(6):
                q[k, j] = starts[k, j]
    # Where the ideal model was out of reach (a stretched elbow, say), the true model may reach
    # the pose twice close by: look for a second solution into the free slots.
    for source in range(K):
        if not was_least_squares[source]:
            continue
        for k in range(K):
            if flags[VALID, k]:
                continue
            if _search(C, R_T, p_T, q, flags, k, starts[source], J, A, e, dq, direction, True):
                flags[VALID, k] = True
                flags[LEAST_SQUARES, k] = False
                flags[SINGULAR, k] = False
                flags[UNCONVERGED, k] = False
            else:
                for j in range(6):
                    q[k, j] = np.nan
            break
    for k in range(K):
        for j in range(6):
            q[k, j] = _wrap(q[k, j])


@njit(cache=True, nogil=True, error_model="numpy")
def _drop(q, flags, k):
    for f in range(flags.shape[0]):
        flags[f, k] = False
    for j in range(6):
        q[k, j] = np.nan


@njit(cache=True, nogil=True, error_model="numpy")
def _polish(C, T, q, flags, met, poses, slots, candidates):
    """Newton from each compensated candidate (serially: candidates of one pose are checked
    against each other); a converged new solution replaces its slot, exact. What is left: a
    branch that only met others is dropped, the rest stay unconverged."""
    J = np.empty((6, 6))
    A = np.empty((6, 7))
    e = np.empty(6)
    dq = np.empty(6)
    for c in range(poses.shape[0]):
        m, k = poses[c], slots[c]
        status, R_T, p_T, _ = read_target(T[m], C[CHAIN_SIZE - 1])
        if status != OK:
            continue
        trial = candidates[c].copy()
        pos_err, rot_err = newton(C, R_T, p_T, trial, MAX_NEWTON_STEPS, J, A, e, dq)
        if _converged(pos_err, rot_err):
            saved = q[m, k].copy()
            for j in range(6):
                q[m, k, j] = _wrap(trial[j])
            if _is_new(q[m], flags[:, m], k, True):
                flags[UNCONVERGED, m, k] = False
                continue
            for j in range(6):
                q[m, k, j] = saved[j]
        if met[m, k]:
            _drop(q[m], flags[:, m], k)


@njit(cache=True, nogil=True, error_model="numpy")
def _widen_pose(q, q_ideal, flags, met, far_move, q_out, flags_out):
    """One pose of :func:`_widen`: q, q_ideal (K, 6), flags (4, K), met (K), into q_out
    (K_out, 6), flags_out (4, K_out). Returns whether the pose is in doubt."""
    K = q.shape[0]
    F = flags.shape[0]
    bad = False
    any_exact = False
    for k in range(K):
        for j in range(6):
            q_out[k, j] = q[k, j]
            if abs(_wrap(q[k, j] - q_ideal[k, j])) > far_move:  # NaN: False
                bad = True
        for f in range(F):
            flags_out[f, k] = flags[f, k]
        if flags[UNCONVERGED, k] or met[k]:
            bad = True
        elif flags[VALID, k] and not flags[LEAST_SQUARES, k]:
            any_exact = True
    for k in range(K, q_out.shape[0]):
        for j in range(6):
            q_out[k, j] = np.nan
        for f in range(F):
            flags_out[f, k] = False
    return bad or not any_exact


@njit(cache=True, nogil=True, error_model="numpy")
def _widen(q, q_ideal, flags, met, far_move, q_out, flags_out, doubtful):
    """Copy the family's K slots into the first K of the wide result (the rest NaN, flags
    False) and mark each pose in doubt: a branch unconverged, lost (met another) or moved
    farther than ``far_move`` from the ideal model's, or no exact solution. One pass, so that
    a calibrated arm's one-pose call pays a microsecond for it, not numpy's overheads."""
    for m in range(q.shape[0]):
        doubtful[m] = _widen_pose(
            q[m], q_ideal[m], flags[:, m], met[m], far_move, q_out[m], flags_out[:, m]
        )


@njit(cache=True, nogil=True, parallel=True, error_model="numpy")
def _refine_many(C, reach_gap, T, q, flags, met):
    """Poses T (n, 4, 4), branches q (n, K, 6), flags (4, n, K) and met (n, K), in parallel."""
    for m in prange(T.shape[0]):
        _refine_one(C, reach_gap, T[m], q[m], flags[:, m], met[m])


@njit(cache=True, nogil=True, error_model="numpy")
def _refine_serial(C, reach_gap, T, q, flags, met):
    """:func:`_refine_many` on the calling thread (small batches)."""
    for m in range(T.shape[0]):
        _refine_one(C, reach_gap, T[m], q[m], flags[:, m], met[m])


@njit(cache=True, nogil=True, error_model="numpy")
def _refine_and_widen(C, reach_gap, far_move, T, q, q_ideal, flags, met, q_out, flags_out):
    """One pose in one compiled call (a calibrated arm's one-pose path): keep the ideal
    model's branches q (K, 6) in q_ideal, refine q and flags (4, K) in place, then, unless a
    branch is left unconverged, widen into q_out (K_out, 6), flags_out (4, K_out).

    Returns 1 when a branch is unconverged (the caller compensates and widens), 2 when the
    widened pose is in doubt (the caller asks the general solver), 0 when q_out, flags_out are
    the answer."""
    q_ideal[:] = q
    _refine_one(C, reach_gap, T, q, flags, met)
    for k in range(q.shape[0]):
        if flags[UNCONVERGED, k]:
            return 1
    return 2 if _widen_pose(q, q_ideal, flags, met, far_move, q_out, flags_out) else 0


@njit(cache=True, nogil=True, error_model="numpy")
def _refine_one(C, reach_gap, T, q, flags, met):
    """One pose, with its own workspaces (also the path of a single pose: no thread launch)."""
    J = np.empty((6, 6))
    A = np.empty((6, 7))
    e = np.empty(6)
    dq = np.empty(6)
    starts = np.empty(q.shape)
    direction = np.empty(6)
    _refine_pose(C, reach_gap, T, q, flags, met, J, A, e, dq, starts, direction)


class RefinedSolver:
    """A family's closed form on the ideal model, refined on the robot's true model.

    Parameters
    ----------
    robot : Robot
        The true (calibrated) arm.
    ideal_solver : Solver
        The closed-form solver of its :func:`~screwik.families.ideal_model`.
    deviation : float
        How far the robot is from that model (:attr:`~screwik.families.Classification.deviation`):
        a least-squares branch that misses the pose by more than ``REACH_GAP_FACTOR`` times
        this is out of the true model's reach too, and is not searched.
    """

    def __init__(
        self,
        robot: Robot,
        ideal_robot: Robot,
        ideal_solver: Solver,
        deviation: float,
        fallback: Callable[[], Solver] | None = None,
    ) -> None:
        self.robot = robot
        self.ideal_robot = ideal_robot
        self.inner = ideal_solver
        # With a general solver to fall back on, the true model's solutions beyond the family's
        # branches (near a singularity a calibrated arm can have 10) get slots of their own.
        self._family_slots = ideal_solver.n_solutions
        self.n_solutions = self._family_slots if fallback is None else GENERAL_SLOTS
        self._chain = pack_chain(robot)
        self._reach_gap = REACH_GAP_FACTOR * deviation
        self._make_fallback = fallback
        self._fallback: Solver | None = None

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All solutions of T (..., 4, 4) on the true model (see the module docstring)."""
        T_arr = as_pose_array(T)
        batch = T_arr.shape[:-2]
        n = math.prod(batch)
        if self._make_fallback is None or n <= CHUNK_POSES:
            return self._solve_part(T_arr, seed)
        # A large batch chunk by chunk into the preallocated 16-slot result: the family's
        # 8-slot arrays and their copy then exist for one chunk at a time, not for the batch.
        if T_arr.shape[-2:] != (4, 4):
            raise ValueError(f"T must have shape (..., 4, 4), got {T_arr.shape}")
        T_flat = T_arr.reshape(-1, 4, 4)
        seeds = None
        if seed is not None:
            seeds = np.broadcast_to(check_seed(seed, batch), (*batch, 6)).reshape(-1, 6)
        q = np.empty((n, self.n_solutions, 6))
        flags = np.empty((N_FLAGS, n, self.n_solutions), dtype=np.bool_)
        error = np.empty(n)
        for start in range(0, n, CHUNK_POSES):
            stop = min(start + CHUNK_POSES, n)
            try:
                part = self._solve_part(
                    T_flat[start:stop], None if seeds is None else seeds[start:stop]
                )
            except ValueError as exc:  # name the pose by its index in the whole batch
                raise _in_batch(exc, start, batch) from None
            q[start:stop] = part.q
            flags[:, start:stop] = part._flags
            error[start:stop] = part.input_rotation_error
        K = self.n_solutions
        return IKSolutions._from_kernel(
            q.reshape(*batch, K, 6), flags.reshape(N_FLAGS, *batch, K), error.reshape(batch)
        )

    def _solve_part(self, T_arr: NDArray[np.float64], seed: ArrayLike | None) -> IKSolutions:
        """:meth:`solve` on one part of a batch (or all of it), T_arr C-contiguous float64."""
        if T_arr.shape == (4, 4) and self._make_fallback is not None:
            return self._solve_one(T_arr, seed)
        sols = self.inner.solve(T_arr, seed)  # checks T and the seed
        K = self._family_slots
        batch = sols.q.shape[:-2]
        T_flat = T_arr.reshape(-1, 4, 4)
        # The inner solver's result is this call's own: refine it in place.
        q = np.ascontiguousarray(sols.q).reshape(-1, K, 6)
        q_ideal = q.copy() if self._make_fallback is not None else q
        flags = np.ascontiguousarray(sols._flags).reshape(sols._flags.shape[0], -1, K)
        met = np.zeros(q.shape[:2], dtype=np.bool_)
        if q.shape[0] == 1:
            _refine_one(self._chain, self._reach_gap, T_flat[0], q[0], flags[:, 0], met[0])
        elif q.shape[0] >= PARALLEL_MIN:
            launch(_refine_many, self._chain, self._reach_gap, T_flat, q, flags, met)
        else:
            _refine_serial(self._chain, self._reach_gap, T_flat, q, flags, met)
        self._compensate(T_flat, q, flags, met)
        if self._make_fallback is not None:
            q, flags = self._fall_back(T_flat, q, flags, met, q_ideal)
        K = self.n_solutions
        return IKSolutions._from_kernel(
            q.reshape(*batch, K, 6),
            flags.reshape(flags.shape[0], *batch, K),
            sols.input_rotation_error,
        )

    def _solve_one(self, T: NDArray[np.float64], seed: ArrayLike | None) -> IKSolutions:
        """One pose: refined and widened in one compiled call; :meth:`_compensate` and
        :meth:`_fall_back` only when it reports a branch unconverged or the pose in doubt (the
        batch path's numpy steps cost ~10 µs, more than the refinement itself)."""
        sols = self.inner.solve(T, seed)  # checks T and the seed
        K = self._family_slots
        q = np.ascontiguousarray(sols.q)  # a fresh (K, 6): refined in place
        flags = np.ascontiguousarray(sols._flags)
        q_ideal = np.empty_like(q)
        met = np.zeros(K, dtype=np.bool_)
        q_out = np.empty((self.n_solutions, 6))
        flags_out = np.empty((flags.shape[0], self.n_solutions), dtype=np.bool_)
        status = _refine_and_widen(
            self._chain, self._reach_gap, FALLBACK_MOVE, T, q, q_ideal, flags, met, q_out,
            flags_out,
        )  # fmt: skip
        if status != 0:
            T_flat, met_flat = T.reshape(1, 4, 4), met.reshape(1, K)
            q_flat, flags_flat = q.reshape(1, K, 6), flags.reshape(flags.shape[0], 1, K)
            if status == 1:
                self._compensate(T_flat, q_flat, flags_flat, met_flat)
            wide_q, wide_flags = self._fall_back(
                T_flat, q_flat, flags_flat, met_flat, q_ideal.reshape(1, K, 6)
            )
            q_out, flags_out = wide_q[0], wide_flags[:, 0]
        return IKSolutions._from_kernel(q_out, flags_out, sols._deviation)

    def _fall_back(
        self,
        T: NDArray[np.float64],
        q: NDArray[np.float64],
        flags: NDArray[np.bool_],
        met: NDArray[np.bool_],
        q_ideal: NDArray[np.float64],
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """Widen the family's slots to ``GENERAL_SLOTS`` and settle the doubtful poses with the
        general 6R solver on the true model, which finds every solution.

        Doubtful: a branch left unconverged, lost (it met another), or moved farther than
        ``FALLBACK_MOVE`` from the ideal model's (near a singularity, where the true model's
        solutions need not follow the ideal model's branches), or no exact solution at all
        (the true model may reach what the ideal one misses). The general solver's exact
        solutions that no slot holds take the free ones (unconverged, then empty, the extra
        slots last); the unconverged branches it does not confirm are dropped, as not
        solutions of the true model. Rare: of 5,000 uniform poses of an arm off by t
        everywhere (benchmarks/calibrated.md), 354-539 are in doubt at t = 1e-3, 42-154 at
        1e-4, 1-18 at 1e-6."""
        n = q.shape[0]
        q_out = np.empty((n, self.n_solutions, 6))
        flags_out = np.empty((flags.shape[0], n, self.n_solutions), dtype=np.bool_)
        doubtful = np.empty(n, dtype=np.bool_)
        _widen(q, q_ideal, flags, met, FALLBACK_MOVE, q_out, flags_out, doubtful)
        poses = np.flatnonzero(doubtful)
        if poses.size == 0:
            return q_out, flags_out
        assert self._make_fallback is not None  # the caller checks
        if self._fallback is None:
            self._fallback = self._make_fallback()
        general = self._fallback.solve(T[poses])
        for row, m in enumerate(poses):
            found = general.q[row][general.exact[row]]
            if found.shape[0] == 0:
                continue  # the general solver has nothing better: keep what the refinement had
            slot_flags = flags_out[:, m]
            is_exact = slot_flags[VALID] & ~slot_flags[LEAST_SQUARES] & ~slot_flags[UNCONVERGED]
            free = [int(k) for k in np.flatnonzero(slot_flags[UNCONVERGED])]
            free += [int(k) for k in np.flatnonzero(~slot_flags[VALID])]
            for solution in found:
                known = q_out[m][is_exact]
                gap = np.abs(np.remainder(known - solution + np.pi, 2.0 * np.pi) - np.pi)
                if known.shape[0] and np.any(gap.max(axis=-1) <= 10.0 * _SAME_SOLUTION):
                    continue
                if not free:
                    break  # more solutions than slots: the rest are not returned
                k = free.pop(0)
                q_out[m, k] = solution
                slot_flags[:, k] = False
                slot_flags[VALID, k] = True
                is_exact[k] = True
            for k in free:  # unconverged branches the complete solver does not confirm
                if slot_flags[UNCONVERGED, k]:
                    q_out[m, k] = np.nan
                    slot_flags[:, k] = False
        return q_out, flags_out

    def _compensate(
        self,
        T: NDArray[np.float64],
        q: NDArray[np.float64],
        flags: NDArray[np.bool_],
        met: NDArray[np.bool_],
    ) -> None:
        """Branches Newton could not take from the ideal model to the truth (far from it near a
        singularity: the wrist centre close to axis 1, say): solve the ideal model again for
        the target corrected by the two models' difference at the current joints,

            q ← IK_ideal(T_ideal(q) · T_true(q)⁻¹ · T) (the same slot),

        a fixed point exactly where T_true(q) = T, which keeps the closed form's own branch
        structure; then Newton. Rare: vectorised over the branches concerned."""
        if not flags[UNCONVERGED].any():
            return
        poses, slots = np.nonzero(flags[UNCONVERGED])
        candidates = q[poses, slots].copy()
        target = T[poses]
        rows = np.arange(poses.size)
        for _ in range(COMPENSATION_STEPS):
            correction = self.ideal_robot.fk(candidates) @ inverse_poses(self.robot.fk(candidates))
            trial = self.inner.solve(correction @ target, seed=candidates).q[rows, slots]
            ok = np.all(np.isfinite(trial), axis=-1)
            candidates[ok] = trial[ok]
        _polish(self._chain, T, q, flags, met, poses, slots, candidates)


_INDEX_MESSAGE = re.compile(r"^T at index \((\d+),\) (.*)$", re.DOTALL)


def _in_batch(exc: ValueError, start: int, batch: tuple[int, ...]) -> ValueError:
    """The solvers' "T at index (i,) ..." for pose i of a part starting at ``start``, as the
    index of that pose in the whole batch."""
    match = _INDEX_MESSAGE.match(str(exc))
    if match is None:
        return exc
    flat = start + int(match.group(1))
    where = tuple(int(i) for i in np.unravel_index(flat, batch))
    return ValueError(f"T at index {where} {match.group(2)}")
