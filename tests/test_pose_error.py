"""A refused pose is a PoseError that carries its index; the result's fields have one owner.

Every solver path (the one-pose C call, the batch driver, the reversed chain, the refined
calibrated arm chunk by chunk) raises :class:`screwik.PoseError` with the pose's index in the
batch shape and the rule it breaks; the message is for people, the same text as before. The
structure tests hold the contract of issue 18: the fields of :class:`~screwik.IKSolutions` are
touched by ``solutions.py`` alone, and the packed chain's length scale is read through
``chain_scale`` alone.
"""

from __future__ import annotations

import ast
import pickle
import re
from pathlib import Path

import numpy as np
import pytest

import screwik
from closed_form_checks import calibrated
from screwik import PoseError, catalog
from screwik._target import NOT_FINITE, NOT_ROTATION, STATUS_MESSAGES, TOO_FAR
from screwik.solvers import refined
from screwik.solvers.refined import RefinedSolver
from screwik.solvers.reversed import ReversedSolver, reversed_robot

SOURCE = Path(__file__).resolve().parents[1] / "src" / "screwik"


def _poses(robot: screwik.Robot, batch: tuple[int, ...], seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.array(robot.fk(rng.uniform(-np.pi, np.pi, size=(*batch, 6))))


def _check(exc: PoseError, index: tuple[int, ...], status: int) -> None:
    assert isinstance(exc, ValueError)
    assert exc.index == index and exc.status == status
    where = f" at index {index}" if index else ""
    assert str(exc) == f"T{where} {STATUS_MESSAGES[status]}"


def test_one_pose_refused_by_the_c_call_has_the_empty_index() -> None:
    robot = catalog.load("gsk-rb20")
    T = _poses(robot, ())
    T[0, 3] = np.nan
    with pytest.raises(PoseError) as c_call:
        robot.ik(T)
    _check(c_call.value, (), NOT_FINITE)
    with pytest.raises(PoseError) as face:  # a list: converted by the Python face, then C
        robot.ik(T.tolist())
    _check(face.value, (), NOT_FINITE)


def test_batch_names_the_first_bad_pose_by_its_multi_dimensional_index() -> None:
    robot = catalog.load("ur5")
    T = _poses(robot, (2, 3, 4))
    T[1, 2, 0, 0, 0] = 2.0  # not a rotation
    T[1, 2, 3, 0, 3] = 1e9  # too far, but later in C order
    with pytest.raises(PoseError) as error:
        robot.ik(T)
    _check(error.value, (1, 2, 0), NOT_ROTATION)


def test_reversed_arm_one_pose_and_batch() -> None:
    robot = reversed_robot(catalog.load("gsk-rb20"))  # solved from the tool end
    assert isinstance(robot._ik_solver, ReversedSolver)
    T = _poses(robot, (3, 2))
    bad = T[2, 1].copy()
    bad[0, 3] = np.inf
    with pytest.raises(PoseError) as one:
        robot.ik(bad)
    _check(one.value, (), NOT_FINITE)
    T[2, 1] = bad
    with pytest.raises(PoseError) as batch:
        robot.ik(T)
    _check(batch.value, (2, 1), NOT_FINITE)


def test_calibrated_arm_names_the_pose_in_the_whole_batch(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A large batch of a refined arm is solved in chunks: the index of a pose in its chunk is
    turned into its index in the whole batch (small chunks here, to have several)."""
    robot = calibrated(catalog.load("gsk-rb20"), 1e-5, 1e-5, np.random.default_rng(3))
    assert isinstance(robot._ik_solver, RefinedSolver)
    T = _poses(robot, (3, 5))
    T[2, 1, 0, 3] = 1e9 * robot.length_scale  # flat index 11: pose 3 of the third chunk
    monkeypatch.setattr(refined, "CHUNK_POSES", 4)
    with pytest.raises(PoseError) as chunked:
        robot.ik(T)
    _check(chunked.value, (2, 1), TOO_FAR)
    monkeypatch.setattr(refined, "CHUNK_POSES", 10**6)
    with pytest.raises(PoseError) as whole:
        robot.ik(T)
    _check(whole.value, (2, 1), TOO_FAR)
    with pytest.raises(PoseError) as one:
        robot.ik(T[2, 1])
    _check(one.value, (), TOO_FAR)


def test_pose_error_survives_pickling() -> None:
    """A refusal raised in a worker process reaches the caller whole."""
    error = pickle.loads(pickle.dumps(PoseError((4, 0), NOT_FINITE)))
    _check(error, (4, 0), NOT_FINITE)


def test_only_solutions_touches_the_private_fields_of_the_result() -> None:
    private = {"_flags", "_rotation_error"}
    offenders = []
    for path in sorted(SOURCE.rglob("*.py")):
        if path.name == "solutions.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Attribute) and node.attr in private:
                offenders.append(f"{path.relative_to(SOURCE)}:{node.lineno}")
    for path in sorted([*SOURCE.rglob("*.c"), *SOURCE.rglob("*.h")]):
        text = path.read_text(encoding="utf-8")
        for name in private:
            if f'"{name}"' in text:
                offenders.append(f"{path.relative_to(SOURCE)}: {name}")
    assert offenders == []


def test_the_packed_chain_length_scale_has_one_reader() -> None:
    """``chain_scale`` of chain.h is how C reads the packed chain's length scale."""
    offenders = []
    for path in sorted([*SOURCE.rglob("*.c"), *SOURCE.rglob("*.h")]):
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if re.search(r"CHAIN_SIZE\s*-\s*1|\[\s*CHAIN_SCALE\s*\]", line) and not (
                path.name == "chain.h" and "static inline double chain_scale" in line
            ):
                offenders.append(f"{path.relative_to(SOURCE)}:{number}")
    assert offenders == []
