"""Cartesian paths through waypoint poses: Bézier segments for the position, quaternion curves for
the orientation, sampled to N points or by arc length.

Which Bézier construction the paper uses
----------------------------------------
Liao et al. ("Practical application of the NIKA-T") pass the pick-and-place task through the six
poses of Table 3 — initial position, moving to the workpiece, *clamping the workpiece*, moving to
the CNC machine, avoiding an obstacle, *placing the workpiece* — and write that "the Bezier curve
is carried out to *interpolate these reference points*", drawing the arm at each of the six
states in Figure 9. A gripper has to reach the clamping and the placing pose, so the curve must
pass through the waypoints: one Bézier curve of degree 5 with Table 3 as its control points
passes only through the first and the last (it misses the clamping pose of Table 3 by about
0.16 m, ``tests/test_trajectory_path.py``). screwik's default, :attr:`PathShape.CUBIC`, is
therefore a piecewise cubic Bézier curve *through* every waypoint: the C²-continuous cubic spline
of the positions (natural end conditions) written as one cubic Bézier segment per pair of
waypoints. The single curve is available as :attr:`PathShape.BEZIER` (for comparison), and
straight segments as :attr:`PathShape.LINEAR` (the piecewise option).

Orientation
-----------
Rotations are interpolated on SO(3), never by Euler angles (pose 3 of Table 3 has Ry = 88.7°,
next to the gimbal lock of the xyz angles). :attr:`PathShape.CUBIC` uses Shoemake's quaternion
Bézier curves (De Casteljau's construction with slerp), with control rotations
``R_i exp(±ω_i / 3)`` from Catmull–Rom tangents ``ω_i`` (the mean of the rotation vectors to the
neighbouring waypoints): C¹ (continuous angular velocity) through the waypoints.
:attr:`PathShape.LINEAR` slerps each segment; :attr:`PathShape.BEZIER` runs the same De Casteljau
construction on all the waypoints' rotations.

Parameter
---------
The path parameter u runs over [0, 1]; with S segments, segment s covers ``[s / S, (s + 1) / S]``
(uniform knots) and waypoint i sits at ``u = i / S`` (for :attr:`PathShape.BEZIER`, S = 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validation import FloatArray, as_float_array, as_poses
from . import _quat

__all__ = ["CartesianPath", "PathSamples", "PathShape", "Spacing"]

# Points per segment of the polyline that measures arc length (its length error is about
# (κ h)² / 24 relative, κ the curvature and h the chord: below 1e-5 for the paths of an arm).
_ARC_TABLE_POINTS = 129


class PathShape(Enum):
    """How a path joins its waypoints (see the module docstring)."""

    #: Piecewise cubic Bézier through every waypoint (C² positions, C¹ rotations). The default.
    CUBIC = "cubic"
    #: Straight segments and slerp between consecutive waypoints.
    LINEAR = "linear"
    #: One Bézier curve of degree M − 1 with the M waypoints as control points: passes through
    #: the first and the last only.
    BEZIER = "bezier"


class Spacing(Enum):
    """How samples are spread inside each segment."""

    #: Uniform in the segment's Bézier parameter.
    PARAMETER = "parameter"
    #: Uniform in the arc length of the position (orientation does not count), to about 1e-4
    #: of the spacing (the arc length is tabulated on a polyline per segment).
    ARC_LENGTH = "arc-length"


@dataclass(frozen=True)
class PathSamples:
    """Poses sampled along a :class:`CartesianPath`.

    Attributes
    ----------
    parameter : ndarray, (n,)
        The path parameter u ∈ [0, 1] of each sample, increasing.
    poses : ndarray, (n, 4, 4)
        ``T_base_tool`` at each sample.
    waypoint_samples : ndarray of int, (M,)
        The sample index of each waypoint, −1 for a waypoint the path does not pass through
        (the interior control points of :attr:`PathShape.BEZIER`).
    """

    parameter: FloatArray
    poses: FloatArray
    waypoint_samples: NDArray[np.intp]

    def __len__(self) -> int:
        return int(self.parameter.shape[0])


class CartesianPath:
    """A path of tool poses through waypoints (see the module docstring for the construction).

    Parameters
    ----------
    waypoints : array_like, (M, 4, 4)
        Poses ``T_base_tool``, M ≥ 2, in the robot's length unit.
    shape : PathShape, default CUBIC
        How the waypoints are joined.

    Attributes
    ----------
    waypoints : ndarray, (M, 4, 4)
        The waypoints (read-only copy).
    shape : PathShape
    n_segments : int
        S: M − 1, or 1 for :attr:`PathShape.BEZIER`.
    position_control : ndarray, (S, d + 1, 3)
        Bézier control points of the position, per segment (d = 3, 1 or M − 1).
    rotation_control : ndarray, (S, d + 1, 4)
        Control rotations of the quaternion curve, unit quaternions [w, x, y, z], per segment.

    Raises
    ------
    ValueError
        If ``waypoints`` is not (M, 4, 4) with M ≥ 2 rigid transforms, or ``shape`` is not a
        :class:`PathShape`.
    """

    def __init__(self, waypoints: ArrayLike, shape: PathShape = PathShape.CUBIC) -> None:
        if not isinstance(shape, PathShape):
            raise ValueError(f"shape must be a PathShape, got {shape!r}")
        T = as_poses(waypoints, "waypoints")
        if T.ndim != 3 or T.shape[0] < 2:
            raise ValueError(f"waypoints must have shape (M, 4, 4) with M >= 2, got {T.shape}")
        T = np.array(T, dtype=np.float64, copy=True)
        T.setflags(write=False)
        self.waypoints = T
        self.shape = shape
        positions = T[:, :3, 3]
        quaternions = _quat.align_signs(_quat.from_matrix(T[:, :3, :3]))
        if shape is PathShape.BEZIER:
            p_ctrl = positions[None]
            q_ctrl = quaternions[None]
        elif shape is PathShape.LINEAR:
            p_ctrl = np.stack([positions[:-1], positions[1:]], axis=1)
            q_ctrl = np.stack([quaternions[:-1], quaternions[1:]], axis=1)
        else:
            p_ctrl = _cubic_position_control(positions)
            q_ctrl = _cubic_rotation_control(quaternions)
        self.n_segments = int(p_ctrl.shape[0])
        self.position_control = _frozen(p_ctrl)
        self.rotation_control = _frozen(_quat.align_signs(q_ctrl))
        self._binomial = np.array(
            [math.comb(p_ctrl.shape[1] - 1, k) for k in range(p_ctrl.shape[1])], dtype=np.float64
        )

    @classmethod
    def from_xyz_fixed(
        cls, positions: ArrayLike, angles: ArrayLike, shape: PathShape = PathShape.CUBIC
    ) -> CartesianPath:
        """A path through poses given as rows of Table 3: positions and fixed-axis xyz angles.

        Parameters
        ----------
        positions : array_like, (M, 3)
            x, y, z in the robot's unit.
        angles : array_like, (M, 3)
            rx, ry, rz in radians, ``R = Rz(rz) · Ry(ry) · Rx(rx)`` (:mod:`screwik.poses`).
        shape : PathShape
        """
        from ..poses import pose_from_xyz_fixed

        return cls(pose_from_xyz_fixed(positions, angles), shape)

    # ------------------------------------------------------------------ evaluation

    def _evaluate(self, segment: NDArray[np.intp], t: FloatArray) -> FloatArray:
        """Poses (n, 4, 4) at local parameters t (n,) of the segments (n,)."""
        from ._evaluate import evaluate_poses

        T = np.empty((t.shape[0], 4, 4))
        evaluate_poses(
            self.position_control,
            self.rotation_control,
            self._binomial,
            np.ascontiguousarray(segment, dtype=np.int64),
            np.ascontiguousarray(t, dtype=np.float64),
            T,
        )
        return T

    def _locate(self, u: FloatArray) -> tuple[NDArray[np.intp], FloatArray]:
        scaled = u * self.n_segments
        segment = np.clip(np.floor(scaled), 0, self.n_segments - 1).astype(np.intp)
        return segment, scaled - segment

    def poses(self, u: ArrayLike) -> FloatArray:
        """The tool poses at path parameters u.

        Parameters
        ----------
        u : array_like, (...)
            Path parameters in [0, 1].

        Returns
        -------
        ndarray, (..., 4, 4)

        Raises
        ------
        ValueError
            If ``u`` holds NaN or lies outside [0, 1].
        """
        u_arr = as_float_array(u, "u")
        if np.any((u_arr < 0.0) | (u_arr > 1.0)):
            raise ValueError("u must lie in [0, 1]")
        flat = u_arr.reshape(-1)
        segment, t = self._locate(flat)
        return self._evaluate(segment, t).reshape(*u_arr.shape, 4, 4)

    # ------------------------------------------------------------------ arc length

    @cached_property
    def _arc_tables(self) -> tuple[FloatArray, FloatArray]:
        """The local parameter grid (G,) and cumulative arc length (S, G) of every segment."""
        t = np.linspace(0.0, 1.0, _ARC_TABLE_POINTS)
        segments = np.repeat(np.arange(self.n_segments), t.size)
        positions = self._evaluate(segments, np.tile(t, self.n_segments))[:, :3, 3]
        positions = positions.reshape(self.n_segments, t.size, 3)
        chords = np.linalg.norm(np.diff(positions, axis=1), axis=-1)
        cumulative = np.concatenate([np.zeros((self.n_segments, 1)), np.cumsum(chords, -1)], -1)
        return t, cumulative

    @property
    def segment_lengths(self) -> FloatArray:
        """(S,) arc length of each segment's position, in the robot's unit."""
        return self._arc_tables[1][:, -1].copy()

    @property
    def length(self) -> float:
        """Arc length of the whole path's position."""
        return float(self._arc_tables[1][:, -1].sum())

    # ------------------------------------------------------------------ sampling

    def sample(
        self,
        n: int | None = None,
        *,
        step: float | None = None,
        spacing: Spacing = Spacing.PARAMETER,
    ) -> PathSamples:
        """Sample the path at n points, or every ``step`` of arc length, through the waypoints.

        Every waypoint the path passes through is a sample. The intervals are shared among the
        segments in proportion to their parameter span (:attr:`Spacing.PARAMETER`, equal spans)
        or their arc length (:attr:`Spacing.ARC_LENGTH`), at least one each, by largest
        remainder; inside a segment they are uniform in its parameter or in arc length. With
        ``step``, segment s gets ``ceil(L_s / step)`` intervals.

        Parameters
        ----------
        n : int, optional
            Number of samples, at least S + 1 (55 for the paper's task).
        step : float, optional
            Largest arc length between samples, robot unit (instead of n).
        spacing : Spacing, default PARAMETER

        Returns
        -------
        PathSamples

        Raises
        ------
        ValueError
            If neither or both of n and step are given, n < S + 1, or step is not positive.
        """
        if not isinstance(spacing, Spacing):
            raise ValueError(f"spacing must be a Spacing, got {spacing!r}")
        S = self.n_segments
        if (n is None) == (step is None):
            raise ValueError("give exactly one of n (number of samples) and step (arc length)")
        if step is not None:
            if not (isinstance(step, (int, float)) and math.isfinite(step) and step > 0):
                raise ValueError(f"step must be a positive length, got {step!r}")
            counts = np.maximum(1, np.ceil(self.segment_lengths / step)).astype(np.intp)
        else:
            if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < S + 1:
                raise ValueError(f"n must be an integer >= {S + 1} (S + 1 for {S} segments)")
            if spacing is Spacing.ARC_LENGTH and self.length > 0.0:
                weights = self.segment_lengths
            else:
                weights = np.ones(S)
            counts = _share(int(n) - 1, weights)
        segment = np.repeat(np.arange(S), counts)
        k = np.concatenate([np.arange(c) for c in counts])
        local = k / np.repeat(counts, counts)
        if spacing is Spacing.ARC_LENGTH:
            local = self._arc_length_parameters(segment, local)
        segment = np.append(segment, S - 1)
        local = np.append(local, 1.0)
        poses = self._evaluate(segment, local)
        starts = np.concatenate([[0], np.cumsum(counts)])
        if self.shape is PathShape.BEZIER:
            waypoints = np.full(self.waypoints.shape[0], -1, dtype=np.intp)
            waypoints[0], waypoints[-1] = 0, starts[-1]
        else:
            waypoints = starts.astype(np.intp)
        parameter = (segment + local) / S
        return PathSamples(parameter=parameter, poses=poses, waypoint_samples=waypoints)

    def _arc_length_parameters(self, segment: NDArray[np.intp], fraction: FloatArray) -> FloatArray:
        """Local parameters at the given fractions of each segment's arc length."""
        grid, cumulative = self._arc_tables
        out = fraction.copy()
        for s in np.unique(segment):
            total = cumulative[s, -1]
            if total > 0.0:
                mask = segment == s
                out[mask] = np.interp(fraction[mask] * total, cumulative[s], grid)
        return out


