"""Figure 8 of Liao et al. (kinematics time per method) beside this machine's timings, as a PNG.

Drawn with matplotlib's object API (:mod:`screwik.plotting`: the optional extra ``plot``,
imported only when the figure is drawn); ``screwik paper --plot DIR`` writes it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..plotting import require_matplotlib

__all__ = ["figure8_png"]


def figure8_png(
    methods: Sequence[Mapping[str, Any]], path: str | Path, machine: str, paper_machine: str
) -> Path:
    """Figure 8 of Liao et al. beside this machine's timings: a bar chart written as a PNG.

    Two panels, forward and inverse kinematics; per method one bar for the paper's time and one
    for the time measured here, on a logarithmic axis in microseconds, each bar labelled with its
    ratio to NIKA-T.

    Parameters
    ----------
    methods : sequence of mappings
        One per method, as in ``screwik paper --json`` (section ``figure8``): ``name``, and ``fk``
        and ``ik`` mappings with ``median_us``, ``ratio``, ``paper_ms`` (None when the paper has
        no value) and ``paper_ratio``.
    path : str or Path
        The PNG to write (its directory must exist).
    machine, paper_machine : str
        The two machines, for the legend.

    Returns
    -------
    Path
        ``path``.
    """
    require_matplotlib()
    from matplotlib.figure import Figure

    names = [str(m["name"]) for m in methods]
    figure = Figure(figsize=(11.0, 4.8), layout="constrained")
    panels = figure.subplots(1, 2)
    width = 0.38
    for axes, kind, title in zip(
        panels, ("fk", "ik"), ("Forward kinematics", "Inverse kinematics"), strict=True
    ):
        positions = range(len(names))
        paper_us = [
            float("nan") if m[kind]["paper_ms"] is None else 1e3 * float(m[kind]["paper_ms"])
            for m in methods
        ]
        here_us = [float(m[kind]["median_us"]) for m in methods]
        paper_bars = axes.bar(
            [p - width / 2 for p in positions],
            paper_us,
            width,
            color="#9aa7b8",
            label=f"the paper: {paper_machine}",
        )
        here_bars = axes.bar(
            [p + width / 2 for p in positions],
            here_us,
            width,
            color="#2f6db5",
            label=f"here: {machine}",
        )
        for bars, key in ((paper_bars, "paper_ratio"), (here_bars, "ratio")):
            labels = [
                "" if m[kind][key] is None else f"{float(m[kind][key]):.3g}x" for m in methods
            ]
            axes.bar_label(bars, labels=labels, fontsize=7, padding=2)
        axes.set_yscale("log")
        shown = [t for t in paper_us + here_us if t == t]  # NaN (no paper value) left out
        axes.set_ylim(min(shown) / 3.0, max(shown) * 4.0)  # room for the labels
        ticks = [n if m[kind]["paper_ms"] is not None else f"{n}\n(not in the paper)"
                 for n, m in zip(names, methods, strict=True)]  # fmt: skip
        axes.set_xticks(list(positions), ticks)
        axes.set_ylabel("time per call (µs, log scale)")
        axes.set_title(f"{title} (bar labels: ratio to NIKA-T)", fontsize=10)
        axes.grid(axis="y", which="major", alpha=0.3)
    handles, labels = panels[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=8)
    figure.suptitle("Figure 8 of Liao et al. (2020), reproduced: kinematics time per method")
    out = Path(path)
    figure.savefig(out, dpi=120)
    return out
