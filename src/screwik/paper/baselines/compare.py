"""The paper's comparison, run here: every method on one pose, accuracy (Table 2), time (Figure 8).

Liao et al. ("Experiment and verification") solve the pose of eq. (23) with NIKA-T and the three
published methods, report the "first group" solution each finds (Table 2) and the time of each
method's forward and inverse kinematics (Figure 8, MATLAB R2015a on an Intel i5-3337U). This
module does the same with screwik's NIKA-T (:meth:`screwik.Robot.ik`, screwik's C core) and the
reference implementations of :mod:`screwik.paper.baselines` (plain Python and NumPy), plus the
numerical baseline, all on the same machine in one run:

* :func:`comparison_methods` — the methods and their FK, by the paper's names;
* :func:`find_reference` — for each method, its solution nearest the reference joints, the joint
  errors and the FK error of that solution;
* :func:`time_methods` — FK and IK time per call: samples interleaved across the methods (so that
  all share the machine's state), garbage collector off, median and best of the samples;
* :func:`machine_description` — CPU model, cores, OS, Python, numpy, screwik.
"""

from __future__ import annotations

import gc
import importlib.metadata
import math
import os
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ...lie import pose_error
from .dh import DHMethod
from .dual_quaternion import DualQuaternionMethod
from .gpk import GeometricPK
from .numerical import NumericalIK

if TYPE_CHECKING:
    from ...robot import Robot
    from ...solutions import IKSolutions

