"""Choosing solutions: eq. (27) of the paper, 2π representatives and joint limits.

Regression tests of the two defects of issue 8 (a nearest solution outside the limits it was
filtered by; within_limits moving angles by a full turn), and checks of the separable pick of
``nearest`` against a brute-force search over the expanded representatives (numpy, independent of
the compiled kernel).
"""

from __future__ import annotations

import numpy as np
import pytest

from screwik import catalog
from screwik.solutions import IKSolutions

TWO_PI = 2.0 * np.pi


def brute_force_nearest(
    sols: IKSolutions, ref: np.ndarray, weights: np.ndarray | None = None
) -> tuple[float, int]:
    """The least eq. (27) cost over every slot of ``sols.q`` (no wrapping), exact slots first."""
    w = np.ones(6) if weights is None else weights
    cost = np.sum(w * (sols.q - ref) ** 2, axis=-1)
    pool = sols.exact if np.any(sols.exact) else sols.valid
    cost = np.where(pool, cost, np.inf)
    return float(np.min(cost)), int(np.argmin(cost))


def test_puma_nearest_never_leaves_the_limits_it_was_filtered_by() -> None:
    """Issue 8: joint 1 came back as 205° although the Puma's limit is ±160°.

    The pose of q1 = −155° asked with a reference q1 = 150° (both inside ±160°): unwrapping the
    difference to within π of the reference gave −155° + 360° = 205°.
    """
    robot = catalog.load("puma560")
    lower, upper = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    q = np.deg2rad([-155.0, 30.0, -60.0, 20.0, 40.0, 10.0])
    ref = np.deg2rad([150.0, 30.0, -60.0, 20.0, 40.0, 10.0])
    sols = robot.ik(robot.fk(q)).within_limits(robot.joint_limits)
    chosen, index = sols.nearest(ref)
    assert np.all(chosen >= lower) and np.all(chosen <= upper), np.rad2deg(chosen)
    np.testing.assert_allclose(chosen, sols.q[index], atol=1e-12)
    cost, _ = brute_force_nearest(sols, ref)
    assert np.sum((chosen - ref) ** 2) == pytest.approx(cost, abs=1e-12)


def test_puma_nearest_inside_limits_matches_brute_force_on_random_references() -> None:
    robot = catalog.load("puma560")
    limits = robot.joint_limits
    rng = np.random.default_rng(8)
    q = rng.uniform(limits[:, 0], limits[:, 1], size=(40, 6))
    ref = rng.uniform(limits[:, 0], limits[:, 1], size=(40, 6))
    from screwik.solutions import IKSolutionsWithinLimits

    sols = robot.ik(robot.fk(q), within_limits=True)
    assert isinstance(sols, IKSolutionsWithinLimits)
    chosen, index = sols.nearest(ref)  # batched: one reference per pose
    assert chosen.shape == (40, 6) and index.shape == (40,)
    for m in range(40):
        one = IKSolutions._from_kernel(sols.q[m], sols.flags[:, m], 0.0)
        cost, _ = brute_force_nearest(one, ref[m])
        if index[m] < 0:
            assert not np.any(one.valid)
            continue
        assert np.all(chosen[m] >= limits[:, 0]) and np.all(chosen[m] <= limits[:, 1])
        np.testing.assert_allclose(chosen[m], sols.q[m, index[m]], atol=1e-12)
        assert np.sum((chosen[m] - ref[m]) ** 2) == pytest.approx(cost, abs=1e-9)


def test_abb_wrist_angle_keeps_its_own_turn() -> None:
    """Issue 8: θ6 = −11.46° became −371.46° (the lowest 2π shift ≥ −400°)."""
    robot = catalog.load("abb-irb2400")
    q = np.deg2rad([10.0, 20.0, 10.0, 30.0, 40.0, -11.46])
    sols = robot.ik(robot.fk(q)).within_limits(robot.joint_limits)
    theta6 = np.rad2deg(sols.q[sols.exact][:, 5])
    for expected in (-371.46, -11.46, 348.54):  # all three turns of the original branch
        assert np.min(np.abs(theta6 - expected)) < 1e-9
    chosen, index = sols.nearest(q)
    np.testing.assert_allclose(chosen, q, atol=1e-12)
    np.testing.assert_allclose(sols.q[index], q, atol=1e-12)
    # ±180° spans a turn exactly (θ = ±180° are both inside), ±200° and ±400° more than one
    assert sols.representatives == (2, 1, 1, 2, 1, 3)  # type: ignore[attr-defined]


