"""Tests of the NIKA-T solver (screwik.solvers.offset_wrist) through ``Robot.ik``: the paper's
numerical example, seeded round trips on catalog arms and on random arms of the family, the
singular configurations, out-of-reach poses, batching, units, input checks, ``nearest`` and
``within_limits``.

Reference values are the paper's (Liao et al., section "Numerical example": the joint angles, eq.
(23), the error bound of eqs. (25)-(26)) or computed here independently of the solver: poses come
from ``Robot.fk`` (tested against D-H chains in tests/test_robot.py) at known joints, random
geometries are assembled from the family's definition and reach bounds derived from the geometry
(distances between axes) with their own Rodrigues rotation, in tests/closed_form_checks.py.

Tolerances:

- ``FK_CHECK_RTOL`` (1e-9): a reproduced pose, position error / length_scale and rotation error
  in radians (tolerances.py; the brief asks for exactly this).
- ``MATCH_ATOL = 1e-8`` rad: the generating joints against a solution. Round-off in a joint angle
  grows like ε / sin θ5 near the wrist singularity; the worst case in the seeded round trips is
  ~2e-10 rad, so 1e-8 leaves a margin and still rejects any wrong branch.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from closed_form_checks import (
    MATCH_ATOL,
    OFFSET_WRIST_GEOMETRIES,
    branch_distance,
    fk_errors,
    joint_distance,
    offset_wrist_robot,
    uniform_joints,
    unit,
    wrap,
    wrist_centre_in_tool,
    wrist_on_axis1_joints,
)
from reference import BATCH_SHAPES
from screwik import catalog
from screwik.robot import Robot
from screwik.solutions import IKSolutions
from screwik.tolerances import FK_CHECK_RTOL

FAMILY_CATALOG = ["gsk-rb20", "puma560", "abb-irb2400", "kuka-kr6-r700-sixx"]
PAPER_THETA_DEG = np.array([-4.57, 8.88, 17.94, 0.0, 61.88, 37.39])

# ---------------------------------------------------------------------------------------------
# Independent helpers
# ---------------------------------------------------------------------------------------------


def paper_robot_and_pose() -> tuple[Robot, np.ndarray, np.ndarray]:
    robot = catalog.load("gsk-rb20")
    theta = np.deg2rad(PAPER_THETA_DEG)
    return robot, theta, robot.fk(theta)


# ---------------------------------------------------------------------------------------------
# The paper's numerical example
# ---------------------------------------------------------------------------------------------

# Eq. (23) as printed (mm); each entry is compared to half a unit of its last printed digit.
EQ23 = [
    ["0.022615", "0.66846", "0.74341", "1028.2"],
    ["-0.001808", "0.74362", "-0.6686", "-82.182"],
    ["-0.99974", "0.01378", "0.01803", "937.22"],
]


def test_paper_pose_is_eq23() -> None:
    """The premise of the example: fk(θ) in mm equals eq. (23) to its printed digits."""
    _, _, T = paper_robot_and_pose()
    T_mm = T.copy()
    T_mm[:3, 3] *= 1000.0
    for r, row in enumerate(EQ23):
        for c, text in enumerate(row):
            decimals = len(text.split(".")[1])
            assert abs(T_mm[r, c] - float(text)) <= 0.5 * 10.0**-decimals + 1e-12, (r, c)


def test_paper_example_eight_exact_solutions() -> None:
    """Section "Numerical example": all 8 solutions exact, group 1 (slot 0) is the given θ, every
    solution's FK error below the paper's 1e-10 mm (eqs. (25), (26)), the 8 distinct."""
    robot, theta, T = paper_robot_and_pose()
    sol = robot.ik(T)
    assert sol.q.shape == (8, 6)
    assert sol.valid.all() and not sol.least_squares.any() and not sol.singular.any()
    np.testing.assert_allclose(sol.q[0], theta, rtol=0, atol=1e-12)
    pos, ang = fk_errors(robot, sol, T)
    pos_mm = pos * robot.length_scale * 1000.0
    print("\npaper example, 8 solutions (deg) and FK error (mm, rad):")
    for i in range(8):
        print(
            f"  group {i + 1}: {np.round(np.rad2deg(sol.q[i]), 5)}  "
            f"{pos_mm[i]:.3e} mm  {ang[i]:.3e} rad"
        )
    assert np.all(pos_mm < 1e-10), f"FK errors in mm: {pos_mm}"
    assert np.all(ang < 1e-10), f"rotation errors: {ang}"
    gaps = [
        float(np.abs(wrap(sol.q[i] - sol.q[j])).max()) for i in range(8) for j in range(i + 1, 8)
    ]
    assert min(gaps) > 1e-3, gaps


# ---------------------------------------------------------------------------------------------
# Seeded round trips
# ---------------------------------------------------------------------------------------------

ROUND_TRIP_ROBOTS = FAMILY_CATALOG + list(OFFSET_WRIST_GEOMETRIES)
N_POSES = 2000


@pytest.fixture(scope="module", params=ROUND_TRIP_ROBOTS)
def round_trip(request: pytest.FixtureRequest) -> tuple[Robot, np.ndarray, np.ndarray, IKSolutions]:
    robot = offset_wrist_robot(request.param)
    rng = np.random.default_rng(2024 + ROUND_TRIP_ROBOTS.index(request.param))
    q = uniform_joints(rng, N_POSES)
    T = robot.fk(q)
    return robot, q, T, robot.ik(T)  # one batch call


def test_round_trip_generating_joints_among_exact(round_trip: tuple) -> None:
    robot, q, _, sol = round_trip
    assert sol.q.shape == (N_POSES, 8, 6)
    d = np.where(sol.exact, joint_distance(sol.q, q), np.inf).min(axis=-1)
    worst = int(np.argmax(d))
    assert d[worst] <= MATCH_ATOL, (
        f"{robot.name}: pose {worst} (q = {q[worst]}) has no exact solution within "
        f"{MATCH_ATOL} rad; nearest at {d[worst]:.3g}; solutions:\n{sol.q[worst]}"
    )


def test_round_trip_exact_solutions_reproduce_pose(round_trip: tuple) -> None:
    """The flags never lie: every valid non-least-squares slot reproduces T."""
    robot, _, T, sol = round_trip
    pos, ang = fk_errors(robot, sol, T)
    pos_exact = np.where(sol.exact, pos, 0.0)
    ang_exact = np.where(sol.exact, ang, 0.0)
    assert pos_exact.max() <= FK_CHECK_RTOL, pos_exact.max()
    assert ang_exact.max() <= FK_CHECK_RTOL, ang_exact.max()


def test_round_trip_least_squares_slots_do_not_reach(round_trip: tuple) -> None:
    """A least-squares slot is one whose branch cannot reach T: its FK is not T."""
    robot, _, T, sol = round_trip
    pos, ang = fk_errors(robot, sol, T)
    ls = sol.valid & sol.least_squares
    err = np.maximum(pos, ang)[ls]
    if err.size:
        assert err.min() > FK_CHECK_RTOL, err.min()


def test_round_trip_slots_consistent(round_trip: tuple) -> None:
    """Valid slots are finite and in (−π, π]; invalid slots are NaN; least_squares and singular
    imply valid; every (reachable) pose has an exact solution."""
    _, _, _, sol = round_trip
    q_valid = sol.q[sol.valid]
    assert np.all(np.isfinite(q_valid))
    assert np.all(q_valid > -np.pi) and np.all(q_valid <= np.pi)
    assert np.all(np.isnan(sol.q[~sol.valid]))
    assert not np.any(sol.least_squares & ~sol.valid)
    assert not np.any(sol.singular & ~sol.valid)
    assert np.all(sol.n_exact >= 1)


# ---------------------------------------------------------------------------------------------
# Wrist singularity: θ5 -> 0
# ---------------------------------------------------------------------------------------------

SWEEP_T5 = [1e-3, 1e-5, 1e-7, 1e-9, 1e-10, 1e-11, 1e-12, 0.0]
# (robot, sign): θ4 + sign θ6 is what θ5 = 0 fixes (w6 = w4 on the gsk, w6 = −w4 on "aligned").
WRIST_CASES = [("gsk-rb20", 1.0), ("random-aligned-nonorthogonal-wrist", -1.0)]


@pytest.mark.parametrize("seed4", [None, 1.1])
@pytest.mark.parametrize("theta5", SWEEP_T5, ids=str)
@pytest.mark.parametrize(("name", "sign"), WRIST_CASES)
def test_wrist_singularity_sweep(name: str, sign: float, theta5: float, seed4: float) -> None:
    robot = offset_wrist_robot(name)
    q = np.array([0.3, -0.4, 0.5, 0.7, theta5, -1.2])
    T = robot.fk(q)
    seed = None if seed4 is None else np.array([0.0, 0.0, 0.0, seed4, 0.0, 0.0])
    sol = robot.ik(T, seed)
    pos, ang = fk_errors(robot, sol, T)
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL
    arm = sol.exact & (np.abs(wrap(sol.q[:, :3] - q[:3])).max(axis=-1) <= MATCH_ATOL)
    assert arm.any(), sol.q
    combo = np.abs(wrap(sol.q[:, 3] + sign * sol.q[:, 5] - (q[3] + sign * q[5])))
    t5_err = np.abs(sol.q[:, 4] - theta5)
    assert np.any(arm & (combo <= 1e-9) & (t5_err <= 1e-9)), (sol.q, combo, t5_err)
    if theta5 == 0.0:
        assert sol.singular[arm].all()
        expected = 0.0 if seed4 is None else seed4
        first, second = np.flatnonzero(arm)  # wrist slots k = 0, 1 of the generating arm
        assert first % 2 == 0 and second == first + 1
        assert abs(wrap(sol.q[first, 3] - expected)) <= 1e-12, sol.q[first]
        assert abs(wrap(sol.q[second, 3] - expected - np.pi)) <= 1e-12, sol.q[second]
    if theta5 == 1e-3:
        assert not sol.singular[arm].any()


# ---------------------------------------------------------------------------------------------
# Shoulder and elbow singularities
# ---------------------------------------------------------------------------------------------


def test_shoulder_singularity_theta1_from_seed() -> None:
    robot = catalog.load("gsk-rb20")
    q = wrist_on_axis1_joints(robot)
    T = robot.fk(q)
    for seed1 in (0.9, None):
        seed = None if seed1 is None else np.array([seed1, 0, 0, 0, 0, 0])
        sol = robot.ik(T, seed)
        expected = 0.0 if seed1 is None else seed1
        assert sol.valid.all() and not sol.least_squares.any()
        assert sol.singular.all()
        np.testing.assert_allclose(wrap(sol.q[:4, 0] - expected), 0.0, atol=1e-12)
        np.testing.assert_allclose(wrap(sol.q[4:, 0] - expected - np.pi), 0.0, atol=1e-12)
        pos, ang = fk_errors(robot, sol, T)
        assert max(pos.max(), ang.max()) <= FK_CHECK_RTOL
    sol = robot.ik(T, seed=q)  # the seed's θ1 is the generating one: q is among the solutions
    assert joint_distance(sol.q, q).min() <= MATCH_ATOL


@pytest.mark.parametrize(
    "theta3",
    [math.atan2(-0.730, 0.192), math.atan2(0.730, -0.192)],
    ids=["stretched", "folded"],
)
def test_elbow_stretched_or_folded(theta3: float) -> None:
    """gsk-rb20: the forearm (d2, 0, a3) = (0.730, 0, 0.192) m from axis 3 to the wrist centre
    (NOTES.md table) is turned by rot(y, θ3) parallel (stretched) or antiparallel (folded) to
    the upper arm (0, 0, a2): 0.730 cos θ3 + 0.192 sin θ3 = 0. Flagged singular, still exact.

    Here the wrist centre's distance from axis 2 is stationary in θ3 (it is at its extreme), so
    a round-off of ε in the pose moves θ3 by about √(2ε) ≈ 2e-8 × (reach / arm lengths): the
    joints are recovered to 1e-7 rad, while the pose itself is
    reproduced to round-off (the FK check below, 1e-9)."""
    singular_match_atol = 1e-7
    robot = catalog.load("gsk-rb20")
    q = np.array([0.4, 0.3, theta3, 0.5, 0.8, -0.6])
    T = robot.fk(q)
    sol = robot.ik(T)
    arm = np.abs(wrap(sol.q[:, :3] - q[:3])).max(axis=-1) <= singular_match_atol
    assert arm.sum() >= 2
    assert sol.singular[arm].all() and sol.exact[arm].all()
    assert joint_distance(sol.q[sol.exact], q).min() <= singular_match_atol
    pos, ang = fk_errors(robot, sol, T)
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL


# ---------------------------------------------------------------------------------------------
# Out of reach
# ---------------------------------------------------------------------------------------------


def _far_pose(robot: Robot) -> np.ndarray:
    T = robot.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.5, 0.6]))
    T[:3, 3] = robot.points[0] + 6.0 * robot.length_scale * unit(np.array([0.6, -0.3, 0.5]))
    return T


def _inside_lateral_cylinder_pose(robot: Robot) -> np.ndarray:
    """Puma: tool placed so that the wrist centre is 0.01 m from axis 1 (< d3 = 0.15 m)."""
    T = robot.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.5, 0.6]))
    c_tool = wrist_centre_in_tool(robot)
    target_centre = robot.points[0] + np.array([0.01, 0.0, 0.3])
    T[:3, 3] += target_centre - (T @ c_tool)[:3]
    return T


OUT_OF_REACH = [
    ("gsk-rb20", _far_pose),
    ("abb-irb2400", _far_pose),
    ("puma560", _far_pose),
    ("random-no-shoulder-offset-skew-wrist", _far_pose),
    ("puma560", _inside_lateral_cylinder_pose),
]
OUT_OF_REACH_IDS = ["gsk-far", "abb-far", "puma-far", "random-lateral-far", "puma-inside-cylinder"]


@pytest.mark.parametrize(("name", "make_pose"), OUT_OF_REACH, ids=OUT_OF_REACH_IDS)
def test_out_of_reach_least_squares_branch_closest(name: str, make_pose) -> None:
    """Every valid slot is least squares and finite, duplicates are NaN and invalid, and each
    slot's wrist centre is as near to the target's as its branch (its θ1) allows."""
    robot = offset_wrist_robot(name)
    T = make_pose(robot)
    sol = robot.ik(T)
    assert sol.valid.any()
    assert sol.least_squares[sol.valid].all()
    assert np.all(np.isfinite(sol.q[sol.valid]))
    assert np.all(np.isnan(sol.q[~sol.valid]))
    c_tool = wrist_centre_in_tool(robot)
    p_w = (T @ c_tool)[:3]
    reached = (robot.fk(sol.q[sol.valid]) @ c_tool)[:, :3]
    dist = np.linalg.norm(reached - p_w, axis=-1)
    bound = branch_distance(robot, sol.q[sol.valid, 0], p_w)
    np.testing.assert_allclose(dist, bound, rtol=0, atol=FK_CHECK_RTOL * robot.length_scale)


@pytest.mark.parametrize(("name", "make_pose"), OUT_OF_REACH, ids=OUT_OF_REACH_IDS)
def test_out_of_reach_wrist_centre_as_near_as_the_arm_can_get(name: str, make_pose) -> None:
    """The best slot's wrist centre is at most the reach bound from the target's: the minimum
    over θ1 (dense grid, 200001 points; a grid minimum is never below the true one) of the branch
    distance. For an arm with a lateral offset (Puma) the lateral equation fixes θ1 and the
    result can be farther than the arm can get."""
    robot = offset_wrist_robot(name)
    T = make_pose(robot)
    sol = robot.ik(T)
    c_tool = wrist_centre_in_tool(robot)
    p_w = (T @ c_tool)[:3]
    reached = (robot.fk(sol.q[sol.valid]) @ c_tool)[:, :3]
    best = float(np.linalg.norm(reached - p_w, axis=-1).min())
    bound = float(branch_distance(robot, np.linspace(-np.pi, np.pi, 200001), p_w).min())
    assert best <= bound + FK_CHECK_RTOL * robot.length_scale, (
        f"{name}: nearest wrist centre {best:.9f} vs reach bound {bound:.9f} "
        f"(excess {best - bound:.3g} {'m' if robot.name else 'units'})"
    )


# ---------------------------------------------------------------------------------------------
# Batching
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seeded", ["no-seed", "one-seed", "per-pose-seed"])
@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_batch_equals_single_calls(shape: tuple[int, ...], seeded: str) -> None:
    """Half of the poses are wrist-singular (θ5 = 0), so per-pose seeds decide θ4 there."""
    robot = catalog.load("puma560")
    rng = np.random.default_rng(5)
    n = int(np.prod(shape, dtype=int))
    q = uniform_joints(rng, n)
    q[::2, 4] = 0.0
    T = robot.fk(q).reshape(*shape, 4, 4)
    seeds = {
        "no-seed": None,
        "one-seed": np.array([0.0, 0.0, 0.0, 0.7, 0.0, 0.0]),
        "per-pose-seed": uniform_joints(rng, n).reshape(*shape, 6),
    }[seeded]
    sol = robot.ik(T, seeds)
    assert sol.q.shape == (*shape, 8, 6)
    for flags in (sol.valid, sol.least_squares, sol.singular):
        assert flags.shape == (*shape, 8) and flags.dtype == np.bool_
    finite = sol.q[np.isfinite(sol.q)]
    assert np.all(finite > -np.pi) and np.all(finite <= np.pi)
    for idx in np.ndindex(*shape):
        seed = seeds if seeds is None or seeds.ndim == 1 else seeds[idx]
        single = robot.ik(T[idx], seed)
        np.testing.assert_allclose(single.q, sol.q[idx], rtol=0, atol=1e-13)
        np.testing.assert_array_equal(single.valid, sol.valid[idx])
        np.testing.assert_array_equal(single.least_squares, sol.least_squares[idx])
        np.testing.assert_array_equal(single.singular, sol.singular[idx])
    if seeded == "per-pose-seed":  # each singular pose took its own seed's θ4
        flat_q = sol.q.reshape(n, 8, 6)
        flat_seed = seeds.reshape(n, 6)
        for m in range(0, n, 2):
            arm = np.abs(wrap(flat_q[m, :, :3] - q[m, :3])).max(axis=-1) <= MATCH_ATOL
            assert np.any(np.abs(wrap(flat_q[m, arm, 3] - flat_seed[m, 3])) <= 1e-12)


def test_seed_broadcasts_against_batch() -> None:
    robot = catalog.load("gsk-rb20")
    rng = np.random.default_rng(8)
    q = uniform_joints(rng, 6)
    q[:, 4] = 0.0
    T = robot.fk(q).reshape(3, 2, 4, 4)
    seed = np.array([[[0, 0, 0, 0.3, 0, 0]], [[0, 0, 0, -0.4, 0, 0]], [[0, 0, 0, 1.0, 0, 0]]])
    sol = robot.ik(T, seed)  # seed (3, 1, 6) against batch (3, 2)
    for i, j in np.ndindex(3, 2):
        single = robot.ik(T[i, j], seed[i, 0])
        np.testing.assert_allclose(single.q, sol.q[i, j], rtol=0, atol=1e-13)


# ---------------------------------------------------------------------------------------------
# Units
# ---------------------------------------------------------------------------------------------


def test_unit_independence_millimetres() -> None:
    """The gsk-rb20 in mm (points and home × 1000) gives the same angles and flags for generic,
    wrist-singular, shoulder-singular, stretched and out-of-reach poses."""
    metres = catalog.load("gsk-rb20")
    home_mm = metres.home.copy()
    home_mm[:3, 3] *= 1000.0
    mm = Robot.from_poe(metres.axes, 1000.0 * metres.points, home_mm)
    assert mm.length_scale == pytest.approx(1000.0 * metres.length_scale)
    rng = np.random.default_rng(9)
    q = uniform_joints(rng, 300)
    q[:20, 4] = 0.0
    q[20, 4] = 1e-11
    q[21] = wrist_on_axis1_joints(metres)
    q[22, 2] = math.atan2(-0.730, 0.192)
    T = metres.fk(q)
    T[23, :3, 3] *= 10.0  # out of reach
    seed = uniform_joints(rng, 300)
    T_mm = T.copy()
    T_mm[..., :3, 3] *= 1000.0
    a = metres.ik(T, seed)
    b = mm.ik(T_mm, seed)
    np.testing.assert_array_equal(a.valid, b.valid)
    np.testing.assert_array_equal(a.least_squares, b.least_squares)
    np.testing.assert_array_equal(a.singular, b.singular)
    np.testing.assert_array_equal(np.isnan(a.q), np.isnan(b.q))
    np.testing.assert_allclose(wrap(a.q[a.valid] - b.q[b.valid]), 0.0, rtol=0, atol=1e-9)
    assert a.singular[:23].any(axis=-1).all() and a.least_squares[23][a.valid[23]].all()


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------


def _good_pose() -> np.ndarray:
    return catalog.load("gsk-rb20").fk(np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]))


def _bad_poses() -> list[tuple[str, np.ndarray, str]]:
    T = _good_pose()
    cases = [
        ("wrong-shape-3x4", T[:3], r"shape"),
        ("wrong-shape-4x4x3", np.ones((4, 4, 3)), "shape"),
    ]
    nan = T.copy()
    nan[1, 3] = np.nan
    cases.append(("nan", nan, "NaN"))
    inf = T.copy()
    inf[0, 0] = np.inf
    cases.append(("inf", inf, "infinity"))
    scaled = T.copy()
    scaled[:3, :3] *= 1.01
    cases.append(("scaled-rotation", scaled, "not a rotation"))
    reflection = T.copy()
    reflection[:3, 0] *= -1.0
    cases.append(("reflection", reflection, "not a rotation"))
    bottom = T.copy()
    bottom[3, 0] = 0.5
    cases.append(("bottom-row", bottom, r"bottom row"))
    return cases


@pytest.mark.parametrize("batched", [False, True], ids=["single", "batched"])
@pytest.mark.parametrize(("case", "T", "needle"), _bad_poses(), ids=[c[0] for c in _bad_poses()])
def test_bad_pose_rejected(case: str, T: np.ndarray, needle: str, batched: bool) -> None:
    robot = catalog.load("gsk-rb20")
    if batched and T.shape == (4, 4):
        T = np.stack([_good_pose(), T])  # the bad one at index 1
    with pytest.raises(ValueError, match=needle) as info:
        robot.ik(T)
    message = str(info.value)
    assert message.startswith("T"), message
    if batched and case not in ("wrong-shape-3x4", "wrong-shape-4x4x3"):
        assert "index (1,)" in message, message


@pytest.mark.parametrize(
    ("T_shape", "seed"),
    [
        ((), np.zeros(5)),
        ((), np.array([0, 0, np.nan, 0, 0, 0])),
        ((3,), np.zeros((2, 6))),
        ((), np.zeros((2, 6))),
        ((3,), np.zeros((2, 3, 6))),
    ],
    ids=["len-5", "nan", "batch-mismatch", "two-seeds-one-pose", "seed-batch-larger"],
)
def test_bad_seed_rejected(T_shape: tuple[int, ...], seed: np.ndarray) -> None:
    """A seed that does not fit: ValueError whose message names the seed. (The last two cases
    are seeds whose batch shape broadcasts with the poses' only by growing it.)"""
    robot = catalog.load("gsk-rb20")
    T = np.broadcast_to(_good_pose(), (*T_shape, 4, 4))
    with pytest.raises(ValueError) as info:
        robot.ik(T, seed)
    assert "seed" in str(info.value), str(info.value)


def test_solver_refuses_a_robot_outside_its_family() -> None:
    """The NIKA-T solver itself (the dispatcher never hands it such a robot) names what fails."""
    from screwik.solvers.offset_wrist import OffsetWristSolver

    with pytest.raises(ValueError, match=r"not met: axes 4, 5, 6 meet in one point"):
        OffsetWristSolver(catalog.load("ur5"))
    gsk = catalog.load("gsk-rb20")
    axes = gsk.axes.copy()
    axes[2] = [0.0, math.cos(0.1), math.sin(0.1)]
    robot = Robot.from_poe(axes, gsk.points, gsk.home)
    with pytest.raises(ValueError, match=r"not met: axes 2, 3 parallel \(measured 0.0998") as info:
        OffsetWristSolver(robot)
    assert "meet in one point" not in str(info.value)  # only the unmet one


# ---------------------------------------------------------------------------------------------
# nearest (eq. (27)) and within_limits
# ---------------------------------------------------------------------------------------------


def test_nearest_is_eq27_minimiser() -> None:
    """E = Σ (θ′_i − θ_i)² (eq. (27)) with differences wrapped: computed here for each slot."""
    robot = catalog.load("kuka-kr6-r700-sixx")
    rng = np.random.default_rng(12)
    q = uniform_joints(rng, 200)
    sol = robot.ik(robot.fk(q))
    reference = q + rng.normal(scale=0.3, size=q.shape) + 2 * np.pi * rng.integers(-1, 2, q.shape)
    chosen, index = sol.nearest(reference)
    cost = np.sum(wrap(sol.q - reference[:, None, :]) ** 2, axis=-1)
    cost = np.where(sol.exact, cost, np.inf)
    expected = np.argmin(cost, axis=-1)
    np.testing.assert_array_equal(index, expected)
    picked = sol.q[np.arange(200), expected]
    np.testing.assert_allclose(wrap(chosen - picked), 0.0, atol=1e-12)
    assert np.all(np.abs(chosen - reference) <= np.pi + 1e-12)  # unwrapped near the reference


def test_nearest_prefers_exact_and_handles_no_solution() -> None:
    q = np.full((2, 8, 6), np.nan)
    valid = np.zeros((2, 8), dtype=bool)
    ls = np.zeros((2, 8), dtype=bool)
    q[0, 0] = 0.01  # least squares, nearest to the reference
    valid[0, 0] = ls[0, 0] = True
    q[0, 3] = 1.0  # exact
    valid[0, 3] = True
    sol = IKSolutions(q, valid, ls, np.zeros((2, 8), dtype=bool))
    chosen, index = sol.nearest(np.zeros(6))
    assert index.tolist() == [3, -1]
    np.testing.assert_allclose(chosen[0], 1.0)
    assert np.all(np.isnan(chosen[1]))


def test_paper_example_nearest_is_group_1() -> None:
    robot, theta, T = paper_robot_and_pose()
    chosen, index = robot.ik(T).nearest(theta + 2 * np.pi * np.array([1, 0, -1, 0, 0, 1]))
    assert int(index) == 0
    np.testing.assert_allclose(chosen, theta + 2 * np.pi * np.array([1, 0, -1, 0, 0, 1]), atol=1e-9)


@pytest.mark.parametrize("name", ["puma560", "kuka-kr6-r700-sixx", "abb-irb2400"])
def test_within_limits(name: str) -> None:
    """Each valid result lies in the limits and is congruent mod 2π to the solver's angle of its
    branch (slot k·M + m comes from branch k); a branch is dropped exactly when no θ + 2πn (n in
    −3..3, checked here) fits every joint."""
    robot = catalog.load(name)
    assert robot.joint_limits is not None
    rng = np.random.default_rng(13)
    q = uniform_joints(rng, 100)
    sol = robot.ik(robot.fk(q))
    lim = sol.within_limits(robot.joint_limits)
    lower, upper = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    shifts = 2 * np.pi * np.arange(-3, 4)
    candidates = sol.q[..., None] + shifts  # (..., 8, 6, 7)
    fits = (
        np.any(
            (candidates >= lower[:, None] - 1e-12) & (candidates <= upper[:, None] + 1e-12), axis=-1
        ).all(axis=-1)
        & sol.valid
    )
    M = lim.n_representatives
    np.testing.assert_array_equal(lim.valid.reshape(100, 8, M).any(axis=-1), fits)
    inside = lim.q[lim.valid]
    assert np.all(inside >= lower) and np.all(inside <= upper)
    branch_q = np.repeat(sol.q, M, axis=-2)
    np.testing.assert_allclose(wrap(lim.q[lim.valid] - branch_q[lim.valid]), 0.0, atol=1e-12)
    assert np.all(np.isnan(lim.q[~lim.valid]))
    assert 0 < fits.sum() < sol.valid.sum()  # the limits do cut some branches


def test_every_input_layout_is_solved_by_the_one_c_kernel() -> None:
    """Read-only, Fortran-ordered and strided poses and seeds, one pose or a batch, are
    normalised before the compiled kernel: the C kernel "offset_wrist" serves them all (no
    per-layout compilation), and each gives bit for bit the answer of C-contiguous input, one pose
    equal to its row of the batch. θ5 = 0 on the first pose, so that the seed is read."""
    from screwik.solvers import _base

    robot = catalog.load("gsk-rb20")
    solver = robot._ik_solver
    address = _base.core_kernel("offset_wrist")
    assert solver._address == address
    joints = np.array([[0.3, -0.4, 0.5, 1.1, 0.0, -0.2], [0.1, 0.2, -0.3, 0.4, 0.5, 0.6]])
    batch = np.ascontiguousarray(robot.fk(np.vstack([joints, joints[:1]])))
    seeds = np.array([[0.0, 0.0, 0.0, 0.7, 0.0, 0.0]] * 3)
    reference = robot.ik(batch, seed=seeds)
    T, seed = batch[0], seeds[0]
    read_only = T.copy()
    read_only.setflags(write=False)
    for pose in (T, read_only, np.asfortranarray(T)):
        for s in (seed, np.repeat(seed, 2)[::2]):
            one = robot.ik(pose, seed=s)
            np.testing.assert_array_equal(one.q, reference.q[0])
            np.testing.assert_array_equal(one.flags, reference.flags[:, 0])
    strided_seeds = np.repeat(seeds, 2, axis=1)[:, ::2]
    for poses in (batch, np.asfortranarray(batch), np.swapaxes(batch, -1, -2).swapaxes(-1, -2)):
        for s in (seeds, strided_seeds, seed):
            got = robot.ik(poses, seed=s)
            np.testing.assert_array_equal(got.q, reference.q)
            np.testing.assert_array_equal(got.flags, reference.flags)
    assert not np.array_equal(robot.ik(T).q, reference.q[0], equal_nan=True)  # the seed is read


def test_one_pose_of_any_layout_gives_the_same_answer() -> None:
    """The one-pose kernel reads a (4, 4) float64 pose with its strides as given (layout "A"):
    Fortran order, a strided view, a row of a batch, negative strides, read-only memory, and a
    big-endian copy (converted first) all give bit-for-bit the answer of the C-ordered pose."""
    robot = catalog.load("gsk-rb20")
    q = np.array([0.3, -0.4, 0.5, 1.1, 0.7, -0.2])
    T = np.ascontiguousarray(robot.fk(q))
    reference = robot.ik(T)
    wide = np.zeros((4, 8))
    wide[:, ::2] = T
    batch = np.stack([T, 2.0 * T, T])
    flipped = np.ascontiguousarray(T[::-1])[::-1]  # rows in reverse memory order
    read_only = T.copy()
    read_only.setflags(write=False)
    big_endian = T.astype(">f8")
    for pose in (np.asfortranarray(T), wide[:, ::2], batch[2], flipped, read_only, big_endian):
        sol = robot.ik(pose)
        np.testing.assert_array_equal(sol.q, reference.q)
        np.testing.assert_array_equal(sol.valid, reference.valid)
        np.testing.assert_array_equal(sol.singular, reference.singular)
    assert not wide[:, ::2].flags.c_contiguous and flipped.strides[0] < 0


def test_parallel_and_serial_batches_agree() -> None:
    """Batches of at least PARALLEL_MIN poses run the parallel kernel, smaller ones the serial
    one: the same numbers either way, and the same as one pose at a time."""
    from screwik.solvers._base import PARALLEL_MIN

    robot = catalog.load("puma560")
    rng = np.random.default_rng(21)
    T = robot.fk(uniform_joints(rng, PARALLEL_MIN + 3))
    big = robot.ik(T)
    small = robot.ik(T[:40])
    np.testing.assert_array_equal(big.q[:40], small.q)
    np.testing.assert_array_equal(big.flags[:, :40], small.flags)
    for i in (0, 17, PARALLEL_MIN + 2):
        np.testing.assert_array_equal(robot.ik(T[i]).q, big.q[i])
