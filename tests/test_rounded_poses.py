"""Rounded poses (float32, 6 or 9 significant digits, rotation noise): solved exactly on the
nearest rotation, the generating joints recovered to the precision of the input.

The bound, derived from the rounding. Rounding T (unit round-off u: 2⁻²⁴ for float32,
5·10⁻ᵈ for d significant digits) moves each rotation entry by at most u and each coordinate p_i
by at most u |p_i|. The solver replaces the rounded rotation R̃ by its nearest rotation R′, and
‖R′ − R̃‖_F ≤ ‖R − R̃‖_F (R is a rotation too), so ‖R′ − R‖_F ≤ 2‖R̃ − R‖_F ≤ 6u, a rotation
angle of at most ‖R′ − R‖_F / √2 ≤ 3√2 u. The pose solved is therefore off the generating one by
δx = (δp / L, δω) with ‖δx‖ ≤ u √((|p|/L)² + 18) (L the length scale), and to first order the
solution moves by δq = J_x⁻¹ δx, J_x the Jacobian of (tool position / L, orientation):

    max_j |θ_j − θ_j,generating| ≤ ‖J_x⁻¹‖₂ · u √((|p|/L)² + 18)   (first order).

The first-order regime is where that bound is below 1e-3 rad (the second-order term is then
≲ 1e-3 of it); asserted with a factor 1.1. For rotation noise E added to the rotation block,
‖δω‖ ≤ √2 ‖E‖_F and δp = 0. ``input_rotation_error`` is checked against the SVD polar factor
U Vᵀ (numpy), independent of the solver's Björck iteration.

On 5da21c4 the recovery test failed for every arm and kind: float32, 9-digit and noisy poses
had no exact solution at all (0 exact solutions on every first-order pose), the 6-digit ones were
refused, and ``input_rotation_error`` did not exist. On main before INPUT_RTOL = 2e-6 the 6-digit
poses were still refused (21% of them have |RᵀR − I| > 1e-6: "not a rotation"), and an arm
solved through its reversed chain (gsk-rb20-reversed) had exact solutions 4.5e-8 × L off a
float32 pose and 9e-7 × L off a 6-digit one (the rounded rotation was inverted before it was
made a rotation).
"""

from __future__ import annotations

import numpy as np
import pytest

from closed_form_checks import fk_errors, joint_distance, offset_wrist_arm
from screwik import catalog
from screwik.robot import Robot
from screwik.solvers.reversed import reversed_robot
from screwik.tolerances import FK_CHECK_RTOL

N_POSES = 1500
ARMS = [
    "gsk-rb20",
    "puma560",
    "kuka-kr6-r700-sixx",
    "gsk-rb20-mm",
    "random-both-offsets",
    "gsk-rb20-reversed",
]
FIRST_ORDER = 1e-3


def make(name: str) -> Robot:
    if name == "gsk-rb20-mm":
        return catalog.load("gsk-rb20").in_unit("mm")
    if name == "random-both-offsets":
        return offset_wrist_arm(np.random.default_rng(31), shoulder=0.2, lateral=0.12)
    if name == "gsk-rb20-reversed":  # in the family read backwards: the reversed solver's path
        return reversed_robot(catalog.load("gsk-rb20"))
    return catalog.load(name)


def significant(x: np.ndarray, digits: int) -> np.ndarray:
    """x rounded to ``digits`` significant decimal digits (0 stays 0)."""
    with np.errstate(divide="ignore"):
        exponent = np.floor(np.log10(np.abs(np.where(x == 0.0, 1.0, x))))
    factor = 10.0 ** (digits - 1 - exponent)
    return np.round(x * factor) / factor


