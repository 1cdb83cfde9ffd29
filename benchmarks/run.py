"""Benchmark screwik's inverse kinematics against EAIK, side by side in one run, per family.

Usage::

    python benchmarks/run.py [--quick] [--robot NAME] [--seed N] [--output PATH]

Every closed-form family is benchmarked on one real arm (``FAMILY_ARMS``: the GSK-RB20 for the
offset wrist, the UR5 for the UR type; ``--robot`` picks one catalog arm instead), and on a
calibrated variant of it (axis 3 tilted by 1e-6 rad, every axis point moved by 1e-6 of reach),
which screwik solves on the ideal model and refines. What is measured (see
``benchmarks/README.md``):

* single-pose latency: ``robot.ik(T)`` against EAIK's ``IK(T)``, interleaved repeats, µs per pose
  (median, p10, p90), and the compiled kernel alone (a compiled loop over the poses, without
  the way in from Python: the C call of ``screwik._onepose`` and the Python face);
* batch throughput: ``robot.ik(T_batch)`` against EAIK's ``IK_batched(..., num_worker_threads =
  os.cpu_count())``, poses per second, after one untimed round the best and the median of 5;
* first-call cost of screwik (import + first ``ik``), in two fresh subprocesses (the kernels are
  compiled at install: nothing is compiled at run time);
* accuracy on the same poses: the largest forward-kinematics error of the returned solutions, and
  the number of solutions per pose;
* the calibrated variant: latency, throughput and accuracy of the refined solve, as a cost
  against the exact arm's, and what EAIK does with that arm.

EAIK is optional (``pip install ".[bench]"``); without it only screwik is timed.
"""

from __future__ import annotations

import argparse
import datetime as dt
import gc
import importlib.metadata
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
MM_PER_M = 1000.0
US_PER_S = 1e6

#: (family, catalog arm): one real arm per closed-form family, benchmarked in this order.
FAMILY_ARMS = (("offset wrist (NIKA-T)", "gsk-rb20"), ("UR type", "ur5"))

#: The calibrated variant of each arm: axis 3 tilted by this many radians and every axis point
#: moved by this fraction of the reach (the issue's middle case).
CALIBRATION_TILT = 1e-6
CALIBRATION_SHIFT = 1e-6


# ------------------------------------------------------------------------------ machine info


