"""``screwik paper``'s comparison sections (Table 2, Figure 8), its JSON, and the Figure 8 PNG.

References: the paper's Figure 8 times as printed in the text ("Experiment and verification":
IK 0.003010 s NIKA-T, 0.06705 s G-PK, 0.01064 s DQ, 0.36898 s DH) transcribed here, and the
PNG format's signature and IHDR header (RFC 2083, §3.1 and §4.1.1).
"""

from __future__ import annotations

import json
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from screwik.cli import main
from screwik.paper import PAPER_JOINTS_DEG, paper_table2_angles

#: Figure 8's IK times as the paper's text prints them, seconds.
PAPER_IK_SECONDS = {"NIKA-T": 0.003010, "G-PK": 0.06705, "DQ": 0.01064, "DH": 0.36898}
METHODS = ["NIKA-T", "G-PK", "DQ", "DH", "LM"]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def has_matplotlib() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """``screwik paper --json --samples 5`` (with ``--plot`` when matplotlib is installed)."""
    import contextlib
    import io

    out = io.StringIO()
    argv = ["paper", "--json", "--samples", "5"]
    plot_dir = tmp_path_factory.mktemp("figure8")
    if has_matplotlib():
        argv += ["--plot", str(plot_dir)]
    with contextlib.redirect_stdout(out):
        assert main(argv) == 0
    return json.loads(out.getvalue())


def section(report: dict, key: str) -> dict:
    matches = [s for s in report["sections"] if s["key"] == key]
    assert len(matches) == 1, [s["key"] for s in report["sections"]]
    return matches[0]["data"]


def test_json_header_names_paper_robot_and_machine(report: dict) -> None:
    assert report["report"] == "screwik paper"
    assert "10.1177/1729881420925645" in report["paper"]
    assert report["robot"] == "gsk-rb20"
    machine = report["machine"]
    assert set(machine) >= {"cpu", "cores", "os", "python", "numpy", "screwik"}
    assert machine["numpy"] == np.__version__
    assert machine["python"].endswith(".".join(map(str, sys.version_info[:3])))
    keys = [s["key"] for s in report["sections"]]
    assert keys[:5] == ["model", "fk", "ik", "table2", "figure8"]
    assert all(
        isinstance(s["title"], str) and isinstance(s["data"], dict) for s in report["sections"]
    )


def test_json_ik_section_has_the_eight_groups(report: dict) -> None:
    ik = section(report, "ik")
    assert len(ik["solutions"]) == 8 and ik["summary"]["exact"] == 8
    assert ik["given_matches_group"] == 1 and ik["within_paper_bound"] is True
    np.testing.assert_allclose(ik["solutions"][0]["joints_deg"], PAPER_JOINTS_DEG, atol=1e-9)


def test_json_table2_every_method_finds_the_reference(report: dict) -> None:
    table2 = section(report, "table2")
    np.testing.assert_allclose(table2["real_deg"], PAPER_JOINTS_DEG, atol=1e-12)
    rows = {row["method"]: row for row in table2["methods"]}
    assert list(rows) == METHODS
    for name, row in rows.items():
        np.testing.assert_allclose(row["joints_deg"], PAPER_JOINTS_DEG, atol=1e-9)
        assert row["max_joint_error_deg"] < 1e-9
        assert row["position_error"] < 1e-9 and row["rotation_error_rad"] < 1e-12  # mm, rad
        if name == "LM":
            assert row["paper"] is None and row["exact_solutions"] == 1
        else:
            assert row["exact_solutions"] == 8
            assert row["paper"]["joints_deg"] == list(paper_table2_angles(name))
    assert table2["paper_dh_swapped_rows"] == [4, 5]


