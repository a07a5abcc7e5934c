"""Claims against the friction coefficient χ: the sweep's verdicts on its grid, and where each
χ-dependent claim holds."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from .style import COLORS, PRINT_WIDTH_IN, plt, save_figure, wrap_title

__all__ = ["plot_chi_sweep", "plot_chi_claims"]


def plot_chi_sweep(chi: np.ndarray, claims: Sequence[str], holds: np.ndarray, title: str,
                   paths: Sequence[str | Path], xlabel: str, swept: str) -> None:
    """Which claims hold at which value of the swept parameter ``swept`` (black: holds; its axis
    labelled ``xlabel``), with the values where all do."""
    fig, ax = plt.subplots(figsize=(PRINT_WIDTH_IN, 0.18 * len(claims) + 1.0))
    H = np.asarray(holds, dtype=float)
    ax.imshow(H, aspect="auto", cmap="Greys", vmin=0, vmax=1, interpolation="nearest",
              extent=(chi[0], chi[-1], len(claims) - 0.5, -0.5))
    ax.set_yticks(range(len(claims)), claims)
    ax.set_xlabel(xlabel)
    all_hold = np.all(H > 0.5, axis=0)
    ax.set_title(title + (f": all hold at some {swept} (black: holds)" if all_hold.any()
                          else f": no {swept} makes all hold (black: holds)"))
    save_figure(fig, paths)


__all__.append("plot_chi_sweep")


def plot_chi_claims(sets: Sequence, domain: tuple[float, float], chi_now: float, title: str,
                    paths: Sequence[str | Path]) -> None:
    """Each χ-dependent claim against χ: a bar where it holds (exact sets and refined figure
    claims alike), the scenario's χ marked."""
    fig, ax = plt.subplots(figsize=(PRINT_WIDTH_IN, 0.2 * len(sets) + 1.3))
    for k, s in enumerate(sets):
        color = COLORS["equilibrium"] if s.method.startswith("exact") else COLORS["cycle"]
        for a, b in s.holds_on:
            ax.plot([a, b], [k, k], "-", color=color, lw=5, solid_capstyle="butt")
            if b - a < 0.01 * (domain[1] - domain[0]):  # too narrow to see as a bar
                ax.plot(0.5 * (a + b), k, "D", color=color, ms=4)
        if not s.holds_on:
            ax.text(domain[0], k, "  holds nowhere", va="center", fontsize=7, color="0.4")
    ax.axvline(chi_now, color="k", ls=":", lw=1)
    ax.plot([], [], "-", color=COLORS["equilibrium"], lw=5, label="exact (polynomial roots)")
    ax.plot([], [], "-", color=COLORS["cycle"], lw=5, label="figure claim (sweep + bisection)")
    ax.plot([], [], "k:", label=f"scenario's chi = {chi_now:g}")
    ax.plot([], [], "D", color="0.3", ms=4, label="narrower than the bar")
    ax.set_yticks(range(len(sets)), [s.claim for s in sets])
    ax.set_ylim(len(sets) - 0.5, -0.5)
    ax.set_xlim(*domain)
    ax.set_xlabel(r"quadratic friction coefficient $\chi$ [N m s$^2$/rad$^2$]")
    ax.set_title(wrap_title(title, PRINT_WIDTH_IN))
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=4, frameon=False)
    save_figure(fig, paths, rect=(0, 0.35 / (0.2 * len(sets) + 1.3), 1, 1))  # room for the legend (0.35 in)


__all__.append("plot_chi_claims")
