"""The integration kernels of :mod:`cutterdyn.simulation.kernels.compiled`, compiled once for every model.

Each kernel takes the model's compiled right-hand side ``rhs(x, p, out)`` as its first
argument, a first-class function of one fixed signature (:data:`RHS`), so numba compiles
each kernel once, not once per model: :mod:`cutterdyn.simulation.kernels.compiled` writes this
file's text to a module in the cache folder and imports it, and numba's on-disk cache
(``cache=True``) keeps the compiled kernels between processes. The explicit signatures compile them when
the module is imported; an argument of another type is a ``TypeError``.
"""
import math

import numba
import numpy as np
from numba import types

_A1 = types.float64[::1]
_A2 = types.float64[:, ::1]
#: The type of a model's ``rhs(x, p, out)`` (and of ``variational(y, p, out)``).
RHS = types.FunctionType(types.void(_A1, _A1, _A1))


@numba.njit(cache=True)
def rk4_stages(rhs, x, p, h, k1, k2, k3, k4, tmp):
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


@numba.njit(types.Tuple((types.int64, types.float64))(RHS, _A1, _A1, _A1, types.float64, types.float64,
                                                      types.float64, types.int64, _A2), cache=True)
def trajectory(rhs, x0, p, xeq, t_end, h, bound, every, out):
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
        rk4_stages(rhs, x, p, h, k1, k2, k3, k4, tmp)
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


# The Dormand-Prince tableau and step as in _shooting.py, written out again: a shared
# numba function for the step (called, or inlined) made this kernel 40 % slower (measured).
_A21 = 1.0 / 5.0
_A31, _A32 = 3.0 / 40.0, 9.0 / 40.0
_A41, _A42, _A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
_A51, _A52, _A53, _A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
_A61, _A62, _A63, _A64, _A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
_B1, _B3, _B4, _B5, _B6 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
_E1, _E3, _E4, _E5, _E6, _E7 = (71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0,
                                22.0 / 525.0, -1.0 / 40.0)
_SUB = 8  # points per step at which the Hermite interpolant is sampled for extrema and crossings


@numba.njit(types.void(RHS, _A2, _A2, _A2, types.float64, types.float64, types.float64, types.float64,
                      types.int64, _A2), cache=True)
