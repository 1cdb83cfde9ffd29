"""Tests of screwik._poly.real_roots: every real root of polynomials of degree ≤ 4.

References are independent of the library:

- polynomials *constructed from known roots* (np.poly multiplies the factors out), so the roots
  are known exactly up to the rounding of the coefficients;
- numpy.roots (companion-matrix eigenvalues, LAPACK) on random polynomials whose roots are well
  separated from each other and from the real axis, where it counts them reliably; the accuracy
  there is proved in exact rational arithmetic (``fractions.Fraction``): the polynomial with the
  given float coefficients changes sign within a few units in the last place of each root;
- for near-double roots, the value of the polynomial itself at the returned roots.

Tolerances: a simple root r of p is determined by the rounded coefficients to about
ε Σ|a_i||r|^i / |p′(r)| (the forward error bound of a root, from the condition number of
evaluation); ``ROOT_SLACK = 64`` multiplies that bound. A double root is determined only to
about √(ε Σ|a_i||r|^i / |p″(r)|), checked with the same slack.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from reference import BATCH_SHAPES
from screwik._poly import real_roots
from screwik.tolerances import ROOT_TOUCH_RTOL

EPS = float(np.finfo(float).eps)
ROOT_SLACK = 64.0


def evaluation_scale(coefficients: np.ndarray, x: float) -> float:
    """Σ|a_i||x|^i (coefficients highest first)."""
    return float(np.polyval(np.abs(coefficients), abs(x)))


def simple_root_bound(coefficients: np.ndarray, r: float) -> float:
    """ROOT_SLACK × ε Σ|a_i||r|^i / |p′(r)|: how far the rounded coefficients may move r."""
    slope = abs(np.polyval(np.polyder(coefficients), r))
    bound = ROOT_SLACK * EPS * evaluation_scale(coefficients, r) / slope
    return max(bound, 4.0 * float(np.spacing(abs(r))))  # never below the spacing of floats


def exact_sign(coefficients: np.ndarray, x: float) -> int:
    """The sign of p(x) in exact rational arithmetic (the float coefficients and x as rationals)."""
    value = Fraction(0)
    for a in coefficients:
        value = value * Fraction(x) + Fraction(float(a))
    return (value > 0) - (value < 0)


def assert_root_within(coefficients: np.ndarray, x: float, ulps: int = 4) -> None:
    """p changes sign (exactly) on [x − d, x + d] with d the larger of ``ulps`` units in the last
    place of x and the simple-root bound: a root of the float-coefficient polynomial is that
    close to x."""
    d = max(ulps * float(np.spacing(abs(x))), simple_root_bound(coefficients, x), 5e-324)
    low, high = exact_sign(coefficients, x - d), exact_sign(coefficients, x + d)
    assert low * high <= 0, (x, d, low, high)


def found(coefficients) -> np.ndarray:
    result = real_roots(coefficients)
    roots = result.roots[: int(result.count)]
    assert np.all(np.isnan(result.roots[int(result.count) :]))
    assert np.all(np.diff(roots) >= 0.0), roots
    return roots


# ---------------------------------------------------------------------------------------------
# Polynomials built from known roots
# ---------------------------------------------------------------------------------------------

# Roots 0 or above 1e-60 in magnitude: products of four of them stay normal floats (subnormal
# coefficients carry fewer bits than any bound here assumes, so np.poly itself would be off).
root_values = st.floats(-10.0, 10.0, allow_nan=False).filter(lambda x: x == 0.0 or abs(x) > 1e-60)


@given(
    roots=st.lists(root_values, min_size=1, max_size=4),
    lead=st.floats(0.01, 100.0),
    sign=st.sampled_from([-1.0, 1.0]),
)
def test_constructed_real_roots_all_found(roots: list[float], lead: float, sign: float) -> None:
    """p = lead · Π (x − r_i), roots at least 1e-3 apart: every r_i found, to its bound."""
    r = np.sort(np.array(roots))
    assume(np.all(np.diff(r) >= 1e-3))
    coefficients = sign * lead * np.poly(r)
    got = found(coefficients)
    assert got.size == r.size, (got, r)
    for g, want in zip(got, r, strict=True):
        assert abs(g - want) <= simple_root_bound(coefficients, want), (g, want)
        assert_root_within(coefficients, float(g))


@given(
    real=st.lists(root_values, min_size=0, max_size=2),
    centre=root_values,
    imag=st.floats(0.05, 5.0),
    lead=st.floats(0.01, 100.0),
)
def test_complex_pair_gives_no_root(
    real: list[float], centre: float, imag: float, lead: float
) -> None:
    """A pair centre ± i·imag (imag ≥ 0.05) contributes no real root; the real ones are found.

    Unless p comes within ROOT_TOUCH_RTOL of its evaluation scale near the pair, which is a double
    root by definition (``test_touching_complex_pair``): it can, when real roots sit close beside
    the pair (hypothesis found roots −8 and −9 with the pair −8.25 ± 0.0625i, where |p| / scale
    is 9.5e-9). Such pairs are left out, with a margin of 100, measured on a grid of ±imag around
    the centre (a real root there makes the minimum ~0 and leaves the case out too)."""
    r = np.sort(np.array(real))
    assume(r.size < 2 or np.diff(r).min() >= 1e-3)
    coefficients = lead * np.polymul(np.poly(r), [1.0, -2.0 * centre, centre**2 + imag**2])
    near = centre + imag * np.linspace(-1.0, 1.0, 201)
    scale = np.polyval(np.abs(coefficients), np.abs(near))  # 0 only where p has a root at 0
    value = np.abs(np.polyval(coefficients, near))
    relative = np.divide(value, scale, out=np.zeros_like(value), where=scale > 0.0)
    assume(relative.min() > 100.0 * ROOT_TOUCH_RTOL)
    got = found(coefficients)
    assert got.size == r.size, (got, r)
    for g, want in zip(got, r, strict=True):
        assert abs(g - want) <= simple_root_bound(coefficients, want)


def test_against_numpy_roots_on_random_polynomials() -> None:
    """Random quartics (seeded): the real roots of numpy.roots (|imag| ≤ 1e-12 |root|) are ours,
    on the polynomials where every root of numpy.roots is either clearly real or clearly complex
    (|imag| ≥ 1e-3) and the real ones are 1e-3 apart."""
    rng = np.random.default_rng(11)
    compared = 0
    for _ in range(3000):
        coefficients = rng.normal(size=5) * 10.0 ** rng.uniform(-3, 3, size=5)
        reference = np.roots(coefficients)
        imag = np.abs(reference.imag)
        is_real = imag <= 1e-12 * np.maximum(np.abs(reference), 1.0)
        if not np.all(is_real | (imag >= 1e-3 * np.maximum(np.abs(reference), 1.0))):
            continue
        want = np.sort(reference.real[is_real])
        if want.size > 1 and np.diff(want).min() < 1e-3 * max(1.0, np.abs(want).max()):
            continue
        got = found(coefficients)
        assert got.size == want.size, (coefficients, got, want)
        np.testing.assert_allclose(got, want, rtol=1e-8, atol=0)
        for g in got:
            assert_root_within(coefficients, float(g))
        compared += 1
    assert compared > 2000


# ---------------------------------------------------------------------------------------------
# Double and near-double roots
# ---------------------------------------------------------------------------------------------


@given(a=root_values, b=root_values, c=root_values, lead=st.floats(0.1, 10.0))
def test_exact_double_root_reported_twice(a: float, b: float, c: float, lead: float) -> None:
    """p = lead (x − a)² (x − b)(x − c), b, c at least 0.1 from a and each other: four roots,
    a twice (to √ of its bound), b and c to theirs."""
    assume(min(abs(a - b), abs(a - c), abs(b - c)) >= 0.1)
    coefficients = lead * np.poly([a, a, b, c])
    got = found(coefficients)
    assert got.size == 4, (got, a, b, c)
    near_a = got[np.argsort(np.abs(got - a))[:2]]
    curvature = abs(np.polyval(np.polyder(coefficients, 2), a))
    double_bound = ROOT_SLACK * math.sqrt(EPS * evaluation_scale(coefficients, a) / curvature)
    double_bound = max(double_bound, 4.0 * float(np.spacing(abs(a))))  # the bound underflows
    assert np.all(np.abs(near_a - a) <= double_bound), (near_a, a, double_bound)
    others = np.sort(np.setdiff1d(got, near_a))
    if others.size == 2:
        for g, want in zip(others, sorted([b, c]), strict=True):
            assert abs(g - want) <= simple_root_bound(coefficients, want)


@pytest.mark.parametrize("gap", [10.0**-k for k in range(1, 16)] + [0.0], ids=str)
def test_near_double_roots_both_found(gap: float) -> None:
    """(x − 1)(x − 1 − gap)(x − 3)(x + 2): four roots for every gap, the two near 1 within the
    accuracy the coefficients allow — the larger of the simple-root bound and the double-root
    bound √(ε scale / |p″|)·slack — and the polynomial tiny there."""
    coefficients = np.poly([1.0, 1.0 + gap, 3.0, -2.0])
    got = found(coefficients)
    assert got.size == 4, got
    np.testing.assert_allclose(got[[0, 3]], [-2.0, 3.0], rtol=0, atol=1e-13)
    scale = evaluation_scale(coefficients, 1.0)
    curvature = abs(np.polyval(np.polyder(coefficients, 2), 1.0))
    bound = ROOT_SLACK * math.sqrt(EPS * scale / curvature)
    assert abs(got[1] - 1.0) <= bound and abs(got[2] - 1.0 - gap) <= bound, got
    if gap >= 1e-6:  # separated in float64: each to its simple-root bound
        assert abs(got[1] - 1.0) <= simple_root_bound(coefficients, 1.0)
        assert abs(got[2] - 1.0 - gap) <= simple_root_bound(coefficients, 1.0 + gap)
    for g in got[1:3]:
        assert abs(np.polyval(coefficients, g)) <= ROOT_SLACK * EPS * scale


def test_pair_between_close_real_roots_touches() -> None:
    """The case hypothesis found (CI, 2026-12-19): roots −8, −9 and the pair −8.25 ± 0.0625i.
    Between the real roots p stays 9.5e-9 of its scale from zero (computed here), within
    ROOT_TOUCH_RTOL: a double root by the documented rule, reported twice; with touch_rtol = 0,
    only the real roots."""
    coefficients = np.polymul(np.poly([-9.0, -8.0]), [1.0, 16.5, 8.25**2 + 0.0625**2])
    near = np.linspace(-8.3, -8.2, 1001)
    relative = np.abs(np.polyval(coefficients, near)) / evaluation_scale(coefficients, 8.25)
    assert relative.min() < ROOT_TOUCH_RTOL
    got = found(coefficients)
    assert got.size == 4 and got[1] == got[2] and -8.3 < got[1] < -8.2, got
    strict = real_roots(coefficients, touch_rtol=0.0)
    np.testing.assert_array_equal(strict.roots[: int(strict.count)], [-9.0, -8.0])


@pytest.mark.parametrize("imag", [1e-3, 1e-4, 1e-5, 1e-6, 1e-7])
def test_touching_complex_pair(imag: float) -> None:
    """(x − 1)² + imag², times (x − 4)(x + 1): the minimum value imag² against its scale
    (computed here) decides: within ROOT_TOUCH_RTOL × scale it is a double root at 1 (reported
    twice), else none; with touch_rtol = 0 never."""
    coefficients = np.polymul([1.0, -2.0, 1.0 + imag**2], np.poly([4.0, -1.0]))
    x_min = 1.0  # where (x − 1)² + imag² is smallest; the other factor is -6 there
    value = abs(np.polyval(coefficients, x_min))
    touches = value <= ROOT_TOUCH_RTOL * evaluation_scale(coefficients, x_min)
    got = found(coefficients)
    assert got.size == (4 if touches else 2), (got, touches)
    if touches:
        assert np.all(np.abs(got[1:3] - 1.0) <= 1e-6)
    strict = real_roots(coefficients, touch_rtol=0.0)
    assert int(strict.count) == 2
    np.testing.assert_allclose(strict.roots[:2], [-1.0, 4.0], rtol=0, atol=1e-13)


def test_multiple_roots() -> None:
    """Documented multiplicities: a triple root once, a quadruple root twice."""
    got = found(np.poly([1.0, 1.0, 1.0, -1.0]))
    assert got.size == 2
    np.testing.assert_allclose(got, [-1.0, 1.0], atol=1e-5)
    got = found(np.poly([2.0, 2.0, 2.0, 2.0]))
    assert got.size == 2
    np.testing.assert_allclose(got, [2.0, 2.0], atol=1e-3)


# ---------------------------------------------------------------------------------------------
# Degrees, leading coefficients, scale
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("coefficients", "want"),
    [
        ([0.0, 0.0, 1.0, -3.0, 2.0], [1.0, 2.0]),
        ([0.0, 0.0, 0.0, 2.0, -1.0], [0.5]),
        ([0.0, 0.0, 0.0, 0.0, 3.0], []),
        ([0.0, 0.0, 0.0, 0.0, 0.0], []),
        ([1.0, -3.0, 2.0], [1.0, 2.0]),
        ([1.0, 0.0, 1.0], []),
        ([1.0, 0.0, 0.0, 0.0, 1.0], []),
        ([1.0, 0.0, -5.0, 0.0, 4.0], [-2.0, -1.0, 1.0, 2.0]),
        ([1.0, -2.0, -1.0, 2.0, 0.0], [-1.0, 0.0, 1.0, 2.0]),
    ],
    ids=["quadratic-in-5", "linear", "constant", "zero", "quadratic", "none-2", "none-4",
         "biquadratic", "root-at-0"],
)  # fmt: skip
def test_small_cases(coefficients: list[float], want: list[float]) -> None:
    got = found(coefficients)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-14)


def test_root_at_the_cut() -> None:
    """BUG probe (hypothesis found it): 1.140625 (x − a)² x (x + 1) with a = 0.93688...: the root
    −1 sits at the cut where the search switches to the reversal y⁴ p(1/y); the two evaluations
    of p(−1) rounded to opposite signs and the search ran off to −3.6e38. Found to its bound."""
    coefficients = 1.140625 * np.poly([0.9368850960909132] * 2 + [0.0, -1.0])
    got = found(coefficients)
    assert got.size == 4, got
    assert abs(got[0] + 1.0) <= simple_root_bound(coefficients, -1.0), got
    assert got[1] == 0.0


@pytest.mark.parametrize("tiny", [1e-8, 1e-20, 1e-100, 1e-300])
def test_tiny_leading_coefficient_gives_a_large_root(tiny: float) -> None:
    """tiny x⁴ + x³ − 7x² + 14x − 8 = tiny x⁴ + (x − 1)(x − 2)(x − 4): roots near 1, 2, 4, and
    one near −1/tiny (the sum of the roots is −1/tiny); no overflow at 1e-300."""
    coefficients = [tiny, 1.0, -7.0, 14.0, -8.0]
    got = found(coefficients)
    assert got.size == 4, got
    assert got[0] == pytest.approx(-1.0 / tiny - 7.0, rel=1e-12)
    np.testing.assert_allclose(got[1:], [1.0, 2.0, 4.0], rtol=0, atol=max(100 * tiny, 1e-13))


@pytest.mark.parametrize("factor", [2.0**-300, 2.0**-60, 2.0**60, 2.0**300])
def test_scale_invariance(factor: float) -> None:
    coefficients = np.poly([-3.0, 0.5, 0.75, 8.0])
    np.testing.assert_array_equal(found(coefficients * factor), found(coefficients))


@pytest.mark.parametrize("spread", [1e-6, 1e6])
def test_widely_spread_roots(spread: float) -> None:
    """Roots ±spread and ±1/spread, twelve orders apart: each to its own relative accuracy."""
    want = np.array([-spread, -1.0 / spread, 1.0 / spread, spread])
    got = found(np.poly(want))
    np.testing.assert_allclose(np.sort(got), np.sort(want), rtol=1e-13)


# ---------------------------------------------------------------------------------------------
# The quartic's fast path (Ferrari, polished, certified) against the isolation
# ---------------------------------------------------------------------------------------------


def _scaled(coefficients: np.ndarray) -> tuple[float, ...]:
    """Lowest degree first, divided by the power of two nearest the largest (as the kernel)."""
    big = 2.0 ** math.frexp(float(np.abs(coefficients).max()))[1]
    return tuple(float(a) / big for a in coefficients[::-1])


def _quartic_families(rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    """Seeded quartics of the shapes that break closed forms, highest degree first."""
    t = np.tan(rng.uniform(-np.pi / 2, np.pi / 2, (n, 4)) / 2)  # sp5/sp6's t = tan(ψ/2)
    gap = 10.0 ** rng.uniform(-12, -1, n)
    near = t.copy()
    near[:, 1] = near[:, 0] + gap * (1.0 + np.abs(near[:, 0]))
    spread = np.exp(rng.uniform(-20, 20, (n, 4))) * rng.choice([-1.0, 1.0], (n, 4))
    pair = [
        np.polymul(np.poly(t[i, :2]), [1.0, -2.0 * t[i, 2], t[i, 2] ** 2 + gap[i]])
        for i in range(n)
    ]
    return {
        "four real": np.array([np.poly(r) for r in t]),
        "near double": np.array([np.poly(r) for r in near]),
        "spread": np.array([np.poly(r) for r in spread]),
        "near-real pair": np.array(pair),
        "random coefficients": rng.normal(size=(n, 5)) * np.exp(rng.normal(0.0, 4.0, (n, 5))),
    }


@pytest.mark.parametrize("touch", [ROOT_TOUCH_RTOL, 0.0], ids=["touch", "strict"])
def test_fast_quartic_agrees_with_the_isolation(touch: float) -> None:
    """Wherever the fast path certifies its answer, the isolation (an independent algorithm:
    derivative brackets, safeguarded Newton) finds as many roots, and both are within the
    roots' condition bound (exact signs); the fast path certifies most regular quartics."""
    from screwik._poly import FAST_PATH, ISOLATION_PATH, _roots_by_path

    rng = np.random.default_rng(2026)
    for name, batch in _quartic_families(rng, 1500).items():
        scaled = np.array([_scaled(coefficients)[::-1] for coefficients in batch])  # highest first
        fast_roots, fast_count = _roots_by_path(scaled, touch, FAST_PATH)  # −1: not certified
        want_roots, want_count = _roots_by_path(scaled, touch, ISOLATION_PATH)
        certified = 0
        for c, roots, count, want, want_r in zip(
            scaled, fast_roots, fast_count, want_count, want_roots, strict=True
        ):
            if count < 0:
                continue
            certified += 1
            assert count == want, (name, c, roots, want_r)
            assert np.all(np.isnan(roots[count:])), roots
            for r in roots[:count]:
                assert_root_within(c, float(r))
        assert certified >= {"near double": 150, "near-real pair": 100}.get(name, 600), name


