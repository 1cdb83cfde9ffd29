"""Frames and units (with_tool, with_base, scaled, in_unit, length_unit), unbounded limits, and
robot files (Robot.save / Robot.load).

Each transformation is checked against an independent statement of what it must do:
fk(with_tool(T)) = fk · T, fk(with_base(T)) = T · fk, fk(scaled(f)) has f times the
translation and the same rotation; and IK of the new robot round-trips.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from reference import rot_axis, rpy, trans
from screwik import Robot, catalog
from screwik.robot import DICT_FORMAT, DICT_VERSION
from screwik.tolerances import FK_CHECK_RTOL

DATA = Path(__file__).parent / "data"
Q = np.random.default_rng(11).uniform(-np.pi, np.pi, size=(40, 6))
T_FLANGE_TCP = trans(0.01, -0.02, 0.15) @ rpy(0.3, -0.2, 1.1)
T_WORLD_BASE = trans(1.5, -0.4, 0.8) @ rpy(np.pi, 0.1, -0.7)


def assert_round_trip(robot: Robot, q: np.ndarray) -> None:
    """The generating joints are among the exact IK solutions; each reproduces its pose."""
    T = robot.fk(q)
    sols = robot.ik(T)
    diff = np.angle(np.exp(1j * (sols.q - q[:, None, :])))
    assert np.all(np.any(np.all(np.abs(diff) < 1e-7, axis=-1) & sols.exact, axis=-1))
    T_back = robot.fk(np.where(sols.exact[..., None], sols.q, 0.0))
    err = np.abs(T_back[..., :3, 3] - T[:, None, :3, 3]).max(axis=-1)
    assert np.all(err[sols.exact] < FK_CHECK_RTOL * robot.length_scale)


# ------------------------------------------------------------------------------ tool / base


@pytest.mark.parametrize("name", ["gsk-rb20", "ur5", "staubli-tx2-60"])
def test_with_tool_is_fk_times_tcp(name: str) -> None:
    robot = catalog.load(name)
    tooled = robot.with_tool(T_FLANGE_TCP)
    np.testing.assert_allclose(tooled.fk(Q), robot.fk(Q) @ T_FLANGE_TCP, rtol=0, atol=1e-14)
    assert (tooled.name, tooled.source, tooled.length_unit) == (
        robot.name, robot.source, robot.length_unit)  # fmt: skip
    np.testing.assert_array_equal(tooled.joint_limits, robot.joint_limits)
    np.testing.assert_array_equal(tooled.axes, robot.axes)  # the joints did not move
    assert robot.fk(np.zeros(6)) == pytest.approx(robot.home)  # the original is unchanged


@pytest.mark.parametrize("name", ["gsk-rb20", "ur5", "fanuc-m20ia"])
def test_with_base_is_base_times_fk(name: str) -> None:
    robot = catalog.load(name)
    placed = robot.with_base(T_WORLD_BASE)
    np.testing.assert_allclose(placed.fk(Q), T_WORLD_BASE @ robot.fk(Q), rtol=0, atol=1e-13)
    # Jacobian columns are twists: they transform by the adjoint of T_world_base.
    R, p = T_WORLD_BASE[:3, :3], T_WORLD_BASE[:3, 3]
    p_hat = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    Ad = np.block([[R, p_hat @ R], [np.zeros((3, 3)), R]])
    np.testing.assert_allclose(placed.jacobian(Q[0]), Ad @ robot.jacobian(Q[0]), atol=1e-13)


def test_tool_and_base_ik_round_trip() -> None:
    """An offset-wrist arm with a TCP and a world placement stays in its family and solves."""
    robot = catalog.load("kuka-kr16-2").with_tool(T_FLANGE_TCP).with_base(T_WORLD_BASE)
    assert robot.family is catalog.load("kuka-kr16-2").family
    assert_round_trip(robot, Q)


@pytest.mark.parametrize(
    ("method", "bad", "message"),
    [
        ("with_tool", np.eye(3), r"T_flange_tcp must have shape \(4, 4\)"),
        ("with_tool", np.diag([2.0, 2.0, 2.0, 1.0]), r"T_flange_tcp .*not a rotation"),
        ("with_base", np.full((4, 4), np.nan), "T_world_base contains NaN"),
    ],
)
def test_bad_frames_are_named(method: str, bad: np.ndarray, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        getattr(catalog.load("ur5"), method)(bad)


# ------------------------------------------------------------------------------ units


def test_scaled_scales_translation_and_keeps_rotation() -> None:
    robot = catalog.load("gsk-rb20")
    mm = robot.scaled(1000.0, unit="mm")
    T_m, T_mm = robot.fk(Q), mm.fk(Q)
    np.testing.assert_allclose(T_mm[..., :3, :3], T_m[..., :3, :3], rtol=0, atol=1e-14)
    np.testing.assert_allclose(T_mm[..., :3, 3], 1000.0 * T_m[..., :3, 3], rtol=0, atol=1e-10)
    assert mm.length_unit == "mm" and robot.length_unit == "m"
    assert mm.length_scale == pytest.approx(1000.0 * robot.length_scale, rel=1e-15)
    np.testing.assert_array_equal(mm.joint_limits is None, robot.joint_limits is None)
    assert mm.name == robot.name and mm.source == robot.source


def test_in_unit_converts_and_round_trips() -> None:
    robot = catalog.load("ur5")
    mm = robot.in_unit("mm")
    assert mm.length_unit == "mm"
    np.testing.assert_allclose(mm.points, 1000.0 * robot.points, rtol=1e-15)
    back = mm.in_unit("m")
    np.testing.assert_allclose(back.fk(Q), robot.fk(Q), rtol=0, atol=1e-14)
    np.testing.assert_allclose(robot.in_unit("cm").points, 100.0 * robot.points, rtol=1e-15)


def test_scaled_robot_solves_the_same_joints() -> None:
    """IK of the arm in millimetres returns the joints of the arm in metres (tolerances scale
    with length_scale)."""
    robot = catalog.load("abb-irb6640").in_unit("mm").with_tool(trans(0.0, 0.0, 120.0))
    assert_round_trip(robot, Q)


def test_scaled_without_unit_keeps_the_label() -> None:
    twice = catalog.load("puma560").scaled(2.0)
    assert twice.length_unit == "m"
    np.testing.assert_allclose(twice.points, 2.0 * catalog.load("puma560").points)


@pytest.mark.parametrize(
    ("args", "kwargs", "message"),
    [
        ((0.0,), {}, "finite number > 0"),
        ((-1000.0,), {}, "finite number > 0"),
        ((np.inf,), {}, "finite number > 0"),
        (("1000",), {}, "factor must be a number"),
        ((True,), {}, "factor must be a number"),
        ((1000.0,), {"unit": "furlong"}, "length_unit must be one of"),
        ((10.0,), {"unit": "mm"}, "does not convert m to mm .*1000"),
    ],
)
def test_bad_scale_arguments(args: tuple, kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        catalog.load("ur5").scaled(*args, **kwargs)


def test_length_unit_is_checked() -> None:
    data = catalog.load("ur5").to_dict()
    with pytest.raises(ValueError, match="length_unit must be one of"):
        Robot.from_dict({**data, "length_unit": "inch"})
    with pytest.raises(ValueError, match="length_unit must be one of"):
        catalog.load("ur5").in_unit("")


# ------------------------------------------------------------------------- unbounded limits


def test_unbounded_limits_are_accepted_and_wrong_way_inf_refused() -> None:
    robot = catalog.load("ur5")
    limits = np.array(robot.joint_limits)
    limits[5] = (-np.inf, np.inf)
    limits[3] = (-np.inf, 1.0)
    free = Robot.from_dict({**robot.to_dict(), "joint_limits": limits.tolist()})
    assert np.isinf(free.joint_limits[5]).all()
    bad = limits.copy()
    bad[0] = (np.inf, np.inf)
    with pytest.raises(ValueError, match=r"joint_limits of joint 1 .*only a lower limit of -inf"):
        Robot.from_poe(robot.axes, robot.points, robot.home, joint_limits=bad)


def test_within_limits_with_unbounded_and_half_bounded_joints() -> None:
    """An unbounded joint keeps its angle; a joint with only an upper bound is shifted to the
    largest θ + 2πn below it; a bounded joint as before."""
    robot = catalog.load("gsk-rb20")
    q = np.array([3.0, 0.2, -0.3, 5.0, 0.4, -6.0])
    sols = robot.ik(robot.fk(q))
    limits = np.array([[-np.inf, np.inf], [-np.pi, np.pi], [-np.pi, np.pi], [-np.inf, 0.0],
                       [-np.pi, np.pi], [-np.inf, np.inf]])  # fmt: skip
    shifted = sols.within_limits(limits)
    M = shifted.n_representatives  # slot k·M + m holds representative combination m of branch k
    assert np.array_equal(shifted.valid.reshape(8, M).any(axis=-1), sols.valid)
    ok = shifted.valid
    branch_q = np.repeat(sols.q, M, axis=0)
    np.testing.assert_allclose(shifted.q[ok][:, [0, 5]], branch_q[ok][:, [0, 5]])
    assert np.all(shifted.q[ok][:, 3] <= 0.0) and np.all(shifted.q[ok][:, 3] > -2 * np.pi)
    np.testing.assert_allclose(np.cos(shifted.q[ok][:, 3]), np.cos(branch_q[ok][:, 3]), atol=1e-12)


# ------------------------------------------------------------------------------- files


def test_save_load_json_round_trip(tmp_path: Path) -> None:
    robot = catalog.load("ur3e").in_unit("mm").with_tool(trans(0, 0, 50.0))
    file = tmp_path / "arm.json"
    robot.save(file)
    data = json.loads(file.read_text())
    assert data["format"] == DICT_FORMAT and data["version"] == DICT_VERSION
    assert data["length_unit"] == "mm"
    again = Robot.load(file)
    np.testing.assert_array_equal(again.fk(Q), robot.fk(Q))
    np.testing.assert_array_equal(again.joint_limits, robot.joint_limits)
    assert (again.name, again.source, again.length_unit) == ("ur3e", robot.source, "mm")


def test_load_urdf_by_suffix() -> None:
    robot = Robot.load(DATA / "kuka_kr16_2.urdf")
    np.testing.assert_array_equal(robot.fk(Q), Robot.from_urdf(DATA / "kuka_kr16_2.urdf").fk(Q))


def test_old_dicts_without_format_keys_still_load() -> None:
    data = catalog.load("ur5").to_dict()
    for key in ("format", "version", "length_unit"):
        del data[key]
    assert Robot.from_dict(data).length_unit == "m"


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("arm.yaml", "a: 1", r"unknown suffix '\.yaml'; known: \.json .*\.urdf"),
        ("arm", "", r"unknown suffix ''"),
        ("arm.json", "{not json", r"not valid JSON: .* line 1, column 2"),
        ("arm.json", "[1, 2]", "robot data must be a mapping"),
        ("arm.json", '{"format": "other", "axes": 1, "points": 1, "home": 1}', "format 'other'"),
        ("arm.json", '{"version": 99, "axes": 1, "points": 1, "home": 1}', "newer than"),
        ("arm.urdf", "<robot", "malformed XML"),
    ],
)
def test_bad_files_are_named(tmp_path: Path, name: str, content: str, message: str) -> None:
    file = tmp_path / name
    file.write_text(content)
    with pytest.raises(ValueError, match=message):
        Robot.load(file)


def test_missing_file_and_bad_save_suffix(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="cannot read robot file"):
        Robot.load(tmp_path / "absent.json")
    with pytest.raises(ValueError, match=r"use a \.json suffix"):
        catalog.load("ur5").save(tmp_path / "arm.urdf")
    with pytest.raises(ValueError, match="cannot write robot file"):
        catalog.load("ur5").save(tmp_path / "no" / "such" / "dir.json")


def test_rot_axis_reference_is_a_rotation() -> None:
    """The reference helper itself: Rot(z, π/2) maps x to y."""
    np.testing.assert_allclose(rot_axis((0, 0, 1), np.pi / 2)[:3, 0], (0, 1, 0), atol=1e-15)


# ------------------------------------------------------------------------------ readers are data


def _runtime_imports(module: Path) -> set[str]:
    """The modules a source file imports when it runs (imports under TYPE_CHECKING left out),
    relative imports written with their dots."""
    import ast

    tree = ast.parse(module.read_text(encoding="utf-8"))
    typing_only: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            typing_only.update(id(n) for child in node.body for n in ast.walk(child))
    names = set()
    for node in ast.walk(tree):
        if id(node) in typing_only:
            continue
        if isinstance(node, ast.ImportFrom):
            base = "." * node.level + (node.module or "")
            names.add(base)
            names.update(f"{base}.{alias.name}".replace("..", ".") for alias in node.names)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


@pytest.mark.parametrize("module", ["urdf.py", "robot_files.py"])
def test_readers_do_not_import_the_robot_module(module: str) -> None:
    """The readers return plain data and Robot builds itself: no import cycle with robot.py."""
    import screwik

    imports = _runtime_imports(Path(screwik.__file__).parent / module)
    assert imports  # the parse saw the file's imports
    assert not {".robot", "screwik.robot", ".Robot", "screwik.Robot"} & imports, imports


def test_readers_return_the_data_robot_builds_itself_from(tmp_path: Path) -> None:
    from screwik.robot_files import read_robot_file, write_robot_file
    from screwik.urdf import read_urdf

    data = read_urdf(DATA / "kuka_kr16_2.urdf")
    assert isinstance(data, dict) and data["length_unit"] == "m"
    assert {"axes", "points", "home", "joint_limits", "name", "source"} < set(data)
    np.testing.assert_array_equal(
        Robot.from_dict(data).fk(Q), Robot.from_urdf(DATA / "kuka_kr16_2.urdf").fk(Q)
    )
    robot = catalog.load("ur5")
    write_robot_file(robot.to_dict(), tmp_path / "arm.json")
    assert read_robot_file(tmp_path / "arm.json") == json.loads(json.dumps(robot.to_dict()))
    assert read_robot_file(DATA / "kuka_kr16_2.urdf")["source"] == data["source"]
