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
kept only under a certificate (:func:`_quartic_fast`): four roots when p changes sign at the
midpoints between them; two when p changes sign between them and the cofactor of their
quadratic is positive definite beyond its error bound. Anything else — no real root, a near-
double root, a tiny root beside a large one that Ferrari's shift cancels, a failed polish — is
left to the isolation, which decides. So the fast path never changes how many roots are found,
only the last bits of a root, within its condition number.

:func:`real_roots_kernel` is the numba entry the numba subproblems still call; the C kernel is
``src/screwik/_core/poly.h`` (the same algorithm), and :func:`real_roots`, the batched NumPy face
with coefficients highest degree first as :func:`numpy.roots` takes them, calls it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from . import _onepose
from . import _vec3 as v3
from ._validation import as_float_array
from .tolerances import ROOT_TOUCH_RTOL

__all__ = ["MAX_DEGREE", "PolynomialRoots", "real_roots", "real_roots_kernel"]

MAX_DEGREE = 4

_jit = njit(cache=True, nogil=True, error_model="numpy")
_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")

_EPS = float(np.finfo(np.float64).eps)
_NAN = math.nan
# Safeguarded Newton halves the bracket at least every other step: 2 × 64 bisections of a
# bracket within [-1, 1] reach the spacing of float64 anywhere in it.
_MAX_STEPS = 128
# The quartic's fast path: Newton steps allowed to polish a root of the factorisation, and how
# far (× the touch tolerance) p must stay from zero where its certificate evaluates it.
_POLISH_STEPS = 6
_FAST_MARGIN = 1e3
# Horner's rule evaluates a quartic to within 8 ε of its scale: a sign beyond 32 ε is certain.
_SIGN_MARGIN = 32.0 * _EPS


# --------------------------------------------------------------------------------------------
# Evaluation. A polynomial is a 5-tuple of coefficients, lowest degree first (c[i] multiplies
# x^i), with its degree n (c[n] != 0, c[i] = 0 above n).
# --------------------------------------------------------------------------------------------


@_jit
def _degree(c):
    n = 4
    while n > 0 and c[n] == 0.0:
        n -= 1
    return n


@_jit
def _value_and_slope(c, n, x):
    """p(x) and p′(x) by Horner's rule (for |x| ≤ 1)."""
    v = c[n]
    d = 0.0
    for i in range(n - 1, -1, -1):
        d = d * x + v
        v = v * x + c[i]
    return v, d


@_jit
def _reversal(c, n):
    """The coefficients (lowest first) of y^n p(1/y): c[n], c[n − 1], ..., c[0], then zeros."""
    return (
        c[n],
        c[n - 1] if n >= 1 else 0.0,
        c[n - 2] if n >= 2 else 0.0,
        c[n - 3] if n >= 3 else 0.0,
        c[n - 4] if n >= 4 else 0.0,
    )


@_jit
def _scaled_value(c, n, x):
    """(p(x), Σ|c_i||x|^i), both divided by max(1, |x|)^n: no overflow for any x."""
    if abs(x) <= 1.0:
        ax = abs(x)
        v = c[n]
        s = abs(c[n])
        for i in range(n - 1, -1, -1):
            v = v * x + c[i]
            s = s * ax + abs(c[i])
        return v, s
    y = 1.0 / x
    ay = abs(y)
    v = c[0]
    s = abs(c[0])
    for i in range(1, n + 1):  # y^n p(1/y) = c0 y^n + c1 y^(n-1) + ... + cn
        v = v * y + c[i]
        s = s * ay + abs(c[i])
    if x < 0.0 and n % 2 == 1:  # p(x) / |x|^n = sign(x)^n · y^n p(1/y)
        v = -v
    return v, s


@_jit
def _sign(v):
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else 0.0)


# --------------------------------------------------------------------------------------------
# One root in a bracket
# --------------------------------------------------------------------------------------------


@_jit
def _split(lo, hi):
    """Where to bisect [lo, hi]: at 0 if it is inside, geometrically if the ends differ by more
    than a factor 4 (a root of 1e-80 is then found in a few steps, not hundreds), else at the
    midpoint."""
    if lo < 0.0 < hi:
        return 0.0
    if lo > 0.0 and hi > 4.0 * lo:
        return math.sqrt(lo) * math.sqrt(hi)
    if hi < 0.0 and lo < 4.0 * hi:
        return -(math.sqrt(-lo) * math.sqrt(-hi))
    return 0.5 * (lo + hi)


