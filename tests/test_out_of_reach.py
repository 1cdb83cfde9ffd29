"""Out-of-reach poses: the least-squares answer is the closest wrist-centre configuration.

What is minimised, in order (the solver's docstring and the README say the same):

1. over θ1, θ2, θ3, the distance of the wrist centre from the target's wrist centre
   (T M⁻¹ c, c the common point of axes 4, 5, 6);
2. then, with the arm there, over θ4, θ5, θ6 the orientation error (exactly zero for a wrist
   that can turn into any orientation).

The reference is independent of the solver: a damped Gauss–Newton minimisation of the wrist
centre's distance over θ1–θ3 with finite-difference Jacobians of ``Robot.fk`` (tested against
D-H chains in tests/test_robot.py), from 96 starts (a grid in θ1 times random θ2, θ3). A local
minimiser can only be above the global minimum, so the best of the starts is an upper bound on
it, and on these well-separated problems it is the minimum.

Issue 10 found the answer up to 1.8e-2 × reach farther than that minimum for arms with both a
shoulder and a lateral offset. On 5da21c4 (and on main until this fix) the first two tests fail:
the best slot is 7.3e-4 × L farther than the minimum (arm both-offsets-a, wrist centre inside the
lateral cylinder), 3.7e-3 × L (both-offsets-b, just beyond reach) and 1.5e-2 × L
(both-offsets-skew-wrist, near the shoulder), and the slots' θ1 are not local minima.
"""

from __future__ import annotations

import numpy as np
import pytest

from closed_form_checks import branch_distance, offset_wrist_robot, unit, wrist_centre_in_tool
from screwik.robot import Robot
from screwik.tolerances import FK_CHECK_RTOL

#: Arms with both a shoulder offset and a lateral offset (the issue's case), plus the catalog's
#: lateral-only (Puma) and shoulder-only (GSK-RB20) arms.
ARMS = {
    "both-offsets-a": dict(seed=11, shoulder=0.2, lateral=0.15),
    "both-offsets-b": dict(seed=12, shoulder=0.35, lateral=-0.25, antiparallel=True),
    "both-offsets-skew-wrist": dict(seed=13, shoulder=0.1, lateral=0.3, wrist="random"),
}
CATALOG = ["puma560", "gsk-rb20"]

#: Target wrist-centre distances from the point of axis 1, in wrist reaches: inside the lateral
#: cylinder, near the shoulder, just beyond reach, far.
DISTANCES = [0.05, 0.3, 1.02, 1.3, 4.0]


def make(name: str) -> Robot:
    return offset_wrist_robot(name, ARMS)


def wrist_centres(robot: Robot, q123: np.ndarray, c_tool: np.ndarray) -> np.ndarray:
    """Wrist centres (..., 3) at the joints θ1..θ3 (..., 3) (joints 4..6 do not move it)."""
    q = np.concatenate([q123, np.zeros((*q123.shape[:-1], 3))], axis=-1)
    return (robot.fk(q) @ c_tool)[..., :3]


def closest_wrist_centre(robot: Robot, p_w: np.ndarray, c_tool: np.ndarray) -> float:
    """min over θ1..θ3 of |c(θ) − p_w|, by damped Gauss–Newton from 96 starts (module doc)."""
    rng = np.random.default_rng(0)
    theta1 = np.repeat(np.linspace(-np.pi, np.pi, 24, endpoint=False), 4)
    q = np.column_stack([theta1, rng.uniform(-np.pi, np.pi, (96, 2))])
    h = 1e-7
    mu = np.full(96, 1e-2)
    r = wrist_centres(robot, q, c_tool) - p_w
    cost = np.sum(r * r, axis=-1)
    for _ in range(300):
        J = np.stack(
            [(wrist_centres(robot, q + h * np.eye(3)[j], c_tool) - p_w - r) / h for j in range(3)],
            axis=-1,
        )  # (96, 3, 3)
        A = np.swapaxes(J, -1, -2) @ J + mu[:, None, None] * np.eye(3)
        step = -np.linalg.solve(A, (np.swapaxes(J, -1, -2) @ r[..., None]))[..., 0]
        trial = q + step
        r_trial = wrist_centres(robot, trial, c_tool) - p_w
        cost_trial = np.sum(r_trial * r_trial, axis=-1)
        better = cost_trial < cost
        q = np.where(better[:, None], trial, q)
        r = np.where(better[:, None], r_trial, r)
        cost = np.where(better, cost_trial, cost)
        mu = np.where(better, mu * 0.3, mu * 10.0)
    return float(np.sqrt(cost.min()))


