"""A writable numba cache when neither the installed package nor the home can hold one.

numba picks, for every ``cache=True`` kernel when it is defined (at import), a directory for its
on-disk cache: ``NUMBA_CACHE_DIR`` if set, else the ``__pycache__`` beside the module, else the
user's cache directory (``$XDG_CACHE_HOME/numba`` or ``~/.cache/numba``); when none is writable
it raises ``RuntimeError: cannot cache function ...: no locator available``, and ``import
screwik`` fails. Installed read-only (a system site-packages, a container image) for a user with
no writable home, none is; this module, imported before any kernel is defined, then points
numba at a private directory under the system's temporary directory (created 0700, used only if
it is a real directory owned by this user and closed to others; else a new one for this process),
so the kernels compile once per machine and user and load from there afterwards, with no error
and no warning. It changes nothing when numba could already cache, or when the user set
``NUMBA_CACHE_DIR``. It goes with the last numba kernel.

Wired by one line at the top of ``screwik/__init__.py``, before any other import of the package
(``from . import _numba_cache  # noqa: F401``); until then it does nothing.
"""

from __future__ import annotations

import os
import stat
import tempfile

_HERE = os.path.dirname(os.path.abspath(__file__))
#: The package directories that hold ``cache=True`` kernels.
_KERNEL_DIRS = (_HERE, os.path.join(_HERE, "solvers"), os.path.join(_HERE, "trajectory"))


def _writable(path: str) -> bool:
    """numba's own test of a cache directory: create it, then a file in it."""
    try:
        os.makedirs(path, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return False
    return True


def _private_temp_dir() -> str | None:
    """``<tmp>/screwik-numba-cache-<uid>``, created 0700; one of this process's own if that
    name is taken by anything else than this user's closed directory; None without a temp dir."""
    try:
        base = tempfile.gettempdir()
    except OSError:  # FileNotFoundError: no usable temporary directory at all
        return None
    uid = os.getuid() if hasattr(os, "getuid") else None
    path = os.path.join(base, f"screwik-numba-cache-{uid if uid is not None else 'user'}")
    try:
        os.mkdir(path, 0o700)
    except FileExistsError:
        pass
    except OSError:
        return None
    try:
        st = os.lstat(path)
        mine = uid is None or st.st_uid == uid
        if stat.S_ISDIR(st.st_mode) and mine and not st.st_mode & 0o077 and _writable(path):
            return path
        return tempfile.mkdtemp(prefix="screwik-numba-cache-")
    except OSError:
        return None


def ensure_numba_cache_dir() -> str | None:
    """Set numba's cache directory if numba has none it can write; the directory set, or None."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    if all(_writable(os.path.join(d, "__pycache__")) for d in _KERNEL_DIRS):
        return None  # numba caches beside the sources
    from numba.core import config
    from numba.misc.appdirs import AppDirs

    if _writable(AppDirs(appname="numba", appauthor=False).user_cache_dir):
        return None  # numba's user-wide cache
    path = _private_temp_dir()
    if path is not None:
        os.environ["NUMBA_CACHE_DIR"] = path  # numba re-reads its environment before compiling
        config.CACHE_DIR = path  # type: ignore[attr-defined]  # read when a kernel is defined
    return path


ensure_numba_cache_dir()
