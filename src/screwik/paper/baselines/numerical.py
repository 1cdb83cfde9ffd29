"""A numerical baseline: damped least squares (Levenberg–Marquardt) on the POE forward kinematics.

What most users run when they have no closed form: start from a seed and iterate
q ← q + (JᵀJ + λ I)⁻¹ Jᵀ e on the pose error, here in plain NumPy with screwik's own POE model:

* the error is the spatial twist e = log(T_target · T(q)⁻¹), ordered [v, ω]
  (:func:`screwik.lie.log_se3`), the motion that carries the current tool pose onto the target;
* J is the space Jacobian (:meth:`screwik.Robot.jacobian`), which maps q̇ to that same twist, so
  λ → 0 is Newton's method on SE(3);
* lengths are divided by the robot's ``length_scale`` so that metres and radians weigh alike;
* λ adapts as in Levenberg–Marquardt (Nocedal and Wright, *Numerical Optimization*, §10.3): a
  step that lowers the error is taken and λ shrinks tenfold, one that does not is refused and λ
  grows tenfold;
* it stops when the position error / length_scale and the rotation error are both below
  :data:`~screwik.tolerances.NUMERIC_STOP_RTOL`, or after ``max_iterations``; the answer is
  flagged ``unconverged`` when its error exceeds :data:`~screwik.tolerances.FK_CHECK_RTOL`.

It returns one solution per pose (K = 1): the one its seed leads to, which need not be the
branch nearest the seed. No joint limits, no restarts: a baseline, not a product.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ... import lie
from ...solutions import IKSolutions
from ...tolerances import FK_CHECK_RTOL, NUMERIC_STOP_RTOL
from ._solutions import Branch, solve_poses

if TYPE_CHECKING:
    from ...robot import Robot

__all__ = ["NumericalIK"]

FloatArray = NDArray[np.float64]

#: λ never shrinks below this: Newton's step with a whisper of damping (JᵀJ stays invertible).
_SMALLEST_DAMPING = 1e-12


class NumericalIK:
    """Levenberg–Marquardt IK from a seed (module docstring).

    Parameters
    ----------
    robot : screwik.Robot
        Any 6R arm (no family needed).
    max_iterations : int
        Most iterations (accepted or refused steps) per pose.
    damping : float
        The initial λ (dimensionless; the error is scaled by ``length_scale``).
    """

    name = "LM"
    n_solutions = 1

    def __init__(self, robot: Robot, max_iterations: int = 100, damping: float = 1e-3) -> None:
        if not (isinstance(max_iterations, int) and max_iterations >= 1):
            raise ValueError(f"max_iterations must be a positive int, got {max_iterations!r}")
        if not (np.isfinite(damping) and damping > 0.0):
            raise ValueError(f"damping must be a positive finite number, got {damping!r}")
        self.robot = robot
        self.max_iterations = max_iterations
        self.damping = float(damping)
        self._weights = np.array([1.0 / robot.length_scale] * 3 + [1.0] * 3)

    def fk(self, q: ArrayLike) -> FloatArray:
        """Forward kinematics: the POE product (:meth:`screwik.Robot.fk`)."""
        return self.robot.fk(q)

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """One solution per pose T (..., 4, 4), iterated from ``seed`` (..., 6) (zeros: the home
        pose, when None); ``q`` is (..., 1, 6)."""
        return solve_poses(T, seed, self.n_solutions, self._solve_one)

    def _error(self, T_target: FloatArray, q: FloatArray) -> tuple[FloatArray, float, float]:
        """Scaled twist error (6,), position error / length_scale and rotation error (rad)."""
        T_now = self.robot.fk(q)
        twist = lie.log_se3(T_target @ lie.inv_se3(T_now))
        position, rotation = lie.pose_error(T_now, T_target)
        return self._weights * twist, float(position) * self._weights[0], float(rotation)

    def _solve_one(self, T: FloatArray, seed: FloatArray) -> list[Branch | None]:
        q = np.array(seed, dtype=np.float64)
        error, position, rotation = self._error(T, q)
        cost = float(error @ error)
        damping = self.damping
        for _ in range(self.max_iterations):
            if position <= NUMERIC_STOP_RTOL and rotation <= NUMERIC_STOP_RTOL:
                break
            J = self._weights[:, None] * self.robot.jacobian(q)
            step = np.linalg.solve(J.T @ J + damping * np.eye(6), J.T @ error)
            q_new = q + step
            error_new, position_new, rotation_new = self._error(T, q_new)
            cost_new = float(error_new @ error_new)
            if cost_new < cost:
                q, error, cost = q_new, error_new, cost_new
                position, rotation = position_new, rotation_new
                damping = max(damping / 10.0, _SMALLEST_DAMPING)
            else:
                damping *= 10.0
        unconverged = position > FK_CHECK_RTOL or rotation > FK_CHECK_RTOL
        return [Branch(q, unconverged=unconverged)]
