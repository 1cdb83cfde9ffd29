"""Tests of screwik.subproblems: sp1..sp4 exact answers, true least-squares minimisers, degenerate
cases, batching/broadcasting, input checks and independence of the unit of length.

Reference values are independent of the library:

- exact cases are *generated from known angles* with the Rodrigues rotation written here
  (``rot``: R = I + sin θ K + (1 − cos θ) K², Murray, Li and Sastry eq. (2.14));
- least-squares cases are checked against dense sweeps of the residuals stated in the module's
  table, evaluated with the same independent ``rot``.

Tolerances (float64 round-off ~1e-16, all quantities scaled to O(1)):

- ``EXACT_RTOL = 1e-12``: residual of an exact solution relative to the size of the inputs.
- ``ANGLE_ATOL = 1e-10`` rad: a returned angle against the generating angle, for inputs filtered
  to be well conditioned (the filters are stated in each test).
- ``SWEEP_RTOL = 1e-12``: a dense sweep's minimum is never below the true minimum, so the
  library's least-squares residual must not exceed it by more than round-off.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st

from closed_form_checks import rot, wrap
from reference import BATCH_SHAPES
from screwik.subproblems import SubproblemSolution, sp1, sp2, sp3, sp4
from screwik.tolerances import SOLVE_RTOL

EXACT_RTOL = 1e-12
ANGLE_ATOL = 1e-10
SWEEP_RTOL = 1e-12

# ---------------------------------------------------------------------------------------------
# Independent helpers
# ---------------------------------------------------------------------------------------------


def rotate_many(k: np.ndarray, thetas: np.ndarray, p: np.ndarray) -> np.ndarray:
    """rot(k, θ) p for an array of θ: p cos θ + (k × p) sin θ + k (k·p)(1 − cos θ), (N, 3)."""
    c = np.cos(thetas)[:, None]
    s = np.sin(thetas)[:, None]
    return p * c + np.cross(k, p) * s + k * (k @ p) * (1.0 - c)


def reject(v: np.ndarray, k: np.ndarray) -> np.ndarray:
    return v - (k @ v) * k


def angle_diff(a: float, b: float) -> float:
    """|a − b| wrapped to [0, π]."""
    return abs((a - b + math.pi) % (2.0 * math.pi) - math.pi)


def assert_in_range(theta: np.ndarray) -> None:
    theta = np.asarray(theta)
    assert np.all(theta > -math.pi) and np.all(theta <= math.pi), theta


GRID = np.linspace(-math.pi, math.pi, 20001)  # spacing 3.1e-4 rad
LOCAL = np.linspace(-1e-3, 1e-3, 2001)  # spacing 1e-6 rad around the library's answer


def sweep_check(residual, theta_lib: float, scale: float) -> None:
    """``residual`` maps an array of angles to residuals. The library's angle must be at least as
    good as every angle of a global grid and of a fine local grid around itself (round-off slack
    only: a grid minimum is never below the true minimum). A non-minimiser whose residual exceeds
    the optimum by more than ~½ f''·(spacing/2)² (≈1e-8 × scale for the global grid) would fail."""
    r_lib = float(residual(np.array([theta_lib]))[0])
    r_global = float(residual(GRID).min())
    r_local = float(residual(theta_lib + LOCAL).min())
    slack = SWEEP_RTOL * scale
    assert r_lib <= r_global + slack, (r_lib, r_global)
    assert r_lib <= r_local + slack, (r_lib, r_local)


# ---------------------------------------------------------------------------------------------
# Strategies
# ---------------------------------------------------------------------------------------------

angles = st.floats(-math.pi, math.pi, exclude_min=True, allow_nan=False)


@st.composite
def unit_vectors(draw: st.DrawFn) -> np.ndarray:
    """Uniform on the sphere from (z, φ): no rejection."""
    z = draw(st.floats(-1.0, 1.0, allow_nan=False))
    phi = draw(angles)
    r = math.sqrt(max(0.0, 1.0 - z * z))
    return np.array([r * math.cos(phi), r * math.sin(phi), z])


@st.composite
def vectors(draw: st.DrawFn) -> np.ndarray:
    return draw(unit_vectors()) * draw(st.floats(0.1, 10.0))


# ---------------------------------------------------------------------------------------------
# Exact cases
# ---------------------------------------------------------------------------------------------


@given(k=unit_vectors(), p=vectors(), theta=angles)
def test_sp1_exact_returns_generating_angle(k: np.ndarray, p: np.ndarray, theta: float) -> None:
    """q = rot(k, θ) p: sp1 returns θ. Filter: p at least 0.1 ‖p‖ off the axis (θ defined)."""
    assume(np.linalg.norm(reject(p, k)) >= 0.1 * np.linalg.norm(p))
    q = rot(k, theta) @ p
    s = sp1(p, q, k)
    assert s.theta.shape == () and s.least_squares.shape == () and s.infinite.shape == ()
    assert not s.least_squares and not s.infinite
    assert_in_range(s.theta)
    assert angle_diff(float(s.theta), theta) <= ANGLE_ATOL
    assert np.linalg.norm(rot(k, float(s.theta)) @ p - q) <= EXACT_RTOL * np.linalg.norm(p)


@given(k1=unit_vectors(), k2=unit_vectors(), p=vectors(), t1=angles, t2=angles)
def test_sp2_exact_both_solutions_and_generating_pair(
    k1: np.ndarray, k2: np.ndarray, p: np.ndarray, t1: float, t2: float
) -> None:
    """q = rot(k1, θ1) rot(k2, θ2) p: both solutions satisfy the equation and one is (θ1, θ2).

    Filters (conditioning of the generating pair, computed here): p at least 0.1 off k2 (θ2
    defined), q at least 0.1 off k1 (θ1 defined), and |k2 · (k1 × x)| ≥ 0.05 for the intermediate
    unit vector x = rot(k2, θ2) p̂, the derivative of the sp4 that fixes θ1 (away from the double
    root, where the two solutions merge). The residual check needs no filter beyond p off k2."""
    p_hat = p / np.linalg.norm(p)
    assume(np.linalg.norm(np.cross(p_hat, k2)) >= 0.1)
    x = rot(k2, t2) @ p_hat
    q = rot(k1, t1) @ rot(k2, t2) @ p
    q_hat = q / np.linalg.norm(q)
    assume(np.linalg.norm(np.cross(q_hat, k1)) >= 0.1)
    assume(abs(k2 @ np.cross(k1, x)) >= 0.05)
    s = sp2(p, q, k1, k2)
    assert s.theta.shape == (2, 2)
    assert not s.least_squares and not s.infinite
    assert_in_range(s.theta)
    for a, b in s.theta:
        residual = np.linalg.norm(rot(k1, a) @ rot(k2, b) @ p - q)
        assert residual <= EXACT_RTOL * np.linalg.norm(p), (a, b, residual)
    distance = min(max(angle_diff(a, t1), angle_diff(b, t2)) for a, b in s.theta)
    assert distance <= ANGLE_ATOL, (s.theta, t1, t2)


@given(k=unit_vectors(), p=vectors(), q=vectors(), theta=angles)
def test_sp3_exact_both_roots_satisfy_distance(
    k: np.ndarray, p: np.ndarray, q: np.ndarray, theta: float
) -> None:
    """δ = ‖rot(k, θ) p − q‖: both roots give the distance δ (and one of them is θ).

    Filters: p and q at least 0.1 × size off the axis (else the case is 'infinite', tested
    below), and δ ≥ 0.01 × size (see test_sp3_exact_small_distance for δ ≪ size)."""
    size = max(np.linalg.norm(p), np.linalg.norm(q))
    assume(np.linalg.norm(reject(p, k)) >= 0.1 * size)
    assume(np.linalg.norm(reject(q, k)) >= 0.1 * size)
    delta = float(np.linalg.norm(rot(k, theta) @ p - q))
    assume(delta >= 0.01 * size)
    s = sp3(p, q, k, delta)
    assert s.theta.shape == (2,)
    assert not s.least_squares and not s.infinite
    assert_in_range(s.theta)
    for t in s.theta:
        residual = abs(np.linalg.norm(rot(k, t) @ p - q) - delta)
        assert residual <= EXACT_RTOL * size, (t, residual)


@given(k=unit_vectors(), h=vectors(), p=vectors(), theta=angles)
def test_sp4_exact_both_roots_satisfy_dot_equation(
    k: np.ndarray, h: np.ndarray, p: np.ndarray, theta: float
) -> None:
    """d = hᵀ rot(k, θ) p: both roots satisfy it. Filter: ‖h⊥‖‖p⊥‖ ≥ 0.1 ‖h‖‖p‖ (d depends
    on θ; the constant case is tested below)."""
    size = np.linalg.norm(h) * np.linalg.norm(p)
    assume(np.linalg.norm(reject(h, k)) * np.linalg.norm(reject(p, k)) >= 0.1 * size)
    d = float(h @ rot(k, theta) @ p)
    s = sp4(h, p, k, d)
    assert s.theta.shape == (2,)
    assert not s.least_squares and not s.infinite
    assert_in_range(s.theta)
    for t in s.theta:
        assert abs(h @ rot(k, t) @ p - d) <= EXACT_RTOL * size, t


def test_sp3_exact_small_distance() -> None:
    """BUG probe: q = p and δ = ‖rot(k, θ0) p − p‖ ≈ 1e-9 ‖p‖ has the exact roots ±θ0 (computed
    here), and the library's own contract (tolerances.SOLVE_RTOL: exact means the equation is met
    to 1e-10 × size) requires the returned roots to meet it to that tolerance. Solving through
    cos θ loses the roots (acos near 1): the library returns θ = 0, residual δ = 1e-9 × size."""
    theta0 = 1e-9
    k = np.array([0.0, 0.0, 1.0])
    p = np.array([1.0, 0.0, 0.3])
    q = p.copy()
    delta = float(np.linalg.norm(rot(k, theta0) @ p - q))
    s = sp3(p, q, k, delta)
    assert not s.least_squares
    size = max(np.linalg.norm(p), np.linalg.norm(q), delta)
    residuals = [abs(np.linalg.norm(rot(k, t) @ p - q) - delta) for t in s.theta]
    assert max(residuals) <= SOLVE_RTOL * size, (s.theta, residuals)


def test_sp3_exactness_decided_on_the_distance() -> None:
    """BUG probe: ‖p′‖ = 1, ‖q′‖ = 1 + 3e-10, height 1, δ = 1. The aligned configuration has
    distance √(1 + 9e-20) = 1 to float64 (computed here): the equation is met to ~1e-20, far
    below SOLVE_RTOL × size = 1.4e-10, so the answer is exact. The library decides on
    δ′ = √(δ² − h²) = 0 against |‖p′‖ − ‖q′‖| = 3e-10 and flags least squares."""
    k = np.array([0.0, 0.0, 1.0])
    p = np.array([1.0, 0.0, 1.0])
    q = np.array([1.0 + 3e-10, 0.0, 0.0])
    s = sp3(p, q, k, 1.0)
    residual = abs(np.linalg.norm(rot(k, float(s.theta[0])) @ p - q) - 1.0)
    assert residual <= 1e-15
    assert not s.least_squares


def test_sp1_half_turn_is_plus_pi() -> None:
    """rot(z, π)(1, 0, 0) = (−1, 0, 0); the angle must be +π (range (−π, π]), also when the
    target's zero component is −0.0 (atan2(−0, −1) = −π)."""
    k = np.array([0.0, 0.0, 1.0])
    for q in ([-1.0, 0.0, 0.0], [-1.0, -0.0, 0.0]):
        s = sp1([1.0, 0.0, 0.0], q, k)
        assert float(s.theta) == math.pi
        assert not s.least_squares and not s.infinite


