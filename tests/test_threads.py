"""Concurrent calls from several Python threads: every result equal to the same call made alone.

Every compiled batch of screwik starts its own threads with the GIL released and one-pose calls
release the GIL during the kernel (:mod:`screwik._parallel`), so 4 Python threads running at
once batched ``ik`` (closed form and the refined path of a calibrated arm), ``fk``, ``jacobian``
and one-pose ``ik`` (with and without a seed) must each get what the same call gets alone,
computed before the threads start. The script runs in a subprocess, so that a crash (the fate
of the numba kernels' ``workqueue`` layer before 2391ec4: SIGABRT, "Concurrent access has been
detected") fails the test rather than the test run.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

SCRIPT = textwrap.dedent(
    """
    import threading
    import numpy as np
    from screwik import Robot, catalog

    robot = catalog.load("gsk-rb20")
    axes = robot.axes.copy()
    axes[2] = axes[2] + np.array([1e-6, 0.0, -1e-6])  # a calibrated arm: the refined path
    calibrated = Robot.from_poe(axes / np.linalg.norm(axes, axis=1)[:, None], robot.points,
                                robot.home)
    rng = np.random.default_rng(0)
    q = rng.uniform(-np.pi, np.pi, (4, 3000, 6))
    jobs = [
        lambda m: robot.ik(robot.fk(q[m])).q,
        lambda m: calibrated.ik(calibrated.fk(q[m, :600])).q,
        lambda m: robot.fk(q[m]),
        lambda m: robot.jacobian(q[m]),
        # one pose at a time: the C call lets other threads run during the kernel
        lambda m: np.stack([robot.ik(T).q for T in robot.fk(q[m, :300])]),
        lambda m: np.stack([robot.ik(T, q[m, i]).q for i, T in enumerate(robot.fk(q[m, :300]))]),
    ]
    expected = [[job(m) for job in jobs] for m in range(4)]
    failures = []

    def work(m):
        try:
            for _ in range(3):
                for job, want in zip(jobs, expected[m]):
                    got = job(m)
                    if not np.array_equal(got, want, equal_nan=True):
                        failures.append((m, "differs"))
        except Exception as exc:  # noqa: BLE001 (reported to the parent)
            failures.append((m, repr(exc)))

    threads = [threading.Thread(target=work, args=(m,)) for m in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    print("failures:", failures)
    raise SystemExit(1 if failures else 0)
    """
)


def test_concurrent_calls_from_four_threads() -> None:
    proc = subprocess.run(
        [sys.executable, "-c", SCRIPT],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert proc.returncode == 0, (proc.returncode, proc.stdout[-2000:], proc.stderr[-2000:])
    assert "failures: []" in proc.stdout


def test_thread_count_is_set_in_one_place(monkeypatch) -> None:
    """screwik.set_num_threads and SCREWIK_NUM_THREADS size every compiled batch; the results do
    not depend on the count (each pose is solved by the same kernel)."""
    import numpy as np

    import screwik
    from screwik import catalog

    robot = catalog.load("gsk-rb20")
    q = np.random.default_rng(5).uniform(-np.pi, np.pi, (2000, 6))
    T = robot.fk(q)
    default = robot.ik(T).q
    try:
        screwik.set_num_threads(1)
        assert screwik.num_threads() == 1
        np.testing.assert_array_equal(robot.ik(T).q, default)
        np.testing.assert_array_equal(robot.fk(q), T)
        screwik.set_num_threads(None)
        monkeypatch.setenv("SCREWIK_NUM_THREADS", "3")
        assert screwik.num_threads() == 3
        np.testing.assert_array_equal(robot.ik(T).q, default)
        monkeypatch.setenv("SCREWIK_NUM_THREADS", "many")
        with pytest.raises(ValueError, match="SCREWIK_NUM_THREADS"):
            robot.ik(T)
        with pytest.raises(ValueError, match="whole number"):
            screwik.set_num_threads(0)
    finally:
        screwik.set_num_threads(None)
