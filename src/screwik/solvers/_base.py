"""The interface every solver has, and the Python face shared by the compiled ones.

A solver is built from a :class:`~screwik.Robot` and has

* ``n_solutions`` — K, the fixed number of slots of its results (8 for the closed forms);
* ``solve(T, seed=None) -> IKSolutions`` — all solutions of one pose (4, 4) or a batch
  (..., 4, 4), with ``q`` (..., K, 6).

:class:`KernelSolver` is that face for a family solved by a compiled numba kernel. The kernels of
every family share one calling convention, so that this class is written once:

``one(P, T, q, flags) -> float``
    One pose T (4, 4), the seed (6,) in the first row of q (K, 6) on entry (read before q is
    written): fills q and flags (4, K), returns the input rotation error (≥ 0), or −status (a
    code of :mod:`screwik._target`) when T is refused. (Every array argument costs the call
    ~0.03 µs of numba's unboxing, a thirtieth of the whole one-pose kernel: hence the seed in
    q and a return value rather than a one-element output array.)
``many(P, T, seed, q, flags, deviation, status)``
    Poses T (n, 4, 4) with seeds (n, 6) or (1, 6); fills q (n, K, 6), flags (4, n, K),
    deviation (n,) and status (n,), in parallel.
``serial(P, T, seed, q, flags, deviation, status)`` (optional)
    The same on the calling thread, for batches below :data:`PARALLEL_MIN` poses: waking the
    thread pool costs more than they do (and milliseconds on a busy machine).

``one_c(P, n, T, q, flags) -> float`` (optional)
    ``one`` for C arguments: pointers to P (n,), T (4, 4) C-contiguous, q (K, 6) and flags (4, K),
    compiled by numba as a C function (:func:`c_entry`). With it, and with screwik's C extension
    built (``screwik._onepose``, see ``setup.py``), a one-pose :meth:`KernelSolver.solve` crosses
    from Python to the kernel in one C call: the checks of T, the outputs' allocation, the call and
    the result object: a GSK-RB20 pose took 2.20 µs against 2.86 through numba's dispatcher
    (``benchmarks/run.py`` medians, AMD EPYC, 2026-12-19). The answers are the same, bit for
    bit: the same kernel. A pose or seed that call is not made for (a list, float32, strided
    seeds) is converted by the Python face below and then solved by the same call; batches take
    the Python face, unchanged.

P is the solver's packed parameter vector (read-only float64). numba compiles one specialisation
per array type (layout, writability), several seconds each the first time: the one-pose kernel
is compiled once, as its C face (every pose and seed reaches it as a plain float64 array, the
pose copied by the C call whatever its strides) or, without the extension, for a float64 pose of
layout "A" (any strides, as given); the batch kernels take C-contiguous writable float64 poses
and read-only seeds, copied only when an input is not already one.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import Any, NamedTuple, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._parallel import PARALLEL_MIN, launch, num_threads
from .._target import STATUS_MESSAGES
from ..solutions import N_FLAGS, IKSolutions

__all__ = [
    "PARALLEL_MIN",
    "KernelSolver",
    "Kernels",
    "Solver",
    "as_pose_array",
    "c_entry",
    "check_seed",
    "core_kernel",
]

try:
    from .. import _onepose
except ImportError:  # installed without its C extension (setup.py): the Python face serves
    _onepose = None  # type: ignore[assignment]
else:
    _onepose.configure(
        IKSolutions,
        N_FLAGS,
        tuple(STATUS_MESSAGES.get(code, "") for code in range(max(STATUS_MESSAGES) + 1)),
    )


class Solver(Protocol):
    """What :meth:`screwik.Robot.ik` calls: K slots, and ``solve``."""

    n_solutions: int

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions: ...


_ndarray, _F64, _BOOL = np.ndarray, np.dtype(np.float64), np.dtype(np.bool_)
_POSE_SHAPE = (4, 4)
# A (4, 4) float64 array of layout "A" (not contiguous): the one-pose kernels are compiled for
# it, so that a pose of any strides is handed over as it is (checking C-contiguity in Python
# costs ~0.05 µs, a thirtieth of the call).
_ANY_POSE = np.zeros((4, 8))[:, ::2]
_empty, _zeros = np.empty, np.zeros
_new = object.__new__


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


def _compiled_entry(dispatcher: Any, *args: Any) -> Callable[..., Any]:
    """The compiled function numba's dispatcher runs for these arguments' types, to be called
    directly: resolving the types on every call costs the dispatcher ~0.25 µs, a sixth of a
    one-pose solve. Only for calls whose argument types are fixed by construction, as the
    one-pose path's are (a (4, 4) float64 pose of any strides, the kernel compiled for layout
    "A"; read-only parameters; fresh outputs); compiled (or loaded from numba's cache) here if
    needed."""
    from numba import typeof

    signature = tuple(typeof(a) for a in args)
    if signature not in dispatcher.overloads:
        dispatcher.compile(signature)
    entry: Callable[..., Any] = dispatcher.overloads[signature].entry_point
    return entry


def c_signature() -> Any:
    """The numba signature of a one-pose kernel's C face: ``double one_c(const double *P, intp
    n, const double *T, double *q, bool *flags)``, what :mod:`screwik._onepose` calls."""
    from numba import types

    return types.float64(
        types.CPointer(types.float64),
        types.intp,
        types.CPointer(types.float64),
        types.CPointer(types.float64),
        types.CPointer(types.boolean),
    )


@cache
def c_entry(one_c: Callable[..., float]) -> Any:
    """``one_c`` compiled as a C function for :mod:`screwik._onepose` (a numba ``cfunc`` of
    :func:`c_signature`, cached on disk like the kernels; kept alive here, since its code lives
    as long as it does). Its ``address`` is what ``_onepose.solve`` calls."""
    from numba import cfunc

    return cfunc(c_signature(), cache=True)(one_c)


class Kernels(NamedTuple):
    """A family's compiled kernels, in the calling convention of the module docstring."""

    one: Callable[..., float]
    """The one-pose kernel."""
    many: Callable[..., None]
    """The parallel batch kernel."""
    serial: Callable[..., None] | None = None
    """The serial batch kernel; ``many`` serves every batch when None."""
    one_c: Callable[..., float] | None = None
    """The Python function of the C face of ``one``, compiled on first use (None: no C face)."""


