"""Figures, written reproducibly (no timestamps; fixed SVG ids) as PNG and SVG."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .io import record_checksum  # noqa: E402

__all__ = ["save_figure", "plot_stability_map"]

plt.rcParams["svg.hashsalt"] = "cutterdyn"


def save_figure(fig, paths: Sequence[str | Path], rect: tuple | None = None) -> None:
    """Save a figure to each path (format from the suffix) without run-dependent metadata;
    ``rect`` is the area the layout fills (room for a figure legend below it)."""
    # Laid out once here; bbox_inches="tight" would draw the figure again for every file.
    fig.tight_layout(**({"rect": rect} if rect else {}))
    for p in paths:
        p = Path(p)
        meta = {"Date": None} if p.suffix == ".svg" else {"Software": None}
        # Saved under a temporary name and renamed, so an interrupted run leaves no half figure.
        tmp = p.with_name(p.name + ".tmp" + p.suffix)
        fig.savefig(tmp, dpi=120, metadata=meta)
        record_checksum(p, tmp.read_bytes())
        os.replace(tmp, p)
    plt.close(fig)


def plot_stability_map(R: np.ndarray, Kc: np.ndarray, data: dict, hopf: Sequence[tuple[float, float]],
                       static: Sequence[tuple[float, float]], title: str, paths: Sequence[str | Path]) -> None:
    """Stable region over (R, Kc) with the Hopf and static boundaries.

    Parameters
    ----------
    R, Kc : arrays
        Grid axes.
    data : dict
        Output of :func:`cutterdyn.stability.stability_map`.
    hopf, static : sequence of (R0, Kc)
        Located crossings, drawn as markers.
    """
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    n_uns = np.asarray(data["n_unstable"])
    levels = np.arange(-0.5, max(1, np.nanmax(n_uns) if np.isfinite(n_uns).any() else 1) + 1.5)
    cs = ax.contourf(R, Kc, n_uns, levels=levels, cmap="Greys", alpha=0.55)
    cb = fig.colorbar(cs, ax=ax, ticks=np.arange(0, levels[-1]))
    cb.set_label("eigenvalues with Re > 0")
    for key, style, label in (("delta_crit", "-", r"$\Delta_{n-1}=0$"), ("p_last", "--", r"$p_n=0$")):
        z = np.asarray(data[key])
        if np.isfinite(z).any() and np.nanmin(z) < 0 < np.nanmax(z):
            ax.contour(R, Kc, z, levels=[0.0], colors="k", linestyles=style, linewidths=1.2)
            ax.plot([], [], "k" + style, label=label)
    if hopf:
        ax.plot(*zip(*hopf), "o", color="tab:red", label="Hopf point (loses stability)")
    if static:
        ax.plot(*zip(*static), "s", color="tab:blue", label="static crossing")
    ax.set_xlabel(r"stator resistance $R$ [$\Omega$]")
    ax.set_ylabel(r"linear feedback gain $K_c$ [V s/rad]")
    ax.set_title(title, fontsize=10)
    if ax.get_legend_handles_labels()[1]:
        ax.legend(fontsize=8, loc="best")
    save_figure(fig, paths)


_UNITS = {"I_d": "A", "I_q": "A", "alpha": "rad", "omega1": "rad/s", "omega2": "rad/s"}
_LABELS = {"I_d": r"$\Delta I_d$", "I_q": r"$\Delta I_q$", "alpha": r"$\Delta\alpha$",
           "omega1": r"$\Delta\omega_1$", "omega2": r"$\Delta\omega_2$"}


def plot_case(t: np.ndarray, dx: np.ndarray, state_names: Sequence[str], title: str, outcome: str,
              paths: Sequence[str | Path]) -> None:
    """(a) time history of the shaft twist and rotor speed; (b) phase portrait of the
    elastic shaft (twist against twist rate ω1 - ω2), deviations from the equilibrium."""
    names = list(state_names)
    ia, i1, i2 = names.index("alpha"), names.index("omega1"), names.index("omega2")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.0, 3.4))
    ax1.plot(t, dx[ia], lw=0.8, label=_LABELS["alpha"] + " [rad]")
    ax1.plot(t, dx[i1], lw=0.8, label=_LABELS["omega1"] + " [rad/s]", alpha=0.8)
    ax1.set_xlabel("time $t$ [s]")
    ax1.set_ylabel("deviation from equilibrium")
    ax1.set_title("(a) time history", fontsize=9)
    ax1.legend(fontsize=7)
    ax2.plot(dx[ia], dx[i1] - dx[i2], lw=0.6)
    ax2.set_xlabel(r"shaft twist $\Delta\alpha$ [rad]")
    ax2.set_ylabel(r"twist rate $\Delta(\omega_1-\omega_2)$ [rad/s]")
    ax2.set_title("(b) phase diagram", fontsize=9)
    fig.suptitle(f"{title} — outcome: {outcome}", fontsize=9)
    save_figure(fig, paths)


__all__.append("plot_case")


def plot_bifurcation_diagram(panels: Sequence[dict], title: str, paths: Sequence[str | Path]) -> None:
    """The whole one-parameter picture, one panel per system and gains: amplitude of ω1
    against R, equilibria at amplitude 0, cycles solid where stable and dashed where not,
    special points marked and labelled. A panel (or a figure) with nothing to draw says so.

    Parameters
    ----------
    panels : sequence of dict
        ``{"label", "branches": [{"kind", "R", "amplitude", "stable"}], "special": [{"type", "R",
        "amplitude"}], "normal_form": [(label, R, amplitude)], "simulated": [(label, R, amplitude)]}``.
    """
    n = max(1, len(panels))
    cols = 2 if n > 1 else 1
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.6, 2.9 * rows), squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    if not panels:
        ax = axes[0, 0]
        ax.axis("off")
        ax.text(0.5, 0.5, "nothing to draw: no Hopf point and no equilibrium branch", ha="center", va="center",
                fontsize=9, transform=ax.transAxes)
    marks = {"HB": ("s", "tab:red"), "LP": ("D", "tab:purple"), "BP": ("^", "tab:brown"), "LPC": ("v", "k"),
             "PD": ("P", "tab:orange"), "NS": ("*", "tab:cyan"), "BPC": ("X", "tab:pink")}
    for ax, panel in zip(axes.ravel(), panels):
        drawn = False
        for b in panel["branches"]:
            R, A, st = np.asarray(b["R"]), np.asarray(b["amplitude"]), np.asarray(b["stable"], dtype=bool)
            color = "tab:green" if b["kind"] == "equilibrium" else "tab:blue"
            for mask, ls in ((st, "-"), (~st, "--")):
                ax.plot(R, np.where(mask, A, np.nan), ls, color=color, lw=1.2)
            drawn = drawn or R.size > 0
        offsets = [(3, 3), (3, -9), (-15, 3), (-15, -9)]  # close points' labels apart
        for k, sp in enumerate(sp_ for sp_ in panel["special"] if sp_["type"] in marks):
            m, c = marks[sp["type"]]
            ax.plot(sp["R"], sp["amplitude"], m, color=c, ms=5, mec="k", mew=0.4)
            ax.annotate(sp["type"], (sp["R"], sp["amplitude"]), fontsize=7, xytext=offsets[k % len(offsets)],
                        textcoords="offset points")
        for label, R, A in panel.get("normal_form", []):
            ax.plot(R, A, ":", color="0.3", lw=1.0)
        for label, R, A in panel.get("simulated", []):
            ax.plot(R, A, "k*", ms=7)
        if not drawn:
            ax.text(0.5, 0.5, "no branch in the R range", ha="center", va="center", fontsize=8,
                    transform=ax.transAxes)
        ax.set_title(panel["label"], fontsize=8)
        ax.set_xlabel(r"$R$ [$\Omega$]", fontsize=8)
        ax.set_ylabel(r"amplitude of $\omega_1$ [rad/s]", fontsize=8)
        ax.tick_params(labelsize=7)
    handles = [plt.Line2D([], [], color="tab:green", ls="-", label="equilibrium, stable"),
               plt.Line2D([], [], color="tab:green", ls="--", label="equilibrium, unstable"),
               plt.Line2D([], [], color="tab:blue", ls="-", label="cycle, stable"),
               plt.Line2D([], [], color="tab:blue", ls="--", label="cycle, unstable"),
               plt.Line2D([], [], color="k", marker="*", ls="", label="direct simulation"),
               plt.Line2D([], [], color="0.3", ls=":", label="normal form")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=7, frameon=False)
    fig.suptitle(title, fontsize=9)
    save_figure(fig, paths, rect=(0, 0.07, 1, 0.96))


__all__.append("plot_bifurcation_diagram")


def plot_chi_sweep(chi: np.ndarray, claims: Sequence[str], holds: np.ndarray, title: str,
                   paths: Sequence[str | Path]) -> None:
    """Which figure claims hold at which chi (black: holds), with the chi where all do."""
    fig, ax = plt.subplots(figsize=(7.0, 0.35 * len(claims) + 1.6))
    H = np.asarray(holds, dtype=float)
    ax.imshow(H, aspect="auto", cmap="Greys", vmin=0, vmax=1, interpolation="nearest",
              extent=(chi[0], chi[-1], len(claims) - 0.5, -0.5))
    ax.set_yticks(range(len(claims)), claims, fontsize=8)
    ax.set_xlabel(r"quadratic friction coefficient $\chi$ [N m s$^2$/rad$^2$]")
    all_hold = np.all(H > 0.5, axis=0)
    ax.set_title(title + (": all hold at some chi" if all_hold.any() else ": no chi makes all hold"), fontsize=9)
    save_figure(fig, paths)


__all__.append("plot_chi_sweep")


def plot_basins(a: np.ndarray, b: np.ndarray, outcomes: np.ndarray, cycles: Sequence[dict], marks: dict,
                title: str, paths: Sequence[str | Path]) -> None:
    """Outcome of each initial condition on the slice, with cycles and marked points."""
    from matplotlib.colors import ListedColormap

    cats = ["decays", "limit_cycle", "diverges", "other"]
    code = np.vectorize(lambda o: cats.index(o))(outcomes)
    fig, ax = plt.subplots(figsize=(6.0, 4.8))
    cmap = ListedColormap(["#ffffff", "#9ecae1", "#525252", "#fdae6b"])
    ax.pcolormesh(a, b, code, cmap=cmap, vmin=-0.5, vmax=3.5, shading="nearest")
    for k, c in enumerate(cats):
        ax.plot([], [], "s", color=cmap(k), mec="k", label=c)
    for c in cycles:
        ax.plot(c["a"], c["b"], "-" if c["stable"] else "--", color="tab:red", lw=1.5)
        ax.plot([], [], "-" if c["stable"] else "--", color="tab:red",
                label="stable cycle" if c["stable"] else "unstable cycle (continuation)")
    for label, (x, y) in marks.items():
        ax.plot(x, y, "k*", ms=10)
        ax.annotate(label, (x, y), fontsize=8, xytext=(4, 4), textcoords="offset points")
    ax.set_xlabel(r"$a$: along $(1,\dots,1)/\sqrt{n}$ (the paper's initial conditions)")
    ax.set_ylabel(r"$b$: along the least stable eigenvector")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    save_figure(fig, paths)


__all__.append("plot_basins")


_REGION_COLORS = {"stable": "#c7e9c0", "bistable": "#fd8d3c", "soft": "#9ecae1", "unstable": "#bdbdbd"}


def plot_design_chart(chart: dict, title: str, paths: Sequence[str | Path], to_x=None, xlabel: str | None = None,
                      marks: Sequence[tuple[str, float, float]] = ()) -> None:
    """The controller design chart: regions over (R, Kn), or over (winding temperature, Kn)
    with ``to_x`` mapping R to the temperature, in the whole window and zoomed on R0*.

    Parameters
    ----------
    chart : dict
        ``regions`` (rows with Kn, R_from, R_to, label), ``Kn_grid``, ``R0``, ``other_lines``
        [(type, R)], ``lpc`` (rows with Kn, R), ``bautin`` (rows with Kn, R), ``R_window``.
    marks : sequence of (label, R, Kn)
        The paper's cases.
    """
    to_x = to_x or (lambda r: r)
    fig, axes = plt.subplots(1, 2, figsize=(6.8, 3.4))
    if chart.get("R0") is None:
        for ax in axes:
            ax.axis("off")
        axes[0].text(0.5, 0.5, "no Hopf point of the operating equilibrium in the R window: no chart",
                     ha="center", va="center", fontsize=9, transform=axes[0].transAxes)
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
        ax.axvline(to_x(R0), color="tab:red", lw=1.2)
        for kind, v in chart["other_lines"]:
            if a <= v <= b:
                ax.axvline(to_x(v), color="tab:brown" if kind == "BP" else "tab:red", lw=1.0, ls="--")
        if chart["lpc"]:
            ax.plot([to_x(f["R"]) for f in chart["lpc"]], [f["Kn"] for f in chart["lpc"]], "k-", lw=1.2)
        for bt in chart["bautin"]:
            ax.plot(to_x(bt["R"]), bt["Kn"], "o", color="k", ms=5)
        for label, R, k in marks:
            if a <= R <= b:
                ax.plot(to_x(R), k, "k*", ms=7)
                ax.annotate(label, (to_x(R), k), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xlim(to_x(a), to_x(b))
        ax.set_ylim(edges[0], edges[-1])
        ax.set_xlabel(xlabel or r"$R$ [$\Omega$]", fontsize=8)
        ax.set_ylabel(r"$K_n$", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[1].set_title(r"zoom on $R_0^*$", fontsize=8)
    handles = [plt.Rectangle((0, 0), 1, 1, color=c, label=lab) for lab, c in
               (("equilibrium stable, alone", _REGION_COLORS["stable"]),
                ("bistable: stable equilibrium and stable cycle", _REGION_COLORS["bistable"]),
                ("soft oscillation: stable cycle only", _REGION_COLORS["soft"]),
                ("unstable", _REGION_COLORS["unstable"]))]
    handles += [plt.Line2D([], [], color="tab:red", label="Hopf"), plt.Line2D([], [], color="tab:brown", ls="--",
                                                                              label="static crossing (BP)"),
                plt.Line2D([], [], color="k", label="fold of cycles (LPC)"),
                plt.Line2D([], [], color="k", marker="o", ls="", label="Bautin point"),
                plt.Line2D([], [], color="k", marker="*", ls="", label="paper's case")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=6.5, frameon=False)
    fig.suptitle(title, fontsize=9)
    save_figure(fig, paths, rect=(0, 0.2, 1, 0.94))


__all__.append("plot_design_chart")