# ---------------------------------------------------------------------------------------------
# Least-squares cases: the true minimisers
# ---------------------------------------------------------------------------------------------


@given(
    k=unit_vectors(),
    p=vectors(),
    theta=angles,
    factor=st.floats(1.5, 3.0),
    shift=st.floats(-1.0, 1.0),
)
def test_sp1_least_squares_is_true_minimiser(
    k: np.ndarray, p: np.ndarray, theta: float, factor: float, shift: float
) -> None:
    """q = factor · rot(k, θ) p + shift · k: ‖q⊥‖ = factor ‖p⊥‖ ≠ ‖p⊥‖, no exact solution.
    Filter: ‖p⊥‖ ≥ 0.1 ‖p‖."""
    assume(np.linalg.norm(reject(p, k)) >= 0.1 * np.linalg.norm(p))
    q = factor * (rot(k, theta) @ p) + shift * k
    s = sp1(p, q, k)
    assert s.least_squares and not s.infinite
    assert_in_range(s.theta)
    scale = max(np.linalg.norm(p), np.linalg.norm(q))
    sweep_check(lambda t: np.linalg.norm(rotate_many(k, t, p) - q, axis=-1), float(s.theta), scale)


@given(
    k=unit_vectors(),
    p=vectors(),
    q=vectors(),
    far=st.booleans(),
    factor=st.floats(0.0, 1.0),
)
def test_sp3_least_squares_is_true_minimiser(
    k: np.ndarray, p: np.ndarray, q: np.ndarray, far: bool, factor: float
) -> None:
    """δ out of the reachable range [d_min, d_max] (computed here: d² = h² + (‖p⊥‖ ∓ ‖q⊥‖)²,
    h = kᵀ(p − q)): δ = d_max (1.1 + 2 factor) or δ = 0.9 factor d_min (filter d_min ≥ 0.05 ×
    size for a gap). The roots minimise |‖rot p − q‖ − δ| and are repeated."""
    size = max(np.linalg.norm(p), np.linalg.norm(q))
    n_p, n_q = np.linalg.norm(reject(p, k)), np.linalg.norm(reject(q, k))
    assume(n_p >= 0.1 * size and n_q >= 0.1 * size)
    h = k @ (p - q)
    d_max = math.hypot(h, n_p + n_q)
    d_min = math.hypot(h, n_p - n_q)
    if far:
        delta = d_max * (1.1 + 2.0 * factor)
    else:
        assume(d_min >= 0.05 * size)
        delta = 0.9 * factor * d_min
    s = sp3(p, q, k, delta)
    assert s.least_squares and not s.infinite
    assert_in_range(s.theta)
    assert s.theta[0] == s.theta[1]
    sweep_check(
        lambda t: np.abs(np.linalg.norm(rotate_many(k, t, p) - q, axis=-1) - delta),
        float(s.theta[0]),
        max(size, delta),
    )


@given(
    k=unit_vectors(),
    h=vectors(),
    p=vectors(),
    sign=st.sampled_from([-1.0, 1.0]),
    factor=st.floats(1.1, 3.0),
)
def test_sp4_least_squares_is_true_minimiser(
    k: np.ndarray, h: np.ndarray, p: np.ndarray, sign: float, factor: float
) -> None:
    """hᵀ rot(k, θ) p ranges over c0 ± ρ with c0 = (kᵀh)(kᵀp), ρ = ‖h⊥‖‖p⊥‖ (derived here);
    d = c0 ± factor ρ is out of reach. Filter: ρ ≥ 0.1 ‖h‖‖p‖."""
    size = np.linalg.norm(h) * np.linalg.norm(p)
    rho = np.linalg.norm(reject(h, k)) * np.linalg.norm(reject(p, k))
    assume(rho >= 0.1 * size)
    d = (k @ h) * (k @ p) + sign * factor * rho
    s = sp4(h, p, k, d)
    assert s.least_squares and not s.infinite
    assert_in_range(s.theta)
    assert s.theta[0] == s.theta[1]
    sweep_check(lambda t: np.abs(rotate_many(k, t, p) @ h - d), float(s.theta[0]), size)


GRID2 = np.linspace(-math.pi, math.pi, 801)
LOCAL2 = np.linspace(-1e-3, 1e-3, 201)