def test_two_pi_limits_keep_every_angle_as_it_is() -> None:
    """Issue 8: with the UR5's ±2π limits the old filter moved every angle by a turn."""
    limits = catalog.load("ur5").joint_limits
    rng = np.random.default_rng(5)
    q = rng.uniform(-np.pi, np.pi, size=(8, 6))
    valid = np.ones(8, dtype=bool)
    no = np.zeros(8, dtype=bool)
    sols = IKSolutions(q, valid, no, no).within_limits(limits)
    M = 3**6  # ⌊4π / 2π⌋ + 1 = 3 representatives at most per joint
    for k in range(8):  # the original angles are among the representatives of branch k
        block = sols.q[k * M : (k + 1) * M]
        assert np.any(np.all(np.abs(block - q[k]) < 1e-15, axis=-1))
        rows = block[~np.isnan(block[:, 0])]
        assert len(rows) == 2**6  # each angle in (−π, π] has exactly two turns inside ±2π
        assert np.all(rows >= -TWO_PI) and np.all(rows <= TWO_PI)
    chosen, index = sols.nearest(q[3])
    np.testing.assert_allclose(chosen, q[3], atol=1e-15)
    assert index // M == 3


def test_all_four_flags_survive_the_expansion() -> None:
    q = np.zeros((4, 6))
    q[:, 5] = [0.1, 0.2, 0.3, 3.0]
    valid = np.array([True, True, True, True])
    ls = np.array([False, True, False, False])
    singular = np.array([False, False, True, False])
    unconverged = np.array([True, False, False, False])
    limits = np.tile([-1.0, 1.0], (6, 1))
    limits[5] = [-4.0, 4.0]  # joint 6 spans 8 rad: two representatives
    sols = IKSolutions(q, valid, ls, singular, unconverged).within_limits(limits)
    M = 2
    for k in range(4):
        block = slice(k * M, (k + 1) * M)
        present = sols.valid[block]
        assert present.any()
        np.testing.assert_array_equal(sols.least_squares[block], present & ls[k])
        np.testing.assert_array_equal(sols.singular[block], present & singular[k])
        np.testing.assert_array_equal(sols.unconverged[block], present & unconverged[k])
    # q6 = 3.0 and 3.0 - 2π = -3.28 both fit [-4, 4]; 0.1 + 2π = 6.38 does not
    np.testing.assert_allclose(sols.q[6:8, 5], [3.0 - TWO_PI, 3.0])
    assert np.isnan(sols.q[1, 5]) and not sols.valid[1]


def test_weights_change_the_choice_as_eq27_says() -> None:
    q = np.zeros((2, 6))
    q[0, 0] = 0.3  # branch 0 moves joint 1 by 0.3
    q[1, 4] = 0.2  # branch 1 moves joint 5 by 0.2
    sols = IKSolutions(q, np.ones(2, bool), np.zeros(2, bool), np.zeros(2, bool))
    assert int(sols.nearest(np.zeros(6))[1]) == 1
    heavy_wrist = np.array([1.0, 1.0, 1.0, 1.0, 10.0, 1.0])  # 10·0.04 > 0.09
    assert int(sols.nearest(np.zeros(6), weights=heavy_wrist)[1]) == 0
    with pytest.raises(ValueError, match="non-negative"):
        sols.nearest(np.zeros(6), weights=-np.ones(6))
    with pytest.raises(ValueError, match="weights must have shape"):
        sols.nearest(np.zeros(6), weights=np.ones(5))


def test_nearest_without_limits_unwraps_through_pi() -> None:
    q = np.zeros((1, 6))
    q[0, 5] = -np.pi + 0.01  # just past −π, wrapped
    sols = IKSolutions(q, np.ones(1, bool), np.zeros(1, bool), np.zeros(1, bool))
    ref = np.zeros(6)
    ref[5] = np.pi - 0.01
    chosen, _ = sols.nearest(ref)
    assert chosen[5] == pytest.approx(np.pi + 0.01, abs=1e-15)


def test_nearest_broadcasts_references_over_a_batch_shape() -> None:
    robot = catalog.load("puma560")
    rng = np.random.default_rng(2)
    q = rng.uniform(-0.7, 0.7, size=(3, 1, 2, 1, 6))  # inside the Puma's limits
    sols = robot.ik(robot.fk(q), within_limits=True)
    chosen, index = sols.nearest(q)
    assert chosen.shape == (3, 1, 2, 1, 6) and index.shape == (3, 1, 2, 1)
    np.testing.assert_allclose(chosen, q, atol=1e-9)
    one_ref, _ = sols.nearest(q[0, 0, 0, 0])  # one reference for the whole batch
    assert one_ref.shape == (3, 1, 2, 1, 6)


