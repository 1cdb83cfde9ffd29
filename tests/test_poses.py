"""Tests of screwik.poses: Table 3's fixed-axis xyz angles, R = Rz(rz) · Ry(ry) · Rx(rx).

Tolerances: ``ANGLE_ATOL = 1e-12`` rad for angle round trips and ``MATRIX_ATOL = 1e-12`` for
rotation entries (float64 round-off is ~1e-16; the formulas lose at most a few ulps).
"""

from __future__ import annotations

import math
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reference import (
    BAD_KINDS,
    BATCH_SHAPES,
    check_bad_argument_named,
    check_batch_elementwise,
    check_inputs_unchanged,
)
from screwik.lie import exp_so3
from screwik.poses import (
    nearest_rotation,
    pose_from_xyz_fixed,
    rotation_from_xyz_fixed,
    xyz_fixed_from_pose,
    xyz_fixed_from_rotation,
)
from screwik.tolerances import SINGULAR_RTOL

ANGLE_ATOL = 1e-12
MATRIX_ATOL = 1e-12

full_turn = st.floats(-math.pi, math.pi)
#: ry away from gimbal lock (cos ry ≥ ~1e-6, far above SINGULAR_RTOL)
ry_regular = st.floats(-math.pi / 2 + 1e-6, math.pi / 2 - 1e-6)


def wrapped(angle: np.ndarray) -> np.ndarray:
    """Angle difference mapped to (−π, π]."""
    return np.arctan2(np.sin(angle), np.cos(angle))


def Rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def Ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def Rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# ---------------------------------------------------------------------------------------------
# The convention
# ---------------------------------------------------------------------------------------------


@given(full_turn, full_turn, full_turn)
def test_rotation_is_rz_ry_rx(rx: float, ry: float, rz: float) -> None:
    """Fixed axes x, then y, then z: the product of elementary rotations, and of exp_so3 turns."""
    R = rotation_from_xyz_fixed([rx, ry, rz])
    np.testing.assert_allclose(R, Rz(rz) @ Ry(ry) @ Rx(rx), rtol=0, atol=MATRIX_ATOL)
    by_exp = exp_so3([0, 0, rz]) @ exp_so3([0, ry, 0]) @ exp_so3([rx, 0, 0])
    np.testing.assert_allclose(R, by_exp, rtol=0, atol=MATRIX_ATOL)


