"""Extreme but accepted inputs never give a valid NaN; absurd ones are refused by a stated rule.

The rule (tolerances.MAX_DISTANCE_RATIO, screwik._target): a target farther than 1e6 × the
robot's length scale from its base origin is refused with a ValueError that points at the unit
of length. Everything closer is answered: exact where reachable, least squares otherwise, and
every valid slot finite. Property-based (hypothesis): random orientations, distances from 1e-3
to 0.999e6 length scales, arms in metres, millimetres, and scaled to 1e-6 and 1e6, and a
calibrated arm (the refined path).

The issue's own pose (T[0, 3] = 1e155 on the GSK-RB20: 8 solutions flagged exact, all NaN, on
5da21c4) is tests/test_input_validation.py::test_issue_pose_1e155_is_refused_not_nan.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from closed_form_checks import fk_errors
from screwik import Robot, catalog
from screwik.tolerances import FK_CHECK_RTOL, MAX_DISTANCE_RATIO


def _calibrated() -> Robot:
    robot = catalog.load("gsk-rb20")
    axes = robot.axes.copy()
    axes[1] += np.array([2e-6, -1e-6, 0.0])
    return Robot.from_poe(axes / np.linalg.norm(axes, axis=1)[:, None], robot.points, robot.home)


ROBOTS = {
    "gsk-rb20": lambda: catalog.load("gsk-rb20"),
    "puma560-mm": lambda: catalog.load("puma560").in_unit("mm"),
    "abb-irb2400-tiny": lambda: catalog.load("abb-irb2400").scaled(1e-6),
    "kuka-kr6-huge": lambda: catalog.load("kuka-kr6-r700-sixx").scaled(1e6),
    "gsk-rb20-calibrated": _calibrated,
}
_CACHE: dict[str, Robot] = {}


def robot_named(name: str) -> Robot:
    if name not in _CACHE:
        _CACHE[name] = ROBOTS[name]()
    return _CACHE[name]


def rotation(quaternion: np.ndarray) -> np.ndarray:
    """The rotation of a (non-zero) quaternion (w, x, y, z), normalised."""
    w, x, y, z = quaternion / np.linalg.norm(quaternion)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


unit_floats = st.floats(-1.0, 1.0, allow_nan=False)
vectors = st.tuples(unit_floats, unit_floats, unit_floats).filter(
    lambda v: np.linalg.norm(v) > 1e-3
)
quaternions = st.tuples(unit_floats, unit_floats, unit_floats, unit_floats).filter(
    lambda v: np.linalg.norm(v) > 1e-3
)


@given(
    name=st.sampled_from(sorted(ROBOTS)),
    quaternion=quaternions,
    direction=vectors,
    log_distance=st.one_of(
        st.floats(-3.0, np.log10(0.999 * MAX_DISTANCE_RATIO)),
        st.sampled_from([np.log10(0.999 * MAX_DISTANCE_RATIO), 0.0, 6.0 - 1e-9]),
    ),
)
def test_accepted_extreme_poses_are_finite_wherever_valid(
    name: str, quaternion: tuple, direction: tuple, log_distance: float
) -> None:
    robot = robot_named(name)
    L = robot.length_scale
    T = np.eye(4)
    T[:3, :3] = rotation(np.array(quaternion))
    distance = 10.0**log_distance
    T[:3, 3] = distance * L * np.array(direction) / np.linalg.norm(direction)
    sol = robot.ik(T)
    assert sol.valid.any()
    assert np.all(np.isfinite(sol.q[sol.valid]))
    assert np.all(np.isnan(sol.q[~sol.valid]))
    pos, ang = fk_errors(robot, sol, T)
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL
    if distance > 10.0:  # beyond any arm's reach
        assert not sol.exact.any()


@pytest.mark.parametrize("name", sorted(ROBOTS))
@pytest.mark.parametrize("factor", [1.001, 10.0, 1e149])
def test_poses_beyond_the_distance_ratio_are_refused(name: str, factor: float) -> None:
    robot = robot_named(name)
    T = robot.fk(np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]))
    T[:3, 3] *= factor * MAX_DISTANCE_RATIO * robot.length_scale / np.linalg.norm(T[:3, 3])
    with pytest.raises(ValueError, match=r"^T is more than 1e\+06 times the robot's length scale"):
        robot.ik(T)
    batch = np.stack([robot.fk(np.zeros(6)), T])
    with pytest.raises(ValueError, match=r"^T at index \(1,\) is more than"):
        robot.ik(batch)


@given(q=st.lists(st.floats(-1e15, 1e15, allow_nan=False), min_size=6, max_size=6))
def test_huge_joint_angles_give_rigid_finite_poses(q: list[float]) -> None:
    """fk and jacobian of any finite angles (up to 1e15 rad) are finite, and the pose rigid."""
    robot = robot_named("gsk-rb20")
    T = robot.fk(np.array(q))
    assert np.all(np.isfinite(T)) and np.all(np.isfinite(robot.jacobian(np.array(q))))
    np.testing.assert_allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), rtol=0, atol=1e-13)
