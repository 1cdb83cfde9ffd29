"""Choosing one solution among the branches: eq. (27) of the paper, 2π representatives, limits.

The mathematics is compiled (``src/screwik/_core/selection.h``, one copy): for each branch the
best representative θ + 2πn of each joint is found on its own, the n nearest to the reference
clamped into the integers whose representatives lie inside the joint's limits (the cost
``E = Σ_j w_j (θ′_j − θ_j)²`` is a sum of one convex term per joint, so the clamp of the
unconstrained optimum is the constrained one), and exact branches are preferred to valid ones
that are not exact. :meth:`screwik.IKSolutions.nearest` runs it over a batch
(:func:`nearest_many`); the path follower of :mod:`screwik.trajectory` runs it point after point
(:func:`follow`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ._onepose import follow as _follow
from ._onepose import nearest_many as _nearest_many

__all__ = ["follow", "nearest_many"]


def _c(a: NDArray, dtype: type) -> NDArray:  # type: ignore[type-arg]
    return np.ascontiguousarray(a, dtype=dtype)


def nearest_many(
    q: NDArray[np.float64],
    valid: NDArray[np.bool_],
    exact: NDArray[np.bool_],
    ref: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    weights: NDArray[np.float64],
    out_q: NDArray[np.float64],
    out_rep: NDArray[np.int64],
    out_slot: NDArray[np.int64],
) -> None:
    """The best candidate of every pose: q (n, K, nj), valid / exact (n, K), ref (n, nj); fills
    out_q (n, nj), out_rep (n, nj) (each joint's representative index n − n_lo, 0 for a joint
    unbounded on a side) and out_slot (n,) (−1, out_q NaN, where no valid branch fits the
    limits)."""
    _nearest_many(
        _c(q, np.float64), _c(valid, np.bool_), _c(exact, np.bool_), _c(ref, np.float64),
        _c(lower, np.float64), _c(upper, np.float64), _c(weights, np.float64),
        out_q, out_rep, out_slot,
    )  # fmt: skip


def follow(
    q: NDArray[np.float64],
    valid: NDArray[np.bool_],
    exact: NDArray[np.bool_],
    singular: NDArray[np.bool_],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    weights: NDArray[np.float64],
    reference: NDArray[np.float64],
    first: int,
    reseeded: NDArray[np.bool_],
    out: tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64], NDArray[np.bool_]],
) -> int:
    """Follow a path from point ``first``: each point takes the best candidate from the last.

    q (n, K, nj), valid / exact / singular (n, K); ``reference`` (nj,) is the configuration
    before point ``first`` (updated in place to the last choice); ``reseeded`` (n,) marks the
    points already solved again with the previous configuration as seed. ``out``: chosen q
    (n, nj), slot (n,), the unconstrained choice's slot (n,) and whether it leaves the limits
    (n,). Stops at the first point whose chosen branch is singular and not yet reseeded (returns
    its index, ``reference`` left at the configuration before it), else returns n.
    """
    out_q, out_slot, free_slot, out_limit = out
    stop: int = _follow(
        _c(q, np.float64), _c(valid, np.bool_), _c(exact, np.bool_), _c(singular, np.bool_),
        _c(lower, np.float64), _c(upper, np.float64), _c(weights, np.float64), reference,
        int(first), _c(reseeded, np.bool_), out_q, out_slot, free_slot, out_limit,
    )  # fmt: skip
    return stop
