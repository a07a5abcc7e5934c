"""The figures' one style and save policy: print size, palette, and reproducible PNG and SVG.

Every figure is drawn at its print size: at most :data:`PRINT_WIDTH_IN` wide (A4 less the
report's margins), or :data:`HALF_WIDTH_IN` for figures set two to a row, and the report shows
it at that size. So a font size here is the size on paper, and :func:`save_figure` refuses any
text below :data:`MIN_FONT_PT`. One palette (:data:`COLORS`, :data:`VARIANT_COLORS`) and one
line style per stability (:data:`STABILITY_STYLE`) serve every figure. Files carry no
timestamps and fixed SVG ids.
"""

from __future__ import annotations

import os
import textwrap
from pathlib import Path
from typing import Callable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..files import discard_partial, raise_disk_error, record_checksum  # noqa: E402

__all__ = ["add_secondary_x_axis", "save_figure", "FigureLayoutError", "MIN_FONT_PT", "PRINT_WIDTH_IN", "HALF_WIDTH_IN", "DPI", "COLORS",
           "VARIANT_COLORS", "STABILITY_STYLE", "OUTCOME_COLORS", "REGION_COLORS", "wrap_title", "say", "plt",
           "literal"]

plt.rcParams["svg.hashsalt"] = "cutterdyn"
plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "xtick.labelsize": 7,
                     "ytick.labelsize": 7, "legend.fontsize": 7, "figure.titlesize": 8})

MIN_FONT_PT = 7.0
PRINT_WIDTH_IN = 7.2    # A4 (8.27 in) less the report's 12 mm side margins
HALF_WIDTH_IN = 3.55    # two figures to a row
DPI = 120

# The meaning of a colour is the same in every figure.
COLORS = {"equilibrium": "tab:green", "cycle": "tab:blue", "hopf": "tab:red", "static": "tab:brown",
          "lpc": "k", "simulation": "k", "normal_form": "0.3"}
VARIANT_COLORS = {"derived": "#1b7837", "printed": "#762a83"}
STABILITY_STYLE = {True: "-", False: "--"}
# Basin outcomes and chart regions: the colour says what attracts.
OUTCOME_COLORS = {"decays": "#c7e9c0", "limit_cycle": "#9ecae1", "diverges": "#525252", "other": "#fdae6b"}
REGION_COLORS = {"stable": OUTCOME_COLORS["decays"], "bistable": "#fd8d3c", "soft": OUTCOME_COLORS["limit_cycle"],
                  "unstable": "#bdbdbd"}


class FigureLayoutError(ValueError):
    """A figure that would not be readable at print size."""


def _check_print_size(fig, name: str) -> None:
    """Refuse a figure wider than the page or with text below :data:`MIN_FONT_PT`."""
    width = fig.get_size_inches()[0]
    if width > PRINT_WIDTH_IN + 1e-9:
        raise FigureLayoutError(f"figure {name}: {width:g} in wide, wider than the page ({PRINT_WIDTH_IN:g} in)")
    for t in fig.findobj(matplotlib.text.Text):
        if t.get_visible() and t.get_text().strip() and t.get_fontsize() < MIN_FONT_PT - 1e-9:
            raise FigureLayoutError(f"figure {name}: text {t.get_text()!r} at {t.get_fontsize():g} pt, "
                                    f"below {MIN_FONT_PT:g} pt at print size")


def literal(text: str) -> str:
    """A config's text (a title) as matplotlib draws it verbatim: its dollar signs escaped, so
    that none opens mathtext (whose parser a hostile string can crash)."""
    return text.replace("$", r"\$")


def wrap_title(title: str, width_in: float, size_pt: float = 8.0) -> str:
    """A title broken into lines that fit ``width_in`` at ``size_pt`` (about 0.55 em a character)."""
    return "\n".join(textwrap.wrap(title, max(20, int(width_in * 72 / (0.55 * size_pt)))))


def add_secondary_x_axis(ax, forward: Callable, inverse: Callable, label: str) -> None:
    """A second x axis on top of ``ax``: the same values mapped by a monotone law (``forward``,
    undone by ``inverse``; a winding resistance as its temperature by the copper law)."""
    top = ax.secondary_xaxis("top", functions=(forward, inverse))
    top.set_xlabel(label, fontsize=8)
    top.tick_params(labelsize=7)


def say(ax, text: str) -> None:
    """Words where there is nothing to draw."""
    ax.text(0.5, 0.5, textwrap.fill(text, 40), ha="center", va="center", fontsize=8, transform=ax.transAxes,
            bbox={"facecolor": "white", "edgecolor": "0.6", "boxstyle": "round"})


def save_figure(fig, paths: Sequence[str | Path], rect: tuple | None = None) -> None:
    """Save a figure to each path (format from the suffix) without run-dependent metadata;
    ``rect`` is the area the layout fills (room for a figure legend below it)."""
    _check_print_size(fig, Path(paths[0]).name if paths else "?")
    # Laid out once here; bbox_inches="tight" would draw the figure again for every file.
    fig.tight_layout(**({"rect": rect} if rect else {}))
    # tight_layout leaves a placeholder layout engine, for which savefig draws the whole figure
    # once more before each file (1.8 s in a continuation job); the layout is done.
    fig.set_layout_engine(None)
    for p in paths:
        p = Path(p)
        meta = {"Date": None} if p.suffix == ".svg" else {"Software": None}
        # Saved under a temporary name and renamed, so an interrupted run leaves no half figure.
        tmp = p.with_name(p.name + ".tmp" + p.suffix)
        try:
            fig.savefig(tmp, dpi=DPI, metadata=meta)
            record_checksum(p, tmp.read_bytes())
            os.replace(tmp, p)
        except OSError as exc:  # a full disk: no empty temporary figure left behind
            discard_partial(tmp)
            plt.close(fig)
            raise_disk_error(exc, p)
    plt.close(fig)


