"""Calibrated arms: recall and batch cost of the refined solve, every axis off by the same amount.

Usage::

    python benchmarks/calibrated.py [--n 5000] [--seed 42] [--output benchmarks/calibrated.md]

For three offset-wrist arms of the catalog and a UR5, every axis is tilted by t rad about a
random perpendicular and every axis point moved by t × reach in a random direction (the
construction of ``tests/reference.py``'s ``calibrated``), for t = 1e-9, 1e-6, 1e-4, 1e-3. N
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

from run import machine_info
from screwik import Robot, catalog
from screwik.solvers import general as general_module

HERE = Path(__file__).resolve().parent
ARMS = ("gsk-rb20", "puma560", "abb-irb2400", "ur5")
DEVIATIONS = (1e-9, 1e-6, 1e-4, 1e-3)
MATCH_ATOL = 1e-6


def calibrated(robot: Robot, t: float, rng: np.random.Generator) -> Robot:
    """Every axis tilted by ``t`` rad, every point moved by ``t`` × length_scale."""
    axes, points = robot.axes.copy(), robot.points.copy()
    for i in (2, 0, 1, 3, 4, 5):
        normal = np.cross(axes[i], rng.normal(size=3))
        axis = axes[i] * math.cos(t) + np.cross(normal / np.linalg.norm(normal), axes[i]) * (
            math.sin(t)
        )
        axes[i] = axis / np.linalg.norm(axis)
    for i in range(6):
        direction = rng.normal(size=3)
        points[i] += t * robot.length_scale * direction / np.linalg.norm(direction)
    return Robot.from_poe(axes, points, robot.home, name=f"{robot.name} calibrated")


def fk_error(robot: Robot, T: np.ndarray, q: np.ndarray, exact: np.ndarray) -> float:
    """Largest FK error of the exact solutions: position / reach or rotation angle."""
    pose = np.repeat(T[:, None], q.shape[1], axis=1)[exact]
    T_q = robot.fk(q[exact])
    pos = np.linalg.norm(T_q[:, :3, 3] - pose[:, :3, 3], axis=-1) / robot.length_scale
    cos = (np.einsum("nij,nij->n", T_q[:, :3, :3], pose[:, :3, :3]) - 1.0) / 2.0
    sin = np.linalg.norm(T_q[:, :3, :3] - pose[:, :3, :3], axis=(-2, -1)) / math.sqrt(8.0)
    angle = np.arctan2(sin, cos)
    return float(max(pos.max(initial=0.0), angle.max(initial=0.0)))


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
    gap = np.abs(np.remainder(sols.q - q[:, None] + math.pi, 2 * math.pi) - math.pi).max(-1)
    found = np.where(sols.exact, gap, np.inf).min(-1) <= MATCH_ATOL
    return {
        "slots": sols.q.shape[-2],
        "recall": float(found.mean()),
        "missed": int((~found).sum()),
        "worst": fk_error(robot, T, sols.q, sols.exact),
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
