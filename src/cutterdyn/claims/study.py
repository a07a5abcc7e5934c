"""A study's claims, judged against its analysis: the claims of another paper of this kind,
given in its config (``claims:``) and measured on its configured model's scenarios.

Three measures, two on one scenario's analysis (:func:`cutterdyn.stages.scenario_analysis.analyse_scenario`)
and one on a simulated case (:func:`cutterdyn.stages.simulate_case.simulate_case`):

- ``crossing``: the continuation parameter's value at the crossing of ``kind`` (static or hopf)
  nearest the claimed ``value``; reproduced within ``tolerance`` (absolute; default 1e-3 of the value);
- ``criticality``: that of the Hopf point nearest ``at``; reproduced if it is the claimed one;
- ``outcome``: the classified outcome of the simulated ``case`` (``decays``, ``limit_cycle``,
  ``diverges``, ``chaotic`` where its largest Lyapunov exponent is above three standard errors,
  ``other``); reproduced if it is the claimed one.

A claim whose measure finds nothing to compare (no crossing of the kind in the range) is
``not_checkable``, with the reason.
"""

from __future__ import annotations

from typing import Any, Mapping

__all__ = ["STUDY_CLAIM_COLUMNS", "judge_study_claim", "claimed_crossing", "crossing_tolerance"]

STUDY_CLAIM_COLUMNS = ("id", "scenario", "measure", "claimed", "computed", "tolerance", "verdict", "note")


def _row(claim: Mapping, computed: Any, verdict: str, note: str, tolerance: Any = "") -> dict:
    return {"id": claim["id"], "scenario": claim["scenario"], "measure": claim["measure"], "claimed": claim["value"],
            "computed": computed, "tolerance": tolerance, "verdict": verdict, "note": note}


def crossing_tolerance(claim: Mapping) -> float:
    """A crossing claim's absolute tolerance: its ``tolerance``, by default 1e-3 of its value."""
    return float(claim.get("tolerance", 1e-3 * abs(float(claim["value"]))))


def claimed_crossing(claim: Mapping, analysis: Mapping) -> Mapping | None:
    """The crossing of the analysis that a ``crossing`` or ``criticality`` claim is judged on
    (None where the range has none of its kind): of a crossing claim's ``kind``, the one nearest
    its ``value``; of a criticality claim, the Hopf point nearest ``at`` (by default the first)."""
    if claim["measure"] == "crossing":
        found = [c for c in analysis["crossings"] if c["kind"] == claim.get("kind", "hopf")]
        at = float(claim["value"]) if found else 0.0
    else:
        found = [c for c in analysis["crossings"] if c["kind"] == "hopf" and c.get("criticality")]
        at = float(claim.get("at", found[0]["value"])) if found else 0.0
    return min(found, key=lambda c: abs(c["value"] - at)) if found else None


def judge_study_claim(claim: Mapping, analysis: Mapping, cases: Mapping[str, Mapping] | None = None) -> dict:
    """One claim's row of ``claims.csv``: the claimed and computed values and the verdict.

    Parameters
    ----------
    claim : mapping
        As the config gives it (``id``, ``scenario``, ``measure``, ``value``, ...).
    analysis : mapping
        The scenario's analysis (``crossings``).
    cases : mapping, optional
        The study's simulated cases' summaries, by name.
    """
    measure = claim["measure"]
    name = analysis["parameter"]
    if measure == "crossing":
        kind = claim.get("kind", "hopf")
        c = claimed_crossing(claim, analysis)
        if c is None:
            return _row(claim, None, "not_checkable", f"no {kind} crossing in {name} = {analysis['range']}")
        target = float(claim["value"])
        tol = crossing_tolerance(claim)
        ok = abs(c["value"] - target) <= tol
        return _row(claim, c["value"], "reproduced" if ok else "not_reproduced",
                    f"the {kind} crossing nearest {target:g} is at {name} = {c['value']:.10g}", tol)
    if measure == "criticality":
        c = claimed_crossing(claim, analysis)
        if c is None:
            return _row(claim, None, "not_checkable", f"no Hopf point in {name} = {analysis['range']}")
        ok = c["criticality"] == claim["value"]
        return _row(claim, c["criticality"], "reproduced" if ok else "not_reproduced",
                    f"l1 = {c['l1']:.6g} at {name} = {c['value']:.10g}")
    if measure == "outcome":
        case = (cases or {}).get(claim.get("case"))
        if case is None:
            return _row(claim, None, "not_checkable", f"no simulated case {claim.get('case')!r}")
        ok = case["outcome"] == claim["value"]
        return _row(claim, case["outcome"], "reproduced" if ok else "not_reproduced",
                    f"case {case['case']} at {case['parameter']} = {case['at']:g}: {case['note']}")
    raise ValueError(f"claims[{claim['id']}].measure = {measure!r}: unknown measure")
