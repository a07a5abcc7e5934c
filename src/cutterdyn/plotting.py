"""Figures, written reproducibly (no timestamps; fixed SVG ids) as PNG and SVG.

Every figure is drawn at its print size: at most :data:`PRINT_WIDTH_IN` wide (A4 less the
report's margins), or :data:`HALF_WIDTH_IN` for figures set two to a row, and the report shows
it at that size. So a font size here is the size on paper, and :func:`save_figure` refuses any
text below :data:`MIN_FONT_PT`. One palette (:data:`COLORS`, :data:`VARIANT_COLORS`) and one
line style per stability (:data:`STABILITY_STYLE`) serve every figure.
"""

from __future__ import annotations

import os
import textwrap
from pathlib import Path
from typing import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

from .io import record_checksum  # noqa: E402

__all__ = ["save_figure", "plot_stability_map", "FigureLayoutError", "MIN_FONT_PT", "PRINT_WIDTH_IN",
           "HALF_WIDTH_IN", "COLORS", "VARIANT_COLORS", "STABILITY_STYLE", "OUTCOME_COLORS"]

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
_REGION_COLORS = {"stable": OUTCOME_COLORS["decays"], "bistable": "#fd8d3c", "soft": OUTCOME_COLORS["limit_cycle"],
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


def _wrap(title: str, width_in: float, size_pt: float = 8.0) -> str:
    """A title broken into lines that fit ``width_in`` at ``size_pt`` (about 0.55 em a character)."""
    return "\n".join(textwrap.wrap(title, max(20, int(width_in * 72 / (0.55 * size_pt)))))


def _say(ax, text: str) -> None:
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
        fig.savefig(tmp, dpi=DPI, metadata=meta)
        record_checksum(p, tmp.read_bytes())
        os.replace(tmp, p)
    plt.close(fig)


def plot_stability_map(R: np.ndarray, Kc: np.ndarray, data: dict, hopf: Sequence[tuple[float, float]],
                       static: Sequence[tuple[float, float]], title: str, paths: Sequence[str | Path]) -> None:
    """Stable region over (R, Kc) with the Hopf and static boundaries (half page width).

    Parameters
    ----------
    R, Kc : arrays
        Grid axes.
    data : dict
        Output of :func:`cutterdyn.stability.stability_map`.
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
        _say(ax, "stable throughout: no eigenvalue with Re > 0 anywhere on the grid" if finite.max() == 0 else
             f"{int(finite.max())} eigenvalue(s) with Re > 0 everywhere on the grid: no stable region")
    ax.set_xlabel(r"stator resistance $R$ [$\Omega$]")
    ax.set_ylabel(r"linear gain $K_c$ [V s/rad]")
    ax.set_title(_wrap(title, HALF_WIDTH_IN))
    if ax.get_legend_handles_labels()[1]:
        ax.legend(loc="best")
    save_figure(fig, paths)


_LABELS = {"I_d": r"$\Delta I_d$", "I_q": r"$\Delta I_q$", "alpha": r"$\Delta\alpha$",
           "omega1": r"$\Delta\omega_1$", "omega2": r"$\Delta\omega_2$"}


def plot_case(t: np.ndarray, dx: np.ndarray, state_names: Sequence[str], title: str, outcome: str,
              paths: Sequence[str | Path]) -> None:
    """(a) time history of the shaft twist and rotor speed; (b) phase portrait of the
    elastic shaft (twist against twist rate ω1 - ω2), deviations from the equilibrium."""
    names = list(state_names)
    ia, i1, i2 = names.index("alpha"), names.index("omega1"), names.index("omega2")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(PRINT_WIDTH_IN, 2.6))
    ax1.plot(t, dx[ia], lw=0.8, label=_LABELS["alpha"] + " [rad]")
    ax1.plot(t, dx[i1], lw=0.8, label=_LABELS["omega1"] + " [rad/s]", alpha=0.8)
    ax1.set_xlabel("time $t$ [s]")
    ax1.set_ylabel("deviation from equilibrium")
    ax1.set_title("(a) time history")
    ax1.legend()
    ax2.plot(dx[ia], dx[i1] - dx[i2], lw=0.6)
    ax2.set_xlabel(r"shaft twist $\Delta\alpha$ [rad]")
    ax2.set_ylabel(r"twist rate $\Delta(\omega_1-\omega_2)$ [rad/s]")
    ax2.set_title("(b) phase diagram")
    fig.suptitle(_wrap(f"{title} — outcome: {outcome}", PRINT_WIDTH_IN))
    save_figure(fig, paths)


__all__.append("plot_case")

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
        _say(ax, "no branch in the R range")
    elif not bifurcates:
        kinds = [("stable throughout" if all(b["stable"]) else "unstable throughout" if not any(b["stable"])
                  else "stable in part") for b in panel["branches"]]
        _say(ax, "no bifurcation in the R range: " + ", ".join(
            f"{kinds.count(k)} equilibrium branch{'es' if kinds.count(k) > 1 else ''} {k}"
            for k in ("stable throughout", "unstable throughout", "stable in part") if k in kinds))
        ax.set_yticks([0.0])
    ax.set_title(panel["label"], color=VARIANT_COLORS.get(panel.get("variant"), "k"))
    ax.set_xlabel(r"$R$ [$\Omega$]")
    ax.set_ylabel(r"amplitude of $\omega_1$ [rad/s]")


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
        ``{"label", "variant", "branches": [{"kind", "R", "amplitude", "stable"}], "special": [{"type", "R",
        "amplitude"}], "normal_form": [(label, R, amplitude)], "simulated": [(label, R, amplitude)]}``.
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
        _say(axes[0, 0], "nothing to draw: no Hopf point and no equilibrium branch")
    for ax, panel in zip(axes.ravel(), panels):
        _diagram_panel(ax, panel)
    _diagram_legend(fig)
    fig.suptitle(title)
    save_figure(fig, paths, rect=(0, 0.6 / (panel_height * rows + 0.6), 1, 1))


__all__.append("plot_bifurcation_diagram")


def plot_chi_sweep(chi: np.ndarray, claims: Sequence[str], holds: np.ndarray, title: str,
                   paths: Sequence[str | Path]) -> None:
    """Which figure claims hold at which chi (black: holds), with the chi where all do."""
    fig, ax = plt.subplots(figsize=(PRINT_WIDTH_IN, 0.18 * len(claims) + 1.0))
    H = np.asarray(holds, dtype=float)
    ax.imshow(H, aspect="auto", cmap="Greys", vmin=0, vmax=1, interpolation="nearest",
              extent=(chi[0], chi[-1], len(claims) - 0.5, -0.5))
    ax.set_yticks(range(len(claims)), claims)
    ax.set_xlabel(r"quadratic friction coefficient $\chi$ [N m s$^2$/rad$^2$]")
    all_hold = np.all(H > 0.5, axis=0)
    ax.set_title(title + (": all hold at some chi (black: holds)" if all_hold.any()
                          else ": no chi makes all hold (black: holds)"))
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
    ax.set_title(_wrap(title, PRINT_WIDTH_IN))
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=4, frameon=False)
    save_figure(fig, paths, rect=(0, 0.35 / (0.2 * len(sets) + 1.3), 1, 1))  # room for the legend (0.35 in)


__all__.append("plot_chi_claims")


def plot_basins(a: np.ndarray, b: np.ndarray, outcomes: np.ndarray, cycles: Sequence[dict], marks: dict,
                title: str, paths: Sequence[str | Path]) -> None:
    """Outcome of each initial condition on the slice, with cycles and marked points (half page width).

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
        _say(ax, f"every initial condition on the slice: {present[0].replace('_', ' ')}")
    ax.set_xlabel(r"$a$ along $(1,\dots,1)/\sqrt{n}$ (paper's initial conditions)")
    ax.set_ylabel(r"$b$ along the least stable eigenvector")
    ax.set_title(_wrap(title, HALF_WIDTH_IN))
    ax.legend(loc="upper right", framealpha=0.85)
    save_figure(fig, paths)


__all__.append("plot_basins")


def plot_design_chart(chart: dict, title: str, paths: Sequence[str | Path], to_x=None, xlabel: str | None = None,
                      marks: Sequence[tuple[str, float, float]] = (), ylabel: str = r"$K_n$") -> None:
    """The controller design chart: regions over (R, Kn), or over (winding temperature, Kn)
    with ``to_x`` mapping R to the temperature, in the whole window and zoomed on R0*.

    Parameters
    ----------
    chart : dict
        ``regions`` (rows with Kn, R_from, R_to, label), ``Kn_grid``, ``R0``, ``other_lines``
        [(type, R)], ``lpc`` (rows with Kn, R), ``bautin`` (rows with Kn, R), ``R_window``,
        and ``hopf_line`` (rows with R, Kn) where the Hopf curve is not the line R = R0.
        A relabelled chart (another pair of parameters in the places R and Kn) passes its
        axis labels.
    marks : sequence of (label, R, Kn)
        The paper's cases.
    """
    relabelled = xlabel is not None and to_x is None   # another parameter than R on the x axis
    to_x = to_x or (lambda r: r)
    fig, axes = plt.subplots(1, 2, figsize=(PRINT_WIDTH_IN, 3.6))
    if chart.get("R0") is None:
        for ax in axes:
            ax.axis("off")
        _say(axes[0], "no Hopf point of the operating equilibrium in the R window: no chart")
        save_figure(fig, paths)
        return
    Kn = np.asarray(chart["Kn_grid"], dtype=float)
    edges = np.concatenate([[Kn[0]], 0.5 * (Kn[1:] + Kn[:-1]), [Kn[-1]]]) if Kn.size > 1 else np.array([Kn[0], Kn[0] + 1])
    R0 = chart["R0"]
    lo, hi = chart["R_window"]
    near = [v for _, v in chart["other_lines"] if abs(v - R0) < 0.05 * R0] + [f["R"] for f in chart["lpc"]]
    zlo, zhi = min([R0] + near) - 0.004 * R0, max([R0] + near) + 0.004 * R0
    for ax, (a, b) in zip(axes, ((lo, hi), (zlo, zhi))):
        for r in chart["regions"]:
            j = int(np.argmin(np.abs(Kn - r["Kn"])))
            x0, x1 = to_x(max(r["R_from"], a)), to_x(min(r["R_to"], b))
            if x1 > x0:
                ax.fill_between([x0, x1], edges[j], edges[j + 1], color=_REGION_COLORS[r["label"]], lw=0)
        if chart.get("hopf_line"):
            ax.plot([to_x(h["R"]) for h in chart["hopf_line"]], [h["Kn"] for h in chart["hopf_line"]], "-",
                    color=COLORS["hopf"], lw=1.2)
        else:
            ax.axvline(to_x(R0), color=COLORS["hopf"], lw=1.2)
        for kind, v in ([] if chart.get("hopf_line") else chart["other_lines"]):
            if a <= v <= b:
                ax.axvline(to_x(v), color=COLORS["static"] if kind == "BP" else COLORS["hopf"], lw=1.0, ls="--")
        for sp_ in chart.get("special_at", []):  # where the stepped parameter moves them: one mark per row
            if a <= sp_["R"] <= b:
                ax.plot(to_x(sp_["R"]), sp_["Kn"], "|", ms=9, mew=1.5,
                        color=COLORS["static"] if sp_["type"] == "BP" else COLORS["hopf"])
        if chart["lpc"]:
            ax.plot([to_x(f["R"]) for f in chart["lpc"]], [f["Kn"] for f in chart["lpc"]], "-",
                    color=COLORS["lpc"], lw=1.2)
        for bt in chart["bautin"]:
            ax.plot(to_x(bt["R"]), bt["Kn"], "o", color="k", ms=5)
        for label, R, k in marks:
            if a <= R <= b:
                ax.plot(to_x(R), k, "k*", ms=7)
                ax.annotate(label, (to_x(R), k), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xlim(to_x(a), to_x(b))
        ax.xaxis.set_major_locator(MaxNLocator(5))  # a narrow zoom's long tick labels would overlap
        ax.set_ylim(edges[0], edges[-1])
        ax.set_xlabel(xlabel or r"$R$ [$\Omega$]")
        ax.set_ylabel(ylabel)
    axes[1].set_title("zoom on the Hopf point" if relabelled else r"zoom on $R_0^*$")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c, label=lab) for lab, c in
               (("equilibrium stable, alone", _REGION_COLORS["stable"]),
                ("bistable: stable equilibrium and stable cycle", _REGION_COLORS["bistable"]),
                ("soft oscillation: stable cycle only", _REGION_COLORS["soft"]),
                ("unstable", _REGION_COLORS["unstable"]))]
    handles += [plt.Line2D([], [], color=COLORS["hopf"], label="Hopf"),
                plt.Line2D([], [], color=COLORS["static"], ls="--", label="static crossing (BP)"),
                plt.Line2D([], [], color=COLORS["lpc"], label="fold of cycles (LPC)"),
                plt.Line2D([], [], color="k", marker="o", ls="", label="Bautin point"),
                plt.Line2D([], [], color="k", marker="*", ls="", label="paper's case")]
    fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False)
    fig.suptitle(title)
    save_figure(fig, paths, rect=(0, 0.2, 1, 1))


__all__.append("plot_design_chart")
