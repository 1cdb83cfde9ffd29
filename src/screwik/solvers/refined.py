"""Calibrated arms: solve the ideal model in closed form, then refine every branch on the truth.

A real arm is measured, not drawn: its axes are off ideal by micro- to milliradians and its
offsets by micrometres to a millimetre, so it is only *nearly* in its family
(:func:`screwik.families.classify`). Its closed form does not apply as it is — applied anyway it
would be wrong by about the deviation times the reach, unflagged. Instead:

1. the family's closed form solves the pose on :func:`screwik.families.ideal_model` (the
   nearest ideal arm), giving every branch within about the deviation of the true one;
2. every branch is refined on the robot's **true** model by damped Newton on its POE
   forward kinematics (``newton`` of ``src/screwik/_core/chain.h``, quadratic: 3–4 steps
   from 1e-3);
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
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._chain import CHAIN_SIZE, pack_chain
from .._onepose import polish as _polish
from .._onepose import refine_and_widen as _refine_and_widen
from .._onepose import refine_many as _refine_many
from .._onepose import widen as _widen
from .._parallel import batch_threads
from .._target import PoseError
from ..solutions import LEAST_SQUARES, N_FLAGS, UNCONVERGED, VALID, IKSolutions
from ._base import Solver, as_pose_array, check_seed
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

# Newton's stall rule: steps in a row that fail to halve the residual before it gives up while
# the residual is still large (src/screwik/_core/chain.h: newton).
_PATIENCE = 3

# Layout of the parameter vector of the compiled refinement (src/screwik/_core/refined.c reads
# it through layout.h, REFINED_*, which setup.py writes from this tuple's source: sizes are
# integers or _chain.py's constants): the true model's packed chain, then the settings above;
# the retry steps last (their count is what follows their offset).
_FIELDS = (
    ("chain", CHAIN_SIZE),
    ("reach_gap", 1),
    ("far_move", 1),
    ("newton_steps", 1),
    ("patience", 1),
    ("same_solution", 1),
    ("retry_steps", 9),
)


def _pack(robot: Robot, reach_gap: float) -> NDArray[np.float64]:
    """The parameter vector of :data:`_FIELDS` for ``robot`` (read-only)."""
    values = {
        "chain": pack_chain(robot),
        "reach_gap": reach_gap,
        "far_move": FALLBACK_MOVE,
        "newton_steps": MAX_NEWTON_STEPS,
        "patience": _PATIENCE,
        "same_solution": _SAME_SOLUTION,
        "retry_steps": _RETRY_STEPS,
    }
    out = np.concatenate(
        [np.asarray(values[name], dtype=np.float64).reshape(size) for name, size in _FIELDS]
    )
    out.setflags(write=False)
    return out


class RefinedSolver:
    """A family's closed form on the ideal model, refined on the robot's true model.

    Parameters
    ----------
    robot : Robot
        The true (calibrated) arm.
    ideal_solver : Solver
        The closed-form solver of its :func:`~screwik.families.ideal_model`.
    family_distance : float
        How far the robot is from that model
        (:attr:`~screwik.families.Classification.family_distance`):
        a least-squares branch that misses the pose by more than ``REACH_GAP_FACTOR`` times
        this is out of the true model's reach too, and is not searched.
    fallback : callable
        Builds the general solver of the true model (called on the first pose in doubt).
    """

    def __init__(
        self,
        robot: Robot,
        ideal_robot: Robot,
        ideal_solver: Solver,
        family_distance: float,
        fallback: Callable[[], Solver],
    ) -> None:
        self.robot = robot
        self.ideal_robot = ideal_robot
        self.inner = ideal_solver
        # The true model's solutions beyond the family's branches (near a singularity a
        # calibrated arm can have 10), found by the general solver, get slots of their own.
        self._family_slots = ideal_solver.n_solutions
        self.n_solutions = GENERAL_SLOTS
        self._params = _pack(robot, REACH_GAP_FACTOR * family_distance)
        self._make_fallback = fallback
        self._fallback: Solver | None = None

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All solutions of T (..., 4, 4) on the true model (see the module docstring)."""
        T_arr = as_pose_array(T)
        batch = T_arr.shape[:-2]
        n = math.prod(batch)
        if n <= CHUNK_POSES:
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
            except PoseError as exc:  # name the pose by its index in the whole batch
                flat = start + exc.index[0]
                raise PoseError(np.unravel_index(flat, batch), exc.status) from None
            q[start:stop] = part.q
            flags[:, start:stop] = part.flags
            error[start:stop] = part.input_rotation_error
        K = self.n_solutions
        return IKSolutions._from_kernel(
            q.reshape(*batch, K, 6), flags.reshape(N_FLAGS, *batch, K), error.reshape(batch)
        )

    def _solve_part(self, T_arr: NDArray[np.float64], seed: ArrayLike | None) -> IKSolutions:
        """:meth:`solve` on one part of a batch (or all of it), T_arr C-contiguous float64."""
        if T_arr.shape == (4, 4):
            return self._solve_one(T_arr, seed)
        sols = self.inner.solve(T_arr, seed)  # checks T and the seed
        K = self._family_slots
        batch = sols.q.shape[:-2]
        T_flat = T_arr.reshape(-1, 4, 4)
        # The inner solver's result is this call's own: refine it in place.
        q = np.ascontiguousarray(sols.q).reshape(-1, K, 6)
        q_ideal = q.copy()
        flags = np.ascontiguousarray(sols.flags).reshape(sols.flags.shape[0], -1, K)
        met = np.zeros(q.shape[:2], dtype=np.bool_)
        _refine_many(self._params, T_flat, q, flags, met, batch_threads(q.shape[0]))
        self._compensate(T_flat, q, flags, met)
        q, flags = self._fall_back(T_flat, q, flags, met, q_ideal)
        K = self.n_solutions
        return sols._with_solutions(
            q.reshape(*batch, K, 6), flags.reshape(flags.shape[0], *batch, K)
        )

    def _solve_one(self, T: NDArray[np.float64], seed: ArrayLike | None) -> IKSolutions:
        """One pose: refined and widened in one compiled call; :meth:`_compensate` and
        :meth:`_fall_back` only when it reports a branch unconverged or the pose in doubt (the
        batch path's numpy steps cost ~10 µs, more than the refinement itself)."""
        sols = self.inner.solve(T, seed)  # checks T and the seed
        K = self._family_slots
        q = np.ascontiguousarray(sols.q)  # a fresh (K, 6): refined in place
        flags = np.ascontiguousarray(sols.flags)
        q_ideal = np.empty_like(q)
        met = np.zeros(K, dtype=np.bool_)
        q_out = np.empty((self.n_solutions, 6))
        flags_out = np.empty((flags.shape[0], self.n_solutions), dtype=np.bool_)
        status = _refine_and_widen(self._params, T, q, q_ideal, flags, met, q_out, flags_out)
        if status != 0:
            T_flat, met_flat = T.reshape(1, 4, 4), met.reshape(1, K)
            q_flat, flags_flat = q.reshape(1, K, 6), flags.reshape(flags.shape[0], 1, K)
            if status == 1:
                self._compensate(T_flat, q_flat, flags_flat, met_flat)
            wide_q, wide_flags = self._fall_back(
                T_flat, q_flat, flags_flat, met_flat, q_ideal.reshape(1, K, 6)
            )
            q_out, flags_out = wide_q[0], wide_flags[:, 0]
        return sols._with_solutions(q_out, flags_out)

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
        _widen(self._params, q, q_ideal, flags, met, q_out, flags_out, doubtful)
        poses = np.flatnonzero(doubtful)
        if poses.size == 0:
            return q_out, flags_out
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
        # np.nonzero's index arrays are strided views of one array: the C call takes them dense
        poses, slots = np.ascontiguousarray(poses), np.ascontiguousarray(slots)
        _polish(self._params, T, q, flags, met, poses, slots, candidates)
