"""Front end of rule ``case_basins``: a study case's basins of attraction over two of its states.

Every point of an n x n grid of deviations of two states about the case's equilibrium (the
others at it) is integrated for the case's span as one batch and classified
(:func:`cutterdyn.simulation.basins.basin_outcomes`, the single simulations' rule):
``<case>_basins.csv``, ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path
from typing import Mapping

import numpy as np

from ..figures.basins import plot_basins
from ..figures.style import literal
from ..files import write_csv, write_json
from ..model.state_model import load_model_record
from ..parameters import with_continued
from ..pipeline.loader import ConfigError
from ..pipeline.scenarios import resolve_model_scenario
from ..simulation.basins import BasinSlice, basin_outcomes
from ..simulation.batch import BATCH_RTOL
from ..simulation.trajectories import SimulationSettings
from .simulate_case import case_equilibrium

__all__ = ["run_case_basins"]


def run_case_basins(config: Mapping, name: str, out_dir: str | Path, model_record: str | Path) -> dict:
    """The basins of case ``name`` written to ``out_dir``; returns the summary (``counts`` of
    each outcome).

    Raises
    ------
    ConfigError
        ``cases.<name>.basins.states`` naming no state of the model, or one state twice.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    case = config["cases"][name]
    spec = case["basins"]
    sc = resolve_model_scenario(config, case["scenario"], model=load_model_record(model_record))
    model, states = sc.model, list(sc.model.state_names)
    pair = list(spec.get("states", case.get("phase", states[:2])))
    key = f"cases.{name}.basins.states"
    for s in pair:
        if s not in states:
            raise ConfigError(key, pair, f"{s!r} is no state of the model (" + ", ".join(states) + ")")
    if pair[0] == pair[1]:
        raise ConfigError(key, pair, "names one state twice: the grid is over two states")
    at = float(case["at"])
    p = with_continued(sc.parameters, at)
    x_eq = case_equilibrium(config, name, sc, p)
    e = np.eye(len(states))
    ext, n = float(spec.get("extent", 1.0)), int(spec.get("n", 21))
    grid = np.linspace(-ext, ext, n)
    sl = BasinSlice(x_eq=np.asarray(x_eq, dtype=float), d1=e[states.index(pair[0])], d2=e[states.index(pair[1])],
                    a=grid, b=grid.copy())
    settings = replace(SimulationSettings.from_config(config.get("simulation")), chaos_test=False)
    t_end = float(case.get("t_end", 200.0))
    print(f"{name}: integrating {n * n} initial conditions over {t_end:g}", file=sys.stderr, flush=True)
    outcomes = basin_outcomes(model, p, sl, t_end, settings, BATCH_RTOL)
    A, B = sl.coordinates()
    da, db = f"d{pair[0]}", f"d{pair[1]}"
    write_csv([{da: float(A[j]), db: float(B[j]), "outcome": o} for j, o in enumerate(outcomes)], [da, db, "outcome"],
              out_dir / f"{name}_basins.csv")
    counts = {o: outcomes.count(o) for o in sorted(set(outcomes))}
    summary = {"case": name, "scenario": case["scenario"], "parameter": sc.continuation_parameter, "at": at,
               "states": pair, "extent": ext, "n": n, "t_end": t_end,
               "equilibrium": [float(v) for v in x_eq], "counts": counts}
    write_json(summary, out_dir / f"{name}_basins.json")
    plot_basins(sl.a, sl.b, np.array(outcomes).reshape(n, n), [], {},
                f"{literal(case.get('title', name))}: basins over ({pair[0]}, {pair[1]}), {sc.continuation_parameter} = {at:g}",
                [out_dir / f"{name}_basins.png"], f"deviation of {pair[0]}", f"deviation of {pair[1]}")
    return summary
