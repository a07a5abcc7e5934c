"""A scenario's uncertainty samples gathered (rule ``uncertainty``): every sample at full
precision, the verdict probabilities, the Sobol' indices (:mod:`cutterdyn.uncertainty.analysis`),
a summary and the figures."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Mapping, Sequence

from ..files import write_csv, write_json
from ..model.state_model import StateModel
from ..pipeline.loader import ConfigError
from ..uncertainty.analysis import (SENSITIVITY_COLUMNS, VERDICT_COLUMNS, figure_verdict_rows, most_sensitive,
                                    sample_verdicts, sensitivity_rows, verdict_rows)
from ..uncertainty.costly_measures import bistable_columns
from .uncertainty_chunk import design_size, measured_columns, scenario_plan

__all__ = ["run_uncertainty"]

def _read_rows(paths: Sequence[str | Path]) -> list[dict]:
    rows = []
    for path in paths:
        with open(path, newline="") as fh:
            rows += [{k: (int(v) if k == "sample" else float(v) if v not in ("", "None") else float("nan"))
                      for k, v in r.items()} for r in csv.DictReader(fh)]
    return sorted(rows, key=lambda r: r["sample"])


def run_uncertainty(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                    chunk_files: Sequence[str | Path], R_range: Sequence[float], temperature: Mapping | None,
                    fits: Mapping[str, Mapping], out_dir: str | Path, bistable_files: Sequence[str | Path] = (),
                    figure_files: Sequence[str | Path] = (), simulation: Mapping | None = None) -> dict:
    """The chunks gathered: ``samples.csv``, ``verdicts.csv``, ``sensitivity.csv``,
    ``summary.json`` and the figures (``verdicts.png``, ``tornado.png``); with the bistable
    design's chunks (``bistable_files``), also ``bistable.csv`` and ``bistability.png``; with the
    figure-case design's (``figure_files``; ``simulation`` the config's section), also
    ``figure_cases.csv`` and the figure claims' rows of ``verdicts.csv``."""
    from ..figures.uncertainty import plot_tornado, plot_verdict_probabilities

    out_dir = Path(out_dir)
    plan = scenario_plan(models, params, section, name, R_range, temperature, fits, simulation)
    dists, claims, settings, base_out = plan.inputs, plan.claims, plan.settings, plan.base
    rows = _gathered(chunk_files, int(section["n"]) * (len(dists) + 2), name, "uncertainty_chunk")
    names = [d.name for d in dists]
    write_csv(rows, ("sample", *names, *measured_columns(rows, names)), out_dir / "samples.csv")
    each = sample_verdicts(claims, rows)
    verdicts = verdict_rows(claims, rows, base_out, each)
    if figure_files:
        figure_rows = _gathered(figure_files, design_size(section, "figure_cases") * (len(dists) + 2), name,
                                "uncertainty_chunk")
        write_csv(figure_rows, ("sample", *names, *measured_columns(figure_rows, names)), out_dir / "figure_cases.csv")
        verdicts += figure_verdict_rows(plan.figure_claims, figure_rows, plan.base_figures())
    write_csv(verdicts, VERDICT_COLUMNS, out_dir / "verdicts.csv")
    # The indicator of each claim's verdict as a measure too: always defined, where a quantity
    # (a Hopf point that some samples lack) is not.
    for cid, vs in each.items():
        for r, v in zip(rows, vs):
            r[f"reproduced:{cid}"] = float(v == "reproduced")
    # The paper's R0 and ω0 (the original system's, in every sample), the controlled system's at
    # the nonlinear claims' Kc, its Kn threshold and l1, then each claim's verdict indicator.
    kc = f"Kc{settings.Kc_nf:g}"
    measures = ["R0_original", "omega0_original", f"R0_{kc}", f"omega0_{kc}", "kn_threshold", "l1_Kn0",
                *[f"reproduced:{c.claim.id}" for c in claims]]
    sens = sensitivity_rows(dists, rows, measures, int(section.get("seed", 0)))
    # The bistable widths' indices come from the bistable design's samples (appended to sens).
    bistable = _gather_bistable(plan, section, name, bistable_files, out_dir, sens) if bistable_files else None
    write_csv(sens, SENSITIVITY_COLUMNS, out_dir / "sensitivity.csv")
    summary = {"scenario": name, "n": int(section["n"]), "n_samples": len(rows), "seed": int(section.get("seed", 0)),
               "parameters": [{"name": d.name, "distribution": d.describe()} for d in dists],
               "base": base_out, "verdicts": verdicts,
               "most_sensitive": most_sensitive(sens)}
    if bistable is not None:
        summary["bistable"] = bistable
    write_json(summary, out_dir / "summary.json")
    plot_verdict_probabilities(verdicts, f"Verdict probabilities over {len(rows)} samples ({name})",
                               [out_dir / "verdicts.png"])
    plot_tornado(sens, ["R0_original", "omega0_original", "kn_threshold", "l1_Kn0",
                        *[bistable_columns(k)[1] for k in settings.Kn_bistable if bistable_files]],
                 f"Total Sobol' indices ({name})", [out_dir / "tornado.png"])
    return summary


