"""screwik, the paper's comparison methods and the external peers: IK and FK time, in one run.

Usage::

    python benchmarks/peers.py [--quick] [--robot NAME] [--seed N] [--output PATH]

The rows are the methods of ``screwik paper``'s Figure 8 (screwik's NIKA-T and the reference
implementations of ``screwik.paper.baselines``) and every external peer that is installed:

* EAIK (``eaik.IK_HP.HPRobot``; ``pip install "screwik[bench]"``),
* ssik, both as its build artifact (``ssik build`` on a URDF written from the catalog model, the
  path its documentation recommends for deployment) and live (``Manipulator.from_axes``),
* roboticstoolbox-python: its C++ Levenberg–Marquardt ``ik_LM`` and its analytic
  ``analytic_ik()`` (closed form derived with SymPy once per robot), on a ``DHRobot`` built from
  the D-H table of :class:`screwik.paper.baselines.DHModel`,
* py-opw-kinematics (OPW parameters of the arm; only where the catalog gives them).

A peer that is not installed, or whose model of the arm cannot be built, is listed with the
reason instead of numbers. Before any peer is timed its answers are checked through screwik's
forward kinematics on seeded random poses: a peer whose solutions do not reproduce their poses
(worse than 1e-6 of the reach, or 1e-6 rad) is not timed. Every number comes from the same run;
the table, headed by the machine, goes to ``benchmarks/peers.md``. Numerical solvers (screwik's
LM baseline, rtb's ``ik_LM``) start from the generating joints plus N(0, 0.1 rad) noise.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime as dt
import gc
import importlib.metadata
import importlib.util
import io
import math
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
MM_PER_M = 1000.0

#: A peer's solutions must reproduce their pose this well (relative to the reach; radians) to be
#: timed: a frame or unit mismatch between screwik's model and the peer's shows as errors of
#: order 1, round-off as 1e-12, a loose numerical tolerance as 1e-8.
CHECK_RTOL = 1e-6
#: Joint-space distance (radians) under which a returned solution is the generating joints.
FOUND_RAD = 1e-6
#: Numerical solvers start from the generating joints plus this much Gaussian noise (radians).
SEED_NOISE_RAD = 0.1
#: rtb's ik_LM stopping tolerance on E = ½ eᵀWe (its default 1e-6 leaves ~0.5 mm errors here).
LM_TOL = 1e-20


def version(distribution: str) -> str | None:
    try:
        return importlib.metadata.version(distribution)
    except importlib.metadata.PackageNotFoundError:
        return None


# ------------------------------------------------------------------------------ methods


@dataclass
class Method:
    """One row: what runs, how to call it on pose k, or why it is not there.

    ``solve(k)`` returns the joint solutions (m, 6) the method gives for pose k, in screwik's joint
    convention; ``ik(k)`` and ``fk(k)`` are the raw calls that are timed (inputs converted
    beforehand).
    """

    name: str
    what: str
    status: str = "ok"
    peer: bool = True
    solve: Callable[[int], np.ndarray] | None = None
    ik: Callable[[int], Any] | None = None
    fk: Callable[[int], Any] | None = None
    setup_s: float = 0.0
    check: dict[str, float] = field(default_factory=dict)
    timing: dict[str, tuple[float, float]] = field(default_factory=dict)


@dataclass
class Problem:
    """The robot and the poses every method is asked: T (n, 4, 4) from joints q (n, 6)."""

    robot: Any
    q: np.ndarray
    T: np.ndarray
    seeds: np.ndarray

    @property
    def n(self) -> int:
        return int(self.q.shape[0])


def hp_model(robot: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """EAIK's / ssik's H, P of the arm and the tool fix: their tool rotation at zero joints is the
    identity, so a screwik pose T is given to them as ``T @ tool_fix``."""
    axes, points, home = (
        np.asarray(a, dtype=np.float64) for a in (robot.axes, robot.points, robot.home)
    )
    P = np.empty((7, 3))
    P[0] = points[0]
    P[1:6] = points[1:] - points[:-1]
    P[6] = home[:3, 3] - points[5]
    tool_fix = np.eye(4)
    tool_fix[:3, :3] = home[:3, :3].T
    return axes.copy(), P, tool_fix


def screwik_methods(problem: Problem) -> list[Method]:
    from screwik.paper.baselines import DHMethod, DualQuaternionMethod, GeometricPK, NumericalIK

    robot, T, q, seeds = problem.robot, problem.T, problem.q, problem.seeds
    out = []

    def rows(solutions: Any) -> np.ndarray:
        return np.asarray(solutions.q)[np.asarray(solutions.exact)]

    out.append(
        Method(
            "screwik NIKA-T",
            "`robot.ik` / `robot.fk`: C kernel, all 8 branches",
            solve=lambda k: rows(robot.ik(T[k])),
            ik=lambda k: robot.ik(T[k]),
            fk=lambda k: robot.fk(q[k]),
            peer=False,
        )
    )
    for cls, what in (
        (GeometricPK, "plain Python: geometric θ1-θ3 + Paden-Kahan (ref. [22]); POE FK"),
        (DualQuaternionMethod, "plain Python: dual quaternions, Plücker lines (ref. [25])"),
        (DHMethod, "plain Python + NumPy: D-H frames, algebraic (ref. [18])"),
    ):
        m = cls(robot)
        out.append(
            Method(
                f"{m.name} (screwik.paper.baselines)",
                what,
                solve=lambda k, m=m: rows(m.solve(T[k])),
                ik=lambda k, m=m: m.solve(T[k]),
                fk=lambda k, m=m: m.fk(q[k]),
                peer=False,
            )
        )
    lm = NumericalIK(robot)
    out.append(
        Method(
            "LM (screwik.paper.baselines)",
            "plain NumPy: Levenberg-Marquardt on the POE FK, nearby seed",
            solve=lambda k: rows(lm.solve(T[k], seeds[k])),
            ik=lambda k: lm.solve(T[k], seeds[k]),
            fk=lambda k: robot.fk(q[k]),
            peer=False,
        )
    )
    return out


def eaik_method(problem: Problem) -> Method:
    name = f"EAIK {version('EAIK')}" if version("EAIK") else "EAIK"
    what = "C++ (pybind11): `HPRobot(H, P).IK(T)`, subproblem decomposition"
    try:
        from eaik.IK_HP import HPRobot
    except ImportError:
        return Method(name, what, status='not installed (`pip install "screwik[bench]"`)')
    H, P, tool_fix = hp_model(problem.robot)
    solver = HPRobot(H, P)
    T_peer = np.ascontiguousarray(problem.T @ tool_fix)
    q = problem.q

    def solve(k: int) -> np.ndarray:
        res = solver.IK(T_peer[k])
        Q = np.asarray(res.Q, dtype=np.float64).reshape(-1, 6)
        return Q[~np.asarray(res.is_LS, dtype=bool).reshape(-1)]

    return Method(
        name,
        what,
        solve=solve,
        ik=lambda k: solver.IK(T_peer[k]),
        fk=lambda k: solver.fwdKin(q[k]),
    )


def urdf_of(robot: Any) -> str:
    """A URDF of a POE robot: link frames parallel to the base at zero joints, joint i at
    ``points[i]`` turning about ``axes[i]``, a fixed ``tool`` link at the home pose."""

    def xyz(v: Sequence[float]) -> str:
        return " ".join(repr(float(x)) for x in v)

    from scipy.spatial.transform import Rotation

    points, axes, home = np.asarray(robot.points), np.asarray(robot.axes), np.asarray(robot.home)
    lines = ['<?xml version="1.0"?>', f'<robot name="{robot.name}">', '  <link name="base"/>']
    previous, parent = np.zeros(3), "base"
    for i in range(6):
        lines += [
            f'  <link name="link{i + 1}"/>',
            f'  <joint name="joint{i + 1}" type="revolute">',
            f'    <parent link="{parent}"/>',
            f'    <child link="link{i + 1}"/>',
            f'    <origin xyz="{xyz(points[i] - previous)}" rpy="0 0 0"/>',
            f'    <axis xyz="{xyz(axes[i])}"/>',
            f'    <limit lower="{-math.pi!r}" upper="{math.pi!r}" effort="1" velocity="1"/>',
            "  </joint>",
        ]
        previous, parent = points[i], f"link{i + 1}"
    rpy = Rotation.from_matrix(home[:3, :3]).as_euler("xyz")
    lines += [
        '  <link name="tool"/>',
        '  <joint name="tool_joint" type="fixed">',
        f'    <parent link="{parent}"/>',
        '    <child link="tool"/>',
        f'    <origin xyz="{xyz(home[:3, 3] - previous)}" rpy="{xyz(rpy)}"/>',
        "  </joint>",
        "</robot>",
    ]
    return "\n".join(lines) + "\n"


def ssik_methods(problem: Problem, workdir: Path) -> list[Method]:
    v = version("ssik")
    artifact_name = f"ssik {v} (built artifact)" if v else "ssik (built artifact)"
    live_name = f"ssik {v} (live)" if v else "ssik (live)"
    what_artifact = "`ssik build` on a URDF of the model: generated Python module, `solve(T)`"
    what_live = "`Manipulator.from_axes(H, P).solve(T)`: ssik's dispatcher per call"
    try:
        import ssik
    except ImportError:
        reason = "not installed (`pip install ssik`)"
        return [Method(artifact_name, what_artifact, reason), Method(live_name, what_live, reason)]
    robot, q = problem.robot, problem.q
    H, P, tool_fix = hp_model(robot)
    T_peer = np.ascontiguousarray(problem.T @ tool_fix)

    def rows(solutions: Sequence[Any]) -> np.ndarray:
        return np.array([np.asarray(s.q, dtype=np.float64) for s in solutions]).reshape(-1, 6)

    live = ssik.Manipulator.from_axes(H, P)
    methods = [
        Method(
            live_name,
            what_live,
            solve=lambda k: rows(live.solve(T_peer[k])),
            ik=lambda k: live.solve(T_peer[k]),
            fk=lambda k: live.fk(q[k]),
        )
    ]
    # The artifact: URDF -> `ssik build` -> import the generated module. Its tool frame is the
    # URDF's `tool` link, i.e. screwik's own tool frame (no tool fix).
    urdf = workdir / f"{robot.name}.urdf"
    urdf.write_text(urdf_of(robot))
    module_name = f"{robot.name.replace('-', '_')}_ik"
    out_file = workdir / f"{module_name}.py"
    start = time.perf_counter()
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "ssik.cli",
            "build",
            str(urdf),
            "--base",
            "base",
            "--ee",
            "tool",
            "--out",
            str(out_file),
            "--module-name",
            module_name,
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    build_s = time.perf_counter() - start
    if proc.returncode != 0 or not out_file.exists():
        last = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["no output"]
        methods.insert(0, Method(artifact_name, what_artifact, f"`ssik build` failed: {last[0]}"))
        return methods
    spec = importlib.util.spec_from_file_location(module_name, out_file)
    assert spec is not None and spec.loader is not None
    artifact = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(artifact)
    T = problem.T
    methods.insert(
        0,
        Method(
            artifact_name,
            what_artifact + f" (build {build_s:.1f} s, once)",
            solve=lambda k: rows(artifact.solve(T[k])),
            ik=lambda k: artifact.solve(T[k]),
            fk=lambda k: artifact.fk(q[k]),
            setup_s=build_s,
        ),
    )
    return methods


def rtb_methods(problem: Problem) -> list[Method]:
    v = version("roboticstoolbox-python")
    lm_name = f"rtb {v} `ik_LM`" if v else "rtb `ik_LM`"
    an_name = f"rtb {v} `analytic_ik`" if v else "rtb `analytic_ik`"
    what_lm = (
        "roboticstoolbox-python: C++ Levenberg-Marquardt on a `DHRobot` (flange pose, "
        "`tol=1e-20`), nearby seed"
    )
    what_an = "roboticstoolbox-python: closed form derived by SymPy"
    try:
        import roboticstoolbox as rtb
        from spatialmath import SE3
    except ImportError:
        reason = "not installed (`pip install roboticstoolbox-python`)"
        return [Method(lm_name, what_lm, reason), Method(an_name, what_an, reason)]
    from screwik.paper.baselines import DHModel

    robot, T, q, seeds = problem.robot, problem.T, problem.q, problem.seeds
    model = DHModel.from_robot(robot)
    links = [
        rtb.RevoluteDH(
            d=model.d[i],
            a=model.a[i],
            alpha=model.alpha[i],
            offset=model.theta_offset[i],
            flip=bool(model.joint_sign[i] < 0),
        )
        for i in range(6)
    ]
    bot = rtb.DHRobot(
        links,
        name=robot.name,
        base=SE3(model.T_base_frame0, check=False),
        tool=SE3(model.T_frame6_tool, check=False),
    )

    # ik_LM does not apply the robot's base and tool here (its answers then miss the pose by
    # exactly the tool offset: checked), so it solves a bare DHRobot for the flange pose
    # T_frame0_frame6 = F0⁻¹ T tool⁻¹. Its default tol = 1e-6 bounds E = ½ eᵀWe, which leaves
    # errors of ~0.5 mm on this arm: tol = 1e-20 lets it converge to round-off (5 iterations).
    bare = rtb.DHRobot(links, name=robot.name)
    T_flange = np.linalg.inv(model.T_base_frame0) @ T @ np.linalg.inv(model.T_frame6_tool)

    def lm_solve(k: int) -> np.ndarray:
        sol = bare.ik_LM(T_flange[k], q0=seeds[k], tol=LM_TOL)
        return np.asarray(sol.q, dtype=np.float64).reshape(-1, 6)[: 1 if sol.success else 0]

    methods = [
        Method(
            lm_name,
            what_lm,
            solve=lm_solve,
            ik=lambda k: bare.ik_LM(T_flange[k], q0=seeds[k], tol=LM_TOL),
            fk=lambda k: bot.fkine(q[k]),
        )
    ]
    start = time.perf_counter()
    try:
        with warnings_silenced():
            analytic = bot.analytic_ik()
    except (ImportError, ValueError, NotImplementedError) as exc:
        methods.append(Method(an_name, what_an, f"not available: {exc}"))
        return methods
    derive_s = time.perf_counter() - start

    def an_solve(k: int) -> np.ndarray:
        sol = analytic.solve(T[k])
        qs = np.asarray(sol.q, dtype=np.float64).reshape(-1, 6)
        ok = np.asarray(getattr(sol, "success", True), dtype=bool).reshape(-1)
        return qs[ok] if ok.shape[0] == qs.shape[0] else qs

    methods.append(
        Method(
            an_name,
            what_an + f" ({derive_s:.1f} s, once per robot); `solve(T)`",
            solve=an_solve,
            ik=lambda k: analytic.solve(T[k]),
            fk=lambda k: bot.fkine(q[k]),
            setup_s=derive_s,
        )
    )
    return methods


@contextlib.contextmanager
def warnings_silenced() -> Any:
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        yield


def opw_method(problem: Problem, robot_name: str) -> Method:
    v = version("py-opw-kinematics")
    name = f"py-opw-kinematics {v}" if v else "py-opw-kinematics"
    what = "Rust (rs-opw-kinematics): OPW closed form, `Robot.inverse(RigidTransform)`"
    try:
        import py_opw_kinematics as opw
        from scipy.spatial.transform import RigidTransform
    except ImportError:
        return Method(name, what, "not installed (`pip install py-opw-kinematics`)")
    params = OPW_PARAMETERS.get(robot_name)
    if params is None:
        return Method(name, what, f"no OPW parameters for {robot_name} here")
    from screwik.catalog._opw import robot_from_opw

    geometry, offsets = params
    as_opw = robot_from_opw(**geometry, offsets=offsets)
    robot = problem.robot
    tool_fix = _tool_fix(robot, as_opw)
    if not np.allclose(as_opw.fk(problem.q[:5]), robot.fk(problem.q[:5]) @ tool_fix):
        return Method(name, what, "the OPW parameters here do not give the catalog model")
    model = opw.KinematicModel(**geometry, offsets=offsets, flip_axes=(False,) * 6)
    solver = opw.Robot(model, degrees=False)
    poses = [RigidTransform.from_matrix(T @ tool_fix) for T in problem.T]
    q = problem.q

    def solve(k: int) -> np.ndarray:
        return np.array(solver.inverse(poses[k]), dtype=np.float64).reshape(-1, 6)

    return Method(
        name,
        what,
        solve=solve,
        ik=lambda k: solver.inverse(poses[k]),
        fk=lambda k: solver.forward(tuple(q[k])),
    )


def _tool_fix(robot: Any, as_opw: Any) -> np.ndarray:
    """The OPW flange frame in screwik's tool frame: T_opw = T @ fix (same arm, other tool)."""
    fix: np.ndarray = np.linalg.inv(np.asarray(robot.home)) @ np.asarray(as_opw.home)
    return fix


