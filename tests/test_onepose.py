"""The one-pose C call (``screwik._onepose``): the same answers as the Python face, bit for bit.

A one-pose ``robot.ik(T)`` of a compiled solver crosses from Python to its kernel in one C call
(:mod:`screwik.solvers._base`). These tests hold it to the Python face, which converts and checks
every input the C call is not made for, and to the batch driver:

* on seeded random poses, poses at the wrist and shoulder singularities, poses out of reach and
  rounded ones, with and without a seed, the C call, the Python face and the batch kernel give
  the same q, flags and input rotation error (the reference is the batch kernel, a separate
  compiled path);
* every input it does not take (a list, float32, a byte-swapped or subclassed array, a seed that
  is a list, float32, strided or NaN) reaches the Python face and gets its answer or its error;
* a refused pose gets the Python face's message; misuse of the C function is an error, not a
  crash; the result's arrays are owned by the result alone (no reference leaked or lost).
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from screwik import IKSolutions, catalog
from screwik._target import STATUS_MESSAGES
from screwik.solvers import _base

ARMS = ("gsk-rb20", "ur5")


def _poses(robot, rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray | None]]:
    """(pose, seed) pairs: random, wrist singular (θ5 = 0), shoulder singular (the wrist centre on
    axis 1, as far as random joints put it there: none needed), out of reach, rounded."""
    q = rng.uniform(-np.pi, np.pi, (40, 6))
    q[:8, 4] = 0.0  # axes 4 and 6 aligned: θ4 from the seed
    T = robot.fk(q)
    far = T[8:14].copy()
    far[:, :3, 3] *= 3.0  # beyond reach: least squares
    rounded = np.round(T[14:20], 6)  # a pose printed to 6 digits: the rotation made exact
    poses = [*T, *far, *rounded]
    seeds = rng.uniform(-np.pi, np.pi, (len(poses), 6))
    return [(p, None) for p in poses] + [(p, s) for p, s in zip(poses, seeds, strict=True)]


def _python_face(name: str):
    """solve(T, seed) through the Python face's conversion of a pose and seed given as lists,
    then the C kernel (the one kernel of the family: the reference is then the batch, below)."""
    solver = catalog.load(name)._ik_solver
    return lambda T, seed: solver.solve(T.tolist(), None if seed is None else seed.tolist())


def _same(a, b) -> bool:
    return (
        np.array_equal(a.q, b.q, equal_nan=True)
        and np.array_equal(a.flags, b.flags)
        and np.array_equal(a.input_rotation_error, b.input_rotation_error)
    )


def test_every_family_kernel_is_in_the_table() -> None:
    """The C core's table names every family the solvers ask for, with its slot count."""
    from screwik import _onepose

    table = _onepose.kernels
    for name, K in [("offset_wrist", 8), ("ur_type", 8), ("spherical_wrist", 8),
                    ("three_parallel", 8), ("general", 16)]:  # fmt: skip
        assert table[name][0] != 0 and table[name][1] == K, name
    assert catalog.load("gsk-rb20")._ik_solver._address == table["offset_wrist"][0]