def _gathered(files: Sequence[str | Path], n_design: int, name: str, rule: str) -> list[dict]:
    """The chunks' rows in design order, all of them (else a one-line error naming the rule)."""
    rows = _read_rows(files)
    if [r["sample"] for r in rows] != list(range(n_design)):
        raise ConfigError(f"uncertainty.scenarios.{name}", "chunks", f"the chunks hold {len(rows)} of the design's "
                          f"{n_design} samples: rerun the {rule} jobs")
    return rows


def _gather_bistable(plan, section: Mapping, name: str, files: Sequence[str | Path], out_dir: Path,
                     sens: list[dict]) -> dict:
    """The bistable design's samples: ``bistable.csv``, the widths' Sobol' indices (appended to
    ``sens``), P(bistable) per Kn and over the winding temperature (``bistability.png``)."""
    import numpy as np

    from ..figures.uncertainty import plot_bistability
    from ..uncertainty.analysis import bistable_probability, bistable_summary

    dists, settings, base = plan.inputs, plan.settings, plan.base_bistable()
    names = [d.name for d in dists]
    rows = _gathered(files, design_size(section, "bistable") * (len(dists) + 2), name, "uncertainty_chunk")
    write_csv(rows, ("sample", *names, *measured_columns(rows, names)), out_dir / "bistable.csv")
    widths = [bistable_columns(k)[1] for k in settings.Kn_bistable]
    sens += sensitivity_rows(dists, rows, widths, int(section.get("seed", 0)))
    per_Kn = bistable_summary(rows, settings.Kn_bistable)
    for entry, k in zip(per_Kn, settings.Kn_bistable):
        c_fold, c_width = bistable_columns(k)
        entry["base_R"] = [base[c_fold] - base[c_width], base[c_fold]] if base.get(c_width, 0) > 0 else None
    curves, shaded = {}, {}
    law = settings.law
    if law is not None:
        ends = [law.temperature(float(r[f"R0_Kc{settings.Kc_nf:g}"])) for r in rows
                if np.isfinite(float(r[f"R0_Kc{settings.Kc_nf:g}"]))]
        ends += [law.temperature(float(r[bistable_columns(k)[0]])) for r in rows for k in settings.Kn_bistable
                 if np.isfinite(float(r[bistable_columns(k)[0]]))]
        lo, hi = (min(ends), max(ends)) if ends else (law.T_ref, law.T_ref + 1.0)
        pad = 0.05 * max(hi - lo, 1e-3)
        T = np.linspace(lo - pad, hi + pad, 801)
        for entry, k in zip(per_Kn, settings.Kn_bistable):
            label = f"Kn = {k:g}"
            curves[label] = bistable_probability(rows, k, law.temperature, T)
            shaded[label] = [law.temperature(v) for v in entry["base_R"]] if entry["base_R"] else None
            entry["base_T"] = shaded[label]
            entry["p_max_over_T"] = float(np.nanmax(curves[label])) if curves[label].size else None
        plot_bistability(T, curves, shaded, f"P(bistable) over the winding temperature, {len(rows)} samples ({name})",
                         [out_dir / "bistability.png"])
    return {"n": design_size(section, "bistable"), "n_samples": len(rows), "Kc": settings.Kc_nf, "per_Kn": per_Kn}
