"""The stability map over (R, Kc), with the Hopf and static boundaries."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from .style import COLORS, HALF_WIDTH_IN, plt, save_figure, say, wrap_title

__all__ = ["plot_stability_map"]


def plot_stability_map(R: np.ndarray, Kc: np.ndarray, data: dict, hopf: Sequence[tuple[float, float]],
                       static: Sequence[tuple[float, float]], title: str, paths: Sequence[str | Path]) -> None:
    """Stable region over (R, Kc) with the Hopf and static boundaries (half page width).

    Parameters
    ----------
    R, Kc : arrays
        Grid axes.
    data : dict
        Output of :func:`cutterdyn.linear.maps.stability_map`.
    hopf, static : sequence of (R0, Kc)
        Located crossings, drawn as markers.
    """
    fig, ax = plt.subplots(figsize=(HALF_WIDTH_IN, 3.2))
    n_uns = np.asarray(data["n_unstable"])
    finite = n_uns[np.isfinite(n_uns)]
    levels = np.arange(-0.5, max(1, finite.max() if finite.size else 1) + 1.5)
    cs = ax.contourf(R, Kc, n_uns, levels=levels, cmap="Greys", alpha=0.55)
    cb = fig.colorbar(cs, ax=ax, ticks=np.arange(0, levels[-1]))
    cb.set_label("eigenvalues with Re > 0")
    for key, style, label in (("delta_crit", "-", r"$\Delta_{n-1}=0$"), ("p_last", "--", r"$p_n=0$")):
        z = np.asarray(data[key])
        if np.isfinite(z).any() and np.nanmin(z) < 0 < np.nanmax(z):
            ax.contour(R, Kc, z, levels=[0.0], colors="k", linestyles=style, linewidths=1.2)
            ax.plot([], [], "k" + style, label=label)
    if hopf:
        ax.plot(*zip(*hopf), "o", color=COLORS["hopf"], label="Hopf point (loses stability)")
    if static:
        ax.plot(*zip(*static), "s", color=COLORS["static"], label="static crossing")
    if finite.size and finite.min() == finite.max():
        say(ax, "stable throughout: no eigenvalue with Re > 0 anywhere on the grid" if finite.max() == 0 else
             f"{int(finite.max())} eigenvalue(s) with Re > 0 everywhere on the grid: no stable region")
    ax.set_xlabel(r"stator resistance $R$ [$\Omega$]")
    ax.set_ylabel(r"linear gain $K_c$ [V s/rad]")
    ax.set_title(wrap_title(title, HALF_WIDTH_IN))
    if ax.get_legend_handles_labels()[1]:
        ax.legend(loc="best")
    save_figure(fig, paths)
