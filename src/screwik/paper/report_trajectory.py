"""The ``screwik paper`` section on the paper's pick-and-place trajectory ("Practical
application of the NIKA-T", Table 3, eq. (27))."""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

import numpy as np

from ..trajectory import CartesianPath, follow
from .data import (
    PAPER_TABLE3_STATES,
    PAPER_TIMING_PLATFORM,
    PAPER_TRAJECTORY_IK_TIME_MS,
    PAPER_TRAJECTORY_POINTS,
)
from .task import paper_waypoints

if TYPE_CHECKING:
    from .report import PaperContext, Section

_TIMING_RUNS = 20
#: Runs go on for at least this long (seconds), so that the best is not taken inside one burst
#: of another process's load on a shared machine.
_TIMING_SPAN_S = 0.25


def _best_time(fn: object, runs: int = _TIMING_RUNS) -> tuple[float, int]:
    """Best wall time of ``fn()`` over at least ``runs`` calls and :data:`_TIMING_SPAN_S`."""
    best = math.inf
    count = 0
    start = time.perf_counter()
    while count < runs or time.perf_counter() - start < _TIMING_SPAN_S:
        t0 = time.perf_counter()
        fn()  # type: ignore[operator]
        best = min(best, time.perf_counter() - t0)
        count += 1
    return best, count


def section_trajectory(ctx: PaperContext) -> Section:
    """The path through Table 3, its 55 points solved and followed by eq. (27), and the time."""
    from .report import Section  # here: report imports this module

    robot, unit = ctx.robot, ctx.unit
    waypoints = paper_waypoints()
    path = CartesianPath(waypoints)
    samples = path.sample(PAPER_TRAJECTORY_POINTS)
    result = follow(robot, samples, start=np.zeros(6))
    step, at, joint = result.largest_step()
    ik_s, ik_runs = _best_time(lambda: robot.ik(samples.poses))
    task_s, task_runs = _best_time(
        lambda: follow(robot, CartesianPath(waypoints).sample(PAPER_TRAJECTORY_POINTS),
                       start=np.zeros(6))
    )  # fmt: skip
    events = result.events()
    reach = robot.length_scale
    worst_p = float(np.nanmax(result.position_error))
    worst_r = float(np.nanmax(result.rotation_error))
    lines = [
        "Table 3's six poses (" + ", ".join(PAPER_TABLE3_STATES) + ")",
        f"path: piecewise cubic Bézier through the poses (the paper: 'to interpolate these "
        f"reference points'), quaternion orientation, {len(result)} points, "
        f"length {path.length * unit.per_robot_unit:.1f} {unit.name}",
        "start: the home configuration (pose 1 is the tool pose at zero joints)",
        f"solved: {int(result.solved.sum())} of {len(result)} exactly; largest FK error "
        f"{worst_p * unit.per_robot_unit:.1e} {unit.name} ({worst_p / reach:.1e} of the reach), "
        f"{worst_r:.1e} rad",
        f"choice by eq. (27), nearest the previous point: branch changes "
        f"{int(result.branch_change.sum())}, largest joint step {math.degrees(step):.2f} deg "
        f"(joint {joint + 1}, point {at - 1} -> {at})",
        "events: "
        + (", ".join(f"{e.event.value} at point {e.index}" for e in events) or "none")
        + " (home has axes 4 and 6 aligned)" * any(e.index == 0 for e in events),
        "clamping pose (Table 3, pose 3) reached with joints (deg): "
        + " ".join(f"{v:.2f}" for v in np.rad2deg(result.q[samples.waypoint_samples[2]])),
        f"IK of the {len(result)} points, one batched call: {ik_s * 1e3:.3f} ms (best of "
        f"{ik_runs}); the whole task (path, IK, selection, checks): {task_s * 1e3:.3f} ms "
        f"(best of {task_runs})",
        f"the paper: {PAPER_TRAJECTORY_IK_TIME_MS:.2f} ms for the IK alone "
        f"({PAPER_TIMING_PLATFORM['software']}, {PAPER_TIMING_PLATFORM['cpu']}): "
        f"{PAPER_TRAJECTORY_IK_TIME_MS / (task_s * 1e3):,.0f} times the whole task here",
    ]
    return Section("The pick-and-place trajectory (Table 3, eq. (27), Figure 9)", lines)
