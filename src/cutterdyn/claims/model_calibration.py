"""A configured model's scenario calibrated: parameters the paper leaves unstated fitted to the
crossings it reports (a scenario's ``calibration:``), the study's counterpart of the paper's
calibration (:mod:`cutterdyn.claims.calibration`).

The free parameters are fitted by bounded least squares from several starts
(:func:`cutterdyn.claims.fitting.fit_multistart`) to the target ``crossing`` claims, each
residual the distance of the claim's crossing (the one of its kind nearest its value, after
:func:`cutterdyn.claims.study.claimed_crossing`) from its value, in its tolerances; the fit's
local identifiability is :func:`cutterdyn.claims.fitting.fit_conditioning`'s. Every other
crossing and criticality claim of the scenario is held out: judged at the fitted parameters.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import MultilinearForms, analyse_crossings
from .fitting import fit_conditioning, fit_multistart
from .study import claimed_crossing, crossing_tolerance, judge_study_claim

__all__ = ["PENALTY", "calibrate_scenario"]

#: The residual (in tolerances) of a target whose crossing is absent at a trial point.
PENALTY = 1e6


def calibrate_scenario(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, spec: Mapping,
                       window: tuple[float, float], seed: np.ndarray | None, claims: Sequence[Mapping]) -> dict:
    """The scenario's fit: ``fitted`` values, each target's ``residual``, the ``held_out`` claims'
    verdicts at the fit, the ``conditioning`` and every start.

    Parameters
    ----------
    lm, forms : the scenario's model
    p : array
        Its parameter vector (the continuation parameter first).
    spec : mapping
        The scenario's ``calibration:`` (``free``: ``{parameter: [lo, hi]}``, ``targets``: claim
        ids, ``starts``, ``seed``).
    window, seed : the scenario's range and equilibrium seed
    claims : the scenario's crossing and criticality claims
    """
    all_names = list(lm.model.parameter_names)
    names = sorted(spec["free"])
    lo = np.array([float(spec["free"][n][0]) for n in names])
    hi = np.array([float(spec["free"][n][1]) for n in names])
    index = [all_names.index(n) for n in names]
    by_id = {c["id"]: c for c in claims}
    targets = [by_id[i] for i in spec["targets"]]
    held = [c for c in claims if c["id"] not in spec["targets"]]

    def analysis_at(u: np.ndarray) -> dict:
        q = np.array(p, dtype=float)
        q[index] = lo + u * (hi - lo)
        return analyse_crossings(lm, forms, q, window, all_names[0], seed)

    def residuals(u: np.ndarray) -> np.ndarray:
        a = analysis_at(u)
        out = []
        for c in targets:
            found = claimed_crossing(c, a)
            out.append(PENALTY if found is None else (found["value"] - float(c["value"])) / crossing_tolerance(c))
        return np.array(out)

    u_base = np.clip((np.asarray(p, dtype=float)[index] - lo) / (hi - lo), 0.0, 1.0)
    best, starts, runs = fit_multistart(residuals, u_base, int(spec.get("starts", 4)), int(spec.get("seed", 0)))
    fitted = dict(zip(names, map(float, lo + best.x * (hi - lo))))
    at_fit = analysis_at(best.x)
    r = residuals(best.x)
    return {
        "free": {n: [float(a), float(b)] for n, a, b in zip(names, lo, hi)},
        "fitted": fitted,
        "targets": [{"claim": c["id"], "claimed": c["value"], "model": (claimed_crossing(c, at_fit) or {}).get("value"),
                     "residual": float(ri), "tolerance": crossing_tolerance(c), "within_tolerance": bool(abs(ri) <= 1)}
                    for c, ri in zip(targets, r)],
        "held_out": [judge_study_claim(c, at_fit) for c in held],
        "cost": float(best.cost),
        "at_bound": sorted(n for n, v, a, b in zip(names, fitted.values(), lo, hi) if np.isclose(v, a, rtol=1e-9, atol=0)
                           or np.isclose(v, b, rtol=1e-9, atol=0)),
        "conditioning": fit_conditioning(residuals, best.x, names, lo, hi, fitted),
        "starts": [{"start": [float(v) for v in lo + u0 * (hi - lo)], "cost": float(s.cost),
                    "fitted": [float(v) for v in lo + s.x * (hi - lo)]} for u0, s in zip(starts, runs)],
    }
