"""The controller design chart: regions over (x, y), the Hopf, Bautin and fold-of-cycles curves,
the paper's figure cases marked; in R or in winding temperature."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
from matplotlib.ticker import MaxNLocator

from .style import COLORS, PRINT_WIDTH_IN, REGION_COLORS, add_secondary_x_axis, plt, save_figure, say

__all__ = ["stacked_offsets"]


def stacked_offsets(where: Sequence[tuple[float, float]], near_x: float = 0.15, near_y: float = 0.08,
                    step: float = 8.0) -> list[float]:
    """Vertical offsets [points] for labels at ``where`` (axes fractions), each raised by ``step``
    for every earlier label within (``near_x``, ``near_y``) of it: labels of marks that lie close
    together are stacked instead of printed over each other."""
    out: list[float] = []
    for i, (x, y) in enumerate(where):
        out.append(step * sum(abs(x - px) < near_x and abs(y - py) < near_y for px, py in where[:i]))
    return out


def plot_design_chart(chart: dict, title: str, paths: Sequence[str | Path], *, parameter: str, xlabel: str,
                      ylabel: str, zoom_title: str = "zoom on the Hopf point", to_x=None,
                      marks: Sequence[tuple[str, float, float]] = (), mark_label: str | None = None,
                      secondary_x: tuple | None = None) -> None:
    """The design chart: regions over (x, y), or over another quantity with ``to_x`` mapping x
    to it (a winding's temperature), in the whole window and zoomed on the Hopf point x0*.

    Parameters
    ----------
    chart : dict
        :func:`cutterdyn.bifurcation.chart_study.chart_plot_data`'s: ``regions`` (rows with y,
        R_from, R_to, label; R the continued parameter's values), ``y_grid``, ``R0``,
        ``other_lines`` [(type, R)], ``lpc`` (rows with y, R), ``bautin`` (rows with y, R),
        ``R_window``, and ``hopf_line`` (rows with R, y) where the Hopf curve is not the line
        x = x0*.
    parameter : str
        The continued parameter's name (x's), for the note of a chart with no Hopf point.
    xlabel, ylabel : str
        The axes' labels.
    zoom_title : str
        The zoomed panel's title.
    marks : sequence of (label, x, y)
        Cases marked on the chart.
    mark_label : str or None
        The marks' legend entry (None: none, for a chart that marks no case).
    secondary_x : (forward, inverse, label), optional
        A second x axis on top of each panel (:func:`cutterdyn.figures.style.add_secondary_x_axis`).
    """
    to_x = to_x or (lambda r: r)
    fig, axes = plt.subplots(1, 2, figsize=(PRINT_WIDTH_IN, 3.6))
    if chart.get("R0") is None:
        for ax in axes:
            ax.axis("off")
        say(axes[0], f"no Hopf point of the operating equilibrium in the {parameter} window: no chart")
        save_figure(fig, paths)
        return
    ys = np.asarray(chart["y_grid"], dtype=float)
    edges = np.concatenate([[ys[0]], 0.5 * (ys[1:] + ys[:-1]), [ys[-1]]]) if ys.size > 1 else np.array([ys[0], ys[0] + 1])
    R0 = chart["R0"]
    lo, hi = chart["R_window"]
    near = [v for _, v in chart["other_lines"] if abs(v - R0) < 0.05 * R0] + [f["R"] for f in chart["lpc"]]
    zlo, zhi = min([R0] + near) - 0.004 * R0, max([R0] + near) + 0.004 * R0
    for ax, (a, b) in zip(axes, ((lo, hi), (zlo, zhi))):
        for r in chart["regions"]:
            j = int(np.argmin(np.abs(ys - r["y"])))
            x0, x1 = to_x(max(r["R_from"], a)), to_x(min(r["R_to"], b))
            if x1 > x0:
                ax.fill_between([x0, x1], edges[j], edges[j + 1], color=REGION_COLORS[r["label"]], lw=0)
        if chart.get("hopf_line"):
            ax.plot([to_x(h["R"]) for h in chart["hopf_line"]], [h["y"] for h in chart["hopf_line"]], "-",
                    color=COLORS["hopf"], lw=1.2)
        else:
            ax.axvline(to_x(R0), color=COLORS["hopf"], lw=1.2)
        for kind, v in ([] if chart.get("hopf_line") else chart["other_lines"]):
            if a <= v <= b:
                ax.axvline(to_x(v), color=COLORS["static"] if kind == "BP" else COLORS["hopf"], lw=1.0, ls="--")
        for sp_ in chart.get("special_at", []):  # where the stepped parameter moves them: one mark per row
            if a <= sp_["R"] <= b:
                ax.plot(to_x(sp_["R"]), sp_["y"], "|", ms=9, mew=1.5,
                        color=COLORS["static"] if sp_["type"] == "BP" else COLORS["hopf"])
        if chart["lpc"]:
            ax.plot([to_x(f["R"]) for f in chart["lpc"]], [f["y"] for f in chart["lpc"]], "-",
                    color=COLORS["lpc"], lw=1.2)
        for bt in chart["bautin"]:
            ax.plot(to_x(bt["R"]), bt["y"], "o", color="k", ms=5)
        shown = [(label, R, k) for label, R, k in marks if a <= R <= b]
        span_x, span_y = (to_x(b) - to_x(a)) or 1.0, (edges[-1] - edges[0]) or 1.0
        where = [((to_x(R) - to_x(a)) / span_x, (k - edges[0]) / span_y) for _, R, k in shown]
        for (label, R, k), dy in zip(shown, stacked_offsets(where)):
            ax.plot(to_x(R), k, "k*", ms=7)
            ax.annotate(label, (to_x(R), k), fontsize=7, xytext=(3, 3 + dy), textcoords="offset points")
        ax.set_xlim(to_x(a), to_x(b))
        ax.xaxis.set_major_locator(MaxNLocator(5))  # a narrow zoom's long tick labels would overlap
        ax.set_ylim(edges[0], edges[-1])
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if secondary_x:
            add_secondary_x_axis(ax, *secondary_x)
    axes[1].set_title(zoom_title)
    handles = [plt.Rectangle((0, 0), 1, 1, color=c, label=lab) for lab, c in
               (("equilibrium stable, alone", REGION_COLORS["stable"]),
                ("bistable: stable equilibrium and stable cycle", REGION_COLORS["bistable"]),
                ("soft oscillation: stable cycle only", REGION_COLORS["soft"]),
                ("unstable", REGION_COLORS["unstable"]))]
    handles += [plt.Line2D([], [], color=COLORS["hopf"], label="Hopf"),
                plt.Line2D([], [], color=COLORS["static"], ls="--", label="static crossing (BP)"),
                plt.Line2D([], [], color=COLORS["lpc"], label="fold of cycles (LPC)"),
                plt.Line2D([], [], color="k", marker="o", ls="", label="Bautin point")]
    if mark_label is not None:
        handles.append(plt.Line2D([], [], color="k", marker="*", ls="", label=mark_label))
    fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False)
    fig.suptitle(title)
    save_figure(fig, paths, rect=(0, 0.2, 1, 1))


__all__.append("plot_design_chart")
