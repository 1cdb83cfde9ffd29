"""Peak memory of a batch ``robot.ik``: how far it rises above the input, against the output.

Usage::

    python benchmarks/memory.py [--n 1000000]

Run alone in its own process (benchmarks/recall.py starts it as a subprocess), so that the peak
resident set size belongs to this measurement. The kernels are loaded and run once on a small
batch first; the poses are made; the process's peak RSS (``VmHWM``) is then reset through
``/proc/self/clear_refs`` (Linux) and read again after ``robot.ik``. The same for the refined
path of a calibrated arm. Prints markdown lines.
"""

from __future__ import annotations

import argparse
import gc
import sys
from pathlib import Path

import numpy as np

from screwik import Robot, catalog, classify

MB = 1e6


def _status(field: str) -> float:
    """A field of /proc/self/status in bytes (kB there)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return float(line.split()[1]) * 1e3
    raise RuntimeError(f"{field} not in /proc/self/status")


def _reset_peak() -> bool:
    try:
        Path("/proc/self/clear_refs").write_text("5")
    except OSError:
        return False
    return True


def measure(robot: Robot, n: int) -> dict[str, float]:
    rng = np.random.default_rng(0)
    robot.ik(robot.fk(rng.uniform(-np.pi, np.pi, (4096, 6))))  # kernels loaded, pools started
    T = np.empty((n, 4, 4))
    for start in range(0, n, 100_000):
        T[start : start + 100_000] = robot.fk(rng.uniform(-np.pi, np.pi, (100_000, 6))[: n - start])
    gc.collect()
    before = _status("VmRSS")
    if not _reset_peak():
        raise RuntimeError("cannot reset the peak RSS (/proc/self/clear_refs)")
    sols = robot.ik(T)
    peak = _status("VmHWM")
    output = sols.q.nbytes + sols._flags.nbytes + sols.input_rotation_error.nbytes
    return {"input": T.nbytes, "output": output, "rise": peak - before}


def calibrated_gsk() -> Robot:
    """Axis 3 tilted by ~1e-6 rad and axis 5 moved by 1e-6 of reach off the wrist centre: in no
    family exactly (tilting axis 3 alone leaves a spherical wrist, solved exactly), so solved
    on the refined path, 16 slots."""
    robot = catalog.load("gsk-rb20")
    axes = robot.axes.copy()
    axes[2] += np.array([1e-6, 0.0, -1e-6])
    points = robot.points.copy()
    points[4] += 1e-6 * robot.length_scale * np.cross(axes[4], axes[3])
    robot = Robot.from_poe(axes / np.linalg.norm(axes, axis=1)[:, None], points, robot.home)
    assert not classify(robot).exact
    return robot


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    args = parser.parse_args(argv)
    print(f"### Memory of a {args.n:,}-pose batch `robot.ik`")
    print()
    print("| path | input poses | output (q, flags, deviation) | peak RSS rise during ik | ratio |")
    print("|---|---:|---:|---:|---:|")
    for label, robot in (
        ("closed form (gsk-rb20)", catalog.load("gsk-rb20")),
        ("refined (calibrated gsk-rb20)", calibrated_gsk()),
    ):
        m = measure(robot, args.n)
        print(
            f"| {label} | {m['input'] / MB:.0f} MB | {m['output'] / MB:.0f} MB "
            f"| {m['rise'] / MB:.0f} MB | {m['rise'] / m['output']:.2f} |"
        )
        gc.collect()
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