#: OPW parameters (metres) and joint offsets (radians) of the catalog arms that have them: the
#: GSK-RB20 read from its Figure 1 (a1 = d1, a2 = -a3, c1 = a1, c2 = a2, c3 = d2, c4 = d3 of the
#: paper; θ3 = 0 has the forearm horizontal, OPW's zero has it upright: offset -π/2), the ABB from
#: the catalog. Checked against the catalog's FK before use (``opw_method``).
OPW_PARAMETERS: dict[str, tuple[dict[str, float], tuple[float, ...]]] = {
    "gsk-rb20": (
        {"a1": 0.190, "a2": -0.192, "b": 0.0, "c1": 0.585, "c2": 0.650, "c3": 0.730, "c4": 0.132},
        (0.0, 0.0, -math.pi / 2, 0.0, 0.0, 0.0),
    ),
    "abb-irb2400": (
        {"a1": 0.100, "a2": -0.135, "b": 0.0, "c1": 0.615, "c2": 0.705, "c3": 0.755, "c4": 0.085},
        (0.0, 0.0, -math.pi / 2, 0.0, 0.0, 0.0),
    ),
}


# ------------------------------------------------------------------------------ check and time


def check(method: Method, problem: Problem) -> None:
    """Every solution of every pose through screwik's FK; sets ``method.check`` and ``status``."""
    from screwik.lie import pose_error

    assert method.solve is not None
    robot = problem.robot
    worst_pos = worst_rot = 0.0
    found = counts = 0
    for k in range(problem.n):
        Q = method.solve(k)
        counts += Q.shape[0]
        if Q.shape[0] == 0:
            continue
        pos, rot = pose_error(robot.fk(Q), problem.T[k])
        worst_pos = max(worst_pos, float(np.max(pos)))
        worst_rot = max(worst_rot, float(np.max(rot)))
        gap = np.abs(np.mod(Q - problem.q[k] + np.pi, 2 * np.pi) - np.pi).max(axis=-1)
        found += bool(gap.min() < FOUND_RAD)
    method.check = {
        "position_mm": worst_pos * MM_PER_M,
        "rotation_rad": worst_rot,
        "solutions_per_pose": counts / problem.n,
        "found": found / problem.n,
    }
    if worst_pos > CHECK_RTOL * robot.length_scale or worst_rot > CHECK_RTOL:
        method.status = (
            f"check failed: worst FK error {worst_pos * MM_PER_M:.2g} mm / {worst_rot:.2g} rad"
        )


