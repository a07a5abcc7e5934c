"""The erratum: what the physically derived model says, beside the paper's printed one.

Everything comes from results already computed for both variants: the symbolic
difference of the two models, the claims judged under each, every calibration fitted
under each, the critical temperatures, and the figures.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence


from ..model.audit import compare_variants
from ..model.state_model import load_model
from ..model.symbols import latex
from .equations import render_equation, state_equation
from .files import figure

__all__ = ["collect_erratum", "model_differences"]

_EQUATION = {"original": "(17)", "controlled": "(27)"}


def model_differences(results: Path) -> list[dict]:
    """The rows in which the derived and printed state models differ, typeset."""
    out = []
    for system, label in _EQUATION.items():
        d = load_model(results / "derivation" / f"model_derived_{system}.json")
        p = load_model(results / "derivation" / f"model_printed_{system}.json")
        for row in compare_variants(d, p):
            out.append({
                "system": system, "equation": label, "state": row["state"],
                "derived_svg": render_equation(state_equation(row["state"], latex(row["derived"]))),
                "printed_svg": render_equation(state_equation(row["state"], latex(row["printed"]))),
                "difference_svg": render_equation(latex(row["difference"])),
                "difference": str(row["difference"]),
            })
    return out


def _change(derived: str, printed: str) -> str:
    """How much a number claim's value moves from the printed to the derived model."""
    try:
        a, b = float(derived), float(printed)
    except ValueError:
        return ""
    if b == 0:
        return f"{a - b:+.3g}"
    return f"{a - b:+.3g} ({(a - b) / abs(b):+.1%})"


def _consequences(claims: Sequence[Mapping[str, str]], scenarios: Sequence[str]) -> dict:
    """Claims whose verdict or value differs between the variants, per scenario."""
    by_key = {(r["scenario"], r["claim"], r["variant"]): r for r in claims}
    order = list(dict.fromkeys(r["claim"] for r in claims))
    per_scenario = []
    for s in scenarios:
        rows = []
        for cid in order:
            d, p = by_key.get((s, cid, "derived")), by_key.get((s, cid, "printed"))
            if d is None or p is None or (d["verdict"] == p["verdict"] and d["computed_value"] == p["computed_value"]):
                continue
            holds = ("printed only" if p["verdict"] == "reproduced" and d["verdict"] != "reproduced" else
                     "derived only" if d["verdict"] == "reproduced" and p["verdict"] != "reproduced" else
                     "both" if d["verdict"] == "reproduced" else "neither")
            rows.append({"claim": cid, "quantity": p["quantity"], "stage": p["stage"], "paper": p["paper_value"],
                         "change": _change(d["computed_value"], p["computed_value"]),
                         "derived": d["computed_value"], "derived_verdict": d["verdict"],
                         "printed": p["computed_value"], "printed_verdict": p["verdict"],
                         "holds": holds, "fitted": p["fitted"] == "true" or d["fitted"] == "true"})
        per_scenario.append({
            "scenario": s, "rows": rows,
            "printed_only": [r["claim"] for r in rows if r["holds"] == "printed only"],
            "derived_only": [r["claim"] for r in rows if r["holds"] == "derived only"],
        })
    return {"scenarios": per_scenario}


def _reachability(calibrations: Sequence[Mapping]) -> list[dict]:
    """Per calibration and variant: are its targets reachable, and with which parameters?"""
    out = []
    for c in calibrations:
        fit, s = c["fit"], c["summary"]
        worst = max((abs(t["residual"]) for t in fit["targets"].values()), default=0.0)
        out.append({"name": c["name"], "variant": c["variant"], "admissible_only": fit["admissible_only"],
                    "within": int(s["targets_within_tolerance"]), "n": int(s["n_targets"]),
                    "reached": int(s["targets_within_tolerance"]) == int(s["n_targets"]),
                    "worst_residual": worst, "held_ok": int(s["held_out_reproduced"]),
                    "n_held": int(s["n_held_out"]), "admissible": fit["admissible"], "fitted": fit["fitted"]})
    return out


def _temperatures(rows_by_scenario: Mapping[str, Sequence[Mapping[str, str]]]) -> list[dict]:
    """The boundary of the stable interval as a critical temperature, with and without control."""
    out = []
    for s, rows in rows_by_scenario.items():
        for r in rows:
            if r["boundary"] == "true":
                out.append({"scenario": s, **r})
    return out


def collect_erratum(results: str | Path, data: Mapping, claims: Sequence[Mapping[str, str]]) -> dict:
    """The Erratum section's data.

    Parameters
    ----------
    results : path
    data : mapping
        The report context collected so far (scenarios, calibrations, temperatures).
    claims : sequence of mapping
        Rows of ``claims.csv`` (every scenario and variant).
    """
    results = Path(results)
    scenarios = [s["name"] for s in data["scenarios"]]
    variants = data["variants"]
    figures = []
    for s in scenarios:
        figures.append({"scenario": s,
                        "maps": {v: figure(results / "stability" / s / f"stability_map_{v}.png",
                                           f"stability map, {s}, {v} model") for v in variants},
                        "diagrams": {v: figure(results / "continuation" / s / f"diagram_{v}.png",
                                               f"bifurcation diagram, {s}, {v} model") for v in variants}})
    return {
        "differences": model_differences(results),
        "audit": [r for r in data["derivation"]["audit"] if r["status"] != "agrees"],
        "consequences": _consequences(claims, scenarios),
        "reachability": _reachability(data["calibrations"]),
        "temperatures": _temperatures(data["temperature"]["rows"]),
        "figures": figures,
    }