__all__ = [
    "FoundSolution",
    "Method",
    "Timing",
    "comparison_methods",
    "find_reference",
    "machine_description",
    "time_methods",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Method:
    """One method of the comparison.

    Attributes
    ----------
    name : str
        The paper's name ("NIKA-T", "G-PK", "DQ", "DH") or "LM" for the numerical baseline.
    implementation : str
        What runs: screwik's compiled solver or a plain-Python reference.
    fk_name : str
        The forward kinematics of the method (POE, D-H product, dual-quaternion product).
    ik : callable
        T (4, 4) -> IKSolutions.
    fk : callable
        q (6,) -> T (4, 4).
    """

    name: str
    implementation: str
    fk_name: str
    ik: Callable[[FloatArray], IKSolutions]
    fk: Callable[[FloatArray], FloatArray]


def comparison_methods(robot: Robot, numerical_seed: FloatArray | None = None) -> list[Method]:
    """NIKA-T, the paper's three comparison methods (Table 2's order) and the numerical baseline.

    Parameters
    ----------
    robot : screwik.Robot
        An arm of the offset-wrist family.
    numerical_seed : ndarray (6,), optional
        Where the numerical baseline starts (zeros, the home pose, when None).
    """
    gpk, dq, dh = GeometricPK(robot), DualQuaternionMethod(robot), DHMethod(robot)
    lm = NumericalIK(robot)
    seed = np.zeros(6) if numerical_seed is None else np.asarray(numerical_seed, dtype=float)
    return [
        Method("NIKA-T", "screwik, C kernel", "POE", robot.ik, robot.fk),
        Method("G-PK", "plain-Python reference", "POE", gpk.solve, gpk.fk),
        Method("DQ", "plain-Python reference", "dual-quaternion product", dq.solve, dq.fk),
        Method("DH", "plain-Python reference", "D-H product", dh.solve, dh.fk),
        Method(
            "LM",
            "plain-NumPy Levenberg-Marquardt from the home pose",
            "POE",
            lambda T: lm.solve(T, seed),
            lm.fk,
        ),
    ]


@dataclass(frozen=True)
class FoundSolution:
    """A method's solution nearest the reference joints.

    Attributes
    ----------
    method : str
    q : ndarray (6,) or None
        The solution (radians), None when the method found no valid one.
    slot : int
        Its slot in the method's IKSolutions (−1 when none).
    joint_error : ndarray (6,)
        |q − q_ref| per joint, wrapped to [0, π] (radians; NaN when none).
    position_error, rotation_error : float
        FK error of q against the target (robot unit, radians).
    n_exact : int
        How many exact solutions the method returned for the pose.
    """

    method: str
    q: FloatArray | None
    slot: int
    joint_error: FloatArray
    position_error: float
    rotation_error: float
    n_exact: int


def find_reference(
    robot: Robot, methods: Sequence[Method], T: FloatArray, q_ref: FloatArray
) -> list[FoundSolution]:
    """Solve T with every method and pick, for each, the solution nearest ``q_ref``.

    The FK error is measured with the robot's POE forward kinematics for every method (one
    yardstick for all), against T.
    """
    found = []
    for method in methods:
        solutions = method.ik(T)
        q, slot = solutions.nearest(q_ref)
        n_exact = int(solutions.n_exact)
        if slot < 0:
            nan = np.full(6, math.nan)
            found.append(FoundSolution(method.name, None, -1, nan, math.nan, math.nan, n_exact))
            continue
        q = np.asarray(q, dtype=np.float64)
        joint_error = np.abs(np.mod(q - q_ref + np.pi, 2.0 * np.pi) - np.pi)
        position, rotation = pose_error(robot.fk(q), T)
        found.append(
            FoundSolution(
                method.name, q, int(slot), joint_error, float(position), float(rotation), n_exact
            )
        )
    return found


@dataclass(frozen=True)
class Timing:
    """Time per call of one method's FK and IK (microseconds)."""

    method: str
    fk_median_us: float
    fk_best_us: float
    ik_median_us: float
    ik_best_us: float
    samples: int
    calls_per_sample: dict[str, int]


#: Calls per timing sample are chosen so that a sample lasts at least this long (seconds): the
#: clock's resolution and the loop's own cost then stay below 1% of a sample.
_MIN_SAMPLE_S = 50e-6
_MAX_CALLS_PER_SAMPLE = 200


def _calls_per_sample(call: Callable[[], object]) -> int:
    call()  # warm: first-call costs (compilation, caches) are not what is timed
    start = time.perf_counter()
    call()
    once = max(time.perf_counter() - start, 1e-9)
    return int(min(_MAX_CALLS_PER_SAMPLE, max(1, math.ceil(_MIN_SAMPLE_S / once))))


def time_methods(
    methods: Sequence[Method], q: FloatArray, T: FloatArray, samples: int = 300
) -> list[Timing]:
    """FK (at ``q``) and IK (of ``T``) time per call of every method, in one interleaved run.

    Every sample times each method's FK and IK once (``calls_per_sample`` calls in a row, divided
    out); the order of the methods rotates from sample to sample so that none always runs first.
    The garbage collector is off while timing (as :mod:`timeit` does). Reported: the median and
    the best sample per call, µs.

    Raises
    ------
    ValueError
        If ``samples`` < 1.
    """
    if samples < 1:
        raise ValueError(f"samples must be >= 1, got {samples}")
    jobs: list[tuple[str, str, Callable[[], object]]] = []
    for m in methods:
        jobs.append((m.name, "fk", lambda m=m: m.fk(q)))  # type: ignore[misc]
        jobs.append((m.name, "ik", lambda m=m: m.ik(T)))  # type: ignore[misc]
    calls = [_calls_per_sample(job) for _, _, job in jobs]
    times = np.empty((len(jobs), samples))
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        for s in range(samples):
            for k in range(len(jobs)):
                j = (k + s) % len(jobs)
                job, n = jobs[j][2], calls[j]
                start = time.perf_counter()
                for _ in range(n):
                    job()
                times[j, s] = (time.perf_counter() - start) / n
    finally:
        if was_enabled:
            gc.enable()
    us = times * 1e6
    result = []
    for i, m in enumerate(methods):
        fk, ik = us[2 * i], us[2 * i + 1]
        calls_i = {"fk": calls[2 * i], "ik": calls[2 * i + 1]}
        fk_median, ik_median = float(np.median(fk)), float(np.median(ik))
        result.append(
            Timing(m.name, fk_median, float(fk.min()), ik_median, float(ik.min()), samples, calls_i)
        )
    return result


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def _version(distribution: str) -> str:
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def machine_description() -> dict[str, Any]:
    """The machine and software the timings ran on: CPU, cores, OS, Python, numpy, screwik."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 0
    return {
        "cpu": _cpu_model(),
        "cores": cores,
        "os": f"{platform.system()} {platform.release()}",
        "python": f"{platform.python_implementation()} {platform.python_version()}",
        "numpy": _version("numpy"),
        "screwik": _version("screwik"),
    }