@given(
    k1=unit_vectors(),
    k2=unit_vectors(),
    q=vectors(),
    alpha_pick=st.floats(0.0, 1.0),
    upper=st.booleans(),
    phi=angles,
    p_length=st.floats(0.1, 10.0),
)
@example(  # found by hypothesis (2026-12-19): q̂ on axis 1 to 1e-12, θ1 free
    k1=np.array([1.0, 0.0, 0.0]),
    k2=np.array([math.cos(1.0), math.sin(1.0), 0.0]),
    q=np.array([1.0, 1e-12, 0.0]),
    alpha_pick=1.0,
    upper=False,
    phi=0.0,
    p_length=1.0,
)
def test_sp2_least_squares_is_true_minimiser(
    k1: np.ndarray,
    k2: np.ndarray,
    q: np.ndarray,
    alpha_pick: float,
    upper: bool,
    phi: float,
    p_length: float,
) -> None:
    """No exact solution: rot(k2, ·) keeps α = k2ᵀp̂ while k2ᵀ rot(k1, ·) q̂ ranges over c0 ± ρ,
    c0 = (k1ᵀq̂)(k1ᵀk2), ρ = ‖q̂⊥k1‖‖k2⊥k1‖ (derived here); α is drawn outside that range by a gap
    of 0.05 and ‖p‖ is independent of ‖q‖. The pair minimises
    ‖rot(k2, θ2) p̂ − rot(k1, −θ1) q̂‖: checked against an 801 × 801 grid over (θ1, θ2) and a
    fine local grid (spacing 1e-5) around the answer."""
    assume(np.linalg.norm(np.cross(k1, k2)) >= 0.1)
    q_hat = q / np.linalg.norm(q)
    c0 = (k1 @ q_hat) * (k1 @ k2)
    rho = np.linalg.norm(reject(q_hat, k1)) * np.linalg.norm(reject(k2, k1))
    low, high = (c0 + rho + 0.05, 1.0) if upper else (-1.0, c0 - rho - 0.05)
    assume(high > low)
    alpha = low + alpha_pick * (high - low)
    u = np.cross(k2, np.eye(3)[int(np.argmin(np.abs(k2)))])  # a unit vector ⟂ k2
    u = rot(k2, phi) @ (u / np.linalg.norm(u))
    p_hat = alpha * k2 + math.sqrt(max(0.0, 1.0 - alpha * alpha)) * u
    p = p_length * p_hat
    s = sp2(p, q, k1, k2)
    assert s.least_squares
    assert_in_range(s.theta)
    assert np.array_equal(s.theta[0], s.theta[1])
    t1, t2 = s.theta[0]

    def residual(theta1: np.ndarray, theta2: np.ndarray) -> np.ndarray:
        a = rotate_many(k2, theta2, p_hat)  # (n2, 3)
        b = rotate_many(k1, -theta1, q_hat)  # (n1, 3)
        return np.linalg.norm(b[:, None, :] - a[None, :, :], axis=-1)

    r_lib = float(residual(np.array([t1]), np.array([t2]))[0, 0])
    a = rotate_many(k2, GRID2, p_hat)
    b = rotate_many(k1, -GRID2, q_hat)
    cos_max = float(np.max(b @ a.T))
    r_global = math.sqrt(max(0.0, 2.0 - 2.0 * cos_max))  # ‖a − b‖² = 2 − 2 aᵀb (unit vectors)
    r_local = float(residual(t1 + LOCAL2, t2 + LOCAL2).min())
    slack = 1e-12
    if s.infinite:
        # q̂ on axis 1 (or p̂ on axis 2) to the library's tolerance: that angle is free and taken
        # as 0, which moves its point on a circle of radius ‖q̂⊥k1‖ (‖p̂⊥k2‖) and the residual by
        # at most the circle's diameter. Hypothesis found q̂⊥k1 = 1e-12: 2e-12 above the grid.
        off_axis = min(np.linalg.norm(reject(q_hat, k1)), np.linalg.norm(reject(p_hat, k2)))
        assert off_axis <= 1e-9, off_axis  # flagged only that close to an axis
        slack += 2.0 * off_axis
    assert r_lib <= r_global + slack, (r_lib, r_global)
    assert r_lib <= r_local + slack, (r_lib, r_local)


# ---------------------------------------------------------------------------------------------
# Degenerate cases
# ---------------------------------------------------------------------------------------------

K = np.array([0.0, 0.6, 0.8])  # a unit axis that is not a coordinate axis


def test_sp1_point_on_axis() -> None:
    """p on the axis: every θ is equally good; infinite, θ = 0. Exact when q = p, least squares
    when q is off the axis (‖p⊥‖ = 0 ≠ ‖q⊥‖)."""
    s = sp1(2.0 * K, 2.0 * K, K)
    assert s.infinite and not s.least_squares and float(s.theta) == 0.0
    s = sp1(2.0 * K, [1.0, 0.0, 0.0], K)
    assert s.infinite and s.least_squares and float(s.theta) == 0.0
    s = sp1([1.0, 0.0, 0.0], -3.0 * K, K)  # q on the axis
    assert s.infinite and s.least_squares


def test_sp3_point_on_axis() -> None:
    """p on the axis: ‖rot p − q‖ = ‖p − q‖ for every θ; infinite, θ = 0; exact iff δ equals it."""
    p = 0.5 * K
    q = np.array([1.0, -0.2, 0.4])
    dist = float(np.linalg.norm(p - q))
    s = sp3(p, q, K, dist)
    assert s.infinite and not s.least_squares and np.all(s.theta == 0.0)
    s = sp3(p, q, K, dist + 0.3)
    assert s.infinite and s.least_squares
    s = sp3(q, -2.0 * K, K, float(np.linalg.norm(q + 2.0 * K)))  # q on the axis
    assert s.infinite and not s.least_squares


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_sp2_parallel_axes(sign: float) -> None:
    """k2 = ±k1: only θ1 ± θ2 matters; infinite, and the representative (θ1 = 0) is exact."""
    k1 = K
    k2 = sign * K
    p = np.array([1.0, 0.3, -0.5])
    q = rot(k1, 0.7) @ p
    s = sp2(p, q, k1, k2)
    assert s.infinite and not s.least_squares
    for a, b in s.theta:
        assert a == 0.0
        assert np.linalg.norm(rot(k1, a) @ rot(k2, b) @ p - q) <= EXACT_RTOL


def test_sp2_q_parallel_to_k1() -> None:
    """q ∥ k1: rot(k1, θ1) q = q for every θ1; infinite with θ1 = 0, θ2 exact."""
    k2 = np.array([1.0, 0.0, 0.0])
    q = 1.7 * K
    p = rot(k2, -0.9) @ q
    s = sp2(p, q, K, k2)
    assert s.infinite and not s.least_squares
    for a, b in s.theta:
        assert a == 0.0
        assert angle_diff(b, 0.9) <= ANGLE_ATOL
        assert np.linalg.norm(rot(K, a) @ rot(k2, b) @ p - q) <= EXACT_RTOL


def test_sp2_p_parallel_to_k2() -> None:
    """p ∥ k2: θ2 free; infinite with θ2 = 0, θ1 exact."""
    k1 = np.array([1.0, 0.0, 0.0])
    p = 1.5 * K
    q = rot(k1, 0.4) @ p
    s = sp2(p, q, k1, K)
    assert s.infinite and not s.least_squares
    for a, b in s.theta:
        assert b == 0.0
        assert np.linalg.norm(rot(k1, a) @ rot(K, b) @ p - q) <= EXACT_RTOL


@pytest.mark.parametrize(
    ("h", "p"),
    [(2.0 * K, np.array([1.0, -0.4, 0.2])), (np.array([1.0, -0.4, 0.2]), -1.5 * K)],
    ids=["h-on-axis", "p-on-axis"],
)
def test_sp4_constant_dot_product(h: np.ndarray, p: np.ndarray) -> None:
    """hᵀ rot(k, θ) p does not depend on θ when h ∥ k or p ∥ k: infinite; exact iff d equals the
    constant hᵀp."""
    constant = float(h @ p)
    s = sp4(h, p, K, constant)
    assert s.infinite and not s.least_squares and np.all(s.theta == 0.0)
    s = sp4(h, p, K, constant + 0.5)
    assert s.infinite and s.least_squares


# ---------------------------------------------------------------------------------------------
# Batching and broadcasting
# ---------------------------------------------------------------------------------------------


