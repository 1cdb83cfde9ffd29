"""IK along a path: the paper's task, singularities, ±π, the workspace's edge, joint limits.

References: the paper's task (Table 3, 55 points, eq. (27)) and its example joints; joint paths
built here (poses = FK of known joints), so the expected configuration, the singular point and the
limit crossing are known in advance; the GSK-RB20's reach from its parameters (NOTES.md:
a2 = 650, a3 = 192, d2 = 730 mm, shoulder at (d1, 0, a1) = (190, 0, 585) mm).
"""

from __future__ import annotations

import numpy as np
import pytest

from screwik import catalog
from screwik.paper import PAPER_JOINTS_DEG, PAPER_TRAJECTORY_POINTS, paper_task, paper_waypoints
from screwik.tolerances import FK_CHECK_RTOL
from screwik.trajectory import (
    CartesianPath,
    PathEvent,
    TimeLaw,
    follow,
    joint_rates,
)


@pytest.fixture(scope="module")
def gsk():
    return catalog.load("gsk-rb20")


def test_the_papers_task_is_followed_exactly_without_a_branch_change(gsk) -> None:
    _, samples, result = paper_task(gsk)
    assert len(result) == PAPER_TRAJECTORY_POINTS == 55
    assert result.solved.all()
    assert np.all(result.position_error <= FK_CHECK_RTOL * gsk.length_scale)
    assert np.all(result.rotation_error <= FK_CHECK_RTOL)
    np.testing.assert_allclose(gsk.fk(result.q), samples.poses, atol=1e-12)
    assert not result.branch_change.any() and result.followed
    assert not result.out_of_reach.any() and not result.joint_limit.any()
    # the start is the home configuration, where axes 4 and 6 are aligned (θ5 = 0): singular
    assert [(e.index, e.event) for e in result.events()] == [(0, PathEvent.SINGULAR)]
    # the largest joint step is what the joints do, and nothing jumps
    step, at, joint = result.largest_step()
    assert step == pytest.approx(np.max(np.abs(np.diff(result.q, axis=0))))
    assert step < np.deg2rad(20.0)
    print(f"largest joint step: {np.rad2deg(step):.2f} deg, joint {joint + 1}, point {at}")
    # pose 3 (clamping) is the paper's numerical example: its joints, but for Table 3's
    # z = 937.32 against eq. (23)'s 937.22 (0.1 mm, a typo)
    q3 = np.rad2deg(result.q[samples.waypoint_samples[2]])
    np.testing.assert_allclose(q3, PAPER_JOINTS_DEG, atol=0.05)


def test_ik_of_all_path_poses_is_one_batched_call(gsk) -> None:
    calls: list[tuple[int, ...]] = []

    class Counting:
        length_scale = gsk.length_scale
        joint_limits = gsk.joint_limits
        fk = staticmethod(gsk.fk)
        jacobian = staticmethod(gsk.jacobian)

        @staticmethod
        def ik(T, seed=None):
            calls.append(np.shape(T))
            return gsk.ik(T, seed)

    samples = CartesianPath(paper_waypoints()).sample(55)
    follow(Counting(), samples, start=np.zeros(6))
    assert calls[0] == (55, 4, 4)
    assert calls[1:] == [(4, 4)]  # the singular start, solved again with the start as seed


def joint_path_poses(robot, q: np.ndarray) -> np.ndarray:
    return robot.fk(q)


def test_a_path_through_the_wrist_singularity_is_followed_without_a_jump(gsk) -> None:
    n = 41
    s = np.linspace(0.0, 1.0, n)
    q_true = np.stack(
        [0.2 + 0.3 * s, 0.1 + 0.2 * s, 0.3 - 0.2 * s, 0.5 + 0.4 * s, 0.3 - 0.6 * s, 0.2 + s],
        axis=-1,
    )  # θ5 crosses 0 at s = 0.5, the sample 20
    result = follow(gsk, gsk.fk(q_true), start=q_true[0])
    assert result.solved.all() and not result.branch_change.any()
    true_step = np.abs(np.diff(q_true, axis=0)).max()
    assert result.largest_step()[0] <= 2.5 * true_step
    others = np.arange(n) != 20
    np.testing.assert_allclose(result.q[others], q_true[others], atol=1e-9)
    # at the singular sample θ4 is kept from the point before, θ4 + θ6 is what the pose fixes
    assert result.q[20, 3] == pytest.approx(result.q[19, 3], abs=1e-12)
    assert result.q[20, 3] + result.q[20, 5] == pytest.approx(q_true[20, 3] + q_true[20, 5])
    assert np.flatnonzero(result.singular).tolist() == [20]


