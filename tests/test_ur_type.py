"""Tests of the UR-type solver (screwik.solvers.ur_type) through ``Robot.ik``: seeded round trips
on every UR arm of the catalog and on random arms of the family, the wrist, shoulder and elbow
singularities approached as 10^-k, out-of-reach poses, the UR5 from its URDF, calibrated and
reversed UR arms, and batching.

References are computed here, independently of the solver: poses come from ``Robot.fk`` (tested
against D-H chains and the URDF in tests/test_robot.py and tests/test_catalog_arms.py) at known
joints; random geometries are assembled from the family's definition (axes 2 ∥ 3 ∥ 4, axes 5, 6
meeting); the UR5's lengths are UR's D-H table (screwik.catalog.universal_robots.DH); singular
angles are found by bisection on FK and by Rodrigues' formula written out (tests/reference.py).

Tolerances:

- ``FK_CHECK_RTOL`` (1e-9): a reproduced pose, position / length_scale and rotation (rad).
- ``MATCH_ATOL`` (1e-8 rad): the generating joints against a solution, away from singularities.
- Near a singularity the pose fixes the joints only as well as the Jacobian allows: its smallest
  singular value is about the distance s to the singularity (θ5 − θ5*, the wrist point's
  distance from axis 1), so the round-off ε ≈ 1e-16 of a pose moves the joints by ~ε / s:
  ``MATCH_ATOL + CONDITION_ATOL / s`` with CONDITION_ATOL = 1e-14 (measured: at most 1.2e-16 / s).
  At a fold (the elbow stretched, the wrist point on the cylinder of radius |d| about axis 1) it
  is ~√ε: ``FOLD_ATOL`` = 1e-7 rad (measured: 6e-8), as in tests/test_offset_wrist.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from closed_form_checks import (
    MATCH_ATOL,
    calibrated,
    check_refined_round_trip,
    joint_distance,
    random_rotation,
    recovered,
    rot,
    unit,
    worst_fk_error,
    wrap,
)
from reference import BATCH_SHAPES
from screwik import catalog, classify
from screwik.catalog.universal_robots import ALPHA, DH
from screwik.families import Family
from screwik.robot import Robot
from screwik.solutions import IKSolutions
from screwik.solvers.reversed import reversed_robot
from screwik.tolerances import FK_CHECK_RTOL, SINGULAR_RTOL

UR_ARMS = ["ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e", "ur20", "ur30"]
CONDITION_ATOL = 1e-14
FOLD_ATOL = 1e-7


# ---------------------------------------------------------------------------------------------
# Helpers, independent of the solver
# ---------------------------------------------------------------------------------------------


def fk_error(robot: Robot, sol: IKSolutions, T: np.ndarray) -> np.ndarray:
    """Per slot: max(position error / length_scale, rotation error in rad); inf where invalid."""
    q = np.where(sol.valid[..., None], sol.q, 0.0)
    T_q = robot.fk(q)
    T_b = np.broadcast_to(T[..., None, :, :], T_q.shape)
    pos = np.linalg.norm(T_q[..., :3, 3] - T_b[..., :3, 3], axis=-1) / robot.length_scale
    E = np.swapaxes(T_q[..., :3, :3], -1, -2) @ T_b[..., :3, :3]
    skew = np.stack(
        [E[..., 2, 1] - E[..., 1, 2], E[..., 0, 2] - E[..., 2, 0], E[..., 1, 0] - E[..., 0, 1]]
    )
    ang = np.arctan2(0.5 * np.linalg.norm(skew, axis=0), 0.5 * (np.trace(E, 0, -2, -1) - 1.0))
    return np.where(sol.valid, np.maximum(pos, ang), np.inf)


def assert_exact_reproduce(robot: Robot, sol: IKSolutions, T: np.ndarray) -> None:
    err = np.where(sol.exact, fk_error(robot, sol, T), 0.0)
    assert err.max() <= FK_CHECK_RTOL, err.max()


def wrist_point(robot: Robot) -> np.ndarray:
    """Where axes 5 and 6 meet (home, base frame): the closest points of the two lines."""
    (w5, w6), (p5, p6) = robot.axes[4:], robot.points[4:]
    A = np.array([[w5 @ w5, -(w5 @ w6)], [w5 @ w6, -(w6 @ w6)]])
    s, t = np.linalg.solve(A, [(p6 - p5) @ w5, (p6 - p5) @ w6])
    return 0.5 * ((p5 + s * w5) + (p6 + t * w6))


def wrist_point_tool(robot: Robot) -> np.ndarray:
    """The wrist point in the tool frame, homogeneous: M⁻¹ c."""
    return np.linalg.solve(robot.home, np.r_[wrist_point(robot), 1.0])


def ur_dh(name: str, **lengths: float) -> Robot:
    """A UR arm from UR's D-H table (screwik.catalog.universal_robots.DH), lengths overridden."""
    values = dict(zip(("d1", "a2", "a3", "d4", "d5", "d6"), DH[name], strict=True)) | lengths
    d1, a2, a3, d4, d5, d6 = values.values()
    return Robot.from_dh((0, a2, a3, 0, 0, 0), ALPHA, (d1, 0, 0, d4, d5, d6), name=name)


