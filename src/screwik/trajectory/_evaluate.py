"""The compiled evaluation of a path: Bézier positions and quaternion Bézier rotations.

:func:`evaluate_poses` fills the poses of n samples: the position by the Bernstein form of the
segment's Bézier curve, the rotation by De Casteljau's construction on the unit quaternions with
every linear interpolation replaced by slerp (Shoemake, "Animating rotation with quaternion
curves", SIGGRAPH 1985), then the rotation matrix of the quaternion.
:func:`quaternions_from_matrices` converts rotation matrices by Shepperd's method. Both are
compiled (``src/screwik/_core/bind_path.c``): a path of a few hundred points costs microseconds
instead of the ~100 µs of many small NumPy calls.

``evaluate_poses(position_control (S, d + 1, 3), rotation_control (S, d + 1, 4), binomial
(d + 1,), segment (n,) int64, t (n,), out (n, 4, 4))`` and ``quaternions_from_matrices(R
(n, 3, 3), out (n, 4))``: float64 C-contiguous arrays, outputs written in place.
"""

from __future__ import annotations

from .._onepose import evaluate_poses, quaternions_from_matrices

__all__ = ["evaluate_poses", "quaternions_from_matrices"]
