"""screwik works installed read-only, for a user with no writable home or cache directory.

The issue's requirement (screwik issue 17): with the installed package read-only and no writable
home or cache directory, ``import screwik`` and a solve give no error and no warning a user must
act on. Checked here as such a user would meet it: the package this test run imports is copied
(without any ``__pycache__``, so without Python's or numba's caches) to a temporary directory made
read-only, and a subprocess running as uid/gid 65534 (``nobody``), with ``HOME=/nonexistent``,
no ``XDG_CACHE_HOME`` and no ``NUMBA_CACHE_DIR``, imports screwik from that copy and solves one
pose (and a batch of the same pose) of catalog arms of every solver. Each must exit 0 with
nothing on stderr, import the read-only copy, find the generating joints among its exact
solutions, and every exact solution must reproduce the pose by FK (``FK_CHECK_RTOL``).

What it needs: Linux, root (to drop privileges with ``setpriv --reuid=65534 --regid=65534
--clear-groups``) and ``setpriv`` (util-linux); it is skipped, saying which is missing, only
when one of those is. CI runs as root on Linux, so it runs there. The interpreter and its
site-packages must be readable by uid 65534 (the fixture fails, saying so, when they are not).

Before the C core: every kernel compiled by numba with ``cache=True`` needs a writable cache
directory when its module is imported (numba raises ``RuntimeError: cannot cache function ...:
no locator available for file ...``), and ``import screwik`` itself imports such kernels
(``screwik/_vec3.py``), so every case here fails until no numba kernel is imported on the way
(or numba is given a writable cache directory).
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

import screwik

NOBODY = 65534

#: One catalog arm per solver: offset wrist, UR type, spherical wrist read backwards, general.
ARMS = ("gsk-rb20", "ur5", "franka-panda-j5-locked", "fanuc-crx-10ia-l", "yaskawa-hc10")

#: The joints of the solved pose, degrees.
JOINTS_DEG = (10.0, 20.0, 30.0, 40.0, 50.0, 60.0)

#: Generous for a first call that compiles nothing (the C core), and for a numba compile too.
TIMEOUT_S = 900.0


def _missing() -> str | None:
    if not sys.platform.startswith("linux"):
        return "needs Linux (setpriv, uid 65534)"
    if os.geteuid() != 0:
        return "needs root, to drop privileges to uid 65534 with setpriv"
    if shutil.which("setpriv") is None:
        return "needs setpriv (util-linux) to run a process as uid 65534"
    return None


pytestmark = pytest.mark.skipif(_missing() is not None, reason=_missing() or "")

#: The child: imports screwik (from PYTHONPATH, the read-only copy), solves, checks by FK.
SOLVE = r"""
import json, os, sys
import numpy as np
import screwik
from screwik.lie import pose_error
from screwik.tolerances import FK_CHECK_RTOL
out = {
    "file": screwik.__file__,
    "package_writable": os.access(os.path.dirname(screwik.__file__), os.W_OK),
    "home": os.path.expanduser("~"),
    "home_creatable": os.access(os.path.dirname(os.path.expanduser("~")) or "/", os.W_OK),
    "arms": {},
}
q0 = np.radians(json.loads(sys.argv[1]))
for name in sys.argv[2:]:
    robot = screwik.catalog.load(name)
    T = robot.fk(q0)
    one = robot.ik(T)
    batch = robot.ik(np.stack([T, T, T]))
    arm = {}
    for label, s, TT in (("one", one, T), ("batch", batch, np.stack([T, T, T]))):
        q, exact = s.q, s.exact
        target = np.broadcast_to(TT[..., None, :, :], q.shape[:-1] + (4, 4))
        dp, dr = pose_error(robot.fk(q[exact]), target[exact])
        wrapped = np.abs((q - q0 + np.pi) % (2 * np.pi) - np.pi).max(axis=-1)
        found = np.where(exact, wrapped, np.inf).min(axis=-1)
        arm[label] = {
            "position": float(dp.max(initial=0.0) / robot.length_scale),
            "rotation": float(dr.max(initial=0.0)),
            "joints_found": np.atleast_1d(found).tolist(),
            "n_exact": np.atleast_1d(exact.sum(axis=-1)).tolist(),
        }
    arm["batch_equals_one"] = bool(
        all(np.array_equal(batch.q[i], one.q, equal_nan=True) for i in range(3))
    )
    out["arms"][name] = arm
