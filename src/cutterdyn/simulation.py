"""Simulation of the figure cases and automatic classification of each outcome.

Initial conditions are deviations from the equilibrium (the paper's [0.1 ...] and
[0.7 ...] vectors are read so). Integration stops by a terminal event when the
deviation passes a bound, never by an overflow or a hang.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["SimulationSettings", "Trajectory", "Outcome", "simulate", "classify", "classify_statistics", "OUTCOMES"]

OUTCOMES = ("decays", "limit_cycle", "diverges", "other")


@dataclass(frozen=True)
class SimulationSettings:
    """Integration and classification settings (the config's ``simulation`` section)."""

    bound: float = 1.0e3          # |x - x_eq|_inf at which a trajectory has diverged
    h: float = 0.002              # RK4 step of the figure-case trajectories (cutterdyn.batch)
    rtol: float = 1e-8
    atol: float = 1e-10
    n_out: int = 4000             # output samples per trajectory
    window: float = 0.25          # fraction of the span in each classification window
    cycle_tol: float = 0.02       # relative change of amplitude between windows for a cycle
    decay_tol: float = 0.05       # final deviation / initial below which it has decayed
    max_step: float = np.inf

    @classmethod
    def from_config(cls, section: Mapping | None) -> "SimulationSettings":
        s = dict(section or {})
        keys = {"bound", "h", "rtol", "atol", "n_out", "window", "cycle_tol", "decay_tol"}
        return cls(**{k: (int(v) if k == "n_out" else float(v)) for k, v in s.items() if k in keys})


@dataclass
class Trajectory:
    """A simulated trajectory: time, deviations from the equilibrium, divergence time."""

    t: np.ndarray
    dx: np.ndarray              # shape (n_states, n_t)
    t_diverge: float | None


@dataclass
class Outcome:
    """The classified outcome of a trajectory."""

    outcome: str
    amplitude: dict = field(default_factory=dict)
    period: float | None = None
    t_diverge: float | None = None
    note: str = ""


def simulate(rhs: Callable[[np.ndarray], np.ndarray], x_eq: np.ndarray, dx0: Sequence[float], t_end: float,
             settings: SimulationSettings) -> Trajectory:
    """Integrate ``x' = rhs(x)`` from ``x_eq + dx0`` over ``[0, t_end]``.

    Parameters
    ----------
    rhs : callable
        ``x -> f(x)``.
    x_eq : array
        The equilibrium the deviations are taken from.
    dx0 : sequence
        Initial deviation.
    t_end : float
    settings : SimulationSettings
    """
    x_eq = np.asarray(x_eq, dtype=float)
    bound = settings.bound

    def event(t, x):
        return bound - np.max(np.abs(x - x_eq))

    event.terminal = True
    event.direction = -1
    with np.errstate(over="ignore", invalid="ignore"):
        sol = solve_ivp(lambda t, x: rhs(x), (0.0, t_end), x_eq + np.asarray(dx0, dtype=float), method="DOP853",
                        rtol=settings.rtol, atol=settings.atol, events=event, dense_output=True,
                        max_step=settings.max_step)
    if sol.status == -1:
        raise RuntimeError(f"integration failed: {sol.message}")
    t_stop = float(sol.t[-1])
    t_div = float(sol.t_events[0][0]) if sol.t_events[0].size else None
    t = np.linspace(0.0, t_stop, settings.n_out)
    return Trajectory(t=t, dx=sol.sol(t) - x_eq[:, None], t_diverge=t_div)


def _period(t: np.ndarray, y: np.ndarray) -> float | None:
    """Mean period from upward crossings of the mean (linear interpolation)."""
    y = y - y.mean()
    idx = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    if idx.size < 3:
        return None
    tc = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return float(np.mean(np.diff(tc)))


def classify_statistics(t_diverge: float | None, size0: float, r1: float, r2: float, amp1: float, amp2: float,
                        amp_w1: float, period: float | None, settings: SimulationSettings) -> tuple[str, str]:
    """The classification rule, on window statistics (shared by every integrator).

    ``r1``, ``r2``: largest deviation in the last-but-one and last window; ``amp1``,
    ``amp2``: largest half peak-to-peak oscillation there; ``amp_w1``: that of omega1
    in the last window; ``period`` from omega1's crossings (None if too few).
    The deviation has decayed when it ends below ``decay_tol`` of its start or is still
    shrinking; a cycle when the oscillation is steady to ``cycle_tol``; anything else
    (growing without reaching the bound, settling away from the equilibrium) is
    ``other``, with a note saying which.
    """
    if t_diverge is not None and np.isfinite(t_diverge):
        return "diverges", f"|x - x_eq| passed the bound {settings.bound:g} at t = {t_diverge:.4g}"
    size0 = size0 or 1.0
    if r2 <= settings.decay_tol * size0:
        return "decays", f"deviation fell to {r2 / size0:.3g} of its start"
    steady = abs(amp2 - amp1) <= settings.cycle_tol * max(amp1, 1e-300)
    oscillating = period is not None and np.isfinite(period) and amp_w1 > 1e-6 * size0
    if steady and oscillating:
        return "limit_cycle", f"amplitude steady to {abs(amp2 / amp1 - 1):.2g} between the last two windows"
    if r2 < r1 * (1 - settings.cycle_tol):
        return "decays", f"still decaying at the end (last/previous window {r2 / r1:.3g})"
    if not oscillating and amp2 <= 1e-3 * r2:
        return "other", "settles away from the equilibrium"
    return "other", f"growing without reaching the bound (last/previous window {r2 / r1:.3g})"


def classify(traj: Trajectory, state_names: Sequence[str], settings: SimulationSettings) -> Outcome:
    """Classify a trajectory: ``decays``, ``limit_cycle``, ``diverges`` or ``other``
    (see :func:`classify_statistics` for the rule)."""
    if traj.t_diverge is not None:
        outcome, note = classify_statistics(traj.t_diverge, 0, 0, 0, 0, 0, 0, None, settings)
        return Outcome(outcome, t_diverge=traj.t_diverge, note=note)
    t, dx = traj.t, traj.dx
    n = t.size
    w = max(10, int(settings.window * n))
    w1, w2 = slice(n - 2 * w, n - w), slice(n - w, n)
    amp = {name: float(0.5 * (dx[i, w2].max() - dx[i, w2].min())) for i, name in enumerate(state_names)}
    amp1 = max(0.5 * (dx[i, w1].max() - dx[i, w1].min()) for i in range(dx.shape[0]))
    iw = list(state_names).index("omega1")
    period = _period(t[w2], dx[iw, w2])
    outcome, note = classify_statistics(None, float(np.max(np.abs(dx[:, 0]))), float(np.max(np.abs(dx[:, w1]))),
                                        float(np.max(np.abs(dx[:, w2]))), float(amp1), max(amp.values()),
                                        amp["omega1"], period, settings)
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


@dataclass(frozen=True)
class Case:
    """One figure case: system, gains, R, initial deviation, time span."""

    name: str
    figure: int | None
    system: str
    R: float
    Kc: float
    Kn: float
    x0: tuple
    t_end: float
    caption: str = ""

    @classmethod
    def from_config(cls, name: str, c: Mapping, n_states: int, default_t_end: float, n_extra: int = 0) -> "Case":
        """A case from its config entry; ``n_states`` counts the system's own states, and
        ``n_extra`` a controller law's, which start at their equilibrium (deviation 0)."""
        x0 = c["x0"]
        x0 = tuple([float(x0)] * n_states) if isinstance(x0, (int, float)) else tuple(float(v) for v in x0)
        if len(x0) != n_states:
            raise ValueError(f"case {name}: x0 has {len(x0)} entries, the {c['system']} system {n_states} states")
        x0 += (0.0,) * n_extra
        return cls(name=name, figure=c.get("figure"), system=c["system"], R=float(c["R"]),
                   Kc=float(c.get("Kc", 0.0)), Kn=float(c.get("Kn", 0.0)), x0=x0,
                   t_end=float(c.get("t_end", default_t_end)), caption=c.get("caption", ""))


__all__ += ["envelope_rate", "Case"]
