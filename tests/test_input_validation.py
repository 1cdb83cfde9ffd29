"""Every public entry point, fed arbitrary arrays: a clear ValueError or a finite answer.

Property-based (hypothesis): arrays of any small shape, of dtypes float64, float32, int, bool and
complex, with NaN, ±inf and magnitudes up to 1e300 among ordinary numbers, plus nested lists,
text and None, are handed to ``Robot.fk``, ``Robot.jacobian``, ``Robot.ik`` (pose and seed),
``lie``, ``poses`` and ``subproblems``. Each call must either return arrays of the documented
shape that are finite wherever the function promises finiteness, or raise ``ValueError`` whose
message starts with the name of the offending argument; any other exception is a failure.

Regressions (issue 10): the pose T[0, 3] = 1e155 came back with 8 solutions flagged exact, all
NaN (item 2; on 5da21c4 its test failed with "DID NOT RAISE"); complex input was cast silently
(numpy's ComplexWarning only) by ``Robot.fk``, ``Robot.jacobian``, ``lie``, ``poses`` and
``subproblems``, and ``Robot.ik`` refused a seed of shape (1, 6) for one pose (item 6; on
5da21c4 the complex tests failed with "DID NOT RAISE" and the seed test with "seed must have
shape (6,)").
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from screwik import catalog, lie, poses, subproblems

ROBOT = catalog.load("gsk-rb20")
POSE = ROBOT.fk(np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]))

numbers = st.one_of(
    st.floats(-10.0, 10.0),
    st.sampled_from([0.0, 1.0, -1.0, np.nan, np.inf, -np.inf, 1e300, -1e300, 1e-300, 1e155]),
)
dtypes = st.sampled_from([np.float64, np.float32, np.int64, np.bool_, np.complex128])


@st.composite
def arrays(draw: st.DrawFn, tail: tuple[int, ...]) -> object:
    """Mostly arrays ending in ``tail`` (the valid trailing shape), sometimes another shape,
    a dtype other than float64, a list, text or None."""
    kind = draw(st.sampled_from(["array"] * 6 + ["other-shape", "list", "text", "none"]))
    if kind == "text":
        return draw(st.text(max_size=5))
    if kind == "none":
        return None
    batch = draw(st.sampled_from([(), (1,), (2,), (2, 1)]))
    shape = batch + tail
    if kind == "other-shape":
        shape = draw(hnp.array_shapes(min_dims=0, max_dims=3, max_side=5))
    values = draw(hnp.arrays(np.float64, shape, elements=numbers))
    dtype = draw(dtypes)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        arr = values.astype(dtype)
    return arr.tolist() if kind == "list" else arr


def call(func: Callable[..., object], *args: object) -> object:
    """func(*args), with numpy's warnings turned into errors (a silent cast is a failure)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return func(*args)


def check(func: Callable[..., object], names: list[str], args: list[object]) -> object | None:
    """A result, or None after a ValueError that names one of the arguments first."""
    try:
        return call(func, *args)
    except ValueError as exc:
        message = str(exc)
        assert any(message.startswith(n) for n in names), message
        return None


def finite(*outputs: object) -> bool:
    return all(np.all(np.isfinite(np.asarray(o))) for o in outputs)


def all_finite_real(*args: object) -> bool:
    """Every argument an array of finite real numbers (complex, NaN, inf excluded)."""
    for a in args:
        arr = np.asarray(a) if not isinstance(a, str) and a is not None else None
        if arr is None or arr.dtype.kind not in "fiub" or not np.all(np.isfinite(arr)):
            return False
    return True


@given(q=arrays((6,)))
def test_fk_and_jacobian(q: object) -> None:
    for method, tail in ((ROBOT.fk, (4, 4)), (ROBOT.jacobian, (6, 6))):
        out = check(method, ["q"], [q])
        if out is not None:
            arr = np.asarray(out)
            assert arr.shape == np.shape(q)[:-1] + tail
            assert finite(arr)


@given(T=arrays((4, 4)), seed=st.one_of(st.none(), arrays((6,))), base=st.booleans())
def test_ik(T: object, seed: object, base: bool) -> None:
    if base and isinstance(T, np.ndarray) and T.shape[-2:] == (4, 4):  # a valid pose, T's dtype
        T = np.broadcast_to(POSE, T.shape).astype(T.dtype)
    sol = check(ROBOT.ik, ["T", "seed"], [T, seed])
    if sol is not None:
        q = sol.q  # type: ignore[attr-defined]
        assert q.shape == (*np.shape(T)[:-2], 8, 6)
        assert np.all(np.isfinite(q[sol.valid]))  # type: ignore[attr-defined]


