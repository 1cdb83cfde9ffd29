"""The general 6R solver: round trips on the CRX-10iA/L, the HC10 and random arms; cross-checks.

Recall is measured against the joints that generated each pose (seeded, so every number here is
deterministic). Every returned exact solution is checked by FK. Independent references
(tests/reference_general.py, plain numpy): the textbook 24 × 24 eigen route for the solution
counts, an SVD and a constrained Gauss–Newton solve to classify each generating configuration
(regular, singular, on a curve of solutions), and the closed forms (NIKA-T, the UR solver) on the
arms that have one. The floors below are measurements with a margin, stated at each test; the
full sweeps (5,000 poses per arm and kind, timings, peers) are in benchmarks/general.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from closed_form_checks import core_header
from reference_general import (
    configuration_kind,
    eigen_count,
    fk_indistinguishable,
    random_robot,
)
from screwik import catalog
from screwik.robot import Robot
from screwik.solutions import IKSolutions
from screwik.solvers import solver_for
from screwik.solvers.general import ARRANGEMENTS, GeneralSolver
from screwik.tolerances import FK_CHECK_RTOL

COBOTS = ["fanuc-crx-10ia-l", "yaskawa-hc10"]
_solvers: dict[str, GeneralSolver] = {}


def _solver(robot: Robot) -> GeneralSolver:
    """One solver per arm for the whole module (its arrangements are measured on construction)."""
    key = robot.name or ""
    if key not in _solvers:
        _solvers[key] = GeneralSolver(robot)
    return _solvers[key]


def _wrapped(d: np.ndarray) -> np.ndarray:
    return np.abs(np.angle(np.exp(1j * d)))


def _joints(kind: str, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    if kind == "uniform":
        return rng.uniform(-np.pi, np.pi, size=(n, 6))
    return rng.integers(-4, 5, size=(n, 6)) * (np.pi / 4)  # multiples of π/4, π included


def _check_exact(robot: Robot, T: np.ndarray, sols: IKSolutions) -> None:
    """Every exact solution reproduces its pose to FK_CHECK_RTOL; invalid slots are NaN."""
    exact = sols.exact
    F = robot.fk(np.where(exact[..., None], sols.q, 0.0))
    pos = np.linalg.norm(F[..., :3, 3] - T[:, None, :3, 3], axis=-1) / robot.length_scale
    # the rotation angle between the two: ‖R1 − R2‖_F = 2√2 sin(angle / 2)
    frob = np.linalg.norm(F[..., :3, :3] - T[:, None, :3, :3], axis=(-2, -1))
    rot = 2.0 * np.arcsin(np.minimum(frob / (2.0 * np.sqrt(2.0)), 1.0))
    assert np.all(pos[exact] <= FK_CHECK_RTOL)
    assert np.all(rot[exact] <= FK_CHECK_RTOL)
    assert np.all(np.isnan(sols.q[~sols.valid]))


def _solve(robot: Robot, joints: np.ndarray) -> tuple[np.ndarray, IKSolutions, np.ndarray]:
    """Poses of ``joints``, their solutions (checked), and the distance (max joint, wrapped)
    from each generating joint vector to the nearest exact solution."""
    T = np.ascontiguousarray(robot.fk(joints))
    sols = _solver(robot).solve(T)
    assert sols.q.shape == (joints.shape[0], 16, 6)
    _check_exact(robot, T, sols)
    d = _wrapped(sols.q - joints[:, None, :]).max(axis=-1)
    nearest = np.where(sols.exact, d, np.inf).min(axis=-1)
    return T, sols, nearest


# Measured: no miss in 15,000 uniform poses per cobot (benchmarks/general.py and seeds 5, 6);
# the floor allows one in a thousand.
@pytest.mark.parametrize("name", COBOTS)
def test_cobots_recover_uniform_joints(name: str) -> None:
    robot = catalog.load(name)
    _, sols, nearest = _solve(robot, _joints("uniform", 1000, 7))
    assert np.mean(nearest < 1e-6) >= 0.999
    assert np.all(sols.n_exact >= 1)


@pytest.mark.parametrize("name", COBOTS)
def test_cobots_recover_multiples_of_quarter_pi(name: str) -> None:
    """Joints at multiples of π/4: a third of these configurations are singular and a tenth lie
    on a curve of solutions (self-motion), classified independently. Measured on 2,000 poses:
    regular 1.0000; singular within 1e-6 0.985 (CRX) / 0.998 (HC10) — Newton converges only
    linearly into a singular solution, whose joints are determined to about √ε — and within
    1e-3 0.998; on a curve, the solver returns points of it, exact and flagged singular."""
    robot = catalog.load(name)
    joints = _joints("quarter", 1000, 8)
    T, sols, nearest = _solve(robot, joints)
    kinds = np.array([configuration_kind(robot, q) for q in joints])
    regular, singular, curve = (kinds == k for k in ("regular", "singular", "self-motion"))
    assert regular.sum() > 500 and singular.sum() > 200 and curve.sum() > 40
    assert np.mean(nearest[regular] < 1e-6) >= 0.999
    assert np.mean(nearest[singular] < 1e-6) >= 0.97
    assert np.mean(nearest[singular] < 1e-3) >= 0.99
    assert np.all(sols.n_exact[curve] >= 1)
    assert np.all((sols.singular & sols.exact)[curve].any(axis=-1))
    # a singular miss beyond 1e-6 is still a configuration no FK check tells from the truth
    for i in np.flatnonzero(singular & (nearest >= 1e-6) & (nearest < 1e-3))[:5]:
        k = int(np.argmin(np.where(sols.exact[i], _wrapped(sols.q[i] - joints[i]).max(-1), 9)))
        assert fk_indistinguishable(robot, T[i], sols.q[i, k], joints[i]) or nearest[i] < 1e-5


# Measured on 3,000 uniform and 3,000 π/4 poses of each of the seeded arms 0..3: recall 1.0000.
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("kind", ["uniform", "quarter"])
def test_random_arms_recover_joints(seed: int, kind: str) -> None:
    robot = random_robot(seed)
    _, _, nearest = _solve(robot, _joints(kind, 400, 100 + seed))
    assert np.mean(nearest < 1e-6) >= 0.9975


@pytest.mark.parametrize("robot", [catalog.load(n) for n in COBOTS] + [random_robot(0)],
                         ids=[*COBOTS, "random-0"])  # fmt: skip
def test_solution_counts_equal_the_eigen_route(robot: Robot) -> None:
    """The count of distinct solutions equals the independent eigen route's (the union over the
    solver's arrangements: one arrangement's eigenvectors lose solutions at double roots)."""
    solver = _solver(robot)
    joints = _joints("uniform", 20, 11)
    sols = solver.solve(robot.fk(joints))
    for i, q in enumerate(joints):
        assert sols.n_exact[i] == eigen_count(robot, robot.fk(q), solver.arrangements)


@pytest.mark.parametrize(("name", "kind"), [("gsk-rb20", "uniform"), ("puma560", "uniform"),
                                            ("puma560", "quarter"), ("ur5", "uniform"),
                                            ("ur5", "quarter")])  # fmt: skip
def test_same_solution_set_as_closed_form(name: str, kind: str) -> None:
    """On arms with a closed form, the general solver (called directly) returns exactly the
    closed form's solutions, at every pose where the closed form flags no singularity (there
    the solution set is a curve and each solver picks its own points). Measured: every such
    pose of 1,000 per case; GSK-RB20 at multiples of π/4: 488 of 495 (not asserted here)."""
    robot = catalog.load(name)
    general = GeneralSolver(robot)
    closed = solver_for(robot)
    joints = _joints(kind, 300, 3)
    T = np.ascontiguousarray(robot.fk(joints))
    g, c = general.solve(T), closed.solve(T)
    _check_exact(robot, T, g)
    compared = 0
    for i in range(joints.shape[0]):
        if c.singular[i].any():
            continue
        compared += 1
        qg, qc = g.q[i][g.exact[i]], c.q[i][c.exact[i]]
        d = _wrapped(qg[:, None, :] - qc[None, :, :]).max(axis=-1)
        assert np.all(d.min(axis=1) < 1e-6)  # every general solution is a closed-form one
        assert np.all(d.min(axis=0) < 1e-6)  # and every closed-form solution is found
    assert compared >= 100


def test_robot_ik_uses_the_general_solver_for_cobots() -> None:
    robot = catalog.load("fanuc-crx-10ia-l")
    assert isinstance(solver_for(robot), GeneralSolver)
    q = np.array([0.3, -0.4, 0.5, 0.6, -0.7, 0.8])
    sols = robot.ik(robot.fk(q))
    assert sols.q.shape == (16, 6) and robot.n_solutions == 16
    assert np.any(np.all(_wrapped(sols.q[sols.exact] - q) < 1e-9, axis=-1))


def test_batch_equals_single_calls() -> None:
    """The batch (on every thread: 600 poses, above PARALLEL_MIN) and the one-pose C call run
    the same C kernel: the same answers, bit for bit."""
    robot = catalog.load("yaskawa-hc10")
    solver = _solver(robot)
    joints = np.random.default_rng(4).uniform(-np.pi, np.pi, size=(3, 1, 200, 6))
    joints[0, 0, :50, 4] = 0.0  # wrist singular
    T = robot.fk(joints)
    T[1, 0, :20, :3, 3] *= 3.0  # out of reach: least squares
    T[2, 0, :20] = np.round(T[2, 0, :20], 6)  # rounded: the rotation made exact
    batch = solver.solve(T)
    assert batch.q.shape == (3, 1, 200, 16, 6)
    for index in np.ndindex(3, 1, 200):
        one = solver.solve(T[index])
        np.testing.assert_array_equal(batch.flags[(slice(None), *index)], one.flags)
        np.testing.assert_array_equal(batch.q[index], one.q)
        assert batch.input_rotation_error[index] == one.input_rotation_error
    assert batch.singular.any() and batch.least_squares.any()
    assert (batch.input_rotation_error > 0.0).any()


@pytest.mark.parametrize("where", [(5.0, 0.0, 0.5), (0.3, -2.0, 1.2)])
def test_unreachable_pose_gives_the_closest_configurations(where: tuple) -> None:
    """Out of reach: at least one slot, every valid one flagged least squares, none exact, and
    each a local minimiser of (distance / reach)² + angle² (no small joint step improves it)."""
    robot = catalog.load("fanuc-crx-10ia-l")
    T = np.eye(4)
    T[:3, 3] = where  # beyond the 1.4 m reach
    sols = _solver(robot).solve(T)
    assert sols.n_exact == 0
    assert sols.valid.any()
    assert np.all(sols.least_squares[sols.valid])
    L = robot.length_scale

    def error(q: np.ndarray) -> float:
        """√((tool point distance / reach)² + rotation angle²): what the solver minimises."""
        F = robot.fk(q)
        frob = np.linalg.norm(F[:3, :3] - T[:3, :3])
        angle = 2.0 * np.arcsin(min(frob / (2.0 * np.sqrt(2.0)), 1.0))
        return float(np.hypot(np.linalg.norm(F[:3, 3] - T[:3, 3]) / L, angle))

    rng = np.random.default_rng(1)
    for k in np.flatnonzero(sols.valid):
        q = sols.q[k]
        assert error(q) > 1e-3
        for step in rng.normal(size=(10, 6)) * 1e-3:
            assert error(q + step) >= error(q) - 1e-12


def test_rounded_pose_is_solved_exactly() -> None:
    """A pose rounded to 7 digits is read as its nearest rotation (the shared target reader)."""
    robot = catalog.load("yaskawa-hc10")
    q = np.array([0.2, 0.4, -0.3, 1.0, 0.5, -0.6])
    T = np.round(robot.fk(q), 7)
    sols = _solver(robot).solve(T)
    assert 0.0 < float(sols.input_rotation_error) < 1e-6
    assert np.any(_wrapped(sols.q[sols.exact] - q).max(axis=-1) < 1e-5)


@pytest.mark.parametrize(
    ("T", "needle"),
    [
        (np.full((4, 4), np.nan), "NaN"),
        (np.diag([1.0, 1.0, 1.0, 2.0]), "bottom row"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "not a rotation"),
        (np.eye(3), "shape"),
        (np.eye(4) * (1 + 1j), "complex"),
    ],
)
def test_bad_pose_rejected(T: np.ndarray, needle: str) -> None:
    solver = _solver(random_robot(0))
    with pytest.raises(ValueError, match=needle):
        solver.solve(T)
    with pytest.raises(ValueError, match=needle if needle != "shape" else "shape"):
        solver.solve(np.stack([np.eye(4), T]) if T.shape == (4, 4) else T[None])


def test_bad_seed_rejected() -> None:
    solver = _solver(random_robot(0))
    with pytest.raises(ValueError, match="seed"):
        solver.solve(np.eye(4), seed=np.zeros(5))


@pytest.mark.parametrize("bad", [[(False, 7, 0)], [(True, 0, 3)], [], [ARRANGEMENTS[0]] * 4])
def test_bad_arrangements_rejected(bad: list) -> None:
    with pytest.raises(ValueError, match="arrangements"):
        GeneralSolver(random_robot(0), arrangements=tuple(bad))


def _urdf_fk(axes, origins, tool: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Independent URDF chain product: each joint = Trans(origin) · rot(axis, q) (rpy = 0)."""
    T = np.eye(4)
    for axis, origin, angle in zip(axes, origins, q, strict=True):
        k = np.asarray(axis, dtype=float)
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        step = np.eye(4)
        step[:3, 3] = origin
        R = np.eye(4)
        R[:3, :3] = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
        T = T @ step @ R
    return T @ tool