def core_kernel(name: str) -> int:
    """The address of the compiled family kernel ``name`` (``src/screwik/_core/kernels.c``), in
    the calling convention of ``one_c`` above."""
    if _onepose is None:
        raise ImportError(
            "screwik's compiled core (screwik._onepose) is not built: reinstall screwik with a "
            "C compiler, or from a wheel"
        )
    address: int = _onepose.kernels[name][0]
    return address


class KernelSolver:
    """A solver whose work is done by a family's compiled kernels (see the module docstring).

    Parameters
    ----------
    params : ndarray
        The packed parameter vector of the kernels (made read-only here).
    kernels : Kernels or str
        The family's numba kernels, or the name of its compiled kernel in screwik's C core
        (:func:`core_kernel`), which serves one pose and batches alike.
    n_solutions : int
        K, the number of slots the kernels fill.
    """

    def __init__(
        self, params: NDArray[np.float64], kernels: Kernels | str, n_solutions: int
    ) -> None:
        params = np.array(params, dtype=np.float64, order="C")
        params.setflags(write=False)
        self._params = params
        self.n_solutions = n_solutions
        self._q_shape = (n_solutions, 6)
        self._flags_shape = (N_FLAGS, n_solutions)
        # The C face's address, found on the first call (0: no C face, or no extension).
        self._one_address: int | None = None
        # The compiled core's kernel: its address serves every call (no numba).
        self._core_address: int | None = None
        if isinstance(kernels, str):
            self._core_address = self._one_address = core_kernel(kernels)
            return
        self._one = kernels.one
        self._many = kernels.many
        self._serial = kernels.many if kernels.serial is None else kernels.serial
        self._one_direct: Callable[..., float] | None = None
        self._one_c = kernels.one_c

    def solve(self, T: ArrayLike, seed: ArrayLike | None = None) -> IKSolutions:
        """All solutions of the poses T (..., 4, 4); see :meth:`screwik.Robot.ik`."""
        address = self._one_address
        if address is None:
            address = self._one_address = self._find_one_address()
        if address:
            solutions = _onepose.solve(address, self._params, T, self.n_solutions, seed)
            if solutions is not NotImplemented:
                return solutions  # type: ignore[no-any-return]
            # Not a plain float64 pose or seed: converted and checked here, then the same call
            # (one compiled specialisation of the kernel serves every input).
            T = as_pose_array(T)
            if T.shape == _POSE_SHAPE:
                seed = None if seed is None else check_seed(seed, ())
                solutions = _onepose.solve(address, self._params, T, self.n_solutions, seed)
                if solutions is NotImplemented:  # cannot happen: both are plain float64 now
                    raise RuntimeError("the one-pose C call refused a checked pose and seed")
                return solutions  # type: ignore[no-any-return]
        if type(T) is _ndarray and T.dtype is _F64 and T.shape == _POSE_SHAPE:
            # Exactly an ndarray, (4, 4) float64, any strides: the type the one-pose kernel is
            # compiled for (layout "A"; it only reads T, so writability does not matter).
            # One pose, written out here rather than in a helper: each Python call and
            # constructor costs ~0.07 µs, a twentieth of the whole call. The seed travels in
            # q's first row (one array argument fewer: ~0.03 µs).
            if seed is None:
                q = _zeros(self._q_shape)
            else:
                q = _empty(self._q_shape)
                q[0] = check_seed(seed, ())
            flags = _empty(self._flags_shape, _BOOL)
            one = self._one_direct
            if one is None:
                one = _compiled_entry(self._one, self._params, _ANY_POSE, q, flags)
                self._one_direct = one
            error = one(self._params, T, q, flags)
            if error < 0.0:
                raise ValueError(f"T {STATUS_MESSAGES[int(-error)]}")
            solutions = _new(IKSolutions)  # IKSolutions._from_kernel, inlined
            solutions.q = q
            solutions._flags = flags
            solutions._deviation = error
            return solutions
        T = as_pose_array(T)
        if T.shape == _POSE_SHAPE:
            return self.solve(T, seed)  # now exactly an ndarray of float64: the branch above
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
        deviation = np.empty(n)
        status = np.empty(n, dtype=np.int8)
        if self._core_address is not None:
            threads = num_threads() if n >= PARALLEL_MIN else 1
            _onepose.solve_many(
                self._core_address, self._params, flat, seed_flat, q, flags, deviation, status,
                threads,
            )  # fmt: skip
        elif n >= PARALLEL_MIN:
            launch(self._many, self._params, flat, seed_flat, q, flags, deviation, status)
        else:
            self._serial(self._params, flat, seed_flat, q, flags, deviation, status)
        bad = np.flatnonzero(status)
        if bad.size:
            where = tuple(int(i) for i in np.unravel_index(bad[0], batch))
            raise ValueError(f"T at index {where} {STATUS_MESSAGES[int(status[bad[0]])]}")
        shape = (*batch, K)
        return IKSolutions._from_kernel(
            q.reshape(*shape, 6), flags.reshape(N_FLAGS, *shape), deviation.reshape(batch)
        )

    def _find_one_address(self) -> int:
        """The address of the C face of the one-pose kernel, compiled (or loaded from numba's
        cache) here; 0 when there is none: no ``one_c``, or screwik built without its C
        extension."""
        if self._one_c is None or _onepose is None:
            return 0
        address: int = c_entry(self._one_c).address
        return address
