"""Classification (screwik.families), the reversed chain and calibrated (nearly-in-family) arms.

References: the catalog arms' layouts as their sources describe them (the paper's Figure 1 for
the GSK-RB20: axes z, y, y, x, y, x; UR's D-H table for the UR5: axes 2, 3, 4 parallel, axes 5,
6 meeting), the inverse of a rigid transform written out here, and poses from ``Robot.fk``
(tested against D-H chains in tests/test_robot.py) at known joints.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from closed_form_checks import (
    calibrated,
    check_refined_round_trip,
    core_header,
    recovered,
    worst_fk_error,
)
from screwik import catalog, classify
from screwik.families import Family, family_matches, ideal_model
from screwik.robot import Robot
from screwik.solvers.reversed import reversed_robot
from screwik.tolerances import FK_CHECK_RTOL, GEOMETRY_RTOL, NEAR_FAMILY_RTOL


def inverse(T: np.ndarray) -> np.ndarray:
    out = np.zeros_like(T)
    R_t = np.swapaxes(T[..., :3, :3], -1, -2)
    out[..., :3, :3] = R_t
    out[..., :3, 3] = -(R_t @ T[..., :3, 3, None])[..., 0]
    out[..., 3, 3] = 1.0
    return out


# ---------------------------------------------------------------------------------------------
# Classification
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "family"),
    [
        ("gsk-rb20", Family.OFFSET_WRIST),
        ("puma560", Family.OFFSET_WRIST),
        ("abb-irb2400", Family.OFFSET_WRIST),
        ("kuka-kr6-r700-sixx", Family.OFFSET_WRIST),
        ("ur5", Family.UR_TYPE),
    ],
)
def test_catalog_arms_are_exactly_in_their_family(name: str, family: Family) -> None:
    robot = catalog.load(name)
    c = classify(robot)
    assert c.family is family and not c.reversed
    assert c.exact and c.family_distance <= GEOMETRY_RTOL
    assert robot.family is family
    assert family.value in c.describe()


def test_facts_of_the_gsk_rb20() -> None:
    """Figure 1: axes z, y, y, x, y, x; axes 2 and 3 parallel 650 mm apart (a2); axes 4, 5, 6
    meet at the wrist centre; axes 1 and 2 are skew by the shoulder offset d1 = 190 mm."""
    robot = catalog.load("gsk-rb20")
    pairs = {p.joints: p for p in classify(robot).pairs}
    assert len(pairs) == 15
    assert pairs[(2, 3)].parallel and not pairs[(2, 3)].intersecting
    assert pairs[(2, 3)].distance * robot.length_scale == pytest.approx(0.650, abs=1e-12)
    assert pairs[(4, 5)].intersecting and pairs[(5, 6)].intersecting
    assert pairs[(4, 6)].parallel  # both along x at zero joints
    assert not pairs[(1, 2)].parallel and not pairs[(1, 2)].intersecting
    assert pairs[(1, 2)].distance * robot.length_scale == pytest.approx(0.190, abs=1e-12)
    assert pairs[(1, 2)].angle == pytest.approx(math.pi / 2, abs=1e-15)


def test_reversed_robot_is_the_inverse_chain() -> None:
    """FK of the reversed chain at the reversed joints is the inverse pose (module docstring of
    screwik.solvers.reversed), for a catalog arm with a non-trivial home rotation."""
    robot = catalog.load("abb-irb2400")
    rev = reversed_robot(robot)
    q = np.random.default_rng(3).uniform(-math.pi, math.pi, (50, 6))
    np.testing.assert_allclose(rev.fk(q[:, ::-1]), inverse(robot.fk(q)), atol=1e-12)
    np.testing.assert_allclose(reversed_robot(rev).fk(q), robot.fk(q), atol=1e-12)


def test_reversed_family_is_recognised_and_solved() -> None:
    """The GSK-RB20 read backwards has its spherical "wrist" at the base (axes 1, 2, 3 meet) and
    axes 4 ∥ 5: the offset-wrist family, reversed. robot.ik solves it through the reversed
    chain; the generating joints come back and every solution reproduces its pose."""
    rev = reversed_robot(catalog.load("gsk-rb20"))
    c = classify(rev)
    assert c.family is Family.OFFSET_WRIST and c.reversed and c.exact
    rng = np.random.default_rng(11)
    q = rng.uniform(-math.pi, math.pi, (300, 6))
    T = rev.fk(q)
    sols = rev.ik(T, seed=q)
    assert recovered(q, sols).all()
    assert worst_fk_error(rev, T, sols) <= FK_CHECK_RTOL
    one = rev.ik(T[0], seed=q[0])
    np.testing.assert_array_equal(one.q, sols.q[0])


@pytest.mark.parametrize("tilt", [0.1, 1e-6])
def test_a_tilted_axis_3_leaves_the_offset_wrist_family(tilt: float) -> None:
    """Axis 3 of the GSK-RB20 turned by ``tilt`` about x: axes 2 and 3 are no longer parallel,
    the wrist is still spherical. An exact family is preferred to a near one; within 2e-3 the
    offset-wrist family still matches, nearly, with deviation sin(tilt)."""
    gsk = catalog.load("gsk-rb20")
    axes = gsk.axes.copy()
    axes[2] = [0.0, math.cos(tilt), math.sin(tilt)]
    robot = Robot.from_poe(axes, gsk.points, gsk.home)
    c = classify(robot)
    assert c.family is Family.SPHERICAL_WRIST and c.exact and not c.reversed
    near = [m for m in family_matches(robot) if m.family is Family.OFFSET_WRIST]
    if tilt < NEAR_FAMILY_RTOL:
        assert len(near) == 1 and not near[0].exact and not near[0].reversed
        assert near[0].family_distance == pytest.approx(math.sin(tilt), rel=1e-9)
    else:
        assert near == []
    assert family_matches(robot)[-1].family is Family.GENERAL


# ---------------------------------------------------------------------------------------------
# Calibrated arms: ideal model, then Newton on the true model
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("tilt", [1e-9, 1e-6, 1e-3])
def test_calibrated_gsk_rb20_axis_tilted(tilt: float) -> None:
    """The issue's case: axis 3 tilted by 1e-9, 1e-6, 1e-3 rad and every point moved by 1e-6
    of reach: the generating joints are always among the exact solutions."""
    rng = np.random.default_rng(int(-math.log10(tilt)))
    robot = calibrated(catalog.load("gsk-rb20"), tilt, 1e-6, rng, axes_tilted=1)
    assert check_refined_round_trip(robot, Family.OFFSET_WRIST, rng, 500) == 1.0


@pytest.mark.parametrize("name", ["gsk-rb20", "puma560", "abb-irb2400"])
def test_calibrated_arm_every_axis_tilted(name: str) -> None:
    """Harsher: every axis tilted by 1e-6 rad and every point moved by 1e-6 of reach."""
    rng = np.random.default_rng(6)
    robot = calibrated(catalog.load(name), 1e-6, 1e-6, rng)
    assert check_refined_round_trip(robot, Family.OFFSET_WRIST, rng, 500) == 1.0


def test_calibrated_arm_far_from_ideal_falls_back_to_the_general_solver() -> None:
    """Every axis off by 1e-3 rad and every point by 1e-3 of reach (a poorly built arm): near
    double singularities the true model's solutions move far from the ideal model's and some
    branches do not converge. Those poses go to the general 6R solver on the true model: no
    branch is left unconverged and the generating joints are found (refinement alone lost them
    in 12 of 5,000 poses; with the fallback 0 of 5,000, seed 42). The result has 16 slots."""
    rng = np.random.default_rng(42)
    robot = calibrated(catalog.load("gsk-rb20"), 1e-3, 1e-3, rng)
    assert check_refined_round_trip(robot, Family.OFFSET_WRIST, rng, 1000) >= 0.999
    q = rng.uniform(-math.pi, math.pi, (1000, 6))
    sols = robot.ik(robot.fk(q))
    assert sols.q.shape == (1000, 16, 6) and robot.n_solutions == 16
    assert catalog.load("gsk-rb20").n_solutions == 8
    assert not sols.unconverged.any()
    assert recovered(q, sols).mean() >= 0.999


def test_ideal_model_is_exact_and_close() -> None:
    """The ideal model of a calibrated arm is exactly in the family, and moves its axes by
    about the deviation: FK differs from the true model by a few deviations × reach."""
    rng = np.random.default_rng(5)
    robot = calibrated(catalog.load("gsk-rb20"), 1e-4, 1e-5, rng)
    ideal = ideal_model(robot)
    c_ideal = classify(ideal)
    assert c_ideal.family is Family.OFFSET_WRIST and c_ideal.exact
    q = rng.uniform(-math.pi, math.pi, (200, 6))
    gap = np.abs(ideal.fk(q) - robot.fk(q))
    assert gap[..., :3, 3].max() <= 20 * 1e-4 * robot.length_scale
    assert gap[..., :3, :3].max() <= 20 * 1e-4
    # Regression: the ideal model stored its axes' points at the common-normal feet, which moved
    # length_scale (1.35 m against 1.77 m for a calibrated GSK-RB20) and with it the tolerances.
    assert ideal.length_scale == pytest.approx(robot.length_scale, rel=20 * 1e-4)
    np.testing.assert_allclose(ideal.points, robot.points, atol=20 * 1e-4 * robot.length_scale)
    assert ideal_model(catalog.load("puma560")) is not None


def test_calibrated_arm_out_of_reach_is_least_squares_not_unconverged() -> None:
    """A pose beyond reach: the ideal model's closest configurations, flagged least squares."""
    rng = np.random.default_rng(8)
    robot = calibrated(catalog.load("gsk-rb20"), 1e-5, 1e-6, rng)
    T = np.eye(4)
    T[:3, 3] = [5.0, 0.0, 1.0]  # metres: far beyond the ~2 m reach
    sols = robot.ik(T)
    assert sols.valid.any() and (sols.least_squares == sols.valid).all()
    assert not sols.exact.any() and not sols.unconverged.any()


