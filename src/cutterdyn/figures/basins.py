"""The basins of the bistable case on a slice through the equilibrium, with the continued cycles
projected onto it."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from .style import COLORS, HALF_WIDTH_IN, OUTCOME_COLORS, STABILITY_STYLE, plt, save_figure, say, wrap_title

__all__ = ["plot_basins"]


def plot_basins(a: np.ndarray, b: np.ndarray, outcomes: np.ndarray, cycles: Sequence[dict], marks: dict,
                title: str, paths: Sequence[str | Path], xlabel: str, ylabel: str) -> None:
    """Outcome of each initial condition on the slice (its axes ``xlabel`` and ``ylabel``), with
    cycles and marked points (half page width).

    The axes are the slice's grid: a cycle whose projection reaches beyond it is clipped there.
    """
    from matplotlib.colors import ListedColormap

    cats = list(OUTCOME_COLORS)
    code = np.vectorize(lambda o: cats.index(o))(outcomes)
    fig, ax = plt.subplots(figsize=(HALF_WIDTH_IN, 3.6))
    cmap = ListedColormap([OUTCOME_COLORS[c] for c in cats])
    ax.pcolormesh(a, b, code, cmap=cmap, vmin=-0.5, vmax=3.5, shading="nearest")
    present = [c for c in cats if (np.asarray(outcomes) == c).any()]
    for c in present:
        ax.plot([], [], "s", color=OUTCOME_COLORS[c], mec="k", label=c.replace("_", " "))
    seen = set()
    for c in cycles:
        ax.plot(c["a"], c["b"], STABILITY_STYLE[c["stable"]], color=COLORS["cycle"], lw=1.5)
        if c["stable"] not in seen:
            seen.add(c["stable"])
            ax.plot([], [], STABILITY_STYLE[c["stable"]], color=COLORS["cycle"],
                    label="stable cycle" if c["stable"] else "unstable cycle (continuation)")
    for label, (x, y) in marks.items():
        ax.plot(x, y, "k*", ms=8)
        ax.annotate(label, (x, y), fontsize=7, xytext=(4, 4), textcoords="offset points")
    da, db = (a[1] - a[0]) / 2 if len(a) > 1 else 0.5, (b[1] - b[0]) / 2 if len(b) > 1 else 0.5
    ax.set_xlim(a[0] - da, a[-1] + da)
    ax.set_ylim(b[0] - db, b[-1] + db)
    if len(present) == 1:
        say(ax, f"every initial condition on the slice: {present[0].replace('_', ' ')}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(wrap_title(title, HALF_WIDTH_IN))
    ax.legend(loc="upper right", framealpha=0.85)
    save_figure(fig, paths)


__all__.append("plot_basins")