def time_all(methods: Sequence[Method], n_poses: int, samples: int) -> None:
    """Interleaved timing of every method's IK and FK, pose k = sample mod n_poses.

    Each sample makes ``calls`` calls in a row on successive poses (``calls`` chosen so that a
    sample lasts ≥ 50 µs), divided out; the order of the methods rotates between samples. The
    garbage collector is off. Stored: (median, best) µs per call.
    """
    jobs = [(m, kind, getattr(m, kind)) for m in methods for kind in ("ik", "fk")]
    jobs = [(m, kind, fn) for m, kind, fn in jobs if fn is not None]
    calls = []
    for _, _, fn in jobs:
        fn(0)
        start = time.perf_counter()
        fn(1 % n_poses)
        once = max(time.perf_counter() - start, 1e-9)
        calls.append(int(min(200, max(1, math.ceil(50e-6 / once)))))
    times = np.empty((len(jobs), samples))
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        for s in range(samples):
            for i in range(len(jobs)):
                j = (i + s) % len(jobs)
                fn, n = jobs[j][2], calls[j]
                start = time.perf_counter()
                for c in range(n):
                    fn((s * n + c) % n_poses)
                times[j, s] = (time.perf_counter() - start) / n
    finally:
        if was_enabled:
            gc.enable()
    for (m, kind, _), row in zip(jobs, times * 1e6, strict=True):
        m.timing[kind] = (float(np.median(row)), float(row.min()))


