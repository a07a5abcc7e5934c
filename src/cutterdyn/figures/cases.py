"""A figure case: the time history of each state's deviation and the phase portrait."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .style import PRINT_WIDTH_IN, plt, save_figure, wrap_title

__all__ = ["plot_case", "plot_study_case"]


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
    fig.suptitle(wrap_title(f"{title} — outcome: {outcome}", PRINT_WIDTH_IN))
    save_figure(fig, paths)



def plot_study_case(t: np.ndarray, x: np.ndarray, state_names: Sequence[str], measured: str,
                    phase: Sequence[str], title: str, outcome: str, paths: Sequence[str | Path],
                    labels: Mapping[str, str] | None = None) -> None:
    """A study's case, in its model's own states: (a) the time history of the measured state;
    (b) the phase portrait of the two states ``phase`` over the second half of the time.
    ``labels``: each state's LaTeX name (default, the name as written)."""
    names = list(state_names)
    tex = {s: "$" + (labels or {}).get(s, r"\mathrm{%s}" % s.replace("_", r"\_")) + "$" for s in names}
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(PRINT_WIDTH_IN, 2.6))
    ax1.plot(t, x[names.index(measured)], lw=0.6)
    ax1.set_xlabel("time $t$")
    ax1.set_ylabel(tex[measured])
    ax1.set_title("(a) time history")
    # The last half: the motion it settles into, not the transient that leads there.
    half = slice(len(t) // 2, None)
    ax2.plot(x[names.index(phase[0]), half], x[names.index(phase[1]), half], lw=0.4)
    ax2.set_xlabel(tex[phase[0]])
    ax2.set_ylabel(tex[phase[1]])
    ax2.set_title("(b) phase portrait, second half")
    fig.suptitle(wrap_title(f"{title} — outcome: {outcome}", PRINT_WIDTH_IN))
    save_figure(fig, paths)
