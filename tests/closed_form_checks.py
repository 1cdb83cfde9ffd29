"""Shared, solver-independent checks for the closed-form family solvers (offset wrist, spherical
wrist, three parallel): random arms of each family built from its definition, FK errors and
round-trip checks, an independent count of the solutions of a pose by damped Newton on the pose
equations from many starts, and the offset-wrist arm's wrist centre and reach bounds.

Nothing here calls inverse kinematics: arms are assembled with ``Robot.from_poe`` from axes and
points chosen here, poses come from ``Robot.fk`` (tested against D-H chains in test_robot.py), and
the Newton count uses only ``Robot.fk`` and ``Robot.jacobian`` (the space Jacobian, tested
against finite differences in test_robot.py).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from screwik import catalog, classify, lie
from screwik.families import Family
from screwik.robot import Robot
from screwik.solutions import IKSolutions
from screwik.tolerances import FK_CHECK_RTOL, NEAR_FAMILY_RTOL

#: The generating joints against a solution (rad): round-off in a joint grows like ε / (distance
#: from a singularity); the seeded round trips stay below 1e-9.
MATCH_ATOL = 1e-8


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def hat3(k: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])


def rot(k: np.ndarray, theta: float) -> np.ndarray:
    """Rodrigues: I + sin θ K + (1 − cos θ) K² (Murray, Li and Sastry eq. (2.14))."""
    K = hat3(np.asarray(k, dtype=float))
    return np.eye(3) + math.sin(theta) * K + (1.0 - math.cos(theta)) * (K @ K)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q @ np.diag(np.sign(np.diag(R)))
    if np.linalg.det(Q) < 0:
        Q[:, 0] = -Q[:, 0]
    return Q


def wrap(a: np.ndarray) -> np.ndarray:
    """Angles wrapped to [−π, π)."""
    return np.mod(np.asarray(a) + np.pi, 2.0 * np.pi) - np.pi


def uniform_joints(rng: np.random.Generator, n: int) -> np.ndarray:
    return np.pi - rng.uniform(0.0, 2.0 * np.pi, size=(n, 6))


def joint_distance(solutions: np.ndarray, q: np.ndarray) -> np.ndarray:
    """max_j |wrap(solution_j − q_j)| for solutions (..., K, 6) against q (..., 6); NaN -> inf."""
    d = np.abs(wrap(solutions - q[..., None, :])).max(axis=-1)
    return np.where(np.isnan(d), np.inf, d)


def joint_fk_errors(robot: Robot, q: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position error / length_scale and rotation error (rad) of fk(q), q (..., 6), against T
    (..., 4, 4): two arrays of shape (...)."""
    pos, ang = lie.pose_error(robot.fk(q), T)
    return np.asarray(pos) / robot.length_scale, np.asarray(ang)


