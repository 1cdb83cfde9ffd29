"""Benchmark the spherical-wrist and three-parallel solvers against EAIK, side by side in one run.

Usage::

    python benchmarks/families.py [--quick] [--seed N] [--output PATH]

No production 6R arm is in either family (IK-Geo's own table of examples lists "N/A" for three
parallel axes and a 7R arm with a joint held fixed for the general spherical wrist), so the arms
are, each built here from its definition with a fixed seed:

* ``franka-panda-j5-locked`` — the catalog's Franka Panda with joint 5 held at 0: its first
  three axes meet, the other three are skew (the general sp5 case, read backwards);
* ``spherical-wrist, general`` — random skew axes 1, 2, 3 and a spherical wrist (sp5);
* ``spherical-wrist, axes 1, 2 meet`` — the decomposition sp3 + sp2;
* ``three-parallel, general`` — axes 2 ∥ 3 ∥ 4 in one sense, axes 1, 5, 6 random (sp6);
* ``three-parallel, axis 3 reversed`` — the same with ω3 = −ω2 (a URDF convention choice).

Measured for each (helpers of ``benchmarks/run.py``, where they are described): accuracy on the
same random poses (largest FK error of the solutions flagged exact, solutions per pose), single-
pose latency of ``robot.ik(T)`` against EAIK's ``IK(T)`` (interleaved repeats), the compiled
kernel alone, and batch throughput against ``IK_batched`` on all cores. The table goes to
``benchmarks/families.md`` headed by the machine. EAIK is optional (``pip install ".[bench]"``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from arms import random_rotation  # noqa: E402  (scripts next to this one)
from run import (  # noqa: E402
    MM_PER_M,
    THROUGHPUT_ROUNDS,
    Accuracy,
    Eaik,
    _fmt_rates,
    _lat,
    _ratio,
    _ratios,
    eaik_accuracy,
    machine_info,
    poses_in_chunks,
    publish,
    sample_joints,
    screwik_accuracy,
    time_ik,
)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def spherical_wrist_arm(seed: int, meet12: bool) -> Any:
    """Random skew axes 1, 2, 3 (axes 1, 2 through one point with ``meet12``), wrist axes
    x, y, x of a random frame through a random centre, tool frame near it."""
    from screwik.robot import Robot

    rng = np.random.default_rng(seed)
    w = [_unit(rng.normal(size=3)) for _ in range(3)]
    q = [0.4 * rng.normal(size=3) for _ in range(3)]
    if meet12:
        q[1] = q[0]
    c = 0.6 * rng.normal(size=3)
    F = random_rotation(rng)
    axes = np.array([*w, F[:, 0], F[:, 1], F[:, 0]])
    points = np.array([*q, c, c, c])
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = c + 0.1 * rng.normal(size=3)
    name = "spherical-wrist, axes 1, 2 meet" if meet12 else "spherical-wrist, general"
    return Robot.from_poe(axes, points, home, name=name)


def three_parallel_arm(seed: int, reversed_axis3: bool) -> Any:
    """Axes 2 ∥ 3 ∥ 4 along a random k (axis 3 along −k with ``reversed_axis3``), axes 1, 5, 6
    random, points random."""
    from screwik.robot import Robot

    rng = np.random.default_rng(seed)
    k = _unit(rng.normal(size=3))
    w1, w5, w6 = (_unit(rng.normal(size=3)) for _ in range(3))
    axes = np.array([w1, k, -k if reversed_axis3 else k, k, w5, w6])
    points = 0.4 * rng.normal(size=(6, 3))
    home = np.eye(4)
    home[:3, :3] = random_rotation(rng)
    home[:3, 3] = 0.8 * rng.normal(size=3)
    name = "three-parallel, axis 3 reversed" if reversed_axis3 else "three-parallel, general"
    return Robot.from_poe(axes, points, home, name=name)


def arms() -> list[Any]:
    from screwik import catalog

    return [
        catalog.load("franka-panda-j5-locked"),
        spherical_wrist_arm(11, meet12=False),
        spherical_wrist_arm(12, meet12=True),
        three_parallel_arm(13, reversed_axis3=False),
        three_parallel_arm(14, reversed_axis3=True),
    ]


def _acc(a: Accuracy) -> str:
    return f"{a.max_position_mm:.1e} mm / {a.max_rotation_rad:.1e} rad"


def _counts(a: Accuracy) -> str:
    c = a.exact_per_pose
    return f"{c.mean():.2f} ({c.min()} to {c.max()})"


def bench_arm(robot: Any, args: argparse.Namespace, rng: np.random.Generator) -> dict[str, Any]:
    from screwik.families import classify

    c = classify(robot)
    latency_poses, repeats = (50, 21) if args.quick else (200, 101)
    accuracy_poses = 2_000 if args.quick else 20_000
    sizes = [10_000] if args.quick else [100_000, 1_000_000]
    res: dict[str, Any] = {"family": c.family.value + (" (reversed)" if c.reversed else "")}
    eaik = Eaik.build(robot)
    name = robot.name
    print(f"[{name}] accuracy on {accuracy_poses:,} poses ...", flush=True)
    T_acc = poses_in_chunks(robot, sample_joints(robot, accuracy_poses, rng))
    res["accuracy"] = {"screwik": screwik_accuracy(robot, T_acc)}
    if eaik is not None:
        try:
            res["accuracy"]["eaik"] = eaik_accuracy(robot, eaik, T_acc)
        except Exception as exc:  # an arm EAIK has no decomposition for
            res["eaik_refusal"] = f"{type(exc).__name__}: {exc}"
            eaik = None
    time_ik(name, robot, eaik, rng, latency_poses, repeats, sizes, res)
    return res


def render(results: dict[str, Any]) -> str:
    lines = ["# screwik against EAIK: spherical-wrist and three-parallel arms", ""]
    lines += [f"- {k}: {v}" for k, v in results["machine"].items()]
    lines += [f"- seed {results['seed']}{', quick' if results['quick'] else ''}", ""]
    for name, res in results["arms"].items():
        lines += [f"## {name} ({res['family']})", ""]
        if "eaik_refusal" in res:
            lines += [f"EAIK refuses this arm: {res['eaik_refusal']}", ""]
        lines += ["| measure | screwik | EAIK | ratio (>1: screwik better) |", "|---|---|---|---|"]
        lat_s, lat_e = res["latency"]["screwik"], res["latency"].get("eaik")
        eaik_cells = (
            f"{_lat(lat_e)} | {_ratio(lat_e.median_us, lat_s.median_us)} |" if lat_e else "— | — |"
        )
        lines.append(f"| one pose, µs: median (p10 to p90) | {_lat(lat_s)} | {eaik_cells}")
        if res["kernel"] is not None:
            lines.append(f"| the kernel alone (compiled loop), µs | {_lat(res['kernel'])} | | |")
        for n, rates in res["throughput"].items():
            s, e = rates["screwik"], rates.get("eaik")
            lines.append(
                f"| batch of {n:,}, poses/s: best (median) of {THROUGHPUT_ROUNDS} | "
                f"{_fmt_rates(s)} | " + (f"{_fmt_rates(e)} | {_ratios(s, e)} |" if e else "— | — |")
            )
        acc_s, acc_e = res["accuracy"]["screwik"], res["accuracy"].get("eaik")
        lines.append(
            f"| largest FK error of a solution flagged exact | {_acc(acc_s)} | "
            + (f"{_acc(acc_e)} | |" if acc_e else "— | |")
        )
        lines.append(
            f"| exact solutions per pose: mean (min to max) | {_counts(acc_s)} | "
            + (f"{_counts(acc_e)} | |" if acc_e else "— | |")
        )
        lines.append(
            f"| solutions flagged least squares | {acc_s.least_squares:,} | "
            + (f"{acc_e.least_squares:,} | |" if acc_e else "— | |")
        )
        lines.append("")
    lines.append(
        "Latency ratio = EAIK time / screwik time; throughput ratio = screwik rate / EAIK rate. "
        "Errors are measured through screwik's fk for both (positions in mm, the arms in "
        f"metres times {MM_PER_M:g}); an error of the order of the arm's size on a solution "
        "flagged exact is a wrong answer."
    )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (about a minute)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output", type=Path, default=HERE / "families.md")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    results: dict[str, Any] = {
        "machine": machine_info(),
        "seed": args.seed,
        "quick": args.quick,
        "arms": {},
    }
    for robot in arms():
        results["arms"][robot.name] = bench_arm(robot, args, rng)
    publish(render(results), args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
