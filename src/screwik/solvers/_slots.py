"""Slot bookkeeping shared by the compiled closed-form solvers (numba kernels).

A closed-form kernel fills, for one pose, the (cos θ, sin θ) of every joint of its K branches,
(K, 6) each, and the (4, K) flag rows of :mod:`screwik.solutions`; these helpers read the packed
parameter vector, write a branch into its slot and clear the slots that no branch fills. They
hold no mathematics of any family.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numba import carray, njit
from numpy.typing import NDArray

from ..solutions import LEAST_SQUARES, N_FLAGS, SINGULAR, UNCONVERGED, VALID

__all__ = [
    "c_arrays",
    "clear_slots",
    "close_slots",
    "field_offsets",
    "free_root",
    "open_slots",
    "pack_fields",
    "seed_row",
    "turned",
    "vec",
    "vec6",
    "write_slot",
]

_jit = njit(cache=True, nogil=True, error_model="numpy")

Fields = Sequence[tuple[str, int]]


def field_offsets(fields: Fields) -> tuple[dict[str, int], int]:
    """The layout of a packed parameter vector: where each (name, size) field starts, in the
    order given, and the total size."""
    offsets: dict[str, int] = {}
    n = 0
    for name, size in fields:
        offsets[name] = n
        n += size
    return offsets, n


def pack_fields(fields: Fields, values: Mapping[str, Any]) -> NDArray[np.float64]:
    """The packed parameter vector of ``values`` (name -> number or array, flattened) laid out
    by :func:`field_offsets`."""
    offsets, n = field_offsets(fields)
    params = np.empty(n)
    for name, size in fields:
        params[offsets[name] : offsets[name] + size] = np.ravel(np.asarray(values[name]))
    return params


@_jit
def c_arrays(P, n, T, q, flags, K):
    """The arguments of a one-pose kernel from the pointers of its C face (see
    :mod:`screwik.solvers._base`): P (n,), T (4, 4) C-contiguous, q (K, 6) and flags (4, K)."""
    return carray(P, (n,)), carray(T, (4, 4)), carray(q, (K, 6)), carray(flags, (N_FLAGS, K))


@_jit
def vec(P, i):
    """The 3-vector packed at P[i : i + 3], as a tuple."""
    return (P[i], P[i + 1], P[i + 2])


@_jit
def vec6(P, i):
    """The 6 numbers packed at P[i : i + 6], as a tuple (a packed :func:`~screwik.subproblems.
    sp3_setup`)."""
    return (P[i], P[i + 1], P[i + 2], P[i + 3], P[i + 4], P[i + 5])


@_jit
def seed_row(q):
    """The seed a one-pose kernel finds in the first row of its output q (K, 6), as a tuple:
    read before q is written (the calling convention of :mod:`screwik.solvers._base`)."""
    return (q[0, 0], q[0, 1], q[0, 2], q[0, 3], q[0, 4], q[0, 5])


@_jit
def write_slot(cosines, sines, flags, slot, roots, least_squares, singular):
    """Write the six roots (cos θ_j, sin θ_j) of a branch and its flags into ``slot``."""
    for j in range(6):
        cosines[slot, j] = roots[j][0]
        sines[slot, j] = roots[j][1]
    flags[VALID, slot] = True
    flags[LEAST_SQUARES, slot] = least_squares
    flags[SINGULAR, slot] = singular
    flags[UNCONVERGED, slot] = False


@_jit
def turned(root):
    """The root of θ + π."""
    return (-root[0], -root[1])


@_jit
def free_root(theta):
    """The root (cos θ, sin θ) of a free joint set to θ (taken from the seed)."""
    return (math.cos(theta), math.sin(theta))


@_jit
def clear_slots(cosines, sines, flags):
    """Every slot missing (NaN, no flag): a pose that is refused."""
    cosines[:] = np.nan
    sines[:] = np.nan
    flags[:] = False


@_jit
def open_slots(flags):
    """Start a pose: every slot unwritten (its VALID flag False). The branches are then written
    by :func:`write_slot` and :func:`close_slots` clears the rest: a regular pose writes every
    slot, and clearing them all first would cost 128 stores, a twentieth of a one-pose solve."""
    for s in range(flags.shape[1]):
        flags[VALID, s] = False


@_jit
def close_slots(cosines, sines, flags):
    """End a pose: every slot no branch wrote is missing (NaN, no flag)."""
    for s in range(flags.shape[1]):
        if not flags[VALID, s]:
            flags[LEAST_SQUARES, s] = False
            flags[SINGULAR, s] = False
            flags[UNCONVERGED, s] = False
            for j in range(cosines.shape[1]):
                cosines[s, j] = np.nan
                sines[s, j] = np.nan
