"""The robustness of the verdicts: each claim's probability of being reproduced over the sampled
parameters, and a tornado of the total Sobol' indices."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .style import PRINT_WIDTH_IN, plt, save_figure, say, wrap_title

__all__ = ["plot_verdict_probabilities", "plot_tornado"]


def plot_verdict_probabilities(verdicts: Sequence[Mapping], title: str, paths: Sequence[str | Path]) -> None:
    """P(reproduced) of each claim with its 95 % interval; the scenario's own verdict marked."""
    fig, ax = plt.subplots(figsize=(PRINT_WIDTH_IN, 0.28 * len(verdicts) + 1.1))
    y = np.arange(len(verdicts))
    p = np.array([v["p_reproduced"] for v in verdicts], dtype=float)
    lo = np.array([v["p_low"] for v in verdicts], dtype=float)
    hi = np.array([v["p_high"] for v in verdicts], dtype=float)
    ax.barh(y, p, color="#9ecae1")
    ax.errorbar(p, y, xerr=[p - lo, hi - p], fmt="none", ecolor="k", lw=0.8, capsize=2)
    for k, v in enumerate(verdicts):
        ax.text(1.01, k, "base: " + v["base_verdict"].replace("_", " "), va="center", fontsize=7)
    ax.set_yticks(y, [v["claim"] for v in verdicts])
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("P(reproduced), with its 95 % interval")
    ax.set_title(wrap_title(title, PRINT_WIDTH_IN * 0.8))
    save_figure(fig, paths, rect=(0, 0, 0.86, 1))


def plot_tornado(sens: Sequence[Mapping], measures: Sequence[str], title: str, paths: Sequence[str | Path]) -> None:
    """The total Sobol' index of each parameter for each measure, largest first (measures that
    some samples lack have none, and say so)."""
    cols = 2
    rows_n = (len(measures) + cols - 1) // cols
    n_par = max(1, len({r["parameter"] for r in sens}))
    fig, axes = plt.subplots(rows_n, cols, figsize=(PRINT_WIDTH_IN, rows_n * (0.7 + 0.22 * n_par)), squeeze=False)
    for ax in axes.flat[len(measures):]:
        ax.axis("off")
    for ax, m in zip(axes.flat, measures):
        rows = [r for r in sens if r["measure"] == m]
        ax.set_title(m.replace("reproduced:", "verdict: "), fontsize=7)
        if not rows or rows[0]["ST"] is None:
            ax.axis("off")
            say(ax, f"no indices: {rows[0]['note'] if rows else 'no samples'}")
            continue
        rows = sorted(rows, key=lambda r: r["ST"])
        ax.barh(range(len(rows)), [max(r["ST"], 0.0) for r in rows], xerr=[r["ST_conf"] for r in rows],
                color="#fd8d3c", ecolor="k", lw=0.6)
        ax.set_yticks(range(len(rows)), [r["parameter"] for r in rows])
        ax.set_xlim(0, 1.05)
        ax.set_xlabel("$S_T$")
    fig.suptitle(title)
    save_figure(fig, paths)


def plot_bistability(T: np.ndarray, curves: Mapping[str, np.ndarray], base: Mapping[str, tuple[float, float] | None],
                     title: str, paths: Sequence[str | Path]) -> None:
    """P(bistable) over the winding temperature, one curve per Kn (``curves``, by label), the
    scenario's own bistable interval shaded where it has one (``base``, by label)."""
    fig, ax = plt.subplots(figsize=(PRINT_WIDTH_IN, 2.6))
    for k, (label, p) in enumerate(curves.items()):
        color = f"C{k}"
        ax.plot(T, p, color=color, lw=1.2, label=label)
        iv = base.get(label)
        if iv:
            ax.axvspan(iv[0], iv[1], color=color, alpha=0.15, lw=0)
    if not any(np.nanmax(p) > 0 for p in curves.values() if np.any(np.isfinite(p))):
        say(ax, "no sample is bistable at any of these Kn")
    ax.set_xlabel("winding temperature [°C] (copper law)")
    ax.set_ylabel("P(bistable)")
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=7, frameon=False)
    ax.set_title(wrap_title(title, PRINT_WIDTH_IN * 0.9))
    save_figure(fig, paths)


__all__ += ["plot_bistability"]