def family_robot(
    rng: np.random.Generator,
    *,
    lateral: float = 0.12,
    signs: tuple[float, float] = (1.0, 1.0),
    singular_wrist: bool = False,
) -> Robot:
    """A random UR-type arm, built with Robot.from_poe.

    In a local frame: axis 2 = y through (s, *, h) and axis 1 through the origin along
    z + 0.3 y, so they are skew (common normal along x, length s) and not perpendicular;
    axes 3, 4 = ``signs`` × y at random places (the upper arm and forearm in random directions
    of the xz plane); axes 5 and 6 in random directions through c, whose y coordinate is the
    lateral offset, axis 5 skew to axis 4. With ``singular_wrist`` axis 6 is rot(ω5, β) y for a
    random β, so that axis 6 turns parallel to axes 2-4 at θ5 = −β (the UR's θ5 = 0). The home
    rotation is random with the tool origin near c; then everything is moved by a random base
    placement.
    """
    x, y, z = np.eye(3)
    w1 = unit(z + 0.3 * y)
    r2 = np.array([rng.uniform(0.05, 0.2), rng.uniform(-0.3, 0.3), rng.uniform(0.2, 0.5)])

    def in_plane(length: float) -> np.ndarray:
        angle = rng.uniform(-np.pi, np.pi)
        return length * (math.cos(angle) * x + math.sin(angle) * z)

    r3 = r2 + in_plane(rng.uniform(0.3, 0.6)) + rng.uniform(-0.2, 0.2) * y
    r4 = r3 + in_plane(rng.uniform(0.25, 0.5)) + rng.uniform(-0.2, 0.2) * y
    w5 = unit(rng.normal(size=3))
    c = r4 + in_plane(rng.uniform(0.05, 0.15))
    c[1] = lateral
    w6 = rot(w5, rng.uniform(0.3, 2.5)) @ y if singular_wrist else unit(rng.normal(size=3))
    axes = np.array([w1, y, signs[0] * y, signs[1] * y, w5, w6])
    points = np.array(
        [
            rng.uniform(-1, 1) * w1,
            r2,
            r3,
            r4,
            c + rng.uniform(-1, 1) * w5,
            c + rng.uniform(-1, 1) * w6,
        ]
    )
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = c + 0.1 * rng.normal(size=3)
    G = np.eye(4)
    G[:3, :3] = random_rotation(rng)
    G[:3, 3] = rng.normal(size=3)
    robot = Robot.from_poe(axes @ G[:3, :3].T, points @ G[:3, :3].T + G[:3, 3], G @ home)
    c_ = classify(robot)
    assert c_.family is Family.UR_TYPE and c_.exact and not c_.reversed, c_.describe()
    return robot