def rounded(
    T: np.ndarray, kind: str, length_scale: float, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """The rounded poses and, per pose, the a-priori bound of ‖δx‖ (module docstring)."""
    p = np.linalg.norm(T[..., :3, 3], axis=-1) / length_scale
    if kind == "float32":
        u = 2.0**-24
        T_in = T.astype(np.float32).astype(np.float64)
    elif kind.startswith("digits"):
        digits = int(kind[len("digits") :])
        u = 0.5 * 10.0 ** (1 - digits)
        T_in = significant(T, digits)
    else:  # "noise<sigma>": Gaussian noise on the rotation block only
        sigma = float(kind[len("noise") :])
        E = sigma * rng.normal(size=(*T.shape[:-2], 3, 3))
        T_in = T.copy()
        T_in[..., :3, :3] += E
        return T_in, np.sqrt(2.0) * np.linalg.norm(E, axis=(-2, -1))
    return T_in, np.asarray(u * np.sqrt(p**2 + 18.0))


def x_jacobian_inverse_norm(robot: Robot, q: np.ndarray, T: np.ndarray) -> np.ndarray:
    """‖J_x⁻¹‖₂ with J_x = [[I, −p̂], [0, I]] J_s, translation rows / L (module docstring)."""
    J = robot.jacobian(q)
    p = T[..., :3, 3]
    v, w = J[..., :3, :], J[..., 3:, :]
    v_point = v + np.cross(w, p[..., :, None], axis=-2)  # v_s + ω_s × p, column by column
    Jx = np.concatenate([v_point / robot.length_scale, w], axis=-2)
    return 1.0 / np.linalg.svd(Jx, compute_uv=False)[..., -1]


KINDS = ["float32", "digits6", "digits9", "noise1e-10", "noise1e-09", "noise1e-08", "noise1e-07"]


@pytest.fixture(scope="module", params=ARMS)
def arm(request: pytest.FixtureRequest) -> tuple[Robot, np.ndarray, np.ndarray, np.ndarray]:
    robot = make(request.param)
    rng = np.random.default_rng(77)
    q = np.pi - rng.uniform(0.0, 2.0 * np.pi, (N_POSES, 6))
    T = robot.fk(q)
    return robot, q, T, x_jacobian_inverse_norm(robot, q, T)


@pytest.mark.parametrize("kind", KINDS)
def test_rounded_pose_recovers_generating_joints(arm: tuple, kind: str) -> None:
    robot, q, T, inv_norm = arm
    rng = np.random.default_rng(KINDS.index(kind))
    T_in, dx = rounded(T, kind, robot.length_scale, rng)
    sol = robot.ik(T_in)  # accepted: no ValueError
    bound = inv_norm * dx
    first_order = bound <= FIRST_ORDER
    assert first_order.mean() >= 0.5, first_order.mean()  # the test is not vacuous
    assert np.all(sol.n_exact[first_order] >= 1)
    # Beyond first order (a stretched elbow: ‖J_x⁻¹‖ ~ 1e4-1e6) the rounding may push the pose
    # out of reach: then the closest configuration is off by no more than the rounding.
    U, _, Vt = np.linalg.svd(T_in[..., :3, :3])
    T_solved = T_in.copy()
    T_solved[..., :3, :3] = U @ Vt
    pos, ang = fk_errors(robot, sol, T_solved)
    missed = sol.n_exact == 0
    best = np.where(sol.valid, np.maximum(pos, ang), np.inf).min(axis=-1)
    assert np.all(best[missed] <= dx[missed]), (best[missed], dx[missed])
    d = np.where(sol.exact, joint_distance(sol.q, q), np.inf).min(axis=-1)
    ratio = d[first_order] / bound[first_order]
    worst = int(np.argmax(ratio))
    assert ratio[worst] <= 1.1, (
        f"{kind}: pose {np.flatnonzero(first_order)[worst]} recovered to "
        f"{d[first_order][worst]:.3g} rad, bound {bound[first_order][worst]:.3g}"
    )
    # Every exact solution reproduces the pose solved (the nearest rotation, the given position).
    assert np.where(sol.exact, np.maximum(pos, ang), 0.0).max() <= FK_CHECK_RTOL


@pytest.mark.parametrize("kind", KINDS)
def test_input_rotation_error_is_the_distance_to_the_nearest_rotation(
    arm: tuple, kind: str
) -> None:
    """max |R_in − R′| entrywise, R′ = U Vᵀ from numpy's SVD; batch and one-pose calls agree."""
    robot, _, T, _ = arm
    T_in, _ = rounded(T[:300], kind, robot.length_scale, np.random.default_rng(5))
    U, _, Vt = np.linalg.svd(T_in[..., :3, :3])
    expected = np.abs(T_in[..., :3, :3] - U @ Vt).max(axis=(-2, -1))
    got = robot.ik(T_in).input_rotation_error
    assert got.shape == (300,)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-14)
    assert robot.ik(T_in[7]).input_rotation_error == pytest.approx(expected[7], abs=1e-14)
    assert robot.ik(T_in[7]).input_rotation_error.shape == ()


def test_exact_pose_has_zero_input_rotation_error() -> None:
    robot = catalog.load("gsk-rb20")
    T = robot.fk(np.random.default_rng(2).uniform(-3, 3, (200, 6)))
    assert robot.ik(T).input_rotation_error.max() <= 1e-15


@pytest.mark.parametrize("digits", [5, 4])
def test_fewer_digits_are_refused_with_a_pointer_to_nearest_rotation(digits: int) -> None:
    """5 significant digits put |RᵀR − I| up to 1.7e-5 > INPUT_RTOL: some of these poses are
    refused, and the message says what to do."""
    robot = catalog.load("gsk-rb20")
    T = significant(robot.fk(np.random.default_rng(4).uniform(-3, 3, (200, 6))), digits)
    with pytest.raises(ValueError, match="nearest_rotation"):
        robot.ik(T)