def fk_errors(robot: Robot, sol: IKSolutions, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position error / length_scale and rotation error (rad) of every slot of ``sol`` (..., K)
    against T (..., 4, 4); inf where invalid."""
    q = np.where(sol.valid[..., None], sol.q, 0.0)
    pos, ang = joint_fk_errors(robot, q, T[..., None, :, :])
    return (
        np.where(sol.valid, pos, np.inf),
        np.where(sol.valid, ang, np.inf),
    )


def place(axes: np.ndarray, points: np.ndarray, home: np.ndarray, rng: np.random.Generator):
    """The arm moved by a random base placement G: axes G ω, points G q, home G M."""
    G = np.eye(4)
    G[:3, :3] = random_rotation(rng)
    G[:3, 3] = rng.normal(size=3)
    return Robot.from_poe(axes @ G[:3, :3].T, points @ G[:3, :3].T + G[:3, 3], G @ home)


def wrist_axes(rng: np.random.Generator, kind: str) -> tuple[np.ndarray, ...]:
    """Axes 4, 5, 6: "orthogonal" (x, y, x of a random frame), "random" (three random
    directions) or "aligned" (ω6 = −ω4 at zero, ω5 at 1.2 rad from ω4: θ5 = 0 aligns axes 4, 6)."""
    if kind == "orthogonal":
        R = random_rotation(rng)
        return R[:, 0], R[:, 1], R[:, 0]
    if kind == "aligned":
        w4 = unit(rng.normal(size=3))
        n = unit(np.cross(w4, rng.normal(size=3)))
        return w4, math.cos(1.2) * w4 + math.sin(1.2) * n, -w4
    return tuple(unit(rng.normal(size=3)) for _ in range(3))


def spherical_wrist_arm(
    rng: np.random.Generator, case: str = "general", wrist: str = "orthogonal", scale: float = 1.0
) -> Robot:
    """A random arm with axes 4, 5, 6 through one point c and first axes by ``case``:
    "general" (skew, random directions), "meet12" (axes 1, 2 through one point), "meet23",
    "parallel12" (ω2 = −ω1), "parallel23" (ω3 = ω2: NIKA-T's geometry). Lengths × ``scale``."""
    w1, w2, w3 = (unit(rng.normal(size=3)) for _ in range(3))
    q1, q2, q3 = (0.5 * rng.normal(size=3) for _ in range(3))
    if case == "meet12":
        q2 = q1.copy()
    elif case == "meet23":
        q3 = q2.copy()
    elif case == "parallel12":
        w2 = -w1
    elif case == "parallel23":
        w3 = w2.copy()
    c = 0.6 * rng.normal(size=3)
    w4, w5, w6 = wrist_axes(rng, wrist)
    axes = np.array([w1, w2, w3, w4, w5, w6])
    points = np.array([q1, q2, q3, *(c + rng.uniform(-1.0, 1.0) * w for w in (w4, w5, w6))]) * scale
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = (c + 0.1 * rng.normal(size=3)) * scale
    return place(axes, points, home, rng)


def three_parallel_arm(
    rng: np.random.Generator,
    case: str = "general",
    antiparallel: bool = False,
    scale: float = 1.0,
) -> Robot:
    """A random arm with axes 2 ∥ 3 ∥ 4 (direction k, axis 3 = −k with ``antiparallel``) and by
    ``case``: "general" (axes 1, 5, 6 random), "ur" (axes 5, 6 meet), "parallel56" (ω6 = ω5,
    distinct lines), "aligned6" (ω6 = k: axis 6 joins the parallel ones at θ5 = 0)."""
    k = unit(rng.normal(size=3))
    w1, w5, w6 = (unit(rng.normal(size=3)) for _ in range(3))
    if case == "parallel56":
        w6 = w5.copy()
    elif case == "aligned6":
        w6 = k.copy()
    points = 0.5 * rng.normal(size=(6, 3))
    if case == "ur":
        points[5] = points[4]
    axes = np.array([w1, k, -k if antiparallel else k, k, w5, w6])
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = rng.normal(size=3) * scale
    return place(axes, points * scale, home, rng)


def check_round_trip(robot: Robot, q: np.ndarray, T: np.ndarray, sol: IKSolutions) -> None:
    """The generating joints among the exact solutions (MATCH_ATOL), every exact solution within
    FK_CHECK_RTOL of the pose, least-squares slots not reaching it, slots consistent."""
    n = q.shape[0]
    # 8 slots for an exact family member; a calibrated one (refined, general fallback) has 16
    assert sol.q.shape[0] == n and sol.q.shape[2] == 6 and sol.q.shape[1] in (8, 16)
    d = np.where(sol.exact, joint_distance(sol.q, q), np.inf).min(axis=-1)
    worst = int(np.argmax(d))
    assert d[worst] <= MATCH_ATOL, (
        f"pose {worst} (q = {q[worst]}): no exact solution within {MATCH_ATOL} rad, nearest "
        f"{d[worst]:.3g}; solutions:\n{sol.q[worst]}\nflags {sol.valid[worst]} "
        f"{sol.least_squares[worst]}"
    )
    pos, ang = fk_errors(robot, sol, T)
    err = np.maximum(pos, ang)
    assert np.where(sol.exact, err, 0.0).max() <= FK_CHECK_RTOL, np.where(sol.exact, err, 0).max()
    ls = sol.valid & sol.least_squares
    if ls.any():
        assert err[ls].min() > FK_CHECK_RTOL, err[ls].min()
    q_valid = sol.q[sol.valid]
    assert np.all(np.isfinite(q_valid))
    assert np.all(q_valid > -np.pi) and np.all(q_valid <= np.pi)
    assert np.all(np.isnan(sol.q[~sol.valid]))
    assert not np.any(sol.least_squares & ~sol.valid)
    assert not np.any(sol.singular & ~sol.valid)


def _pose_residual(robot: Robot, q: np.ndarray, T: np.ndarray) -> np.ndarray:
    """The spatial error twist [v; ω] (N, 6) that J(q) Δq should produce to reach T: ω the
    rotation vector of R_T R(q)ᵀ to first order (the skew part), v = Δp − ω × p."""
    T_q = robot.fk(q)
    R_err = T[:3, :3] @ np.swapaxes(T_q[:, :3, :3], -1, -2)
    w = 0.5 * np.stack(
        [R_err[:, 2, 1] - R_err[:, 1, 2], R_err[:, 0, 2] - R_err[:, 2, 0],
         R_err[:, 1, 0] - R_err[:, 0, 1]], axis=-1,
    )  # fmt: skip
    p = T_q[:, :3, 3]
    v = (T[:3, 3] - p) - np.cross(w, p)
    return np.concatenate([v, w], axis=-1)


def newton_solutions(
    robot: Robot, T: np.ndarray, rng: np.random.Generator, starts: int = 1000
) -> tuple[np.ndarray, np.ndarray]:
    """Every solution of fk(q) = T that damped Newton finds from ``starts`` random joints.

    Returns (solutions (m, 6), conditioning (m,)): distinct converged points (pose within 1e-12
    of reach, 1e-6 apart in joints) and σ_min / σ_max of the Jacobian at each, its position
    rows in units of the reach.
    """
    q = uniform_joints(rng, starts)
    scale = np.r_[np.full(3, 1.0 / robot.length_scale), np.ones(3)]  # lengths in reaches
    for _ in range(60):
        e = _pose_residual(robot, q, T) * scale
        J = robot.jacobian(q) * scale[:, None]
        lam = 1e-9 + 1e-2 * np.minimum(np.linalg.norm(e, axis=-1), 1.0)[:, None, None] ** 2
        A = J @ np.swapaxes(J, -1, -2) + lam * np.eye(6)
        dq = np.einsum("nji,nj->ni", J, np.linalg.solve(A, e[..., None])[..., 0])
        dq = np.clip(dq, -0.5, 0.5)
        q = wrap(q + dq)
    pos, ang = lie.pose_error(robot.fk(q), T)
    ok = (pos <= 1e-12 * robot.length_scale) & (ang <= 1e-12)
    found: list[np.ndarray] = []
    for x in q[ok]:
        if all(np.abs(wrap(x - y)).max() > 1e-6 for y in found):
            found.append(x)
    sols = np.array(found).reshape(-1, 6)
    if sols.size == 0:
        return sols, np.zeros(0)
    s = np.linalg.svd(robot.jacobian(sols) * scale[:, None], compute_uv=False)
    return sols, s[:, -1] / s[:, 0]


def check_against_newton(
    robot: Robot, T: np.ndarray, sol: IKSolutions, rng: np.random.Generator
) -> bool:
    """Every solution Newton finds is among the exact ones; where all of them are well
    conditioned (σ_min / σ_max ≥ 1e-3), the exact solutions are as many and all distinct.
    Returns whether the count was compared."""
    newton, conditioning = newton_solutions(robot, T, rng)
    exact = sol.q[sol.exact]
    for x in newton:
        assert joint_distance(exact[None], x[None])[0].min() <= 1e-7, (x, exact)
    if newton.size and conditioning.min() >= 1e-3:
        assert exact.shape[0] == newton.shape[0], (exact, newton)
        return True
    return False


def one_pose(sol: IKSolutions, index: int) -> IKSolutions:
    """The solutions of pose ``index`` of a flat batch."""
    return IKSolutions(
        sol.q[index], sol.valid[index], sol.least_squares[index], sol.singular[index],
        sol.unconverged[index],
    )  # fmt: skip


def lines_meeting_point(points: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """The point nearest (least squares) to the lines points[i] + t axes[i], by lstsq."""
    A = np.concatenate([np.eye(3) - np.outer(a, a) for a in axes])
    b = np.concatenate(
        [(np.eye(3) - np.outer(a, a)) @ p for p, a in zip(points, axes, strict=True)]
    )
    return np.linalg.lstsq(A, b, rcond=None)[0]


def check_batch_equals_single_calls(
    solver: Any, robot: Robot, shape: tuple[int, ...], seeded: bool, rng: np.random.Generator
) -> None:
    """A batch of ``shape`` poses, half of them wrist-singular (θ5 = 0, where per-pose seeds
    decide the free joint), equals one call per pose: joints to 1e-13, flags exactly."""
    n = int(np.prod(shape, dtype=int))
    q = uniform_joints(rng, n)
    q[::2, 4] = 0.0
    T = robot.fk(q).reshape(*shape, 4, 4)
    seeds = uniform_joints(rng, n).reshape(*shape, 6) if seeded else None
    sol = solver.solve(T, seeds)
    assert sol.q.shape == (*shape, 8, 6) and sol.valid.shape == (*shape, 8)
    for idx in np.ndindex(*shape):
        one = solver.solve(T[idx], None if seeds is None else seeds[idx])
        np.testing.assert_allclose(one.q, sol.q[idx], rtol=0, atol=1e-13)
        for a, b in ((one.valid, sol.valid), (one.least_squares, sol.least_squares),
                     (one.singular, sol.singular)):  # fmt: skip
            np.testing.assert_array_equal(a, b[idx])


def check_unit_independence(
    make_solver: Any, metres: Robot, rng: np.random.Generator, far: int, factor: float
) -> None:
    """The same arm in metres and millimetres gives the same angles and flags, pose ``far``
    pushed out of reach (its position × ``factor``) included."""
    mm = metres.scaled(1000.0, unit="mm")
    q = uniform_joints(rng, 200)
    T = metres.fk(q)
    T_mm = T.copy()
    T_mm[:, :3, 3] *= 1000.0
    T[far, :3, 3] *= factor
    T_mm[far, :3, 3] *= factor
    a, b = make_solver(metres).solve(T), make_solver(mm).solve(T_mm)
    np.testing.assert_array_equal(a.valid, b.valid)
    np.testing.assert_array_equal(a.least_squares, b.least_squares)
    np.testing.assert_allclose(wrap(a.q[a.valid] - b.q[b.valid]), 0.0, atol=1e-9)


# ---------------------------------------------------------------------------------------------
# Round trips of robot.ik on calibrated arms (nearly in a family: the refined path)
# ---------------------------------------------------------------------------------------------


def recovered(q: np.ndarray, sols: IKSolutions) -> np.ndarray:
    """(n,) bool: the generating joints q (n, 6) are among the exact solutions (MATCH_ATOL)."""
    return np.any(sols.exact & (joint_distance(sols.q, q) <= MATCH_ATOL), axis=-1)


def worst_fk_error(robot: Robot, T: np.ndarray, sols: IKSolutions) -> float:
    """Largest FK error (position / length_scale, or rotation in rad) over the exact solutions
    of the poses T (n, 4, 4)."""
    pos, ang = fk_errors(robot, sols, T)
    return float(np.where(sols.exact, np.maximum(pos, ang), 0.0).max(initial=0.0))


def calibrated(
    robot: Robot, tilt: float, shift: float, rng: np.random.Generator, axes_tilted: int = 6
) -> Robot:
    """The first ``axes_tilted`` axes turned by ``tilt`` rad about a random perpendicular (all
    six by default; the issue's case tilts one), every point moved by ``shift`` × length_scale
    in a random direction: a measured arm (built by ``type(robot).from_poe``)."""
    axes = robot.axes.copy()
    points = robot.points.copy()
    order = [2, 0, 1, 3, 4, 5]  # axis 3 first: it breaks "axes 2, 3 (, 4) parallel"
    for i in order[:axes_tilted]:
        normal = np.cross(axes[i], rng.normal(size=3))
        axes[i] = rot(unit(normal), tilt) @ axes[i]
    for i in range(6):
        direction = rng.normal(size=3)
        points[i] = points[i] + shift * robot.length_scale * direction / np.linalg.norm(direction)
    return type(robot).from_poe(axes, points, robot.home, name=f"{robot.name} calibrated")


def check_refined_round_trip(
    robot: Robot, family: Family, rng: np.random.Generator, n: int
) -> float:
    """``robot`` is nearly (not exactly) in ``family``; ``robot.ik`` never refuses it and every
    exact solution reproduces T on the true model to 1e-9 of reach; the one-pose path agrees
    with the batch. Returns the fraction of poses whose generating joints are among the exact
    solutions."""
    c = classify(robot)
    assert c.family is family and not c.exact
    assert c.family_distance <= NEAR_FAMILY_RTOL
    q = rng.uniform(-math.pi, math.pi, (n, 6))
    T = robot.fk(q)
    sols = robot.ik(T)
    assert worst_fk_error(robot, T, sols) <= FK_CHECK_RTOL
    one = robot.ik(T[7])
    np.testing.assert_allclose(one.q, sols.q[7], atol=1e-12, equal_nan=True)
    return float(recovered(q, sols).mean())


# ---------------------------------------------------------------------------------------------
# The offset-wrist family (NIKA-T): random arms, the wrist centre, reach bounds
# ---------------------------------------------------------------------------------------------


def rot_many(k: np.ndarray, thetas: np.ndarray) -> np.ndarray:
    """Rodrigues rotations (n, 3, 3) about ``k`` by each of ``thetas`` (n,)."""
    K = hat3(np.asarray(k, dtype=float))
    s = np.sin(thetas)[:, None, None]
    c = np.cos(thetas)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


def wrist_centre_in_tool(robot: Robot) -> np.ndarray:
    """Homogeneous wrist centre in the tool frame, M⁻¹ c (c where axes 4, 5, 6 meet)."""
    c = lines_meeting_point(robot.points[3:], robot.axes[3:])
    return np.linalg.solve(robot.home, np.r_[c, 1.0])


def offset_wrist_arm(
    rng: np.random.Generator,
    *,
    shoulder: float = 0.2,
    lateral: float = 0.1,
    elbow: float = 0.15,
    antiparallel: bool = False,
    wrist: str = "orthogonal",
) -> Robot:
    """A random arm of the offset-wrist family, built with Robot.from_poe.

    In a local frame: axis 1 = z through the origin, axis 2 = y through (shoulder, *, h)
    (shoulder offset = common normal along x), axis 3 = ±y (upper arm in the xz plane, random
    length and lean), wrist centre c at lateral coordinate y = ``lateral`` and forearm offset
    ``elbow`` along z; wrist axes: "orthogonal" (x, y, x), "aligned" (w6 = −w4 at zero, w5 at 1.2
    rad from w4: θ5 = 0 is a wrist singularity with θ4 − θ6 fixed) or "random" (three random
    directions: non-orthogonal). Points are taken anywhere on their axes; the home rotation is
    random with the tool origin near c; then everything is moved by a random base placement.
    """
    x, y, z = np.eye(3)
    q2 = np.array([shoulder, rng.uniform(-0.3, 0.3), rng.uniform(0.3, 0.7)])
    q3 = q2 + np.array([rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3), rng.uniform(0.4, 0.8)])
    c = np.array([q3[0] + rng.uniform(0.4, 0.8), lateral, q3[2] + elbow])
    w4, w5, w6 = (x, y, x) if wrist == "orthogonal" else wrist_axes(rng, wrist)
    axes = np.array([z, y, -y if antiparallel else y, w4, w5, w6])
    points = np.array(
        [
            rng.uniform(-1, 1) * z,
            q2,
            q3,
            c + rng.uniform(-1, 1) * w4,
            c + rng.uniform(-1, 1) * w5,
            c + rng.uniform(-1, 1) * w6,
        ]
    )
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = c + 0.1 * rng.normal(size=3)
    robot = place(axes, points, home, rng)
    assert robot.family is Family.OFFSET_WRIST
    return robot


#: Named random offset-wrist arms: the seed and the keyword arguments of offset_wrist_arm.
OFFSET_WRIST_GEOMETRIES = {
    "random-orthogonal-wrist": dict(seed=101),
    "random-antiparallel-skew-wrist": dict(seed=102, antiparallel=True, wrist="random"),
    "random-no-shoulder-offset-skew-wrist": dict(seed=103, shoulder=0.0, lateral=-0.2,
                                                 wrist="random"),
    "random-aligned-nonorthogonal-wrist": dict(seed=104, wrist="aligned", elbow=-0.1),
    "random-zero-lateral-antiparallel": dict(seed=105, lateral=0.0, elbow=0.0,
                                             antiparallel=True),
}  # fmt: skip


def offset_wrist_robot(
    name: str, geometries: dict[str, dict[str, Any]] = OFFSET_WRIST_GEOMETRIES
) -> Robot:
    """The random arm ``name`` of ``geometries`` (offset_wrist_arm), else the catalog arm."""
    if name in geometries:
        kwargs = dict(geometries[name])
        return offset_wrist_arm(np.random.default_rng(kwargs.pop("seed")), **kwargs)
    return catalog.load(name)


def wrist_on_axis1_joints(robot: Robot) -> np.ndarray:
    """Joints of the gsk-rb20 with the wrist centre on axis 1: θ3 = 0.4, θ2 by bisection on the
    wrist centre's x coordinate at θ1 = 0 (FK only; the y coordinate is 0, zero lateral offset)."""
    c_tool = wrist_centre_in_tool(robot)

    def x_of(t2: float) -> float:
        return float((robot.fk(np.array([0.0, t2, 0.4, 0.0, 0.0, 0.0])) @ c_tool)[0])

    a, b = -np.pi / 2, 0.0
    assert x_of(a) < 0.0 < x_of(b)
    for _ in range(200):
        m = 0.5 * (a + b)
        a, b = (m, b) if x_of(m) < 0.0 else (a, m)
    q = np.array([0.4, 0.5 * (a + b), 0.4, 0.5, 0.8, -0.6])
    centre = (robot.fk(q) @ c_tool)[:3]
    assert math.hypot(centre[0], centre[1]) <= 1e-15 * robot.length_scale * 100
    return q


def arm_geometry(robot: Robot) -> tuple[float, float, float]:
    """(ℓ2, ℓ3, d): distance between axes 2 and 3, distance of the wrist centre from
    axis 3, lateral offset ω2ᵀ(c − q1), derived here from the axes."""
    w, p = robot.axes, robot.points
    c = lines_meeting_point(p[3:], w[3:])

    def off(v: np.ndarray, k: np.ndarray) -> float:
        return float(np.linalg.norm(v - (v @ k) * k))

    return off(p[2] - p[1], w[1]), off(c - p[2], w[2]), float(w[1] @ (c - p[0]))


def branch_distance(robot: Robot, theta1: np.ndarray, p_w: np.ndarray) -> np.ndarray:
    """The smallest distance from p_w of a wrist centre the arm reaches with joint 1 at θ1.

    With θ1 fixed the wrist centre lies in the plane ω2(θ1)ᵀ(x − q1) = d, at a distance from axis
    2 in [|ℓ2 − ℓ3|, ℓ2 + ℓ3] (axes 2 ∥ 3). So the distance is √((u − d)² + e²), u the lateral
    coordinate of p_w and e the excess of its distance ρ from axis 2 over that annulus."""
    l2, l3, d = arm_geometry(robot)
    w1, q1, w2, q2 = robot.axes[0], robot.points[0], robot.axes[1], robot.points[1]
    R = rot_many(w1, np.atleast_1d(theta1))
    S = q1 + (R @ (q2 - q1))
    W2 = R @ w2
    v = p_w - S
    u = (p_w - q1) @ W2.T
    rho = np.linalg.norm(v - np.sum(v * W2, axis=-1)[:, None] * W2, axis=-1)
    excess = np.maximum.reduce([rho - (l2 + l3), abs(l2 - l3) - rho, np.zeros_like(rho)])
    return np.hypot(u - d, excess)


def core_header(name: str) -> Path:
    """A header setup.py generated into this checkout's ``src/screwik/_core`` when it built the
    C core (``pip install .`` builds in the source tree): the tests compare it with the Python
    layouts it was written from, whether screwik is installed editable or not."""
    header = Path(__file__).resolve().parents[1] / "src" / "screwik" / "_core" / name
    assert header.exists(), f"{header} was not generated: build the C core (pip install .)"
    return header
