"""Solving an arm from the tool to the base: the reversed chain.

An arm whose first three axes meet (a "spherical shoulder") is, read backwards, an arm with a
spherical wrist; three parallel axes 3, 4, 5 are, backwards, axes 2, 3, 4. Reading backwards is
exact in POE form. With T(θ) = e1(θ1) ⋯ e6(θ6) M,

    T(θ)⁻¹ = M⁻¹ e6(−θ6) ⋯ e1(−θ1) = [M⁻¹ e6(−θ6) M] ⋯ [M⁻¹ e1(−θ1) M] M⁻¹,

and M⁻¹ exp(ξ̂ θ) M is the same joint seen from the tool frame at zero joints
(Murray, Li and Sastry, §2.4: the adjoint Ad_{M⁻¹} moves the axis line (ω, p) to
(R_Mᵀ ω, R_Mᵀ (p − p_M))). Turning about −ω by θ is turning about ω by −θ, so the **reversed
robot** has joint j = original joint 7 − j with axis −R_Mᵀ ω_{7−j} through R_Mᵀ (p_{7−j} − p_M),
the same angle θ_{7−j}, and home pose M⁻¹: its FK at (θ6, ..., θ1) is T(θ)⁻¹.

A rounded target is made exact before it is inverted (:func:`inverse_targets`): the inverse of
[R̃, p] with R̃ a rounded rotation is [R̃ᵀ, −R̃ᵀ p], and solving the nearest rotation R of R̃ᵀ
there would put the tool at R R̃ᵀ p ≠ p, off by the rounding times |p|.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._onepose import inverse_targets as _inverse_targets
from .._target import PoseError
from ..solutions import IKSolutions
from ._base import Solver, as_pose_array

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["ReversedSolver", "inverse_poses", "inverse_targets", "reversed_robot"]


def reversed_robot(robot: Robot) -> Robot:
    """The arm read from the tool to the base (module docstring): joints in reverse order."""
    R_M, p_M = robot.home[:3, :3], robot.home[:3, 3]
    axes = -(robot.axes[::-1] @ R_M)  # rows: −R_Mᵀ ω
    points = (robot.points[::-1] - p_M) @ R_M  # rows: R_Mᵀ (p − p_M)
    home = np.eye(4)
    home[:3, :3] = R_M.T
    home[:3, 3] = -R_M.T @ p_M
    limits = None if robot.joint_limits is None else robot.joint_limits[::-1]
    name = None if robot.name is None else f"{robot.name} (reversed)"
    return dataclasses.replace(
        robot, axes=axes, points=points, home=home, joint_limits=limits, name=name
    )


def inverse_poses(T: np.ndarray) -> np.ndarray:
    """[R, p]⁻¹ = [Rᵀ, −Rᵀ p] over (..., 4, 4); the bottom row is kept as given, so that the
    solver's input check still sees it."""
    out = np.empty_like(T)
    R_t = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = R_t
    out[..., :3, 3] = -(R_t @ T[..., :3, 3, None])[..., 0]
    out[..., 3, :] = T[..., 3, :]
    return out


def inverse_targets(
    T: NDArray[np.float64], length_scale: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The inverses (..., 4, 4) of the targets T (..., 4, 4) as solved, their rotation blocks
    replaced by the nearest rotations first, and the input rotation errors (...).

    Raises
    ------
    PoseError
        Where a target is not accepted by ``read_target`` (:mod:`screwik._target`), with its
        index in the batch.
    """
    flat = np.ascontiguousarray(T.reshape(-1, 4, 4), dtype=np.float64)
    out = np.empty_like(flat)
    rotation_error = np.empty(flat.shape[0])
    status = np.empty(flat.shape[0], dtype=np.int8)
    _inverse_targets(flat, float(length_scale), out, rotation_error, status)
    bad = np.flatnonzero(status)
    if bad.size:
        raise PoseError(np.unravel_index(bad[0], T.shape[:-2]), int(status[bad[0]]))
    return out.reshape(T.shape), rotation_error.reshape(T.shape[:-2])


def _reversed_joints(seed: ArrayLike) -> ArrayLike:
    """The seed's joints in reverse order (left as given when it has no joint axis: the inner
    solver's seed check then names the problem)."""
    arr = np.asarray(seed)
    return arr[..., ::-1] if arr.ndim >= 1 else seed


class ReversedSolver:
    """Solve a robot through the solver of its reversed chain.

    Parameters
    ----------
    robot : Robot
        The arm, in its own numbering.
    make_solver : callable
        Builds the solver of :func:`reversed_robot` ``(robot)`` (e.g. a family's solver class).
    """

    def __init__(self, robot: Robot, make_solver: Callable[[Robot], Solver]) -> None:
        self.inner = make_solver(reversed_robot(robot))
        self.n_solutions = self.inner.n_solutions
        self._length_scale = float(robot.length_scale)

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All solutions of T (..., 4, 4): the reversed chain's, joints put back in order."""
        T_arr = as_pose_array(T)
        if T_arr.shape == (4, 4):  # one pose: no batch bookkeeping
            T_one = np.empty((1, 4, 4))
            rotation_error = np.empty(1)
            status = np.empty(1, dtype=np.int8)
            _inverse_targets(
                T_arr.reshape(1, 4, 4), self._length_scale, T_one, rotation_error, status
            )
            if status[0]:
                raise PoseError((), int(status[0]))
            error = float(rotation_error[0])
            sols = self.inner.solve(T_one[0], None if seed is None else _reversed_joints(seed))
            return IKSolutions._from_kernel(sols.q[:, ::-1].copy(), sols.flags, error)
        if T_arr.ndim < 2 or T_arr.shape[-2:] != (4, 4):
            raise ValueError(f"T must have shape (..., 4, 4), got {T_arr.shape}")
        T_inverse, rotation_error = inverse_targets(T_arr, self._length_scale)
        seed_reversed = None if seed is None else _reversed_joints(seed)
        sols = self.inner.solve(T_inverse, seed_reversed)
        q = np.ascontiguousarray(sols.q[..., ::-1])
        return IKSolutions._from_kernel(q, sols.flags, rotation_error)
