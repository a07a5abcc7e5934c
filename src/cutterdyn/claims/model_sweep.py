"""Where a configured model's claims hold as one parameter the paper leaves unstated is swept.

At each value of the swept parameter on a grid the scenario is analysed as it is itself (every
crossing in the continuation parameter over its range, l1 at each Hopf point, eq (36)) and each
of its ``crossing`` and ``criticality`` claims judged (:func:`cutterdyn.claims.study.judge_study_claim`);
each change of a claim's verdict between two grid points is refined by bisection
(:func:`cutterdyn.claims.chi_sets.refine_changes`), giving the intervals where it holds and those
where every claim does (the study's counterpart of the paper's chi sweep).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import MultilinearForms, analyse_crossings
from .chi_sets import refine_changes
from .study import claimed_crossing, judge_study_claim

__all__ = ["SweepSettings", "sweep_claims", "intersect_intervals", "judged_row"]

#: Bisections of each change of verdict: the grid step / 2**21 from the change.
REFINE_STEPS = 20


class SweepSettings:
    """The sweep of a scenario's ``sweep:`` entry: ``parameter``, ``range`` and ``n`` grid values."""

    def __init__(self, spec: Mapping):
        self.parameter = str(spec["parameter"])
        self.range = (float(spec["range"][0]), float(spec["range"][1]))
        self.n = int(spec.get("n", 41))

    def grid(self) -> np.ndarray:
        return np.linspace(self.range[0], self.range[1], self.n)


def intersect_intervals(sets: Sequence[Sequence[tuple[float, float]]]) -> list[tuple[float, float]]:
    """The intervals common to every list of intervals (each sorted, disjoint)."""
    out = list(sets[0]) if sets else []
    for s in sets[1:]:
        out = [(max(a, c), min(b, d)) for a, b in out for c, d in s if max(a, c) <= min(b, d)]
    return out


def judged_row(analysis: Mapping, claims: Sequence[Mapping]) -> dict:
    """One analysis' row (a sweep's grid value, a sample): its first Hopf point and l1, each
    claim's computed number (``value:``), verdict (``verdict:``) and indicator (``reproduced:``),
    and why the analysis ``failed`` where it did."""
    hopf = [c for c in analysis["crossings"] if c["kind"] == "hopf"]
    row = {f"hopf:{analysis['parameter']}": hopf[0]["value"] if hopf else float("nan"),
           "hopf:l1": hopf[0]["l1"] if hopf else float("nan")}
    for c in claims:
        found = claimed_crossing(c, analysis)
        key = "value" if c["measure"] == "crossing" else "l1"
        row[f"value:{c['id']}"] = float(found[key]) if found is not None else float("nan")
        row[f"verdict:{c['id']}"] = judge_study_claim(c, analysis)["verdict"]
        row[f"reproduced:{c['id']}"] = float(row[f"verdict:{c['id']}"] == "reproduced")
    row["failed"] = analysis["failed"]
    return row


def sweep_claims(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, swept: SweepSettings,
                 window: tuple[float, float], seed: np.ndarray | None, claims: Sequence[Mapping],
                 n_grid: int = 400) -> tuple[list[dict], list[dict]]:
    """The sweep's grid rows and each claim's holding intervals.

    Parameters
    ----------
    lm, forms : the scenario's model
    p : array
        The scenario's parameter vector (the continuation parameter first).
    swept : SweepSettings
    window : (float, float)
        The scenario's range of its continuation parameter.
    seed : array or None
        The scenario's equilibrium seed.
    claims : the scenario's crossing and criticality claims

    Returns
    -------
    rows : list of dict
        Per grid value: the value, the first Hopf point and its l1, each claim's verdict.
    holds : list of dict
        Per claim: ``claim``, ``intervals`` (where reproduced) and ``changes`` (refined verdict changes).
    """
    names = list(lm.model.parameter_names)
    k, parameter = names.index(swept.parameter), names[0]

    def analysis_at(v: float) -> dict:
        q = np.array(p, dtype=float)
        q[k] = v
        return analyse_crossings(lm, forms, q, window, parameter, seed, n_grid)

    grid = swept.grid()
    analyses = [analysis_at(float(v)) for v in grid]
    rows = [{swept.parameter: float(v), **judged_row(a, claims)} for v, a in zip(grid, analyses)]
    holds = []
    for c in claims:
        flags = np.array([r[f"verdict:{c['id']}"] == "reproduced" for r in rows])
        def holds_at(values, claim=c):
            return [judge_study_claim(claim, analysis_at(float(v)))["verdict"] == "reproduced" for v in values]

        intervals, changes = refine_changes(holds_at, grid, flags, REFINE_STEPS)
        holds.append({"claim": c["id"], "intervals": intervals, "changes": changes})
    return rows, holds
