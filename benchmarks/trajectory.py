"""Time the paper's whole pick-and-place task: path sampling, 55 IK solves, selection.

Usage::

    python benchmarks/trajectory.py [--repeats N] [--threads N] [--output PATH]

The task of Liao et al. ("Practical application of the NIKA-T"): the path through the six poses
of Table 3 (a piecewise cubic Bézier curve, quaternion orientation), sampled to 55 points, the
IK of all 55 poses (one batched ``robot.ik`` call) and the choice at each point of the solution
nearest the previous one by eq. (27), with the per-point checks of
:func:`screwik.trajectory.follow` (singularities, reach, limits, branch changes, FK errors).
The paper reports 166.02 ms for the 55 IK solves alone (MATLAB R2015a, Intel Core i5-3337U).

Rows, each timed ``--repeats`` times with the rows interleaved (so they share the machine's
noise) and garbage collection off; best and median reported:

* path: ``CartesianPath(Table 3)`` and ``.sample(55)``;
* IK: ``robot.ik(T_55)``, the batched call;
* follow: :func:`follow` on the 55 samples (IK + selection + checks);
* whole task: path + follow, what ``screwik.paper.paper_task`` does minus loading the robot.

Writes a markdown table to ``benchmarks/trajectory_results.md`` (``--output``).
"""

from __future__ import annotations

import argparse
import datetime as dt
import gc
import os
import platform
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
MS_PER_S = 1e3


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def git_commit() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True
        )
        return out.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def time_interleaved(rows: dict[str, Callable[[], object]], repeats: int) -> dict[str, np.ndarray]:
    """Seconds per call of each row, the rows alternating within every repeat."""
    for fn in rows.values():  # warm: caches filled
        fn()
        fn()
    samples: dict[str, list[float]] = {name: [] for name in rows}
    names = list(rows)
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for r in range(repeats):
            order = names if r % 2 == 0 else names[::-1]
            for name in order:
                t0 = time.perf_counter()
                rows[name]()
                samples[name].append(time.perf_counter() - t0)
    finally:
        if gc_was:
            gc.enable()
    return {name: np.array(v) for name, v in samples.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=500)
    parser.add_argument("--threads", type=int, default=None, help="screwik threads (default: all)")
    parser.add_argument("--output", type=Path, default=HERE / "trajectory_results.md")
    args = parser.parse_args(argv)

    from screwik import catalog
    from screwik._parallel import num_threads, set_num_threads
    from screwik.paper import (
        PAPER_TIMING_PLATFORM,
        PAPER_TRAJECTORY_IK_TIME_MS,
        PAPER_TRAJECTORY_POINTS,
        paper_waypoints,
    )
    from screwik.trajectory import CartesianPath, follow

    if args.threads is not None:
        set_num_threads(args.threads)
    robot = catalog.load("gsk-rb20")
    waypoints = paper_waypoints()
    n = PAPER_TRAJECTORY_POINTS
    start = np.zeros(6)
    samples = CartesianPath(waypoints).sample(n)
    poses = samples.poses

    def path() -> object:
        return CartesianPath(waypoints).sample(n)

    def whole() -> object:
        return follow(robot, CartesianPath(waypoints).sample(n), start=start)

    rows: dict[str, Callable[[], object]] = {
        "path: CartesianPath(Table 3).sample(55)": path,
        "IK: robot.ik of the 55 poses (one batched call)": lambda: robot.ik(poses),
        "follow: IK + eq. (27) selection + checks": lambda: follow(robot, samples, start=start),
        "whole task: path + follow": whole,
    }
    times = time_interleaved(rows, args.repeats)
    result = whole()
    assert result.solved.all() and not result.branch_change.any()  # type: ignore[attr-defined]

    threads = num_threads()
    threads_flag = f" --threads {args.threads}" if args.threads else ""
    header = [
        "# The paper's trajectory task, timed",
        "",
        f"- CPU: {cpu_name()} ({os.cpu_count()} logical CPUs, screwik threads: {threads})",
        f"- Python {platform.python_version()}, numpy {np.__version__}"
        f"; commit {git_commit()}; {dt.date.today().isoformat()}",
        f"- {args.repeats} repeats, rows interleaved, gc off; command: "
        f"`python benchmarks/trajectory.py{threads_flag}`",
        f"- the paper: {PAPER_TRAJECTORY_IK_TIME_MS:.2f} ms for the IK of its 55 points "
        f"({PAPER_TIMING_PLATFORM['software']}, {PAPER_TIMING_PLATFORM['cpu']})",
        "",
        "| row | best (ms) | median (ms) | paper's 166.02 ms / median |",
        "|---|---|---|---|",
    ]
    lines = list(header)
    for name, t in times.items():
        best, median = float(t.min()) * MS_PER_S, float(np.median(t)) * MS_PER_S
        ratio = PAPER_TRAJECTORY_IK_TIME_MS / median
        lines.append(f"| {name} | {best:.4f} | {median:.4f} | {ratio:,.0f}x |")
    step, at, joint = result.largest_step()  # type: ignore[attr-defined]
    lines += [
        "",
        f"Result: {len(result)} points, all solved exactly (largest FK error "  # type: ignore[arg-type]
        f"{np.nanmax(result.position_error) * 1000:.1e} mm), no branch change, largest joint "  # type: ignore[attr-defined]
        f"step {np.rad2deg(step):.2f}° (joint {joint + 1}, point {at}).",
        "Target: the whole task in at most 1 ms.",
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    args.output.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