RANDOM_GEOMETRIES = {
    "random-skew-shoulder": dict(seed=201),
    "random-antiparallel-3-singular-wrist": dict(seed=202, signs=(-1.0, 1.0), singular_wrist=True),
    "random-antiparallel-4-zero-lateral": dict(seed=203, signs=(1.0, -1.0), lateral=0.0),
    "random-antiparallel-3-4": dict(seed=204, signs=(-1.0, -1.0), lateral=-0.2),
}


def make_robot(name: str) -> Robot:
    if name in RANDOM_GEOMETRIES:
        kwargs = dict(RANDOM_GEOMETRIES[name])
        return family_robot(np.random.default_rng(kwargs.pop("seed")), **kwargs)
    if name == "random-in-mm":
        return family_robot(np.random.default_rng(205)).scaled(1000.0, unit="mm")
    return catalog.load(name)


def singular_theta5(robot: Robot) -> float:
    """θ5* with rot(ω5, θ5*) ω6 = ±ω2 (axis 6 parallel to axes 2-4 at home): the angle about ω5
    from the part of ω6 perpendicular to ω5 to that of ±ω2 (the sign with the smaller turn)."""
    w2, w5, w6 = robot.axes[1], robot.axes[4], robot.axes[5]
    a = w6 - (w5 @ w6) * w5
    best = None
    for target in (w2, -w2):
        b = target - (w5 @ target) * w5
        assert abs(np.linalg.norm(a) - np.linalg.norm(b)) < 1e-12  # the singularity exists
        angle = math.atan2(w5 @ np.cross(a, b), a @ b)
        best = angle if best is None or abs(angle) < abs(best) else best
    assert best is not None
    return best


# ---------------------------------------------------------------------------------------------
# Seeded round trips
# ---------------------------------------------------------------------------------------------

ROUND_TRIP_ROBOTS = [*UR_ARMS, *RANDOM_GEOMETRIES, "random-in-mm"]
N_POSES = 1000


@pytest.fixture(scope="module", params=ROUND_TRIP_ROBOTS)
def round_trip(request: pytest.FixtureRequest) -> tuple[Robot, np.ndarray, np.ndarray, IKSolutions]:
    robot = make_robot(request.param)
    rng = np.random.default_rng(3000 + ROUND_TRIP_ROBOTS.index(request.param))
    q = rng.uniform(-np.pi, np.pi, size=(N_POSES, 6))
    T = robot.fk(q)
    return robot, q, T, robot.ik(T)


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
    robot, _, T, sol = round_trip
    assert_exact_reproduce(robot, sol, T)


def test_round_trip_flags_consistent(round_trip: tuple) -> None:
    """Valid slots finite in (−π, π], invalid ones NaN; least squares and singular imply valid;
    a least-squares slot does not reproduce T; the exact solutions of a pose are distinct."""
    robot, _, T, sol = round_trip
    q_valid = sol.q[sol.valid]
    assert np.all(np.isfinite(q_valid))
    assert np.all(q_valid > -np.pi) and np.all(q_valid <= np.pi)
    assert np.all(np.isnan(sol.q[~sol.valid]))
    assert not np.any((sol.least_squares | sol.singular | sol.unconverged) & ~sol.valid)
    assert not sol.unconverged.any()
    err = fk_error(robot, sol, T)[sol.least_squares]
    assert err.size == 0 or err.min() > FK_CHECK_RTOL
    gaps = np.abs(wrap(sol.q[:, :, None] - sol.q[:, None, :])).max(axis=-1)
    both = sol.exact[:, :, None] & sol.exact[:, None, :] & ~np.eye(8, dtype=bool)
    assert np.all(gaps[both] > 1e-6)


# ---------------------------------------------------------------------------------------------
# Singularities approached as 10^-k
# ---------------------------------------------------------------------------------------------

SWEEP = [*(10.0**-k for k in range(1, 16)), 0.0]