LIE = {
    "hat": (lie.hat, [(3,)], ["w"]),
    "vee": (lie.vee, [(3, 3)], ["W"]),
    "exp_so3": (lie.exp_so3, [(3,)], ["rotvec"]),
    "log_so3": (lie.log_so3, [(3, 3)], ["R"]),
    "joint_twist": (lie.joint_twist, [(3,), (3,)], ["axis", "point"]),
    "twist_hat": (lie.twist_hat, [(6,)], ["xi"]),
    "twist_vee": (lie.twist_vee, [(4, 4)], ["X"]),
    "exp_se3": (lie.exp_se3, [(6,)], ["xi"]),
    "log_se3": (lie.log_se3, [(4, 4)], ["T"]),
    "adjoint": (lie.adjoint, [(4, 4)], ["T"]),
    "inv_se3": (lie.inv_se3, [(4, 4)], ["T"]),
    "pose_error": (lie.pose_error, [(4, 4), (4, 4)], ["T_a", "T_b"]),
    "rotation_from_xyz_fixed": (poses.rotation_from_xyz_fixed, [(3,)], ["angles"]),
    "xyz_fixed_from_rotation": (poses.xyz_fixed_from_rotation, [(3, 3)], ["R"]),
    "pose_from_xyz_fixed": (poses.pose_from_xyz_fixed, [(3,), (3,)], ["position", "angles"]),
    "xyz_fixed_from_pose": (poses.xyz_fixed_from_pose, [(4, 4)], ["T"]),
    "nearest_rotation": (poses.nearest_rotation, [(3, 3)], ["M"]),
    "sp1": (subproblems.sp1, [(3,), (3,), (3,)], ["p", "q", "k"]),
    "sp2": (subproblems.sp2, [(3,), (3,), (3,), (3,)], ["p", "q", "k1", "k2"]),
    "sp3": (subproblems.sp3, [(3,), (3,), (3,), ()], ["p", "q", "k", "delta"]),
    "sp4": (subproblems.sp4, [(3,), (3,), (3,), ()], ["h", "p", "k", "d"]),
}


@pytest.mark.parametrize("name", sorted(LIE))
@given(data=st.data())
def test_lie_poses_subproblems(name: str, data: st.DataObject) -> None:
    func, tails, names = LIE[name]
    args = [data.draw(arrays(t), label=n) for t, n in zip(tails, names, strict=True)]
    out = check(func, names, args)
    if out is None:
        return
    outputs = [out] if not isinstance(out, tuple) else list(out)
    if hasattr(out, "theta"):
        outputs = [out.theta]  # type: ignore[attr-defined]
    if all_finite_real(*args):  # accepted (magnitudes beyond MAX_MAGNITUDE are refused)
        assert finite(*outputs), (name, args, outputs)


# --------------------------------------------------------------- the issue's regressions

COMPLEX = np.zeros(6) + 0j


@pytest.mark.parametrize(
    ("func", "args", "name"),
    [
        (ROBOT.fk, (COMPLEX,), "q"),
        (ROBOT.jacobian, (COMPLEX,), "q"),
        (ROBOT.ik, (POSE.astype(complex),), "T"),
        (ROBOT.ik, (POSE, COMPLEX), "seed"),
        (lie.exp_se3, (COMPLEX,), "xi"),
        (lie.log_so3, (POSE[:3, :3].astype(complex),), "R"),
        (poses.xyz_fixed_from_pose, (POSE.astype(complex),), "T"),
        (subproblems.sp1, ([1j, 0, 0], [0, 1, 0], [0, 0, 1]), "p"),
    ],
)
def test_complex_input_is_refused(func: Callable[..., object], args: tuple, name: str) -> None:
    with pytest.raises(ValueError, match=rf"^{name} must be real"):
        call(func, *args)


def test_seed_of_shape_1_6_for_one_pose() -> None:
    q = np.array([0.3, -0.4, 0.5, 0.7, 0.0, -1.2])  # wrist-singular: the seed decides θ4
    T = ROBOT.fk(q)
    seed = np.array([[0.0, 0.0, 0.0, 1.1, 0.0, 0.0]])
    one = ROBOT.ik(T, seed)
    assert one.q.shape == (8, 6)
    np.testing.assert_array_equal(one.q, ROBOT.ik(T, seed[0]).q, strict=True)
    with pytest.raises(ValueError, match=r"^seed must have shape"):
        ROBOT.ik(T, np.zeros((2, 6)))


def test_joint_limits_refuse_complex() -> None:
    with pytest.raises(ValueError, match=r"^joint_limits must be real"):
        ROBOT.ik(POSE).within_limits(np.zeros((6, 2)) + 0j)
    data = ROBOT.to_dict()
    data["joint_limits"] = np.zeros((6, 2), dtype=complex)
    with pytest.raises(ValueError, match=r"^joint_limits must be real"):
        type(ROBOT).from_dict(data)


def test_issue_pose_1e155_is_refused_not_nan() -> None:
    """The issue's case: T[0, 3] = 1e155 on the GSK-RB20 gave 8 exact NaN solutions."""
    robot = catalog.load("gsk-rb20")
    T = robot.fk(np.deg2rad([-4.57, 8.88, 17.94, 0.0, 61.88, 37.39]))
    T[0, 3] = 1e155
    with pytest.raises(ValueError, match="unit of length"):
        robot.ik(T)