out["fk_rtol"] = FK_CHECK_RTOL
print(json.dumps(out))
"""


def _make_read_only(root: Path) -> None:
    """Every file 0444 and every directory 0555 under ``root`` (``root`` included)."""
    for dirpath, dirnames, filenames in os.walk(root):
        for f in filenames:
            os.chmod(os.path.join(dirpath, f), stat.S_IRUSR | stat.S_IRGRP | stat.S_IROTH)
        for d in dirnames:
            os.chmod(os.path.join(dirpath, d), 0o555)
    os.chmod(root, 0o555)


@pytest.fixture(scope="module")
def read_only_copy() -> Iterator[Path]:
    """A read-only copy of the installed package: ``<tmp>/site/screwik``; yields ``<tmp>/site``."""
    package = Path(screwik.__file__).resolve().parent
    tmp = Path(tempfile.mkdtemp(prefix="screwik-readonly-"))
    site = tmp / "site"
    shutil.copytree(
        package,
        site / "screwik",
        ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc"),
    )
    _make_read_only(site)
    os.chmod(tmp, 0o555)  # mkdtemp's 0700 would keep uid 65534 out
    try:
        yield site
    finally:
        os.chmod(tmp, 0o755)
        for dirpath, dirnames, _ in os.walk(tmp):
            for d in dirnames:
                os.chmod(os.path.join(dirpath, d), 0o755)
        shutil.rmtree(tmp)


def _as_nobody(site: Path, code: str, *args: str) -> subprocess.CompletedProcess[str]:
    """``python -c code args`` as uid/gid 65534, HOME=/nonexistent, screwik from ``site``."""
    env = {
        "PATH": os.environ.get("PATH", "/usr/bin:/bin"),
        "HOME": "/nonexistent",
        "PYTHONPATH": str(site),
        "LANG": os.environ.get("LANG", "C.UTF-8"),
    }  # no NUMBA_CACHE_DIR, no XDG_CACHE_HOME, nothing else of this run's environment
    setpriv = [
        "setpriv",
        f"--reuid={NOBODY}",
        f"--regid={NOBODY}",
        "--clear-groups",
    ]
    return subprocess.run(
        [*setpriv, sys.executable, "-c", code, *args],
        env=env,
        cwd="/",
        capture_output=True,
        text=True,
        timeout=TIMEOUT_S,
        stdin=subprocess.DEVNULL,
        check=False,
    )


@pytest.fixture(scope="module")
def site(read_only_copy: Path) -> Path:
    """The read-only copy, once uid 65534 is known to run this interpreter and numpy at all."""
    probe = _as_nobody(read_only_copy, "import numpy, os; print(os.getuid(), os.getgid())")
    assert probe.returncode == 0 and probe.stdout.split() == [str(NOBODY)] * 2, (
        f"uid {NOBODY} cannot run {sys.executable} with numpy (the interpreter and its "
        f"site-packages must be readable by others, e.g. chmod o+rx on the venv's directory "
        f"and its parents):\n{probe.stderr}"
    )
    return read_only_copy


def test_nobody_cannot_write_the_package_or_a_home(site: Path) -> None:
    """The premise: the package copy is read-only and no home can be made, for uid 65534."""
    code = (
        "import os, sys; p = sys.argv[1]; "
        "print(os.access(p, os.W_OK), os.access('/', os.W_OK), os.path.exists('/nonexistent'))"
    )
    proc = _as_nobody(site, code, str(site / "screwik"))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["False", "False", "False"]


def test_import_read_only(site: Path) -> None:
    """``import screwik`` from the read-only copy: exit 0, nothing on stderr."""
    code = "import screwik, sys; print(screwik.__file__)"
    proc = _as_nobody(site, code)
    assert proc.returncode == 0, f"import screwik failed read-only:\n{proc.stderr}"
    assert proc.stderr == "", f"import screwik wrote to stderr:\n{proc.stderr}"
    assert proc.stdout.strip() == str(site / "screwik" / "__init__.py")


@pytest.mark.parametrize("arm", ARMS)
def test_solve_read_only(site: Path, arm: str) -> None:
    """One pose and a batch of it, solved read-only: the answer checked by FK, stderr empty."""
    proc = _as_nobody(site, SOLVE, json.dumps(JOINTS_DEG), arm)
    assert proc.returncode == 0, f"{arm}: the read-only solve failed:\n{proc.stderr}"
    assert proc.stderr == "", f"{arm}: the read-only solve wrote to stderr:\n{proc.stderr}"
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["file"] == str(site / "screwik" / "__init__.py")
    assert not out["package_writable"] and not out["home_creatable"]
    res = out["arms"][arm]
    rtol = out["fk_rtol"]
    for label in ("one", "batch"):
        r = res[label]
        assert min(r["n_exact"]) > 0, (arm, label, r)
        assert max(r["joints_found"]) < 1e-8, (arm, label, r)  # the generating joints are found
        assert r["position"] <= rtol and r["rotation"] <= rtol, (arm, label, r)
    assert res["batch_equals_one"], arm


def test_cli_read_only(site: Path) -> None:
    """``python -m screwik ik`` read-only: exit 0 (an exact solution), nothing on stderr."""
    joints = [str(j) for j in JOINTS_DEG]
    code = "import sys; from screwik.cli import main; sys.exit(main(sys.argv[1:]))"
    proc = _as_nobody(site, code, "ik", "--robot", "gsk-rb20", "--from-joints-deg", *joints)
    assert proc.returncode == 0, f"screwik ik failed read-only:\n{proc.stderr}"
    assert proc.stderr == "", f"screwik ik wrote to stderr:\n{proc.stderr}"
    assert "gsk-rb20" in proc.stdout
