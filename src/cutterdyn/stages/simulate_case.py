"""A study's simulated case (``cases.<name>`` of its config): one trajectory of a scenario's model
with the continuation parameter at ``at``, from the deviation ``x0`` of the scenario's equilibrium
there, classified (``decays``, ``limit_cycle``, ``diverges``, ``chaotic`` by the largest Lyapunov
exponent, or ``other``) and drawn: ``<case>.csv``, ``<case>.json``, ``<case>.png``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Mapping

import numpy as np

from ..figures.cases import plot_study_case
from ..figures.style import literal
from ..files import write_csv, write_json
from ..linear.equilibria import EquilibriumError
from ..model.state_model import StateModel, load_model_record
from ..model.symbols import latex_name
from ..parameters import with_continued
from ..pipeline.loader import ConfigError
from ..pipeline.scenarios import resolve_model_scenario
from ..simulation.cases import run_case, trajectory_rows
from ..simulation.trajectories import SimulationSettings

__all__ = ["case_equilibrium", "simulate_case", "run_simulate_case"]


def case_equilibrium(config: Mapping, name: str, sc, p: np.ndarray) -> np.ndarray:
    """The equilibrium a case starts from: its scenario's, followed from the seed at the range's
    lower end to the case's ``at`` (:meth:`cutterdyn.pipeline.scenarios.ModelScenario.equilibrium_at`).

    Raises
    ------
    ConfigError
        ``cases.<name>.at``, where there is none to start from.
    """
    case = config["cases"][name]
    at = float(case["at"])
    start = float(config["scenarios"][case["scenario"]].get("range", [at])[0])
    try:
        return sc.equilibrium_at(p, at, start)
    except EquilibriumError as exc:
        raise ConfigError(f"cases.{name}.at", at, f"the model has no equilibrium there to start from ({exc})") from None


def simulate_case(config: Mapping, name: str, model: StateModel | None = None) -> tuple[dict, list[dict], dict]:
    """One case simulated: its summary, its trajectory's rows and what its figure needs.

    ``model``: the case's scenario's model already built (its study record), else built from the config.

    Raises
    ------
    ConfigError
        One line naming the key: an ``x0`` of the wrong length, a phase-plane state that is no
        state of the model, no equilibrium at ``at``.
    """
    case = config["cases"][name]
    key = f"cases.{name}"
    sc = resolve_model_scenario(config, case["scenario"], model=model)
    model, states = sc.model, sc.model.state_names
    at = float(case["at"])
    p = with_continued(sc.parameters, at)
    x0 = case["x0"]
    dx0 = np.full(len(states), float(x0)) if isinstance(x0, (int, float)) else np.array(x0, dtype=float)
    if dx0.shape != (len(states),):
        raise ConfigError(f"{key}.x0", x0, f"model {model.variant!r} has {len(states)} states ("
                          + ", ".join(states) + ")")
    phase = case.get("phase", list(states[:2]))
    for i, s in enumerate(phase):
        if s not in states:
            raise ConfigError(f"{key}.phase[{i}]", s, "is no state of the model (" + ", ".join(states) + ")")
    x_eq = case_equilibrium(config, name, sc, p)
    settings = replace(SimulationSettings.from_config(config.get("simulation")), chaos_test=True)
    if "n_out" in case:
        settings = replace(settings, n_out=int(case["n_out"]))
    t_end = float(case.get("t_end", 200.0))
    traj, out = run_case(model, p, x_eq, dx0, t_end, settings)
    summary = {"case": name, "scenario": case["scenario"], "parameter": sc.continuation_parameter, "at": at,
               "outcome": out.outcome, "period": out.period, "t_diverge": out.t_diverge,
               "lyapunov_exponent": out.lyapunov, "lyapunov_stderr": out.lyapunov_stderr, "note": out.note,
               "amplitude": out.amplitude, "equilibrium": [float(v) for v in x_eq],
               "title": case.get("title", name), "caption": case.get("caption", "")}
    plot = {"t": traj.t, "x": x_eq[:, None] + traj.dx, "states": states, "measured": model.measured_state,
            "phase": phase}
    return summary, trajectory_rows(traj, states, model.variant), plot


def run_simulate_case(config: Mapping, name: str, out_dir: str | Path, model_record: str | Path) -> dict:
    """:func:`simulate_case` of the model in its record (``model_record``'s), written:
    ``<case>.json``, ``<case>.csv`` and ``<case>.png``."""
    out_dir = Path(out_dir)
    summary, rows, plot = simulate_case(config, name, load_model_record(model_record))
    write_csv(rows, ("variant", "t", *plot["states"]), out_dir / f"{name}.csv")
    title = config["cases"][name].get("title", f"case {name}, {summary['parameter']} = {summary['at']:g}")
    plot_study_case(plot["t"], plot["x"], plot["states"], plot["measured"], plot["phase"], literal(title),
                    summary["outcome"], [out_dir / f"{name}.png"], {s: latex_name(s) for s in plot["states"]})
    write_json(summary, out_dir / f"{name}.json")
    print(f"{name}: {summary['outcome']} ({summary['note']})")
    return summary