def test_json_figure8_times_and_ratios(report: dict) -> None:
    figure8 = section(report, "figure8")
    assert figure8["samples"] == 5 and figure8["time_unit"] == "us"
    rows = {row["name"]: row for row in figure8["methods"]}
    assert list(rows) == METHODS
    for name, row in rows.items():
        for kind in ("fk", "ik"):
            t = row[kind]
            assert 0.0 < t["best_us"] <= t["median_us"]
            assert t["ratio"] == pytest.approx(t["median_us"] / rows["NIKA-T"][kind]["median_us"])
        if name in PAPER_IK_SECONDS:
            assert row["ik"]["paper_ms"] == pytest.approx(1e3 * PAPER_IK_SECONDS[name])
            expected = PAPER_IK_SECONDS[name] / PAPER_IK_SECONDS["NIKA-T"]
            assert row["ik"]["paper_ratio"] == pytest.approx(expected)
        else:
            assert row["ik"]["paper_ms"] is None and row["ik"]["paper_ratio"] is None
    assert rows["NIKA-T"]["ik"]["ratio"] == 1.0
    assert figure8["machine"] == report["machine"]


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE and data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def test_plot_writes_figure8_or_says_what_is_missing(
    report: dict, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """With matplotlib: the PNG of the report exists (11 x 4.8 in at 120 dpi). Without: exit 2
    with a one-line message naming the extra to install."""
    if has_matplotlib():
        path = Path(report["figure8_png"])
        assert path.name == "figure8.png"
        assert png_size(path) == (1320, 576)
        assert path.stat().st_size > 20_000  # two panels of bars and labels, not a blank image
    else:
        assert report["figure8_png"] is None
        code, _, err = run(capsys, "paper", "--plot", str(tmp_path), "--samples", "1")
        assert code == 2 and 'pip install "screwik[plot]"' in err
        assert len(err.strip().splitlines()) == 1


def test_figure8_png_with_the_agg_canvas(report: dict, tmp_path: Path) -> None:
    from screwik.paper.figure8 import figure8_png
    from screwik.plotting import MATPLOTLIB_HINT

    methods = section(report, "figure8")["methods"]
    if not has_matplotlib():
        with pytest.raises(ImportError, match="screwik\\[plot\\]"):
            figure8_png(methods, tmp_path / "f.png", "here", "paper")
        return
    path = figure8_png(methods, tmp_path / "f.png", "here", "paper")
    assert png_size(path) == (1320, 576)
    assert "pip install" in MATPLOTLIB_HINT


def test_missing_matplotlib_is_a_clear_error(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """matplotlib made unimportable (as in a fresh install without the extra)."""
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    from screwik.plotting import require_matplotlib

    with pytest.raises(ImportError, match='pip install "screwik\\[plot\\]"'):
        require_matplotlib()
    code, out, err = run(capsys, "paper", "--plot", str(tmp_path), "--samples", "1")
    assert code == 2 and out == ""
    assert err.startswith("screwik paper: error: --plot: matplotlib is not installed")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--samples", "0"], "--samples must be >= 1"),
        (["--plot", "/nonexistent/dir"], "is not a directory"),
    ],
)
def test_paper_flags_checked(
    capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    if "--plot" in argv and not has_matplotlib():
        message = "matplotlib is not installed"
    code, out, err = run(capsys, "paper", *argv)
    assert code == 2 and out == "" and message in err


def test_text_report_has_the_comparison(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "paper", "--samples", "3")
    assert code == 0
    assert out.splitlines()[1].startswith("run on: ")
    assert "4. Table 2: the reference solution by each method" in out
    assert "5. Figure 8: kinematics time per method" in out
    for name in METHODS:
        assert f"\n{name:<7} here" in out
    assert "368.980" in out and "122.58" in out  # DH's IK time (ms) and ratio to NIKA-T's


#: Run in a fresh interpreter: the modules of screwik.paper that ``import screwik`` and then the
#: given commands have loaded.
_PAPER_MODULES_AFTER = """
import contextlib, io, sys
import screwik, screwik.solvers, screwik.trajectory
from screwik.cli import main
with contextlib.redirect_stdout(io.StringIO()):
    for argv in sys.argv[1:]:
        main(argv.split())
print(" ".join(sorted(m for m in sys.modules if m.startswith("screwik.paper"))))
"""


def test_only_the_paper_command_loads_the_paper_package() -> None:
    """The library and the commands fk, ik and robots never import screwik.paper; paper does."""

    def loaded(*commands: str) -> str:
        proc = subprocess.run(
            [sys.executable, "-c", _PAPER_MODULES_AFTER, *commands],
            capture_output=True,
            text=True,
            check=True,
        )
        return proc.stdout.strip()

    assert loaded("fk --deg 1 2 3 4 5 6", "ik --from-joints-deg 1 2 3 4 5 6", "robots") == ""
    assert "screwik.paper.report" in loaded("paper --samples 1").split()


def test_the_commands_default_robot_is_the_papers() -> None:
    from screwik.cli._common import DEFAULT_ROBOT
    from screwik.paper import PAPER_ROBOT

    assert DEFAULT_ROBOT == PAPER_ROBOT
