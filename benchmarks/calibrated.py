"""Calibrated arms: recall and batch cost of the refined solve, every axis off by the same amount.

Usage::

    python benchmarks/calibrated.py [--n 5000] [--seed 42] [--output benchmarks/calibrated.md]

For three offset-wrist arms of the catalog and a UR5, every axis is tilted by t rad about a
random perpendicular and every axis point moved by t × reach in a random direction
(``calibrated`` of benchmarks/sweeps.py, as in its calibrated sweep), for t = 1e-9, 1e-6,
1e-4, 1e-3. N
joint vectors uniform in (−π, π]^6 give the poses; ``robot.ik`` solves them in one batch (after
a warm-up batch on the same robot, so that building its general fallback is not timed).
Reported per arm and t: recall (the generating joints within 1e-6 rad of an exact solution),
the worst FK error of an exact solution (max of position / reach and rotation in rad, on the
true model), unconverged slots, how many poses went to the general solver, and µs per pose
(best and median of 3 batches, all cores). About two minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

from arms import pose_errors, wrap
from run import machine_info
from screwik import catalog
from screwik.solvers import general as general_module
from sweeps import calibrated

HERE = Path(__file__).resolve().parent
ARMS = ("gsk-rb20", "puma560", "abb-irb2400", "ur5")
DEVIATIONS = (1e-9, 1e-6, 1e-4, 1e-3)
MATCH_ATOL = 1e-6


def measure(name: str, t: float, n: int, seed: int) -> dict[str, float]:
    rng = np.random.default_rng(seed)
    robot = calibrated(catalog.load(name), t, rng)
    q = rng.uniform(-math.pi, math.pi, (n, 6))
    T = robot.fk(q)
    robot.ik(T)  # warm-up: compiles, and builds the general fallback if a pose needs it
    counted = {"poses": 0}
    original = general_module.GeneralSolver.solve

    def counting(self: general_module.GeneralSolver, T_in: np.ndarray, seed: object = None):
        counted["poses"] += int(np.prod(np.shape(T_in)[:-2]))
        return original(self, T_in, seed)

    general_module.GeneralSolver.solve = counting  # type: ignore[method-assign]
    try:
        times = []
        for _ in range(3):
            start = time.perf_counter()
            sols = robot.ik(T)
            times.append(time.perf_counter() - start)
    finally:
        general_module.GeneralSolver.solve = original  # type: ignore[method-assign]
    gap = np.abs(wrap(sols.q - q[:, None])).max(-1)
    found = np.where(sols.exact, gap, np.inf).min(-1) <= MATCH_ATOL
    pos, ang = pose_errors(robot, sols.q, T)
    worst = np.where(sols.exact, np.maximum(pos, ang), 0.0).max(initial=0.0)
    return {
        "slots": sols.q.shape[-2],
        "recall": float(found.mean()),
        "missed": int((~found).sum()),
        "worst": float(worst),
        "unconverged": int(sols.unconverged.sum()),
        "general": counted["poses"] / 3,
        "best": min(times) / n * 1e6,
        "median": float(np.median(times)) / n * 1e6,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=42)
    parser.add_argument("--output", type=Path, default=HERE / "calibrated.md")
    args = parser.parse_args(argv)
    info = machine_info()
    lines = [
        "# Calibrated arms: recall and cost of the refined solve",
        "",
        f"`python benchmarks/calibrated.py --n {args.n} --seed {args.seed}`; "
        + ", ".join(f"{k} {v}" for k, v in info.items()),
        "",
        "Every axis tilted and every axis point moved by the deviation (times the reach); "
        f"{args.n:,} uniform poses per row; µs per pose in one batch on all cores "
        "(best / median of 3).",
        "",
        "| arm | deviation | slots | recall (missed) | worst FK error | unconverged | "
        "poses to the general solver | µs/pose best / median |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name in ARMS:
        for t in DEVIATIONS:
            r = measure(name, t, args.n, args.seed)
            row = (
                f"| {name} | {t:g} | {r['slots']} | {r['recall']:.4f} ({r['missed']}) | "
                f"{r['worst']:.1e} | {r['unconverged']} | {r['general']:.0f} | "
                f"{r['best']:.1f} / {r['median']:.1f} |"
            )
            print(row, flush=True)
            lines.append(row)
    args.output.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
