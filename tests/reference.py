"""Independent reference computations and shared checks of batched functions for the tests.

Nothing here imports screwik: the reference formulas are the textbook formulas the library is
tested against, written out once; the checks take the function under test as an argument. The
round trips of ``robot.ik`` and the calibrated arms are in tests/closed_form_checks.py.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pytest

#: The batch shapes every batched function is tested on (DESIGN.md: (), (1,), (3, 1, 2, 1)).
BATCH_SHAPES: list[tuple[int, ...]] = [(), (1,), (3, 1, 2, 1)]


def dh_standard(theta: float, d: float, a: float, alpha: float) -> np.ndarray:
    """Standard D-H link matrix Rz(θ) Tz(d) Tx(a) Rx(α), multiplied out (Spong et al. eq. 3.10)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_modified(theta: float, d: float, a_prev: float, alpha_prev: float) -> np.ndarray:
    """Modified (Craig) D-H link matrix Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ) Tz(d), multiplied out
    (Craig, Introduction to Robotics, eq. 3.6)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha_prev), np.sin(alpha_prev)
    return np.array(
        [
            [ct, -st, 0.0, a_prev],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def _outputs(result: object) -> list[np.ndarray]:
    return [np.asarray(r) for r in result] if isinstance(result, tuple) else [np.asarray(result)]


def check_batch_elementwise(
    func: Callable[..., object],
    inputs: Sequence[np.ndarray],
    out_tails: Sequence[tuple[int, ...]],
    batch: tuple[int, ...],
) -> None:
    """``func`` on a batch has shapes batch + tail and equals ``func`` on each element (1e-15)."""
    outputs = _outputs(func(*inputs))
    assert [o.shape for o in outputs] == [batch + tail for tail in out_tails]
    for index in np.ndindex(*batch):
        single = _outputs(func(*(x[index] for x in inputs)))
        for batched, one, tail in zip(outputs, single, out_tails, strict=True):
            assert one.shape == tail
            np.testing.assert_allclose(batched[index], one, rtol=0, atol=1e-15)


#: A table of cases for a batched function: name -> (function, [(argument name, generator, tail)],
#: output tails); a generator makes a valid argument of the given batch shape.
Case = tuple[
    Callable[..., object], list[tuple[str, Callable[..., np.ndarray], tuple[int, ...]]], list
]

#: The kinds of bad argument every checked function must reject with a ValueError naming it.
BAD_KINDS = ("shape", "nan", "inf", "-inf", "text")


def check_inputs_unchanged(case: Case) -> None:
    """Calling the function leaves its (valid) arguments as they were."""
    func, args, _ = case
    rng = np.random.default_rng(5)
    inputs = [gen(rng, (2,)) for _, gen, _ in args]
    copies = [x.copy() for x in inputs]
    func(*inputs)
    for x, c in zip(inputs, copies, strict=True):
        np.testing.assert_array_equal(x, c)


def check_bad_argument_named(case: Case, k: int, kind: str) -> None:
    """Argument k made bad (wrong shape, NaN, ±inf, not numbers): ValueError naming it first."""
    func, args, _ = case
    rng = np.random.default_rng(2)
    inputs: list[object] = [gen(rng, (2,)) for _, gen, _ in args]
    arg_name, _, tail = args[k]
    bad = np.array(inputs[k], dtype=float)
    if kind == "shape":
        bad = np.ones((2, *tail[:-1], tail[-1] + 1))
    elif kind == "nan":
        bad[(1,) + (0,) * len(tail)] = np.nan
    elif kind in ("inf", "-inf"):
        bad[(0,) + (-1,) * len(tail)] = np.inf if kind == "inf" else -np.inf
    inputs[k] = "not numbers" if kind == "text" else bad
    with pytest.raises(ValueError, match=rf"^{arg_name}\b"):
        func(*inputs)


# ---------------------------------------------------------------------------------------------
# Rigid transforms and joint chains written out (URDF, OPW)
# ---------------------------------------------------------------------------------------------


def trans(x: float, y: float, z: float) -> np.ndarray:
    """4x4 pure translation."""
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def rot_axis(axis: Sequence[float], angle: float) -> np.ndarray:
    """4x4 rotation by ``angle`` about the unit direction of ``axis`` (Rodrigues' formula,
    Murray, Li and Sastry eq. (2.14)), any length of ``axis``."""
    k = np.asarray(axis, dtype=float)
    k = k / np.linalg.norm(k)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * (K @ K)
    return T


def rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """4x4 URDF origin rotation: Rz(yaw) Ry(pitch) Rx(roll), from the three elementary turns."""
    return rot_axis((0, 0, 1), yaw) @ rot_axis((0, 1, 0), pitch) @ rot_axis((1, 0, 0), roll)


def urdf_chain(
    origins: Sequence[Sequence[float]],
    axes: Sequence[Sequence[float]],
    q: np.ndarray,
    T_last_tool: np.ndarray | None = None,
    origin_rpy: Sequence[Sequence[float]] | None = None,
) -> np.ndarray:
    """A URDF serial chain: Π Trans(xyz_i) · R(rpy_i) · Rot(axis_i, q_i), then ``T_last_tool``."""
    T = np.eye(4)
    for i, (origin, axis) in enumerate(zip(origins, axes, strict=True)):
        R = np.eye(4) if origin_rpy is None else rpy(*origin_rpy[i])
        T = T @ trans(*origin) @ R @ rot_axis(axis, q[i])
    return T if T_last_tool is None else T @ T_last_tool


def opw_forward(params: dict[str, float], offsets, signs, q: np.ndarray) -> np.ndarray:
    """The OPW paper's forward kinematics (Brandstötter, Angerer and Hofbaur 2014: wrist centre
    C, R = Rz Ry Rz Ry Rz), with opw_kinematics' joint convention φ_i = s_i q_i − offset_i."""
    a1, a2, b, c1, c2, c3, c4 = (params[k] for k in ("a1", "a2", "b", "c1", "c2", "c3", "c4"))
    phi = np.asarray(signs) * q - np.asarray(offsets)
    psi3 = np.arctan2(a2, c3)
    k = np.hypot(a2, c3)
    cx1 = c2 * np.sin(phi[1]) + k * np.sin(phi[1] + phi[2] + psi3) + a1
    cz1 = c2 * np.cos(phi[1]) + k * np.cos(phi[1] + phi[2] + psi3)
    c0 = np.array(
        [
            cx1 * np.cos(phi[0]) - b * np.sin(phi[0]),
            cx1 * np.sin(phi[0]) + b * np.cos(phi[0]),
            cz1 + c1,
        ]
    )
    z, y = (0, 0, 1), (0, 1, 0)
    R = (
        rot_axis(z, phi[0])
        @ rot_axis(y, phi[1] + phi[2])
        @ rot_axis(z, phi[3])
        @ rot_axis(y, phi[4])
        @ rot_axis(z, phi[5])
    )[:3, :3]
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = c0 + c4 * R[:, 2]
    return T