def _singular_expected(distance: float, scale: float = 1.0) -> bool | None:
    """Flagged singular below SINGULAR_RTOL (× scale); None within a factor 3 of it."""
    threshold = SINGULAR_RTOL * scale
    if threshold / 3.0 < distance < 3.0 * threshold:
        return None
    return distance < threshold


@pytest.mark.parametrize("offset", SWEEP, ids=str)
@pytest.mark.parametrize("name", ["ur5", "random-antiparallel-3-singular-wrist"])
def test_wrist_singularity_sweep(name: str, offset: float) -> None:
    """θ5 = θ5* + 10^-k, θ5* where axis 6 turns parallel to axes 2-4 (0 on the UR). Away from
    it every joint is recovered (to the conditioning ε / offset); within SINGULAR_RTOL it is
    flagged and θ6 comes from the seed: the seed's θ6 gives the generating joints back, and
    without a seed the generating arm's two wrist slots carry θ6 = 0 and θ6 = π, exact."""
    robot = make_robot(name)
    q = np.array([0.3, -0.9, 1.2, 0.7, singular_theta5(robot) + offset, -1.2])
    T = robot.fk(q)
    singular = _singular_expected(offset)
    for seed in (None, q):
        sol = robot.ik(T, seed)
        assert_exact_reproduce(robot, sol, T)
        d = joint_distance(sol.q, q)
        if singular is False:
            atol = MATCH_ATOL + CONDITION_ATOL / offset
            best = int(np.argmin(np.where(sol.exact, d, np.inf)))
            assert sol.exact[best] and d[best] <= atol, (d[best], atol)
            assert not sol.singular[best]
        elif singular:
            arm = sol.exact & (np.abs(wrap(sol.q[:, [0, 4]] - q[[0, 4]])).max(axis=-1) <= 1e-9)
            assert arm.sum() >= 2 and sol.singular[arm].all()
            if seed is None:
                t6 = np.abs(wrap(sol.q[arm, 5]))
                assert np.any(t6 <= 1e-12) and np.any(np.pi - t6 <= 1e-12)
            else:
                assert np.where(sol.exact, d, np.inf).min() <= MATCH_ATOL


def test_wrist_singular_seed_out_of_the_elbows_reach() -> None:
    """θ5 = 0 with the elbow nearly stretched: a seed's θ6 a quarter turn off the generating one
    moves axis 4's target beyond the elbow's reach; the solver moves to the nearest θ6 the elbow
    reaches, so every slot of the generating θ1 is still exact (the pose is reachable)."""
    robot = catalog.load("ur5")
    q = np.array([0.3, -0.9, 0.05, 0.7, 0.0, -1.2])
    T = robot.fk(q)
    for turn in (0.5 * np.pi, -0.5 * np.pi, np.pi):
        seed = q + np.array([0, 0, 0, 0, 0, turn])
        sol = robot.ik(T, seed)
        assert_exact_reproduce(robot, sol, T)
        arm = sol.valid & (np.abs(wrap(sol.q[:, 0] - q[0])) <= 1e-12)
        assert arm.any() and sol.exact[arm].all() and sol.singular[arm].all()


def _wrist_point_joints(robot: Robot, x_target: float) -> np.ndarray:
    """Joints at θ1 = 0 (then turned to θ1 = 0.4) whose wrist point has base x coordinate
    ``x_target``: θ2 by bisection on FK over [−2.09, −1.57] (x goes from +0.17 to −0.21 m
    there for the arms used; the y coordinate is the lateral offset −d4)."""
    c_tool = wrist_point_tool(robot)

    def x_of(t2: float) -> float:
        return float((robot.fk(np.array([0.0, t2, 0.4, 0.5, 0.8, -0.6])) @ c_tool)[0])

    a, b = -2.09, -1.57
    assert x_of(a) > x_target > x_of(b)
    for _ in range(200):
        m = 0.5 * (a + b)
        a, b = (m, b) if x_of(m) > x_target else (a, m)
    return np.array([0.4, 0.5 * (a + b), 0.4, 0.5, 0.8, -0.6])


