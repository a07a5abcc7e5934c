"""The automatic classification of a trajectory's outcome: ``decays``, ``limit_cycle`` (amplitude
of each state and period, after transients), ``diverges`` or ``other``, from statistics of its
last two windows (the rule every integrator shares); ``chaotic`` where the largest Lyapunov
exponent is positive beyond its error (:func:`cutterdyn.simulation.chaos.classify_chaos`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from .trajectories import SimulationSettings, Trajectory

__all__ = ["OUTCOMES", "Outcome", "classify_statistics", "classify", "envelope_rate"]


OUTCOMES = ("decays", "limit_cycle", "diverges", "chaotic", "other")


@dataclass
class Outcome:
    """The classified outcome of a trajectory."""

    outcome: str
    amplitude: dict = field(default_factory=dict)
    period: float | None = None
    t_diverge: float | None = None
    note: str = ""
    lyapunov: float | None = None        # the largest Lyapunov exponent, where it was computed
    lyapunov_stderr: float | None = None


def _period(t: np.ndarray, y: np.ndarray) -> float | None:
    """Mean period from upward crossings of the mean (linear interpolation)."""
    y = y - y.mean()
    idx = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    if idx.size < 3:
        return None
    tc = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return float(np.mean(np.diff(tc)))


def classify_statistics(t_diverge: float | None, size0: float, r1: float, r2: float, amp1: float, amp2: float,
                        amp_measured: float, period: float | None, settings: SimulationSettings) -> tuple[str, str]:
    """The classification rule, on window statistics (shared by every integrator).

    ``r1``, ``r2``: largest deviation in the last-but-one and last window; ``amp1``,
    ``amp2``: largest half peak-to-peak oscillation there; ``amp_measured``: that of the measured
    state in the last window; ``period`` from its crossings (None if too few).
    The deviation has decayed when it ends below ``decay_tol`` of its start or is still
    shrinking; a cycle when the oscillation is steady to ``cycle_tol``; anything else
    (growing without reaching the bound, settling away from the equilibrium, a steady
    oscillation too slow for the window to time, neither) is ``other``, with a note saying
    which and, where a longer span would decide it, that it would.
    """
    if t_diverge is not None and np.isfinite(t_diverge):
        return "diverges", f"|x - x_eq| passed the bound {settings.bound:g} at t = {t_diverge:.4g}"
    size0 = size0 or 1.0
    if r2 <= settings.decay_tol * size0:
        return "decays", f"deviation fell to {r2 / size0:.3g} of its start"
    steady = abs(amp2 - amp1) <= settings.cycle_tol * max(amp1, 1e-300)
    oscillating = period is not None and np.isfinite(period) and amp_measured > 1e-6 * size0
    if steady and oscillating:
        return "limit_cycle", f"amplitude steady to {abs(amp2 / amp1 - 1):.2g} between the last two windows"
    if r2 < r1 * (1 - settings.cycle_tol):
        return "decays", f"still decaying at the end (last/previous window {r2 / r1:.3g})"
    if not oscillating and amp2 <= 1e-3 * r2:
        return "other", "settles away from the equilibrium"
    if r2 > r1 * (1 + settings.cycle_tol):
        return "other", f"growing without reaching the bound (last/previous window {r2 / r1:.3g})"
    if steady and amp_measured > 1e-6 * size0:
        # A cycle, most likely, but its period is not timed: say what would decide it.
        return "other", ("an oscillation of steady amplitude whose period the last window does not time (too few "
                         "crossings): a longer t_end decides whether it is a limit cycle")
    return "other", (f"neither decaying, growing nor steady (last/previous window {r2 / r1:.3g}, amplitude "
                     f"{amp2 / max(amp1, 1e-300):.3g}): a longer t_end decides")


def classify(traj: Trajectory, state_names: Sequence[str], settings: SimulationSettings,
             measured: str) -> Outcome:
    """Classify a trajectory: ``decays``, ``limit_cycle``, ``diverges`` or ``other``
    (see :func:`classify_statistics` for the rule); the period is that of ``measured``."""
    if traj.t_diverge is not None:
        outcome, note = classify_statistics(traj.t_diverge, 0, 0, 0, 0, 0, 0, None, settings)
        return Outcome(outcome, t_diverge=traj.t_diverge, note=note)
    t, dx = traj.t, traj.dx
    n = t.size
    w = max(10, int(settings.window * n))
    w1, w2 = slice(n - 2 * w, n - w), slice(n - w, n)
    amp = {name: float(0.5 * (dx[i, w2].max() - dx[i, w2].min())) for i, name in enumerate(state_names)}
    amp1 = max(0.5 * (dx[i, w1].max() - dx[i, w1].min()) for i in range(dx.shape[0]))
    iw = list(state_names).index(measured)
    period = _period(t[w2], dx[iw, w2])
    outcome, note = classify_statistics(None, float(np.max(np.abs(dx[:, 0]))), float(np.max(np.abs(dx[:, w1]))),
                                        float(np.max(np.abs(dx[:, w2]))), float(amp1), max(amp.values()),
                                        amp[measured], period, settings)
    return Outcome(outcome, amplitude=amp, period=period, note=note)


def envelope_rate(traj: Trajectory, settings: SimulationSettings) -> float | None:
    """Growth rate [1/s] of the deviation between the last two windows (ln ratio / Δt)."""
    if traj.t_diverge is not None:
        return None
    n = traj.t.size
    w = max(10, int(settings.window * n))
    r1 = np.max(np.abs(traj.dx[:, n - 2 * w:n - w]))
    r2 = np.max(np.abs(traj.dx[:, n - w:]))
    dt = traj.t[n - w] - traj.t[n - 2 * w]
    return float(np.log(r2 / r1) / dt) if r1 > 0 and r2 > 0 and dt > 0 else None