def _random_unit(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    v = rng.normal(size=(*shape, 3))
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _batch_inputs(name: str, shape: tuple[int, ...], rng: np.random.Generator) -> dict:
    """Inputs mixing exact and least-squares cases (random vectors, targets built half the time
    from rotations)."""
    n = int(np.prod(shape, dtype=int))
    flat: dict[str, list] = {}
    for i in range(n):
        k1, k2 = _random_unit(rng, (2,))
        p = rng.normal(size=3)
        t1, t2 = rng.uniform(-math.pi, math.pi, 2)
        exact = i % 2 == 0
        if name == "sp1":
            q = rot(k1, t1) @ p if exact else rng.normal(size=3)
            case = {"p": p, "q": q, "k": k1}
        elif name == "sp2":
            q = rot(k1, t1) @ rot(k2, t2) @ p if exact else rng.normal(size=3)
            case = {"p": p, "q": q, "k1": k1, "k2": k2}
        elif name == "sp3":
            q = rng.normal(size=3)
            delta = np.linalg.norm(rot(k1, t1) @ p - q) if exact else 5.0
            case = {"p": p, "q": q, "k": k1, "delta": delta}
        else:
            h = rng.normal(size=3)
            d = h @ rot(k1, t1) @ p if exact else 10.0
            case = {"h": h, "p": p, "k": k1, "d": d}
        for key, value in case.items():
            flat.setdefault(key, []).append(value)
    out = {}
    for key, values in flat.items():
        arr = np.array(values, dtype=float)
        out[key] = arr.reshape(shape + arr.shape[1:])
    return out


FUNCS = {"sp1": sp1, "sp2": sp2, "sp3": sp3, "sp4": sp4}
TAILS = {"sp1": (), "sp2": (2, 2), "sp3": (2,), "sp4": (2,)}


@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
@pytest.mark.parametrize("name", list(FUNCS))
def test_batch_shapes_equal_elementwise_calls(name: str, shape: tuple[int, ...]) -> None:
    rng = np.random.default_rng(7)
    inputs = _batch_inputs(name, shape, rng)
    s = FUNCS[name](**inputs)
    assert isinstance(s, SubproblemSolution)
    assert s.theta.shape == shape + TAILS[name]
    assert s.least_squares.shape == shape and s.infinite.shape == shape
    assert s.least_squares.dtype == np.bool_ and s.infinite.dtype == np.bool_
    assert_in_range(s.theta)
    for idx in np.ndindex(*shape):
        single = FUNCS[name](**{k: v[idx] for k, v in inputs.items()})
        np.testing.assert_allclose(single.theta, s.theta[idx], rtol=0, atol=1e-13)
        assert bool(single.least_squares) == bool(s.least_squares[idx])
        assert bool(single.infinite) == bool(s.infinite[idx])
    if shape == (3, 1, 2, 1):  # the batch mixes both kinds
        assert s.least_squares.any() and not s.least_squares.all()


def test_broadcast_one_axis_many_vectors() -> None:
    rng = np.random.default_rng(3)
    k = _random_unit(rng, ())
    k2 = _random_unit(rng, ())
    p = rng.normal(size=(5, 3))
    thetas = rng.uniform(-math.pi, math.pi, 5)
    q = np.array([rot(k, t) @ pi for t, pi in zip(thetas, p, strict=True)])
    s = sp1(p, q, k)
    assert s.theta.shape == (5,)
    for i in range(5):
        assert angle_diff(s.theta[i], thetas[i]) <= ANGLE_ATOL
    # (4, 1, 3) against (1, 5, 3) -> (4, 5); scalar delta and d broadcast too
    a = rng.normal(size=(4, 1, 3))
    b = rng.normal(size=(1, 5, 3))
    for s, tail in (
        (sp1(a, b, k), ()),
        (sp2(a, b, k, k2), (2, 2)),
        (sp3(a, b, k, 0.8), (2,)),
        (sp4(a, b, k, 0.3), (2,)),
    ):
        assert s.theta.shape == (4, 5, *tail) and s.least_squares.shape == (4, 5)
    s = sp3(p, q, k, np.linspace(0.5, 1.5, 5))
    assert s.theta.shape == (5, 2)
    for i in range(5):
        single = sp3(p[i], q[i], k, np.linspace(0.5, 1.5, 5)[i])
        np.testing.assert_allclose(single.theta, s.theta[i], rtol=0, atol=1e-13)


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------

GOOD = {
    "p": [1.0, 0.0, 0.0],
    "q": [0.0, 1.0, 0.0],
    "k": [0.0, 0.0, 1.0],
    "k1": [0.0, 0.0, 1.0],
    "k2": [1.0, 0.0, 0.0],
    "h": [1.0, 1.0, 0.0],
    "delta": 1.0,
    "d": 0.5,
}
ARGS = {
    "sp1": ("p", "q", "k"),
    "sp2": ("p", "q", "k1", "k2"),
    "sp3": ("p", "q", "k", "delta"),
    "sp4": ("h", "p", "k", "d"),
}


def _call(name: str, **override: object) -> SubproblemSolution:
    args = {a: override.get(a, GOOD[a]) for a in ARGS[name]}
    return FUNCS[name](**args)


BAD_CASES = []
for _name, _args in ARGS.items():
    for _arg in _args:
        if _arg in ("delta", "d"):
            BAD_CASES.append((_name, _arg, math.nan, "NaN"))
            BAD_CASES.append((_name, _arg, "abc", "numbers"))
            continue
        BAD_CASES.append((_name, _arg, [1.0, 0.0], "shape"))
        BAD_CASES.append((_name, _arg, [math.nan, 0.0, 1.0], "NaN"))
        BAD_CASES.append((_name, _arg, [0.0, math.inf, 1.0], "infinity"))
        BAD_CASES.append((_name, _arg, "abc", "numbers"))
        if _arg.startswith("k"):
            BAD_CASES.append((_name, _arg, [2.0, 0.0, 0.0], "unit"))
            BAD_CASES.append((_name, _arg, [0.0, 0.0, 0.0], "zero"))


@pytest.mark.parametrize(("name", "arg", "value", "needle"), BAD_CASES)
def test_bad_input_names_the_argument(name: str, arg: str, value: object, needle: str) -> None:
    with pytest.raises(ValueError) as info:
        _call(name, **{arg: value})
    message = str(info.value)
    assert message.split()[0] == arg, message
    if needle is not None:
        assert needle in message, message


@pytest.mark.parametrize("delta", [-1.0, [1.0, -0.1]])
def test_sp3_negative_delta(delta: object) -> None:
    with pytest.raises(ValueError, match=r"delta must be >= 0"):
        sp3([[1.0, 0, 0], [0, 1.0, 0]], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], delta)


@pytest.mark.parametrize("name", list(FUNCS))
def test_non_broadcastable_shapes(name: str) -> None:
    first = ARGS[name][0]
    second = ARGS[name][1]
    with pytest.raises(ValueError, match=r"do not broadcast") as info:
        _call(name, **{first: np.ones((4, 3)), second: np.ones((5, 3))})
    message = str(info.value)
    assert f"{first} (4, 3)" in message and f"{second} (5, 3)" in message, message


# ---------------------------------------------------------------------------------------------
# Unit independence
# ---------------------------------------------------------------------------------------------


def _unit_cases() -> list[tuple[str, dict, dict]]:
    """(name, inputs in metres, the same in millimetres). Exact, least-squares and degenerate
    cases, and points 1e-11 and 1e-9 of the size off the axis: the first within SOLVE_RTOL
    (infinite), the second outside, in both units alike."""
    rng = np.random.default_rng(11)
    cases = []
    for name in FUNCS:
        inputs = _batch_inputs(name, (6,), rng)
        cases.append((name, inputs))
    cases.append(("sp1", {"p": 2.0 * K + [1e-11, 0, 0], "q": [1.0, 0.0, 0.0], "k": K}))
    cases.append(("sp1", {"p": 2.0 * K + [1e-9, 0, 0], "q": [1.0, 0.0, 0.0], "k": K}))
    cases.append(("sp3", {"p": 0.5 * K + [0, 0, 1e-11], "q": [1.0, 0.0, 0.0], "k": K,
                          "delta": 1.2}))  # fmt: skip
    out = []
    for name, inputs in cases:
        mm = {}
        for key, value in inputs.items():
            value = np.asarray(value, dtype=float)
            if key in ("p", "q", "delta", "h"):
                mm[key] = 1000.0 * value
            elif key == "d":
                mm[key] = 1e6 * value  # hᵀ p scales with both lengths
            else:
                mm[key] = value
        out.append((name, inputs, mm))
    return out


_UNIT_CASES = _unit_cases()