def test_a_singularity_crossed_between_samples_is_reported_after_it(gsk) -> None:
    n = 40  # θ5 = 0.3 - 0.6 s changes sign between samples 19 and 20, never 0 at a sample
    s = np.linspace(0.0, 1.0, n)
    q_true = np.stack(
        [0.2 + 0.3 * s, 0.1 + 0.2 * s, 0.3 - 0.2 * s, 0.5 + 0.4 * s, 0.3 - 0.6 * s, 0.2 + s],
        axis=-1,
    )
    result = follow(gsk, gsk.fk(q_true), start=q_true[0])
    np.testing.assert_allclose(result.q, q_true, atol=1e-9)
    assert np.flatnonzero(result.singular).tolist() == [20]
    assert not result.branch_change.any()


@pytest.mark.parametrize("name", ["gsk-rb20", "abb-irb2400"])
def test_a_path_through_pi_on_joint_6_stays_continuous(name: str) -> None:
    robot = catalog.load(name)
    n = 31
    s = np.linspace(0.0, 1.0, n)
    q_true = np.stack(
        [0.1 * s, 0.2 + 0.1 * s, 0.1 * s, 0.3 + 0 * s, 0.8 + 0 * s, np.deg2rad(170 + 20 * s)],
        axis=-1,
    )
    result = follow(robot, robot.fk(q_true), start=q_true[0])
    assert result.solved.all() and not result.branch_change.any() and not result.events()
    np.testing.assert_allclose(result.q, q_true, atol=1e-9)  # 190°, not -170°
    assert result.largest_step()[0] == pytest.approx(np.deg2rad(20 / 30), rel=1e-6)


def test_leaving_the_workspace_is_reported_at_the_first_pose_out_of_reach(gsk) -> None:
    # The tool at home orientation moves along +x at the wrist's height: the wrist centre
    # (132 mm behind the tool) leaves the shoulder's reach a2 + |(a3, d2)| at a known x.
    x_tool = np.linspace(1.052, 1.60, 60)
    poses = np.tile(np.eye(4), (60, 1, 1))
    poses[:, 0, 3] = x_tool
    poses[:, 2, 3] = 1.427
    wrist = np.stack([x_tool - 0.132, np.zeros(60), np.full(60, 1.427)], axis=-1)
    reach = 0.650 + np.hypot(0.192, 0.730)
    beyond = np.linalg.norm(wrist - [0.190, 0.0, 0.585], axis=-1) > reach
    first = int(np.argmax(beyond))
    assert 0 < first < 59
    result = follow(gsk, poses, start=np.zeros(6))
    np.testing.assert_array_equal(result.out_of_reach, beyond)
    np.testing.assert_array_equal(result.solved, ~beyond)
    kinds = [e.event for e in result.events() if e.index == first]
    assert PathEvent.OUT_OF_REACH in kinds
    # out there the arm is stretched towards the target: the closest configuration
    assert np.all(result.position_error[beyond] > 0) and np.all(np.isfinite(result.q))


def test_a_joint_limit_is_reported_where_the_branch_crosses_it_and_never_violated() -> None:
    puma = catalog.load("puma560")  # joint 1 limited to ±160°
    n = 36
    theta1 = np.deg2rad(np.linspace(140.0, 175.0, n))
    q_true = np.tile(np.deg2rad([0.0, 30.0, -60.0, 20.0, 40.0, 10.0]), (n, 1))
    q_true[:, 0] = theta1
    result = follow(puma, puma.fk(q_true), start=q_true[0])
    first = int(np.argmax(theta1 > np.deg2rad(160.0)))
    assert np.flatnonzero(result.joint_limit)[0] == first
    np.testing.assert_allclose(result.q[:first], q_true[:first], atol=1e-9)
    limits = puma.joint_limits
    inside = ~np.isnan(result.q[:, 0])
    assert np.all(result.q[inside] >= limits[:, 0]) and np.all(result.q[inside] <= limits[:, 1])
    # whatever the point then takes is another branch: reported, not silent
    assert result.branch_change[first] or result.no_solution[first]
    assert not result.followed