@pytest.mark.parametrize("offset", SWEEP, ids=str)
@pytest.mark.parametrize("lateral", ["no-d4", "ur5"])
def test_shoulder_singularity_sweep(lateral: str, offset: float) -> None:
    """The wrist point 10^-k × reach from the shoulder singularity: axis 1 itself for a UR5
    without its lateral offset (d4 = 0: θ1 free there, from the seed), the cylinder of radius d4
    about axis 1 for the UR5 (the two θ1 roots meet there: a fold)."""
    robot = ur_dh("ur5", d4=0.0) if lateral == "no-d4" else catalog.load("ur5")
    d4 = 0.0 if lateral == "no-d4" else DH["ur5"][3]
    gap = offset * robot.length_scale
    q = _wrist_point_joints(robot, -math.sqrt((d4 + gap) ** 2 - d4**2))
    centre = (robot.fk(q) @ wrist_point_tool(robot))[:3]
    assert abs(math.hypot(centre[0], centre[1]) - d4 - gap) <= 1e-15
    T = robot.fk(q)
    singular = _singular_expected(offset)
    for seed in (None, q):
        sol = robot.ik(T, seed)
        assert_exact_reproduce(robot, sol, T)
        assert sol.valid.all() and not sol.least_squares.any()
        d = np.where(sol.exact, joint_distance(sol.q, q), np.inf)
        if lateral == "ur5":  # a fold: √ε conditioning
            assert d.min() <= FOLD_ATOL
        elif singular is False:
            assert d.min() <= MATCH_ATOL + CONDITION_ATOL / offset
        elif singular and seed is None:  # θ1 free: 0 and π
            np.testing.assert_allclose(wrap(sol.q[:4, 0]), 0.0, atol=1e-12)
            np.testing.assert_allclose(np.abs(wrap(sol.q[4:, 0])), np.pi, atol=1e-12)
        elif singular:
            assert d.min() <= MATCH_ATOL
        if singular is not None:
            assert sol.singular.all() == singular and sol.singular.any() == singular


def _elbow_margin(theta3: float) -> float:
    """How far the UR5's elbow is from stretched: (a2 + a3) − the distance of axis 4 from axis 2
    at θ3 (law of cosines with UR's a2, a3)."""
    a2, a3 = abs(DH["ur5"][1]), abs(DH["ur5"][2])
    return a2 + a3 - math.sqrt(a2 * a2 + a3 * a3 + 2 * a2 * a3 * math.cos(theta3))


@pytest.mark.parametrize("offset", [o for o in SWEEP if o > 0], ids=str)
@pytest.mark.parametrize("sign", [1.0, -1.0], ids=["plus", "minus"])
def test_elbow_stretched_sweep(sign: float, offset: float) -> None:
    """The UR5's elbow is stretched at θ3 = 0 (UR's zero pose): θ3 = ± 10^-k is always exact,
    recovered to the fold's √ε, flagged singular when the elbow is within SINGULAR_RTOL × reach
    of stretched."""
    robot = catalog.load("ur5")
    q = np.array([0.3, -0.9, sign * offset, 0.7, 0.8, -1.2])
    T = robot.fk(q)
    sol = robot.ik(T)
    assert_exact_reproduce(robot, sol, T)
    d = np.where(sol.exact, joint_distance(sol.q, q), np.inf)
    best = int(np.argmin(d))
    assert d[best] <= FOLD_ATOL
    singular = _singular_expected(_elbow_margin(offset), robot.length_scale)
    if singular is not None:
        assert sol.singular[best] == singular


# ---------------------------------------------------------------------------------------------
# Out of reach
# ---------------------------------------------------------------------------------------------


