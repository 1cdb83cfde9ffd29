"""Tests of the three-parallel solver (screwik.solvers.three_parallel): axes 2 ∥ 3 ∥ 4 and no
other special pair, θ1 and θ5 by sp6, through ``Robot.ik`` and the solver class; the UR layout
(axes 5, 6 meeting) as its special case.

References are computed here, independently of the solver: random arms of the family are built
from its definition (closed_form_checks), poses come from ``Robot.fk``, the number of solutions
of a pose is counted by damped Newton on the pose equations from 1000 starts (fk and jacobian
only). The UR5 is the catalog's (UR's D-H table, checked against UR's URDF in test_catalog.py).

Tolerances: FK_CHECK_RTOL (1e-9 of reach, 1e-9 rad), MATCH_ATOL = 1e-8 rad (closed_form_checks).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from closed_form_checks import (
    MATCH_ATOL,
    check_against_newton,
    check_batch_equals_single_calls,
    check_round_trip,
    check_unit_independence,
    core_header,
    fk_errors,
    joint_distance,
    one_pose,
    three_parallel_arm,
    uniform_joints,
    unit,
    wrap,
)
from reference import BATCH_SHAPES
from screwik import catalog
from screwik.families import Family, classify
from screwik.robot import Robot
from screwik.solvers.reversed import reversed_robot
from screwik.solvers.three_parallel import ThreeParallelSolver
from screwik.tolerances import FK_CHECK_RTOL

GEOMETRIES = {
    "general": ("general", False, 301, 1.0),
    "general-antiparallel": ("general", True, 302, 1.0),
    "general-mm": ("general", False, 303, 1000.0),
    "parallel56": ("parallel56", True, 304, 1.0),
    "aligned6": ("aligned6", False, 305, 1.0),
    "ur-layout": ("ur", True, 306, 1.0),
}


def make_arm(name: str) -> Robot:
    if name == "ur5":
        return catalog.load("ur5")
    case, antiparallel, seed, scale = GEOMETRIES[name]
    return three_parallel_arm(np.random.default_rng(seed), case, antiparallel, scale)


ALL = [*GEOMETRIES, "ur5"]


@pytest.mark.parametrize("name", ALL)
def test_round_trip(name: str) -> None:
    """1000 seeded poses: generating joints among the exact solutions, every exact solution
    within 1e-9 of reach; robot.ik gives the same where the arm is in this family (the UR's
    preferred family is UR_TYPE, solved here until its own solver exists)."""
    robot = make_arm(name)
    solver = ThreeParallelSolver(robot)
    q = uniform_joints(np.random.default_rng(21), 1000)
    T = robot.fk(q)
    sol = solver.solve(T)
    check_round_trip(robot, q, T, sol)
    if classify(robot).family is Family.THREE_PARALLEL:
        np.testing.assert_array_equal(robot.ik(T).q, sol.q)


@pytest.mark.parametrize("name", ALL)
def test_solution_count_matches_newton(name: str) -> None:
    """Four poses: every solution Newton finds from 1000 starts is exact here, and where all are
    well conditioned the counts agree."""
    robot = make_arm(name)
    rng = np.random.default_rng(22)
    q = uniform_joints(rng, 4)
    T = robot.fk(q)
    sol = ThreeParallelSolver(robot).solve(T)
    compared = [check_against_newton(robot, T[i], one_pose(sol, i), rng) for i in range(4)]
    assert sum(compared) >= 2, compared


def test_every_count_occurs() -> None:
    """A general arm over 3000 poses: 2, 4, 6 and 8 exact solutions all occur (sp6 has up to four
    pairs, each with up to two elbows), and never none."""
    robot = make_arm("general")
    q = uniform_joints(np.random.default_rng(23), 3000)
    counts = np.bincount(ThreeParallelSolver(robot).solve(robot.fk(q)).n_exact, minlength=9)
    assert np.all(counts[[2, 4, 6, 8]] > 0) and counts[0] == 0, counts


# ---------------------------------------------------------------------------------------------
# Singularities
# ---------------------------------------------------------------------------------------------

DOUBLE_ROOT_ATOL = 10.0 * math.sqrt(float(np.finfo(float).eps))
SWEEP = [1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 0.0]


@pytest.mark.parametrize("seed6", [None, -0.7])
@pytest.mark.parametrize("theta5", SWEEP, ids=str)
@pytest.mark.parametrize("name", ["aligned6", "ur5"])
def test_wrist_singularity_sweep(name: str, theta5: float, seed6: float | None) -> None:
    """θ5 → 0 puts axis 6 along axes 2, 3, 4 (aligned6 by construction; the UR5's θ5 = 0): only
    θ2 + θ3 + θ4 ± θ6 is then fixed by the orientation, and sp6 meets a double root. Every exact
    solution reproduces the pose; the generating θ1, θ5 are found, and the generating joints
    while θ5 ≥ 1e-7 (below, θ6 moves by ε / θ5); at θ5 = 0 the slots of the generating θ1, θ5
    are singular and θ6 is the seed's — for the UR5, whose links reach wide; the aligned6 arm
    takes the θ6 nearest the seed's that keeps its elbow in reach."""
    robot = make_arm(name)
    solver = ThreeParallelSolver(robot)
    q = np.array([0.4, -0.6, 0.9, 0.3, theta5, -1.1])
    T = robot.fk(q)
    seed = None if seed6 is None else np.array([0.0, 0.0, 0.0, 0.0, 0.0, seed6])
    sol = solver.solve(T, seed)
    pos, ang = fk_errors(robot, sol, T)
    assert sol.exact.any()
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL
    t15 = np.abs(wrap(sol.q[:, [0, 4]] - q[[0, 4]])).max(axis=-1)
    assert np.any(sol.exact & (t15 <= 1e-8)), sol.q
    if theta5 >= 1e-7:
        assert joint_distance(sol.q[sol.exact], q).min() <= 1e-6
    if theta5 == 0.0:
        arm = sol.exact & (t15 <= 1e-8)
        assert sol.singular[arm].all()
        expected = 0.0 if seed6 is None else seed6
        if name == "ur5":
            assert np.all(np.abs(wrap(sol.q[arm, 5] - expected)) <= 1e-12), sol.q
    if theta5 == 1e-3:
        assert not sol.singular[sol.exact & (t15 <= 1e-8)].any()


def _elbow_extreme(robot: Robot, stretched: bool) -> float:
    """θ3 at which e3 q4 is farthest from (stretched) or nearest to axis 2: the components of
    q4 − q3 and q2 − q3 perpendicular to axis 3 aligned (or opposed) after turning by θ3."""
    k, q2, q3, q4 = robot.axes[2], robot.points[1], robot.points[2], robot.points[3]
    a = (q4 - q3) - ((q4 - q3) @ k) * k
    b = (q2 - q3) - ((q2 - q3) @ k) * k
    angle = math.atan2(k @ np.cross(a, b), a @ b)  # rot(k, angle) a ∥ b
    return angle + (math.pi if stretched else 0.0)


@pytest.mark.parametrize("stretched", [True, False], ids=["stretched", "folded"])
def test_elbow_stretched_or_folded(stretched: bool) -> None:
    """θ3 at the elbow's extreme: the two θ3 roots meet. Flagged singular, exact, the generating
    joints found to the √ε the double root allows: the rounding of the elbow's distance (a few
    ulps) splits the double root into two roots √(2δ/f″) apart, here ~0.6e-7 in θ3 and 1e-7 in
    the θ4 that compensates it; which side of 1e-7 depends on the last bits of θ1 (9.2e-8 and
    1.03e-7 for two quartic solvers agreeing to the root's condition number), so the bound is
    DOUBLE_ROOT_ATOL = 10 √ε = 1.5e-7."""
    robot = make_arm("general")
    theta3 = _elbow_extreme(robot, stretched)
    if robot.axes[2] @ robot.axes[1] < 0:
        theta3 = -theta3
    q = np.array([0.4, 0.3, theta3, 0.5, 0.8, -0.6])
    T = robot.fk(q)
    sol = ThreeParallelSolver(robot).solve(T)
    pos, ang = fk_errors(robot, sol, T)
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL
    near = sol.exact & (joint_distance(sol.q, q) <= DOUBLE_ROOT_ATOL)
    assert near.any(), sol.q
    assert sol.singular[near].all()


def _target_point(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Where the solver's point on axis 6 (the foot of the common normal with axis 5) is at q:
    fk's tool frame carries it rigidly."""
    w5, w6, q5, q6 = robot.axes[4], robot.axes[5], robot.points[4], robot.points[5]
    c = w5 @ w6
    d = q6 - q5
    foot = q6 + ((c * (d @ w5) - d @ w6) / (1.0 - c * c)) * w6
    local = np.linalg.solve(robot.home, np.r_[foot, 1.0])
    return (robot.fk(q) @ local)[:3]


@pytest.mark.parametrize("offset", [1e-3, 1e-6, 1e-9, 1e-12, 0.0], ids=str)
def test_axis6_point_near_axis_1(offset: float) -> None:
    """The solver's point on axis 6 10^-k × reach from axis 1 (θ2, θ3 by Newton on its two
    components perpendicular to axis 1, numerical derivatives): the position equation loses
    its θ1 term there and sp6 solves it the other way round. Every exact solution reproduces
    the pose and the generating joints are found."""
    robot = make_arm("general")
    w1, q1 = robot.axes[0], robot.points[0]
    a = unit(np.cross(w1, [0.3, 0.5, 0.8]))
    b = np.cross(w1, a)
    target = offset * robot.length_scale
    rng = np.random.default_rng(27)

    def components(t23: np.ndarray) -> np.ndarray:
        x = _target_point(robot, np.array([0.2, t23[0], t23[1], -0.4, 0.9, 0.3])) - q1
        return np.array([x @ a - target, x @ b])

    for _ in range(50):
        t = rng.uniform(-np.pi, np.pi, 2)
        for _ in range(60):
            f = components(t)
            J = np.column_stack([(components(t + h) - f) / 1e-7 for h in np.eye(2) * 1e-7])
            t = t - np.linalg.lstsq(J, f, rcond=None)[0]
        if np.abs(components(t)).max() <= 1e-15 * robot.length_scale:
            break
    else:
        pytest.fail("no θ2, θ3 put the point there")
    q = np.array([0.2, t[0], t[1], -0.4, 0.9, 0.3])
    T = robot.fk(q)
    sol = ThreeParallelSolver(robot).solve(T)
    pos, ang = fk_errors(robot, sol, T)
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL
    assert joint_distance(sol.q[sol.exact], q).min() <= MATCH_ATOL


# ---------------------------------------------------------------------------------------------
# Out of reach
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["general", "ur5"])
@pytest.mark.parametrize("along", ["k", "across"])
def test_out_of_reach(name: str, along: str) -> None:
    """A target 4 reaches away, along axis 2's direction or across it: valid slots least
    squares, finite, duplicates NaN, and none reaches the pose."""
    robot = make_arm(name)
    T = robot.fk(np.array([0.3, 0.2, 0.1, 0.4, 0.5, 0.6]))
    k = robot.axes[1]
    direction = k if along == "k" else unit(np.cross(k, [0.3, -0.5, 0.8]))
    T[:3, 3] = robot.points[1] + 4.0 * robot.length_scale * direction
    sol = ThreeParallelSolver(robot).solve(T)
    assert sol.valid.any() and sol.least_squares[sol.valid].all()
    assert np.all(np.isfinite(sol.q[sol.valid])) and np.all(np.isnan(sol.q[~sol.valid]))
    pos, _ = fk_errors(robot, sol, T)
    assert pos[sol.valid].min() > FK_CHECK_RTOL


# ---------------------------------------------------------------------------------------------
# The reversed family: axes 3 ∥ 4 ∥ 5
# ---------------------------------------------------------------------------------------------


def test_three_parallel_at_the_wrist_through_robot_ik() -> None:
    """An arm with axes 3 ∥ 4 ∥ 5 (three parallel read backwards): classify says reversed three
    parallel, robot.ik solves it through the reversed chain, every round trip exact."""
    robot = reversed_robot(make_arm("general-antiparallel"))
    c = classify(robot)
    assert c.family is Family.THREE_PARALLEL and c.reversed, c.describe()
    q = uniform_joints(np.random.default_rng(24), 500)
    T = robot.fk(q)
    check_round_trip(robot, q, T, robot.ik(T))


# ---------------------------------------------------------------------------------------------
# Batching, units, construction
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seeded", [False, True])
@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_batch_equals_single_calls(shape: tuple[int, ...], seeded: bool) -> None:
    """Half the poses wrist-singular (aligned6 at θ5 = 0) so that per-pose seeds decide θ6."""
    robot = make_arm("aligned6")
    rng = np.random.default_rng(25)
    check_batch_equals_single_calls(ThreeParallelSolver(robot), robot, shape, seeded, rng)


def test_unit_independence() -> None:
    """The same arm in metres and millimetres: the same angles and flags."""
    rng = np.random.default_rng(26)
    check_unit_independence(ThreeParallelSolver, make_arm("general"), rng, far=5, factor=6.0)


def test_refusals() -> None:
    """Axes 5, 6 one line, or a robot outside the family: ValueError saying so."""
    robot = make_arm("general")
    axes, points = robot.axes.copy(), robot.points.copy()
    axes[5] = axes[4]
    points[5] = points[4] + 0.3 * axes[4]
    with pytest.raises(ValueError, match="axes 5, 6 are one line"):
        ThreeParallelSolver(Robot.from_poe(axes, points, robot.home))
    with pytest.raises(ValueError, match="not exactly in the three-parallel family"):
        ThreeParallelSolver(catalog.load("gsk-rb20"))


def test_every_input_layout_is_solved_by_the_one_c_kernel() -> None:
    """Poses and seeds of any layout, one pose or a batch, reach the one compiled kernel
    "three_parallel" (no per-layout compilation), each bit for bit the answer of C-contiguous
    input, one pose equal to its row of the batch (on every thread: 600 poses). The aligned6
    arm at θ5 = 0 (axis 6 along k: θ6 free) and at an sp6 double root's neighbourhood
    (θ5 = 1e-9, the pair refined and the slot polished on the chain), out of reach and rounded
    poses, so that the seed, the polish and the least-squares paths are all taken."""
    from screwik.solvers import _base

    robot = make_arm("aligned6")
    solver = ThreeParallelSolver(robot)
    address = _base.core_kernel("three_parallel")
    assert solver._address == address
    rng = np.random.default_rng(28)
    joints = uniform_joints(rng, 600)
    joints[:200:2, 4] = 0.0
    joints[1:200:2, 4] = 1e-9
    batch = robot.fk(joints)
    batch[200:260, :3, 3] *= 3.0  # out of reach
    batch[260:320] = np.round(batch[260:320], 6)  # rounded: the rotation made exact
    seeds = uniform_joints(rng, 600)
    reference = solver.solve(batch, seeds)
    assert reference.singular.any() and reference.least_squares.any()
    assert (reference.input_rotation_error > 0.0).any()
    for i in range(0, 600, 7):
        T, seed = batch[i], seeds[i]
        read_only = T.copy()
        read_only.setflags(write=False)
        for pose in (T, read_only, np.asfortranarray(T)):
            for s in (seed, np.repeat(seed, 2)[::2]):
                one = solver.solve(pose, s)
                np.testing.assert_array_equal(one.q, reference.q[i])
                np.testing.assert_array_equal(one.flags, reference.flags[:, i])
                assert one.input_rotation_error == reference.input_rotation_error[i]
    strided_seeds = np.repeat(seeds, 2, axis=1)[:, ::2]
    for poses in (np.asfortranarray(batch), np.repeat(batch, 2, axis=0)[::2]):
        for s in (seeds, strided_seeds):
            got = solver.solve(poses, s)
            np.testing.assert_array_equal(got.q, reference.q)
            np.testing.assert_array_equal(got.flags, reference.flags)
    # θ6 free at θ5 = 0: the seed is read.
    assert not np.array_equal(solver.solve(batch[0]).q, reference.q[0], equal_nan=True)


def test_layout_header_matches_the_packed_fields() -> None:
    """The offsets the C kernel reads (THREE_PARALLEL_* of _core/layout.h, written by setup.py
    when the core is built) are those pack() writes: a _FIELDS edited without rebuilding fails
    here rather than solving garbage."""
    import re

    from screwik.solvers import three_parallel as tp
    from screwik.solvers._slots import field_offsets

    header = core_header("layout.h")
    macros = dict(re.findall(r"#define (\w+) (\d+)", header.read_text()))
    offsets, total = field_offsets(tp._FIELDS)
    want = {f"THREE_PARALLEL_{name.upper()}": offset for name, offset in offsets.items()}
    want |= {"THREE_PARALLEL_N_PARAMS": total, "THREE_PARALLEL_N_SOLUTIONS": tp.N_SOLUTIONS}
    assert {name: int(macros[name]) for name in want} == want
    assert len(ThreeParallelSolver(make_arm("general"))._params) == total