@pytest.mark.parametrize(
    "roots",
    [
        [-6.55263353e-04, 2.60748377e-06, 6.77768189e-03, 2.10797155e03],
        [-3.39129214e04, -1.19136911e-01, 5.94557826e-09, 4.11907886e-03],
        [-8.50250181e-08, -2.44625469e-08, 4.64600823e05, 1.11247574e08],
    ],
)
def test_small_roots_beside_a_large_one_all_found(roots: list[float]) -> None:
    """Ferrari's depressed quartic loses roots much smaller than the largest (its shift by a/4
    cancels them): it reports a complex pair there, which the certificate must refuse. These
    were wrongly certified by a first version that only checked p's sign at the pair's centre."""
    coefficients = np.poly(roots)
    got = found(coefficients)
    assert got.size == 4, got
    np.testing.assert_allclose(got, np.sort(roots), rtol=1e-8)


# ---------------------------------------------------------------------------------------------
# Batches and input checks
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("shape", BATCH_SHAPES, ids=str)
def test_batch_equals_single_calls(shape: tuple[int, ...]) -> None:
    rng = np.random.default_rng(3)
    coefficients = rng.normal(size=(*shape, 5))
    batch = real_roots(coefficients)
    assert batch.roots.shape == (*shape, 4) and batch.count.shape == shape
    for index in np.ndindex(*shape):
        single = real_roots(coefficients[index])
        np.testing.assert_array_equal(single.roots, batch.roots[index])
        assert int(single.count) == int(batch.count[index])


