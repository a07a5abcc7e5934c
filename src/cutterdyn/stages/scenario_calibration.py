"""Front end of rule ``scenario_calibration``: a configured model's scenario's unstated
parameters fitted to the crossings it claims (:mod:`cutterdyn.claims.model_calibration`)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

from ..claims.model_calibration import calibrate_scenario
from ..files import write_json
from ..linear.numeric import linear_model
from ..model.state_model import load_model_record
from ..nonlinear.lyapunov import multilinear_forms
from ..pipeline.scenarios import resolve_model_scenario
from ..uncertainty.model_samples import sampled_claims

__all__ = ["run_scenario_calibration"]


def run_scenario_calibration(config: Mapping, name: str, out: str | Path, model_record: str | Path) -> dict:
    """The fit of scenario ``name``, written to ``out`` (``calibration.json``)."""
    sc = resolve_model_scenario(config, name, model=load_model_record(model_record))
    spec = config["scenarios"][name]
    lo, hi = (float(v) for v in spec["range"])
    fit = calibrate_scenario(linear_model(sc.model), multilinear_forms(sc.model), sc.parameters, spec["calibration"],
                             (lo, hi), sc.seed, sampled_claims(config.get("claims", []), name))
    record = {"scenario": name, "parameter": sc.continuation_parameter, **fit}
    write_json(record, out)
    for t in record["targets"]:
        print(f"{name}: {t['claim']} residual {t['residual']:.3g} tolerances", flush=True)
    return record