def test_within_limits_twice_intersects_and_a_robot_without_limits_is_unchanged() -> None:
    robot = catalog.load("puma560")
    T = robot.fk(np.deg2rad([100.0, 30.0, -60.0, 20.0, 40.0, 10.0]))
    narrow = np.array(robot.joint_limits)
    narrow[0] = [-np.pi / 2, np.pi / 2]
    twice = robot.ik(T, within_limits=True).within_limits(narrow)
    assert np.all(twice.q[twice.valid][:, 0] <= np.pi / 2)
    assert np.all(twice.joint_limits == np.minimum(narrow, robot.joint_limits) * [0, 1] +
                  np.maximum(narrow, robot.joint_limits) * [1, 0])  # fmt: skip
    from screwik.solutions import IKSolutionsWithinLimits

    gsk = catalog.load("gsk-rb20")  # the paper gives no limits
    plain = gsk.ik(gsk.fk(np.zeros(6)), within_limits=True)
    assert not isinstance(plain, IKSolutionsWithinLimits)


@pytest.mark.parametrize(
    ("limits", "message"),
    [
        (np.zeros((5, 2)), "shape"),
        (np.tile([1.0, -1.0], (6, 1)), "lower > upper for joint 1"),
        (np.tile([np.nan, 1.0], (6, 1)), "NaN"),
        (np.tile([np.inf, np.inf], (6, 1)), "may be infinite"),
        ("abc", "numbers"),
    ],
)
def test_bad_limits_are_refused(limits: object, message: str) -> None:
    sols = IKSolutions(np.zeros((1, 6)), np.ones(1, bool), np.zeros(1, bool), np.zeros(1, bool))
    with pytest.raises(ValueError, match=message):
        sols.within_limits(limits)  # type: ignore[arg-type]


def test_unlimited_joints_keep_their_angle() -> None:
    limits = np.tile([-np.inf, np.inf], (6, 1))
    limits[0] = [-0.5, 0.5]
    q = np.full((1, 6), 2.5)
    q[0, 0] = 0.25
    sols = IKSolutions(q, np.ones(1, bool), np.zeros(1, bool), np.zeros(1, bool))
    limited = sols.within_limits(limits)
    assert limited.n_representatives == 1
    np.testing.assert_array_equal(limited.q, q)
    chosen, _ = limited.nearest(np.full(6, -2.5))
    assert chosen[1] == pytest.approx(2.5 - TWO_PI)  # unlimited: within π of the reference
    assert chosen[0] == 0.25


def test_a_joint_bounded_on_one_side_takes_the_nearest_turn_on_that_side() -> None:
    limits = np.tile([-np.inf, np.inf], (6, 1))
    limits[0] = [-np.inf, 1.0]  # joint 1: anything up to 1 rad
    limits[1] = [-1.0, np.inf]  # joint 2: anything from -1 rad
    q = np.zeros((1, 6))
    q[0, :2] = 2.5
    sols = IKSolutions(q, np.ones(1, bool), np.zeros(1, bool), np.zeros(1, bool))
    limited = sols.within_limits(limits)
    assert limited.n_representatives == 1
    np.testing.assert_allclose(limited.q[0, :2], [2.5 - TWO_PI, 2.5])  # next to the finite bound
    ref = np.zeros(6)
    ref[:2] = [-10.0, 10.0]
    chosen, index = limited.nearest(ref)
    np.testing.assert_allclose(chosen[:2], [2.5 - 2 * TWO_PI, 2.5 + TWO_PI])  # nearest inside
    assert int(index) == 0
    ref[:2] = [3.0, -3.0]  # beyond the bounds: the nearest allowed turn
    chosen, _ = limited.nearest(ref)
    np.testing.assert_allclose(chosen[:2], [2.5 - TWO_PI, 2.5])


def test_reference_that_does_not_broadcast_is_named() -> None:
    """Five poses' solutions against three reference joint vectors: a ValueError that names the
    reference first, with both shapes (numpy's own message named neither)."""
    robot = catalog.load("gsk-rb20")
    sols = robot.ik(robot.fk(np.zeros((5, 6))))
    with pytest.raises(ValueError, match=r"^reference \(3, 6\), the solutions' q \(5, 8, 6\)"):
        sols.nearest(np.zeros((3, 6)))
