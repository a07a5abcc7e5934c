"""Front end of rule ``scenario_sweep``: where a configured model's scenario's claims hold as the
parameter of its ``sweep:`` runs over its range (:mod:`cutterdyn.claims.model_sweep`)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from ..claims.model_sweep import SweepSettings, intersect_intervals, sweep_claims
from ..files import write_csv, write_json
from ..linear.numeric import linear_model
from ..model.state_model import load_model_record
from ..nonlinear.lyapunov import multilinear_forms
from ..pipeline.scenarios import resolve_model_scenario
from ..uncertainty.model_samples import sampled_claims

__all__ = ["run_scenario_sweep"]


def run_scenario_sweep(config: Mapping, name: str, out_dir: str | Path, model_record: str | Path) -> dict:
    """The sweep written to ``out_dir``: ``sweep.csv`` (each grid value's first Hopf point, its l1
    and every claim's verdict), ``sweep.json`` (each claim's holding intervals, those where all
    hold) and ``sweep.png``."""
    from ..figures.chi import plot_chi_sweep

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    sc = resolve_model_scenario(config, name, model=load_model_record(model_record))
    spec = config["scenarios"][name]
    swept = SweepSettings(spec["sweep"])
    lo, hi = (float(v) for v in spec["range"])
    claims = sampled_claims(config.get("claims", []), name)
    rows, holds = sweep_claims(linear_model(sc.model), multilinear_forms(sc.model), sc.parameters, swept, (lo, hi),
                               sc.seed, claims)
    parameter = sc.continuation_parameter
    columns = [swept.parameter, f"hopf:{parameter}", "hopf:l1", *[f"verdict:{c['id']}" for c in claims], "failed"]
    write_csv(rows, columns, out_dir / "sweep.csv")
    value = float(sc.parameters[list(sc.model.parameter_names).index(swept.parameter)])
    record = {"scenario": name, "parameter": swept.parameter, "range": list(swept.range), "n": swept.n,
              "scenario_value": value, "continuation_parameter": parameter, "claims": holds,
              "all_hold": intersect_intervals([h["intervals"] for h in holds]) if holds else [],
              "failed": sum(1 for r in rows if r["failed"])}
    write_json(record, out_dir / "sweep.json")
    grid = np.array([r[swept.parameter] for r in rows])
    flags = np.array([[r[f"verdict:{c['id']}"] == "reproduced" for r in rows] for c in claims]).reshape(len(claims),
                                                                                                       len(rows))
    plot_chi_sweep(grid, [c["id"] for c in claims], flags, f"{name}: claims against {swept.parameter}",
                   [out_dir / "sweep.png"], swept.parameter, swept.parameter)
    return record
