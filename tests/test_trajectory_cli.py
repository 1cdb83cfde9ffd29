"""``screwik trajectory``: outputs read back (CSV columns, JSON schema), bad files, pictures.

The paper's task (Table 3, 55 points) is the reference: its poses are read back from the CSV and
compared with Table 3 at the waypoints, and each row's joints are put through FK here.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from screwik import catalog
from screwik.cli import main
from screwik.paper import PAPER_TABLE3
from screwik.poses import pose_from_xyz_fixed
from screwik.tolerances import FK_CHECK_RTOL


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def read_csv(file: Path) -> tuple[list[str], list[dict[str, str]]]:
    with open(file, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        return list(reader.fieldnames or []), list(reader)


def test_paper_task_outputs_read_back(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "trajectory", "--paper", "--out", str(tmp_path), "--time", "10")
    assert code == 0, err
    assert "55 points" in out and "solved: 55 of 55" in out and "largest joint step" in out
    assert "events: singular at 0" in out and "the paper: 166.02 ms" in out
    header, rows = read_csv(tmp_path / "trajectory.csv")
    pose_columns = ["x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"]
    assert header[:9] == ["index", "parameter", "waypoint", *pose_columns]
    assert [f"q{j}_deg" for j in range(1, 7)] == header[9:15]
    for flag in ("solved", "singular", "out_of_reach", "joint_limit", "branch_change"):
        assert flag in header
    assert "qd6_deg_per_s" in header and "qdd1_deg_per_s2" in header and "time_s" in header
    assert len(rows) == 55
    robot = catalog.load("gsk-rb20")
    q = np.deg2rad([[float(r[f"q{j}_deg"]) for j in range(1, 7)] for r in rows])
    position = np.array([[float(r[c]) for c in ("x_mm", "y_mm", "z_mm")] for r in rows])
    angles = np.deg2rad([[float(r[c]) for c in ("rx_deg", "ry_deg", "rz_deg")] for r in rows])
    T = pose_from_xyz_fixed(position / 1000.0, angles)
    err_p = np.linalg.norm(robot.fk(q)[:, :3, 3] - T[:, :3, 3], axis=-1)
    assert err_p.max() < 1e3 * FK_CHECK_RTOL * robot.length_scale  # CSV repr round trip
    waypoints = [(int(r["waypoint"]), int(r["index"])) for r in rows if r["waypoint"]]
    assert [w for w, _ in waypoints] == [1, 2, 3, 4, 5, 6]
    table3 = np.array(PAPER_TABLE3)
    for w, i in waypoints:
        np.testing.assert_allclose(position[i], table3[w - 1, :3], atol=1e-9)
    assert all(r["solved"] == "1" and r["branch_change"] == "0" for r in rows)

    doc = json.loads((tmp_path / "trajectory.json").read_text())
    assert doc["format"] == "screwik-trajectory/1"
    assert doc["units"] == {"length": "mm", "angle": "deg", "time": "s"}
    assert doc["path"]["shape"] == "cubic" and doc["path"]["points"] == 55
    assert doc["path"]["waypoint_points"] == [0, 11, 22, 33, 44, 54]
    trajectory = doc["trajectory"]
    assert set(trajectory) >= {"parameter", "position", "angles", "joints", "slot", "flags"}
    np.testing.assert_allclose(np.deg2rad(trajectory["joints"]), q, atol=1e-12)
    assert all(trajectory["flags"]["solved"]) and not any(trajectory["flags"]["branch_change"])
    summary = doc["summary"]
    assert summary["points"] == 55 and summary["solved"] == 55 and summary["followed"]
    assert summary["events"] == [{"point": 0, "event": "singular"}]
    assert summary["paper_ik_time_ms"] == 166.02 and summary["ik_time_ms"] > 0
    assert summary["largest_step"]["joint"] in range(1, 7)
    assert len(doc["rates"]["velocity"]) == 55 and doc["rates"]["law"] == "quintic"


def test_ik_time_is_the_time_of_the_solve_that_followed_the_path(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The printed IK time is follow's own (the solver built before it), and the path's poses
    are solved in one batched call, not again to time them."""
    import dataclasses

    import screwik.trajectory
    from screwik.robot import Robot

    batched: list[int] = []
    ik = Robot.ik

    def counting_ik(self: Robot, T: np.ndarray, *args: object, **kwargs: object) -> object:
        if np.ndim(T) == 3:
            batched.append(len(T))
        return ik(self, T, *args, **kwargs)

    follow = screwik.trajectory.follow

    def timed_follow(robot: Robot, *args: object, **kwargs: object) -> object:
        assert "_ik_solver" in robot.__dict__  # built before, so not inside the timed solve
        result = follow(robot, *args, **kwargs)
        assert 0.0 < result.ik_seconds < 10.0
        return dataclasses.replace(result, ik_seconds=0.123456)

    monkeypatch.setattr(Robot, "ik", counting_ik)
    monkeypatch.setattr(screwik.trajectory, "follow", timed_follow)
    code, out, err = run(capsys, "trajectory", "--paper", "--out", str(tmp_path))
    assert code == 0, err
    assert batched == [55]
    assert "IK time: 123.456 ms for 55 poses (the path's one batched solve" in out
    summary = json.loads((tmp_path / "trajectory.json").read_text())["summary"]
    assert summary["ik_time_ms"] == pytest.approx(123.456, rel=1e-12)


