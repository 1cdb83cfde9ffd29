"""Packing a solver's parameters for its C kernel.

A family's solver module lays out its packed parameter vector as a literal tuple ``_FIELDS`` of
``(name, size)``; setup.py writes the same layout into a C header (``_core/<family>_fields.h``
or ``_core/layout.h``) from that tuple, so that the kernel reads each field where Python put it.
These helpers write the vector by field name.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["as_tuple", "field_offsets", "pack_fields"]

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


def as_tuple(a: ArrayLike) -> tuple[float, float, float]:
    """A 3-vector as a tuple of floats (the arguments of the C core's ``sp3_setup``)."""
    x, y, z = (float(v) for v in np.asarray(a, dtype=np.float64).reshape(3))
    return (x, y, z)
