"""Robot files: JSON written by :meth:`Robot.save`, and URDF read by :meth:`Robot.load`.

The JSON file is :meth:`Robot.to_dict` (with its ``format`` and ``version`` keys), strict JSON
(infinite joint limits are ``null``), indented, UTF-8. The suffix decides the reader:

=========  ==============================================================
suffix     read as
=========  ==============================================================
``.json``  the parsed file, for :meth:`Robot.from_dict`
``.urdf``  :func:`screwik.urdf.read_urdf` with the default base and tip links
=========  ==============================================================

Anything else is a ``ValueError`` that names the suffixes; ``save`` writes ``.json`` only. The
readers return plain data and the writer takes it; :class:`~screwik.Robot` builds itself from the
data and checks it, so that this module does not depend on :mod:`screwik.robot`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .urdf import read_urdf

__all__ = ["READERS", "read_robot_file", "write_robot_file"]

#: The suffixes :func:`read_robot_file` reads, and what it reads them as.
READERS = {".json": "screwik robot JSON (Robot.save)", ".urdf": "URDF (Robot.from_urdf)"}


def _path(path: object, what: str) -> Path:
    if not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"{what} path must be a str or path-like, got {type(path).__name__}")
    return Path(path)


def _suffixes() -> str:
    return ", ".join(f"{s} ({what})" for s, what in READERS.items())


def read_robot_file(path: str | os.PathLike[str]) -> Any:
    """The robot data of a ``.json`` or ``.urdf`` file (see the module docstring), unchecked.

    Returns
    -------
    object
        For ``.json`` the parsed JSON value (a dict in the layout of :meth:`Robot.to_dict` when
        the file is a robot file; :meth:`Robot.from_dict` checks it), for ``.urdf`` the dict of
        :func:`~screwik.urdf.read_urdf`.

    Raises
    ------
    ValueError
        Unknown suffix, a file that cannot be read, malformed JSON (with line and column), or a
        URDF that :func:`~screwik.urdf.read_urdf` refuses.
    """
    file = _path(path, "robot file")
    suffix = file.suffix.lower()
    if suffix not in READERS:
        raise ValueError(
            f"cannot read robot file {file}: unknown suffix {file.suffix!r}; known: {_suffixes()}"
        )
    if suffix == ".urdf":
        return read_urdf(file)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"cannot read robot file {file}: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"robot file {file} is not UTF-8 text: {exc}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(
            f"robot file {file} is not valid JSON: {exc.msg} at line {exc.lineno}, "
            f"column {exc.colno}"
        ) from None


def write_robot_file(data: Mapping[str, Any], path: str | os.PathLike[str]) -> None:
    """Write robot ``data`` (:meth:`Robot.to_dict`) as JSON to ``path`` (ending in ``.json``).

    Raises
    ------
    ValueError
        If the suffix is not ``.json`` or the file cannot be written.
    """
    file = _path(path, "robot file")
    if file.suffix.lower() != ".json":
        raise ValueError(
            f"cannot save robot as {file}: robots are saved as JSON, use a .json suffix "
            "(URDF is read, not written)"
        )
    text = json.dumps(data, indent=2, allow_nan=False) + "\n"
    try:
        file.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"cannot write robot file {file}: {exc.strerror or exc}") from None
