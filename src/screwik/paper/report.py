"""The report ``screwik paper`` prints: the numerical example of Liao et al., section by section.

The paper's numbers come from :mod:`screwik.paper.data`; each section (:data:`PAPER_SECTIONS`)
compares the library with them and returns its text lines and its JSON data, and
:func:`print_report` prints them. The command's options are read and checked in
:mod:`screwik.cli`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from ..cli._common import (
    DEFAULT_TIMING_SAMPLES,
    LengthUnit,
    _dump_json,
    _fmt_row,
    _format_pose,
    _json_float,
    _json_list,
    _length_unit,
    _load_robot,
    _pose_in_unit,
    _position_angle_lines,
    _xyz_deg,
)
from ..cli._solutions import (
    _row_json,
    _solution_table,
    _summary_json,
    _summary_lines,
    match_given,
    solution_rows,
    summarize,
)
from .baselines.compare import (
    comparison_methods,
    find_reference,
    machine_description,
    time_methods,
)
from .data import (
    PAPER_EQ23_PRINTED,
    PAPER_FK_ERROR_BOUND_MM,
    PAPER_FK_TIME_MS,
    PAPER_IK_TIME_MS,
    PAPER_JOINTS_DEG,
    PAPER_ROBOT,
    PAPER_TABLE2_DH_SWAPPED_ROWS,
    PAPER_TABLE2_METHODS,
    PAPER_TABLE2_PRINTED,
    PAPER_TABLE3_POSE3,
    PAPER_TIMING_PLATFORM,
    paper_table2_angles,
    paper_table2_errors,
)
from .figure8 import figure8_png
from .report_trajectory import section_trajectory


@dataclass(frozen=True)
class PaperContext:
    """What every section of the paper report may use.

    Attributes
    ----------
    robot : screwik.robot.Robot
        The GSK-RB20 from the catalog (metres).
    q : ndarray (6,)
        The example's joint angles in radians.
    T : ndarray (4, 4)
        ``robot.fk(q)`` in the robot's unit.
    unit : LengthUnit
        Millimetres, as in the paper.
    timing_samples : int
        Samples per method of the timing sections (Figure 8).
    """

    robot: Any
    q: np.ndarray
    T: np.ndarray
    unit: LengthUnit
    timing_samples: int = DEFAULT_TIMING_SAMPLES


@dataclass(frozen=True)
class Section:
    """One titled part of the paper report.

    Attributes
    ----------
    title : str
        The heading of the text report.
    lines : list of str
        The text report's lines.
    key : str
        The section's name in ``screwik paper --json`` (defaults to the title).
    data : dict
        What ``--json`` prints for the section: plain JSON values (no NaN).
    """

    title: str
    lines: list[str]
    key: str = ""
    data: dict[str, Any] = field(default_factory=dict)


def _half_last_digit(text: str) -> float:
    """Half a unit in the last printed place of ``text`` (``"1028.2"`` -> 0.05)."""
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0**-decimals


def section_model(ctx: PaperContext) -> Section:
    """The robot: source, joint axes and points at zero, home pose (mm)."""
    robot, unit = ctx.robot, ctx.unit
    lines = [f"robot: {robot.name}", f"source: {robot.source}"]
    family = getattr(robot, "family", None)
    if family is not None:
        lines.append(f"family: {getattr(family, 'name', family)}")
    lines.append(f"joint axes ω and points q at zero ({unit.name}):")
    axes = np.asarray(robot.axes)
    points = np.asarray(robot.points) * unit.per_robot_unit
    for j in range(6):
        w = _fmt_row(axes[j], 6, 3)
        p = _fmt_row(points[j], 9, 1)
        lines.append(f"  joint {j + 1}:  ω = [{w} ]  q = [{p} ]")
    home = _pose_in_unit(np.asarray(robot.home), unit)
    lines.append(f"tool at zero: [{_fmt_row(home[:3, 3], 9, 1)} ] (Table 3, pose 1)")
    data = {
        "robot": robot.name,
        "source": robot.source,
        "family": None if family is None else str(getattr(family, "name", family)),
        "axes": _json_list(axes),
        "points": _json_list(points),
        "home": _json_list(home),
        "length_unit": unit.name,
    }
    return Section("The GSK-RB20 (Figure 1)", lines, "model", data)


def section_fk(ctx: PaperContext) -> Section:
    """Eq. (1) at the example's joints, compared with eq. (23) and Table 3, pose 3."""
    unit = ctx.unit
    T_mm = _pose_in_unit(ctx.T, unit)
    printed = np.array([[float(s) for s in row] for row in PAPER_EQ23_PRINTED])
    half = np.array([[_half_last_digit(s) for s in row] for row in PAPER_EQ23_PRINTED])
    ratio = float(np.max(np.abs(T_mm - printed) / half))
    agree = "agrees" if ratio <= 1.0 else "does NOT agree"
    table3 = np.asarray(PAPER_TABLE3_POSE3)
    position, angles_deg = _xyz_deg(T_mm)
    lines = [
        f"joints (deg): {_fmt_row(np.rad2deg(ctx.q), 0, 2)}",
        f"pose g_st = T by eq. (1) (translation in {unit.name}):",
        *_format_pose(T_mm, unit),
        *_position_angle_lines(T_mm, unit),
        f"eq. (23) as printed: {agree} to its printed digits "
        f"(largest difference = {ratio:.2f} of half a unit in the last printed digit)",
        "Table 3, pose 3 (x y z mm, Rx Ry Rz deg): " + _fmt_row(table3, 0, 2),
        "  difference from the computed pose:      "
        + _fmt_row(np.concatenate([position, angles_deg]) - table3, 0, 3)
        + "  (its z = 937.32 vs eq. (23)'s 937.22: a typo in one of them)",
    ]
    data = {
        "joints_deg": _json_list(np.rad2deg(ctx.q)),
        "pose": _json_list(T_mm),
        "length_unit": unit.name,
        "eq23_agrees": ratio <= 1.0,
        "eq23_largest_difference_in_half_last_digits": ratio,
    }
    return Section("Forward kinematics: the pose of eq. (23)", lines, "fk", data)


