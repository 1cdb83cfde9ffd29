"""One-pose ``robot.ik(T)`` through the C call, beside EAIK's ``IK(T)``.

Usage::

    python benchmarks/onepose.py [--repeats N] [--output PATH]

``screwik._onepose`` (``src/screwik/_onepose.c``) takes a one-pose call from Python to the
family's C kernel in one C call. This script times it and EAIK interleaved: in each repeat both
run over the same 200 poses, in an order that alternates between repeats, garbage collection
off. One arm per family (the GSK-RB20, the UR5 and the arms of ``benchmarks/families.py``).
Reported: µs per pose, median (p10 to p90) over the repeats, and screwik's time as a fraction of
EAIK's (≤ 0.5 is the project's target). Written to ``benchmarks/onepose.md`` headed by the
machine.
"""

from __future__ import annotations

import argparse
import gc
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from families import arms as family_arms  # noqa: E402  (scripts next to this one)
from run import Eaik, machine_info, publish, sample_joints  # noqa: E402
from screwik import catalog  # noqa: E402

N_POSES = 200


def bench(robot: Any, repeats: int, rng: np.random.Generator) -> dict[str, Any] | None:
    eaik = Eaik.build(robot)
    if eaik is None:
        return None
    T = robot.fk(sample_joints(robot, N_POSES, rng))
    poses = [np.ascontiguousarray(t) for t in T]
    eaik_poses = [np.ascontiguousarray(t) for t in eaik.convert(T)]
    ik, eaik_ik = robot.ik, eaik.solver.IK

    def run_c() -> None:
        for t in poses:
            ik(t)

    def run_eaik() -> None:
        for t in eaik_poses:
            eaik_ik(t)

    runs = {"C call": run_c, "EAIK": run_eaik}
    times: dict[str, list[float]] = {k: [] for k in runs}
    names = list(runs)
    gc.disable()
    try:
        for r in range(repeats):
            order = names[r % 2 :] + names[: r % 2]
            for k in order:
                t0 = time.perf_counter()
                runs[k]()
                times[k].append((time.perf_counter() - t0) / N_POSES * 1e6)
    finally:
        gc.enable()
    out: dict[str, Any] = {"robot": robot.name}
    e = np.array(times["EAIK"])
    for k, v in times.items():
        arr = np.array(v)
        out[k] = (np.median(arr), np.percentile(arr, 10), np.percentile(arr, 90))
        out[k + " ratio"] = float(np.median(arr / e))
    return out


def render(rows: list[dict[str, Any]], info: dict[str, str], repeats: int) -> str:
    lines = ["# One-pose IK: the C call and EAIK", ""]
    lines += [f"- {k}: {v}" for k, v in info.items()]
    lines += [
        f"- {N_POSES} poses, {repeats} interleaved repeats (order rotating), seed 0",
        "",
        "| arm | C call, µs | EAIK `IK(T)`, µs | C call / EAIK |",
        "|---|---|---|---|",
    ]

    def fmt(t: tuple[float, float, float]) -> str:
        return f"{t[0]:.2f} ({t[1]:.2f} to {t[2]:.2f})"

    for row in rows:
        lines.append(
            f"| {row['robot']} | {fmt(row['C call'])} | {fmt(row['EAIK'])} | "
            f"{row['C call ratio']:.2f}x |"
        )
    lines += [
        "",
        "Median (p10 to p90) over the repeats; the ratio columns are medians of the per-repeat "
        "ratios (both measured in the same repeat).",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=61)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output", type=Path, default=HERE / "onepose.md")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    robots = [catalog.load("gsk-rb20"), catalog.load("ur5"), *family_arms()]
    rows = []
    for robot in robots:
        print(f"[{robot.name}] ...", flush=True)
        row = bench(robot, args.repeats, rng)
        if row is None:
            print("EAIK is not installed (pip install '.[bench]')")
            return 1
        rows.append(row)
    publish(render(rows, machine_info(), args.repeats), args.output)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
