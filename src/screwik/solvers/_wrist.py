"""The spherical wrist's set-up: whether a robot's wrist takes the orthogonal shortcut.

The wrist itself (θ4, θ5 by sp2, θ6 by sp1, the singular case with θ4 from the seed, and the
shortcut of the orthogonal wrist) is solved by the C core, ``src/screwik/_core/wrist.h``, for
the offset-wrist and spherical-wrist families; this module decides once per robot which route it
takes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..tolerances import SHORTCUT_ATOL

__all__ = ["orthogonal_sign"]


def orthogonal_sign(
    w4: NDArray[np.float64], w5: NDArray[np.float64], w6: NDArray[np.float64]
) -> float:
    """σ = ±1 when ω6 = σ ω4 and ω5 ⟂ ω4 to :data:`~screwik.tolerances.SHORTCUT_ATOL` (unit
    vectors at zero joints): the wrist takes the orthogonal shortcut. 0.0 otherwise."""
    sign = 1.0 if float(w4 @ w6) > 0.0 else -1.0
    if abs(float(w4 @ w5)) <= SHORTCUT_ATOL and np.max(np.abs(w6 - sign * w4)) <= SHORTCUT_ATOL:
        return sign
    return 0.0
