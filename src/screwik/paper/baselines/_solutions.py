"""Shared plumbing of the baselines: checked inputs, one pose at a time, results as IKSolutions."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..._validation import as_float_array, as_poses
from ...solutions import LEAST_SQUARES, N_FLAGS, SINGULAR, UNCONVERGED, VALID, IKSolutions
from ._vectors import wrap


class Branch(NamedTuple):
    """One solution found by a method: six joint angles (radians) and its flags."""

    angles: Sequence[float] | NDArray[np.float64]
    least_squares: bool = False
    singular: bool = False
    unconverged: bool = False


#: A method's one-pose solver: (T (4, 4), seed (6,)) -> its branches, each in a fixed slot
#: (``None`` for a slot the pose does not fill).
OnePose = Callable[[NDArray[np.float64], NDArray[np.float64]], Sequence[Branch | None]]


def solve_poses(
    T: ArrayLike, seed: ArrayLike | None, n_slots: int, solve_one: OnePose
) -> IKSolutions:
    """Run ``solve_one`` on every pose of T (..., 4, 4) and stack the branches.

    Parameters
    ----------
    T : array_like, (..., 4, 4)
        Target poses, checked like :meth:`screwik.Robot.ik` checks them.
    seed : array_like, (..., 6) or None
        Joint angles per pose (broadcast against the batch), zeros when None.
    n_slots : int
        K, the number of slots of the result.
    solve_one : callable
        The method on one pose; slot k of its answer goes to ``q[..., k, :]``.

    Returns
    -------
    IKSolutions
        ``q`` (..., K, 6) wrapped to (−π, π], NaN in empty slots, and the four flags (valid for
        every filled slot).
    """
    poses = as_poses(T, "T")
    batch = poses.shape[:-2]
    if seed is None:
        seeds = np.zeros((*batch, 6))
    else:
        seed_arr = as_float_array(seed, "seed", (6,))
        try:
            seeds = np.broadcast_to(seed_arr, (*batch, 6))
        except ValueError:
            raise ValueError(
                f"seed must have shape (..., 6) broadcastable to the batch {batch}, "
                f"got {seed_arr.shape}"
            ) from None
    q = np.full((*batch, n_slots, 6), np.nan)
    flags = np.zeros((N_FLAGS, *batch, n_slots), dtype=bool)
    for index in np.ndindex(*batch):
        for slot, branch in enumerate(solve_one(poses[index], seeds[index])):
            if branch is None:
                continue
            at = (*index, slot)
            q[at] = [wrap(float(a)) for a in branch.angles]
            flags[VALID][at] = True
            flags[LEAST_SQUARES][at] = branch.least_squares
            flags[SINGULAR][at] = branch.singular
            flags[UNCONVERGED][at] = branch.unconverged
    return IKSolutions._from_kernel(q, flags, np.zeros(batch))


__all__ = ["Branch", "OnePose", "solve_poses"]
