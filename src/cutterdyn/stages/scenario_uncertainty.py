"""Front end of rule ``scenario_uncertainty``: a configured model's scenario under its sampled
parameters (``uncertainty.scenarios.<scenario>``), its claims' verdict probabilities and the
Sobol' indices (:mod:`cutterdyn.uncertainty.model_samples`)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

from ..files import write_csv, write_json
from ..linear.numeric import linear_model
from ..model.state_model import load_model_record
from ..nonlinear.lyapunov import analyse_crossings, multilinear_forms
from ..pipeline.loader import ConfigError
from ..pipeline.scenarios import resolve_model_scenario
from ..uncertainty.analysis import SENSITIVITY_COLUMNS, VERDICT_COLUMNS, most_sensitive, sensitivity_rows
from ..uncertainty.model_samples import (measure_names, model_distributions, model_verdict_rows, sample_rows,
                                         sampled_claims)
from ..uncertainty.sampling import SamplingError, sobol_design

__all__ = ["run_scenario_uncertainty"]


def run_scenario_uncertainty(config: Mapping, name: str, out_dir: str | Path, model_record: str | Path) -> dict:
    """The scenario's samples analysed, written to ``out_dir``: ``samples.csv`` (every sample's
    values, measures and verdicts), ``verdicts.csv``, ``sensitivity.csv``, ``summary.json`` and the
    figures ``verdicts.png`` and ``tornado.png``."""
    from ..figures.uncertainty import plot_tornado, plot_verdict_probabilities

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    sc = resolve_model_scenario(config, name, model=load_model_record(model_record))
    lo, hi = (float(v) for v in config["scenarios"][name]["range"])
    section = config["uncertainty"]
    try:
        dists = model_distributions(config["uncertainty"]["scenarios"][name], f"uncertainty.scenarios.{name}",
                                    sc.model.parameter_names, sc.parameters)
    except SamplingError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None
    seed = int(section.get("seed", 0))
    design = sobol_design(dists, int(section["n"]), seed)
    claims = sampled_claims(config.get("claims", []), name)
    lm, forms = linear_model(sc.model), multilinear_forms(sc.model)
    names = [d.name for d in dists]
    rows = sample_rows(lm, forms, sc.parameters, names, design, (lo, hi), sc.seed, claims, label=name)
    parameter = sc.continuation_parameter
    measures = measure_names(claims, parameter)
    verdict_columns = [f"verdict:{c['id']}" for c in claims]
    write_csv(rows, ("sample", *names, *measures, *verdict_columns, "failed"), out_dir / "samples.csv")
    base = analyse_crossings(lm, forms, sc.parameters, (lo, hi), parameter, sc.seed)
    verdicts = model_verdict_rows(claims, rows, base)
    write_csv(verdicts, VERDICT_COLUMNS, out_dir / "verdicts.csv")
    sens = sensitivity_rows(dists, rows, measures, seed)
    write_csv(sens, SENSITIVITY_COLUMNS, out_dir / "sensitivity.csv")
    summary = {"scenario": name, "parameter": parameter, "n": int(section["n"]), "n_samples": len(rows),
               "seed": seed, "parameters": [{"name": d.name, "distribution": d.describe()} for d in dists],
               "failed": sum(1 for r in rows if r["failed"]), "verdicts": verdicts,
               "most_sensitive": most_sensitive(sens)}
    write_json(summary, out_dir / "summary.json")
    plot_verdict_probabilities(verdicts, f"Verdict probabilities over {len(rows)} samples ({name})",
                               [out_dir / "verdicts.png"])
    plot_tornado(sens, measures[:2] + [m for m in measures[2:] if m.startswith("reproduced:")],
                 f"Total Sobol' indices ({name})", [out_dir / "tornado.png"])
    return summary
