"""Kernel template for :mod:`cutterdyn.batch`: never imported as a module.

:func:`cutterdyn.batch.compile_rhs` writes each model's generated ``rhs(x, p, out)``
followed by this file's text to one module in the cache folder and imports that, so
numba's on-disk cache (``cache=True``) keeps the compiled kernels between processes:
the first job compiles them, every later job of the run loads them.
"""
# ruff: noqa: F821  (``rhs`` is defined by the generated code in front of this text)
import math

import numba
import numpy as np


@numba.njit(cache=True)
def rk4_stages(x, p, h, k1, k2, k3, k4, tmp):
    """The four stages of a classical RK4 step from ``x`` (``x`` itself is not changed)."""
    n = x.shape[0]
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


@numba.njit(parallel=True, cache=True)
def integrate(X0, P, Xeq, t_end, h, bound, window, iw, out):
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
            rk4_stages(x, p, h, k1, k2, k3, k4, tmp)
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


@numba.njit(cache=True)
def trajectory(x0, p, xeq, t_end, h, bound, every, out):
    """RK4 from ``x0``; every ``every`` steps the deviation from ``xeq`` is stored in ``out``.

    Row k holds time ``k * every * h``. Returns the number of rows written and the time
    at which the deviation passed ``bound`` (nan if it never did).
    """
    n = x0.shape[0]
    n_steps = int(math.ceil(t_end / h))
    x = x0.copy()
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    tmp = np.empty(n)
    for i in range(n):
        out[0, i] = x[i] - xeq[i]
    rows = 1
    for s in range(n_steps):
        rk4_stages(x, p, h, k1, k2, k3, k4, tmp)
        dev = 0.0
        for i in range(n):
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            dev = max(dev, abs(x[i] - xeq[i]))
        if (s + 1) % every == 0 and rows < out.shape[0]:
            for i in range(n):
                out[rows, i] = x[i] - xeq[i]
            rows += 1
        if not (dev < bound):
            return rows, (s + 1) * h
    return rows, np.nan