def section_ik(ctx: PaperContext) -> Section:
    """All eight IK solutions (Figure 7) with their FK errors (eqs. (24)-(26))."""
    title = "Inverse kinematics: the eight groups (Figure 7, eqs. (24)-(26))"
    robot, unit = ctx.robot, ctx.unit
    rows = solution_rows(robot, ctx.T, unit)
    summary = summarize(rows, robot, unit)
    match, distance = match_given(rows, ctx.q)
    lines = _solution_table(rows, unit, match)
    lines.append("")
    lines.extend(_summary_lines(summary, unit))
    if match is not None:
        lines.append(
            f"group {match + 1} equals the given angles "
            f"(largest joint difference {math.degrees(distance):.1e} deg)"
        )
    else:
        lines.append(
            f"no group equals the given angles (closest: {math.degrees(distance):.3g} deg away)"
        )
    T_mm = _pose_in_unit(ctx.T, unit)
    entry_errs = [
        float(np.max(np.abs(_pose_in_unit(robot.fk(r.q), unit) - T_mm)))
        for r in rows
        if r.exact and r.q is not None
    ]
    worst = max(entry_errs, default=math.nan)
    within = "within" if worst < PAPER_FK_ERROR_BOUND_MM else "NOT within"
    lines.append(
        f"as eq. (24), e = g_i - g_st: largest entry {worst:.2e} (mm for the translation) -> "
        f"{within} the paper's bound {PAPER_FK_ERROR_BOUND_MM:.0e} mm "
        "(the paper reports 1e-12 .. 1e-10, eqs. (25)-(26))"
    )
    data = {
        "solutions": [_row_json(r) for r in rows],
        "summary": _summary_json(summary),
        "given_matches_group": None if match is None else match + 1,
        "largest_entry_error": _json_float(worst),
        "length_unit": unit.name,
        "paper_bound_mm": PAPER_FK_ERROR_BOUND_MM,
        "within_paper_bound": bool(worst < PAPER_FK_ERROR_BOUND_MM),
    }
    return Section(title, lines, "ik", data)