def integrate_adaptive(rhs, X0, P, Xeq, t_end, rtol, bound, window, iw, out):
    """Classification statistics of N trajectories, by Dormand–Prince 5(4) with error control.

    ``out`` row k: time of divergence past ``bound`` (nan if none), initial deviation, the
    largest deviation in each of the last two windows (each ``window`` of the span), the
    largest half peak-to-peak over the states in each, the measured state's in the last, its period from
    upward crossings in the last window, and their count.

    The error is measured on the deviation from the equilibrium, relative to itself
    (``rtol``) and to ``1e-12`` of the initial deviation, so a decaying deviation keeps its
    relative accuracy as the fixed step does. Steps end exactly on the two windows'
    boundaries; extrema (located exactly on the cubic Hermite interpolant of each accepted
    step), window maxima and upward crossings (on the interpolant sampled ``_SUB`` times)
    come from the steps in the windows.
    """
    N, n = X0.shape
    W = window * t_end
    t1, t2 = t_end - 2.0 * W, t_end - W
    # One trajectory after another: the pipeline runs as many jobs as there are cores, and a
    # serial loop compiles in a fraction of a parallel one's time (a cold cache pays it).
    for k in range(N):
        x = X0[k].copy()
        p = P[k]
        xe = Xeq[k]
        k1 = np.empty(n)
        k2 = np.empty(n)
        k3 = np.empty(n)
        k4 = np.empty(n)
        k5 = np.empty(n)
        k6 = np.empty(n)
        k7 = np.empty(n)
        z = np.empty(n)
        xn = np.empty(n)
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
        atol = 1e-12 * size0 if size0 > 0.0 else 1e-300
        n_cross = 0
        t_first = np.nan
        t_last = np.nan
        rhs(x, p, k1)
        t = 0.0
        h = min(0.01, t_end / 100.0)
        while t < t_end:
            # Land exactly on the window boundaries and on t_end.
            stop = t_end
            if t < t1:
                stop = t1
            elif t < t2:
                stop = t2
            hh = min(h, stop - t)
            truncated = hh < h
            for i in range(n):
                z[i] = x[i] + hh * _A21 * k1[i]
            rhs(z, p, k2)
            for i in range(n):
                z[i] = x[i] + hh * (_A31 * k1[i] + _A32 * k2[i])
            rhs(z, p, k3)
            for i in range(n):
                z[i] = x[i] + hh * (_A41 * k1[i] + _A42 * k2[i] + _A43 * k3[i])
            rhs(z, p, k4)
            for i in range(n):
                z[i] = x[i] + hh * (_A51 * k1[i] + _A52 * k2[i] + _A53 * k3[i] + _A54 * k4[i])
            rhs(z, p, k5)
            for i in range(n):
                z[i] = x[i] + hh * (_A61 * k1[i] + _A62 * k2[i] + _A63 * k3[i] + _A64 * k4[i] + _A65 * k5[i])
            rhs(z, p, k6)
            for i in range(n):
                xn[i] = x[i] + hh * (_B1 * k1[i] + _B3 * k3[i] + _B4 * k4[i] + _B5 * k5[i] + _B6 * k6[i])
            rhs(xn, p, k7)
            err = 0.0
            for i in range(n):
                e = hh * (_E1 * k1[i] + _E3 * k3[i] + _E4 * k4[i] + _E5 * k5[i] + _E6 * k6[i] + _E7 * k7[i])
                sc = atol + rtol * max(abs(x[i] - xe[i]), abs(xn[i] - xe[i]))
                err += (e / sc) ** 2
            err = math.sqrt(err / n)
            if not (err <= 1.0):  # NaN fails this test and shrinks the step
                h = hh * (max(0.2, 0.9 * err ** -0.2) if math.isfinite(err) else 0.2)
                if h < 1e-12 * t_end:
                    t_div = t  # the step underflows only where the solution blows up
                    break
                continue
            in1 = t >= t1 and t < t2
            in2 = t >= t2
            dev = 0.0
            prev_w = x[iw] - xe[iw]
            prev_s = 0.0
            prev_dev = 0.0
            for i in range(n):
                prev_dev = max(prev_dev, abs(x[i] - xe[i]))
            t_out = np.nan  # where the interpolant first passes the bound
            for j in range(1, _SUB + 1):
                s = j / _SUB
                s2 = s * s
                s3 = s2 * s
                a0 = 2 * s3 - 3 * s2 + 1
                a1 = (s3 - 2 * s2 + s) * hh
                a2 = -2 * s3 + 3 * s2
                a3 = (s3 - s2) * hh
                sub_dev = 0.0
                for i in range(n):
                    d = a0 * x[i] + a1 * k1[i] + a2 * xn[i] + a3 * k7[i] - xe[i]
                    if j == _SUB:
                        d = xn[i] - xe[i]
                    sub_dev = max(sub_dev, abs(d))
                    if in2:
                        lo2[i] = min(lo2[i], d)
                        hi2[i] = max(hi2[i], d)
                    elif in1:
                        lo1[i] = min(lo1[i], d)
                        hi1[i] = max(hi1[i], d)
                    if i == iw and in2:
                        if prev_w < 0.0 <= d:
                            tc = t + hh * (prev_s + (s - prev_s) * (-prev_w) / (d - prev_w))
                            if n_cross == 0:
                                t_first = tc
                            t_last = tc
                            n_cross += 1
                        prev_w = d
                        prev_s = s
                if not (sub_dev < bound) and math.isnan(t_out):
                    frac = (bound - prev_dev) / (sub_dev - prev_dev) if sub_dev > prev_dev else 1.0
                    t_out = t + hh * ((j - 1) / _SUB + min(1.0, max(0.0, frac)) / _SUB)
                prev_dev = sub_dev
                dev = max(dev, sub_dev)
            if in1 or in2:
                # The interpolant's own extrema, where its derivative (a quadratic in s) vanishes.
                for i in range(n):
                    qa = 6.0 * x[i] + 3.0 * hh * k1[i] - 6.0 * xn[i] + 3.0 * hh * k7[i]
                    qb = -6.0 * x[i] - 4.0 * hh * k1[i] + 6.0 * xn[i] - 2.0 * hh * k7[i]
                    qc = hh * k1[i]
                    disc = qb * qb - 4.0 * qa * qc
                    if disc < 0.0:
                        continue
                    sq = math.sqrt(disc)
                    for r in range(2):
                        if qa != 0.0:
                            s = (-qb + (sq if r == 0 else -sq)) / (2.0 * qa)
                        elif qb != 0.0 and r == 0:
                            s = -qc / qb
                        else:
                            continue
                        if 0.0 < s < 1.0:
                            s2 = s * s
                            s3 = s2 * s
                            d = ((2 * s3 - 3 * s2 + 1) * x[i] + (s3 - 2 * s2 + s) * hh * k1[i]
                                 + (-2 * s3 + 3 * s2) * xn[i] + (s3 - s2) * hh * k7[i] - xe[i])
                            dev = max(dev, abs(d))
                            if in2:
                                lo2[i] = min(lo2[i], d)
                                hi2[i] = max(hi2[i], d)
                            else:
                                lo1[i] = min(lo1[i], d)
                                hi1[i] = max(hi1[i], d)
            for i in range(n):
                x[i] = xn[i]
                k1[i] = k7[i]
            t = stop if hh == stop - t else t + hh  # exactly on a boundary, no drift
            if in2:
                r2 = max(r2, dev)
            elif in1:
                r1 = max(r1, dev)
            end_dev = 0.0
            for i in range(n):
                end_dev = max(end_dev, abs(x[i] - xe[i]))
            if not (dev < bound):
                t_div = t_out if not math.isnan(t_out) else t
                break
            if end_dev < 1e-12 * size0:
                r1 = end_dev
                r2 = end_dev
                break
            # A step cut short at a boundary says nothing against the step size before it.
            h = max(hh * (5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))), h if truncated else 0.0)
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