@_jit
def _rtsafe(c, n, a, b, start):
    """The root in [a, b] ⊂ [−1, 1] of p, whose values at a and b have strictly opposite signs
    (and which has one root there): safeguarded Newton to full precision, from ``start`` when
    it lies in the bracket (else from the regula falsi point)."""
    fa = _value_and_slope(c, n, a)[0]
    fb = _value_and_slope(c, n, b)[0]
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa < 0.0) == (fb < 0.0):
        # No sign change after all: the root is at an end, where the caller's evaluation (on p,
        # or on its reversal across the cut at ±1) rounded the other way.
        return a if abs(fa) <= abs(fb) else b
    neg, pos = (a, b) if fa < 0.0 else (b, a)
    lo_b, hi_b = min(a, b), max(a, b)
    falsi = min(max(a - fa * (b - a) / (fb - fa), lo_b), hi_b)
    x = start if lo_b < start < hi_b else falsi
    step_old = hi_b - lo_b
    step = step_old
    for _ in range(_MAX_STEPS):
        f, df = _value_and_slope(c, n, x)
        if f == 0.0:
            return x
        if f < 0.0:
            neg = x
        else:
            pos = x
        lo = min(neg, pos)
        hi = max(neg, pos)
        if hi - lo <= 2.0 * _EPS * max(abs(lo), abs(hi)):
            return x
        x_new = _split(lo, hi)
        if df != 0.0 and abs(2.0 * f) <= abs(step_old * df):
            newton = f / df
            if abs(newton) <= 2.0 * _EPS * abs(x):  # converged (from one side, typically)
                return x - newton
            candidate = x - newton
            if lo < candidate < hi:
                x_new = candidate
        step_old = step
        step = abs(x_new - x)
        if step <= 2.0 * _EPS * abs(x_new):
            return x_new
        x = x_new
    return x


@_jit
def _bracket_root(c, n, lo, hi, sign_lo, start):
    """The root of p in (lo, hi), lo < hi (±inf allowed), p monotone there, with the sign
    ``sign_lo`` at lo (as a limit at −inf) and the opposite sign at hi; ``start`` a first guess
    (NaN for none).

    The bracket is first cut at ±1, so that the root is found on p in [−1, 1] or on the
    reversal y^n p(1/y) in y = 1/x ∈ [−1, 1].
    """
    for cut in (-1.0, 1.0):
        if lo < cut < hi:
            v = _scaled_value(c, n, cut)[0]
            if v == 0.0:
                return cut
            if _sign(v) == sign_lo:
                lo = cut
            else:
                hi = cut
    if lo >= -1.0 and hi <= 1.0:
        return _rtsafe(c, n, lo, hi, start)
    r = _reversal(c, n)
    y_a = 0.0 if math.isinf(hi) else 1.0 / hi  # x in [1, inf] or [-inf, -1] -> y in [-1, 1]
    y_b = 0.0 if math.isinf(lo) else 1.0 / lo
    y = _rtsafe(r, n, min(y_a, y_b), max(y_a, y_b), 1.0 / start)
    return 1.0 / y


@_jit
def _beside(c, n, x, v, toward):
    """A first guess for a root next to the extremum x (p(x) = v), on the side of ``toward``:
    x ± √(2|v / p″(x)|), the root of the quadratic model (exact to second order for the
    near-double roots the subproblems meet). NaN when |x| is too large to expand about."""
    if abs(x) > 1e60:
        return _NAN
    # p″(x) by Horner, as p(x) v was: both unscaled when |x| <= 1, else both / |x|^n.
    d2 = 0.0
    for i in range(n, 1, -1):
        d2 = d2 * x + i * (i - 1) * c[i]
    if abs(x) > 1.0:
        d2 /= abs(x) ** n
    if d2 == 0.0:
        return _NAN
    delta = math.sqrt(2.0 * abs(v / d2))
    return x + delta if toward > x else x - delta


# --------------------------------------------------------------------------------------------
# All roots, by degree
# --------------------------------------------------------------------------------------------