#: Method notes of Table 2 and Figure 8: the reference each comparison method follows.
_METHOD_SOURCES = {
    "NIKA-T": "the paper; screwik.solvers.offset_wrist",
    "G-PK": "ref. [22], Zhao et al. 2018; screwik.paper.baselines.gpk",
    "DQ": "ref. [25], Sariyildiz and Temeltas 2009; screwik.paper.baselines.dual_quaternion",
    "DH": "ref. [18], Liu et al. 2013; screwik.paper.baselines.dh",
    "LM": "numerical baseline (not in the paper); screwik.paper.baselines.numerical",
}


def _comparison_methods(ctx: PaperContext) -> list[Any]:
    return comparison_methods(ctx.robot)


def section_table2(ctx: PaperContext) -> Section:
    """Table 2: the reference solution as each method finds it, beside the paper's values."""
    unit = ctx.unit
    methods = _comparison_methods(ctx)
    found = find_reference(ctx.robot, methods, ctx.T, ctx.q)
    real = np.rad2deg(ctx.q)
    width = 9
    joints = " ".join(f"{'θ' + str(j + 1):>{width}}" for j in range(6))
    lines = [
        "each method solves the pose of eq. (23); shown: its solution nearest the given angles",
        "(the paper's group 1), degrees",
        f"{'method':<7} {'':<6} {joints}  {'max |err| deg':>13}  "
        f"{'FK err ' + unit.name + ' / rad':>19}  solutions",
        f"{'real':<7} {'':<6} {_fmt_row(real, width, 5)}",
    ]
    rows_json = []
    for f in found:
        paper = f.method in PAPER_TABLE2_METHODS
        if f.q is None:
            lines.append(f"{f.method:<7} {'here':<6} no valid solution")
        else:
            fk_err = f"{f.position_error * unit.per_robot_unit:.1e} / {f.rotation_error:.1e}"
            lines.append(
                f"{f.method:<7} {'here':<6} {_fmt_row(np.rad2deg(f.q), width, 5)}  "
                f"{math.degrees(float(np.max(f.joint_error))):13.1e}  {fk_err:>19}  "
                f"{f.n_exact} exact"
            )
        entry: dict[str, Any] = {
            "method": f.method,
            "source": _METHOD_SOURCES[f.method],
            "joints_deg": None if f.q is None else _json_list(np.rad2deg(f.q)),
            "joint_error_deg": _json_list(np.rad2deg(f.joint_error)),
            "max_joint_error_deg": _json_float(math.degrees(float(np.max(f.joint_error)))),
            "position_error": _json_float(f.position_error * unit.per_robot_unit),
            "rotation_error_rad": _json_float(f.rotation_error),
            "exact_solutions": f.n_exact,
            "slot": f.slot + 1 if f.slot >= 0 else None,
            "paper": None,
        }
        if paper:
            angles, errors = paper_table2_angles(f.method), paper_table2_errors(f.method)
            swapped = "  (* printed in each other's row)" if f.method == "DH" else ""
            lines.append(
                f"{'':<7} {'paper':<6} {_fmt_row(angles, width, 5)}  {max(errors):13.5f}" + swapped
            )
            entry["paper"] = {"joints_deg": list(angles), "errors_deg": list(errors)}
        rows_json.append(entry)
    lines += [
        "* Table 2 prints DH's θ4 and θ5 in each other's row (61.88023 as θ4, 0.00000 as θ5,",
        "  a typo); shown here in joint order",
        "the paper prints five decimals, its errors |value - real| at that precision (0: below",
        "5e-6 deg); the FK errors here put every method's solution through the POE model",
    ]
    data = {
        "length_unit": unit.name,
        "real_deg": _json_list(real),
        "methods": rows_json,
        "paper_printed": [list(row) for row in PAPER_TABLE2_PRINTED],
        "paper_dh_swapped_rows": [r + 1 for r in PAPER_TABLE2_DH_SWAPPED_ROWS],
    }
    return Section("Table 2: the reference solution by each method", lines, "table2", data)


