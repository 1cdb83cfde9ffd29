"""Recall of screwik's inverse kinematics: FK then IK, a million poses per arm, and the sweeps.

Usage::

    python benchmarks/recall.py [--n 1000000] [--sweep-n 200] [--seed 0]
                                [--only recall|sweeps|memory] [--out docs]

For every catalog arm that ``robot.ik`` solves and a random arm of every family it solves
(forward and read backwards; benchmarks/arms.py, one line per family), N joint vectors are drawn
uniformly within the joint limits and N uniformly in (−π, π]^6; their poses (``robot.fk``) are
solved in batches and every solution is checked by forward kinematics. Reported per arm and
sampling: recall (the generating joints within 1e-8 rad of an exact solution), the worst and
median FK error of the exact solutions (max of position / length scale and rotation in rad),
the counts of least-squares, singular and unconverged slots, and the count of solutions flagged
exact that miss their pose by more than FK_CHECK_RTOL (must be 0). Writes docs/recall.md.

Then the memory of a 1e6-pose batch (benchmarks/memory.py, in a subprocess; docs/memory.md) and
the sweeps of benchmarks/sweeps.py (wrist, shoulder, elbow, rounded poses, calibrated arms;
docs/sweeps.md). A progress bar is shown with tqdm when it is installed.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from arms import (
    CONDITIONED_FACTOR,
    MATCH_ATOL,
    Arm,
    Tally,
    catalog_arms,
    family_arms,
    sample_joints,
)
from run import machine_info
from screwik.tolerances import FK_CHECK_RTOL
from sweeps import SWEEP_ATOL, SWEEPS, Row

HERE = Path(__file__).resolve().parent
CHUNK = 50_000


class Progress:
    """tqdm when installed, else a line on stderr now and then."""

    def __init__(self, total: int, label: str) -> None:
        self.total, self.label, self.done, self.start = total, label, 0, time.perf_counter()
        self._last = 0.0
        try:
            from tqdm import tqdm  # type: ignore[import-untyped]

            self.bar: Any = tqdm(total=total, desc=label, unit="pose", unit_scale=True)
        except ImportError:
            self.bar = None

    def update(self, n: int) -> None:
        self.done += n
        if self.bar is not None:
            self.bar.update(n)
            return
        now = time.perf_counter()
        if now - self._last > 2.0 or self.done == self.total:
            self._last = now
            rate = self.done / max(now - self.start, 1e-9)
            print(
                f"\r{self.label}: {self.done:,}/{self.total:,} poses ({rate:,.0f}/s)",
                end="" if self.done < self.total else "\n",
                file=sys.stderr,
                flush=True,
            )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def measure(arm: Arm, n: int, within_limits: bool, seed: int, progress: Progress) -> Tally:
    """FK → IK of ``n`` random joint vectors of ``arm``, in chunks."""
    rng = np.random.default_rng(seed)
    tally = Tally()
    for start in range(0, n, CHUNK):
        q = sample_joints(arm.robot, min(CHUNK, n - start), rng, within_limits)
        T = arm.robot.fk(q)
        tally.add(arm.robot, q, T, arm.robot.ik(T))
        progress.update(q.shape[0])
    tally.settle()
    return tally


def recall_rows(arms: list[Arm], n: int, seed: int) -> list[tuple[Arm, str, Tally]]:
    progress = Progress(2 * n * len(arms), "recall")
    rows = []
    for i, arm in enumerate(arms):
        for j, (name, within) in enumerate((("limits", True), ("uniform", False))):
            rows.append((arm, name, measure(arm, n, within, seed + 100 * i + j, progress)))
    progress.close()
    return rows


def _e(x: float) -> str:
    return "—" if not np.isfinite(x) else f"{x:.1e}"


def _pct(part: int, whole: int) -> str:
    if whole == 0:
        return "—"
    return "100%" if part == whole else f"{100.0 * part / whole:.4f}%"


def recall_table(rows: Iterable[tuple[Arm, str, Tally]]) -> list[str]:
    lines = [
        "| arm | family | joints | poses | recall | within 1e-8 rad | exact FK error: worst "
        "(median) | least squares | singular | unconverged | no exact solution | wrong exact |",
        "|---|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|",
    ]
    for arm, sampling, t in rows:
        worst = max(t.worst_position, t.worst_rotation)
        lines.append(
            f"| {arm.label} | {arm.family} | {sampling} | {t.poses:,} "
            f"| {_pct(t.recovered_conditioned, t.poses)} | {_pct(t.recovered, t.poses)} "
            f"| {_e(worst)} ({_e(t.median)}) "
            f"| {t.least_squares:,} | {t.singular:,} "
            f"| {t.unconverged:,} | {t.poses - t.reproduced:,} | **{t.wrong}** |"
        )
    return lines


def sweep_rows(arms: list[Arm], n: int, seed: int) -> Iterator[Row]:
    for i, arm in enumerate(arms):
        for j, sweep in enumerate(SWEEPS.values()):
            yield from sweep(arm, n, np.random.default_rng([seed, i, j]))


def sweep_tables(rows: list[Row]) -> list[str]:
    lines: list[str] = []
    for sweep in dict.fromkeys(r.sweep for r in rows):
        lines += [
            "",
            f"### {sweep}",
            "",
            "| arm | k | poses | exact found | joints recovered | worst FK error (pos / L, rad) "
            "| singular | least squares | unconverged | wrong exact |",
            "|---|---|---:|---:|---:|---|---:|---:|---:|---:|",
        ]
        for r in (r for r in rows if r.sweep == sweep):
            t = r.tally
            lines.append(
                f"| {r.arm} | {r.k} | {t.poses} | {_pct(t.reproduced, t.poses)} "
                f"| {_pct(t.recovered, t.poses)} | {_e(t.worst_position)}, {_e(t.worst_rotation)} "
                f"| {t.singular} | {t.least_squares} | {t.unconverged} | **{t.wrong}** |"
            )
    return lines


def header(title: str, info: dict[str, str], command: str) -> list[str]:
    lines = [f"# {title}", "", f"`{command}`", ""]
    lines += [f"- {key}: {value}" for key, value in info.items() if key != "EAIK"]
    return [*lines, ""]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=1_000_000, help="poses per arm and sampling")
    parser.add_argument("--sweep-n", type=int, default=200, help="poses per sweep row")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", choices=["recall", "sweeps", "memory"])
    parser.add_argument("--out", type=Path, default=HERE.parent / "docs")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    info = machine_info()
    command = "python benchmarks/recall.py " + " ".join(argv if argv is not None else sys.argv[1:])
    arms = catalog_arms() + family_arms(args.seed)
    wrong = 0
    if args.only in (None, "recall"):
        rows = recall_rows(arms, args.n, args.seed)
        wrong += sum(t.wrong for _, _, t in rows)
        text = header("Recall: FK then IK on random joints", info, command)
        loosest = max(t.worst_conditioned_ratio for _, _, t in rows)
        text += [
            f"Recall: the generating joints within {MATCH_ATOL:g} rad (every joint, wrapped) of "
            "a solution flagged exact, or, for the rare pose that determines its joints only "
            f"loosely, within {CONDITIONED_FACTOR:g} ε ‖J_x⁻¹‖ of one (ε ‖J_x⁻¹‖: how far the "
            "round-off of a pose moves its joints, to first order; J_x the Jacobian of tool "
            "position / length scale and orientation). The poses outside 1e-8 rad, recalled "
            f"or not, are at most {loosest:.3g} ε ‖J_x⁻¹‖ away (the general arms' few misses "
            "included). FK errors: max(position / length scale, rotation in rad) of the exact "
            f"solutions. Wrong exact: exact solutions off by more than {FK_CHECK_RTOL:g}. Slot "
            "counts are over all slots of all poses (8 a pose, 16 for the general arms).",
            "",
            *recall_table(rows),
        ]
        (args.out / "recall.md").write_text("\n".join(text) + "\n")
        print("\n".join(recall_table(rows)))
    if args.only in (None, "memory"):
        memory = memory_section()
        text = header("Memory of a batch", info, command) + memory
        (args.out / "memory.md").write_text("\n".join(text) + "\n")
        print("\n".join(memory))
    if args.only in (None, "sweeps"):
        sweep_arms = [a for a in arms if a.label in SWEEP_ARMS or a.label.startswith("random")]
        rows_s = list(sweep_rows(sweep_arms, args.sweep_n, args.seed))
        wrong += sum(r.tally.wrong for r in rows_s)
        text = header("Sweeps: singularities, rounded poses, calibrated arms", info, command)
        text += [
            f"Each row: {args.sweep_n} poses (generating joints as the seed). Joints recovered: "
            f"within {SWEEP_ATOL:g} rad of an exact solution (rounded poses: within the "
            "first-order bound of tests/test_rounded_poses.py). See benchmarks/sweeps.py.",
            *sweep_tables(rows_s),
        ]
        (args.out / "sweeps.md").write_text("\n".join(text) + "\n")
    print(f"solutions flagged exact that are wrong: {wrong}")
    return 1 if wrong else 0


#: Catalog arms that the sweeps cover (with every random family arm).
SWEEP_ARMS = ("gsk-rb20", "puma560", "kuka-kr6-r700-sixx", "ur5")


def memory_section() -> list[str]:
    proc = subprocess.run(
        [sys.executable, str(HERE / "memory.py")], capture_output=True, text=True, check=True
    )
    return proc.stdout.strip().splitlines()


if __name__ == "__main__":
    raise SystemExit(main())