@pytest.mark.parametrize(
    ("coefficients", "touch", "needle"),
    [
        (np.ones(6), ROOT_TOUCH_RTOL, "shape"),
        (np.ones((2, 0)), ROOT_TOUCH_RTOL, "shape"),
        (3.0, ROOT_TOUCH_RTOL, "shape"),
        ([1.0, np.nan, 2.0], ROOT_TOUCH_RTOL, "NaN"),
        ([1.0, np.inf], ROOT_TOUCH_RTOL, "infinity"),
        ("abc", ROOT_TOUCH_RTOL, "numbers"),
        ([1.0, 2.0], -1.0, "touch_rtol"),
        ([1.0, 2.0], math.nan, "touch_rtol"),
    ],
    ids=["six", "empty", "scalar", "nan", "inf", "text", "negative-touch", "nan-touch"],
)
def test_bad_input(coefficients: object, touch: float, needle: str) -> None:
    with pytest.raises(ValueError, match=needle):
        real_roots(coefficients, touch)  # type: ignore[arg-type]


def test_input_unchanged() -> None:
    coefficients = np.array([[1.0, 0.0, -5.0, 0.0, 4.0]])
    copy = coefficients.copy()
    real_roots(coefficients)
    np.testing.assert_array_equal(coefficients, copy)
