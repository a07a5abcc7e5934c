"""Fast batched integration: the symbolic right-hand side compiled with numba, and many
trajectories integrated at once in parallel, each reduced on the fly to the window
statistics the outcome classification needs.

Fixed-step classical Runge–Kutta (RK4): the step is chosen for the model's fastest
eigenvalue, and its accuracy is measured against a tight ``solve_ivp`` reference in
``benchmarks/bench_simulate.py``. A trajectory stops when its deviation passes the
bound, as in :func:`cutterdyn.simulation.simulate`, and when it has decayed to 1e-12 of
its initial deviation (then classified ``decays``).
"""

from __future__ import annotations

import math
from typing import Callable

import numba
import numpy as np
import sympy as sp

from .model import StateModel

__all__ = ["compile_rhs", "integrate_batch", "BatchStats"]


def compile_rhs(model: StateModel) -> Callable:
    """Generate ``rhs(x, p, out)`` from the symbolic model and compile it with numba.

    The expressions go through common-subexpression elimination and sympy's Python
    code printer; the source is kept on the function as ``__source__`` for audit.
    """
    x, p = model.states, model.parameters
    subs, exprs = sp.cse(list(model.rhs), symbols=sp.numbered_symbols("c_"))
    lines = ["def rhs(x, p, out):"]
    lines += [f"    {s} = x[{i}]" for i, s in enumerate(x)]
    lines += [f"    {s} = p[{i}]" for i, s in enumerate(p)]
    lines += [f"    {s} = {sp.pycode(e)}" for s, e in subs]
    lines += [f"    out[{i}] = {sp.pycode(e)}" for i, e in enumerate(exprs)]
    src = "\n".join(lines) + "\n"
    ns: dict = {"math": math}
    exec(compile(src, f"<cutterdyn rhs {model.variant} {model.system}>", "exec"), ns)
    fn = numba.njit(cache=False, fastmath=False)(ns["rhs"])
    fn.__source__ = src
    return fn


class BatchStats:
    """Per-trajectory statistics (arrays of length N) from :func:`integrate_batch`."""

    def __init__(self, raw: np.ndarray, names: tuple[str, ...]):
        self.raw = raw
        self.names = names

    def __getattr__(self, name):
        if name in ("raw", "names"):
            raise AttributeError(name)
        return self.raw[:, self.names.index(name)]


_FIELDS = ("t_diverge", "size0", "r1", "r2", "amp1", "amp2", "amp_w1", "period", "n_cross")


@numba.njit(parallel=True, cache=False)
def _integrate(rhs, X0, P, Xeq, t_end, h, bound, window, iw, out):
    N, n = X0.shape
    n_steps = int(math.ceil(t_end / h))
    w_steps = max(10, int(window * n_steps))
    s1, s2 = n_steps - 2 * w_steps, n_steps - w_steps
    for k in numba.prange(N):
        x = X0[k].copy()
        p = P[k]
        xe = Xeq[k]
        k1 = np.empty(n)
        k2 = np.empty(n)
        k3 = np.empty(n)
        k4 = np.empty(n)
        tmp = np.empty(n)
        lo1 = np.full(n, np.inf)
        hi1 = np.full(n, -np.inf)
        lo2 = np.full(n, np.inf)
        hi2 = np.full(n, -np.inf)
        r1 = 0.0
        r2 = 0.0
        t_div = np.nan
        size0 = 0.0
        for i in range(n):
            size0 = max(size0, abs(x[i] - xe[i]))
        prev = x[iw] - xe[iw]
        n_cross = 0
        t_first = np.nan
        t_last = np.nan
        for s in range(n_steps):
            rhs(x, p, k1)
            for i in range(n):
                tmp[i] = x[i] + 0.5 * h * k1[i]
            rhs(tmp, p, k2)
            for i in range(n):
                tmp[i] = x[i] + 0.5 * h * k2[i]
            rhs(tmp, p, k3)
            for i in range(n):
                tmp[i] = x[i] + h * k3[i]
            rhs(tmp, p, k4)
            dev = 0.0
            for i in range(n):
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                d = x[i] - xe[i]
                dev = max(dev, abs(d))
                if s >= s2:
                    lo2[i] = min(lo2[i], d)
                    hi2[i] = max(hi2[i], d)
                elif s >= s1:
                    lo1[i] = min(lo1[i], d)
                    hi1[i] = max(hi1[i], d)
            if not (dev < bound):
                t_div = (s + 1) * h
                break
            if dev < 1e-12 * size0:
                # Decayed beyond doubt; going on would only reach subnormal floats, which
                # are slow on most processors.
                r1 = dev
                r2 = dev
                break
            if s >= s2:
                r2 = max(r2, dev)
            elif s >= s1:
                r1 = max(r1, dev)
            # Upward crossings of omega1's deviation in the last window give the period
            # (the mean is near zero there for a cycle about the equilibrium).
            cur = x[iw] - xe[iw]
            if s >= s2 and prev < 0.0 <= cur:
                tc = s * h + h * (-prev) / (cur - prev)
                if n_cross == 0:
                    t_first = tc
                t_last = tc
                n_cross += 1
            prev = cur
        amp1 = 0.0
        amp2 = 0.0
        for i in range(n):
            if hi1[i] > lo1[i]:
                amp1 = max(amp1, 0.5 * (hi1[i] - lo1[i]))
            if hi2[i] > lo2[i]:
                amp2 = max(amp2, 0.5 * (hi2[i] - lo2[i]))
        out[k, 0] = t_div
        out[k, 1] = size0
        out[k, 2] = r1
        out[k, 3] = r2
        out[k, 4] = amp1
        out[k, 5] = amp2
        out[k, 6] = 0.5 * (hi2[iw] - lo2[iw]) if hi2[iw] > lo2[iw] else 0.0
        out[k, 7] = (t_last - t_first) / (n_cross - 1) if n_cross >= 3 else np.nan
        out[k, 8] = n_cross


def integrate_batch(rhs: Callable, X0: np.ndarray, P: np.ndarray, Xeq: np.ndarray, t_end: float, h: float,
                    bound: float, window: float, i_omega1: int) -> BatchStats:
    """Integrate N trajectories in parallel (RK4, fixed step ``h``).

    Parameters
    ----------
    rhs : compiled function from :func:`compile_rhs`
    X0, Xeq : arrays (N, n)
        Initial states and the equilibria deviations are taken from.
    P : array (N, n_params)
    t_end, h, bound, window : float
    i_omega1 : int
        Index of omega1 (for the amplitude and period).

    Returns
    -------
    BatchStats
        ``t_diverge`` (nan where none), ``size0``, ``r1``/``r2`` (largest deviation in the
        last two windows), ``amp1``/``amp2`` (largest half peak-to-peak), ``amp_w1``,
        ``period``, ``n_cross``.
    """
    X0 = np.ascontiguousarray(X0, dtype=np.float64)
    P = np.ascontiguousarray(P, dtype=np.float64)
    Xeq = np.ascontiguousarray(Xeq, dtype=np.float64)
    out = np.empty((X0.shape[0], len(_FIELDS)))
    _integrate(rhs, X0, P, Xeq, float(t_end), float(h), float(bound), float(window), int(i_omega1), out)
    return BatchStats(out, _FIELDS)