def _share(intervals: int, weights: FloatArray) -> NDArray[np.intp]:
    """``intervals`` split among segments in proportion to ``weights``, each ≥ 1, largest
    remainder (ties to the first segment)."""
    ideal = intervals * weights / weights.sum()
    counts = np.maximum(1, np.floor(ideal)).astype(np.intp)
    while counts.sum() < intervals:
        counts[np.argmax(ideal - counts)] += 1
    while counts.sum() > intervals:
        shrinkable = np.where(counts > 1, ideal - counts, np.inf)
        counts[np.argmin(shrinkable)] -= 1
    return counts


def _cubic_position_control(positions: FloatArray) -> FloatArray:
    """Bézier control points (M − 1, 4, 3) of the natural cubic spline through the positions.

    With uniform knots and derivatives D_i at the waypoints, the spline's C² condition is
    ``D_{i−1} + 4 D_i + D_{i+1} = 3 (P_{i+1} − P_{i−1})``, with ``2 D_0 + D_1 = 3 (P_1 − P_0)``
    and ``D_{M−2} + 2 D_{M−1} = 3 (P_{M−1} − P_{M−2})`` at the free (natural) ends; segment i is
    the cubic Bézier ``P_i, P_i + D_i / 3, P_{i+1} − D_{i+1} / 3, P_{i+1}``.
    """
    M = positions.shape[0]
    A = np.zeros((M, M))
    rhs = np.zeros((M, 3))
    A[0, :2] = (2.0, 1.0)
    rhs[0] = 3.0 * (positions[1] - positions[0])
    A[-1, -2:] = (1.0, 2.0)
    rhs[-1] = 3.0 * (positions[-1] - positions[-2])
    for i in range(1, M - 1):
        A[i, i - 1 : i + 2] = (1.0, 4.0, 1.0)
        rhs[i] = 3.0 * (positions[i + 1] - positions[i - 1])
    D = np.linalg.solve(A, rhs)
    return np.stack(
        [positions[:-1], positions[:-1] + D[:-1] / 3.0, positions[1:] - D[1:] / 3.0, positions[1:]],
        axis=1,
    )