def test_waypoint_file_in_metres_and_radians(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    table = np.array(PAPER_TABLE3)
    rows = np.concatenate([table[:, :3] / 1000.0, np.deg2rad(table[:, 3:])], axis=-1)
    file = tmp_path / "waypoints.json"
    file.write_text(json.dumps({"waypoints": rows.tolist()}))
    out_dir = tmp_path / "out"
    code, out, err = run(
        capsys, "trajectory", "--waypoints", str(file), "--m", "--rad", "--out", str(out_dir),
        "--points", "30", "--shape", "linear", "--spacing", "arc-length", "--json",
    )  # fmt: skip
    assert code == 0, err
    summary = json.loads(out)
    assert summary["points"] == 30 and summary["solved"] == 30
    header, csv_rows = read_csv(out_dir / "trajectory.csv")
    assert "x_m" in header and "q1_rad" in header and len(csv_rows) == 30
    doc = json.loads((out_dir / "trajectory.json").read_text())
    np.testing.assert_allclose(doc["path"]["waypoints"], rows, atol=1e-12)


@pytest.mark.parametrize(
    ("content", "suffix", "message"),
    [
        ("1 2 3 4 5 6\n1 2 3 4 5\n", ".csv", "line 2: 5 values, expected 6"),
        ("1 2 3 4 5 6\n1 2 3 nan 5 6\n", ".csv", "line 2, column 4: not a finite number"),
        ("1 2 3 4 5 6\n1 2 x 4 5 6\n", ".csv", "line 2, column 3: not a number"),
        ("[[1, 2, 3, 4, 5, 6], [1, 2", ".json", "malformed JSON"),
        ('[[1, 2, 3, 4, 5, 6], [1, 2, 3, 4, 5, "a"]]', ".json", "row 2, column 6"),
        ("[[1, 2, 3, 4, 5, 6], [1, 2, 3, NaN, 5, 6]]", ".json", "not a finite number"),
        ("[[1, 2, 3, 4, 5, 6]]", ".json", "at least 2 waypoints"),
        ('{"points": []}', ".json", 'one key "waypoints"'),
    ],
)
def test_bad_waypoint_files_exit_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str, suffix: str, message: str
) -> None:
    file = tmp_path / f"bad{suffix}"
    file.write_text(content)
    code, out, err = run(
        capsys, "trajectory", "--waypoints", str(file), "--mm", "--deg", "--out", str(tmp_path)
    )
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and message in err, err
    assert not (tmp_path / "trajectory.csv").exists()