def test_least_sensitive_direction_is_the_last_right_singular_vector() -> None:
    """Against NumPy's SVD (LAPACK), on random and nearly rank-deficient 6 × 6 matrices (the C
    kernel of src/screwik/_core/chain.h that the refinement calls)."""
    from screwik._onepose import least_sensitive_direction

    rng = np.random.default_rng(4)
    for k in range(20):
        J = rng.normal(size=(6, 6))
        if k % 2:
            J[:, 5] = J[:, 4] + 10.0 ** -rng.uniform(3, 9) * rng.normal(size=6)
        out = np.empty(6)
        sigma = least_sensitive_direction(J, out)
        _, S, vt = np.linalg.svd(J)
        assert abs(abs(out @ vt[-1]) - 1.0) <= 1e-10
        assert sigma == pytest.approx(S[-1], rel=1e-6, abs=1e-7 * S[0])


def test_refined_layout_header_matches_the_packed_fields() -> None:
    """The offsets the C refinement reads (_core/layout.h, REFINED_*, written by setup.py) are
    those RefinedSolver packs, and every retry step has its place (the last field)."""
    import re

    from screwik.solvers import refined
    from screwik.solvers._slots import field_offsets

    header = core_header("layout.h")
    macros = dict(re.findall(r"#define (\w+) (\d+)", header.read_text()))
    offsets, total = field_offsets(refined._FIELDS)
    want = {f"REFINED_{name.upper()}": offset for name, offset in offsets.items()}
    want["REFINED_N_PARAMS"] = total
    assert {name: int(macros[name]) for name in want} == want
    assert refined._FIELDS[-1] == ("retry_steps", len(refined._RETRY_STEPS))
    solver = calibrated(catalog.load("ur5"), 1e-4, 1e-5, np.random.default_rng(1))._ik_solver
    assert isinstance(solver, refined.RefinedSolver)
    assert solver._params.shape == (total,)
    np.testing.assert_array_equal(solver._params[offsets["retry_steps"] :], refined._RETRY_STEPS)