@pytest.mark.parametrize("name", ARMS)
def test_c_call_equals_python_face_and_batch(name: str) -> None:
    rng = np.random.default_rng(7)
    robot = catalog.load(name)
    python_face = _python_face(name)
    cases = _poses(robot, rng)
    seen = np.zeros(3, dtype=bool)  # the cases reach: an exact, a least-squares, a singular slot
    for T, seed in cases:
        c_call = robot.ik(T, seed)
        face = python_face(T, seed)
        batch = robot.ik(T[None], None if seed is None else seed[None])
        assert _same(c_call, face), (T, seed)
        assert np.array_equal(c_call.q, batch.q[0], equal_nan=True)
        assert np.array_equal(c_call.flags, batch.flags[:, 0])
        assert c_call.input_rotation_error == batch.input_rotation_error[0]
        seen |= [c_call.exact.any(), c_call.least_squares.any(), c_call.singular.any()]
    assert seen.all(), seen  # else the comparison never met one of the three kinds of answer
    # And in one batch large enough for the threads of the batch driver (PARALLEL_MIN).
    repeats = -(-_base.PARALLEL_MIN // len(cases))
    poses = np.stack([T for T, _ in cases] * repeats)
    seeds = np.stack([np.zeros(6) if s is None else s for _, s in cases] * repeats)
    many = robot.ik(poses, seeds)
    for i, (T, seed) in enumerate(cases * repeats):
        one = robot.ik(T, seed)
        assert np.array_equal(one.q, many.q[i], equal_nan=True)
        assert np.array_equal(one.flags, many.flags[:, i])
    # The cases reach what they are meant to: singular, least-squares and rounded poses.
    results = [robot.ik(T, seed) for T, seed in cases]
    assert any(r.singular.any() for r in results)
    assert any(r.least_squares.any() for r in results)
    assert any(r.input_rotation_error > 0.0 for r in results)


@pytest.mark.parametrize(
    "name", ["staubli-tx2-60", "ur10e", "franka-panda-j5-locked", "fanuc-crx-10ia-l"]
)
def test_c_call_equals_batch_other_solvers(name: str) -> None:
    """The C faces of the other closed forms (the reversed chain reaches its inner solver's) and
    of the general solver (the CRX), whose one-pose call and batch run one C kernel."""
    rng = np.random.default_rng(3)
    robot = catalog.load(name)
    for T, seed in _poses(robot, rng)[::3]:
        one = robot.ik(T, seed)
        batch = robot.ik(T[None], None if seed is None else seed[None])
        assert np.array_equal(one.q, batch.q[0], equal_nan=True)
        assert np.array_equal(one.flags, batch.flags[:, 0])


def _other_inputs(T: np.ndarray) -> dict[str, object]:
    swapped = T.astype(T.dtype.newbyteorder(">"))

    class Pose(np.ndarray):
        pass

    wide = np.zeros((4, 8))
    wide[:, ::2] = T
    return {
        "list": T.tolist(),
        "float32": T.astype(np.float32),
        "byte-swapped": swapped,
        "subclass": T.view(Pose),
        "strided view": wide[:, ::2],
        "Fortran order": np.asfortranarray(T),
        "read-only": np.array(T),
    }


@pytest.mark.parametrize("kind", sorted(_other_inputs(np.eye(4))))
def test_every_other_pose_input(kind: str) -> None:
    robot = catalog.load("gsk-rb20")
    T = robot.fk(np.array([0.3, -0.2, 0.5, 0.1, 0.7, -0.4]))
    other = _other_inputs(T)[kind]
    if kind == "read-only":
        other.setflags(write=False)  # type: ignore[union-attr]
    got, want = robot.ik(other), robot.ik(np.asarray(other, dtype=np.float64))
    assert np.array_equal(got.q, want.q, equal_nan=True)
    assert np.array_equal(got.flags, want.flags)
    assert got.q.shape == (8, 6) and got.valid.shape == (8,)


@pytest.mark.parametrize(
    "seed",
    [
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
        np.array([[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]]),
        np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6], dtype=np.float32),
        np.arange(12.0)[::2] / 10.0,
        np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]).astype(">f8"),
    ],
    ids=["list", "(1, 6)", "float32", "strided", "byte-swapped"],
)
def test_every_seed_form(seed: object) -> None:
    robot = catalog.load("ur5")
    T = robot.fk(np.array([0.3, -0.2, 0.5, 0.1, 0.0, -0.4]))  # θ5 = 0: the seed decides
    plain = np.ascontiguousarray(np.asarray(seed, dtype=np.float64).reshape(6))
    got, want = robot.ik(T, seed), robot.ik(T, plain)
    assert np.array_equal(got.q, want.q, equal_nan=True)
    assert np.array_equal(got.flags, want.flags)
    assert got.singular.any()
    assert not np.array_equal(got.q, robot.ik(T).q, equal_nan=True)  # the seed was read


