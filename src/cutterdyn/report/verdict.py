"""Page 1 of the report, "The verdict in brief": a few sentences, each generated from one
result file, carrying its number, the file it comes from and a link to the evidence.

Each sentence records where its number is read (``source``: a path under ``results/``;
for a CSV the row filter ``where`` and the ``column``, or ``count`` of matching rows; for
JSON the key ``path``), so that a test can read the number from that file and check the
sentence against it. A sentence whose result file or row does not exist is left out.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

from ..files import read_csv, read_json
from .findings import format_number, large_cycle_finding

__all__ = ["verdict_sentences", "resolve_number"]


def resolve_number(results: Path, s: Mapping) -> float:
    """The number a sentence cites, read from its source (see the module docstring)."""
    path = Path(results).parent / s["source"]
    if path.suffix == ".csv":
        rows = [r for r in read_csv(path) if all(r[k] == v for k, v in s.get("where", {}).items())
                and r.get("claim", "").startswith(s.get("prefix", ""))]
        if "count" in s:
            return float(len(rows))
        (row,) = rows
        return float(row[s["column"]])
    data: Any = read_json(path)
    for k in s["path"]:
        data = data[k]
    return float(data)


def _claim(results: Path, claim: str, scenario: str, variant: str) -> dict | None:
    rows = [r for r in read_csv(results / "claims.csv")
            if r["claim"] == claim and r["scenario"] == scenario and r["variant"] == variant]
    return rows[0] if rows else None


def verdict_sentences(results: str | Path, focus: str, scenarios: Sequence[str], variants: Sequence[str],
                      chart_Kc: float | None = 1.5) -> list[dict]:
    """The verdict sentences: ``{"text", "value", "digits", "source", ..., "anchor"}``, at most eleven.

    ``chart_Kc`` is the Kc of the paper's design chart in (R, Kn); None (a chart over other
    parameters) leaves the design chart's sentences out, and the Kn threshold is taken at 1.5.
    """
    results = Path(results)
    out: list[dict] = []

    def add(text: str, value: float, digits: int, anchor: str, **where):
        out.append({"text": text.format(v=format_number(value, digits)), "value": value, "digits": digits,
                    "anchor": anchor, **where})

    printed = "printed" if "printed" in variants else variants[0]
    # 1. The stated parameters: the shaft mode against the paper's omega0.
    if "stated" in scenarios:
        c = _claim(results, "eig_Kc1.5_omega0", "stated", printed)
        if c and _number(c["computed_value"]) is not None:
            add(f"With the paper's stated parameters the mode that crosses at R0* (Kc = 1.5) turns at {{v}} rad/s, "
                f"not at the paper's ω0 = {c['paper_value']} rad/s: the stated parameters do not give the paper's "
                "linear results.", float(c["computed_value"]), 4, "#claims", source="results/claims.csv",
                where={"claim": "eig_Kc1.5_omega0", "scenario": "stated", "variant": printed},
                column="computed_value")
    # 2. The calibration the detailed sections show: what it fits and what it then predicts.
    fit_path = results / "calibration" / focus / printed / "fit.json"
    if fit_path.exists():
        fit = read_json(fit_path)
        held = list(fit["held_out"].values())
        k = sum(h["verdict"] == "reproduced" for h in held)
        add(f"Fitting {', '.join(sorted(fit['free']))} to the paper's eigenvalues and T of eq (35) (calibration "
            f"{focus}) reproduces the held-out Hopf point R0 = {{v}} Ω and {k} of {len(held)} held-out stability "
            "claims.", float(fit["held_out"]["R0"]["model"]) if fit["held_out"].get("R0", {}).get("model") is not None
            else float("nan"), 4, "#parameters", source=f"results/calibration/{focus}/{printed}/fit.json",
            path=["held_out", "R0", "model"])
        if out[-1]["value"] != out[-1]["value"]:  # no R0 prediction: leave the sentence out
            out.pop()
    # 3. The printed torque sign.
    audit = results / "derivation" / "audit.csv"
    if audit.exists():
        n = sum(r["status"] == "differs" for r in read_csv(audit))
        add("The printed ω1 equations of (17) and (27) give the electromagnetic torque the opposite sign of the "
            "Lagrange–Maxwell derivation (a model that creates energy); in all {v} printed equations differ from "
            "the derived ones.", float(n), 3, "#derivation", source="results/derivation/audit.csv",
            where={"status": "differs"}, count=True)
    # 4. What the derived model then says.
    claims = results / "claims.csv"
    if "derived" in variants and claims.exists():
        rows = [r for r in read_csv(claims) if r["scenario"] == focus and r["variant"] == "derived"]
        k = sum(r["verdict"] == "reproduced" for r in rows)
        add(f"Under the derived model, with the same parameters ({focus}), {{v}} of {len(rows)} claims hold "
            "(see the Erratum).", float(k), 3, "#erratum", source="results/claims.csv",
            where={"scenario": focus, "variant": "derived", "verdict": "reproduced"}, count=True)
    # 5. Criticality and the Kn threshold (eq (61)/(62)); the paper's value from the claims data.
    claims_path = results / "claims.csv"
    lyap = results / "nonlinear" / focus / "lyapunov.csv"
    if lyap.exists():
        rows = [r for r in read_csv(lyap) if r["variant"] == printed and r["system"] == "controlled"
                and r["boundary"] == "true" and _number(r["Kn_critical"]) is not None and r["Kn"] == "0.0"
                and float(r["Kc"]) == (1.5 if chart_Kc is None else chart_Kc)]
        if rows:
            r = rows[0]
            c = _claim(results, "kn_threshold", focus, printed) if claims_path.exists() else None
            paper = f" (the paper's eq (62): Kn > {c['paper_value']})" if c else ""
            add(f"At R0* (Kc = {float(r['Kc']):g}) the Hopf bifurcation is {r['criticality']} for Kn = 0 and its "
                f"criticality flips at Kn = {{v}}{paper}.", float(r["Kn_critical"]), 5,
                "#nonlinear", source=f"results/nonlinear/{focus}/lyapunov.csv",
                where={"variant": printed, "system": "controlled", "Kc": r["Kc"], "Kn": "0.0", "boundary": "true"},
                column="Kn_critical")
    # 6. The figure outcomes; 7. the normal form of eq (59).
    if claims.exists():
        rows = [r for r in read_csv(claims) if r["scenario"] == focus and r["variant"] == printed]
        figs = [r for r in rows if r["stage"] == "simulation"]
        if figs:
            k = sum(r["verdict"] == "reproduced" for r in figs)
            add(f"{{v}} of the {len(figs)} figure claims (Figs 3–12) hold under the printed model.", float(k), 3,
                "#simulations", source="results/claims.csv",
                where={"scenario": focus, "variant": printed, "stage": "simulation", "verdict": "reproduced"},
                count=True)
    # 7. Is there any chi at which the paper is self-consistent?
    cons = results / "sweeps" / focus / f"chi_consistency_{printed}.json"
    if cons.exists():
        cs = read_json(cons)
        if not cs["self_consistent"] and cs["largest_subset"]["cells"]:
            cell = cs["largest_subset"]["cells"][0]
            add(f"No value of the unstated χ makes the paper self-consistent: at most {{v}} of its {cs['n_claims']} "
                f"χ-dependent claims hold together (χ near {format_number(cell['chi'], 3)}), "
                f"{len(cs['at_scenario_chi']['hold'])} at the chosen χ = {format_number(cs['at_scenario_chi']['chi'], 3)}.",
                float(cs["largest_subset"]["size"]), 3, f"#chi-consistency-{printed}",
                source=f"results/sweeps/{focus}/chi_consistency_{printed}.json", path=["largest_subset", "size"])
        elif cs["self_consistent"]:
            add("Every χ-dependent claim holds together for χ from {v}.", float(cs["all_hold_on"][0][0]), 6,
                f"#chi-consistency-{printed}", source=f"results/sweeps/{focus}/chi_consistency_{printed}.json",
                path=["all_hold_on", 0, 0])
    # 8.-9. The design chart: bistability at the paper's Kn = 0.5 and the soft onset.
    chart = results / "charts" / focus / "chart.json"
    if chart.exists() and chart_Kc is not None:
        c = read_json(chart).get(printed, {}).get(f"{chart_Kc:g}")
        if c and c.get("at_Kn", {}).get("0.5", {}).get("bistable"):
            add("With Kn = 0.5 the drive is still bistable, for R from {v} Ω up to the fold of cycles at "
                f"{format_number(c['at_Kn']['0.5']['bistable_R'][1], 6)} Ω.", c["at_Kn"]["0.5"]["bistable_R"][0], 6,
                "#design", source=f"results/charts/{focus}/chart.json",
                path=[printed, f"{chart_Kc:g}", "at_Kn", "0.5", "bistable_R", 0])
        folds = results / "continuation" / focus / "folds.json"
        if c and c.get("R0") is not None and not c.get("at_Kn", {}).get("0", {}).get("bistable", True) \
                and folds.exists():
            found = large_cycle_finding(read_json(folds), printed, float(chart_Kc), 0.0, c["R0"])
            if found:
                add("At Kn = 0 " + found[0] + ".", found[1], 6, "#continuation",
                    source=f"results/continuation/{focus}/folds.json", path=found[2])
        if c and c.get("soft_onset"):
            add("The onset at R0* is soft (supercritical) only for Kn above the Bautin point, Kn = {v}.",
                c["soft_onset"]["Kn"], 5, "#design", source=f"results/charts/{focus}/chart.json",
                path=[printed, f"{chart_Kc:g}", "soft_onset", "Kn"])
    # 10. The critical winding temperature of the paper's R0.
    temps = results / "stability" / focus / "critical_temperatures.csv"
    if temps.exists():
        rows = [r for r in read_csv(temps) if r["variant"] == printed and r["system"] == "original"
                and r["kind"] == "hopf" and r["boundary"] == "true"]
        if rows:
            reach = "" if rows[0]["physical"] == "true" else ", outside the winding's operating range"
            add("The original system loses stability when the winding cools below {v} °C (copper law; R0 = "
                f"{format_number(float(rows[0]['R']), 4)} Ω{reach}).", float(rows[0]["T_crit"]), 4, "#stability",
                source=f"results/stability/{focus}/critical_temperatures.csv",
                where={"variant": printed, "system": "original", "kind": "hopf", "boundary": "true"},
                column="T_crit")
    return out[:11]


def _number(text: str) -> float | None:
    try:
        return float(text)
    except (TypeError, ValueError):
        return None
