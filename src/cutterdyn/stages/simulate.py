"""Front end of rule ``simulate``: every figure case of one scenario under every variant, its
trajectories, classified outcomes and the simulation claims' values."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims import simulation_measures
from ..claims.claims import load_claims, write_claim_values
from ..claims.measures import claim_values
from ..files import write_csv
from ..model.state_model import StateModel
from ..names import STATE_NAMES
from ..simulation.cases import CHAOS_COLUMNS, SUMMARY_COLUMNS, CaseRunner, build_cases, trajectory_rows
from ..simulation.trajectories import SimulationSettings

__all__ = ["run_simulations", "model_cases"]


def model_cases(models: Mapping[tuple[str, str], StateModel], simulation: Mapping) -> dict:
    """The configured figure cases of these models; a controller law's own states start at the
    equilibrium."""
    extra = {s: len(m.extra_states) for (v, s), m in models.items()}
    return build_cases(simulation, {s: len(n) for s, n in STATE_NAMES.items()}, extra)


def run_simulations(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                    variants: Sequence[str], simulation: Mapping, normal_forms: Mapping | None,
                    out_dir: str | Path) -> None:
    """Run the simulation stage for one scenario: every figure case under every variant.

    Writes ``<case>.csv`` (trajectories, a ``variant`` column), ``summary.csv`` and
    ``claim_values.json`` in ``out_dir``; :func:`cutterdyn.stages.case_figures.draw_case_figures`
    draws them.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    cases = model_cases(models, simulation)
    runner = CaseRunner(models, params, cases, SimulationSettings.from_config(simulation))
    summary = []
    for name, case in cases.items():
        names = models[(variants[0], case.system)].state_names
        rows = []
        for v in variants:
            traj, _ = runner.run(v, name)
            rows += trajectory_rows(traj, names, v)
            summary.append(runner.summary_row(v, name))
        write_csv(rows, ["variant", "t", *names], out_dir / f"{name}.csv")
    write_csv(summary, SUMMARY_COLUMNS + (CHAOS_COLUMNS if runner.settings.chaos_test else ()), out_dir / "summary.csv")
    subject = simulation_measures.SimulationClaims(runner, normal_forms or {})
    write_claim_values(claim_values(load_claims(), "simulation", subject, variants, skip=subject.unconfigured),
                       out_dir / "claim_values.json")