def wrist_reach(robot: Robot, c_tool: np.ndarray) -> float:
    """The farthest the wrist centre gets from the point of axis 1 (2,000 seeded joints)."""
    q123 = np.random.default_rng(1).uniform(-np.pi, np.pi, (2000, 3))
    return float(
        np.linalg.norm(wrist_centres(robot, q123, c_tool) - robot.points[0], axis=-1).max()
    )


def target(robot: Robot, distance: float, rng: np.random.Generator) -> np.ndarray:
    """A random orientation with the wrist centre ``distance`` wrist reaches from axis 1's point
    in a random direction."""
    c_tool = wrist_centre_in_tool(robot)
    T = robot.fk(rng.uniform(-np.pi, np.pi, 6))
    p_w = robot.points[0] + distance * wrist_reach(robot, c_tool) * unit(rng.normal(size=3))
    T[:3, 3] += p_w - (T @ c_tool)[:3]
    return T


@pytest.mark.parametrize("name", list(ARMS) + CATALOG)
def test_least_squares_wrist_centre_is_the_closest(name: str) -> None:
    """No exact solution: the best slot's wrist centre is as close as the arm can get. Up to
    three unreachable poses per distance (beyond the reach they all are; inside, only some)."""
    robot = make(name)
    c_tool = wrist_centre_in_tool(robot)
    L = robot.length_scale
    rng = np.random.default_rng(7)
    checked = []
    for distance in DISTANCES:
        found = 0
        for _ in range(15):
            T = target(robot, distance, rng)
            sol = robot.ik(T)
            if sol.exact.any():
                continue
            found += 1
            assert sol.least_squares[sol.valid].all()
            p_w = (T @ c_tool)[:3]
            reached = wrist_centres(robot, sol.q[sol.valid, :3], c_tool)
            best = float(np.linalg.norm(reached - p_w, axis=-1).min())
            reference = closest_wrist_centre(robot, p_w, c_tool)
            assert best <= reference + FK_CHECK_RTOL * L, (
                f"{name} at {distance} reaches: wrist centre {best / L:.9f} L away, the "
                f"minimum is {reference / L:.9f} L (excess {(best - reference) / L:.2e})"
            )
            if found == 3:
                break
        checked.append(found)
    assert min(checked[2:]) == 3, checked  # beyond the reach, every pose was checked


@pytest.mark.parametrize("name", list(ARMS))
def test_each_least_squares_slot_is_a_local_minimum_over_theta1(name: str) -> None:
    """Every least-squares slot's θ1 is a local minimum of its branch's distance (the distance
    with θ1 fixed is computed independently, tests/closed_form_checks.branch_distance), and
    its wrist centre is at that distance."""
    robot = make(name)
    c_tool = wrist_centre_in_tool(robot)
    rng = np.random.default_rng(3)
    L = robot.length_scale
    for distance in DISTANCES:
        T = target(robot, distance, rng)
        sol = robot.ik(T)
        p_w = (T @ c_tool)[:3]
        ls = sol.valid & sol.least_squares
        for k in np.flatnonzero(ls):
            theta1 = sol.q[k, 0]
            here, left, right = branch_distance(robot, theta1 + np.array([0.0, -1e-4, 1e-4]), p_w)
            assert here <= min(left, right) + 1e-12 * L, (name, distance, k)
            reached = wrist_centres(robot, sol.q[k, :3], c_tool)
            assert abs(np.linalg.norm(reached - p_w) - here) <= FK_CHECK_RTOL * L


@pytest.mark.parametrize("name", list(ARMS) + CATALOG)
def test_least_squares_slots_are_distinct_and_do_not_duplicate_exact_ones(name: str) -> None:
    """Where two θ1 branches reach the same minimum, one of them is dropped (NaN, invalid),
    never two equal slots; partially reachable poses keep their exact solutions."""
    robot = make(name)
    rng = np.random.default_rng(21)
    for distance in [0.3, 0.6, 0.9, 1.02, 1.3]:
        for _ in range(10):
            sol = robot.ik(target(robot, distance, rng))
            q = sol.q[sol.valid]
            gaps = np.abs(np.mod(q[:, None] - q[None] + np.pi, 2 * np.pi) - np.pi).max(axis=-1)
            np.fill_diagonal(gaps, np.inf)
            assert gaps.min(initial=np.inf) > 1e-9, (name, distance, q)
            assert np.all(np.isnan(sol.q[~sol.valid]))