def _machine_line(machine: dict[str, Any]) -> str:
    return (
        f"{machine['cpu']}, {machine['cores']} cores, {machine['os']}, Python "
        f"{machine['python']}, numpy {machine['numpy']}, screwik {machine['screwik']}"
    )


def _paper_platform() -> str:
    p = PAPER_TIMING_PLATFORM
    return f"{p['cpu']}, {p['memory']}, {p['os']}, {p['software']}"


def section_figure8(ctx: PaperContext) -> Section:
    """Figure 8: FK and IK time per method here, the ratios to NIKA-T beside the paper's."""
    methods = _comparison_methods(ctx)
    timings = time_methods(methods, ctx.q, ctx.T, samples=ctx.timing_samples)
    machine = machine_description()
    base = timings[0]
    lines = [
        f"time per call, median of {ctx.timing_samples} interleaved samples (best in brackets); "
        "ratio = time / NIKA-T's time",
        f"measured here: {_machine_line(machine)}",
        f"the paper (Table 1): {_paper_platform()}",
        "",
        f"{'':<7} {'forward kinematics':^44}   {'inverse kinematics':^44}",
        f"{'method':<7} {'here µs':>16} {'ratio':>7} {'paper ms':>9} {'ratio':>7}   "
        f"{'here µs':>16} {'ratio':>7} {'paper ms':>9} {'ratio':>7}   FK is",
    ]
    rows_json = []
    for m, t in zip(methods, timings, strict=True):
        cells = []
        entry: dict[str, Any] = {
            "name": m.name,
            "implementation": m.implementation,
            "fk_method": m.fk_name,
            "source": _METHOD_SOURCES[m.name],
        }
        for kind, median, best, base_median, paper_table in (
            ("fk", t.fk_median_us, t.fk_best_us, base.fk_median_us, PAPER_FK_TIME_MS),
            ("ik", t.ik_median_us, t.ik_best_us, base.ik_median_us, PAPER_IK_TIME_MS),
        ):
            ratio = median / base_median
            paper_ms = paper_table.get(m.name)
            paper_ratio = None if paper_ms is None else paper_ms / paper_table["NIKA-T"]
            here = f"{median:.1f} ({best:.1f})"
            paper_cells = (
                f"{'—':>9} {'—':>7}" if paper_ms is None else f"{paper_ms:9.3f} {paper_ratio:7.2f}"
            )
            cells.append(f"{here:>16} {ratio:7.2f} {paper_cells}")
            entry[kind] = {
                "median_us": median,
                "best_us": best,
                "ratio": ratio,
                "paper_ms": paper_ms,
                "paper_ratio": paper_ratio,
                "calls_per_sample": t.calls_per_sample[kind],
            }
        lines.append(f"{m.name:<7} {cells[0]}   {cells[1]}   {m.fk_name}")
        rows_json.append(entry)
    lines += [
        "",
        "what each time includes: NIKA-T is screwik's robot.ik / robot.fk (input checks, the",
        "compiled C kernels, the result object); the IK of G-PK, DQ, DH and LM and the FK of",
        "DQ and DH are plain-Python/NumPy reference implementations (screwik.paper.baselines) run",
        "by the interpreter, input checks included (G-PK's and LM's FK is robot.fk, the POE of",
        "NIKA-T); the paper's times are MATLAB's. The ratios to NIKA-T compare compiled with",
        "interpreted code; the ratios among G-PK, DQ and DH compare like with like.",
    ]
    data = {
        "samples": ctx.timing_samples,
        "time_unit": "us",
        "paper_time_unit": "ms",
        "machine": machine,
        "paper_platform": dict(PAPER_TIMING_PLATFORM),
        "methods": rows_json,
    }
    return Section("Figure 8: kinematics time per method", lines, "figure8", data)