def test_calibrated_one_pose_equals_its_batch(monkeypatch: pytest.MonkeyPatch) -> None:
    """A calibrated arm's one-pose path (refined and widened in one compiled call, compensation
    and the general solver only when that call reports a pose in doubt) gives bit for bit the
    solutions and flags of the batch path, on a poorly built arm (every axis off by 1e-3 rad)
    where all three outcomes occur: wrist-singular poses with their seeds, and one beyond
    reach."""
    from screwik.solvers.refined import RefinedSolver

    rng = np.random.default_rng(42)
    robot = calibrated(catalog.load("gsk-rb20"), 1e-3, 1e-3, rng)
    q = rng.uniform(-math.pi, math.pi, (300, 6))
    q[::5, 4] = 0.0
    T = robot.fk(q)
    T[7, :3, 3] = [5.0, 0.0, 1.0]  # beyond the ~2 m reach
    seeds = rng.uniform(-math.pi, math.pi, (300, 6))
    batch = robot.ik(T, seeds)
    calls = {"_compensate": 0, "_fall_back": 0}
    for name in calls:
        original = getattr(RefinedSolver, name)

        def counted(self, *args, _original=original, _name=name):  # type: ignore[no-untyped-def]
            calls[_name] += 1
            return _original(self, *args)

        monkeypatch.setattr(RefinedSolver, name, counted)
    for m in range(T.shape[0]):
        one = robot.ik(T[m], seeds[m])
        np.testing.assert_array_equal(one.flags, batch.flags[:, m])
        np.testing.assert_array_equal(one.q, batch.q[m])
        assert one.input_rotation_error == batch.input_rotation_error[m]
    assert calls["_compensate"] > 0 and 0 < calls["_fall_back"] < T.shape[0], calls