@pytest.mark.parametrize("name", COBOTS)
def test_catalog_fk_equals_urdf_chain(name: str) -> None:
    module = {"fanuc-crx-10ia-l": "fanuc_crx_10ia_l", "yaskawa-hc10": "yaskawa_hc10"}[name]
    mod = __import__(f"screwik.catalog.{module}", fromlist=["AXES"])
    robot = catalog.load(name)
    roll, pitch, yaw = mod.TOOL_RPY
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))  # fmt: skip
    tool = np.eye(4)
    tool[:3, :3] = (
        np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    )
    tool[:3, 3] = getattr(mod, "TOOL_XYZ", (0.0, 0.0, 0.0))
    for q in np.random.default_rng(9).uniform(-np.pi, np.pi, size=(20, 6)):
        np.testing.assert_allclose(
            robot.fk(q), _urdf_fk(mod.AXES, mod.ORIGINS, tool, q), atol=1e-12
        )
    assert catalog.info(name).verified


def test_layout_header_matches_the_packed_fields() -> None:
    """The offsets the C kernel reads (_core/layout.h, written by setup.py when the core is
    built) are those _pack writes: a _FIELDS or chain layout edited without rebuilding fails
    here rather than solving garbage."""
    import re

    from screwik import _chain
    from screwik.solvers import general
    from screwik.solvers._slots import field_offsets

    header = core_header("layout.h")
    macros = dict(re.findall(r"#define (\w+) (\d+)", header.read_text()))
    offsets, total = field_offsets(general._FIELDS)
    want = {f"GENERAL_{name.upper()}": offset for name, offset in offsets.items()}
    want |= {"GENERAL_N_PARAMS": total, "GENERAL_N_SOLUTIONS": general.N_SOLUTIONS}
    want |= {"GENERAL_MAX_ARRANGEMENTS": general.MAX_ARRANGEMENTS}
    want |= {"CHAIN_JOINT": _chain._JOINT, "CHAIN_HOME_R": _chain._HOME_R}
    want |= {"CHAIN_HOME_P": _chain._HOME_P, "CHAIN_SCALE": _chain._SCALE}
    want |= {"CHAIN_SIZE": _chain.CHAIN_SIZE}
    assert {name: int(macros[name]) for name in want} == want
