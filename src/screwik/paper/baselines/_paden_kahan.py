"""The classic Paden–Kahan subproblems 1–3, in the textbook form the cited papers use.

Murray, Li and Sastry, *A Mathematical Introduction to Robotic Manipulation* (1994), §3.2.2, and
the paper's eqs. (9), (13) and (18): vectors in (relative to a point on the axis), angles out,
with a least-squares flag where the equation has no exact solution. These are the formulas as
printed — θ = atan2(ωᵀ(u′ × v′), u′ᵀv′), θ0 ± arccos(...), z = αω1 + βω2 ± γ(ω1 × ω2) — not
screwik's reformulated, better-conditioned subproblems (:mod:`screwik.subproblems`), so that the
baselines keep their own arithmetic. Plain Python on tuples (:mod:`._vectors`); one pose at a time.
"""

from __future__ import annotations

import math

from ._vectors import Vec, add, cross, dot, norm, reject, scale

__all__ = ["sp1", "sp2", "sp3", "trig_roots"]


def sp1(u: Vec, v: Vec, w: Vec, tol: float) -> tuple[float, bool]:
    """Subproblem 1: rot(w, θ) u = v. Returns (θ, least_squares).

    θ = atan2(wᵀ(u′ × v′), u′ᵀv′) with u′, v′ the projections on the plane ⟂ w (Murray et al.,
    eq. (3.10); the paper's eq. (13)). Least squares when ‖u′‖ ≠ ‖v′‖ or wᵀu ≠ wᵀv (beyond
    ``tol``, a length); θ is then still the minimiser of ‖rot(w, θ) u − v‖. θ = 0 when u′ or v′
    vanishes (a point on the axis: every θ is a solution).
    """
    u_p, v_p = reject(u, w), reject(v, w)
    least_squares = abs(norm(u_p) - norm(v_p)) > tol or abs(dot(w, u) - dot(w, v)) > tol
    return math.atan2(dot(w, cross(u_p, v_p)), dot(u_p, v_p)), least_squares


def sp2(u: Vec, v: Vec, w1: Vec, w2: Vec, tol: float) -> tuple[list[tuple[float, float]], bool]:
    """Subproblem 2: rot(w1, θ1) rot(w2, θ2) u = v for axes meeting at the origin of u, v.

    Murray et al., eqs. (3.13)–(3.15), the paper's eq. (18): the intermediate point
    z = rot(w2, θ2) u = rot(w1, −θ1) v is α w1 + β w2 ± γ (w1 × w2) with
    α = ((w1ᵀw2) w2ᵀu − w1ᵀv) / ((w1ᵀw2)² − 1), β = ((w1ᵀw2) w1ᵀv − w2ᵀu) / ((w1ᵀw2)² − 1) and
    γ² = (‖u‖² − α² − β² − 2αβ w1ᵀw2) / ‖w1 × w2‖²; then θ2 = sp1(u → z, w2) and
    θ1 = sp1(z → v, w1). Returns the two (θ1, θ2) pairs (one when γ = 0) and a least-squares flag
    (γ² < 0: the circles do not meet; γ is taken as 0). ``tol`` is a length, as in :func:`sp1`.
    """
    c12 = dot(w1, w2)
    denominator = c12 * c12 - 1.0
    alpha = (c12 * dot(w2, u) - dot(w1, v)) / denominator
    beta = (c12 * dot(w1, v) - dot(w2, u)) / denominator
    n = cross(w1, w2)
    gamma2 = (dot(u, u) - alpha * alpha - beta * beta - 2.0 * alpha * beta * c12) / dot(n, n)
    least_squares = gamma2 < -2.0 * norm(u) * tol  # γ² is a length²: its error is ~2‖u‖ δ
    gamma = math.sqrt(max(gamma2, 0.0))
    base = add(scale(alpha, w1), scale(beta, w2))
    pairs = []
    for sign in (1.0, -1.0) if gamma > 0.0 else (1.0,):
        z = add(base, scale(sign * gamma, n))
        theta2, ls2 = sp1(u, z, w2, tol)
        theta1, ls1 = sp1(z, v, w1, tol)
        least_squares = least_squares or ls1 or ls2
        pairs.append((theta1, theta2))
    return pairs, least_squares


def sp3(u: Vec, v: Vec, w: Vec, delta: float, tol: float) -> tuple[list[float], bool]:
    """Subproblem 3: ‖rot(w, θ) u − v‖ = δ. Returns the roots (two, or one) and least_squares.

    Murray et al., eq. (3.18), the paper's eq. (9): θ = θ0 ± arccos((‖u′‖² + ‖v′‖² − δ′²) /
    (2‖u′‖‖v′‖)), θ0 = atan2(wᵀ(u′ × v′), u′ᵀv′), δ′² = δ² − (wᵀ(u − v))². Least squares when the
    arccos argument leaves [−1, 1] by more than ``tol`` (dimensionless): it is clamped, one root,
    the minimiser of |‖rot(w, θ) u − v‖ − δ|.
    """
    u_p, v_p = reject(u, w), reject(v, w)
    n_u, n_v = norm(u_p), norm(v_p)
    height = dot(w, u) - dot(w, v)
    theta0 = math.atan2(dot(w, cross(u_p, v_p)), dot(u_p, v_p))
    cosine = (n_u * n_u + n_v * n_v - (delta * delta - height * height)) / (2.0 * n_u * n_v)
    if abs(cosine) > 1.0:
        least_squares = abs(cosine) - 1.0 > tol
        return [theta0 + (0.0 if cosine > 0.0 else math.pi)], least_squares
    psi = math.acos(cosine)
    return [theta0 - psi, theta0 + psi], False


def trig_roots(a: float, b: float, c: float, tol: float) -> tuple[list[float], bool]:
    """a cos θ + b sin θ = c. Returns the roots (two, or one) and least_squares.

    θ = atan2(b, a) ± arccos(c / ρ), ρ = √(a² + b²). When |c| > ρ (beyond ``tol`` relative) there
    is no root: least squares, θ = atan2(b, a) or that + π, the minimiser of the residual.
    """
    rho = math.hypot(a, b)
    if rho == 0.0:  # the equation does not depend on θ
        return [0.0], c != 0.0
    phi = math.atan2(b, a)
    ratio = c / rho
    if abs(ratio) > 1.0:
        return [phi + (0.0 if ratio > 0.0 else math.pi)], abs(ratio) - 1.0 > tol
    psi = math.acos(ratio)
    return [phi - psi, phi + psi], False
