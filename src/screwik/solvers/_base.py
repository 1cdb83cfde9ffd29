"""The interface every solver has, and the Python face shared by the compiled ones.

A solver is built from a :class:`~screwik.Robot` and has

* ``n_solutions`` — K, the fixed number of slots of its results (8 for the closed forms);
* ``solve(T, seed=None) -> IKSolutions`` — all solutions of one pose (4, 4) or a batch
  (..., 4, 4), with ``q`` (..., K, 6).

:class:`KernelSolver` is that face for a family solved by a kernel of screwik's C core
(``src/screwik/_core``; its calling convention is in ``_core/kernels.h``):
``double kernel(P, n, T, q, flags)`` solves one pose T (4, 4) C-contiguous, with the seed in the
first row of q (K, 6) on entry, fills q and the flags (4, K), and returns the input rotation
error (≥ 0) or −status (a code of :mod:`screwik._target`) when T is refused. P is the solver's
packed parameter vector (read-only float64, laid out by the family's ``_FIELDS``).

A one-pose :meth:`KernelSolver.solve` crosses from Python to the kernel in one C call
(``screwik._onepose.solve``: the checks of T, the outputs' allocation, the call with the GIL
released, the result built by :meth:`IKSolutions._from_kernel`, a refused pose raised as
:class:`~screwik.PoseError`); a pose or seed that call is not made for (a list, float32, a
strided seed) is converted and checked here, then solved by the same call. A batch goes to the
one batch driver of every family (``screwik._onepose.solve_many``), on
:func:`screwik._parallel.batch_threads` threads.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _onepose
from .._parallel import PARALLEL_MIN, batch_threads
from .._target import PoseError
from ..solutions import N_FLAGS, IKSolutions

__all__ = ["PARALLEL_MIN", "KernelSolver", "Solver", "as_pose_array", "check_seed", "core_kernel"]


class Solver(Protocol):
    """What :meth:`screwik.Robot.ik` calls: K slots, and ``solve``."""

    n_solutions: int

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions: ...


_ndarray, _F64 = np.ndarray, np.dtype(np.float64)
_POSE_SHAPE = (4, 4)


def as_pose_array(T: Any) -> NDArray[np.float64]:
    """``T`` as a C-contiguous, writable float64 array (a copy only when needed).

    Raises
    ------
    ValueError
        For complex input (its imaginary part would be dropped silently) or non-numbers.
    """
    if type(T) is _ndarray and T.dtype is _F64:  # the usual input: nothing to convert or refuse
        arr = T
    else:
        if (isinstance(T, np.ndarray) and T.dtype.kind == "c") or np.iscomplexobj(T):
            raise ValueError("T must be real; got complex numbers")
        try:
            arr = np.asarray(T, dtype=np.float64)
        except (TypeError, ValueError, OverflowError) as exc:
            raise ValueError(f"T must be an array of numbers: {exc}") from None
    flags = arr.flags
    if flags.c_contiguous and flags.writeable:
        return arr
    return np.array(arr, order="C")


def _frozen(seed: NDArray[np.float64]) -> NDArray[np.float64]:
    out = np.array(seed, dtype=np.float64, order="C")
    out.setflags(write=False)
    return out


def check_seed(seed: ArrayLike, batch: tuple[int, ...]) -> NDArray[np.float64]:
    """A seed checked: finite, real, shape (..., 6) broadcastable to ``batch``.

    One pose (``batch == ()``) takes (6,) or (1, 6); a batch takes one seed (6,) for all or any
    shape (..., 6) that broadcasts to ``batch``. Returns a read-only C-contiguous float64 array.
    """
    if np.iscomplexobj(seed):
        raise ValueError("seed must be real; got complex numbers")
    try:
        s = np.asarray(seed, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as exc:
        raise ValueError(f"seed must be an array of numbers: {exc}") from None
    want = "(6,) or (1, 6)" if not batch else f"(..., 6) broadcastable to the batch {batch}"
    fits = s.ndim >= 1 and s.shape[-1] == 6
    if fits and not batch:
        fits = s.size == 6
    elif fits and s.ndim > 1:
        try:
            fits = np.broadcast_shapes(s.shape[:-1], batch) == batch
        except ValueError:
            fits = False
    if not fits:
        raise ValueError(f"seed must have shape {want}, got {s.shape}")
    if not np.all(np.isfinite(s)):
        raise ValueError("seed contains NaN or infinity")
    return _frozen(s.reshape(6) if not batch else s)


_ZERO_SEEDS = np.zeros((1, 6))
_ZERO_SEEDS.setflags(write=False)


def core_kernel(name: str) -> int:
    """The address of the compiled family kernel ``name`` (``src/screwik/_core/kernels.c``), in
    the calling convention of the module docstring."""
    address: int = _onepose.kernels[name][0]
    return address


class KernelSolver:
    """A solver whose work is done by a family's compiled kernel (see the module docstring).

    Parameters
    ----------
    params : ndarray
        The packed parameter vector of the kernel (made read-only here).
    kernel : str
        The name of the family's kernel in screwik's C core (:func:`core_kernel`), which serves
        one pose and batches alike.
    n_solutions : int
        K, the number of slots the kernel fills.
    """

    def __init__(self, params: NDArray[np.float64], kernel: str, n_solutions: int) -> None:
        params = np.array(params, dtype=np.float64, order="C")
        params.setflags(write=False)
        self._params = params
        self.n_solutions = n_solutions
        self._address = core_kernel(kernel)

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All solutions of the poses T (..., 4, 4); see :meth:`screwik.Robot.ik`."""
        address = self._address
        solutions = _onepose.solve(address, self._params, T, self.n_solutions, seed)
        if solutions is not NotImplemented:
            return solutions  # type: ignore[no-any-return]
        # Not a plain float64 pose or seed, or a batch: converted and checked here.
        T = as_pose_array(T)
        if T.shape == _POSE_SHAPE:
            seed = None if seed is None else check_seed(seed, ())
            solutions = _onepose.solve(address, self._params, T, self.n_solutions, seed)
            if solutions is NotImplemented:  # cannot happen: both are plain float64 now
                raise RuntimeError("the one-pose C call refused a checked pose and seed")
            return solutions  # type: ignore[no-any-return]
        if T.ndim < 2 or T.shape[-2:] != (4, 4):
            raise ValueError(f"T must have shape (..., 4, 4), got {T.shape}")
        batch = T.shape[:-2]
        flat = T.reshape(-1, 4, 4)  # a view: T is C-contiguous
        if seed is None:
            seed_flat = _ZERO_SEEDS
        else:
            seeds = np.broadcast_to(check_seed(seed, batch), (*batch, 6))
            seed_flat = _frozen(seeds.reshape(-1, 6))
        n = flat.shape[0]
        K = self.n_solutions
        q = np.empty((n, K, 6))
        flags = np.empty((N_FLAGS, n, K), dtype=np.bool_)
        rotation_error = np.empty(n)
        status = np.empty(n, dtype=np.int8)
        _onepose.solve_many(
            address,
            self._params,
            flat,
            seed_flat,
            q,
            flags,
            rotation_error,
            status,
            batch_threads(n),
        )
        bad = np.flatnonzero(status)
        if bad.size:
            raise PoseError(np.unravel_index(bad[0], batch), int(status[bad[0]]))
        shape = (*batch, K)
        return IKSolutions._from_kernel(
            q.reshape(*shape, 6), flags.reshape(N_FLAGS, *shape), rotation_error.reshape(batch)
        )