# ------------------------------------------------------------------------------ report


def machine_lines(peers: Sequence[str]) -> list[str]:
    from screwik.paper.baselines.compare import machine_description

    info = machine_description()
    info["peers"] = ", ".join(peers) or "none installed"
    info["date (UTC)"] = dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M")
    try:
        rev = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=HERE,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        info["git"] = rev
    except (OSError, subprocess.CalledProcessError):
        pass
    return ["| machine | |", "|---|---|", *(f"| {k} | {v} |" for k, v in info.items())]


def render(methods: Sequence[Method], args: argparse.Namespace, n_check: int, n_time: int) -> str:
    installed = [m.name for m in methods if m.peer and m.status == "ok"]
    lines = [
        "# screwik and its peers: IK and FK time per call, one run",
        "",
        f"Robot `{args.robot}`. Written by `python benchmarks/peers.py"
        f"{' --quick' if args.quick else ''}` (seed {args.seed}): every number below is from "
        "this one run, all methods interleaved.",
        "",
        *machine_lines(installed),
        "",
        f"Check: {n_check} poses from seeded random joints, every returned solution through "
        "screwik's FK (worst position / rotation error), the share of poses whose generating "
        f"joints are among the solutions (within {FOUND_RAD:g} rad), solutions per pose. "
        f"Time: {n_time} of those poses in turn, {args.samples} interleaved samples, µs per call, "
        "median (best); ratio = median / NIKA-T's median.",
        "",
        "| method | what runs | check: FK error mm / rad | found | solutions / pose "
        "| IK µs | IK ratio | FK µs |",
        "|---|---|---|---|---|---|---|---|",
    ]
    base = next(m.timing["ik"][0] for m in methods if m.name == "screwik NIKA-T")
    for m in methods:
        if m.status != "ok":
            lines.append(f"| {m.name} | {m.what} | {m.status} | | | | | |")
            continue
        c = m.check
        ik = m.timing.get("ik")
        fk = m.timing.get("fk")
        lines.append(
            f"| {m.name} | {m.what} | {c['position_mm']:.1e} / {c['rotation_rad']:.1e} "
            f"| {100 * c['found']:.0f}% | {c['solutions_per_pose']:.2f} "
            f"| {ik[0]:.1f} ({ik[1]:.1f}) | {ik[0] / base:.2f} "
            f"| {'—' if fk is None else f'{fk[0]:.1f} ({fk[1]:.1f})'} |"
        )
    lines += [
        "",
        "Notes. NIKA-T, EAIK, ssik's artifact and py-opw-kinematics return all the solutions of "
        "a pose (up to 8), the numerical solvers one, from a seed near the generating joints "
        f'(N(0, {SEED_NOISE_RAD} rad) noise), so "found" is their rate of converging back to '
        "it. Times include each library's own Python-side conversion and result objects (the "
        "inputs are converted to each peer's frame and type before timing: EAIK and ssik-live "
        "take the pose with the tool rotation of their zero pose, py-opw-kinematics a scipy "
        "`RigidTransform` of its flange frame). One-time costs (ssik build, rtb's SymPy "
        "derivation) are outside the timed calls and stated in the table. The "
        "machine is shared: ratios from one run are what to compare.",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--robot", default="gsk-rb20", help="catalog arm (offset-wrist family)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--quick", action="store_true", help="fewer poses and samples")
    parser.add_argument("--samples", type=int, default=None, help="timing samples (default 300)")
    parser.add_argument("--output", type=Path, default=HERE / "peers.md")
    args = parser.parse_args(argv)
    if args.samples is None:
        args.samples = 60 if args.quick else 300
    n_check, n_time = (50, 10) if args.quick else (500, 20)

    from screwik import catalog

    robot = catalog.load(args.robot)
    rng = np.random.default_rng(args.seed)
    q = rng.uniform(-np.pi, np.pi, size=(n_check, 6))
    problem = Problem(robot, q, robot.fk(q), q + rng.normal(0.0, SEED_NOISE_RAD, q.shape))

    methods: list[Method] = []
    with tempfile.TemporaryDirectory(prefix="screwik-peers-") as tmp:
        builders: list[Callable[[], list[Method]]] = [
            lambda: screwik_methods(problem),
            lambda: [eaik_method(problem)],
            lambda: ssik_methods(problem, Path(tmp)),
            lambda: rtb_methods(problem),
            lambda: [opw_method(problem, args.robot)],
        ]
        for build in builders:
            try:
                with contextlib.redirect_stdout(io.StringIO()):
                    methods.extend(build())
            except Exception as exc:  # a peer that breaks is reported, not fatal
                traceback.print_exc()
                methods.append(Method(f"(builder {len(methods)})", "", f"failed: {exc}"))
        for m in methods:
            if m.status == "ok":
                print(f"checking {m.name} ...", file=sys.stderr)
                try:
                    check(m, problem)
                except Exception as exc:  # a peer that breaks on a pose is reported, not fatal
                    m.status = f"check failed: {type(exc).__name__}: {exc}"
        timed = [m for m in methods if m.status == "ok"]
        print(f"timing {len(timed)} methods ...", file=sys.stderr)
        time_all(timed, n_time, args.samples)
    report = render(methods, args, n_check, n_time)
    print(report)
    args.output.write_text(report)
    print(f"written to {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
