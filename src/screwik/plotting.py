"""Figures, with matplotlib (the optional extra ``plot``: ``pip install "screwik[plot]"``).

matplotlib is imported when a figure is drawn, never at import time, and only its object API is
used (``matplotlib.figure.Figure`` rendered by the Agg canvas): no pyplot, no global backend, no
window. Without matplotlib, :func:`require_matplotlib` raises an ``ImportError`` that says how to
install it. The figures live beside what they draw (:mod:`screwik.trajectory.plotting`; the
paper's Figure 8 in :mod:`screwik.paper.figure8`).
"""

from __future__ import annotations

__all__ = ["MATPLOTLIB_HINT", "require_matplotlib"]

#: What to tell a user without matplotlib.
MATPLOTLIB_HINT = (
    "matplotlib is not installed; it is the optional extra 'plot': pip install \"screwik[plot]\""
)


def require_matplotlib() -> None:
    """Raise ``ImportError`` with :data:`MATPLOTLIB_HINT` unless matplotlib can be imported."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:
        raise ImportError(MATPLOTLIB_HINT) from exc
