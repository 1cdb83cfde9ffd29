"""Paden–Kahan subproblems: the building blocks of closed-form inverse kinematics.

Every subproblem here has one contract: **vectors in, angles out, with flags**.

* Vectors are *relative to a point on the axis*: for a rotation about the line through ``r``
  with unit direction ``k``, pass ``p − r`` and ``q − r``. Axes ``k`` are unit vectors.
* The result is a :class:`SubproblemSolution`: ``theta`` (the angles, radians), ``least_squares``
  (the equation has no exact solution; ``theta`` is the true minimiser of the stated residual) and
  ``infinite`` (the equation holds, or its residual is minimal, for a whole family of angles: a
  point on the axis, parallel axes; ``theta`` is then one representative, with the free angle 0).
* Angles are wrapped to (−π, π].
* Subproblems with two roots return both in ``theta[..., 0]`` and ``theta[..., 1]``; when the
  answer is least squares the unique minimiser is repeated in both.
* Exactness is decided with :data:`screwik.tolerances.SOLVE_RTOL` times the size of the input
  vectors, so the decisions do not depend on the unit of length.

=====  ===============================  ===================================================
name   equation solved for θ            least-squares residual minimised
=====  ===============================  ===================================================
sp1    rot(k, θ) p = q                  ‖rot(k, θ) p − q‖
sp2    rot(k1, θ1) rot(k2, θ2) p = q    ‖rot(k2, θ2) p̂ − rot(k1, −θ1) q̂‖ (unit)
sp3    ‖rot(k, θ) p − q‖ = δ            |‖rot(k, θ) p − q‖ − δ|
sp4    hᵀ rot(k, θ) p = d               |hᵀ rot(k, θ) p − d|
sp5    p0 + rot(k1, θ1) p1 =            ‖p0 + rot(k1, θ1) p1 − rot(k2, θ2)(p2 + rot(k3, θ3) p3)‖
       rot(k2, θ2)(p2 + rot(k3, θ3) p3)
sp6    h₁ᵀrot(k₁, θ1)p₁ + h₂ᵀrot(k₂, θ2)p₂ = d₁,   ‖(residual₁, residual₂)‖
       h₃ᵀrot(k₃, θ1)p₃ + h₄ᵀrot(k₄, θ2)p₄ = d₂
=====  ===============================  ===================================================

(sp4 is the Paden–Kahan-style "subproblem 4" of the later literature; sp2 and sp3 are computed
through it, which keeps them well conditioned near their singular cases. sp5 and sp6 are Elias
and Wen's subproblems 5 and 6, "IK-Geo: Unified robot inverse kinematics using subproblem
decomposition", 2022: up to four solutions, the real roots of a quartic. Here sp5 is reduced to
an sp6 in (θ1, θ3) — rot(k2, ·) keeps a vector's k2-component and length — and θ2 by sp1; both
are solved by one core, described where it is defined.)

sp5 and sp6 return a NaN-padded (..., 4, ·) ``theta`` with a ``count``; their least squares
returns the one minimiser (``count`` 1), found numerically (Levenberg–Marquardt from the best of
a grid of starts), not in closed form.

The batched functions broadcast over leading dimensions. They are solved by the C core's
kernels (``src/screwik/_core/subproblems.h`` for sp1..sp4, ``sp56.h`` for sp5 and sp6, which the
C solvers call one pose at a time); the numba scalar kernels below (``sp1_kernel`` ...
``sp4_kernel``) are the same mathematics for the solvers still compiled by numba, to be deleted
with their last caller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from . import _vec3 as v3
from ._onepose import sp1_many as _sp1_many
from ._onepose import sp2_many as _sp2_many
from ._onepose import sp3_many as _sp3_many
from ._onepose import sp4_many as _sp4_many
from ._onepose import sp5_many as _sp5_many
from ._onepose import sp6_many as _sp6_many
from ._validation import as_float_array, as_unit_vectors, broadcast_batch
from .tolerances import SOLVE_RTOL

__all__ = ["SubproblemSolution", "sp1", "sp2", "sp3", "sp4", "sp5", "sp6"]

_jit = njit(cache=True, nogil=True, error_model="numpy")
# The kernels the solvers call many times per pose are inlined into them (numba-level inlining:
# LLVM would keep them as calls, which pass every tuple through memory).
_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")


# --------------------------------------------------------------------------------------------
# Scalar kernels. Each takes an absolute tolerance ``tol`` in the unit of its residual. An angle
# is returned as a root ``(cos θ, sin θ)``: the kernels get both algebraically, the solvers build
# rotations from them without calling sin or cos, and θ itself is computed once, at the end, by
# the vectorised ``_vec3.atan2``.
# --------------------------------------------------------------------------------------------


@_inline
def _root(c, s):
    """The root (cos θ, sin θ) of the direction (c, s), not necessarily of unit length."""
    r = v3.length2(c, s)
    if r == 0.0:
        return 1.0, 0.0
    return c / r, s / r


@_inline
def sp1_kernel(p, q, k, tol):
    """rot(k, θ) p = q. Returns (root, least_squares, infinite), root = (cos θ, sin θ).

    θ = atan2(kᵀ(p′ × q′), p′ᵀq′) with p′, q′ the components of p, q perpendicular to k: the
    minimiser of ‖rot(k, θ) p − q‖. Infinite when p′ or q′ vanishes (a point on the axis); θ = 0.
    """
    pp = v3.reject(p, k)
    qp = v3.reject(q, k)
    n_p = v3.norm(pp)
    n_q = v3.norm(qp)
    least_squares = abs(n_p - n_q) > tol or abs(v3.dot(k, p) - v3.dot(k, q)) > tol
    infinite = n_p <= tol or n_q <= tol
    if infinite:
        return (1.0, 0.0), least_squares, True
    # (p′ᵀq′)² + (kᵀ(p′ × q′))² = ‖p′‖² ‖q′‖² (Lagrange's identity): normalise without a sqrt.
    r = n_p * n_q
    return (v3.dot(pp, qp) / r, v3.dot(k, v3.cross(pp, qp)) / r), least_squares, False


@_inline
def _roots_about(cos_phi, sin_phi, cos_psi, sin_psi):
    """The roots φ − ψ and φ + ψ from the cosines and sines of φ and ψ (angle-sum formulas)."""
    root_a = _root(cos_phi * cos_psi + sin_phi * sin_psi, sin_phi * cos_psi - cos_phi * sin_psi)
    root_b = _root(cos_phi * cos_psi - sin_phi * sin_psi, sin_phi * cos_psi + cos_phi * sin_psi)
    return root_a, root_b


@_inline
def _cos_sin_equation(a, b, c, tol):
    """a cos θ + b sin θ = c. Returns (root_a, root_b, least_squares, infinite, margin).

    With ρ = hypot(a, b) and φ = atan2(b, a): θ = φ ∓ ψ, cos ψ = c / ρ and
    sin ψ = √((ρ − c)(ρ + c)) / ρ (no cancellation near the double root). ``margin`` = ρ − |c|
    is the distance from the double root (negative when there is no root); least squares when
    margin < −tol (then θ = φ or φ + π, the minimiser of |a cos θ + b sin θ − c|, in both roots),
    infinite when ρ ≤ tol (every θ gives the same residual |c|; θ = 0).
    """
    rho = v3.length2(a, b)
    margin = rho - abs(c)
    if rho <= tol:
        zero = (1.0, 0.0)
        return zero, zero, abs(c) > tol, True, margin
    cos_phi, sin_phi = a / rho, b / rho
    if margin < -tol:
        best = _root(cos_phi, sin_phi) if c > 0.0 else _root(-cos_phi, -sin_phi)
        return best, best, True, False, margin
    cos_psi = min(1.0, max(-1.0, c / rho))
    sin_psi = math.sqrt(max(margin, 0.0) * (rho + abs(c))) / rho
    root_a, root_b = _roots_about(cos_phi, sin_phi, cos_psi, sin_psi)
    return root_a, root_b, False, False, margin


@_inline
def sp4_kernel(h, p, k, d, tol):
    """hᵀ rot(k, θ) p = d. Returns (root_a, root_b, least_squares, infinite, margin).

    Expanding rot(k, θ) p = (kᵀp) k + cos θ p′ + sin θ (k × p) gives
    (hᵀp′) cos θ + hᵀ(k × p) sin θ = d − (kᵀp)(kᵀh).
    """
    pp = v3.reject(p, k)
    a = v3.dot(h, pp)
    b = v3.dot(h, v3.cross(k, p))
    c = d - v3.dot(k, p) * v3.dot(k, h)
    return _cos_sin_equation(a, b, c, tol)


@_inline
def sp3_kernel(p, q, k, delta, tol):
    """‖rot(k, θ) p − q‖ = δ. Returns (root_a, root_b, least_squares, infinite, margin).

    With p′, q′ the components perpendicular to k (lengths n_p, n_q), h = kᵀ(p − q) and φ the
    angle from p′ to q′ about k, the distance is √(n_p² + n_q² − 2 n_p n_q cos(θ − φ) + h²): it
    runs from d_min = √((n_p − n_q)² + h²) to d_max = √((n_p + n_q)² + h²). The roots are
    θ = φ ∓ ψ with the half-angle of ψ from products that do not cancel:
    sin²(ψ/2) = (δ − d_min)(δ + d_min) / (4 n_p n_q) and
    cos²(ψ/2) = (d_max − δ)(d_max + δ) / (4 n_p n_q).
    Exactness is decided on δ itself: ``margin`` = min(δ − d_min, d_max − δ) (a length, negative
    out of range); least squares when margin < −tol, and then the clamped half-angle gives the
    minimiser (θ = φ or φ + π) in both roots.

    Computed as ``sp3_solve(sp3_setup(p, q, k), delta, tol)``: a solver whose p, q, k are
    constants of the robot calls :func:`sp3_setup` once and :func:`sp3_solve` per pose.
    """
    return sp3_solve(sp3_setup(p, q, k), delta, tol)


@_inline
def sp3_setup(p, q, k):
    """The part of sp3 that depends on p, q, k only: (n_p, n_q, d_min, d_max, cos φ, sin φ)
    (see :func:`sp3_kernel`; cos φ, sin φ are NaN when p′ or q′ vanishes)."""
    pp = v3.reject(p, k)
    qp = v3.reject(q, k)
    n_p = v3.norm(pp)
    n_q = v3.norm(qp)
    height = v3.dot(k, v3.sub(p, q))
    rho = n_p * n_q
    return (
        n_p,
        n_q,
        v3.length2(n_p - n_q, height),
        v3.length2(n_p + n_q, height),
        v3.dot(pp, qp) / rho,
        v3.dot(k, v3.cross(pp, qp)) / rho,
    )


@_inline
def sp3_solve(setup, delta, tol):
    """sp3 for δ given :func:`sp3_setup`'s constants; returns as :func:`sp3_kernel` does."""
    n_p, n_q, d_min, d_max, cos_phi, sin_phi = setup
    margin = min(delta - d_min, d_max - delta)
    if n_p <= tol or n_q <= tol:  # the distance does not depend on θ
        zero = (1.0, 0.0)
        return zero, zero, abs(delta - d_min) > tol, True, margin
    sin_half2 = max(delta - d_min, 0.0) * (delta + d_min)
    cos_half2 = max(d_max - delta, 0.0) * (d_max + delta)
    norm_half = math.sqrt(sin_half2 + cos_half2)
    sin_half = math.sqrt(sin_half2) / norm_half
    cos_half = math.sqrt(cos_half2) / norm_half
    root_a, root_b = _roots_about(
        cos_phi,
        sin_phi,
        (cos_half - sin_half) * (cos_half + sin_half),
        2.0 * sin_half * cos_half,
    )
    return root_a, root_b, margin < -tol, False, margin


@_inline
def sp2_kernel(p, q, k1, k2, tol):
    """rot(k1, θ1) rot(k2, θ2) p = q.

    Returns ((root1_a, root2_a), (root1_b, root2_b), least_squares, infinite, margin).

    rot(k2, θ2) p = rot(k1, −θ1) q, and rot(k2, ·) keeps the k2-component, so φ = −θ1 solves the
    sp4 k2ᵀ rot(k1, φ) q̂ = k2ᵀ p̂ (unit vectors p̂, q̂: that makes the least-squares answer the true
    minimiser), then θ2 = sp1(p → rot(k1, φ) q about k2). ``infinite``: k1 ∥ k2, or q ∥ k1
    (θ1 free, chosen 0), or p ∥ k2 (θ2 free, chosen 0). ``margin`` is the sp4's (dimensionless).
    """
    n_p = v3.norm(p)
    n_q = v3.norm(q)
    size = max(n_p, n_q)
    if size <= tol:
        zero = (1.0, 0.0)
        return (zero, zero), (zero, zero), False, True, 0.0
    unit_tol = tol / size
    p_hat = v3.scale(1.0 / n_p, p) if n_p > tol else p
    q_hat = v3.scale(1.0 / n_q, q) if n_q > tol else q
    phi_a, phi_b, ls4, inf4, margin = sp4_kernel(k2, q_hat, k1, v3.dot(k2, p_hat), unit_tol)
    t2a, ls_a, inf_a = sp1_kernel(p, v3.rotate(k1, phi_a[0], phi_a[1], q), k2, tol)
    t2b, ls_b, inf_b = sp1_kernel(p, v3.rotate(k1, phi_b[0], phi_b[1], q), k2, tol)
    t1a = (phi_a[0], -phi_a[1])  # θ1 = −φ
    t1b = (phi_b[0], -phi_b[1])
    least_squares = ls4 or ls_a or ls_b or abs(n_p - n_q) > tol
    return (t1a, t2a), (t1b, t2b), least_squares, inf4 or inf_a or inf_b, margin


# --------------------------------------------------------------------------------------------
# Public API.
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SubproblemSolution:
    """The answer of a subproblem, batched over the broadcast shape ``...`` of its inputs.

    Attributes
    ----------
    theta : ndarray
        Angles in radians: (...,) for sp1; (..., 2) for sp3 and sp4 (the two roots);
        (..., 2, 2) for sp2, ``theta[..., i, :]`` = (θ1, θ2) of solution i; (..., 4, 3) for sp5
        and (..., 4, 2) for sp6, NaN-padded beyond ``count``.
    least_squares : ndarray of bool, (...)
        No exact solution exists; ``theta`` minimises the residual in the module table.
    infinite : ndarray of bool, (...)
        Infinitely many angles are equally good (a point on an axis, parallel axes);
        ``theta`` holds one of them with the free angle set to 0.
    count : ndarray of int, (...), or None
        sp5 and sp6 only (their number of solutions varies): how many rows of ``theta`` hold a
        solution; the rest are NaN. None for sp1..sp4, whose slots are always filled.
    """

    theta: NDArray[np.float64]
    least_squares: NDArray[np.bool_]
    infinite: NDArray[np.bool_]
    count: NDArray[np.intp] | None = None


def _prepare(
    vectors: dict[str, ArrayLike], units: tuple[str, ...], scalars: dict[str, ArrayLike]
) -> tuple[tuple[int, ...], list[NDArray[np.float64]]]:
    """Validate, broadcast and flatten the inputs to (n, 3) and (n,) arrays."""
    arrays = {}
    for name, value in vectors.items():
        if name in units:
            arrays[name] = as_unit_vectors(value, name)
        else:
            arrays[name] = as_float_array(value, name, (3,))
    for name, value in scalars.items():
        arrays[name] = as_float_array(value, name)[..., None]
    shape = broadcast_batch(arrays, dict.fromkeys(arrays, 1))
    flat = []
    for name, a in arrays.items():
        width = 1 if name in scalars else 3
        b = np.ascontiguousarray(np.broadcast_to(a, (*shape, width)).reshape(-1, width))
        flat.append(b[:, 0].copy() if width == 1 else b)
    return shape, flat


def _outputs(n: int, theta_tail: tuple[int, ...]) -> tuple[NDArray, NDArray, NDArray]:
    return np.empty((n, *theta_tail)), np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.bool_)


def _result(
    shape: tuple[int, ...], theta: NDArray, ls: NDArray, inf: NDArray
) -> SubproblemSolution:
    return SubproblemSolution(
        theta.reshape(shape + theta.shape[1:]), ls.reshape(shape), inf.reshape(shape)
    )


def sp1(p: ArrayLike, q: ArrayLike, k: ArrayLike) -> SubproblemSolution:
    """Subproblem 1: solve rot(k, θ) p = q for θ (one root).

    Parameters
    ----------
    p, q : array_like, (..., 3)
        Vectors from a point on the axis to the point before and after the rotation.
    k : array_like, (..., 3)
        Unit axis direction.

    Returns
    -------
    SubproblemSolution
        ``theta`` (...,). Least squares when ‖p′‖ ≠ ‖q′‖ or kᵀp ≠ kᵀq (p′, q′ the components
        perpendicular to k): θ then minimises ‖rot(k, θ) p − q‖. Infinite when p or q is on the
        axis.
    """
    shape, (p_, q_, k_) = _prepare({"p": p, "q": q, "k": k}, ("k",), {})
    theta, ls, inf = _outputs(p_.shape[0], ())
    _sp1_many(p_, q_, k_, SOLVE_RTOL, theta, ls, inf)
    return _result(shape, theta, ls, inf)


def sp2(p: ArrayLike, q: ArrayLike, k1: ArrayLike, k2: ArrayLike) -> SubproblemSolution:
    """Subproblem 2: solve rot(k1, θ1) rot(k2, θ2) p = q for (θ1, θ2) (two solutions).

    Parameters
    ----------
    p, q : array_like, (..., 3)
        Vectors from the axes' common point to the point before and after the two rotations.
    k1, k2 : array_like, (..., 3)
        Unit directions of the two intersecting axes (first applied: k2).

    Returns
    -------
    SubproblemSolution
        ``theta`` (..., 2, 2): ``theta[..., i] = (θ1, θ2)`` of solution i. Least squares when the
        two circles do not meet (or ‖p‖ ≠ ‖q‖): the pair then minimises
        ‖rot(k2, θ2) p̂ − rot(k1, −θ1) q̂‖ for the unit vectors p̂, q̂, repeated in both slots.
        Infinite when k1 ∥ k2, or q ∥ k1 (θ1 free), or p ∥ k2 (θ2 free).
    """
    shape, (p_, q_, k1_, k2_) = _prepare({"p": p, "q": q, "k1": k1, "k2": k2}, ("k1", "k2"), {})
    theta, ls, inf = _outputs(p_.shape[0], (2, 2))
    _sp2_many(p_, q_, k1_, k2_, SOLVE_RTOL, theta, ls, inf)
    return _result(shape, theta, ls, inf)


def sp3(p: ArrayLike, q: ArrayLike, k: ArrayLike, delta: ArrayLike) -> SubproblemSolution:
    """Subproblem 3: solve ‖rot(k, θ) p − q‖ = δ for θ (two roots).

    Parameters
    ----------
    p, q : array_like, (..., 3)
        Vectors from a point on the axis to the rotating point and to the fixed point.
    k : array_like, (..., 3)
        Unit axis direction.
    delta : array_like, (...)
        The required distance, δ ≥ 0.

    Returns
    -------
    SubproblemSolution
        ``theta`` (..., 2). Least squares when δ is out of the reachable range: θ then minimises
        |‖rot(k, θ) p − q‖ − δ| (repeated in both slots). Infinite when p or q is on the axis.
    """
    shape, (p_, q_, k_, d_) = _prepare({"p": p, "q": q, "k": k}, ("k",), {"delta": delta})
    if np.any(d_ < 0.0):
        raise ValueError("delta must be >= 0 (it is a distance)")
    theta, ls, inf = _outputs(p_.shape[0], (2,))
    _sp3_many(p_, q_, k_, d_, SOLVE_RTOL, theta, ls, inf)
    return _result(shape, theta, ls, inf)


def sp4(h: ArrayLike, p: ArrayLike, k: ArrayLike, d: ArrayLike) -> SubproblemSolution:
    """Subproblem 4: solve hᵀ rot(k, θ) p = d for θ (two roots).

    Parameters
    ----------
    h, p : array_like, (..., 3)
        The fixed direction (any length) and the rotating vector.
    k : array_like, (..., 3)
        Unit axis direction.
    d : array_like, (...)
        The required value of hᵀ rot(k, θ) p.

    Returns
    -------
    SubproblemSolution
        ``theta`` (..., 2). Least squares when |d| is out of reach: θ then minimises
        |hᵀ rot(k, θ) p − d| (repeated). Infinite when hᵀ rot(k, θ) p does not depend on θ.
    """
    shape, (h_, p_, k_, d_) = _prepare({"h": h, "p": p, "k": k}, ("k",), {"d": d})
    theta, ls, inf = _outputs(p_.shape[0], (2,))
    _sp4_many(h_, p_, k_, d_, SOLVE_RTOL, theta, ls, inf)
    return _result(shape, theta, ls, inf)


# ============================================================================================
# sp5 and sp6: two angles from two equations linear in their cosines and sines (a quartic)
# ============================================================================================
#
# The kernels are C (``src/screwik/_core/sp56.h``, with the quartic's roots of ``_core/poly.h``):
# the batched sp5 and sp6 below call them, as the closed-form families' C kernels do.
#
# Both reduce to one core (``circles_kernel`` of sp56.h): find unit u = (cos θ1, sin θ1) and
# w = (cos θ2, sin θ2) with U u + W w = e, U and W 2×2 (row-major 4-tuples), e a 2-vector. The
# four numbers (u, w) lie on a 2-plane's worth of solutions of two linear equations, cut by two
# circles: up to four points (Elias and Wen, "IK-Geo", 2022, SP6). Derivation used here:
#
# * Eliminate the block with the larger smallest singular value (its inverse amplifies errors
#   least; a block can be small without being ill-conditioned, as U is with the wrist centre
#   near axis 1 in sp5), say W: w = adj(W)(e − U u) / det W, so ‖w‖ = 1 reads
#   f(θ1) = ‖g − M u‖² − det(W)² = 0 with g = adj(W) e, M = adj(W) U: a trigonometric polynomial
#   of degree 2, i.e. a0 + a1 cos θ + b1 sin θ + a2 cos 2θ + b2 sin 2θ.
# * θ = φ0 + 2 atan t turns it into a quartic in t whose leading coefficient is f(φ0 + π). φ0 + π
#   is the largest |f| of eight equispaced samples, so the leading coefficient is at least the
#   root mean square of f (discrete Parseval, exact for degree 2 < 8/2): the quartic never
#   degenerates and its roots stay bounded. Every real root by :mod:`screwik._poly`.
# * A block with σ_min ≤ tol (an angle drops out of one combination of the equations: axes that
#   meet or are parallel, the UR's meeting wrist axes) is solved without the quartic: the
#   combination nᵀ(·) with n ⟂ the block's range gives the other angle by a cos-sin equation, then
#   the remaining combination gives this one (two roots each).
# * Every candidate is polished by damped Newton on U u + W w = e itself and kept only if its
#   residual is at most tol: near a double root that is what makes it exact.
# * No exact solution: the least-squares minimiser of ‖U u + W w − e‖ on the torus, from a grid of
#   starts and Levenberg–Marquardt.


def _counted_result(
    shape: tuple[int, ...], theta: NDArray, count: NDArray, ls: NDArray, inf: NDArray
) -> SubproblemSolution:
    return SubproblemSolution(
        theta.reshape(shape + theta.shape[1:]),
        ls.reshape(shape),
        inf.reshape(shape),
        count.reshape(shape),
    )