def test_order_hand_value() -> None:
    """rx = ry = 90°: Ry(90°)·Rx(90°) = [[0, 1, 0], [0, 0, −1], [−1, 0, 0]] (Rx·Ry would differ)."""
    R = rotation_from_xyz_fixed([math.pi / 2, math.pi / 2, 0.0])
    expected = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]])
    np.testing.assert_allclose(R, expected, rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------------------------
# The paper: Table 3 pose 3 and eq. (23)
# ---------------------------------------------------------------------------------------------

#: Eq. (23) of the paper, rotation block, exactly as printed.
EQ23_PRINTED = [
    ["0.022615", "0.66846", "0.74341"],
    ["-0.001808", "0.74362", "-0.6686"],
    ["-0.99974", "0.01378", "0.01803"],
]


def test_table3_pose3_gives_the_rotation_of_eq23() -> None:
    """Table 3, pose 3 (Rx 37.39°, Ry 88.7°, Rz −4.57°) reproduces eq. (23) of the paper.

    Source: the paper's Table 3 ("Pose information of six discrete positions"), row 3, and
    eq. (23), the pose g_st of the joints θ = (−4.57°, 8.88°, 17.94°, 0°, 61.88°, 37.39°).

    The honest bound is not the ~1e-3 that Ry's single printed decimal suggests. Joints 2, 3 and 5
    of the GSK-RB20 all turn about y and θ4 = 0, so the rotation of eq. (23) is exactly
    Rz(θ1) Ry(θ2 + θ3 + θ5) Rx(θ6) with θ2 + θ3 + θ5 = 8.88° + 17.94° + 61.88° = 88.70°: the
    printed angles are the exact ones. The only error left is the rounding of eq. (23) itself, so
    each entry must match to half a unit in *its own* last printed digit (5e-7 for "0.022615",
    5e-5 for "-0.6686"; the printed digits are not uniform). The observed worst case is 4.7e-6.
    """
    printed = np.array([[float(x) for x in row] for row in EQ23_PRINTED])
    half_unit = np.array(
        [[0.5 * 10.0 ** Decimal(x).as_tuple().exponent for x in row] for row in EQ23_PRINTED]
    )
    R = rotation_from_xyz_fixed(np.radians([37.39, 88.7, -4.57]))
    assert np.all(np.abs(R - printed) <= half_unit + 1e-12), np.abs(R - printed) / half_unit
    # The other common reading, intrinsic x-y-z (R = Rx·Ry·Rz), is far off: the test can tell.
    rx, ry, rz = np.radians([37.39, 88.7, -4.57])
    assert np.abs(Rx(rx) @ Ry(ry) @ Rz(rz) - printed).max() > 0.1


def test_table3_pose3_angles_recovered_from_eq23() -> None:
    """The angles come back from eq. (23)'s rotation, to the precision its rounding allows.

    The printed matrix is not orthonormal to the input tolerance (max|PᵀP − I| ≈ 9.5e-6 >
    INPUT_RTOL = 1e-6: five significant figures), so it is projected onto SO(3) first (SVD).
    Near gimbal lock (cos ry = 0.0227) rx = atan2(R32, R33) moves by the rounding of those two
    entries (5e-6 each) over cos ry: ≲ 4.4e-4 rad ≈ 0.025°; rz is taken relative to rx, so it
    inherits that plus ≲ 5e-5 rad from the O(1) entries. 5e-4° is observed, 0.05° asserted. ry
    itself is well conditioned (≲ 5e-5 rad asserted, 3e-6 observed).
    """
    printed = np.array([[float(x) for x in row] for row in EQ23_PRINTED])
    with pytest.raises(ValueError, match=r"^R is not a rotation"):
        xyz_fixed_from_rotation(printed)
    u, _, vt = np.linalg.svd(printed)
    angles = np.degrees(xyz_fixed_from_rotation(u @ vt))
    np.testing.assert_allclose(angles, [37.39, 88.7, -4.57], rtol=0, atol=0.05)
    assert angles[1] == pytest.approx(88.7, abs=np.degrees(5e-5))


def test_table3_pose1_is_the_home_pose() -> None:
    """Table 3, pose 1: (1052, 0, 1427) mm with zero angles, the tool at zero joints."""
    T = pose_from_xyz_fixed([1052.0, 0.0, 1427.0], [0.0, 0.0, 0.0])
    expected = np.eye(4)
    expected[:3, 3] = [1052.0, 0.0, 1427.0]
    np.testing.assert_array_equal(T, expected)


# ---------------------------------------------------------------------------------------------
# Round trips and gimbal lock
# ---------------------------------------------------------------------------------------------


@given(full_turn, ry_regular, full_turn)
def test_angles_round_trip_away_from_gimbal_lock(rx: float, ry: float, rz: float) -> None:
    angles = xyz_fixed_from_rotation(rotation_from_xyz_fixed([rx, ry, rz]))
    assert abs(wrapped(angles[0] - rx)) <= ANGLE_ATOL
    assert abs(angles[1] - ry) <= ANGLE_ATOL
    assert abs(wrapped(angles[2] - rz)) <= ANGLE_ATOL


@given(st.tuples(*[st.floats(-4.0, 4.0)] * 3))
def test_rotation_round_trip_and_ranges(rotvec: tuple[float, float, float]) -> None:
    R = exp_so3(np.array(rotvec))
    rx, ry, rz = xyz_fixed_from_rotation(R)
    assert -math.pi / 2 <= ry <= math.pi / 2
    assert -math.pi <= rx <= math.pi
    assert -math.pi <= rz <= math.pi
    np.testing.assert_allclose(rotation_from_xyz_fixed([rx, ry, rz]), R, rtol=0, atol=MATRIX_ATOL)


@given(
    full_turn,
    st.sampled_from([1.0, -1.0]),
    st.floats(1e-9, 1e-6),
    full_turn,
    st.tuples(*[st.floats(-3.0, 3.0)] * 3),
)
def test_rotation_round_trip_close_to_gimbal_lock(
    rx: float, sign: float, distance: float, rz: float, rotvec: tuple[float, float, float]
) -> None:
    """Just outside the lock threshold R is still reproduced to round-off.

    R = M (Mᵀ R₀) for a rotation M: the entries of R then carry absolute round-off (~1e-16), not
    the relative round-off of a product of elementary rotations. rx = atan2(R32, R33) is then off
    by ~1e-16 / cos ry, and only taking rz relative to that rx keeps R reproduced (the split of
    the turn between rx and rz is ill-conditioned there; reading rz from R21, R11 alone gives
    ~1e-8 errors at cos ry = 1e-9).
    """
    R_0 = rotation_from_xyz_fixed([rx, sign * (math.pi / 2 - distance), rz])
    M = exp_so3(np.array(rotvec))
    R = M @ (M.T @ R_0)
    angles = xyz_fixed_from_rotation(R)
    np.testing.assert_allclose(rotation_from_xyz_fixed(angles), R, rtol=0, atol=MATRIX_ATOL)


@given(full_turn, full_turn)
def test_gimbal_lock_chooses_rx_zero(rx: float, rz: float) -> None:
    """At ry = ±π/2 only rz ∓ rx is defined; the result is (0, ±π/2, rz ∓ rx).

    With sin ry = 1 the rotation is Rz(rz − rx) Ry(π/2); with sin ry = −1, Rz(rz + rx) Ry(−π/2).
    """
    for sign in (1.0, -1.0):
        R = rotation_from_xyz_fixed([rx, sign * math.pi / 2, rz])
        angles = xyz_fixed_from_rotation(R)
        assert angles[0] == 0.0
        assert angles[1] == pytest.approx(sign * math.pi / 2, abs=ANGLE_ATOL)
        assert abs(wrapped(angles[2] - (rz - sign * rx))) <= ANGLE_ATOL
        np.testing.assert_allclose(rotation_from_xyz_fixed(angles), R, rtol=0, atol=MATRIX_ATOL)


def test_gimbal_lock_threshold_is_singular_rtol() -> None:
    """Inside the threshold (cos ry ≤ SINGULAR_RTOL) rx = 0 and R is reproduced to ~cos ry."""
    inside = math.pi / 2 - 0.5 * SINGULAR_RTOL
    R = rotation_from_xyz_fixed([0.3, inside, -1.1])
    angles = xyz_fixed_from_rotation(R)
    assert angles[0] == 0.0
    np.testing.assert_allclose(rotation_from_xyz_fixed(angles), R, rtol=0, atol=SINGULAR_RTOL)
    outside = math.pi / 2 - 2.0 * SINGULAR_RTOL
    angles = xyz_fixed_from_rotation(rotation_from_xyz_fixed([0.3, outside, -1.1]))
    assert angles[0] == pytest.approx(0.3, abs=1e-5)


@given(st.tuples(*[st.floats(-2e3, 2e3)] * 3), full_turn, ry_regular, full_turn)
def test_pose_round_trip(
    position: tuple[float, float, float], rx: float, ry: float, rz: float
) -> None:
    T = pose_from_xyz_fixed(position, [rx, ry, rz])
    np.testing.assert_array_equal(T[:3, 3], position)
    np.testing.assert_array_equal(T[3], [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(T[:3, :3], rotation_from_xyz_fixed([rx, ry, rz]))
    p, angles = xyz_fixed_from_pose(T)
    np.testing.assert_array_equal(p, position)
    np.testing.assert_allclose(wrapped(angles - [rx, ry, rz]), 0.0, rtol=0, atol=ANGLE_ATOL)


# ---------------------------------------------------------------------------------------------
# Batches, untouched inputs, bad inputs
# ---------------------------------------------------------------------------------------------


def _angles(rng: np.random.Generator, batch: tuple[int, ...]) -> np.ndarray:
    return rng.uniform(-3.0, 3.0, size=(*batch, 3)) * [1.0, 0.5, 1.0]


def _positions(rng: np.random.Generator, batch: tuple[int, ...]) -> np.ndarray:
    return rng.normal(scale=500.0, size=(*batch, 3))


def _rotations(rng: np.random.Generator, batch: tuple[int, ...]) -> np.ndarray:
    return rotation_from_xyz_fixed(_angles(rng, batch))


def _poses(rng: np.random.Generator, batch: tuple[int, ...]) -> np.ndarray:
    return pose_from_xyz_fixed(_positions(rng, batch), _angles(rng, batch))


CASES = {
    "rotation_from_xyz_fixed": (rotation_from_xyz_fixed, [("angles", _angles, (3,))], [(3, 3)]),
    "xyz_fixed_from_rotation": (xyz_fixed_from_rotation, [("R", _rotations, (3, 3))], [(3,)]),
    "pose_from_xyz_fixed": (
        pose_from_xyz_fixed,
        [("position", _positions, (3,)), ("angles", _angles, (3,))],
        [(4, 4)],
    ),
    "xyz_fixed_from_pose": (xyz_fixed_from_pose, [("T", _poses, (4, 4))], [(3,), (3,)]),
}


@pytest.mark.parametrize("batch", BATCH_SHAPES, ids=str)
@pytest.mark.parametrize("name", sorted(CASES))
def test_batch_shapes_and_elementwise_equality(name: str, batch: tuple[int, ...]) -> None:
    func, args, out_tails = CASES[name]
    rng = np.random.default_rng(13)
    check_batch_elementwise(func, [gen(rng, batch) for _, gen, _ in args], out_tails, batch)


def test_pose_from_xyz_fixed_broadcasts() -> None:
    T = pose_from_xyz_fixed(np.zeros((4, 1, 3)), np.zeros((5, 3)))
    assert T.shape == (4, 5, 4, 4)
    np.testing.assert_array_equal(T, np.broadcast_to(np.eye(4), (4, 5, 4, 4)))


@pytest.mark.parametrize("name", sorted(CASES))
def test_inputs_are_not_modified(name: str) -> None:
    check_inputs_unchanged(CASES[name])


@pytest.mark.parametrize("kind", BAD_KINDS)
@pytest.mark.parametrize(
    ("name", "k"),
    [(name, k) for name, (_, args, _) in sorted(CASES.items()) for k in range(len(args))],
)
def test_bad_input_raises_value_error_naming_the_argument(name: str, k: int, kind: str) -> None:
    check_bad_argument_named(CASES[name], k, kind)


def test_non_rotations_and_non_poses_are_rejected() -> None:
    with pytest.raises(ValueError, match=r"^R is not a rotation"):
        xyz_fixed_from_rotation(np.diag([1.0, 1.0, -1.0]))
    T = np.eye(4)
    T[:3, :3] *= 1.01
    with pytest.raises(ValueError, match=r"^T \(rotation block\) is not a rotation"):
        xyz_fixed_from_pose(T)
    T = np.eye(4)
    T[3, 2] = 1.0
    with pytest.raises(ValueError, match=r"^T must have bottom row"):
        xyz_fixed_from_pose(T)


def test_nearest_rotation_recovers_eq23_printed_matrix() -> None:
    """Eq. (23) of the paper, printed to 5 significant figures, is rejected as a rotation
    (|RᵀR − I| = 9.5e-6 > INPUT_RTOL); its nearest rotation is within the printing error of the
    exact one, Table 3 pose 3's angles (37.39°, 88.7°, −4.57°) — the reference."""
    printed = np.array(
        [
            [0.022615, 0.66846, 0.74341],
            [-0.001808, 0.74362, -0.6686],
            [-0.99974, 0.01378, 0.01803],
        ]
    )
    with pytest.raises(ValueError, match="nearest_rotation"):
        xyz_fixed_from_rotation(printed)
    R = nearest_rotation(printed)
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-15) and np.linalg.det(R) > 0
    exact = rotation_from_xyz_fixed(np.radians([37.39, 88.7, -4.57]))
    assert np.abs(R - exact).max() < 1e-5  # the printing error, not more


def test_nearest_rotation_batch_and_reflection() -> None:
    """A rotation is its own nearest rotation; a reflection's nearest rotation has det +1 (it is
    a rotation that differs from it); batches of shape (3, 1, 2) work elementwise."""
    rng = np.random.default_rng(5)
    R = rotation_from_xyz_fixed(rng.uniform(-1.0, 1.0, (3, 1, 2, 3)))
    assert np.allclose(nearest_rotation(R), R, atol=1e-14)
    reflection = R[0, 0, 0] @ np.diag([1.0, 1.0, -1.0])
    nearest = nearest_rotation(reflection)
    assert np.linalg.det(nearest) == pytest.approx(1.0)
    assert np.allclose(nearest.T @ nearest, np.eye(3), atol=1e-14)


def test_batches_that_do_not_broadcast_are_named() -> None:
    """position (2, 1, 3) against angles (3, 1, 3): a ValueError naming both, with their shapes
    (found by hypothesis in tests/test_input_validation.py: numpy's own message named neither)."""
    expected = r"^position \(2, 1, 3\), angles \(3, 1, 3\): batch shapes do not broadcast"
    with pytest.raises(ValueError, match=expected):
        pose_from_xyz_fixed(np.zeros((2, 1, 3)), np.zeros((3, 1, 3)))