def _cubic_rotation_control(quaternions: FloatArray) -> FloatArray:
    """Control rotations (M − 1, 4, 4) of the C¹ quaternion Bézier spline through rotations.

    ``ω_i`` is the Catmull–Rom tangent (rotation vector per unit of segment parameter, in the
    body frame), the mean of ``log(R_{i−1}ᵀ R_i)`` and ``log(R_iᵀ R_{i+1})`` (one-sided at the
    ends); segment i has controls ``R_i, R_i exp(ω_i / 3), R_{i+1} exp(−ω_{i+1} / 3), R_{i+1}``,
    so both segments meeting at a waypoint leave it with the angular velocity ω_i. Computed on
    unit quaternions ``quaternions`` (M, 4).
    """
    steps = _quat.log(_quat.multiply(_quat.conjugate(quaternions[:-1]), quaternions[1:]))
    tangents = np.empty((quaternions.shape[0], 3))
    tangents[0] = steps[0]
    tangents[-1] = steps[-1]
    tangents[1:-1] = 0.5 * (steps[:-1] + steps[1:])
    after = _quat.multiply(quaternions[:-1], _quat.exp(tangents[:-1] / 3.0))
    before = _quat.multiply(quaternions[1:], _quat.exp(-tangents[1:] / 3.0))
    return np.stack([quaternions[:-1], after, before, quaternions[1:]], axis=1)


def _frozen(a: FloatArray) -> FloatArray:
    out = np.array(a, dtype=np.float64, copy=True)
    out.setflags(write=False)
    return out
