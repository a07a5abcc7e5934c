"""A figure case over a grid of the unstated friction coefficient χ, or at any set of parameter
points (an uncertainty design's): every point integrated as one batch by the compiled
Dormand–Prince integrator and classified by the same rule as the single simulations
(:mod:`cutterdyn.claims.figure_sweep` judges the figure claims on them).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..linear.equilibria import nearest_equilibrium
from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..parameters import parameter_vector
from .batch import integrate_batch
from .cases import Case
from .kernels.compiled import compiled_rhs
from .outcomes import classify_statistics
from .trajectories import SimulationSettings

__all__ = ["case_outcomes", "case_outcomes_at"]


def case_outcomes(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], case: Case,
                  variant: str, chi_values: Sequence[float], settings: SimulationSettings,
                  rtol: float) -> list[tuple[str, float, str]]:
    """(outcome, the measured state's amplitude or nan, note) of one case at each chi, integrated as one batch."""
    return case_outcomes_at(models, [{**params, "chi": float(c)} for c in chi_values], case, variant, settings, rtol)


def case_outcomes_at(models: Mapping[tuple[str, str], StateModel], points: Sequence[Mapping[str, float]], case: Case,
                     variant: str, settings: SimulationSettings, rtol: float) -> list[tuple[str, float, str]]:
    """(outcome, the measured state's amplitude or nan, note) of one case at each parameter point (the case's
    R and gains set), integrated as one batch."""
    key = (variant, case.system)
    lm = linear_model(models[key])
    over = {"R": case.R} | ({"Kc": case.Kc, "Kn": case.Kn} if case.system == "controlled" else {})
    P = np.array([parameter_vector(q, **over) for q in points])
    Xeq = []
    for p in P:
        x = nearest_equilibrium(lm, p)
        Xeq.append(x if x is not None else np.full(lm.n, np.nan))
    Xeq = np.array(Xeq)
    X0 = Xeq + np.asarray(case.x0)
    iw = models[key].measured_index
    st = integrate_batch(compiled_rhs(models[key]), X0, P, Xeq, case.t_end, settings.bound, settings.window, iw, rtol)
    res = []
    for k in range(len(points)):
        if not np.all(np.isfinite(Xeq[k])):
            res.append(("other", float("nan"), "no equilibrium"))
            continue
        period = st.period[k] if np.isfinite(st.period[k]) else None
        outcome, note = classify_statistics(st.t_diverge[k], st.size0[k], st.r1[k], st.r2[k], st.amp1[k],
                                            st.amp2[k], st.amp_measured[k], period, settings)
        res.append((outcome, float(st.amp_measured[k]) if outcome == "limit_cycle" else float("nan"), note))
    return res