def test_far_pose_closest_configuration_per_branch() -> None:
    """A pose 3 reaches away: every valid slot is least squares, keeps the orientation exactly,
    and no (θ2, θ3) on a 721 × 721 grid (θ4 keeping θ2 + θ3 + θ4, so the orientation stays)
    brings the tool closer than the solver's slot does."""
    robot = catalog.load("ur5")
    T = robot.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.5, 0.6]))
    T[:3, 3] = 3.0 * robot.length_scale * unit(np.array([0.6, -0.3, 0.5]))
    sol = robot.ik(T)
    assert sol.valid.any() and sol.least_squares[sol.valid].all()
    assert np.all(np.isnan(sol.q[~sol.valid]))
    grid = np.linspace(-np.pi, np.pi, 721)
    t2, t3 = (g.ravel() for g in np.meshgrid(grid, grid))
    for slot in np.flatnonzero(sol.valid):
        q = sol.q[slot]
        T_q = robot.fk(q)
        np.testing.assert_allclose(T_q[:3, :3], T[:3, :3], atol=1e-12)
        Q = np.tile(q, (t2.size, 1))
        Q[:, 1], Q[:, 2], Q[:, 3] = t2, t3, q[1] + q[2] + q[3] - t2 - t3
        best = np.linalg.norm(robot.fk(Q)[:, :3, 3] - T[:3, 3], axis=-1).min()
        assert np.linalg.norm(T_q[:3, 3] - T[:3, 3]) <= best + 1e-12


def test_wrist_point_inside_the_lateral_cylinder() -> None:
    """The wrist point 1 cm from axis 1 (inside the d4 = 10.9 cm cylinder): no θ1 root. One θ1
    (slots 0-3; 4-7 NaN), which minimises the lateral mismatch |ω2(θ1)ᵀ p_c − d| against a
    dense grid of θ1, with the lateral equation's sign."""
    robot = catalog.load("ur5")
    T = robot.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.5, 0.6]))
    c_tool = wrist_point_tool(robot)
    T[:3, 3] += np.array([0.01, 0.0, 0.3]) - (T @ c_tool)[:3]
    sol = robot.ik(T)
    assert sol.valid[:4].any() and not sol.valid[4:].any()
    assert sol.least_squares[sol.valid].all()
    p_c = (T @ c_tool)[:3]
    w1, w2, q1 = robot.axes[0], robot.axes[1], robot.points[0]
    d = w2 @ (wrist_point(robot) - q1)

    def mismatch(theta1: np.ndarray) -> np.ndarray:
        w2_turned = np.stack([rot(w1, t) @ w2 for t in np.atleast_1d(theta1)])
        return np.abs(w2_turned @ (p_c - q1) - d)

    grid = mismatch(np.linspace(-np.pi, np.pi, 100001)).min()
    assert np.all(mismatch(sol.q[sol.valid, 0]) <= grid + 1e-12)


# ---------------------------------------------------------------------------------------------
# The UR5 from its URDF, calibrated, reversed
# ---------------------------------------------------------------------------------------------


def test_ur5_from_urdf_solves_the_same_poses() -> None:
    """tests/data/ur5.urdf: base_link is UR's Base turned by π about z and tool0 is D-H frame 6
    (tests/test_catalog_arms.py), so the catalog pose T is Rz(π) T in the URDF's frames; the
    URDF rounds π/2 to 1.570796327 (2e-10 rad). Both models solve the same physical poses,
    slot by slot: the same flags, the generating joints among the catalog's solutions, and the
    same joints up to the rounding times the pose's condition number (measured: median 1e-9,
    at most 1.9e-6 rad on these poses)."""
    cat = catalog.load("ur5")
    urdf = Robot.from_urdf("tests/data/ur5.urdf")
    rng = np.random.default_rng(41)
    q = rng.uniform(-np.pi, np.pi, (300, 6))
    T = cat.fk(q)
    T_baselink_base = np.diag([-1.0, -1.0, 1.0, 1.0])  # Rz(π)
    a, b = cat.ik(T), urdf.ik(T_baselink_base @ T)
    assert_exact_reproduce(cat, a, T)
    assert_exact_reproduce(urdf, b, T_baselink_base @ T)
    assert recovered(q, a).all()
    np.testing.assert_array_equal(a.flags, b.flags)
    gap = np.abs(wrap(a.q - b.q)).max(axis=-1)[a.valid]
    assert gap.max() <= 1e-5 and np.median(gap) <= 1e-8, (gap.max(), np.median(gap))