#: The sections of ``screwik paper``, in order; each takes a :class:`PaperContext`.
PAPER_SECTIONS: tuple[Callable[[PaperContext], Section], ...] = (
    section_model,
    section_fk,
    section_ik,
    section_table2,
    section_figure8,
    section_trajectory,
)


def paper_context(timing_samples: int = DEFAULT_TIMING_SAMPLES) -> PaperContext:
    """The GSK-RB20, the example's joints and their pose, in millimetres."""
    robot = _load_robot(PAPER_ROBOT)
    q = np.deg2rad(np.asarray(PAPER_JOINTS_DEG))
    return PaperContext(
        robot=robot,
        q=q,
        T=np.asarray(robot.fk(q)),
        unit=_length_unit(True),
        timing_samples=timing_samples,
    )


#: The paper, as the report's header names it.
PAPER_CITATION = (
    'Liao, Jiang, Zhao, Mei and Yue, "A novel solution of inverse kinematic for 6R robot '
    'manipulator with offset joint based on screw theory" (NIKA-T), IJARS 2020, '
    "doi:10.1177/1729881420925645"
)


def _section_key(section: Section) -> str:
    return section.key or section.title


def print_report(
    out: TextIO,
    *,
    timing_samples: int = DEFAULT_TIMING_SAMPLES,
    plot_dir: str | Path | None = None,
    as_json: bool = False,
) -> None:
    """Run every section of :data:`PAPER_SECTIONS` and print the report to ``out``.

    Parameters
    ----------
    out : text stream
        Where the report goes.
    timing_samples : int, default 300
        Samples per method of the timing section (Figure 8), at least 1.
    plot_dir : str or Path, optional
        An existing directory: Figure 8 is also written there as ``figure8.png`` (needs
        matplotlib, the extra ``plot``).
    as_json : bool, default False
        Print one JSON document (each section's data) instead of the text.
    """
    ctx = paper_context(timing_samples)
    sections = [section(ctx) for section in PAPER_SECTIONS]
    plot_path = None
    if plot_dir is not None:
        plot_path = _plot_figure8(sections, Path(plot_dir))
    machine = machine_description()
    if as_json:
        _dump_json(
            {
                "report": "screwik paper",
                "paper": PAPER_CITATION,
                "robot": ctx.robot.name,
                "machine": machine,
                "figure8_png": None if plot_path is None else str(plot_path),
                "sections": [
                    {"key": _section_key(r), "title": r.title, "data": r.data} for r in sections
                ],
            },
            out,
        )
        return
    print(f"screwik paper: the numerical example of {PAPER_CITATION}", file=out)
    print(f"run on: {_machine_line(machine)}", file=out)
    for number, result in enumerate(sections, start=1):
        print(file=out)
        print(f"{number}. {result.title}", file=out)
        print("-" * (len(result.title) + len(str(number)) + 2), file=out)
        for line in result.lines:
            print(line, file=out)
    if plot_path is not None:
        print(file=out)
        print(f"Figure 8 written to {plot_path}", file=out)


def _plot_figure8(sections: list[Section], directory: Path) -> Path:
    figure8 = next(r for r in sections if r.key == "figure8")
    return figure8_png(
        figure8.data["methods"],
        directory / "figure8.png",
        machine=figure8.data["machine"]["cpu"] + ", Python (screwik)",
        paper_machine="i5-3337U, MATLAB R2015a",
    )
