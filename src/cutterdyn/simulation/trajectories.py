"""One trajectory of a state model by ``solve_ivp`` (DOP853), from a deviation of the equilibrium,
stopped by a terminal event when the deviation passes a bound, never by an overflow or a hang;
and the settings of the simulation stage.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["SimulationSettings", "Trajectory", "simulate"]


@dataclass(frozen=True)
class SimulationSettings:
    """Integration and classification settings (the config's ``simulation`` section)."""

    bound: float = 1.0e3          # |x - x_eq|_inf at which a trajectory has diverged
    h: float = 0.002              # RK4 step of the figure-case trajectories (cutterdyn.simulation.batch)
    rtol: float = 1e-8
    atol: float = 1e-10
    n_out: int = 4000             # output samples per trajectory
    window: float = 0.25          # fraction of the span in each classification window
    cycle_tol: float = 0.02       # relative change of amplitude between windows for a cycle
    decay_tol: float = 0.05       # final deviation / initial below which it has decayed
    max_step: float = np.inf
    chaos_test: bool = False      # test oscillating trajectories for chaos (the largest Lyapunov exponent)

    @classmethod
    def from_config(cls, section: Mapping | None) -> "SimulationSettings":
        s = dict(section or {})
        keys = {"bound", "h", "rtol", "atol", "n_out", "window", "cycle_tol", "decay_tol"}
        kw = {k: (int(v) if k == "n_out" else float(v)) for k, v in s.items() if k in keys}
        return cls(**kw, chaos_test=bool(s.get("chaos_test", False)))


@dataclass
class Trajectory:
    """A simulated trajectory: time, deviations from the equilibrium, divergence time."""

    t: np.ndarray
    dx: np.ndarray              # shape (n_states, n_t)
    t_diverge: float | None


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
