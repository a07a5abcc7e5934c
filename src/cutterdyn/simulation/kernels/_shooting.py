"""The shooting kernel of :mod:`cutterdyn.simulation.kernels.compiled`, compiled once for every model.

``shoot`` takes the model's compiled ``variational(y, p, out)`` as its first argument (a
first-class function, :data:`VARIATIONAL`), so numba compiles it once, not once per model;
:mod:`cutterdyn.simulation.kernels.compiled` writes this file's text to a module in the cache
folder, so numba's on-disk cache keeps it between processes.

``shoot`` integrates the state, its monodromy matrix and its R-sensitivity over one
period with the Dormand–Prince 5(4) pair (error control on every component, as
``solve_ivp``'s RK45 does) in compiled code: one call per shooting residual instead of
thousands of Python callbacks. It also records the extremum of each state over the
orbit from the cubic Hermite interpolant of every accepted step.
"""
import math

import numba
import numpy as np
from numba import types

_A1 = types.float64[::1]
#: The type of a model's ``variational(y, p, out)``.
VARIATIONAL = types.FunctionType(types.void(_A1, _A1, _A1))

_A21 = 1.0 / 5.0
_A31, _A32 = 3.0 / 40.0, 9.0 / 40.0
_A41, _A42, _A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
_A51, _A52, _A53, _A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
_A61, _A62, _A63, _A64, _A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
_B1, _B3, _B4, _B5, _B6 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
_E1, _E3, _E4, _E5, _E6, _E7 = (71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0,
                                22.0 / 525.0, -1.0 / 40.0)


@numba.njit(types.int64(VARIATIONAL, _A1, _A1, types.float64, types.float64, types.float64, types.float64,
                       types.int64, _A1, _A1, _A1), cache=True)
def shoot(variational, y0, p, T, rtol, atol, bound, n, y_out, lo, hi):
    """Integrate ``y' = variational(y)`` from 0 to ``T``; the first ``n`` entries are the state.

    Returns 0 on success, 1 when the state left ``|x - x(0)| < bound`` (a trial orbit
    that escapes fails at once instead of running on), 2 when the step size underflowed.
    ``lo``/``hi`` receive the extrema of each state along the orbit.
    """
    m = y0.shape[0]
    y = y0.copy()
    k1 = np.empty(m)
    k2 = np.empty(m)
    k3 = np.empty(m)
    k4 = np.empty(m)
    k5 = np.empty(m)
    k6 = np.empty(m)
    k7 = np.empty(m)
    z = np.empty(m)
    ynew = np.empty(m)
    for i in range(n):
        lo[i] = y[i]
        hi[i] = y[i]
    variational(y, p, k1)
    t = 0.0
    h = T / 100.0
    while t < T:
        last = False
        if t + h >= T:
            h = T - t
            last = True
        for i in range(m):
            z[i] = y[i] + h * _A21 * k1[i]
        variational(z, p, k2)
        for i in range(m):
            z[i] = y[i] + h * (_A31 * k1[i] + _A32 * k2[i])
        variational(z, p, k3)
        for i in range(m):
            z[i] = y[i] + h * (_A41 * k1[i] + _A42 * k2[i] + _A43 * k3[i])
        variational(z, p, k4)
        for i in range(m):
            z[i] = y[i] + h * (_A51 * k1[i] + _A52 * k2[i] + _A53 * k3[i] + _A54 * k4[i])
        variational(z, p, k5)
        for i in range(m):
            z[i] = y[i] + h * (_A61 * k1[i] + _A62 * k2[i] + _A63 * k3[i] + _A64 * k4[i] + _A65 * k5[i])
        variational(z, p, k6)
        for i in range(m):
            ynew[i] = y[i] + h * (_B1 * k1[i] + _B3 * k3[i] + _B4 * k4[i] + _B5 * k5[i] + _B6 * k6[i])
        variational(ynew, p, k7)
        err = 0.0
        for i in range(m):
            e = h * (_E1 * k1[i] + _E3 * k3[i] + _E4 * k4[i] + _E5 * k5[i] + _E6 * k6[i] + _E7 * k7[i])
            sc = atol + rtol * max(abs(y[i]), abs(ynew[i]))
            err += (e / sc) ** 2
        err = math.sqrt(err / m)
        if err <= 1.0:  # NaN fails this test and shrinks the step
            # Extrema of each state on the step, from the cubic Hermite interpolant.
            for i in range(n):
                for j in range(1, 8):
                    s = j / 8.0
                    s2 = s * s
                    s3 = s2 * s
                    v = ((2 * s3 - 3 * s2 + 1) * y[i] + (s3 - 2 * s2 + s) * h * k1[i]
                         + (-2 * s3 + 3 * s2) * ynew[i] + (s3 - s2) * h * k7[i])
                    lo[i] = min(lo[i], v)
                    hi[i] = max(hi[i], v)
            dev = 0.0
            for i in range(m):
                y[i] = ynew[i]
                k1[i] = k7[i]
            for i in range(n):
                lo[i] = min(lo[i], y[i])
                hi[i] = max(hi[i], y[i])
                dev = max(dev, abs(y[i] - y0[i]))
            if not (dev < bound):
                return 1
            t = T if last else t + h
            fac = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
        else:
            fac = max(0.2, 0.9 * err ** -0.2) if math.isfinite(err) else 0.2
        h *= fac
        if h < 1e-13 * T:
            return 2
    for i in range(m):
        y_out[i] = y[i]
    return 0
