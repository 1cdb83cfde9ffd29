"""Cartesian paths: through the waypoints, continuity, orientation on SO(3), sampling, errors.

References: the paper's Table 3 (``screwik.paper``); derivatives and arc lengths are measured by
finite differences here, independently of the path's own formulas.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from screwik.paper import paper_waypoints
from screwik.poses import pose_from_xyz_fixed
from screwik.trajectory import CartesianPath, PathShape, Spacing, _quat


def rotation_angle(R: np.ndarray) -> np.ndarray:
    cos = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    return np.arccos(cos)


@pytest.mark.parametrize("shape", [PathShape.CUBIC, PathShape.LINEAR])
def test_paths_pass_through_every_waypoint(shape: PathShape) -> None:
    waypoints = paper_waypoints()
    samples = CartesianPath(waypoints, shape).sample(55)
    assert len(samples) == 55
    np.testing.assert_array_equal(samples.waypoint_samples, [0, 11, 22, 33, 44, 54])
    np.testing.assert_allclose(samples.poses[samples.waypoint_samples], waypoints, atol=1e-15)
    np.testing.assert_allclose(samples.parameter[samples.waypoint_samples], np.arange(6) / 5)
    assert np.all(np.diff(samples.parameter) > 0)


def test_one_bezier_curve_misses_the_clamping_pose() -> None:
    """Why the paper's curve is piecewise: one degree-5 curve with Table 3 as control points
    stays far from pose 3 (clamping the workpiece)."""
    waypoints = paper_waypoints()
    path = CartesianPath(waypoints, PathShape.BEZIER)
    dense = path.poses(np.linspace(0.0, 1.0, 4001))
    distance = np.linalg.norm(dense[:, :3, 3] - waypoints[2, :3, 3], axis=-1).min()
    assert distance > 0.2  # metres
    np.testing.assert_allclose(dense[[0, -1]], waypoints[[0, -1]], atol=1e-15)
    # its midpoint is the Bernstein mean of the control points: Σ C(5, k) P_k / 2⁵
    mid = sum(math.comb(5, k) * waypoints[k, :3, 3] for k in range(6)) / 32
    np.testing.assert_allclose(path.poses(0.5)[:3, 3], mid, atol=1e-15)
    samples = path.sample(55)
    np.testing.assert_array_equal(samples.waypoint_samples, [0, -1, -1, -1, -1, 54])


def finite_derivatives(path: CartesianPath, u: float, side: float, h: float = 1e-4):
    """One-sided first and second derivatives of the position, and the body angular velocity,
    at u from the left (side = -1) or the right (+1), by finite differences."""
    us = u + side * h * np.array([0.0, 1.0, 2.0])
    T = path.poses(us)
    p = T[:, :3, 3]
    d1 = side * (-3 * p[0] + 4 * p[1] - p[2]) / (2 * h)
    d2 = (p[0] - 2 * p[1] + p[2]) / h**2
    R0, R1 = T[0, :3, :3], T[1, :3, :3]
    from screwik.lie import log_so3

    omega = side * log_so3(R0.T @ R1) / h
    return d1, d2, omega


def test_cubic_path_is_c2_in_position_and_c1_in_rotation_at_the_waypoints() -> None:
    path = CartesianPath(paper_waypoints(), PathShape.CUBIC)
    for i in range(1, 5):
        u = i / 5
        left = finite_derivatives(path, u, -1.0)
        right = finite_derivatives(path, u, +1.0)
        np.testing.assert_allclose(left[0], right[0], rtol=1e-4, atol=1e-4)  # velocity
        np.testing.assert_allclose(left[1], right[1], rtol=2e-2, atol=0.5)  # acceleration
        np.testing.assert_allclose(left[2], right[2], rtol=1e-3, atol=1e-2)  # angular velocity
    linear = CartesianPath(paper_waypoints(), PathShape.LINEAR)
    left, right = finite_derivatives(linear, 0.4, -1.0), finite_derivatives(linear, 0.4, 1.0)
    assert np.linalg.norm(left[0] - right[0]) > 0.1  # straight segments have corners


def test_rotations_stay_rotations_and_slerp_takes_the_shorter_arc() -> None:
    angles = np.deg2rad([[0.0, 0.0, 0.0], [0.0, 0.0, 170.0], [0.0, 0.0, -170.0]])
    waypoints = pose_from_xyz_fixed(np.zeros((3, 3)), angles)
    path = CartesianPath(waypoints, PathShape.LINEAR)
    # first segment: 0 -> 170° about z, its middle is 85°; second: 170° -> -170° the short way
    # (through 180°, 20° in all), its middle is 180°
    np.testing.assert_allclose(rotation_angle(path.poses(0.25)[:3, :3]), np.deg2rad(85.0))
    np.testing.assert_allclose(rotation_angle(path.poses(0.75)[:3, :3]), np.pi, atol=1e-7)
    for shape in PathShape:
        R = CartesianPath(paper_waypoints(), shape).poses(np.linspace(0, 1, 301))[:, :3, :3]
        err = np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max()
        assert err < 1e-14 and np.all(np.linalg.det(R) > 0)


def test_arc_length_spacing_is_uniform_inside_each_segment() -> None:
    path = CartesianPath(paper_waypoints(), PathShape.CUBIC)
    samples = path.sample(55, spacing=Spacing.ARC_LENGTH)
    u = samples.parameter
    fine = u[:-1, None] + (u[1:] - u[:-1])[:, None] * np.linspace(0.0, 1.0, 201)
    dense_p = path.poses(np.clip(fine, 0.0, 1.0))[..., :3, 3]  # (54, 201, 3)
    arcs = np.linalg.norm(np.diff(dense_p, axis=1), axis=-1).sum(axis=1)
    bounds = samples.waypoint_samples
    counts = np.diff(bounds)
    # intervals shared in proportion to the segment lengths (largest remainder)
    ideal = 54 * path.segment_lengths / path.length
    assert np.all(np.abs(counts - ideal) < 1.0) and counts.sum() == 54
    for s in range(5):
        inside = arcs[bounds[s] : bounds[s + 1]]
        np.testing.assert_allclose(inside, inside.mean(), rtol=5e-4)  # the table: ~1e-4
    # the length itself, against a dense polyline measured here
    dense = path.poses(np.linspace(0, 1, 20001))[:, :3, 3]
    reference = np.linalg.norm(np.diff(dense, axis=0), axis=-1).sum()
    assert path.length == pytest.approx(reference, rel=1e-5)


def test_sampling_by_step_keeps_every_chord_below_the_step() -> None:
    path = CartesianPath(paper_waypoints(), PathShape.CUBIC)
    samples = path.sample(step=0.02, spacing=Spacing.ARC_LENGTH)
    chords = np.linalg.norm(np.diff(samples.poses[:, :3, 3], axis=0), axis=-1)
    assert chords.max() <= 0.02
    assert len(samples) == 1 + int(np.sum(np.ceil(path.segment_lengths / 0.02)))


def test_two_waypoints_give_a_straight_line_and_a_slerp() -> None:
    angles = np.deg2rad([[10.0, 20.0, 30.0], [-40.0, 50.0, 100.0]])
    waypoints = pose_from_xyz_fixed([[0.1, 0.2, 0.3], [0.5, -0.2, 0.9]], angles)
    for shape in PathShape:
        path = CartesianPath(waypoints, shape)
        T = path.poses(np.linspace(0.0, 1.0, 11))
        np.testing.assert_allclose(
            T[:, :3, 3], np.linspace(waypoints[0, :3, 3], waypoints[1, :3, 3], 11), atol=1e-15
        )
        from screwik.lie import exp_so3, log_so3

        R0, R1 = waypoints[0, :3, :3], waypoints[1, :3, :3]  # the geodesic R0 exp(t log(R0ᵀ R1))
        expected = R0 @ exp_so3(np.linspace(0.0, 1.0, 11)[:, None] * log_so3(R0.T @ R1))
        np.testing.assert_allclose(T[:, :3, :3], expected, atol=1e-14)


def test_quaternion_round_trip_for_every_pivot() -> None:
    rng = np.random.default_rng(3)
    rotvec = rng.normal(size=(500, 3))
    rotvec *= rng.uniform(0, np.pi, size=(500, 1)) / np.linalg.norm(rotvec, axis=-1, keepdims=True)
    from screwik.lie import exp_so3

    R = exp_so3(rotvec)
    R = np.concatenate([R, np.diag([1.0, -1.0, -1.0])[None], np.diag([-1.0, -1.0, 1.0])[None]])
    q = _quat.from_matrix(R)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-15)
    assert np.all(q[:, 0] >= 0.0)
    np.testing.assert_allclose(exp_so3(_quat.log(q)), R, atol=1e-14)  # every pivot, π turns
    np.testing.assert_allclose(_quat.log(q[:500]), rotvec, atol=1e-12)


@pytest.mark.parametrize(
    ("waypoints", "message"),
    [
        (np.eye(4)[None], "M >= 2"),
        (np.zeros((3, 4, 4)), "bottom row"),
        (np.tile(np.eye(4), (2, 1, 1)) * [[1], [1], [1], [1]] * 2.0, "bottom row"),
        (np.eye(4), "M >= 2"),
    ],
)
def test_bad_waypoints_are_refused(waypoints: np.ndarray, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        CartesianPath(waypoints)


def test_bad_sampling_arguments_are_refused() -> None:
    path = CartesianPath(paper_waypoints())
    with pytest.raises(ValueError, match="n must be an integer >= 6"):
        path.sample(5)
    with pytest.raises(ValueError, match="exactly one"):
        path.sample(55, step=0.1)
    with pytest.raises(ValueError, match="exactly one"):
        path.sample()
    with pytest.raises(ValueError, match="positive"):
        path.sample(step=-1.0)
    with pytest.raises(ValueError, match="u must lie in"):
        path.poses(1.5)
    with pytest.raises(ValueError, match="shape must be a PathShape"):
        CartesianPath(paper_waypoints(), "cubic")  # type: ignore[arg-type]
