"""Front end of rule ``basins``: which initial conditions decay at the bistable case, on a slice
through the equilibrium, with the continued cycles at that R projected onto it."""

from __future__ import annotations

import sys
from typing import Mapping, Sequence

import numpy as np

from ..bifurcation.shooting import ShootingProblem, orbits_at
from ..figures.basins import plot_basins
from ..files import write_csv, write_json
from ..linear.equilibria import EquilibriumError, nearest_equilibrium
from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..parameters import parameter_vector
from ..simulation.basins import basin_outcomes, basin_slice, project
from ..simulation.batch import BATCH_RTOL
from ..simulation.trajectories import SimulationSettings
from .simulate import model_cases

__all__ = ["run_basins"]


def run_basins(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variant: str,
               simulation: Mapping, basins: Mapping, branch_rows: Sequence[Mapping], out: Mapping[str, str]) -> None:
    """Basins of the bistable case (``basins.case``) on a 2-D slice: ``csv``, ``json``, ``png``, ``svg`` paths.

    The slice is :func:`cutterdyn.simulation.basins.basin_slice`'s; the cycles of the continued
    branch of the case's system and gains at the case's R (``branch_rows``) are overlaid,
    projected onto it.
    """
    settings = SimulationSettings.from_config(simulation)
    name = basins["case"]
    cfg_case = simulation["cases"][name]
    m = models[(variant, cfg_case["system"])]
    case = model_cases({(variant, cfg_case["system"]): m}, {**simulation, "cases": {name: cfg_case}})[name]
    over = {"R": case.R} | ({"Kc": case.Kc, "Kn": case.Kn} if case.system == "controlled" else {})
    p = parameter_vector(params, **over)
    lm = linear_model(m)
    x_eq = nearest_equilibrium(lm, p)
    if x_eq is None:
        raise EquilibriumError(f"basins: no equilibrium for case {name}")
    sl = basin_slice(lm.jacobian(x_eq, p), x_eq, float(basins.get("extent", 1.0)), int(basins.get("n", 41)))
    k = sl.a.size
    print(f"basins {variant}: integrating {k * k} initial conditions over {case.t_end:g} s", file=sys.stderr,
          flush=True)
    outcomes = basin_outcomes(m, p, sl, case.t_end, settings, float(basins.get("rtol", BATCH_RTOL)))
    A, B = sl.coordinates()
    write_csv([{"a": float(A[j]), "b": float(B[j]), "outcome": outcomes[j]} for j in range(len(outcomes))],
              ["a", "b", "outcome"], out["csv"])
    mine = [r for r in branch_rows if r["variant"] == variant]
    cycles = []
    for stable, X in orbits_at(ShootingProblem(lm, p), mine, m.state_names, case.R):
        a, b = project(X, sl)
        cycles.append({"stable": stable, "a": a, "b": b})
    n = lm.n
    paper = {f"x0 = {s:g}": [s * np.sqrt(n), 0.0] for s in basins.get("paper_ic", [])}
    counts = {o: outcomes.count(o) for o in sorted(set(outcomes))}
    write_json({"case": name, "variant": variant, "R": case.R, "slice": {"d1": sl.d1, "d2": sl.d2}, "counts": counts,
                "cycles_overlaid": len(cycles), "cycle_stability": [c["stable"] for c in cycles],
                "paper_initial_conditions": paper}, out["json"])
    plot_basins(sl.a, sl.b, np.array(outcomes).reshape(k, k), cycles, paper,
                f"{name}: basins on a slice, {variant} model, R = {case.R:g}", [out["png"], out["svg"]],
                r"$a$ along $(1,\dots,1)/\sqrt{n}$ (paper's initial conditions)",
                r"$b$ along the least stable eigenvector")
