"""Launching numba's parallel kernels safely from any number of Python threads.

numba runs ``parallel=True`` kernels on one of three threading layers (numba's documentation,
"The Threading Layers"): ``tbb`` and ``omp`` may be entered by several threads at once;
``workqueue``, numba's own scheduler and the one it falls back to where neither TBB nor an
OpenMP runtime is installed, may not: two Python threads launching parallel kernels at the same
time abort the whole process ("Terminating: Concurrent access has been detected").

:func:`launch` is how screwik starts every parallel numba kernel (batched IK of the families
still compiled by numba, and the refinement of calibrated arms); the C core's batches (FK,
Jacobians and the families ported to C) start their own threads with the GIL released, take
their count from :func:`num_threads` and need no lock. :func:`launch` serialises the launches
with one lock unless the active layer is known to be thread-safe; the layer is known only once
numba has started it, so the first launch of a process is always serialised. One-pose calls run
serially and never take the lock. What this guarantees: concurrent screwik calls from any number
of threads are safe, on every layer; under ``workqueue`` their parallel parts take turns (each
still uses every core). Parallel numba code of the application itself is not covered: under
``workqueue`` it must not run at the same time as screwik's.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from typing import Any

__all__ = [
    "PARALLEL_MIN",
    "THREAD_SAFE_LAYERS",
    "batch_threads",
    "launch",
    "num_threads",
    "set_num_threads",
]

#: Batches of fewer poses run on the calling thread (``serial`` kernel): ~0.5 µs a pose against
#: tens of µs to wake the thread pool, milliseconds when other processes hold the cores. Here,
#: not in :mod:`screwik.solvers._base` (which re-exports it), so that :class:`screwik.Robot`'s
#: FK and Jacobian read it without importing the solvers.
PARALLEL_MIN = 512

_threads: int | None = None


def num_threads() -> int:
    """How many threads screwik's compiled batches use: :func:`set_num_threads`'s value, else
    ``SCREWIK_NUM_THREADS``, else the cores this process may run on."""
    if _threads is not None:
        return _threads
    env = os.environ.get("SCREWIK_NUM_THREADS")
    if env:
        try:
            value = int(env)
        except ValueError:
            raise ValueError(f"SCREWIK_NUM_THREADS must be a whole number, got {env!r}") from None
        if value >= 1:
            return value
        raise ValueError(f"SCREWIK_NUM_THREADS must be at least 1, got {value}")
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def batch_threads(n: int) -> int:
    """The threads for a compiled batch of ``n`` items: :func:`num_threads`, or 1 (the calling
    thread) below :data:`PARALLEL_MIN`."""
    return num_threads() if n >= PARALLEL_MIN else 1


def set_num_threads(n: int | None) -> None:
    """Use ``n`` threads for compiled batches (None: back to the default of :func:`num_threads`)."""
    global _threads
    if n is not None and (not isinstance(n, int) or n < 1):
        raise ValueError(f"the number of threads must be a whole number >= 1, got {n!r}")
    _threads = n


#: numba threading layers that parallel kernels may enter from several threads at once.
THREAD_SAFE_LAYERS = frozenset({"tbb", "omp"})

_LAUNCH_LOCK = threading.Lock()


def _layer_is_thread_safe() -> bool:
    import numba

    try:
        return numba.threading_layer() in THREAD_SAFE_LAYERS
    except ValueError:  # no parallel kernel has run yet: the layer is not chosen
        return False


def launch(kernel: Callable[..., Any], *args: Any) -> Any:
    """``kernel(*args)`` for a ``parallel=True`` kernel, serialised unless the threading layer
    is thread-safe (module docstring)."""
    if _layer_is_thread_safe():
        return kernel(*args)
    with _LAUNCH_LOCK:
        return kernel(*args)