@_jit
def _isolate(c, n, extrema, m, touch):
    """Every real root of p (degree n ≥ 2, c[n] != 0) given its m local extrema in increasing
    order (the simple real roots of p′).

    Returns (count, roots, n_simple, simple): ``roots`` sorted, with touching double roots twice;
    ``simple`` the sign-change roots only (what the next degree up takes as its extrema).
    """
    nan4 = (_NAN, _NAN, _NAN, _NAN)
    roots = nan4
    simple = nan4
    count = 0
    n_simple = 0
    lead = 1.0 if c[n] > 0.0 else -1.0
    prev_x = -math.inf
    prev_v = lead
    prev_s = lead if n % 2 == 0 else -lead  # the sign of p at −inf
    for j in range(m + 1):
        if j < m:
            x = extrema[j]
            v, scale = _scaled_value(c, n, x)
            s = _sign(v)
        else:
            x = math.inf
            v, scale = lead, 1.0
            s = lead
        if prev_s * s < 0.0 and count < 4:
            # Start beside the extremum nearer to zero: near-double roots hug it.
            if j < m and (j == 0 or abs(v) < abs(prev_v)):
                start = _beside(c, n, x, v, prev_x)
            elif j > 0:
                start = _beside(c, n, prev_x, prev_v, x)
            else:
                start = _NAN
            root = _bracket_root(c, n, prev_x, x, prev_s, start)
            roots = v3.put4(roots, count, root)
            simple = v3.put4(simple, n_simple, root)
            count += 1
            n_simple += 1
        if j < m:
            # p′ has the sign of c[n] beyond the last extremum, so that one is a minimum when
            # c[n] > 0; minima and maxima alternate.
            is_min = ((m - 1 - j) % 2 == 0) == (lead > 0.0)
            crossing = v < 0.0 if is_min else v > 0.0
            if (v == 0.0 or (not crossing and abs(v) <= touch * scale)) and count <= 2:
                roots = v3.put4(v3.put4(roots, count, x), count + 1, x)
                count += 2
        prev_x = x
        prev_v = v
        prev_s = s
    return count, roots, n_simple, simple


@_jit
def _newton_step(c, x):
    """One Newton step on the quadratic c from x (the closed form's discriminant rounds); on the
    reversal c0 y² + c1 y + c2 in y = 1/x when |x| > 1."""
    if abs(x) <= 1.0:
        v = (c[2] * x + c[1]) * x + c[0]
        d = 2.0 * c[2] * x + c[1]
        return x - v / d if d != 0.0 else x
    y = 1.0 / x
    v = (c[0] * y + c[1]) * y + c[2]
    d = 2.0 * c[0] * y + c[1]
    y_new = y - v / d if d != 0.0 else y
    return 1.0 / y_new if y_new != 0.0 else x


@_jit
def _quadratic(c, touch):
    """Roots of c[2] x² + c[1] x + c[0] (c[2] != 0): (count, roots, n_simple, simple)."""
    nan4 = (_NAN, _NAN, _NAN, _NAN)
    c0, c1, c2 = c[0], c[1], c[2]
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc > 0.0:
        q = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
        r1 = _newton_step(c, q / c2)
        r2 = _newton_step(c, c0 / q)
        pair = (min(r1, r2), max(r1, r2), _NAN, _NAN)
        return 2, pair, 2, pair
    x = -c1 / (2.0 * c2)
    v, scale = _scaled_value(c, 2, x)
    if disc == 0.0 or abs(v) <= touch * scale:
        return 2, (x, x, _NAN, _NAN), 0, nan4
    return 0, nan4, 0, nan4


@_jit
def _all_roots(c, n, touch):
    """(count, roots, n_simple, simple) of the polynomial c of degree n (c[n] != 0)."""
    nan4 = (_NAN, _NAN, _NAN, _NAN)
    if n == 0:
        return 0, nan4, 0, nan4
    if n == 1:
        r = (-c[0] / c[1], _NAN, _NAN, _NAN)
        return 1, r, 1, r
    if n == 2:
        return _quadratic(c, touch)
    slope3 = (c[1], 2.0 * c[2], 3.0 * c[3], 0.0, 0.0)
    if n == 3:
        _, _, m, extrema = _quadratic(slope3, 0.0)
        return _isolate(c, 3, extrema, m, touch)
    slope4 = (c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4], 0.0)
    curvature = (slope4[1], 2.0 * slope4[2], 3.0 * slope4[3], 0.0, 0.0)
    _, _, m2, extrema2 = _quadratic(curvature, 0.0)
    _, _, m, extrema = _isolate(slope4, 3, extrema2, m2, 0.0)
    return _isolate(c, 4, extrema, m, touch)