def machine_info() -> dict[str, str]:
    """nproc, CPU model, versions and the date, for the results table."""
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        nproc = str(len(os.sched_getaffinity(0)))
    except AttributeError:
        nproc = str(os.cpu_count())

    def version(dist: str) -> str:
        try:
            return importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            return "not installed"

    from screwik._parallel import num_threads

    commit = "unknown"
    try:
        rev = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=HERE,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain"], cwd=HERE, capture_output=True, text=True, check=True
        ).stdout.strip()
        commit = rev + (" + uncommitted changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        pass
    return {
        "date (UTC)": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M"),
        "nproc": nproc,
        "CPU": cpu,
        "OS": f"{platform.system()} {platform.release()}",
        "Python": platform.python_version(),
        "numpy": version("numpy"),
        "screwik threads": str(num_threads()),
        "EAIK": version("EAIK"),
        "screwik": f"{version('screwik')} (git {commit})",
    }


# ------------------------------------------------------------------------------ sampling


def sample_joints(robot: Any, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` joint vectors drawn uniformly within the joint limits (±π where a limit is open)."""
    low = np.full(6, -np.pi)
    high = np.full(6, np.pi)
    limits = getattr(robot, "joint_limits", None)
    if limits is not None:
        limits = np.asarray(limits, dtype=np.float64)
        low = np.clip(np.where(np.isfinite(limits[:, 0]), limits[:, 0], -np.pi), -np.pi, np.pi)
        high = np.clip(np.where(np.isfinite(limits[:, 1]), limits[:, 1], np.pi), -np.pi, np.pi)
    return rng.uniform(low, high, size=(n, 6))


def poses_in_chunks(robot: Any, q: np.ndarray, chunk: int = 100_000) -> np.ndarray:
    """``robot.fk(q)`` for a large batch, a chunk at a time (bounded temporary memory)."""
    out = np.empty((*q.shape[:-1], 4, 4))
    for start in range(0, q.shape[0], chunk):
        out[start : start + chunk] = robot.fk(q[start : start + chunk])
    return out


# ------------------------------------------------------------------------------ EAIK


@dataclass
class Eaik:
    """EAIK's solver for the same arm, and the frame change it needs.

    EAIK's robot is given by H (joint axes) and P (offsets between consecutive axis points, the
    last one to the tool); its tool rotation at zero joints is the identity, so a screwik pose T
    is given to EAIK as ``T @ blockdiag(R_homeᵀ, 1)``.
    """

    solver: Any
    tool_fix: np.ndarray
    version: str

    @classmethod
    def build(cls, robot: Any) -> Eaik | None:
        try:
            from eaik.IK_HP import HPRobot
        except ImportError:
            return None
        axes = np.asarray(robot.axes, dtype=np.float64)
        points = np.asarray(robot.points, dtype=np.float64)
        home = np.asarray(robot.home, dtype=np.float64)
        P = np.empty((7, 3))
        P[0] = points[0]
        P[1:6] = points[1:] - points[:-1]
        P[6] = home[:3, 3] - points[5]
        tool_fix = np.eye(4)
        tool_fix[:3, :3] = home[:3, :3].T
        return cls(HPRobot(axes.copy(), P), tool_fix, importlib.metadata.version("EAIK"))

    def convert(self, T: np.ndarray) -> np.ndarray:
        """Screwik poses (..., 4, 4) -> EAIK's tool convention, C-contiguous."""
        return np.ascontiguousarray(T @ self.tool_fix)


# ------------------------------------------------------------------------------ accuracy


@dataclass
class Accuracy:
    """Worst FK error over a method's exact solutions, and its solutions per pose.

    Least-squares solutions (branches that cannot reach the pose: for an offset arm some branches
    of a reachable pose are out of reach) are counted, but their residual is not an error.
    """

    max_position_mm: float
    max_rotation_rad: float
    exact_per_pose: np.ndarray = field(repr=False)
    least_squares: int

    @property
    def poses(self) -> int:
        return int(self.exact_per_pose.shape[0])


def fk_errors(robot: Any, q: np.ndarray, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position (robot unit) and rotation (rad) errors of ``fk(q)`` (M, 6) against T (M, 4, 4)."""
    from screwik.lie import pose_error

    if q.shape[0] == 0:
        return np.zeros(0), np.zeros(0)
    pos, rot = pose_error(robot.fk(q), T)
    return np.asarray(pos), np.asarray(rot)


def screwik_accuracy(robot: Any, T: np.ndarray) -> Accuracy:
    sols = robot.ik(T)
    exact = np.asarray(sols.exact, dtype=bool)
    q = np.asarray(sols.q)[exact]
    T_rep = np.broadcast_to(T[:, None], (*exact.shape, 4, 4))[exact]
    pos, rot = fk_errors(robot, q, T_rep)
    ls = int(np.sum(np.asarray(sols.least_squares, dtype=bool) & np.asarray(sols.valid)))
    return Accuracy(
        float(pos.max(initial=0.0)) * MM_PER_M,
        float(rot.max(initial=0.0)),
        exact.sum(axis=-1),
        ls,
    )


def eaik_accuracy(robot: Any, eaik: Eaik, T: np.ndarray) -> Accuracy:
    results = [eaik.solver.IK(T_e) for T_e in eaik.convert(T)]
    q_rows, T_rows, counts, ls = [], [], [], 0
    for T_i, res in zip(T, results, strict=True):
        Q = np.asarray(res.Q, dtype=np.float64).reshape(-1, 6)
        is_ls = np.asarray(res.is_LS, dtype=bool).reshape(-1)
        ls += int(np.sum(is_ls))
        counts.append(int(np.sum(~is_ls)))
        q_rows.append(Q[~is_ls])
        T_rows.append(np.broadcast_to(T_i, (int(np.sum(~is_ls)), 4, 4)))
    pos, rot = fk_errors(robot, np.concatenate(q_rows), np.concatenate(T_rows))
    return Accuracy(
        float(pos.max(initial=0.0)) * MM_PER_M,
        float(rot.max(initial=0.0)),
        np.asarray(counts),
        ls,
    )


# ------------------------------------------------------------------------------ timing


@dataclass
class Latency:
    median_us: float
    p10_us: float
    p90_us: float
    samples: list[float] = field(repr=False)


def _summary(samples_us: Sequence[float]) -> Latency:
    a = np.asarray(samples_us)
    p10, med, p90 = np.percentile(a, [10, 50, 90])
    return Latency(float(med), float(p10), float(p90), list(map(float, a)))


def interleaved_latency(
    calls: dict[str, tuple[Callable[[Any], Any], Sequence[Any]]], repeats: int
) -> dict[str, Latency]:
    """Time each method on its list of single poses, repeats interleaved, µs per pose.

    Every repeat runs each method once over all its poses (one call per pose) and records the
    elapsed time divided by the number of poses; the order of the methods alternates between
    repeats so that both share the machine's noise. The garbage collector is off while timing.
    """
    samples: dict[str, list[float]] = {name: [] for name in calls}
    names = list(calls)
    for fn, poses in calls.values():  # warm-up (compilation, caches)
        for T in poses[:3]:
            fn(T)
    gc_was_on = gc.isenabled()
    gc.disable()
    try:
        for r in range(repeats):
            order = names if r % 2 == 0 else names[::-1]
            for name in order:
                fn, poses = calls[name]
                t0 = time.perf_counter()
                for T in poses:
                    fn(T)
                elapsed = time.perf_counter() - t0
                samples[name].append(elapsed / len(poses) * US_PER_S)
    finally:
        if gc_was_on:
            gc.enable()
    return {name: _summary(s) for name, s in samples.items()}


@dataclass
class Throughput:
    """Poses per second of a batch solve: the best and the median of the timed rounds."""

    best: float
    median: float


#: Timed rounds of a batch solve, after WARMUP_ROUNDS untimed ones.
THROUGHPUT_ROUNDS = 5
#: Untimed rounds first, for at least WARMUP_SECONDS and WARMUP_ROUNDS. The first large
#: batches of a process run up to 2.5x slower: on this machine (a Firecracker VM) memory the
#: guest has not used recently is backed by the host on first touch, and a 1e5-pose round then
#: spends 50-60 ms of its 80 ms in the kernel zeroing fresh 2 MB pages (the same 178 faults as a
#: fast round; pre-touching 400 MB once removes it), for about the first 0.4 s of rounds.
#: Each solver is timed in its own steady state, its rounds in a row: alternating them with
#: EAIK's (whose 1e6-pose result is a list of a million pybind11 objects, whose memory the
#: allocator keeps once freed) gives screwik fresh memory for its 400 MB output every round:
#: 0.5-0.7 s of kernel time, 1.1-1.3 M poses/s instead of 2.9 M (measured).
WARMUP_SECONDS = 0.5
WARMUP_ROUNDS = 2


def best_throughput(fn: Callable[[], Any], n: int, rounds: int = THROUGHPUT_ROUNDS) -> Throughput:
    """Poses per second of ``fn()`` (which solves ``n`` poses): untimed rounds (see
    WARMUP_SECONDS), then ``rounds`` timed ones, the best and the median."""
    start = time.perf_counter()
    warm = 0
    while warm < WARMUP_ROUNDS or time.perf_counter() - start < WARMUP_SECONDS:
        fn()  # untimed (its result freed at once)
        warm += 1
    times = []
    for _ in range(rounds):
        gc.collect()
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
        del result
    return Throughput(n / min(times), n / float(np.median(times)))


FIRST_CALL_SCRIPT = r"""
import json, sys, time
t0 = time.perf_counter()
import numpy as np
import screwik.catalog as catalog
robot = catalog.load(sys.argv[1])
T = robot.fk(np.deg2rad([-4.57, 8.88, 17.94, 0.0, 61.88, 37.39]))
t1 = time.perf_counter()
robot.ik(T)
t2 = time.perf_counter()
robot.ik(np.stack([T, T]))
t3 = time.perf_counter()
robot.ik(T)
t4 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "first_ik": t2 - t1, "first_batch_ik": t3 - t2,
                  "second_ik": t4 - t3}))
"""


def first_call_times(robot_name: str) -> dict[str, dict[str, float]]:
    """Import + first ``ik`` (single pose, then a batch) in a fresh process, twice (the kernels
    are compiled at install: there is no cache to warm; the second process shows the spread)."""
    out: dict[str, dict[str, float]] = {}
    with tempfile.TemporaryDirectory(prefix="screwik-first-call-") as home:
        env = dict(os.environ, HOME=home)
        for label in ("first process", "second process"):
            t0 = time.perf_counter()
            proc = subprocess.run(
                [sys.executable, "-c", FIRST_CALL_SCRIPT, robot_name],
                env=env,
                capture_output=True,
                text=True,
                check=False,
            )
            wall = time.perf_counter() - t0
            if proc.returncode != 0:
                raise RuntimeError(f"first-call subprocess failed:\n{proc.stderr}")
            times = json.loads(proc.stdout.strip().splitlines()[-1])
            times["process_wall"] = wall
            out[label] = times
    return out


def time_ik(
    name: str,
    robot: Any,
    eaik: Eaik | None,
    rng: np.random.Generator,
    latency_poses: int,
    repeats: int,
    sizes: Sequence[int],
    res: dict[str, Any],
) -> None:
    """Single-pose latency (interleaved with EAIK's), the kernel alone, and batch throughput
    for each size (best and median of 5 after a warm-up, EAIK's ``IK_batched`` on all cores)
    into ``res``."""
    print(f"[{name}] single-pose latency: {latency_poses} poses x {repeats} repeats", flush=True)
    T_lat = poses_in_chunks(robot, sample_joints(robot, latency_poses, rng))
    calls: dict[str, tuple[Callable[[Any], Any], Sequence[Any]]] = {
        "screwik": (robot.ik, [np.ascontiguousarray(T) for T in T_lat])
    }
    if eaik is not None:
        calls["eaik"] = (eaik.solver.IK, list(eaik.convert(T_lat)))
    res["latency"] = interleaved_latency(calls, repeats)
    res["kernel"] = kernel_latency(robot, T_lat, repeats)
    res["throughput"] = {}
    threads = os.cpu_count() or 1
    for n in sizes:
        print(f"[{name}] batch throughput, N = {n:,} ...", flush=True)
        T_batch = poses_in_chunks(robot, sample_joints(robot, n, rng))
        robot.ik(T_batch[:600])  # compile the serial and parallel kernels outside the timing
        rates = {"screwik": best_throughput(lambda T=T_batch: robot.ik(T), n)}
        if eaik is not None:
            T_eaik = eaik.convert(T_batch)
            del T_batch
            rates["eaik"] = best_throughput(
                lambda T=T_eaik: eaik.solver.IK_batched(T, num_worker_threads=threads), n
            )
            del T_eaik
        res["throughput"][n] = rates
        gc.collect()


# ------------------------------------------------------------------------------ calibrated arm


def calibrated_variant(robot: Any, rng: np.random.Generator) -> Any:
    """``robot`` with axis 3 turned by ``CALIBRATION_TILT`` about a random perpendicular and every
    axis point moved by ``CALIBRATION_SHIFT`` × length_scale in a random direction: a measured
    arm, nearly (not exactly) in its family (as tests/reference.py's ``calibrated``)."""
    axes = robot.axes.copy()
    points = robot.points.copy()
    k = np.cross(axes[2], rng.normal(size=3))
    k /= np.linalg.norm(k)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    t = CALIBRATION_TILT
    axes[2] = (np.eye(3) + np.sin(t) * K + (1.0 - np.cos(t)) * (K @ K)) @ axes[2]
    moves = rng.normal(size=(6, 3))
    moves /= np.linalg.norm(moves, axis=1)[:, None]
    points += CALIBRATION_SHIFT * robot.length_scale * moves
    return type(robot).from_poe(axes, points, robot.home, name=f"{robot.name} calibrated")


def eaik_refusal(robot: Any) -> str | None:
    """What EAIK says when asked to solve the home pose of ``robot`` (None if it solves it)."""
    try:
        eaik = Eaik.build(robot)
        if eaik is not None:
            eaik.solver.IK(eaik.convert(np.asarray(robot.home)))
    except Exception as exc:  # EAIK raises RuntimeError for arms it has no decomposition for
        return f"{type(exc).__name__}: {exc}".strip()
    return None


def recovered_fraction(robot: Any, q: np.ndarray, T: np.ndarray) -> float:
    """Fraction of the poses T = fk(q) whose joints q are among the exact solutions (1e-8 rad)."""
    sols = robot.ik(T)
    d = np.abs(np.mod(np.asarray(sols.q) - q[:, None, :] + np.pi, 2.0 * np.pi) - np.pi)
    hit = np.asarray(sols.exact) & (np.nan_to_num(d, nan=np.inf).max(axis=-1) <= 1e-8)
    return float(np.mean(np.any(hit, axis=-1)))


# ------------------------------------------------------------------------------ kernel alone


def kernel_latency(robot: Any, T: np.ndarray, repeats: int) -> Latency | None:
    """µs per pose of the family's C kernel alone: the batch driver on the calling thread
    (``screwik._onepose.solve_many`` with one thread) over the same poses, the solve without
    the way in from Python of a one-pose call (the checks, the outputs, the result object). A
    reversed arm's inner solver is timed on the inverted poses (the reversal itself is numpy
    work outside the kernel)."""
    from screwik import _onepose
    from screwik.solvers.reversed import ReversedSolver, inverse_poses

    solver = robot._ik_solver
    if isinstance(solver, ReversedSolver):
        solver, T = solver.inner, inverse_poses(T)
    address = getattr(solver, "_address", None)
    if address is None:
        return None
    n, K = T.shape[0], solver.n_solutions
    args = (
        address, solver._params, np.ascontiguousarray(T), np.zeros((1, 6)), np.empty((n, K, 6)),
        np.empty((4, n, K), dtype=np.bool_), np.empty(n), np.empty(n, dtype=np.int8), 1,
    )  # fmt: skip
    _onepose.solve_many(*args)
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        _onepose.solve_many(*args)
        samples.append((time.perf_counter() - t0) / n * US_PER_S)
    return _summary(samples)


# ------------------------------------------------------------------------------ report


def _fmt_rates(t: Throughput) -> str:
    return f"{t.best:,.0f} ({t.median:,.0f})"


def _ratios(a: Throughput, b: Throughput) -> str:
    """Best against best, median against median."""
    return f"{a.best / b.best:.2f}x ({a.median / b.median:.2f}x)"


def _fmt_err(x: float) -> str:
    return f"{x:.1e}"


def _ratio(a: float | None, b: float | None) -> str:
    if a is None or b is None or not np.isfinite(a) or not np.isfinite(b) or b == 0:
        return "—"
    return f"{a / b:.2f}x"


def _lat(lat: Latency) -> str:
    return f"{lat.median_us:.2f} ({lat.p10_us:.2f} to {lat.p90_us:.2f})"


def _counts(a: Accuracy) -> str:
    c = a.exact_per_pose
    return f"{c.mean():.2f} ({c.min()} to {c.max()}); {a.least_squares}"


def render_family(family: str, res: dict[str, Any]) -> list[str]:
    """One family's table: the exact arm against EAIK, then its calibrated variant."""
    lines = [f"## {family}: `{res['robot']}`", ""]
    lines += ["| measure | screwik | EAIK | ratio (>1: screwik better) |", "|---|---|---|---|"]
    lat_s = res["latency"]["screwik"]
    lat_e = res["latency"].get("eaik")
    lines.append(
        f"| single-pose IK, µs per pose: median (p10 to p90) | {_lat(lat_s)} | "
        + (f"{_lat(lat_e)} | {_ratio(lat_e.median_us, lat_s.median_us)} |" if lat_e else "— | — |")
    )
    kernel = res.get("kernel")
    if kernel is not None:
        share = f"{kernel.median_us / lat_s.median_us:.0%} of the call"
        lines.append(
            f"| the kernel alone (compiled loop: no dispatch, no Python), µs per pose | "
            f"{_lat(kernel)} | — | {share} |"
        )
    for n, rates in res["throughput"].items():
        s, e = rates["screwik"], rates.get("eaik")
        lines.append(
            f"| batch IK, N = {n:,}, poses/s: best (median) of {THROUGHPUT_ROUNDS} | "
            f"{_fmt_rates(s)} | " + (f"{_fmt_rates(e)} | {_ratios(s, e)} |" if e else "— | — |")
        )
    for label, t in res["first_call"].items():
        lines.append(
            f"| screwik first call, {label}: import / first ik / first batch ik / "
            f"process (s) | {t['import']:.2f} / {t['first_ik']:.2f} / "
            f"{t['first_batch_ik']:.2f} / {t['process_wall']:.2f} | — | — |"
        )
    acc_s, acc_e = res["accuracy"]["screwik"], res["accuracy"].get("eaik")
    lines.append(
        f"| max FK error over exact solutions, {acc_s.poses:,} poses: mm / rad | "
        f"{_fmt_err(acc_s.max_position_mm)} / {_fmt_err(acc_s.max_rotation_rad)} | "
        + (
            f"{_fmt_err(acc_e.max_position_mm)} / {_fmt_err(acc_e.max_rotation_rad)} | — |"
            if acc_e
            else "— | — |"
        )
    )
    lines.append(
        "| exact solutions per pose: mean (min to max); least-squares total | "
        f"{_counts(acc_s)} | " + (f"{_counts(acc_e)} | — |" if acc_e else "— | — |")
    )
    if acc_e:
        differ = int(np.sum(acc_s.exact_per_pose != acc_e.exact_per_pose))
        lines.append(f"| poses where the two count different exact solutions | {differ} | | |")
    cal = res.get("calibrated")
    if cal is not None:
        eaik_says = "refuses" if cal["eaik_refusal"] else "—"
        lines.append(
            f"| calibrated: single-pose IK (refined), µs: median (p10 to p90) | "
            f"{_lat(cal['latency'])} | {eaik_says} | "
            f"costs {cal['latency'].median_us / lat_s.median_us:.1f}x the exact arm's |"
        )
        for n, rate in cal["throughput"].items():
            exact_rate = res["throughput"].get(n, {}).get("screwik")
            cost = "—"
            if exact_rate:
                cost = f"costs {exact_rate.best / rate.best:.1f}x the exact arm's"
            lines.append(
                f"| calibrated: batch IK, N = {n:,}, poses/s: best (median) of "
                f"{THROUGHPUT_ROUNDS} | {_fmt_rates(rate)} | {eaik_says} | {cost} |"
            )
        acc = cal["accuracy"]
        lines.append(
            f"| calibrated: max FK error over exact solutions, {acc.poses:,} poses: mm / rad; "
            f"unconverged branches; poses with the generating joints among the exact | "
            f"{_fmt_err(acc.max_position_mm)} / {_fmt_err(acc.max_rotation_rad)}; "
            f"{cal['unconverged']}; {cal['recovered']:.2%} | {eaik_says} | — |"
        )
    lines.append("")
    if cal is not None and cal["eaik_refusal"]:
        lines.append(
            f"Calibrated `{res['robot']}`: axis 3 tilted by {CALIBRATION_TILT:g} rad and every "
            f"axis point moved by {CALIBRATION_SHIFT:g} of reach. EAIK refuses it: "
            f"`{cal['eaik_refusal']}`."
        )
        lines.append("")
    return lines


def render(results: dict[str, Any]) -> str:
    """The markdown report: machine info, then one table per family."""
    info = results["machine"]
    lines = ["# screwik benchmark results", ""]
    lines.append(
        f"{results['latency_poses']} poses for latency ({results['repeats']} interleaved "
        f"repeats), seed {results['seed']}, mode {'quick' if results['quick'] else 'full'}. "
        f"Written by `python benchmarks/run.py{' --quick' if results['quick'] else ''}`; every "
        "number below is from this one run, on this machine:"
    )
    lines += ["", "| machine | |", "|---|---|"]
    lines += [f"| {k} | {v} |" for k, v in info.items()]
    lines.append("")
    for family, res in results["families"].items():
        lines += render_family(family, res)
    if results.get("eaik") is None:
        lines.append('EAIK is not installed (`pip install ".[bench]"`): only screwik was timed.')
    else:
        lines.append(
            f"EAIK {results['eaik']}: `HPRobot(H, P)` built from the same catalog model; its "
            "solutions were checked through screwik's FK before timing (the accuracy row)."
        )
    lines.append(
        "Exact solutions: screwik's `exact` (valid, not least squares, not unconverged), EAIK's "
        "rows not flagged `is_LS`; both checked with screwik's `fk`. Latency ratio = EAIK time / "
        "screwik time; throughput ratio = screwik rate / EAIK rate. The kernel row times the "
        "family's compiled one-pose kernel in a compiled loop: the rest of a `robot.ik(T)` call "
        "is the way in from Python: the C call of `screwik._onepose` (checks, outputs, result) "
        "and the Python face."
    )
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ main


def bench_family(
    name: str, args: argparse.Namespace, rng: np.random.Generator, sizes: list[int]
) -> tuple[dict[str, Any], str | None]:
    """Every measurement of one arm and its calibrated variant; also EAIK's version (or None)."""
    from screwik import catalog
    from screwik.tolerances import FK_CHECK_RTOL

    robot = catalog.load(name)
    latency_poses, repeats = (50, 21) if args.quick else (200, 101)
    accuracy_poses = 2_000 if args.quick else 20_000
    eaik = Eaik.build(robot)
    res: dict[str, Any] = {"robot": name}

    print(f"[{name}] first-call cost (two fresh subprocesses) ...", flush=True)
    res["first_call"] = first_call_times(name)

    print(f"[{name}] accuracy on {accuracy_poses:,} random poses ...", flush=True)
    T_acc = poses_in_chunks(robot, sample_joints(robot, accuracy_poses, rng))
    res["accuracy"] = {"screwik": screwik_accuracy(robot, T_acc)}
    if eaik is not None:
        acc_e = eaik_accuracy(robot, eaik, T_acc)
        res["accuracy"]["eaik"] = acc_e
        # The frame conversion is right only if EAIK's solutions reach screwik's poses.
        scale_mm = FK_CHECK_RTOL * robot.length_scale * MM_PER_M
        if acc_e.least_squares == 0 and (
            acc_e.max_position_mm > scale_mm or acc_e.max_rotation_rad > FK_CHECK_RTOL
        ):
            print(
                "EAIK's solutions do not reproduce the poses through screwik's fk "
                f"({acc_e.max_position_mm:.3g} mm, {acc_e.max_rotation_rad:.3g} rad): "
                "the H, P conversion is wrong; not timing EAIK",
                file=sys.stderr,
            )
            eaik = None
            del res["accuracy"]["eaik"]

    time_ik(name, robot, eaik, rng, latency_poses, repeats, sizes, res)

    print(f"[{name}] calibrated variant ...", flush=True)
    cal = calibrated_variant(robot, rng)
    q_cal = sample_joints(cal, accuracy_poses, rng)
    T_cal = poses_in_chunks(cal, q_cal)
    cal_res: dict[str, Any] = {"eaik_refusal": eaik_refusal(cal) if eaik is not None else None}
    sols = cal.ik(T_cal)
    cal_res["accuracy"] = screwik_accuracy(cal, T_cal)
    cal_res["unconverged"] = int(np.sum(np.asarray(sols.unconverged)))
    cal_res["recovered"] = recovered_fraction(cal, q_cal, T_cal)
    cal_lat = poses_in_chunks(cal, sample_joints(cal, latency_poses, rng))
    cal_calls: dict[str, tuple[Callable[[Any], Any], Sequence[Any]]] = {
        "screwik": (cal.ik, [np.ascontiguousarray(T) for T in cal_lat])
    }
    cal_res["latency"] = interleaved_latency(cal_calls, max(repeats // 5, 5))["screwik"]
    n_cal = sizes[0]
    T_batch = poses_in_chunks(cal, sample_joints(cal, n_cal, rng))
    cal.ik(T_batch[:2])
    cal_res["throughput"] = {n_cal: best_throughput(lambda T=T_batch: cal.ik(T), n_cal)}
    res["calibrated"] = cal_res
    return res, None if eaik is None else eaik.version


def publish(report: str, path: Path) -> None:
    """Write the report to ``path`` and print it."""
    path.write_text(report)
    print()
    print(report)
    print(f"written to {path}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (about a minute)")
    parser.add_argument(
        "--robot",
        default=None,
        help="benchmark this catalog arm only (default: one arm per family, FAMILY_ARMS)",
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output", type=Path, default=HERE / "results.md")
    args = parser.parse_args(argv)

    from screwik import catalog
    from screwik.robot import Robot

    if not hasattr(Robot, "ik"):
        print("screwik has no Robot.ik in this build: nothing to benchmark", file=sys.stderr)
        return 1

    if args.robot is None:
        arms = list(FAMILY_ARMS)
    else:
        arms = [(catalog.load(args.robot).family.value, args.robot)]
    rng = np.random.default_rng(args.seed)
    latency_poses, repeats = (50, 21) if args.quick else (200, 101)
    sizes = [10_000] if args.quick else [100_000, 1_000_000]
    if Eaik.build(catalog.load(arms[0][1])) is None:
        print('EAIK is not installed (pip install ".[bench]"): timing screwik only')

    results: dict[str, Any] = {
        "seed": args.seed,
        "quick": args.quick,
        "latency_poses": latency_poses,
        "repeats": repeats,
        "machine": machine_info(),
        "eaik": None,
        "families": {},
    }
    for family, name in arms:
        res, eaik_version = bench_family(name, args, rng, sizes)
        results["families"][family] = res
        results["eaik"] = results["eaik"] or eaik_version

    publish(render(results), args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
