"""Plain-Python 3-vectors (tuples of floats) for the methods of :mod:`screwik.paper.baselines`.

The baselines work one pose at a time on a handful of 3-vectors. Tuples and ``math`` cost a
fraction of a microsecond per operation where NumPy's small-array calls cost about a microsecond
each (``np.cross`` tens of them), so the reference methods stay readable without being slowed by
the array machinery. Nothing here is compiled: the baselines are the methods as a user would write
them in Python, not screwik's C kernels (``src/screwik/_core/vec3.h``).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Vec = tuple[float, float, float]


def vec(a: NDArray[np.float64] | tuple[float, ...]) -> Vec:
    """A 3-vector from the first three entries of an array or sequence."""
    return (float(a[0]), float(a[1]), float(a[2]))


def add(a: Vec, b: Vec) -> Vec:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(s: float, a: Vec) -> Vec:
    return (s * a[0], s * a[1], s * a[2])


def dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: Vec, b: Vec) -> Vec:
    return (
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    )


def norm(a: Vec) -> float:
    return math.sqrt(dot(a, a))


def unit(a: Vec) -> Vec:
    """``a / |a|``; ``ValueError`` for the zero vector."""
    n = norm(a)
    if n == 0.0:
        raise ValueError("cannot normalise the zero vector")
    return scale(1.0 / n, a)


def reject(a: Vec, k: Vec) -> Vec:
    """The component of ``a`` perpendicular to the unit vector ``k``: a − k kᵀa."""
    return sub(a, scale(dot(k, a), k))


def rotate(k: Vec, theta: float, a: Vec) -> Vec:
    """rot(k, θ) a for a unit axis k (Rodrigues): a cos θ + (k × a) sin θ + k kᵀa (1 − cos θ)."""
    c, s = math.cos(theta), math.sin(theta)
    kxa = cross(k, a)
    ka = dot(k, a) * (1.0 - c)
    return (
        a[0] * c + kxa[0] * s + k[0] * ka,
        a[1] * c + kxa[1] * s + k[1] * ka,
        a[2] * c + kxa[2] * s + k[2] * ka,
    )


def mat_vec(R: NDArray[np.float64], a: Vec) -> Vec:
    """R a for a (3, 3) array R."""
    return (
        float(R[0, 0] * a[0] + R[0, 1] * a[1] + R[0, 2] * a[2]),
        float(R[1, 0] * a[0] + R[1, 1] * a[1] + R[1, 2] * a[2]),
        float(R[2, 0] * a[0] + R[2, 1] * a[1] + R[2, 2] * a[2]),
    )


def mat_t_vec(R: NDArray[np.float64], a: Vec) -> Vec:
    """Rᵀ a for a (3, 3) array R."""
    return (
        float(R[0, 0] * a[0] + R[1, 0] * a[1] + R[2, 0] * a[2]),
        float(R[0, 1] * a[0] + R[1, 1] * a[1] + R[2, 1] * a[2]),
        float(R[0, 2] * a[0] + R[1, 2] * a[1] + R[2, 2] * a[2]),
    )


def perpendicular(k: Vec) -> Vec:
    """A unit vector perpendicular to the unit vector ``k`` (k × the axis it leans on least)."""
    smallest = min(range(3), key=lambda i: abs(k[i]))
    helper = tuple(1.0 if i == smallest else 0.0 for i in range(3))
    return unit(cross(k, helper))  # type: ignore[arg-type]


def wrap(theta: float) -> float:
    """θ wrapped to (−π, π]."""
    wrapped = math.remainder(theta, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped
