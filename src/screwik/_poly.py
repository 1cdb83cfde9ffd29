"""Every real root of a polynomial of degree ≤ 4, in compiled kernels (the quartics of SP5, SP6).

The method is isolation by the derivative, which finds *every* real root and stays accurate near
double roots, where closed forms (Ferrari) and companion-matrix eigenvalues lose them:

1. The real critical points of p — the simple real roots of p′, found by the same method one
   degree lower, down to the closed-form quadratic — cut the real line into intervals on which
   p is monotone. An interval whose ends have strictly opposite signs holds exactly one root.
2. That root is found by safeguarded Newton iteration: Newton steps kept inside the shrinking
   bracket, bisection when a step leaves it or fails to halve it (the "rtsafe" rule of Press et
   al., *Numerical Recipes*, §9.4), to the last bit: the polishing on the polynomial is part of
   the search. Bisection is geometric when the bracket spans orders of magnitude (and splits at
   0 first), so a root of 1e-80 costs a few steps; next to an extremum x the search starts at
   x ± √(2|p(x)/p″(x)|), the root of the quadratic model, which is exact to second order for
   the near-double roots a tangency makes.
3. A local extremum x where p comes within ``touch_rtol`` × its evaluation scale Σ|a_i||x|^i of
   zero *without crossing it* (a minimum above zero, a maximum below) is a double root moved off
   the axis by round-off: it is reported twice. An extremum exactly at zero is a double root too.
   Two real roots that are distinct in float64 are always found separately (they are a sign
   change), however close.

Large roots need no bound: for |x| > 1 the polynomial is evaluated through its reversal
y^n p(1/y) at y = 1/x, so no power of a large x is ever formed. A zero leading coefficient lowers
the degree; a tiny one gives a large root, found to full relative precision, never an overflow.
Coefficients are scaled by the power of two nearest their largest magnitude first (exactly:
no root moves). The quadratic's closed form (with the cancellation-free pair q/a, c/q) is
followed by one Newton step.

A triple root is reported once (p′ touches zero there, so it is no extremum); the zero polynomial
has no isolated roots and gives none.

A quartic is first tried by a fast path, four times cheaper (0.19 µs against 0.8 µs for four
real roots, Intel Xeon): Ferrari's factorisation into two quadratics (through the resolvent
cubic's largest root), each real root polished by Newton on p to the last bit. Its answer is
kept only under a certificate (``poly_quartic_fast`` of poly.h): four roots when p changes sign
at the midpoints between them; two when p changes sign between them and the cofactor of their
quadratic is positive definite beyond its error bound. Anything else — no real root, a near-
double root, a tiny root beside a large one that Ferrari's shift cancels, a failed polish — is
left to the isolation, which decides. So the fast path never changes how many roots are found,
only the last bits of a root, within its condition number.

The kernel is C, ``src/screwik/_core/poly.h`` (sp5 and sp6 of ``_core/sp56.h`` call it);
:func:`real_roots`, the batched NumPy face with coefficients highest degree first as
:func:`numpy.roots` takes them, calls it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _onepose
from ._validation import as_float_array
from .tolerances import ROOT_TOUCH_RTOL

__all__ = ["MAX_DEGREE", "PolynomialRoots", "real_roots"]

MAX_DEGREE = 4

# --------------------------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------------------------


#: The paths of the C kernel (poly.h: POLY_PATH_*): both algorithms (the fast path, then the
#: isolation when it does not certify), the fast path alone (count −1 where it does not certify),
#: the isolation alone. The last two are for the tests, which compare the two algorithms.
KERNEL_PATH, FAST_PATH, ISOLATION_PATH = 0, 1, 2


def _roots_by_path(
    coefficients: NDArray[np.float64], touch: float, path: int
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """The C kernel on coefficients (n, 5), highest degree first: (roots (n, 4), count (n,))."""
    a = np.ascontiguousarray(coefficients, dtype=np.float64)
    roots = np.empty((a.shape[0], MAX_DEGREE))
    count = np.empty(a.shape[0], dtype=np.intp)
    _onepose.real_roots(a, touch, roots, count, path)
    return roots, count


@dataclass(frozen=True)
class PolynomialRoots:
    """The real roots of a batch of polynomials.

    Attributes
    ----------
    roots : ndarray, (..., 4)
        The real roots of each polynomial in increasing order, NaN-padded; a touching double
        root (see :mod:`screwik._poly`) appears twice, a triple root once.
    count : ndarray of int, (...)
        How many entries of ``roots`` are roots.
    """

    roots: NDArray[np.float64]
    count: NDArray[np.intp]


def real_roots(coefficients: ArrayLike, touch_rtol: float = ROOT_TOUCH_RTOL) -> PolynomialRoots:
    """Every real root of polynomials of degree ≤ 4.

    Parameters
    ----------
    coefficients : array_like, (..., m), 1 ≤ m ≤ 5
        Coefficients, highest degree first (as :func:`numpy.roots`): ``[a4, a3, a2, a1, a0]``
        is a4 x⁴ + a3 x³ + a2 x² + a1 x + a0; fewer than five are the lower degrees.
    touch_rtol : float, optional
        A local extremum within this fraction of the evaluation scale Σ|a_i||x|^i of zero, on
        the side that does not cross it, is a double root (reported twice);
        :data:`~screwik.tolerances.ROOT_TOUCH_RTOL` by default, 0 for crossings only.

    Returns
    -------
    PolynomialRoots
        ``roots`` (..., 4) sorted and NaN-padded, ``count`` (...).

    Raises
    ------
    ValueError
        For more than five coefficients, NaN, infinity or magnitudes beyond
        :data:`screwik.tolerances.MAX_MAGNITUDE`, or a negative ``touch_rtol``.
    """
    arr = as_float_array(coefficients, "coefficients", ())
    if arr.ndim == 0 or not 1 <= arr.shape[-1] <= MAX_DEGREE + 1:
        raise ValueError(
            f"coefficients must have shape (..., m) with 1 <= m <= {MAX_DEGREE + 1}, "
            f"got {arr.shape}"
        )
    if not (math.isfinite(touch_rtol) and touch_rtol >= 0.0):
        raise ValueError(f"touch_rtol must be a finite number >= 0, got {touch_rtol!r}")
    batch = arr.shape[:-1]
    flat = np.zeros((int(np.prod(batch, dtype=np.intp)), MAX_DEGREE + 1))
    flat[:, MAX_DEGREE + 1 - arr.shape[-1] :] = arr.reshape(-1, arr.shape[-1])
    roots, count = _roots_by_path(flat, float(touch_rtol), KERNEL_PATH)
    return PolynomialRoots(roots.reshape(*batch, MAX_DEGREE), count.reshape(batch))
