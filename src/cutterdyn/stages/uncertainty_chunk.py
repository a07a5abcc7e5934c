"""One chunk of a scenario's uncertainty samples (rule ``uncertainty_chunk``): blocks
``chunk::chunks`` of its Sobol' design and of the smaller designs of the bistable intervals
(``uncertainty.bistable``) and the figure claims (``uncertainty.figure_cases``), measured
(:mod:`cutterdyn.uncertainty.plan`), written as CSV."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims.claims import load_claims
from ..claims.figure_sweep import figure_claim_cases
from ..files import write_csv
from ..model.state_model import StateModel
from ..pipeline.loader import ConfigError
from ..simulation.batch import BATCH_RTOL
from ..simulation.trajectories import SimulationSettings
from ..uncertainty.analysis import chunk_rows
from ..uncertainty.costly_measures import FigureCases
from ..uncertainty.plan import SamplingPlan, plan_sampling
from ..uncertainty.sampling import SamplingError, sobol_design
from .simulate import model_cases

__all__ = ["DESIGNS", "scenario_plan", "run_uncertainty_chunk", "measured_columns", "bistable_Kn", "design_size"]


def scenario_plan(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                  R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping],
                  simulation: Mapping | None = None) -> SamplingPlan:
    """The plan of scenario ``name`` of the config's uncertainty ``section`` (errors: one line);
    ``simulation``: the config's section, for the figure cases where ``figure_cases`` is set."""
    claims = load_claims()
    figures = None
    if section.get("figure_cases") and simulation is not None:
        keyed = {(m.variant, m.system): m for m in models.values()}
        figures = FigureCases(keyed, model_cases(keyed, simulation), [c for c in claims if figure_claim_cases(c)],
                              next(iter(models.values())).variant, SimulationSettings.from_config(simulation),
                              float(simulation.get("chi_sweep", {}).get("rtol", BATCH_RTOL)))
    try:
        return plan_sampling(models, params, section["scenarios"][name], f"uncertainty.scenarios.{name}",
                             claims, R_range, temperature, fits, bistable_Kn(section), figures)
    except SamplingError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None


def bistable_Kn(section: Mapping) -> list[float]:
    """The Kn values of the bistable intervals (none where the section has no ``bistable``)."""
    return [float(k) for k in (section.get("bistable") or {}).get("Kn", [])]


#: The designs of a scenario: the cheap measures', the bistable intervals', the figure claims'.
DESIGNS = ("main", "bistable", "figure_cases")


def design_size(section: Mapping, design: str) -> int:
    """The Sobol' base size of one of :data:`DESIGNS`."""
    return int(section["n"] if design == "main" else section[design]["n"])


def measured_columns(rows: Sequence[Mapping], names: Sequence[str]) -> list[str]:
    """A sample row's columns after its inputs: the parameters they give, then the measures."""
    return [k for k in (rows[0] if rows else {}) if k not in ("sample", *names)]


def run_uncertainty_chunk(models: Mapping[str, StateModel], params: Mapping[str, float], section: Mapping, name: str,
                          chunk: int, R_range: Sequence[float], temperature: Mapping | None, fits: Mapping[str, Mapping],
                          outs: Mapping[str, str | Path], simulation: Mapping | None = None) -> int:
    """Blocks ``chunk::chunks`` of each design of ``outs`` (by name, of :data:`DESIGNS`) measured,
    each written to its path (CSV): one job's set-up (the models' numeric forms, the base
    sample) serves them all. Returns the rows."""
    plan = scenario_plan(models, params, section, name, R_range, temperature, fits, simulation)
    names = [d.name for d in plan.inputs]
    count = 0
    for design in DESIGNS:
        if design not in outs:
            continue
        matrix = sobol_design(plan.inputs, design_size(section, design), int(section.get("seed", 0)))
        rows = chunk_rows(matrix, names, int(chunk), int(section["chunks"]),
                          lambda block, d=design: plan.evaluate(block, bistable=d == "bistable",
                                                                figures=d == "figure_cases"))
        write_csv(rows, ("sample", *names, *measured_columns(rows, names)), outs[design])
        count += len(rows)
    return count