def test_missing_units_and_bad_arguments_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "w.csv"
    file.write_text("x y z rx ry rz\n1000 0 1400 0 0 0\n1000 100 1400 0 0 0\n")
    code, _, err = run(capsys, "trajectory", "--waypoints", str(file), "--out", str(tmp_path))
    assert code == 2 and "state the units" in err
    for extra in (["--time", "-1"], ["--points", "1"], ["--start", "0", "0"]):
        code, _, err = run(capsys, "trajectory", "--paper", "--out", str(tmp_path), *extra)
        assert code == 2 and len(err.strip().splitlines()) == 1, (extra, err)
    code, _, err = run(
        capsys, "trajectory", "--waypoints", str(tmp_path / "none.csv"), "--mm", "--deg",
        "--out", str(tmp_path),
    )  # fmt: skip
    assert code == 2 and "cannot read waypoint file" in err


def test_a_path_out_of_reach_exits_1_and_says_where(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "far.csv"
    file.write_text("1052 0 1427 0 0 0\n2400 0 1427 0 0 0\n")
    code, out, err = run(
        capsys, "trajectory", "--waypoints", str(file), "--mm", "--deg", "--out", str(tmp_path),
        "--points", "20",
    )  # fmt: skip
    assert code == 1, err
    assert "out of reach at" in out and "followed: NO" in out


def test_pictures_are_written_with_agg(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The PNGs of the paper's task (Figure 9's six states); looked at when written."""
    pytest.importorskip("matplotlib", reason="the pictures need the optional 'plot' extra")
    import matplotlib

    matplotlib.use("Agg")
    code, _, err = run(capsys, "trajectory", "--paper", "--out", str(tmp_path), "--plot")
    assert code == 0, err
    for name in ("joints.png", "path.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
        from matplotlib.image import imread

        image = imread(tmp_path / name)
        assert image.shape[0] > 400 and image.shape[1] > 800
        assert image[..., :3].std() > 0.05  # not blank


def test_without_matplotlib_plot_says_which_extra(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import builtins

    real_import = builtins.__import__

    def no_matplotlib(name: str, *args: object, **kwargs: object) -> object:
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("No module named 'matplotlib'")
        return real_import(name, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    code, _, err = run(capsys, "trajectory", "--paper", "--out", str(tmp_path), "--plot")
    assert code == 2 and "screwik[plot]" in err
    from screwik.paper import paper_task
    from screwik.trajectory import plotting

    _, _, result = paper_task()
    with pytest.raises(ImportError, match=r"screwik\[plot\]"):
        plotting.plot_joints(result)


def test_paper_report_has_the_trajectory_section(capsys: pytest.CaptureFixture[str]) -> None:
    from screwik.paper import PAPER_SECTIONS, paper_context
    from screwik.paper.report_trajectory import section_trajectory

    assert PAPER_SECTIONS[-1] is section_trajectory
    section = section_trajectory(paper_context())
    text = "\n".join(section.lines)
    assert "Table 3" in section.title
    assert "55 points" in text and "solved: 55 of 55 exactly" in text
    assert "branch changes 0" in text and "166.02 ms" in text
    assert "-4.57 8.88 17.93" in text  # pose 3 is the paper's example (z typo aside)
    code = main(["paper", "--samples", "1"])  # one timing sample: no time is asserted here
    assert code == 0 and "pick-and-place trajectory" in capsys.readouterr().out


def test_step_in_the_stated_unit_sets_the_number_of_points(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from screwik.paper import paper_waypoints
    from screwik.trajectory import CartesianPath

    lengths_mm = CartesianPath(paper_waypoints()).segment_lengths * 1000.0
    expected = 1 + int(np.sum(np.ceil(lengths_mm / 50.0)))
    code, out, err = run(
        capsys, "trajectory", "--paper", "--step", "50", "--spacing", "arc-length", "--out",
        str(tmp_path), "--json",
    )  # fmt: skip
    assert code == 0, err
    assert json.loads(out)["points"] == expected
    _, rows = read_csv(tmp_path / "trajectory.csv")
    p = np.array([[float(r[c]) for c in ("x_mm", "y_mm", "z_mm")] for r in rows])
    assert np.linalg.norm(np.diff(p, axis=0), axis=-1).max() <= 50.0
