"""One chunk of a scenario's uncertainty samples (rule ``uncertainty_chunk``): blocks
``chunk::chunks`` of its Sobol' design and of the smaller design of the bistable intervals
(``uncertainty.bistable``), measured (:mod:`cutterdyn.uncertainty.plan`), written as CSV."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims.claims import load_claims
from ..files import write_csv
from ..model.state_model import StateModel
from ..pipeline.loader import ConfigError
from ..uncertainty.analysis import chunk_rows
from ..uncertainty.plan import SamplingPlan, plan_sampling
from ..uncertainty.sampling import SamplingError, sobol_design

__all__ = ["scenario_plan", "run_uncertainty_chunk", "measured_columns", "bistable_Kn", "design_size"]


def scenario_plan(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                  R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping]) -> SamplingPlan:
    """The plan of scenario ``name`` of the config's uncertainty ``section`` (errors: one line)."""
    try:
        return plan_sampling(models, params, section["scenarios"][name], f"uncertainty.scenarios.{name}",
                             load_claims(), R_range, temperature, fits, bistable_Kn(section))
    except SamplingError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None


def bistable_Kn(section: Mapping) -> list[float]:
    """The Kn values of the bistable intervals (none where the section has no ``bistable``)."""
    return [float(k) for k in (section.get("bistable") or {}).get("Kn", [])]


def design_size(section: Mapping, design: str) -> int:
    """The Sobol' base size of the ``main`` design or of the ``bistable`` one."""
    return int(section["n"] if design == "main" else section["bistable"]["n"])


def measured_columns(rows: Sequence[Mapping], names: Sequence[str]) -> list[str]:
    """A sample row's columns after its inputs: the parameters they give, then the measures."""
    return [k for k in (rows[0] if rows else {}) if k not in ("sample", *names)]


def run_uncertainty_chunk(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                          chunk: int, R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping],
                          out: str | Path, bistable_out: str | Path | None = None) -> int:
    """Blocks ``chunk::chunks`` of the scenario's design, measured, written to ``out`` (CSV), and,
    given ``bistable_out``, those of its bistable design with the bistable intervals too: one
    job's set-up (the models' numeric forms, the base sample) serves both. Returns the rows."""
    plan = scenario_plan(models, params, section, name, R_range, temperature, fits)
    names = [d.name for d in plan.inputs]
    count = 0
    for design, path in (("main", out), ("bistable", bistable_out)):
        if path is None:
            continue
        matrix = sobol_design(plan.inputs, design_size(section, design), int(section.get("seed", 0)))
        rows = chunk_rows(matrix, names, int(chunk), int(section["chunks"]),
                          lambda block, d=design: plan.evaluate(block, bistable=d == "bistable"))
        write_csv(rows, ("sample", *names, *measured_columns(rows, names)), path)
        count += len(rows)
    return count