# --------------------------------------------------------------------------------------------
# The quartic's fast path: Ferrari's factorisation, Newton polishing, a certificate
# --------------------------------------------------------------------------------------------


@_jit
def _resolvent_root(A, B, C):
    """The largest real root of m³ + A m² + B m + C (Cardano or Viète), polished by Newton."""
    shift = A / 3.0
    P = B - A * shift
    Q = (2.0 * shift * shift - B) * shift + C
    disc = 0.25 * Q * Q + P * P * P / 27.0
    if disc > 0.0:  # one real root: u³ = −Q/2 ∓ √disc, the sign that avoids cancellation
        u = np.cbrt(-0.5 * Q - math.copysign(math.sqrt(disc), Q))
        w = u - P / (3.0 * u) if u != 0.0 else 0.0
    elif P < 0.0:  # three real roots: the largest of Viète's
        r = math.sqrt(-P / 3.0)
        w = 2.0 * r * math.cos(math.acos(min(max(-0.5 * Q / (r * r * r), -1.0), 1.0)) / 3.0)
    else:
        w = 0.0
    m = w - shift
    for _ in range(2):
        f = ((m + A) * m + B) * m + C
        d = (3.0 * m + 2.0 * A) * m + B
        if d == 0.0:
            break
        m -= f / d
    return m


@_jit
def _polish(c, x):
    """Newton's method on the quartic c from x (on its reversal in y = 1/x when |x| > 1), to the
    last bit. Returns (root, bound): |root − the nearest root of c| ≤ bound to first order,
    (|p| + 16 ε Σ|c_i||x|^i) / |p′| at the root; bound is infinite when Newton did not settle."""
    reverse = abs(x) > 1.0
    poly = _reversal(c, 4) if reverse else c
    z = 1.0 / x if reverse else x
    for _ in range(_POLISH_STEPS):
        f, d = _value_and_slope(poly, 4, z)
        if d == 0.0:
            return x, math.inf
        step = f / d
        z -= step
        if abs(step) <= 4.0 * _EPS * abs(z):
            v, scale = _scaled_value(poly, 4, z)
            bound = (abs(v) + 16.0 * _EPS * scale) / abs(d)
            if not reverse:
                return z, bound
            if z == 0.0 or bound >= 0.5 * abs(z):
                return x, math.inf
            return 1.0 / z, bound / (z * z - bound * abs(z))
    return x, math.inf


@_jit
def _clear_sign(c, x, want, margin):
    """Whether p(x) has the sign ``want`` by more than ``margin`` × its evaluation scale."""
    v, scale = _scaled_value(c, 4, x)
    return v * want > margin * scale


@_jit
def _pair_is_complex(a, b, r1, e1, r2, e2):
    """Whether x⁴ + a x³ + b x² + ... = (x − r1*)(x − r2*) q(x), with r_i* the roots within e_i
    of r_i, has a cofactor q that is positive definite beyond its error bound: then r1*, r2*
    are all the real roots. q = x² + u x + v, u = a + s, v = b + s u − t (s, t the sum and
    product of the roots); its minimum v − u²/4 must exceed 16 times its error bound, from the
    roots' bounds and the rounding of each operation. Returns (certified, −u/2: q's centre)."""
    s = r1 + r2
    t = r1 * r2
    ds = e1 + e2 + _EPS * abs(s)
    dt = abs(r2) * e1 + abs(r1) * e2 + e1 * e2 + _EPS * abs(t)
    u = a + s
    du = ds + 2.0 * _EPS * (abs(a) + abs(s))
    su = s * u
    v = b + su - t
    dv = abs(s) * du + abs(u) * ds + dt + 3.0 * _EPS * (abs(b) + abs(su) + abs(t))
    low = v - 0.25 * u * u
    d_low = dv + 0.5 * abs(u) * du + 2.0 * _EPS * (abs(v) + 0.25 * u * u)
    return low > 16.0 * d_low, -0.5 * u