@pytest.mark.parametrize(
    ("seed", "message"),
    [
        (np.array([0.0, 0.0, np.nan, 0.0, 0.0, 0.0]), "seed contains NaN"),
        (np.zeros(5), "seed must have shape"),
        (np.zeros((2, 6)), "seed must have shape"),
        (np.zeros((2, 3)), "seed must have shape"),  # 6 numbers, but not a seed's shape
        (np.zeros((3, 2)), "seed must have shape"),
        (np.zeros((6, 1)), "seed must have shape"),
    ],
)
def test_bad_seeds_get_the_python_message(seed: np.ndarray, message: str) -> None:
    robot = catalog.load("gsk-rb20")
    with pytest.raises(ValueError, match=message):
        robot.ik(np.eye(4), seed)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda T: T.__setitem__((0, 3), np.nan), "T contains NaN or infinity"),
        (lambda T: T.__setitem__((3, 0), 0.5), "bottom row"),
        (lambda T: T.__setitem__((0, 0), 2.0), "not a rotation"),
        (lambda T: T.__setitem__((0, 3), 1e9), "length scale"),
    ],
    ids=["NaN", "bottom row", "not a rotation", "too far"],
)
def test_refused_poses_get_the_python_message(change, message: str) -> None:
    robot = catalog.load("gsk-rb20")
    T = robot.fk(np.full(6, 0.2))
    change(T)
    with pytest.raises(ValueError, match=message) as c_error:
        robot.ik(T)
    with pytest.raises(ValueError) as face_error:  # the Python face's conversion, then C
        robot._ik_solver.solve(T.tolist())
    assert str(c_error.value) == str(face_error.value)
    # The Python face's message of the batch, which the C core's driver reports as a status.
    with pytest.raises(ValueError) as batch_error:
        robot.ik(T[None])
    assert str(batch_error.value) == str(c_error.value).replace("T ", "T at index (0,) ", 1)


def test_misuse_of_the_c_function_is_an_error() -> None:
    from screwik import _onepose

    solver = catalog.load("gsk-rb20")._ik_solver
    solver.solve(np.eye(4))
    address, params = solver._address, solver._params
    with pytest.raises(TypeError, match="5 arguments"):
        _onepose.solve(address, params, np.eye(4))
    with pytest.raises(ValueError, match="K must be positive"):
        _onepose.solve(address, params, np.eye(4), 0, None)
    with pytest.raises(ValueError, match="null"):
        _onepose.solve(0, params, np.eye(4), 8, None)
    with pytest.raises(TypeError, match="params"):
        _onepose.solve(address, params[::2], np.eye(4), 8, None)
    assert _onepose.solve(address, params, np.eye(3), 8, None) is NotImplemented


@pytest.mark.parametrize("returned", [-99.0, -0.5, float("nan")])
def test_a_kernel_answer_that_is_no_status_is_an_error(returned: float) -> None:
    """Not a refusal screwik's kernels make (their -status is one of STATUS_MESSAGES): said, not
    read as a message index or as an answer. The odd kernel is a C function made by ctypes with
    the kernels' signature (kernels.h)."""
    import ctypes

    from screwik import _onepose

    signature = ctypes.CFUNCTYPE(
        ctypes.c_double,
        ctypes.POINTER(ctypes.c_double),
        ctypes.c_ssize_t,
        ctypes.POINTER(ctypes.c_double),
        ctypes.POINTER(ctypes.c_double),
        ctypes.POINTER(ctypes.c_bool),
    )
    kernel = signature(lambda P, n, T, q, flags: returned)
    address = ctypes.cast(kernel, ctypes.c_void_p).value
    params = catalog.load("gsk-rb20")._ik_solver._params
    with pytest.raises(RuntimeError, match="unknown refusal"):
        _onepose.solve(address, params, np.eye(4), 8, None)


def test_no_reference_leaked_or_lost() -> None:
    """The result owns its arrays (one reference each); a refusal keeps the message."""
    robot = catalog.load("ur5")
    T = robot.fk(np.full(6, 0.4))
    result = robot.ik(T)
    # A result built by the one constructor from Python (a new instance, fresh arrays). The
    # rotation error's float is read from its slot: the C call's references are under test.
    face = IKSolutions._from_kernel(
        np.empty((8, 6)),
        np.empty(result.flags.shape, dtype=np.bool_),
        float(np.float64(result._rotation_error)),
    )
    # The same counts as the result the Python face builds: held by the result alone.
    assert sys.getrefcount(result.q) == sys.getrefcount(face.q)
    assert sys.getrefcount(result.flags) == sys.getrefcount(face.flags)
    assert sys.getrefcount(result) == sys.getrefcount(face)
    assert sys.getrefcount(result._rotation_error) == sys.getrefcount(face._rotation_error)
    bad = T.copy()
    bad[0, 0] = np.nan
    message = STATUS_MESSAGES[1]
    before = sys.getrefcount(message)
    for _ in range(1000):
        with pytest.raises(ValueError):
            robot.ik(bad)
    assert sys.getrefcount(message) == before
    cls = type(result)
    before = sys.getrefcount(cls)
    kept = []
    for _ in range(100):
        kept.append(robot.ik(T))
    assert sys.getrefcount(cls) == before + 100  # each instance holds its type
    del kept
    assert sys.getrefcount(cls) == before