def sp6(h: ArrayLike, k: ArrayLike, p: ArrayLike, d: ArrayLike) -> SubproblemSolution:
    """Subproblem 6: solve two equations in two angles (up to four solutions, a quartic).

    h₁ᵀ rot(k₁, θ1) p₁ + h₂ᵀ rot(k₂, θ2) p₂ = d₁ and h₃ᵀ rot(k₃, θ1) p₃ + h₄ᵀ rot(k₄, θ2) p₄ = d₂.

    Parameters
    ----------
    h, p : array_like, (..., 4, 3)
        Row i holds h_{i+1} (a fixed direction, any length) and p_{i+1} (the rotating vector).
    k : array_like, (..., 4, 3)
        Unit axes: rows 1 and 3 turn by θ1, rows 2 and 4 by θ2.
    d : array_like, (..., 2)
        The right-hand sides d₁, d₂.

    Returns
    -------
    SubproblemSolution
        ``theta`` (..., 4, 2): ``theta[..., i, :]`` = (θ1, θ2) of solution i, sorted by θ1 then
        θ2 (equal θ1 to round-off may come in either order), NaN beyond ``count`` (...); a
        touching double solution appears twice. Least squares
        when no pair solves both equations: ``count`` 1 and the pair minimising
        ‖(residual₁, residual₂)‖, found by Levenberg–Marquardt from the best of a grid of
        starts. Infinite when an angle drops out of both equations (set to 0), or a whole
        circle of pairs solves them (one returned).
    """
    h_ = as_float_array(h, "h", (4, 3))
    k_ = as_unit_vectors(as_float_array(k, "k", (4, 3)), "k")
    p_ = as_float_array(p, "p", (4, 3))
    d_ = as_float_array(d, "d", (2,))
    shape = broadcast_batch({"h": h_, "k": k_, "p": p_, "d": d_}, {"h": 2, "k": 2, "p": 2, "d": 1})
    flat = [
        np.ascontiguousarray(np.broadcast_to(a, (*shape, *a.shape[-2:])).reshape(-1, 4, 3))
        for a in (h_, k_, p_)
    ]
    d_flat = np.ascontiguousarray(np.broadcast_to(d_, (*shape, 2)).reshape(-1, 2))
    n = d_flat.shape[0]
    theta = np.empty((n, 4, 2))
    count = np.empty(n, dtype=np.intp)
    ls, inf = np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.bool_)
    _sp6_many(flat[0], flat[1], flat[2], d_flat, SOLVE_RTOL, theta, count, ls, inf)
    return _counted_result(shape, theta, count, ls, inf)


def sp5(
    p0: ArrayLike,
    p1: ArrayLike,
    p2: ArrayLike,
    p3: ArrayLike,
    k1: ArrayLike,
    k2: ArrayLike,
    k3: ArrayLike,
) -> SubproblemSolution:
    """Subproblem 5: solve p0 + rot(k1, θ1) p1 = rot(k2, θ2)(p2 + rot(k3, θ3) p3) (three angles,
    up to four solutions, a quartic).

    Parameters
    ----------
    p0 : array_like, (..., 3)
        From the point on axis k2 to the point on axis k1.
    p1 : array_like, (..., 3)
        From the point on axis k1 to the point it turns.
    p2 : array_like, (..., 3)
        From the point on axis k2 to the point on axis k3.
    p3 : array_like, (..., 3)
        From the point on axis k3 to the point it turns.
    k1, k2, k3 : array_like, (..., 3)
        Unit axis directions.

    Returns
    -------
    SubproblemSolution
        ``theta`` (..., 4, 3): ``theta[..., i, :]`` = (θ1, θ2, θ3) of solution i, sorted by θ1
        then θ3, NaN beyond ``count`` (...); a touching double solution appears twice. Least
        squares when the two sides never meet: ``count`` 1 and the triple minimising
        ‖p0 + rot(k1, θ1) p1 − rot(k2, θ2)(p2 + rot(k3, θ3) p3)‖. Infinite when p1 is on axis
        k1 (θ1 = 0), p3 on axis k3 (θ3 = 0), or a solution's point on axis k2 (θ2 = 0).
    """
    shape, (a, b, c, q, k1_, k2_, k3_) = _prepare(
        {"p0": p0, "p1": p1, "p2": p2, "p3": p3, "k1": k1, "k2": k2, "k3": k3},
        ("k1", "k2", "k3"),
        {},
    )
    n = a.shape[0]
    theta = np.empty((n, 4, 3))
    count = np.empty(n, dtype=np.intp)
    ls, inf = np.empty(n, dtype=np.bool_), np.empty(n, dtype=np.bool_)
    _sp5_many(a, b, c, q, k1_, k2_, k3_, SOLVE_RTOL, theta, count, ls, inf)
    return _counted_result(shape, theta, count, ls, inf)
