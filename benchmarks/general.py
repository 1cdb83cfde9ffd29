"""Benchmark of the general 6R solver, with the peers installable from PyPI, in one run.

    python benchmarks/general.py [--poses N] [--timed M] [--counts K] [--peers P]

writes benchmarks/general.md. For the FANUC CRX-10iA/L, the Yaskawa HC10 and seeded random
general arms, with joints uniform in (−π, π] and at multiples of π/4 (π included):

- recall of the generating joints (a returned exact solution within 1e-6 rad of them, every
  joint); for the π/4 joints also by kind of the generating configuration, classified
  independently (tests/reference_general.py: numpy SVD and a constrained Gauss–Newton solve):
  regular, singular (isolated, the Jacobian rank-deficient: joints determined only to about √ε,
  so also within 1e-3) and self-motion (a curve of solutions: any point of it is one);
- solutions per pose; the count equal to the independent eigen route's (numpy LAPACK, the union
  over the solver's arrangements) on the first K uniform poses;
- the largest FK error of a returned exact solution (position / reach, rotation angle);
- µs per pose: one pose per call (best and median over M poses) and the batch on all cores;
- peers on the CRX-10iA/L and HC10, when installed: ssik's prebuilt modules (``ssik``, pure
  Python) and ikdh (``ikdh``, C++ Husty–Pfurner), each on its own model and frames, on the first
  P poses: recall, distinct solutions (angles wrapped, aliases 2π apart counted once), time.

The CPU is named in the output; the machine may be shared, so compare ratios within one run.
"""

from __future__ import annotations

import argparse
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from reference_general import configuration_kind, eigen_count, random_robot
from screwik import catalog
from screwik.robot import Robot
from screwik.solvers.general import GeneralSolver

KINDS = ("uniform", "k·π/4")


def _cpu() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or "unknown"


