"""A study's report: its models (their equations typeset), its claims with their verdicts, each
scenario's analysis and its AUTO-07p cross-check, in HTML and PDF (``report/study.html.j2``)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..report.equations import render_equation, state_equation
from ..report.files import figure
from ..report.render import write_report

__all__ = ["model_report_data", "run_model_report"]


def _shown(value):
    """A claims.csv cell as the report shows it: a number to 7 digits, enough to compare with a
    claim's (the file keeps every digit)."""
    if value in ("True", "False", "true", "false"):
        return value.lower()
    try:
        return f"{float(value):.7g}"
    except (TypeError, ValueError):
        return value


def model_report_data(config: Mapping, records: Mapping[str, Mapping], analyses: Mapping[str, Mapping],
                      claims: Sequence[Mapping], rows: Sequence[Mapping],
                      crosschecks: Mapping[str, Sequence[Mapping]],
                      cases: Sequence[tuple[Mapping, str | Path]] = (),
                      charts: Sequence[tuple[Mapping, str | Path]] = (),
                      diagrams: Mapping[str, str | Path] | None = None,
                      robustness: Sequence[tuple[Mapping, str | Path, str | Path]] = (),
                      sweeps: Sequence[tuple[Mapping, str | Path]] = (),
                      basins: Sequence[tuple[Mapping, str | Path]] = (),
                      comparisons: Sequence[Mapping] = (),
                      calibrations: Mapping[str, Mapping] | None = None) -> dict:
    """What the study's report template shows: its title, models (equations in LaTeX, and by
    energies their derivation's steps), scenarios, claims with verdicts, each scenario's analysis
    and its cross-check counts, its simulated cases and design charts. ``records`` are the models'
    records (``model_record``), by name; ``cases`` and ``charts`` each record with its figure's path;
    ``diagrams`` each scenario's bifurcation diagram, by scenario; ``robustness`` each sampled
    scenario's uncertainty summary with its two figures (verdict probabilities, Sobol' indices);
    ``sweeps`` each swept scenario's record with its figure; ``basins`` each case's basins' record
    with its figure; ``comparisons`` each comparison of two models' record; ``calibrations`` each
    calibrated scenario's fit, by scenario."""
    models = []
    for mname, record in records.items():
        spec = config["models"][mname]
        sm = record["state_model"]
        models.append({"name": mname, "title": spec.get("title", mname), "parameters": spec["parameters"],
                       "measured_state": sm.get("measured_state", sm["states"][0]), "form": record["form"],
                       "equations": [{"state": s, "svg": render_equation(state_equation(s, tex))}
                                     for s, tex in zip(sm["states"], sm["latex"])],
                       "steps": [{"key": st["key"], "title": st["title"], "svg": render_equation(st["latex"], 11.0)}
                                 for st in record["steps"] if st["key"] != "state_equations"],
                       "balanced": record["balanced"], "balance_residual": record["balance_residual"]})
    texts = {c["id"]: c for c in claims}
    counts = {n: {v: sum(1 for r in rs if r["verdict"] == v) for v in sorted({r["verdict"] for r in rs})}
              for n, rs in crosschecks.items()}
    return {"title": config.get("title", "cutterdyn study"), "models": models,
            "claims": [{**r, "text": texts[r["id"]]["text"], "source": texts[r["id"]].get("source", ""),
                        "claimed": _shown(r["claimed"]), "computed": _shown(r["computed"])} for r in rows],
            "analyses": list(analyses.values()), "crosscheck": counts,
            "cases": [{**c, "figure": figure(path, f"case {c['case']}: {c['outcome']}")} for c, path in cases],
            "diagrams": {n: figure(path, f"bifurcation diagram of {n}") for n, path in (diagrams or {}).items()},
            "charts": {c["scenario"]: {**c, "figure": figure(path, f"design chart of {c['scenario']}")}
                       for c, path in charts},
            "calibrations": dict(calibrations or {}),
            "comparisons": [{**c, "claims": [{**j, "computed_first": _shown(j["computed_first"]),
                                              "computed_second": _shown(j["computed_second"])} for j in c["claims"]]}
                            for c in comparisons],
            "basins": {b["case"]: {**b, "figure": figure(path, f"basins of case {b['case']}")} for b, path in basins},
            "sweeps": {s["scenario"]: {**s, "figure": figure(path, f"claims of {s['scenario']} against {s['parameter']}")}
                       for s, path in sweeps},
            "robustness": [{**s, "verdicts_figure": figure(v, f"verdict probabilities of {s['scenario']}"),
                            "tornado": figure(tn, f"Sobol' indices of {s['scenario']}")} for s, v, tn in robustness],
            "verdicts": {v: sum(1 for r in rows if r["verdict"] == v) for v in ("reproduced", "not_reproduced",
                                                                                "not_checkable")}}


def run_model_report(config: Mapping, records: Mapping[str, Mapping], analyses: Mapping[str, Mapping],
                     rows: Sequence[Mapping], crosschecks: Mapping[str, Sequence[Mapping]], template_dir: str | Path,
                     html: str | Path, pdf: str | Path, **stages) -> None:
    """:func:`model_report_data`, rendered and written (``report.html`` and ``report.pdf``);
    ``stages``: its optional stages' results (``cases``, ``charts``, ``diagrams``, ...) by name."""
    data = model_report_data(config, records, analyses, config.get("claims", []), rows, crosschecks, **stages)
    write_report(data, template_dir, html, pdf, template="study.html.j2")