@pytest.mark.parametrize(
    ("name", "metres", "millimetres"),
    _UNIT_CASES,
    ids=[f"{c[0]}-{i}" for i, c in enumerate(_UNIT_CASES)],
)
def test_unit_independence(name: str, metres: dict, millimetres: dict) -> None:
    a = FUNCS[name](**metres)
    b = FUNCS[name](**millimetres)
    np.testing.assert_allclose(a.theta, b.theta, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(a.least_squares, b.least_squares)
    np.testing.assert_array_equal(a.infinite, b.infinite)


def test_near_axis_threshold_is_relative() -> None:
    """1e-11 × size off the axis counts as on it (SOLVE_RTOL = 1e-10); 1e-9 × size does not."""
    q = [1.0, 0.0, 0.0]
    assert sp1(2.0 * K + [1e-11, 0, 0], q, K).infinite
    assert not sp1(2.0 * K + [1e-9, 0, 0], q, K).infinite
    assert sp1(2000.0 * K + [1e-8, 0, 0], [1000.0, 0, 0], K).infinite
    assert not sp1(2000.0 * K + [1e-6, 0, 0], [1000.0, 0, 0], K).infinite


# =============================================================================================
# sp5 and sp6 (quartics): exact instances, independent solution counts, least squares against
# dense sweeps, degenerate geometry. References computed here:
#
# - exact instances are generated from known angles with ``rot`` (Rodrigues);
# - the number of solutions is counted independently by Newton's method from a 24 × 24 grid of
#   starts on the equations themselves (written here with ``rot``), the converged points
#   clustered; compared only where every solution so found is well conditioned
#   (|det J| ≥ 1e-3 ‖J‖², so that no basin is tiny and no two solutions merge);
# - least-squares answers are compared with the minimum of the stated residual over a dense
#   grid and a fine local grid around the library's answer.
# =============================================================================================

from screwik.subproblems import sp5, sp6  # noqa: E402

NEWTON_STARTS = np.linspace(-math.pi, math.pi, 24, endpoint=False)


def _dot_rot(h: np.ndarray, k: np.ndarray, p: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """hᵀ rot(k, θ) p for an array of θ, and its derivative in θ."""
    rp = rotate_many(k, np.ravel(theta), p)
    drp = np.cross(k, rp)  # d/dθ rot(k, θ) p = k × rot(k, θ) p
    return (rp @ h).reshape(np.shape(theta)), (drp @ h).reshape(np.shape(theta))


def sp6_equations(h, k, p, d, t1, t2):
    """Residuals (2, ...) of the sp6 equations and the Jacobian (2, 2, ...), written out."""
    f0, d0 = _dot_rot(h[0], k[0], p[0], t1)
    f1, d1 = _dot_rot(h[1], k[1], p[1], t2)
    f2, d2 = _dot_rot(h[2], k[2], p[2], t1)
    f3, d3 = _dot_rot(h[3], k[3], p[3], t2)
    F = np.array([f0 + f1 - d[0], f2 + f3 - d[1]])
    J = np.array([[d0, d1], [d2, d3]])
    return F, J


def _cluster(points: np.ndarray, gap: float) -> np.ndarray:
    """Distinct rows of ``points`` (angles), two rows equal when every wrapped difference ≤ gap."""
    distinct: list[np.ndarray] = []
    for x in points:
        if all(np.abs(wrap(x - y)).max() > gap for y in distinct):
            distinct.append(x)
    return np.array(distinct).reshape(-1, points.shape[-1])


def newton_solutions(residual, n_angles: int, size: float) -> tuple[np.ndarray, float]:
    """All solutions of residual(angles) = 0 found by Newton from the grid of starts (24 per
    angle); returns (distinct solutions, the smallest |det J| / ‖J‖² among them)."""
    grids = np.meshgrid(*([NEWTON_STARTS] * n_angles), indexing="ij")
    x = np.stack([g.ravel() for g in grids])  # (n_angles, N)
    for _ in range(40):
        F, J = residual(*x)
        Jm = np.moveaxis(J, (0, 1), (-2, -1))
        Fm = np.moveaxis(F, 0, -1)[..., None]
        ok = np.abs(np.linalg.det(Jm)) > 1e-14 * np.linalg.norm(Jm, axis=(-2, -1)) ** 2
        step = np.zeros_like(x)
        step[:, ok] = -np.linalg.solve(Jm[ok], Fm[ok])[..., 0].T
        x = wrap(x + step)
    F, J = residual(*x)
    converged = np.abs(F).max(axis=0) <= 1e-12 * size
    sols = _cluster(x[:, converged].T, 1e-6)
    if sols.size == 0:
        return sols, math.inf
    F, J = residual(*sols.T)
    Jm = np.moveaxis(J, (0, 1), (-2, -1))
    conditioning = np.abs(np.linalg.det(Jm)) / np.linalg.norm(Jm, axis=(-2, -1)) ** 2
    return sols, float(conditioning.min())


def _random_unit_vector(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def random_sp6(rng: np.random.Generator) -> tuple:
    """Random rows h, k, p (4, 3) and the generating angles; d from them."""
    h = rng.normal(size=(4, 3))
    k = np.array([_random_unit_vector(rng) for _ in range(4)])
    p = rng.normal(size=(4, 3))
    t = rng.uniform(-math.pi, math.pi, 2)
    d = np.array(
        [
            h[0] @ rot(k[0], t[0]) @ p[0] + h[1] @ rot(k[1], t[1]) @ p[1],
            h[2] @ rot(k[2], t[0]) @ p[2] + h[3] @ rot(k[3], t[1]) @ p[3],
        ]
    )
    return h, k, p, d, t


def sp6_size(h: np.ndarray, p: np.ndarray, d: np.ndarray) -> float:
    return max(float(np.max(np.linalg.norm(h, axis=1) * np.linalg.norm(p, axis=1))), *np.abs(d))


def check_sp6_exact(h, k, p, d, s: SubproblemSolution, generating: np.ndarray | None) -> None:
    """Every returned pair solves both equations to EXACT_RTOL × size; the generating pair is
    among them (ANGLE_ATOL, when it is well conditioned)."""
    size = sp6_size(h, p, d)
    n = int(s.count)
    assert not s.least_squares and 1 <= n <= 4
    assert np.all(np.isnan(s.theta[n:]))
    got = s.theta[:n]
    assert_in_range(got)
    F, J = sp6_equations(h, k, p, d, got[:, 0], got[:, 1])
    assert np.abs(F).max() <= EXACT_RTOL * size, (got, F)
    assert np.all(np.diff(got[:, 0]) >= -1e-12), got  # sorted by θ1 (ties: to round-off)
    if generating is not None:
        F, J = sp6_equations(h, k, p, d, np.array([generating[0]]), np.array([generating[1]]))
        cond = abs(np.linalg.det(J[:, :, 0])) / np.linalg.norm(J[:, :, 0]) ** 2
        if cond >= 1e-3:
            assert np.abs(wrap(got - generating)).max(axis=1).min() <= ANGLE_ATOL, (
                got,
                generating,
            )


def test_sp6_exact_random_instances_and_counts() -> None:
    """80 seeded instances: exact, the generating pair among the solutions, and as many
    solutions as Newton from 576 starts finds (where that count is reliable)."""
    rng = np.random.default_rng(60)
    counted = 0
    histogram = np.zeros(5, dtype=int)
    for _ in range(80):
        h, k, p, d, t = random_sp6(rng)
        s = sp6(h, k, p, d)
        check_sp6_exact(h, k, p, d, s, t)
        size = sp6_size(h, p, d)
        sols, cond = newton_solutions(
            lambda a, b, h=h, k=k, p=p, d=d: sp6_equations(h, k, p, d, a, b), 2, size
        )
        if cond >= 1e-3:
            assert int(s.count) == len(sols), (s.theta, sols)
            counted += 1
            histogram[len(sols)] += 1
    assert counted >= 60, counted
    assert histogram[4] > 0 and histogram[2] > 0, histogram  # both counts occur


def test_sp6_least_squares_is_minimiser_of_dense_sweep() -> None:
    """d₁ beyond the range of the first equation (its range is the sum of the two terms'
    ranges c ± ρ, derived here): no solution; the answer minimises ‖(r₁, r₂)‖ against a
    541 × 541 grid and a local grid (spacing 1e-5) around it."""
    rng = np.random.default_rng(61)
    grid = np.linspace(-math.pi, math.pi, 541)
    for trial in range(8):
        h, k, p, d, _ = random_sp6(rng)
        reach = 0.0
        centre = 0.0
        for i in (0, 1):
            reach += np.linalg.norm(reject(h[i], k[i])) * np.linalg.norm(reject(p[i], k[i]))
            centre += (k[i] @ h[i]) * (k[i] @ p[i])
        d = d.copy()
        d[0] = centre + (1.0 + 0.5 * rng.uniform()) * reach * (1 if trial % 2 else -1)
        s = sp6(h, k, p, d)
        assert s.least_squares and int(s.count) == 1
        t1, t2 = s.theta[0]
        F, _ = sp6_equations(h, k, p, d, np.array([t1]), np.array([t2]))
        r_lib = float(np.linalg.norm(F[:, 0]))
        A, B = np.meshgrid(grid, grid, indexing="ij")
        F, _ = sp6_equations(h, k, p, d, A, B)
        r_grid = float(np.sqrt((F**2).sum(axis=0)).min())
        fine = np.linspace(-1e-3, 1e-3, 201)
        A, B = np.meshgrid(t1 + fine, t2 + fine, indexing="ij")
        F, _ = sp6_equations(h, k, p, d, A, B)
        r_local = float(np.sqrt((F**2).sum(axis=0)).min())
        scale = sp6_size(h, p, d)
        assert r_lib <= r_grid + SWEEP_RTOL * scale, (r_lib, r_grid)
        assert r_lib <= r_local + SWEEP_RTOL * scale, (r_lib, r_local)


def test_sp6_angle_dropping_out_is_infinite() -> None:
    """p₁ and p₃ on the axis k₁: θ1 appears in neither equation. infinite, θ1 = 0, θ2 solves
    both (the generating θ2 is the only one when the two θ2-terms are independent)."""
    rng = np.random.default_rng(62)
    h, k, p, d, t = random_sp6(rng)
    k[2] = k[0]
    p[0] = 1.3 * k[0]
    p[2] = -0.4 * k[0]
    d = np.array(
        [
            h[0] @ p[0] + h[1] @ rot(k[1], t[1]) @ p[1],
            h[2] @ p[2] + h[3] @ rot(k[3], t[1]) @ p[3],
        ]
    )
    s = sp6(h, k, p, d)
    assert s.infinite and not s.least_squares
    assert np.all(s.theta[: int(s.count), 0] == 0.0)
    check_sp6_exact(h, k, p, d, s, None)
    assert np.abs(wrap(s.theta[: int(s.count), 1] - t[1])).min() <= ANGLE_ATOL
    d[1] += 5.0 * sp6_size(h, p, d)  # now no θ2 solves both: least squares, still infinite
    s = sp6(h, k, p, d)
    assert s.infinite and s.least_squares and int(s.count) == 1


def test_sp6_ur_like_row_without_theta2() -> None:
    """h₄ = 0 (the UR's second equation has no θ5: its wrist axes meet): the second equation
    fixes θ1 alone (an sp4), then the first θ2. Exact, and counted like the general case."""
    rng = np.random.default_rng(63)
    for _ in range(40):
        h, k, p, d, t = random_sp6(rng)
        h[3] = 0.0
        d[1] = h[2] @ rot(k[2], t[0]) @ p[2]
        s = sp6(h, k, p, d)
        check_sp6_exact(h, k, p, d, s, t)
        sols, cond = newton_solutions(
            lambda a, b, h=h, k=k, p=p, d=d: sp6_equations(h, k, p, d, a, b), 2, sp6_size(h, p, d)
        )
        if cond >= 1e-3:
            assert int(s.count) == len(sols)


def test_sp6_both_blocks_singular() -> None:
    """Rows 3, 4 are 2× and 3× rows 1, 2 term by term (h₃ = 2h₁, h₄ = 3h₂, same k and p): each
    angle's 2 × 2 block is singular but the system is not; eq₂ − 2 eq₁ = h₂-terms alone gives
    θ2, then eq₁ θ1: up to four solutions, all exact."""
    rng = np.random.default_rng(64)
    for _ in range(20):
        h, k, p, d, t = random_sp6(rng)
        h[2], k[2], p[2] = 2.0 * h[0], k[0], p[0]
        h[3], k[3], p[3] = 3.0 * h[1], k[1], p[1]
        d = np.array(
            [
                h[0] @ rot(k[0], t[0]) @ p[0] + h[1] @ rot(k[1], t[1]) @ p[1],
                h[2] @ rot(k[2], t[0]) @ p[2] + h[3] @ rot(k[3], t[1]) @ p[3],
            ]
        )
        s = sp6(h, k, p, d)
        check_sp6_exact(h, k, p, d, s, t)
        sols, cond = newton_solutions(
            lambda a, b, h=h, k=k, p=p, d=d: sp6_equations(h, k, p, d, a, b), 2, sp6_size(h, p, d)
        )
        if cond >= 1e-3:
            assert int(s.count) == len(sols)


def test_sp6_dependent_equations_are_infinite() -> None:
    """Equation 2 = 2 × equation 1: a curve of solutions. infinite; what is returned solves
    both equations."""
    rng = np.random.default_rng(65)
    h, k, p, d, _ = random_sp6(rng)
    h[2], k[2], p[2] = 2.0 * h[0], k[0], p[0]
    h[3], k[3], p[3] = 2.0 * h[1], k[1], p[1]
    d[1] = 2.0 * d[0]
    s = sp6(h, k, p, d)
    assert s.infinite and not s.least_squares
    check_sp6_exact(h, k, p, d, s, None)


def test_sp6_tangent_solution_is_exact_and_doubled() -> None:
    """h₄ tuned (along k₄ × rot(k₄, θ2) p₄, which moves ∂f₂/∂θ2 alone) so that the Jacobian
    vanishes at the generating pair: two solutions meet there. It is returned (twice, or as
    two pairs within √ε of each other), every pair exact."""
    rng = np.random.default_rng(66)
    done = 0
    for _ in range(30):
        h, k, p, d, t = random_sp6(rng)
        _, J = sp6_equations(h, k, p, d, np.array([t[0]]), np.array([t[1]]))
        J = J[:, :, 0]
        if abs(J[0, 0]) < 0.1:
            continue
        direction = np.cross(k[3], rot(k[3], t[1]) @ p[3])
        want = J[1, 0] * J[0, 1] / J[0, 0]  # ∂f₂/∂θ2 that makes det J = 0
        h[3] = h[3] + (want - J[1, 1]) / (direction @ direction) * direction
        d[1] = h[2] @ rot(k[2], t[0]) @ p[2] + h[3] @ rot(k[3], t[1]) @ p[3]
        _, J = sp6_equations(h, k, p, d, np.array([t[0]]), np.array([t[1]]))
        assert abs(np.linalg.det(J[:, :, 0])) <= 1e-12 * np.linalg.norm(J) ** 2
        s = sp6(h, k, p, d)
        check_sp6_exact(h, k, p, d, s, None)
        near = np.abs(wrap(s.theta[: int(s.count)] - t)).max(axis=1) <= 1e-6
        assert near.sum() >= 2, (s.theta, t)
        done += 1
    assert done >= 10


@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_sp6_batch_shapes(shape: tuple[int, ...]) -> None:
    rng = np.random.default_rng(67)
    n = int(np.prod(shape, dtype=int))
    cases = [random_sp6(rng) for _ in range(n)]
    h = np.array([c[0] for c in cases]).reshape(*shape, 4, 3)
    k = np.array([c[1] for c in cases]).reshape(*shape, 4, 3)
    p = np.array([c[2] for c in cases]).reshape(*shape, 4, 3)
    d = np.array([c[3] for c in cases]).reshape(*shape, 2)
    if n > 1:
        d.reshape(-1, 2)[1, 0] = 1e3  # one least-squares case in the batch
    s = sp6(h, k, p, d)
    assert s.theta.shape == (*shape, 4, 2) and s.count.shape == shape
    assert s.least_squares.shape == shape and s.infinite.shape == shape
    for idx in np.ndindex(*shape):
        one = sp6(h[idx], k[idx], p[idx], d[idx])
        np.testing.assert_array_equal(one.theta, s.theta[idx])
        assert int(one.count) == int(s.count[idx])
        assert bool(one.least_squares) == bool(s.least_squares[idx])
    # one instance broadcast against several right-hand sides
    many = sp6(h.reshape(-1, 4, 3)[0], k.reshape(-1, 4, 3)[0], p.reshape(-1, 4, 3)[0], d)
    assert many.theta.shape == (*shape, 4, 2)


@pytest.mark.parametrize(
    ("arg", "value", "needle"),
    [
        ("h", np.ones((3, 3)), "shape"),
        ("k", np.ones((4, 3)), "unit"),
        ("p", np.full((4, 3), np.nan), "NaN"),
        ("d", [1.0, 2.0, 3.0], "shape"),
        ("d", "abc", "numbers"),
    ],
)
def test_sp6_bad_input_names_the_argument(arg: str, value: object, needle: str) -> None:
    good = {"h": np.ones((4, 3)), "k": np.eye(3)[[0, 1, 2, 0]], "p": np.ones((4, 3)), "d": [1, 2]}
    good[arg] = value
    with pytest.raises(ValueError, match=needle) as info:
        sp6(**good)
    assert str(info.value).split()[0] == arg


# ---------------------------------------------------------------------------------------------
# sp5
# ---------------------------------------------------------------------------------------------


def rotate_rows(k: np.ndarray, thetas: np.ndarray, P: np.ndarray) -> np.ndarray:
    """rot(k, θ_i) P_i row by row (Rodrigues, as rotate_many), (N, 3)."""
    c = np.cos(thetas)[:, None]
    s = np.sin(thetas)[:, None]
    return P * c + np.cross(k, P) * s + k * (P @ k)[:, None] * (1.0 - c)


def sp5_equations(p0, p1, p2, p3, k1, k2, k3, t1, t2, t3):
    """Residual (3, ...) p0 + R1 p1 − R2 (p2 + R3 p3) and its Jacobian (3, 3, ...)."""
    shape = np.shape(t1)
    t1, t2, t3 = np.ravel(t1), np.ravel(t2), np.ravel(t3)
    a = rotate_many(k1, t1, p1)
    inner = rotate_many(k3, t3, p3)
    b = rotate_rows(k2, t2, p2 + inner)
    F = p0 + a - b
    d1 = np.cross(k1, a)
    d2 = -np.cross(k2, b)
    d3 = -rotate_rows(k2, t2, np.cross(k3, inner))
    J = np.stack([d1, d2, d3], axis=-1)  # (N, 3 eq, 3 angles)
    return F.T.reshape(3, *shape), np.moveaxis(J, 0, -1).reshape(3, 3, *shape)


def random_sp5(rng: np.random.Generator) -> tuple:
    k1, k2, k3 = (_random_unit_vector(rng) for _ in range(3))
    p1, p2, p3 = rng.normal(size=(3, 3))
    t = rng.uniform(-math.pi, math.pi, 3)
    p0 = rot(k2, t[1]) @ (p2 + rot(k3, t[2]) @ p3) - rot(k1, t[0]) @ p1
    return [p0, p1, p2, p3, k1, k2, k3], t


def check_sp5_exact(args: list, s: SubproblemSolution, generating: np.ndarray | None) -> None:
    size = max(np.linalg.norm(a) for a in args[:4])
    n = int(s.count)
    assert not s.least_squares and 1 <= n <= 4
    assert np.all(np.isnan(s.theta[n:]))
    got = s.theta[:n]
    assert_in_range(got)
    F, _ = sp5_equations(*args, got[:, 0], got[:, 1], got[:, 2])
    assert np.abs(F).max() <= EXACT_RTOL * size, (got, F)
    if generating is not None:
        g = generating
        _, J = sp5_equations(*args, np.array([g[0]]), np.array([g[1]]), np.array([g[2]]))
        J = J[:, :, 0]
        if abs(np.linalg.det(J)) >= 1e-3 * np.linalg.norm(J) ** 3:
            assert np.abs(wrap(got - g)).max(axis=1).min() <= ANGLE_ATOL, (got, g)


def test_sp5_exact_random_instances_and_counts() -> None:
    """40 seeded instances: exact, the generating triple among the solutions, and the count of
    Newton on the 3-vector equation from 12³ starts (where reliable)."""
    rng = np.random.default_rng(50)
    counted = 0
    histogram = np.zeros(5, dtype=int)
    for _ in range(40):
        args, t = random_sp5(rng)
        s = sp5(*args)
        check_sp5_exact(args, s, t)
        size = max(np.linalg.norm(a) for a in args[:4])
        sols, cond = _newton_sp5(args, size)
        if cond >= 1e-3:
            assert int(s.count) == len(sols), (s.theta, sols)
            counted += 1
            histogram[len(sols)] += 1
    assert counted >= 30, counted
    assert histogram[4] > 0 and histogram[2] > 0, histogram


def _newton_sp5(args: list, size: float) -> tuple[np.ndarray, float]:
    """newton_solutions for the 3 × 3 system (conditioning |det J| / ‖J‖³)."""
    starts = np.linspace(-math.pi, math.pi, 12, endpoint=False)
    grids = np.meshgrid(starts, starts, starts, indexing="ij")
    x = np.stack([g.ravel() for g in grids])
    for _ in range(40):
        F, J = sp5_equations(*args, *x)
        Jm = np.moveaxis(J, (0, 1), (-2, -1))
        ok = np.abs(np.linalg.det(Jm)) > 1e-14 * np.linalg.norm(Jm, axis=(-2, -1)) ** 3
        step = np.zeros_like(x)
        step[:, ok] = -np.linalg.solve(Jm[ok], F.T[ok][..., None])[..., 0].T
        x = wrap(x + step)
    F, _ = sp5_equations(*args, *x)
    sols = _cluster(x[:, np.abs(F).max(axis=0) <= 1e-12 * size].T, 1e-6)
    if sols.size == 0:
        return sols, math.inf
    _, J = sp5_equations(*args, *sols.T)
    Jm = np.moveaxis(J, (0, 1), (-2, -1))
    cond = np.abs(np.linalg.det(Jm)) / np.linalg.norm(Jm, axis=(-2, -1)) ** 3
    return sols, float(cond.min())


def sp5_best_distance(args: list, t1: np.ndarray, t3: np.ndarray) -> np.ndarray:
    """min over θ2 of ‖v1 − rot(k2, θ2) v3‖ for v1 = p0 + rot(k1, θ1) p1, v3 = p2 +
    rot(k3, θ3) p3: rotating v3 about k2 keeps its height h = k2ᵀv3 and its distance ρ from the
    axis, and the nearest point of that circle to v1 is at √((h1 − h3)² + (ρ1 − ρ3)²)."""
    p0, p1, p2, p3, k1, k2, k3 = args
    v1 = p0 + rotate_many(k1, np.ravel(t1), p1)
    v3 = p2 + rotate_many(k3, np.ravel(t3), p3)
    h1, h3 = v1 @ k2, v3 @ k2
    rho1 = np.linalg.norm(v1 - h1[:, None] * k2, axis=1)
    rho3 = np.linalg.norm(v3 - h3[:, None] * k2, axis=1)
    return np.hypot(h1 - h3, rho1 - rho3).reshape(np.shape(t1))


def test_sp5_least_squares_is_minimiser_of_dense_sweep() -> None:
    """‖p0 + rot(k1, ·) p1‖ ≤ ‖p0‖ + ‖p1‖ < ‖p2‖ − ‖p3‖ ≤ ‖p2 + rot(k3, ·) p3‖: the lengths of
    the two sides never agree, so there is no solution. The answer's residual equals the
    θ2-optimal one (sp5_best_distance) and is the minimum of a 721 × 721 sweep over (θ1, θ3)
    and a local grid."""
    rng = np.random.default_rng(51)
    grid = np.linspace(-math.pi, math.pi, 721)
    for _ in range(6):
        args, _ = random_sp5(rng)
        args[0] = 0.3 * args[0] / np.linalg.norm(args[0])
        args[1] = 0.4 * args[1] / np.linalg.norm(args[1])
        args[2] = 2.0 * args[2] / np.linalg.norm(args[2])
        args[3] = 0.5 * args[3] / np.linalg.norm(args[3])
        s = sp5(*args)
        assert s.least_squares and int(s.count) == 1
        t1, t2, t3 = s.theta[0]
        F, _ = sp5_equations(*args, np.array([t1]), np.array([t2]), np.array([t3]))
        r_lib = float(np.linalg.norm(F[:, 0]))
        best = float(sp5_best_distance(args, np.array([t1]), np.array([t3]))[0])
        assert r_lib <= best + 1e-12, (r_lib, best)  # θ2 is optimal for (θ1, θ3)
        A, B = np.meshgrid(grid, grid, indexing="ij")
        r_grid = float(sp5_best_distance(args, A, B).min())
        fine = np.linspace(-1e-3, 1e-3, 201)
        A, B = np.meshgrid(t1 + fine, t3 + fine, indexing="ij")
        r_local = float(sp5_best_distance(args, A, B).min())
        assert r_lib <= r_grid + SWEEP_RTOL * 3.0, (r_lib, r_grid)
        assert r_lib <= r_local + SWEEP_RTOL * 3.0, (r_lib, r_local)


@pytest.mark.parametrize(
    "case", ["axes-1-2-meet", "axes-2-3-meet", "axes-1-2-parallel", "axes-2-3-parallel"]
)
def test_sp5_special_geometry(case: str) -> None:
    """The sub-cases a spherical-wrist arm meets, solved by the general sp5: axes 1, 2 meet
    (p0 = 0), axes 2, 3 meet (p2 = 0), k1 = k2, k2 = −k3. Exact, generating triple found, the
    count of Newton from 12³ starts (where reliable)."""
    rng = np.random.default_rng(52 + ["axes-1-2-meet", "axes-2-3-meet"].count(case))
    for _ in range(12):
        args, t = random_sp5(rng)
        p0, p1, p2, p3, k1, k2, k3 = args
        if case == "axes-1-2-meet":
            p0 = np.zeros(3)
        elif case == "axes-2-3-meet":
            p2 = np.zeros(3)
        elif case == "axes-1-2-parallel":
            k1 = k2
        else:
            k3 = -k2
        p0 = (
            rot(k2, t[1]) @ (p2 + rot(k3, t[2]) @ p3) - rot(k1, t[0]) @ p1
            if case != ("axes-1-2-meet")
            else p0
        )
        if case == "axes-1-2-meet":  # p1 from the generating angles instead
            p1 = rot(k1, -t[0]) @ (rot(k2, t[1]) @ (p2 + rot(k3, t[2]) @ p3))
        args = [p0, p1, p2, p3, k1, k2, k3]
        s = sp5(*args)
        check_sp5_exact(args, s, t)
        size = max(np.linalg.norm(a) for a in args[:4])
        if case in ("axes-1-2-meet", "axes-2-3-meet"):
            sols, cond = _newton_sp5(args, size)
            if cond >= 1e-3:
                assert int(s.count) == len(sols), (s.theta, sols)


def test_sp5_free_angles() -> None:
    """p1 on axis k1: θ1 moves nothing (θ1 = 0, infinite); p3 on axis k3 likewise for θ3.
    Exact and the rest of the generating triple found."""
    rng = np.random.default_rng(54)
    args, t = random_sp5(rng)
    p0, p1, p2, p3, k1, k2, k3 = args
    p1 = 0.7 * k1
    p0 = rot(k2, t[1]) @ (p2 + rot(k3, t[2]) @ p3) - p1
    s = sp5(p0, p1, p2, p3, k1, k2, k3)
    assert s.infinite
    check_sp5_exact([p0, p1, p2, p3, k1, k2, k3], s, None)
    assert np.all(s.theta[: int(s.count), 0] == 0.0)
    assert np.abs(wrap(s.theta[: int(s.count), 1:] - t[1:])).max(axis=1).min() <= 1e-8
    p3 = -0.5 * k3
    p0 = rot(k2, t[1]) @ (p2 + p3) - rot(k1, t[0]) @ p1
    s = sp5(p0, p1, p2, p3, k1, k2, k3)
    assert s.infinite
    check_sp5_exact([p0, p1, p2, p3, k1, k2, k3], s, None)


@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_sp5_batch_shapes(shape: tuple[int, ...]) -> None:
    rng = np.random.default_rng(55)
    n = int(np.prod(shape, dtype=int))
    cases = [random_sp5(rng)[0] for _ in range(n)]
    arrays = [np.array([c[i] for c in cases]).reshape(*shape, 3) for i in range(7)]
    if n > 1:
        arrays[0].reshape(-1, 3)[1] = [50.0, 0.0, 0.0]  # one least-squares case
    s = sp5(*arrays)
    assert s.theta.shape == (*shape, 4, 3) and s.count.shape == shape
    for idx in np.ndindex(*shape):
        one = sp5(*(a[idx] for a in arrays))
        np.testing.assert_array_equal(one.theta, s.theta[idx])
        assert int(one.count) == int(s.count[idx])
        assert bool(one.least_squares) == bool(s.least_squares[idx])
    if n > 1:
        assert s.least_squares.reshape(-1)[1]


def test_sp5_bad_input_names_the_argument() -> None:
    good = [np.ones(3), np.ones(3), np.ones(3), np.ones(3), *np.eye(3)]
    names = ["p0", "p1", "p2", "p3", "k1", "k2", "k3"]
    for i, name in enumerate(names):
        bad = list(good)
        bad[i] = [1.0, 2.0] if i < 4 else [2.0, 0.0, 0.0]
        with pytest.raises(ValueError) as info:
            sp5(*bad)
        assert str(info.value).split()[0] == name


def test_c_loops_refuse_arrays_they_are_not_made_for() -> None:
    """sp1..sp4 run the C core's loops (screwik._onepose, on _core/subproblems.h); called
    directly with arrays of the wrong dtype, layout, shape or writability they raise, not crash."""
    from screwik import _onepose

    n = 3
    v = np.ones((n, 3))
    theta, ls, inf = np.empty(n), np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.bool_)
    _onepose.sp1_many(v, v, v, 1e-10, theta, ls, inf)  # the arrays it is made for
    read_only = np.empty(n)
    read_only.setflags(write=False)
    with pytest.raises(TypeError, match="takes 7 arguments"):
        _onepose.sp1_many(v, v, v, 1e-10, theta, ls)
    with pytest.raises(TypeError, match="k must be a C-contiguous"):
        _onepose.sp1_many(v, v, v.astype(np.float32), 1e-10, theta, ls, inf)
    with pytest.raises(TypeError, match="q must be a C-contiguous"):
        _onepose.sp1_many(v, np.ones((n, 6))[:, ::2], v, 1e-10, theta, ls, inf)
    with pytest.raises(ValueError, match="k has the wrong shape"):
        _onepose.sp1_many(v, v, np.ones((n + 1, 3)), 1e-10, theta, ls, inf)
    with pytest.raises(TypeError, match="theta must be a C-contiguous, writable"):
        _onepose.sp1_many(v, v, v, 1e-10, read_only, ls, inf)
    with pytest.raises(ValueError, match="theta must have 3 dimensions"):
        _onepose.sp2_many(v, v, v, v, 1e-10, theta, ls, inf)
    with pytest.raises(ValueError, match="delta has the wrong shape"):
        _onepose.sp3_many(v, v, v, np.ones(n + 1), 1e-10, np.empty((n, 2)), ls, inf)
    with pytest.raises(TypeError):
        _onepose.sp4_many(v, v, v, np.ones(n), "tol", np.empty((n, 2)), ls, inf)


def test_c_sp3_setup_matches_its_definition() -> None:
    """The solvers' set-up packs an sp3's constants with the C core's sp3_setup: (n_p, n_q, d_min,
    d_max, cos φ, sin φ) of sp3's docstring, recomputed here with NumPy (p′, q′ the components
    perpendicular to k, h = kᵀ(p − q), φ the angle from p′ to q′ about k)."""
    from screwik import _onepose

    rng = np.random.default_rng(41)
    for _ in range(200):
        p, q = rng.normal(size=(2, 3)) * 10.0 ** rng.integers(-3, 4)
        k = rng.normal(size=3)
        k /= np.linalg.norm(k)
        pp, qp = p - (k @ p) * k, q - (k @ q) * k
        n_p, n_q, h = np.linalg.norm(pp), np.linalg.norm(qp), k @ (p - q)
        want = (
            n_p, n_q, np.hypot(n_p - n_q, h), np.hypot(n_p + n_q, h),
            (pp @ qp) / (n_p * n_q), (k @ np.cross(pp, qp)) / (n_p * n_q),
        )  # fmt: skip
        args = tuple(tuple(float(x) for x in v) for v in (p, q, k))
        got = _onepose.sp3_setup(*args)
        scale = max(n_p, n_q, 1.0)
        assert np.allclose(got[:4], want[:4], rtol=1e-13, atol=1e-15 * scale)
        assert np.allclose(got[4:], want[4:], rtol=0, atol=1e-13)
