"""The target pose as every compiled solver reads it: checked, and its rotation made exact.

The check is compiled once for every solver (``src/screwik/_core/target.h``, ``read_target``);
this module holds its status codes and the messages the Python faces raise with them.

A pose handed to inverse kinematics is often rounded: printed to 6–9 digits, read from a JSON or
CSV file, cast to float32 on a GPU. Its rotation block is then a rotation only to ~1e-7, and a
solver that trusts it gets no exact solution at all. ``read_target`` accepts a rotation block
within :data:`~screwik.tolerances.INPUT_RTOL` of orthonormal (and det > 0) and replaces it by the
nearest rotation, its orthogonal polar factor, computed by Björck's iteration
X ← X (3I − XᵀX) / 2 (Björck and Bowie 1971; Higham, *Functions of Matrices*, §8.3), which
converges quadratically from there: 2e-6 → 4e-12 → round-off in two steps. The solver then solves
that rotation exactly, and reports how far the input was from it (``max |R_in − R|`` entrywise).

The rules, in order (each a status code, raised as a :class:`PoseError`):

1. every entry finite;
2. bottom row [0, 0, 0, 1] to ``INPUT_RTOL``;
3. the rotation block orthonormal to ``INPUT_RTOL`` (max |RᵀR − I|) with det > 0;
4. the position within :data:`~screwik.tolerances.MAX_DISTANCE_RATIO` × length_scale of the
   base origin: farther is surely a unit mistake (millimetres given to a robot in metres) or
   garbage, and is refused rather than answered (float64 cannot solve a pose 1e155 away).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import SupportsIndex

from .tolerances import INPUT_RTOL, MAX_DISTANCE_RATIO

__all__ = ["STATUS_MESSAGES", "PoseError"]

OK, NOT_FINITE, BAD_BOTTOM_ROW, NOT_ROTATION, TOO_FAR = 0, 1, 2, 3, 4

STATUS_MESSAGES = {
    NOT_FINITE: "contains NaN or infinity",
    BAD_BOTTOM_ROW: "does not have bottom row [0, 0, 0, 1]",
    NOT_ROTATION: (
        f"has a rotation block that is not a rotation (|R^T R - I| > {INPUT_RTOL:g} or det <= 0); "
        "for a rounded matrix, screwik.poses.nearest_rotation gives the rotation it stands for"
    ),
    TOO_FAR: (
        f"is more than {MAX_DISTANCE_RATIO:g} times the robot's length scale from its base: "
        "check the unit of length (millimetres for a robot in metres?)"
    ),
}


class PoseError(ValueError):
    """A pose that inverse kinematics refuses, and where it is in the batch.

    Raised by every solver for a pose that breaks a rule of the module docstring; a
    ``ValueError``, so code that catches that still does. The message names the pose for a
    person (``"T at index (2, 0) contains NaN or infinity"``, ``"T ..."`` for one pose); code
    reads the attributes.

    Parameters
    ----------
    index : iterable of int
        The pose's index in the batch shape of T (..., 4, 4); ``()`` for one pose (4, 4).
    status : int
        The rule it breaks: a key of :data:`STATUS_MESSAGES` (``NOT_FINITE`` ... ``TOO_FAR``).

    Attributes
    ----------
    index : tuple of int
    status : int
    """

    def __init__(self, index: Iterable[SupportsIndex], status: int) -> None:
        self.index = tuple(int(i) for i in index)
        self.status = int(status)
        where = f" at index {self.index}" if self.index else ""
        super().__init__(f"T{where} {STATUS_MESSAGES[self.status]}")

    def __reduce__(self) -> tuple[type[PoseError], tuple[tuple[int, ...], int]]:
        return type(self), (self.index, self.status)