@pytest.mark.parametrize("tilt", [1e-9, 1e-6, 1e-3])
def test_calibrated_ur5_axis_tilted(tilt: float) -> None:
    """The issue's case: axis 3 tilted by 1e-9, 1e-6, 1e-3 rad and every point moved by 1e-6 of
    reach: solved on the ideal UR5 in closed form and refined on the true model; every exact
    solution within 1e-9 of reach, the generating joints always among them. (At 1e-3, pose 464
    has the elbow nearly stretched near θ5 = 0.09: its two true solutions straddle the ideal
    model's stretched one, and both must be found.)"""
    rng = np.random.default_rng(60 + int(-math.log10(tilt)))
    robot = calibrated(catalog.load("ur5"), tilt, 1e-6, rng, axes_tilted=1)
    assert check_refined_round_trip(robot, Family.UR_TYPE, rng, 500) == 1.0


def test_reversed_ur5_through_robot_ik() -> None:
    """The UR5 read from the tool to the base: axes 1, 2 meet and 3 ∥ 4 ∥ 5, the UR-type family
    reversed; robot.ik solves it through the reversed chain."""
    rev = reversed_robot(catalog.load("ur5"))
    c = classify(rev)
    assert c.family is Family.UR_TYPE and c.reversed and c.exact
    rng = np.random.default_rng(12)
    q = rng.uniform(-np.pi, np.pi, (300, 6))
    T = rev.fk(q)
    sols = rev.ik(T)
    assert recovered(q, sols).all()
    assert worst_fk_error(rev, T, sols) <= FK_CHECK_RTOL


# ---------------------------------------------------------------------------------------------
# Batching and refusals
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seeded", ["no-seed", "one-seed", "per-pose-seed"])
@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_batch_equals_single_calls(shape: tuple[int, ...], seeded: str) -> None:
    """Half of the poses are wrist-singular (θ5 = 0), where the seeds decide θ6."""
    robot = catalog.load("ur10e")
    rng = np.random.default_rng(7)
    n = int(np.prod(shape, dtype=int))
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    q[::2, 4] = 0.0
    T = robot.fk(q).reshape(*shape, 4, 4)
    seeds = {
        "no-seed": None,
        "one-seed": np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.7]),
        "per-pose-seed": rng.uniform(-np.pi, np.pi, (n, 6)).reshape(*shape, 6),
    }[seeded]
    sol = robot.ik(T, seeds)
    assert sol.q.shape == (*shape, 8, 6)
    for flags in (sol.valid, sol.least_squares, sol.singular, sol.unconverged):
        assert flags.shape == (*shape, 8) and flags.dtype == np.bool_
    for idx in np.ndindex(*shape):
        seed = seeds if seeds is None or seeds.ndim == 1 else seeds[idx]
        single = robot.ik(T[idx], seed)
        np.testing.assert_allclose(single.q, sol.q[idx], rtol=0, atol=1e-13)
        np.testing.assert_array_equal(single.flags, sol.flags[(slice(None), *idx)])
    if seeded == "per-pose-seed":  # each singular pose took its own seed's θ6 (or θ6 + π)
        flat_q, flat_seed = sol.q.reshape(n, 8, 6), seeds.reshape(n, 6)
        for m in range(0, n, 2):
            t6 = flat_q[m, :, 5] - flat_seed[m, 5]
            assert np.any(np.minimum(np.abs(wrap(t6)), np.abs(wrap(t6 + np.pi))) <= 1e-12)


def test_solver_refuses_a_robot_outside_its_family() -> None:
    from screwik.solvers.ur_type import URTypeSolver

    with pytest.raises(ValueError, match=r"not exactly in the ur-type family.*axes 2, 3, 4 par"):
        URTypeSolver(catalog.load("gsk-rb20"))
