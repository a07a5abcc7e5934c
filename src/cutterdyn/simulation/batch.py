"""Fast batched integration: the symbolic right-hand side compiled with numba, and many
trajectories integrated at once in parallel, each reduced on the fly to the window
statistics the outcome classification needs.

Fixed-step classical Runge–Kutta (RK4): the step is chosen for the model's fastest
eigenvalue, and its accuracy is measured against a tight ``solve_ivp`` reference in
``benchmarks/bench_simulate.py``. A trajectory stops when its deviation passes the
bound, as in :func:`cutterdyn.simulation.trajectories.simulate`, and when it has decayed to 1e-12 of
its initial deviation (then classified ``decays``).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .trajectories import Trajectory

__all__ = ["BatchStats", "BATCH_RTOL", "integrate_batch", "stable_step", "integrate_trajectory"]


class BatchStats:
    """Per-trajectory statistics (arrays of length N) from :func:`integrate_batch`."""

    def __init__(self, raw: np.ndarray, names: tuple[str, ...]):
        self.raw = raw
        self.names = names

    def __getattr__(self, name):
        if name in ("raw", "names"):
            raise AttributeError(name)
        return self.raw[:, self.names.index(name)]


_FIELDS = ("t_diverge", "size0", "r1", "r2", "amp1", "amp2", "amp_measured", "period", "n_cross")


#: Relative tolerance of :func:`integrate_batch` on the deviation from the equilibrium.
BATCH_RTOL = 1e-7


def integrate_batch(rhs: Callable, X0: np.ndarray, P: np.ndarray, Xeq: np.ndarray, t_end: float,
                    bound: float, window: float, i_measured: int, rtol: float = BATCH_RTOL) -> BatchStats:
    """Integrate N trajectories in parallel and return their classification statistics.

    The Dormand–Prince 5(4) pair with error control on the deviation from the equilibrium
    (relative ``rtol``, absolute 1e-12 of the initial deviation); extrema and crossings come
    from each step's Hermite interpolant.

    Parameters
    ----------
    rhs : compiled function from :func:`compile_rhs`
    X0, Xeq : arrays (N, n)
        Initial states and the equilibria deviations are taken from.
    P : array (N, n_params)
    t_end, bound, window : float
    i_measured : int
        Index of the measured state (for the amplitude and period).
    rtol : float
        Relative tolerance on the deviation.

    Returns
    -------
    BatchStats
        ``t_diverge`` (nan where none), ``size0``, ``r1``/``r2`` (largest deviation in the
        last two windows), ``amp1``/``amp2`` (largest half peak-to-peak), ``amp_measured``,
        ``period``, ``n_cross``.
    """
    if not (0.0 < rtol < 1.0):
        raise ValueError(f"integrate_batch: rtol = {rtol!r} must lie in (0, 1)")
    X0 = np.ascontiguousarray(X0, dtype=np.float64)
    P = np.ascontiguousarray(P, dtype=np.float64)
    Xeq = np.ascontiguousarray(Xeq, dtype=np.float64)
    out = np.empty((X0.shape[0], len(_FIELDS)))
    rhs.integrate(X0, P, Xeq, float(t_end), float(rtol), float(bound), float(window), int(i_measured), out)
    return BatchStats(out, _FIELDS)


def stable_step(jacobian: np.ndarray, h: float) -> float:
    """The RK4 step to use near an equilibrium: ``h``, or less where the fastest
    eigenvalue would make it inaccurate (``h |lambda|_max <= 0.5``, well inside RK4's
    stability limit of about 2.8)."""
    rho = float(np.max(np.abs(np.linalg.eigvals(jacobian)))) if jacobian.size else 0.0
    return min(float(h), 0.5 / rho) if rho > 0 else float(h)


def integrate_trajectory(rhs: Callable, x0: np.ndarray, p: np.ndarray, x_eq: np.ndarray, t_end: float,
                         h: float, bound: float, n_out: int) -> Trajectory:
    """Integrate one trajectory (RK4, fixed step ``h``) and sample it about ``n_out`` times.

    Parameters
    ----------
    rhs : compiled function from :func:`compile_rhs`
    x0, x_eq : arrays (n,)
        Initial state and the equilibrium the deviations are taken from.
    p : array (n_params,)
    t_end, h, bound : float
        Span, step, and the deviation at which the trajectory has diverged (it stops).
    n_out : int
        Approximate number of samples.
    """
    args = tuple(np.ascontiguousarray(a, dtype=float) for a in (x0, p, x_eq))  # the kernel's exact types
    span = float(t_end)
    while True:
        n_steps = int(np.ceil(span / h))
        every = max(1, n_steps // n_out)
        out = np.empty((n_steps // every + 1, len(x0)))
        rows, t_div = rhs.trajectory(*args, span, float(h), float(bound), int(every), out)
        # A trajectory that diverged early is integrated again up to its divergence, so
        # that it too is sampled about n_out times (same steps, so the same states).
        if np.isnan(t_div) or rows >= n_out // 2 or every == 1:
            break
        span = float(t_div) + float(h)  # one step past it, so it diverges again
    t = np.arange(rows) * every * h
    return Trajectory(t=t, dx=out[:rows].T.copy(), t_diverge=None if np.isnan(t_div) else float(t_div))
