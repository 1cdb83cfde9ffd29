"""The orthogonal wrist's shortcut (screwik.solvers._wrist): ω6 = ±ω4 and ω5 ⟂ ω4 at zero joints.

The shortcut replaces sp2 and one of the two sp1 of a spherical wrist by closed formulas; it must
answer exactly what the general route (sp2 + sp1, checked against FK and Newton by the other
tests) answers. The reference here is the same solver built with the shortcut turned off
(``orthogonal_sign`` patched to 0: the kernel then takes the sp2 route), on the same poses.
"""

from __future__ import annotations

import numpy as np
import pytest

from closed_form_checks import (
    fk_errors,
    joint_distance,
    offset_wrist_robot,
    spherical_wrist_arm,
    uniform_joints,
    wrap,
)
from screwik import catalog
from screwik.robot import Robot
from screwik.solvers import offset_wrist, spherical_wrist
from screwik.solvers._slots import field_offsets
from screwik.solvers._wrist import orthogonal_sign

X, Y, Z = np.eye(3)


def test_orthogonal_sign() -> None:
    assert orthogonal_sign(X, Y, X) == 1.0
    assert orthogonal_sign(X, Y, -X) == -1.0
    assert orthogonal_sign(Z, X, Z) == 1.0
    # Off by more than round-off: the general route.
    tilted = np.array([1e-13, 1.0, 0.0]) / np.linalg.norm([1e-13, 1.0, 0.0])
    assert orthogonal_sign(X, tilted, X) == 0.0
    bent = np.array([1.0, 0.0, 1e-13]) / np.linalg.norm([1.0, 0.0, 1e-13])
    assert orthogonal_sign(X, Y, bent) == 0.0
    assert orthogonal_sign(X, np.array([0.6, 0.8, 0.0]), -X) == 0.0  # the "aligned" wrist


def _antiparallel_wrist_arm() -> Robot:
    """The offset-wrist arm random-orthogonal-wrist (closed_form_checks) with axis 6 reversed:
    ω6 = −ω4."""
    base = offset_wrist_robot("random-orthogonal-wrist")
    axes = base.axes.copy()
    axes[5] = -axes[5]
    return Robot.from_poe(axes, base.points, base.home)


ARMS = {
    "gsk-rb20": lambda: catalog.load("gsk-rb20"),
    "fanuc-lrmate200id": lambda: catalog.load("fanuc-lrmate200id"),
    "random offset wrist, axis 6 reversed": _antiparallel_wrist_arm,
    "spherical wrist, axes 1, 2 meet": lambda: spherical_wrist_arm(
        np.random.default_rng(204), "meet12", "orthogonal"
    ),
}
MODULES = {"offset-wrist": offset_wrist, "spherical-wrist": spherical_wrist}


def _with_and_without_shortcut(robot: Robot, monkeypatch: pytest.MonkeyPatch):
    """The family's solver for ``robot``, and the same built with the shortcut off."""
    kind = type(robot._ik_solver)
    module = MODULES[robot.family.value]
    with monkeypatch.context() as m:
        m.setattr(module, "orthogonal_sign", lambda *axes: 0.0)
        reference = kind(robot)
    return kind(robot), reference


def _poses(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """Uniform joints, then θ5 = ±10^-k down to the singularity, where the shortcut hands over
    to the general route (|sin θ5| ≤ SINGULAR_RTOL = 1e-10), and θ5 = π. θ5 = 1e-10 itself is
    left out: there the two routes' round-off decides the singular flag either way."""
    q = uniform_joints(rng, 600)
    k = np.repeat(np.array([1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13]), 25)
    q[:300, 4] = rng.choice([-1.0, 1.0], 300) * 10.0 ** -k.astype(float)
    q[300:320, 4] = 0.0
    q[320:340, 4] = np.pi
    return q


@pytest.mark.parametrize("name", list(ARMS))
def test_shortcut_matches_the_sp2_route(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    robot = ARMS[name]()
    solver, reference = _with_and_without_shortcut(robot, monkeypatch)
    field = field_offsets(MODULES[robot.family.value]._FIELDS)[0]["sign46"]
    assert solver._params[field] in (1.0, -1.0)  # these arms take the shortcut ...
    assert reference._params[field] == 0.0  # ... the reference does not
    rng = np.random.default_rng(7)
    q = _poses(robot, rng)
    T = robot.fk(q)
    fast, slow = solver.solve(T, seed=q), reference.solve(T, seed=q)
    for flag in ("valid", "least_squares", "singular"):
        np.testing.assert_array_equal(getattr(fast, flag), getattr(slow, flag))
    # Away from the singularity the angles agree to round-off; near it θ4 and θ6 are each
    # ill-conditioned (their sum is not), so there both are held to the pose instead.
    # (Each slot by its own θ5: the other branches of a pose have other wrist configurations.)
    exact = fast.valid & ~fast.least_squares
    regular = exact & (np.abs(np.sin(np.where(exact, fast.q[..., 4], 0.0))) > 1e-3)
    assert np.abs(wrap(fast.q - slow.q)).max(axis=-1)[regular].max() < 1e-12
    position, rotation = fk_errors(robot, fast, T)
    ref_position, ref_rotation = fk_errors(robot, slow, T)
    # No worse than the general route anywhere (at the singularity itself both take it, and
    # reach its stated accuracy), and at round-off on regular poses.
    assert np.all(position[exact] <= ref_position[exact] + 1e-14)
    assert np.all(rotation[exact] <= ref_rotation[exact] + 1e-14)
    assert position[regular].max() < 1e-14 and rotation[regular].max() < 1e-14
    # The generating joints are among the exact solutions.
    distance = np.where(exact, joint_distance(fast.q, q), np.inf).min(axis=-1)
    assert distance[np.abs(np.sin(q[:, 4])) > 1e-6].max() < 1e-7


def test_seed_decides_theta4_at_the_wrist_singularity() -> None:
    """θ5 = 0 on an orthogonal wrist: the shortcut hands over, θ4 comes from the seed (one-pose
    calls carry the seed in q's first row: the same answer as the batch)."""
    robot = catalog.load("gsk-rb20")
    q = np.array([0.3, -0.4, 0.5, 0.0, 0.0, 0.2])
    T = robot.fk(q)
    for seed4 in (-2.0, 0.7, 3.0):
        seed = np.array([0.0, 0.0, 0.0, seed4, 0.0, 0.0])
        one = robot.ik(T, seed=seed)
        batch = robot.ik(T[None], seed=seed[None])
        np.testing.assert_array_equal(one.q, batch.q[0])
        exact = one.valid & ~one.least_squares & one.singular
        assert exact.any()
        theta4 = one.q[exact, 3]
        assert np.all(np.isclose(wrap(theta4 - seed4), 0.0, atol=1e-12)
                      | np.isclose(np.abs(wrap(theta4 - seed4)), np.pi, atol=1e-12))  # fmt: skip
