"""The angle pass of the C core (``_core/vec3.h``: ``fast_atan2``, ``angles_from_cos_sin``), which
turns every solver's (cos θ, sin θ) into θ, checked against the standard library and NumPy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from screwik._onepose import angles_from_cos_sin


def _atan2_all(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    out = np.ascontiguousarray(x, dtype=np.float64).copy()
    angles_from_cos_sin(out, np.ascontiguousarray(y, dtype=np.float64))
    return out


def _ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a − b| in units of the spacing of b (at least the spacing of 1e-300)."""
    return np.abs(a - b) / np.spacing(np.maximum(np.abs(b), 1e-300))


def test_atan2_agrees_with_libm_to_3_ulp() -> None:
    """Reference: ``math.atan2`` (correctly rounded to within an ulp in glibc), on 10^6 random
    directions over 16 decades of magnitude, plus near-diagonal and near-axis directions."""
    rng = np.random.default_rng(7)
    n = 1_000_000
    y = rng.normal(size=n) * 10.0 ** rng.uniform(-8, 8, n)
    x = rng.normal(size=n) * 10.0 ** rng.uniform(-8, 8, n)
    y[:1000] = x[:1000] * (1.0 + 1e-12 * rng.normal(size=1000))  # near the diagonal
    y[1000:2000] = 1e-17 * rng.normal(size=1000)  # near the x axis
    x[1000:2000] = rng.choice([-1.0, 1.0], 1000)
    expected = np.array([math.atan2(a, b) for a, b in zip(y[:20000], x[:20000], strict=True)])
    expected = np.concatenate([expected, np.arctan2(y[20000:], x[20000:])])
    got = _atan2_all(y, x)
    on_cut = (x < 0) & (np.abs(expected) > math.pi - 1e-15)  # ±π: +π by our half-open range
    assert _ulps(got[~on_cut], expected[~on_cut]).max() <= 3.0
    assert np.allclose(np.abs(got[on_cut]), math.pi, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("y", "x", "want"),
    [
        (0.0, 1.0, 0.0),
        (0.0, -1.0, math.pi),
        (-0.0, -1.0, math.pi),  # half-open range: never −π
        (-1e-300, -1.0, math.pi),
        (1.0, 0.0, math.pi / 2),
        (-1.0, 0.0, -math.pi / 2),
        (1.0, -1.0, 3 * math.pi / 4),
        (-1.0, -1.0, -3 * math.pi / 4),
        (0.0, 0.0, 0.0),
    ],
)
def test_atan2_special_directions(y: float, x: float, want: float) -> None:
    """Axis and diagonal directions: exact values; the range is (−π, π]."""
    assert _atan2_all(np.array([y]), np.array([x]))[0] == pytest.approx(want, abs=1e-16)


def test_atan2_nan_propagates() -> None:
    """A missing branch (NaN cosine and sine) stays NaN after the angle pass."""
    cosines = np.array([math.nan, 1.0])
    angles_from_cos_sin(cosines, np.array([math.nan, 0.0]))
    assert math.isnan(cosines[0]) and cosines[1] == 0.0


def test_angles_from_cos_sin_matches_arctan2() -> None:
    """The vectorised loop equals NumPy's arctan2 of the same directions (odd length: the loop's
    tail after its vector part)."""
    theta = np.random.default_rng(3).uniform(-math.pi, math.pi, 4097)
    out = np.cos(theta)
    angles_from_cos_sin(out, np.sin(theta))
    assert np.max(np.abs(out - theta)) < 1e-15


def test_bad_arrays_are_refused() -> None:
    with pytest.raises(ValueError, match="sines"):
        angles_from_cos_sin(np.zeros(3), np.zeros(4))
    with pytest.raises(TypeError, match="cosines"):
        angles_from_cos_sin(np.zeros(3, dtype=np.float32), np.zeros(3))