def _joints(kind: str, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    if kind == "uniform":
        return rng.uniform(-np.pi, np.pi, size=(n, 6))
    return rng.integers(-4, 5, size=(n, 6)) * (np.pi / 4)


def _wrapped(d: np.ndarray) -> np.ndarray:
    return np.abs(np.angle(np.exp(1j * d)))


def _nearest(q: np.ndarray, exact: np.ndarray, joints: np.ndarray) -> np.ndarray:
    d = _wrapped(q - joints[:, None, :]).max(axis=-1)
    return np.where(exact, d, np.inf).min(axis=-1)


def _fk_error(robot: Robot, T: np.ndarray, q: np.ndarray, exact: np.ndarray) -> float:
    F = robot.fk(np.where(exact[..., None], q, 0.0))
    pos = np.linalg.norm(F[..., :3, 3] - T[:, None, :3, 3], axis=-1) / robot.length_scale
    frob = np.linalg.norm(F[..., :3, :3] - T[:, None, :3, :3], axis=(-2, -1))
    rot = 2.0 * np.arcsin(np.minimum(frob / (2.0 * np.sqrt(2.0)), 1.0))
    return float(np.max(np.where(exact, np.maximum(pos, rot), 0.0), initial=0.0))


def _time_one(call, poses: np.ndarray) -> tuple[float, float]:
    times = []
    for T in poses:
        t = time.perf_counter()
        call(T)
        times.append(time.perf_counter() - t)
    return 1e6 * min(times), 1e6 * float(np.median(times))


def _distinct(solutions: list[np.ndarray]) -> list[np.ndarray]:
    out: list[np.ndarray] = []
    for x in solutions:
        if all(_wrapped(x - y).max() > 1e-6 for y in out):
            out.append(np.angle(np.exp(1j * x)))
    return out


def _ssik(name: str):
    try:
        if name == "fanuc-crx-10ia-l":
            from ssik.prebuilt.fanuc import crx10ial_ik as module
        elif name == "yaskawa-hc10":
            from ssik.prebuilt.yaskawa import hc10_ik as module
        else:
            return None
    except ImportError:
        return None
    return module


def _ikdh(name: str):
    try:
        import ikdh
    except ImportError:
        return None
    files = {
        "fanuc-crx-10ia-l": "fanuc_crx_10ia_l.yaml",
        "yaskawa-hc10": "yaskawa_motoman_hc10.yaml",
    }
    if name not in files:
        return None
    model = ikdh.load_robot(files[name])
    return ikdh, model, ikdh.Solver(model.dh, model.limits)


def _peer_ssik(robot: Robot, module, joints: np.ndarray, T: np.ndarray, timed: int) -> dict:
    """ssik on screwik's poses: its CRX-10iA/L ends at tool0 as ours; its HC10 at link_6_t."""
    tool = np.linalg.inv(robot.home) @ module.T_HOME if robot.name == "yaskawa-hc10" else np.eye(4)
    T_peer = T @ tool
    found, hits, worst = [], [], 0.0
    t = time.perf_counter()
    results = [module.solve(Tp) for Tp in T_peer]
    per = 1e6 * (time.perf_counter() - t) / len(T_peer)
    for i, res in enumerate(results):
        sols = _distinct([np.asarray(s.q, dtype=float) for s in res])
        found.append(len(sols))
        hits.append(any(_wrapped(s - joints[i]).max() < 1e-6 for s in sols))
        for s in sols:
            worst = max(worst, float(np.abs(robot.fk(s) @ tool - T_peer[i]).max()))
    best, median = _time_one(module.solve, T_peer[:timed])
    return {"best": best, "median": median, "batch": per, "recall": float(np.mean(hits)),
            "per_pose": float(np.mean(found)), "fk": worst / robot.length_scale}  # fmt: skip


def _ikdh_worker(name: str, joints: list, conn) -> None:
    """Child process: solve the poses of ``joints`` (degrees) with ikdh, send each result."""
    ikdh, model, solver = _ikdh(name)
    for q in joints:
        T = ikdh.forward_kin(model.dh, np.asarray(q))
        t = time.perf_counter()
        res = solver.solve(T)
        dt = time.perf_counter() - t
        conn.send((dt, [list(map(float, r)) for r in res]))
    conn.close()


def _ikdh_solve_all(name: str, joints: np.ndarray) -> tuple[list, int]:
    """ikdh's results for every row of ``joints`` (degrees), run in child processes: ikdh 1.2.0
    aborts the whole process on some symmetric poses ("Only polynomial with Real coefficients
    allowed"). A pose that kills the child is recorded as a crash (no solutions) and the rest
    resumes in a new child. Returns ([(seconds, solutions) or None per pose], crashes)."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    out: list = []
    crashes = 0
    while len(out) < len(joints):
        parent, child = ctx.Pipe(duplex=False)
        rest = [list(map(float, q)) for q in joints[len(out) :]]
        proc = ctx.Process(target=_ikdh_worker, args=(name, rest, child))
        proc.start()
        child.close()
        while True:
            try:
                out.append(parent.recv())
            except EOFError:
                break
        proc.join()
        if len(out) < len(joints):  # the child died on pose len(out)
            out.append(None)
            crashes += 1
    return out, crashes


def _peer_ikdh(name: str, kind: str, n: int, timed: int, seed: int) -> dict:
    """ikdh on its own D-H model and frames: joints drawn within its limits (degrees), poses by
    its own forward_kin, solutions compared with the generating joints."""
    ikdh, model, _ = _ikdh(name)
    lim = np.array([model.limits.lo, model.limits.hi], dtype=float).T
    rng = np.random.default_rng(seed)
    if kind == "uniform":
        lo, hi = np.maximum(lim[:, 0], -180.0), np.minimum(lim[:, 1], 180.0)
        joints = rng.uniform(lo, hi, size=(n, 6))
    else:
        joints = rng.integers(-4, 5, size=(n, 6)) * 45.0
        joints = joints[np.all((joints >= lim[:, 0]) & (joints <= lim[:, 1]), axis=1)]
    results, crashes = _ikdh_solve_all(name, joints)
    hits, counts, times, worst = [], [], [], 0.0
    for q, res in zip(joints, results, strict=True):
        if res is None:
            hits.append(False)
            counts.append(0)
            continue
        dt, found = res
        times.append(dt)
        sols = _distinct([np.radians(np.asarray(s, dtype=float)) for s in found])
        counts.append(len(sols))
        hits.append(any(_wrapped(s - np.radians(q)).max() < 1e-6 for s in sols))
        T = ikdh.forward_kin(model.dh, q)
        for s in sols:
            worst = max(worst, float(np.abs(ikdh.forward_kin(model.dh, np.degrees(s)) - T).max()))
    timed_us = 1e6 * np.array(times[:timed])
    return {"best": float(timed_us.min()), "median": float(np.median(timed_us)),
            "batch": 1e6 * float(np.mean(times)), "recall": float(np.mean(hits)),
            "per_pose": float(np.mean(counts)), "fk": worst, "crashes": crashes,
            "n": len(joints)}  # fmt: skip


def _peer_row(robot: Robot, kind: str, label: str, r: dict) -> tuple:
    return (robot.name, kind, label, r["best"], r["median"], r["batch"], r["recall"],
            r["per_pose"], "—", r["fk"])  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--poses", type=int, default=5000)
    parser.add_argument("--timed", type=int, default=300)
    parser.add_argument("--counts", type=int, default=300)
    parser.add_argument("--peers", type=int, default=1000)
    args = parser.parse_args()
    arms = [catalog.load("fanuc-crx-10ia-l"), catalog.load("yaskawa-hc10")]
    arms += [random_robot(seed) for seed in range(3)]
    rows, classes, notes = [], [], []
    for robot in arms:
        t = time.perf_counter()
        solver = GeneralSolver(robot)
        notes.append(
            f"{robot.name}: arrangements {solver.arrangements} (chosen in "
            f"{time.perf_counter() - t:.2f} s)"
        )
        for k, kind in enumerate(KINDS):
            joints = _joints(kind, args.poses, 2026 + k)
            T = np.ascontiguousarray(robot.fk(joints))
            solver.solve(T[:2])
            solver.solve(T[0])
            t = time.perf_counter()
            sols = solver.solve(T)
            batch = 1e6 * (time.perf_counter() - t) / args.poses
            best, median = _time_one(solver.solve, T[: args.timed])
            nearest = _nearest(sols.q, sols.exact, joints)
            same = "—"
            if kind == "uniform":
                n = min(args.counts, args.poses)
                equal = [
                    sols.n_exact[i] == eigen_count(robot, T[i], solver.arrangements)
                    for i in range(n)
                ]
                same = f"{np.mean(equal):.4f} ({n})"
            rows.append(
                (robot.name, kind, "screwik GeneralSolver", best, median, batch,
                 float(np.mean(nearest < 1e-6)), float(sols.n_exact.mean()), same,
                 _fk_error(robot, T, sols.q, sols.exact))
            )  # fmt: skip
            if kind != "uniform":
                kinds = np.array([configuration_kind(robot, q) for q in joints])
                for name in ("regular", "singular", "self-motion"):
                    m = kinds == name
                    if m.any():
                        classes.append(
                            (robot.name, name, int(m.sum()), float(np.mean(nearest[m] < 1e-6)),
                             float(np.mean(nearest[m] < 1e-3)),
                             float(np.mean(sols.n_exact[m] >= 1)))
                        )  # fmt: skip
            n_peer = min(args.peers, args.poses)
            module = _ssik(robot.name or "")
            if module is not None:
                r = _peer_ssik(robot, module, joints[:n_peer], T[:n_peer], min(args.timed, 100))
                rows.append(_peer_row(robot, kind, "ssik 8.2.0 (prebuilt, Python)", r))
            if _ikdh(robot.name or "") is not None:
                r = _peer_ikdh(robot.name or "", kind, n_peer, min(args.timed, 100), 2026 + k)
                rows.append(_peer_row(robot, kind, "ikdh 1.2.0 (own D-H model)", r))
                if r["crashes"]:
                    notes.append(
                        f"ikdh aborted the process on {r['crashes']} of {r['n']} {robot.name} "
                        f"{kind} poses ('Only polynomial with Real coefficients allowed'): "
                        "counted as no solution"
                    )
            print(rows[-1], flush=True)
    lines = [
        "# General 6R solver: benchmark",
        "",
        f"CPU: {_cpu()}; {args.poses} poses per arm and kind (peers: {args.peers}), one-pose "
        f"timings over {args.timed} (peers: 100). Command: `python benchmarks/general.py`.",
        "",
        "| arm | joints | solver | one pose µs best | median | batch µs/pose | recall | "
        "solutions/pose | count = eigen route | max FK error |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.0f} | {r[4]:.0f} | {r[5]:.0f} | "
            f"{r[6]:.4f} | {r[7]:.2f} | {r[8]} | {r[9]:.1e} |"
        )
    lines += [
        "",
        "Joints at multiples of π/4, by kind of the generating configuration:",
        "",
        "| arm | kind | poses | recall (1e-6) | within 1e-3 | ≥ 1 exact solution |",
        "|---|---|---|---|---|---|",
    ]
    for c in classes:
        lines.append(f"| {c[0]} | {c[1]} | {c[2]} | {c[3]:.4f} | {c[4]:.4f} | {c[5]:.4f} |")
    lines += ["", "Notes:", ""] + [f"- {n}" for n in notes]
    lines += [
        "- batch: all poses in one call, on all cores (the C core's batch driver, one kernel call "
        "per pose); one pose: `solver.solve(T)` per call, Python overhead included. ssik: a loop "
        "of one-pose calls; ikdh: the mean of its one-pose calls (run in child processes).",
        "- ssik and ikdh count distinct solutions with angles wrapped to (-π, π]: both return "
        "aliases 2π apart where joint limits exceed ±π (ssik 8.2.0 then reports ~13 per CRX "
        "pose). ikdh solves its own D-H model (joints drawn within its limits, poses from its "
        "forward_kin); its FK error is in metres of its own model.",
    ]
    text = "\n".join(lines) + "\n"
    Path(__file__).with_name("general.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