def test_large_calibrated_batch_is_solved_in_parts(monkeypatch: pytest.MonkeyPatch) -> None:
    """A calibrated arm's batch larger than CHUNK_POSES is solved part by part into one result
    (the memory of the result, not twice it): the same solutions and flags as in one piece,
    a per-pose seed still applied to its own pose, and a bad pose named by its index in the
    whole batch."""
    import screwik.solvers.refined as refined

    rng = np.random.default_rng(21)
    robot = calibrated(catalog.load("ur5"), 1e-4, 1e-5, rng)
    q = rng.uniform(-math.pi, math.pi, (3, 10, 6))
    q[:, ::3, 4] = 0.0  # wrist-singular: the seed decides the free joint
    T = robot.fk(q)
    seeds = rng.uniform(-math.pi, math.pi, (3, 10, 6))
    whole = robot.ik(T, seeds)
    monkeypatch.setattr(refined, "CHUNK_POSES", 7)
    parts = robot.ik(T, seeds)
    assert parts.q.shape == whole.q.shape == (3, 10, 16, 6)
    np.testing.assert_array_equal(parts.flags, whole.flags)
    np.testing.assert_allclose(parts.q, whole.q, rtol=0, atol=0, equal_nan=True)
    np.testing.assert_array_equal(parts.input_rotation_error, whole.input_rotation_error)
    bad = T.copy()
    bad[2, 4, 0, 0] = 7.0  # not a rotation
    with pytest.raises(ValueError, match=r"^T at index \(2, 4\) "):
        robot.ik(bad)


def test_deviation_is_the_former_name_of_family_distance() -> None:
    """``Classification.deviation`` (the README's name until the rename) still answers, with a
    DeprecationWarning, the same number as ``family_distance``."""
    robot = calibrated(catalog.load("gsk-rb20"), 1e-5, 1e-5, np.random.default_rng(5))
    c = classify(robot)
    assert c.family_distance > 0.0
    with pytest.warns(DeprecationWarning, match="family_distance"):
        assert c.deviation == c.family_distance
