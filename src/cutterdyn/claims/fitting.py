"""Bounded least squares from several starts, and the local identifiability of its best fit:
the numerics every calibration shares (the paper's, :mod:`cutterdyn.claims.calibration`, and a
study's, :mod:`cutterdyn.claims.model_calibration`).

The free parameters are scaled to the unit cube by their bounds; residuals are in units of
each target's tolerance, so ``|r| <= 1`` means the target would be judged reproduced.
"""

from __future__ import annotations

from typing import Callable, Mapping

import numpy as np
from scipy.optimize import least_squares

__all__ = ["fit_multistart", "fit_conditioning"]


def fit_multistart(residuals: Callable[[np.ndarray], np.ndarray], u_base: np.ndarray, n_starts: int, seed: int):
    """Trust-region least squares on the unit cube from ``u_base`` and ``n_starts - 1`` Latin
    hypercube starts (``seed``): the best run (least cost, then smallest point), the starts and
    every run."""
    starts = [u_base]
    if n_starts > 1:
        from scipy.stats import qmc  # only here: scipy.stats costs a quarter second to import

        starts += list(qmc.LatinHypercube(d=u_base.size, seed=seed).random(n_starts - 1))
    runs = []
    for u0 in starts:
        sol = least_squares(residuals, u0, bounds=(0.0, 1.0), method="trf", x_scale="jac",
                            xtol=1e-10, ftol=1e-12, gtol=1e-12, max_nfev=200)
        runs.append(sol)
    best = min(runs, key=lambda s: (s.cost, tuple(s.x)))
    return best, starts, runs


def fit_conditioning(residuals, u: np.ndarray, names: list[str], lo: np.ndarray, hi: np.ndarray,
                  fitted: Mapping[str, float], pinned_below: float = 0.01) -> dict:
    """Local identifiability at the best fit.

    The residual Jacobian is taken with respect to relative changes of each parameter
    (d r / d ln p, or per unit of its bound range where p = 0). A parameter is
    *pinned* when the targets determine it to better than ``pinned_below`` (1 %): its
    linearized standard deviation, with one tolerance per residual, is below that. A
    parameter on a direction of zero singular value is undetermined (sd None).
    """
    r0 = residuals(u)
    k = len(names)
    scale = np.array([abs(fitted[n]) if fitted[n] != 0 else (hi[i] - lo[i]) for i, n in enumerate(names)])
    Jm = np.zeros((r0.size, k))
    for i in range(k):
        h = 1e-6
        du = np.zeros(k)
        du[i] = h * scale[i] / (hi[i] - lo[i])
        up = np.clip(u + du, 0, 1)
        dn = np.clip(u - du, 0, 1)
        span = (up[i] - dn[i]) * (hi[i] - lo[i]) / scale[i]
        Jm[:, i] = (residuals(up) - residuals(dn)) / span if span > 0 else 0.0
    _, sv, vt = np.linalg.svd(Jm, full_matrices=True)
    sv = np.concatenate([sv, np.zeros(k - sv.size)])  # fewer targets than free parameters
    zero = sv <= (sv.max() if sv.size else 0.0) * 1e-12
    sd = {}
    for i, n in enumerate(names):
        if np.any(zero & (np.abs(vt[:, i]) > 1e-6)):
            sd[n] = None  # moves along a direction the targets do not see at all
        else:
            # Over the directions the targets see: one they do not see has no component here.
            sd[n] = float(np.sqrt(np.sum(vt[~zero, i] ** 2 / sv[~zero] ** 2)))
    # A direction is weakly determined when a relative step of `pinned_below` along it
    # changes the residuals by less than one tolerance.
    weak = [{"singular_value": float(sval), "direction": dict(zip(names, np.round(v, 6).tolist()))}
            for sval, v in zip(sv, vt) if sval * pinned_below < 1.0]
    pinned = [n for n in names if sd[n] is not None and sd[n] < pinned_below]
    # The linearized covariance of the relative parameter changes, one tolerance per residual
    # (V^T S^-2 V); None where a direction is not seen at all. The uncertainty stage samples it.
    cov = None if np.any(zero) else (vt.T / sv**2) @ vt
    return {
        "singular_values": [float(s) for s in sv],
        "condition_number": float(sv[0] / sv[-1]) if sv[-1] > 0 else None,
        "relative_sd": sd,
        "pinned": pinned,
        "not_pinned": [n for n in names if n not in pinned],
        "weak_directions": weak,
        "pinned_if_relative_sd_below": pinned_below,
        "n_targets": int(r0.size),
        "n_free": k,
        "relative_covariance": None if cov is None else {"names": names, "matrix": cov.tolist()},
    }