@_jit
def _quartic_fast(c, touch):
    """The real roots of the quartic c (c[4] != 0) by Ferrari's factorisation into two
    quadratics, each real root polished by Newton on c, when a certificate holds.

    Returns (certified, count, roots). Certificates, with signs checked by more than 32 ε of
    the evaluation scale (beyond Horner's rounding):

    * four roots: p changes sign at the three midpoints between the sorted roots, so there is
      one root between consecutive midpoints;
    * two roots: p changes sign between them, the cofactor of their quadratic is positive
      definite beyond its error bound (:func:`_pair_is_complex`), and p at the cofactor's
      centre is farther than ``_FAST_MARGIN`` × touch of its scale from zero, where the
      isolation would report a touching double root.

    No root (two complex pairs), a near-double root, a failed polish or a biquadratic's
    degenerate resolvent is not certified and left to the isolation, which then decides.
    """
    nan4 = (_NAN, _NAN, _NAN, _NAN)
    lead = c[4]
    a, b, cc, d = c[3] / lead, c[2] / lead, c[1] / lead, c[0] / lead
    # Depressed: x = y − a/4, y⁴ + p y² + q y + r.
    s = 0.25 * a
    p = b - 6.0 * s * s
    q = cc - 2.0 * b * s + 8.0 * s * s * s
    r = d - cc * s + b * s * s - 3.0 * s * s * s * s
    # (y² + p/2 + m)² − 2m (y − q/(4m))² for the resolvent's largest root m > 0.
    m = _resolvent_root(p, 0.25 * p * p - r, -0.125 * q * q)
    if not m > 0.0:
        return False, 0, nan4
    root2m = math.sqrt(2.0 * m)
    half = 0.5 * p + m
    offset = q / (2.0 * root2m)
    count = 0
    roots = nan4
    bounds = nan4
    for sigma in (1.0, -1.0):  # y² + σ√(2m) y + p/2 + m − σ q/(2√(2m))
        bq = sigma * root2m
        cq = half - sigma * offset
        disc = bq * bq - 4.0 * cq
        if disc >= 0.0:
            big = -0.5 * (bq + math.copysign(math.sqrt(disc), bq))
            for y in (big, cq / big if big != 0.0 else 0.0):
                x, bound = _polish(c, y - s)
                if not bound < math.inf:
                    return False, 0, nan4
                roots = v3.put4(roots, count, x)
                bounds = v3.put4(bounds, count, bound)
                count += 1
    if count == 0:
        return False, 0, nan4
    sign = 1.0 if lead > 0.0 else -1.0
    if count == 2:
        if roots[1] < roots[0]:
            roots = (roots[1], roots[0], _NAN, _NAN)
            bounds = (bounds[1], bounds[0], _NAN, _NAN)
        if not _clear_sign(c, 0.5 * (roots[0] + roots[1]), -sign, _SIGN_MARGIN):
            return False, 0, nan4
        ok, centre = _pair_is_complex(a, b, roots[0], bounds[0], roots[1], bounds[1])
        if not ok:
            return False, 0, nan4
        want = sign if (centre < roots[0]) == (centre < roots[1]) else -sign
        if not _clear_sign(c, centre, want, _FAST_MARGIN * max(touch, _EPS)):
            return False, 0, nan4
        return True, 2, roots
    roots = _sorted4(roots)
    for i in range(3):  # beyond the largest root p has the sign of c4; it alternates at each
        want = sign if i % 2 == 1 else -sign
        if not _clear_sign(c, 0.5 * (roots[i] + roots[i + 1]), want, _SIGN_MARGIN):
            return False, 0, nan4
    return True, 4, roots


@_jit
def _sorted4(x):
    """A 4-tuple in increasing order (a five-comparison sorting network)."""
    a, b, cc, d = x
    if b < a:
        a, b = b, a
    if d < cc:
        cc, d = d, cc
    if cc < a:
        a, cc = cc, a
    if d < b:
        b, d = d, b
    if cc < b:
        b, cc = cc, b
    return a, b, cc, d


@_jit
def real_roots_kernel(c0, c1, c2, c3, c4, touch):
    """Every real root of c4 x⁴ + c3 x³ + c2 x² + c1 x + c0 (any leading zeros).

    Returns (count, (r0, r1, r2, r3)): the roots in increasing order, NaN-padded; a touching
    double root (module docstring, with ``touch`` the relative tolerance) appears twice.
    """
    big = max(abs(c0), abs(c1), abs(c2), abs(c3), abs(c4))
    if big == 0.0:
        return 0, (_NAN, _NAN, _NAN, _NAN)
    big = 2.0 ** math.frexp(big)[1]  # a power of two: the scaling is exact
    c = (c0 / big, c1 / big, c2 / big, c3 / big, c4 / big)
    n = _degree(c)
    if n == 4:
        certified, count, roots = _quartic_fast(c, touch)
        if certified:
            return count, roots
    count, roots, _, _ = _all_roots(c, n, touch)
    return count, roots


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