def test_start_and_seed_are_checked(gsk) -> None:
    poses = paper_waypoints()
    with pytest.raises(ValueError, match="start does not reach the first pose"):
        follow(gsk, poses, start=np.full(6, 0.3))
    with pytest.raises(ValueError, match="not both"):
        follow(gsk, poses, start=np.zeros(6), seed=np.zeros(6))
    with pytest.raises(ValueError, match=r"path poses must have shape \(N, 4, 4\)"):
        follow(gsk, np.eye(4))
    with pytest.raises(ValueError, match="weights"):
        follow(gsk, poses, weights=[1.0, 2.0])
    seeded = follow(gsk, poses, seed=np.zeros(6))
    assert seeded.slot[0] >= 0


def test_joint_rates_follow_the_chain_rule() -> None:
    n = 101
    sigma = np.linspace(0.0, 1.0, n)
    a = np.array([1.0, -2.0, 0.5, 0.0, 3.0, 1.5])
    q = a * sigma[:, None] ** 2  # q(σ) = a σ²: second differences are exact
    rates = joint_rates(q, 2.0, TimeLaw.LINEAR)
    np.testing.assert_allclose(rates.time, 2.0 * sigma)
    np.testing.assert_allclose(rates.velocity, 2 * a * sigma[:, None] / 2.0, atol=1e-12)
    np.testing.assert_allclose(rates.acceleration, np.tile(2 * a / 4.0, (n, 1)), atol=1e-9)
    np.testing.assert_allclose(rates.max_velocity, np.abs(a), atol=1e-12)
    linear = joint_rates(a * sigma[:, None], 4.0, TimeLaw.QUINTIC)
    tau = linear.time / 4.0
    speed = 30 * tau**2 * (1 - tau) ** 2 / 4.0  # dσ/dt of 10τ³ − 15τ⁴ + 6τ⁵
    np.testing.assert_allclose(linear.velocity, a * speed[:, None], atol=1e-12)
    np.testing.assert_allclose(linear.max_velocity, np.abs(a) * 1.875 / 4.0, rtol=1e-3)
    assert np.all(np.abs(linear.velocity[[0, -1]]) < 1e-20)  # rest to rest
    with pytest.raises(ValueError, match="positive"):
        joint_rates(q, 0.0)
    with pytest.raises(ValueError, match="N >= 3"):
        joint_rates(q[:2], 1.0)


def test_long_paths_are_solved_in_chunks_under_a_progress_bar(
    gsk, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import builtins

    from screwik.trajectory import joint_path

    samples = CartesianPath(paper_waypoints()).sample(55)
    plain = follow(gsk, samples, start=np.zeros(6))
    monkeypatch.setattr(joint_path, "PROGRESS_CHUNK", 10)  # "long" = more than 10 poses here
    chunked = follow(gsk, samples, start=np.zeros(6), progress=True)
    np.testing.assert_array_equal(chunked.q, plain.q)
    np.testing.assert_array_equal(chunked.slot, plain.slot)
    err = capsys.readouterr().err  # tqdm is in the test extra: the bar must have been drawn
    assert "IK:" in err and "/55" in err  # the bar was shown (and cleared: leave=False)
    real_import = builtins.__import__

    def no_tqdm(name: str, *args: object, **kwargs: object) -> object:
        if name == "tqdm":
            raise ImportError("No module named 'tqdm'")
        return real_import(name, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(builtins, "__import__", no_tqdm)  # without the extra: no bar, same result
    quiet = follow(gsk, samples, start=np.zeros(6), progress=True)
    np.testing.assert_array_equal(quiet.q, plain.q)
    assert capsys.readouterr().err == ""
