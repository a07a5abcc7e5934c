"""Sweeps over the unstated friction coefficient chi: where does each figure claim hold?

Every figure case is integrated at every chi of a grid with the batched compiled
integrator, classified by the same rule as the single simulations, and judged
against the paper's figure claims. Reported: for each claim the chi intervals where it
holds, and whether one chi makes all of them hold together.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .batch import compiled_rhs, integrate_batch
from .claims import Claim
from .linear import linear_model, nearest_equilibrium, parameter_vector
from .model import StateModel
from .simulation import Case, SimulationSettings, classify_statistics

__all__ = ["chi_sweep", "holding_intervals", "case_outcomes", "figure_claim_cases", "judge_figure_claim",
           "SWEEP_COLUMNS"]

SWEEP_COLUMNS = ("claim", "variant", "chi", "outcome", "amplitude_omega1", "holds", "note")


def holding_intervals(chi: np.ndarray, holds: np.ndarray) -> list[list[float]]:
    """Maximal runs of grid points where a claim holds, as [first, last] chi."""
    out, start = [], None
    for k, h in enumerate(holds):
        if h and start is None:
            start = k
        if (not h or k == len(holds) - 1) and start is not None:
            end = k if h else k - 1
            out.append([float(chi[start]), float(chi[end])])
            start = None
    return out


def case_outcomes(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], case: Case,
                  variant: str, chi_values: Sequence[float], settings: SimulationSettings,
                  rtol: float) -> list[tuple[str, float, str]]:
    """(outcome, omega1 amplitude or nan, note) of one case at each chi, integrated as one batch."""
    chi_values = np.asarray(chi_values, dtype=float)
    key = (variant, case.system)
    lm = linear_model(models[key])
    over = {"R": case.R} | ({"Kc": case.Kc, "Kn": case.Kn} if case.system == "controlled" else {})
    P = np.array([parameter_vector(params, chi=float(c), **over) for c in chi_values])
    Xeq = []
    for p in P:
        x = nearest_equilibrium(lm, p)
        Xeq.append(x if x is not None else np.full(lm.n, np.nan))
    Xeq = np.array(Xeq)
    X0 = Xeq + np.asarray(case.x0)
    iw = models[key].state_names.index("omega1")
    st = integrate_batch(compiled_rhs(models[key]), X0, P, Xeq, case.t_end, settings.bound, settings.window, iw, rtol)
    res = []
    for k in range(len(chi_values)):
        if not np.all(np.isfinite(Xeq[k])):
            res.append(("other", float("nan"), "no equilibrium"))
            continue
        period = st.period[k] if np.isfinite(st.period[k]) else None
        outcome, note = classify_statistics(st.t_diverge[k], st.size0[k], st.r1[k], st.r2[k], st.amp1[k],
                                            st.amp2[k], st.amp_w1[k], period, settings)
        res.append((outcome, float(st.amp_w1[k]) if outcome == "limit_cycle" else float("nan"), note))
    return res


def figure_claim_cases(claim: Claim) -> tuple[str, ...]:
    """The cases a figure claim is judged on (none: not a figure claim)."""
    if claim.measure == "case_outcome":
        return (claim.at["case"],)
    if claim.measure == "amplitude_order":
        return (claim.at["smaller"], claim.at["larger"])
    return ()


def judge_figure_claim(claim: Claim, results: Mapping[str, list]) -> list[tuple[bool, str, float, str]]:
    """(holds, outcome, amplitude, note) of a figure claim at each chi of its cases' results."""
    if claim.measure == "case_outcome":
        accepted = claim.accept or (claim.paper_value,)
        return [(o in accepted, o, a, n) for o, a, n in results[claim.at["case"]]]
    s, l = results[claim.at["smaller"]], results[claim.at["larger"]]
    out = []
    for (so, sa, _), (lo_, la, _) in zip(s, l):
        h = so == lo_ == "limit_cycle" and sa < la
        out.append((h, "ordered" if h else "not ordered", float("nan"),
                    f"{claim.at['smaller']} {so} {sa:.4g}, {claim.at['larger']} {lo_} {la:.4g}"))
    return out


def chi_sweep(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], cases: Mapping[str, Case],
              claims: Sequence[Claim], variant: str, chi_values: Sequence[float], settings: SimulationSettings,
              rtol: float, progress=None) -> tuple[list[dict], dict]:
    """Run every case at every chi and judge the figure claims.

    Parameters
    ----------
    rtol : float
        Relative tolerance of the batched integrator (:func:`cutterdyn.batch.integrate_batch`).
    progress : callable, optional
        Called with a one-line message after each case (the pipeline logs it).

    Returns
    -------
    rows : list of dict
        One per (claim, chi).
    summary : dict
        ``{claim: {"holds_for_chi": [[lo, hi], ...]}}``, ``all_hold_chi`` and ``one_chi_for_all``.
    """
    chi_values = np.asarray(chi_values, dtype=float)
    results: dict[str, list[tuple[str, float, str]]] = {}
    for name, case in cases.items():
        results[name] = case_outcomes(models, params, case, variant, chi_values, settings, rtol)
        if progress is not None:
            progress(f"chi sweep {variant}: case {name} done ({len(results)}/{len(cases)}, "
                     f"{len(chi_values)} values of chi)")

    rows, summary = [], {}
    holds_all = np.ones(len(chi_values), dtype=bool)
    for c in claims:
        needed = figure_claim_cases(c)
        if not needed or not all(n in results for n in needed):
            continue
        judged = judge_figure_claim(c, results)
        holds = np.array([h for h, _, _, _ in judged])
        holds_all &= holds
        summary[c.id] = {"holds_for_chi": holding_intervals(chi_values, holds), "n_holds": int(holds.sum())}
        for k, chi in enumerate(chi_values):
            _, o, a, n = judged[k]
            rows.append({"claim": c.id, "variant": variant, "chi": float(chi), "outcome": o,
                         "amplitude_omega1": a, "holds": bool(holds[k]), "note": n})
    summary = {"claims": summary, "all_hold_chi": [float(x) for x in chi_values[holds_all]],
               "one_chi_for_all": bool(holds_all.any()), "chi_grid": [float(x) for x in chi_values],
               "variant": variant}
    return rows, summary
