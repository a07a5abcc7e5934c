"""Figure claims over χ: each figure case simulated at every χ of the sweep's grid
(:func:`cutterdyn.simulation.chi_sweep.case_outcomes`) and judged against the paper's figure
claims; for each claim the χ intervals where it holds, whether one χ makes all of them hold
together, and each change of verdict refined by bisection.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..model.state_model import StateModel
from ..simulation.cases import Case
from ..simulation.chi_sweep import case_outcomes
from ..simulation.trajectories import SimulationSettings
from .chi_sets import ChiSet, refine_changes
from .claims import Claim

__all__ = ["SWEEP_COLUMNS", "holding_intervals", "figure_claim_cases", "judge_figure_claim", "chi_sweep",
           "figure_chi_sets"]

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
        Relative tolerance of the batched integrator (:func:`cutterdyn.simulation.batch.integrate_batch`).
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


def figure_chi_sets(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                    cases: Mapping[str, Case], claims: Sequence[Claim], variant: str, chi: np.ndarray,
                    holds: np.ndarray, ids: Sequence[str], settings: SimulationSettings, rtol: float,
                    steps: int) -> list[ChiSet]:
    """The χ-set of each figure claim ``ids[k]`` from its verdicts ``holds[k]`` on the grid ``chi``,
    each change refined by ``steps`` bisections (the cases simulated anew at each midpoint)."""
    by_id = {c.id: c for c in claims}
    sets = []
    for k, cid in enumerate(ids):
        c = by_id[cid]

        def evaluate(xs, c=c):
            res = {n: case_outcomes(models, params, cases[n], variant, xs, settings, rtol) for n in figure_claim_cases(c)}
            return [h for h, _, _, _ in judge_figure_claim(c, res)]

        iv, ends = refine_changes(evaluate, chi, holds[k], steps)
        sets.append(ChiSet(cid, iv, ends, f"sweep of {len(chi)} values, {steps} bisections per change"))
    return sets
