"""Collect the pipeline's result files into the data the report template renders.

Everything here is read from ``results/``; nothing is computed anew and no number is
typed in. The one focus scenario gets the detailed sections; every scenario appears
in the summary and in the verdict matrix.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from pathlib import Path
from typing import Mapping, Sequence

from ..claims.claims import VERDICTS
from ..files import read_csv, read_json, write_json
from ..intermediates import read_document, read_table
from ..linear.temperature import OPERATING_RANGE
from ..model.state_model import VARIANTS
from ..pipeline.scenarios import scenario_laws
from ..pipeline.selection import paper_scenarios
from ..pipeline.selection import chart_axes, claims_scenario, run_calibrations
from .equations import render_equation, state_equation, typeset_equations
from .erratum import collect_erratum, model_differences
from .files import figure
from .findings import summarize_findings
from .verdict import verdict_sentences

__all__ = ["collect_report", "typeset_report", "claim_sentence", "STAGE_SECTIONS", "PAPER_SECTIONS"]

# The report section that computes each stage's claims (anchors in the template).
STAGE_SECTIONS = {
    "derivation": "derivation", "stability": "stability", "nonlinear": "nonlinear",
    "simulation": "simulations", "continuation": "continuation",
}
PAPER_SECTIONS = {
    "2": "Sec. 2, electromechanical coupling model",
    "3": "Sec. 3, Hopf bifurcation of the original system",
    "4": "Sec. 4, nonlinear feedback control",
}


def _equation_rows(items: Sequence[Mapping]) -> list[dict]:
    """Each equation of a steps file, typeset: its abridged form where it has one (the
    note says how many of its terms that shows), else its LaTeX."""
    return [{"key": it["key"], "title": it.get("title", it["key"]), "latex": it["latex"],
             "abridged": it.get("abridged"),
             "svg": render_equation(it.get("abridged", it)["latex"])} for it in items]


def _model_equations(path: Path) -> list[dict]:
    """The state equations of a stored model, rendered (d state/dt = rhs)."""
    m = read_json(path)
    out = []
    for name, rhs_latex in zip(m["states"], m["latex"]):
        latex = state_equation(name, rhs_latex)
        out.append({"key": name, "title": name, "latex": latex, "svg": render_equation(latex)})
    return out


def _verdict_counts(rows: Sequence[Mapping[str, str]]) -> dict[str, int]:
    c = Counter(r["verdict"] for r in rows)
    return {v: c.get(v, 0) for v in VERDICTS} | {"total": len(rows)}


def claim_sentence(row: Mapping[str, str]) -> str:
    """A claims row said as a sentence: the quantity, the paper's value and the model's.

    >>> claim_sentence({"quantity": "Hopf point R0 [ohm]", "paper_value": "0.09", "computed_value": "0.0611",
    ...                 "tolerance": "abs 0.005"})
    'Hopf point R0 [ohm]: the paper gives 0.09, the model 0.0611 (tolerance abs 0.005).'
    >>> claim_sentence({"quantity": "eq (9) follows from (7)", "paper_value": "follows", "computed_value": "differs"})
    'Eq (9) follows from (7), says the paper; the derivation differs.'
    """
    q = row["quantity"]
    q = q[:1].upper() + q[1:]
    paper, computed = row["paper_value"], row["computed_value"] or "none"
    if paper == "follows":  # an equation claim: the audit's finding
        return f"{q}, says the paper; the derivation {computed}."
    if paper in ("true", "false"):
        return f"{q}: the paper says {'so' if paper == 'true' else 'not'}; the model finds it {computed}."
    tol = row.get("tolerance", "")
    tail = f" (tolerance {tol})" if tol and tol != "exact" else ""
    return f"{q}: the paper gives {paper or 'nothing'}, the model {computed}{tail}."


def _claims_section(claims: list[dict], scenarios: Sequence[str], variants: Sequence[str],
                    focus: str) -> dict:
    focus_rows = [dict(r, anchor=STAGE_SECTIONS.get(r["stage"], "claims"), sentence=claim_sentence(r))
                  for r in claims if r["scenario"] == focus]
    by_section = []
    for sec, title in PAPER_SECTIONS.items():
        by_section.append({"section": sec, "title": title, "counts": {
            v: _verdict_counts([r for r in focus_rows if r["section"] == sec and r["variant"] == v])
            for v in variants}})
    overall = [{"scenario": s, "variant": v,
                "counts": _verdict_counts([r for r in claims if r["scenario"] == s and r["variant"] == v]),
                "fitted": sum(r["fitted"] == "true" for r in claims if r["scenario"] == s and r["variant"] == v)}
               for s in scenarios for v in variants]
    matrix: dict[str, dict] = defaultdict(dict)
    order: list[str] = []
    for r in claims:
        if r["claim"] not in matrix:
            order.append(r["claim"])
        matrix[r["claim"]][f"{r['scenario']}/{r['variant']}"] = r["verdict"]
    return {"rows": focus_rows, "by_section": by_section, "overall": overall,
            "matrix": [{"claim": c, "cells": matrix[c]} for c in order]}


def _parameters(results: Path, scenarios: Sequence[str]) -> dict:
    per = {s: read_document(results / "stability" / s / "parameters.json", "parameters") for s in scenarios}
    names = sorted({n for p in per.values() for n in p["parameters"]})
    rows = [{"name": n, "cells": {s: {"value": per[s]["parameters"].get(n),
                                      "origin": per[s]["provenance"].get(n, {}).get("origin", ""),
                                      "note": per[s]["provenance"].get(n, {}).get("note", "")}
                                  for s in scenarios}} for n in names]
    return {"rows": rows}


def _calibrations(results: Path, calibrations: Mapping[str, Mapping]) -> list[dict]:
    """Every fitted calibration under each variant (fit.json and its comparison row)."""
    if not calibrations:
        return []
    comparison = {(r["calibration"], r["variant"]): r
                  for r in read_csv(results / "calibration" / "comparison.csv")}
    out = []
    for name, spec in calibrations.items():
        for variant in VARIANTS:
            fit = read_document(results / "calibration" / name / variant / "fit.json", "fit")
            out.append({"name": name, "variant": variant, "title": spec.get("title", name), "fit": fit,
                        "primary": variant == spec["variant"], "summary": comparison[(name, variant)]})
    return out


def _stability(results: Path, focus: str, variants: Sequence[str]) -> dict:
    d = results / "stability" / focus
    return {
        "hopf": read_table(d / "hopf_points.csv", "hopf_points"),
        "gains": read_table(d / "gain_crossings.csv", "gain_crossings"),
        "equilibria": read_json(d / "equilibria.json"),
        "maps": {v: figure(d / f"stability_map_{v}.png", f"stability map, {v} model") for v in variants},
    }


def _max_re_ranges(results: Path, scenarios: Sequence[str], variants: Sequence[str]) -> dict:
    """Per scenario and variant, the range of the largest real part of the eigenvalues over the
    Hurwitz scan (every system and Kc): below zero throughout means stable throughout."""
    out = {}
    for s in scenarios:
        rows = read_csv(results / "stability" / s / "hurwitz_scan.csv")
        out[s] = {}
        for v in variants:
            vals = [float(r["max_re"]) for r in rows if r["variant"] == v]
            out[s][v] = (min(vals), max(vals)) if vals else None
    return out


def _nonlinear(results: Path, focus: str, variants: Sequence[str]) -> dict:
    d = results / "nonlinear" / focus
    steps = read_json(d / "normal_form_steps.json")
    return {
        "lyapunov": read_csv(d / "lyapunov.csv"),
        "normal_form": read_json(d / "normal_form.json"),
        "steps": {v: _equation_rows(steps.get(v, [])) for v in variants},
    }


def _simulations(results: Path, focus: str, variants: Sequence[str], cases: Mapping[str, Mapping]) -> dict:
    d = results / "simulations" / focus
    summary = read_table(d / "summary.csv", "simulation_summary")
    rows = []
    for name, case in cases.items():
        rows.append({
            "name": name, "figure": case.get("figure"), "caption": case.get("caption", ""),
            "outcomes": {r["variant"]: r for r in summary if r["case"] == name},
            "figures": {v: figure(d / f"{name}_{v}.png", f"{name}, {v} model") for v in variants},
        })
    sweeps = {}
    for v in variants:
        p = results / "sweeps" / focus / f"chi_{v}.json"
        cons = results / "sweeps" / focus / f"chi_consistency_{v}.json"
        sweeps[v] = {"data": read_json(p), "figure": figure(p.with_suffix(".png"), f"chi sweep, {v} model"),
                     "consistency": read_json(cons) if cons.exists() else None,
                     "claims_figure": figure(cons.with_name(f"chi_claims_{v}.png"), f"claims against chi, {v} model")
                     if cons.exists() else None}
    return {"cases": rows, "sweeps": sweeps}


def _continuation(results: Path, focus: str, variants: Sequence[str]) -> dict:
    d = results / "continuation" / focus
    basins = {}
    for v in variants:
        p = results / "basins" / focus / f"basin_{v}.json"
        basins[v] = {"data": read_json(p), "figure": figure(p.with_suffix(".png"), f"basins, {v} model")}
    return {
        "folds": read_json(d / "folds.json"),
        "special_points": read_csv(d / "special_points.csv"),
        "crosscheck": read_csv(d / "crosscheck.csv"),
        "diagrams": {v: figure(d / f"diagram_{v}.png", f"bifurcation diagram, {v} model") for v in variants},
        "headline": figure(d / "diagram_headline.png", "bifurcation diagrams of both variants"),
        "basins": basins,
    }


def _charts(results: Path, focus: str, variants: Sequence[str], chart: Mapping) -> dict:
    d = results / "charts" / focus
    x, y, at, values = chart_axes(chart)
    summary = read_json(d / "chart.json")
    figs = {}
    for v in variants:
        # A variant with no Hopf point at any Kc has no chart to draw: the findings say so in words.
        if any(c.get("R0") is not None for c in summary.get(v, {}).values()):
            figs[v] = [figure(p, f"controller design chart, {v} model") for p in sorted(d.glob(f"chart*_{v}.png"))]
    return {"summary": summary, "crosscheck": read_csv(d / "crosscheck.csv"), "figures": figs,
            "axes": {"x": x, "y": y, "at": at, "values": values},
            "bautin": {v: read_json(d / f"bautin_{v}.json") for v in variants}}


def _uncertainty(results: Path, focus: str) -> dict | None:
    """The report's scenario's robustness (``results/uncertainty/<focus>/``), if it was sampled:
    its summary, figures and the sentences the verdict and its section say."""
    base = results / "uncertainty" / focus
    if not (base / "summary.json").exists():
        return None
    s = read_json(base / "summary.json")
    n = s["n_samples"]
    keep = [v for v in s["verdicts"] if not v["flips"]]
    # A measure's own indices first (R0, ω0, ...), else those of a verdict's indicator.
    ranked = sorted(s["most_sensitive"].items(), key=lambda kv: kv[0].startswith("reproduced:"))
    r0 = ranked[0] if ranked else None

    def pct(x):
        return f"{100 * x:.3g} %"

    parts = [f"over {n} samples of what the paper leaves open, {len(keep)} of {len(s['verdicts'])} verdicts hold in "
             "every sample"]
    # The headline: the reproduced verdict least often reproduced over the samples, else the verdict
    # most often turned.
    flipping = [v for v in s["verdicts"] if v["flips"]]
    held = sorted((v for v in flipping if v["base_verdict"] == "reproduced"), key=lambda v: v["p_reproduced"])
    turned = sorted(flipping, key=lambda v: -v["p_reproduced"])
    if held or turned:
        v = (held or turned)[0]
        parts.append(f"the {v['claim']} verdict ({v['base_verdict'].replace('_', ' ')} at the scenario's own values) "
                     f"is reproduced in {pct(v['p_reproduced'])} of them (95 %: {pct(v['p_low'])}–{pct(v['p_high'])})")
    if r0:
        m, best = r0
        what = f"the {m.split(':', 1)[1]} verdict" if m.startswith("reproduced:") else m
        parts.append(f"{what} is most sensitive to {best['parameter']} (S_T = {best['ST']:.2f})")
    bistable = s.get("bistable")
    if bistable:
        # The Kn at which bistability is likeliest, with the scenario's own interval there.
        top = max(bistable["per_Kn"], key=lambda k: k["p_bistable"] or 0.0)
        own = (f"; the scenario itself is, for R in {top['base_R'][0]:.6g}–{top['base_R'][1]:.6g} Ω"
               if top["base_R"] else "; the scenario itself is not")
        parts.append(f"at Kn = {top['Kn']:g} the onset is bistable in {pct(top['p_bistable'] or 0.0)} of "
                     f"{bistable['n_samples']} samples (95 %: {pct(top['p_low'])}–{pct(top['p_high'])}){own}")
    sentence = "Robustness: " + "; ".join(parts) + "."
    return {"summary": s, "sentence": sentence,
            "figures": [figure(base / "verdicts.png", "verdict probabilities"),
                        figure(base / "tornado.png", "total Sobol' indices")],
            "bistable": bistable,
            "bistable_figure": figure(base / "bistability.png", "P(bistable) over the winding temperature")
            if bistable and (base / "bistability.png").exists() else None}


def _derivation(results: Path) -> dict:
    d = results / "derivation"
    return {
        "steps": _equation_rows(read_json(d / "steps.json")),
        "audit": read_csv(d / "audit.csv"),
    }


def _laws(results: Path, config: Mapping, scenarios: Sequence[str]) -> list[dict]:
    """The controller and load laws of each scenario that has its own (rule ``laws``)."""
    out = []
    for s in scenarios:
        if not scenario_laws(config, s):
            continue
        summary = read_json(results / "laws" / s / "laws.json")
        law = summary["laws"]
        out.append({"scenario": s, "u_q": law.get("u_q"), "load": law.get("load"),
                    "states": law.get("states", {}), "parameters": law.get("parameters", {}),
                    "n_states": {k: len(m["states"]) for k, m in summary["models"].items()}})
    return out


def collect_report(results: str | Path, config: Mapping, provenance: Mapping | None = None) -> dict:
    """Read every result the report shows.

    Parameters
    ----------
    results : path
        The ``results/`` folder of a finished run.
    config : mapping
        The validated config (scenarios, variants, calibrations, figure captions).
    provenance : mapping, optional
        The provenance section (see :mod:`cutterdyn.report.provenance`).

    Returns
    -------
    dict
        The template's context.
    """
    results = Path(results)
    run = config["run"]
    scenarios, variants = paper_scenarios(config), list(run["variants"])  # a study's write their own report
    focus = claims_scenario(config)
    claims = read_csv(results / "claims.csv")
    calibrations = config.get("calibrations", {})
    data = {
        "title": config.get("title", "cutterdyn report"),
        "focus": focus,
        "focus_title": config["scenarios"].get(focus, calibrations.get(focus, {})).get("title", focus),
        "scenarios": [{"name": s, "title": config["scenarios"].get(s, calibrations.get(s, {})).get("title", s),
                       "calibration": s in calibrations} for s in scenarios],
        "variants": variants,
        "claims": _claims_section(claims, scenarios, variants, focus),
        "parameters": _parameters(results, scenarios),
        "laws": _laws(results, config, scenarios),
        "calibrations": _calibrations(results, {k: calibrations[k] for k in run_calibrations(config)}),
        "derivation": _derivation(results),
        "models": {f"{v}_{s}": _model_equations(results / "derivation" / f"model_{v}_{s}.json")
                   for v in ("derived", "printed") for s in ("original", "controlled")},
        "stability": _stability(results, focus, variants),
        "max_re": _max_re_ranges(results, scenarios, variants),
        "temperature": {"law": dict(config["temperature"]), "operating_range": OPERATING_RANGE,
                        "rows": {s: read_csv(results / "stability" / s / "critical_temperatures.csv")
                                 for s in scenarios}},
        "nonlinear": _nonlinear(results, focus, variants),
        "simulations": _simulations(results, focus, variants, config.get("simulation", {}).get("cases", {})),
        "continuation": _continuation(results, focus, variants),
        "charts": _charts(results, focus, variants, config.get("chart", {})),
        "provenance": dict(provenance or {}),
        "uncertainty": _uncertainty(results, focus),
    }
    data["erratum"] = collect_erratum(results, data, claims)
    axes = data["charts"]["axes"]
    # The verdict's design sentences are the paper's chart's, (R, Kn) at its Kc.
    chart_Kc = axes["values"][0] if (axes["x"], axes["y"], axes["at"]) == ("R", "Kn", "Kc") else None
    data["verdict"] = verdict_sentences(results, focus, scenarios, variants, chart_Kc)
    data["findings"] = summarize_findings(data)
    return data


def typeset_report(results: str | Path, focus: str, variants: Sequence[str], out: str | Path) -> None:
    """Typeset every equation the report shows, ahead of it, into ``out`` (JSON: size and LaTeX
    to SVG), which the report job preloads.

    Runs the report's own equation steps (derivation steps, the four state models, the focus
    scenario's multiple-scales steps, the erratum's rows), so that the two cannot differ.
    """
    results = Path(results)
    _derivation(results)
    for v in ("derived", "printed"):
        for s in ("original", "controlled"):
            _model_equations(results / "derivation" / f"model_{v}_{s}.json")
    steps = read_json(results / "nonlinear" / focus / "normal_form_steps.json")
    for v in variants:
        _equation_rows(steps.get(v, []))
    model_differences(results)
    write_json(typeset_equations(), out)
