"""The packed POE chain of a 6R arm.

:func:`pack_chain` packs a robot's chain for the compiled kernels of ``src/screwik/_core/chain.h``
(forward kinematics, the space Jacobian, damped Newton: :meth:`screwik.Robot.fk`,
:meth:`~screwik.Robot.jacobian`, the refinement of calibrated arms and the C solvers), which
read its layout from the constants below (setup.py writes them into ``_core/layout.h``).

A chain is packed once per robot into a flat float64 vector (:func:`pack_chain`): per joint the
unit axis ω_i, a point p_i on it and the two vectors ω_i × p_i and ω_i × (ω_i × p_i), then the
home rotation and translation and the length scale. For a unit revolute twist
(Murray, Li and Sastry, eqs. (2.14), (2.36))

    exp(ξ̂_i θ) = [[R, (I − R) p_i], [0, 1]],   R = I + sin θ ω̂_i + (1 − cos θ) ω̂_i²,

and (I − R) p_i = −(sin θ ω_i × p_i + (1 − cos θ) ω_i × (ω_i × p_i)): no matrix is built for a
joint, only its rotation and translation.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from .robot import Robot

__all__ = ["CHAIN_SIZE", "pack_chain"]

# Layout of the packed chain: 12 numbers per joint (ω, p, ω × p, ω × (ω × p)), then the home
# rotation (9, row-major), the home translation (3) and the length scale (1).
_JOINT = 12
_HOME_R = 6 * _JOINT
_HOME_P = _HOME_R + 9
_SCALE = _HOME_P + 3
CHAIN_SIZE = _SCALE + 1


def pack_chain(robot: Robot) -> NDArray[np.float64]:
    """The flat parameter vector of ``robot``'s chain read by the kernels (read-only)."""
    out = np.empty(CHAIN_SIZE)
    w, p = robot.axes, robot.points
    wp = np.cross(w, p)
    wwp = np.cross(w, wp)
    for i in range(6):
        out[_JOINT * i : _JOINT * (i + 1)] = np.concatenate([w[i], p[i], wp[i], wwp[i]])
    out[_HOME_R:_HOME_P] = robot.home[:3, :3].ravel()
    out[_HOME_P:_SCALE] = robot.home[:3, 3]
    out[_SCALE] = robot.length_scale
    out.setflags(write=False)
    return out
