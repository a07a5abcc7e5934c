"""The bifurcation diagram in R: one panel per system and gains, stable branches solid, unstable
dashed, special points marked, the normal form and the simulated cycles overlaid."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .style import COLORS, PRINT_WIDTH_IN, STABILITY_STYLE, VARIANT_COLORS, add_secondary_x_axis, plt, save_figure, say

__all__ = ["plot_bifurcation_diagram"]


_MARKS = {"HB": ("s", COLORS["hopf"]), "LP": ("D", "tab:purple"), "BP": ("^", COLORS["static"]),
          "LPC": ("v", COLORS["lpc"]), "PD": ("P", "tab:orange"), "NS": ("*", "tab:cyan"), "BPC": ("X", "tab:pink")}


def _diagram_panel(ax, panel: Mapping) -> None:
    """One system and gains: branches, special points, overlays, or words if there is nothing."""
    drawn, bifurcates = False, False
    for b in panel["branches"]:
        R, A, st = np.asarray(b["R"]), np.asarray(b["amplitude"]), np.asarray(b["stable"], dtype=bool)
        color = COLORS[b["kind"]]
        for stable in (True, False):
            mask = st if stable else ~st
            ax.plot(R, np.where(mask, A, np.nan), STABILITY_STYLE[stable], color=color, lw=1.2)
        drawn = drawn or R.size > 0
        bifurcates = bifurcates or (b["kind"] == "cycle" and R.size > 0)
    offsets = [(3, 3), (3, -9), (-15, 3), (-15, -9)]  # close points' labels apart
    for k, sp in enumerate(sp_ for sp_ in panel["special"] if sp_["type"] in _MARKS):
        m, c = _MARKS[sp["type"]]
        ax.plot(sp["R"], sp["amplitude"], m, color=c, ms=5, mec="k", mew=0.4)
        ax.annotate(sp["type"], (sp["R"], sp["amplitude"]), fontsize=7, xytext=offsets[k % len(offsets)],
                    textcoords="offset points")
        bifurcates = True
    for label, R, A in panel.get("normal_form", []):
        ax.plot(R, A, ":", color=COLORS["normal_form"], lw=1.0)
    for label, R, A in panel.get("simulated", []):
        ax.plot(R, A, "*", color=COLORS["simulation"], ms=7)
    if not drawn:
        say(ax, f"no branch in the {panel['parameter']} range")
    elif not bifurcates:
        kinds = [("stable throughout" if all(b["stable"]) else "unstable throughout" if not any(b["stable"])
                  else "stable in part") for b in panel["branches"]]
        say(ax, f"no bifurcation in the {panel['parameter']} range: " + ", ".join(
            f"{kinds.count(k)} equilibrium branch{'es' if kinds.count(k) > 1 else ''} {k}"
            for k in ("stable throughout", "unstable throughout", "stable in part") if k in kinds))
        ax.set_yticks([0.0])
    ax.set_title(panel["label"], color=VARIANT_COLORS.get(panel.get("variant"), "k"))
    ax.set_xlabel(panel["xlabel"])
    ax.set_ylabel(panel["ylabel"])
    if panel.get("secondary_x"):
        add_secondary_x_axis(ax, *panel["secondary_x"])


def _diagram_legend(fig) -> None:
    handles = [plt.Line2D([], [], color=COLORS[kind], ls=STABILITY_STYLE[st], label=f"{kind}, {word}")
               for kind in ("equilibrium", "cycle") for st, word in ((True, "stable"), (False, "unstable"))]
    handles += [plt.Line2D([], [], color=COLORS["simulation"], marker="*", ls="", label="direct simulation"),
                plt.Line2D([], [], color=COLORS["normal_form"], ls=":", label="normal form")]
    fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False)


def plot_bifurcation_diagram(panels: Sequence[dict], title: str, paths: Sequence[str | Path],
                             cols: int = 2, panel_height: float = 2.3) -> None:
    """The whole one-parameter picture, one panel per system and gains: amplitude of ω1
    against R, equilibria at amplitude 0, cycles solid where stable and dashed where not,
    special points marked and labelled. A panel (or a figure) with nothing to draw says so.

    Parameters
    ----------
    panels : sequence of dict
        ``{"label", "variant", "parameter", "xlabel", "ylabel", "branches": [{"kind", "R", "amplitude",
        "stable"}], "special": [{"type", "R", "amplitude"}], "normal_form": [(label, R, amplitude)],
        "simulated": [(label, R, amplitude)]}`` (``R``: the continued parameter's values, named
        ``parameter``), and optionally ``"secondary_x"``, (forward, inverse, label) of a second x axis on top
        (:func:`cutterdyn.figures.style.add_secondary_x_axis`).
    cols : int
        Panels to a row.
    panel_height : float
        Height of a row of panels [in].
    """
    n = max(1, len(panels))
    cols = min(cols, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(PRINT_WIDTH_IN, panel_height * rows + 0.6), squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    if not panels:
        axes[0, 0].axis("off")
        say(axes[0, 0], "nothing to draw: no Hopf point and no equilibrium branch")
    for ax, panel in zip(axes.ravel(), panels):
        _diagram_panel(ax, panel)
    _diagram_legend(fig)
    fig.suptitle(title)
    save_figure(fig, paths, rect=(0, 0.6 / (panel_height * rows + 0.6), 1, 1))

