"""Front end of rule ``continuation``: the whole one-parameter bifurcation picture in R of every
configured system and gains, cross-checked by AUTO-07p, and its diagrams."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Mapping, Sequence

from ..bifurcation.crosscheck import CROSSCHECK_COLUMNS, crosscheck_rows
from ..bifurcation.cycles import CycleSettings
from ..bifurcation.large_cycle import probe_large_cycles
from ..bifurcation.picture import bifurcation_picture, branch_columns
from ..bifurcation.points import special_point_columns
from ..figures.diagrams import plot_bifurcation_diagram
from ..files import write_csv, write_json
from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import multilinear_forms
from ..nonlinear.normal_form import normal_form_overlay
from ..parameters import parameter_vector
from ..pipeline.selection import branch_gains, branch_tag
from ..simulation.cases import simulated_cycles
from ..simulation.trajectories import SimulationSettings

__all__ = ["run_continuation"]


def run_continuation(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                     variants: Sequence[str], continuation: Mapping, R_range: tuple[float, float],
                     normal_forms: Mapping, simulations: Sequence[Mapping], out_dir: str | Path,
                     auto_runner=None, simulation: Mapping | None = None) -> None:
    """The whole one-parameter bifurcation picture for every configured system and gains.

    Writes, in ``out_dir``: ``branch_Kc<Kc>_Kn<Kn>.csv`` (every equilibrium and cycle
    branch of every variant), ``special_points.csv``, ``folds.json`` (per system and gains:
    each cycle branch's start, end and folds, the bistable R intervals, where a stable
    equilibrium and a stable cycle coexist, and ``large_cycle``: simulations started on each
    family's largest cycle on both sides of its fold or end, :func:`probe_large_cycles`, with
    the ``simulation`` settings), ``crosscheck.csv`` (against AUTO-07p when ``auto_runner`` is
    given and AUTO is installed; ``not_run`` rows otherwise), ``diagram_<variant>.png/svg`` and
    ``diagram_headline.png/svg`` (both variants, two systems each).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    settings = CycleSettings.from_config(continuation)
    sim = SimulationSettings.from_config(simulation)
    info, panels, special_rows, check_rows = {}, {v: [] for v in variants}, [], []
    # The files' columns: the stage's context, then the continued parameter and the measured
    # state by the models' names (the paper's R and ω1).
    context_columns = ("variant", "system", "Kc", "Kn")
    first = next(iter(models.values()))
    parameter, measured = first.parameter_names[0], first.measured_state
    for spec in continuation.get("branches", []):
        system = spec["system"]
        Kc, Kn = branch_gains(spec)
        rows = []
        for v in variants:
            m = models[(v, system)]
            context = {"variant": v, "system": system, "Kc": Kc, "Kn": Kn}
            label = f"{v}, {system}" + (f", Kc={Kc:g}, Kn={Kn:g}" if system == "controlled" else "")
            pv = parameter_vector(params, **({"Kc": Kc, "Kn": Kn} if system == "controlled" else {}))
            lm = linear_model(m)
            pic = bifurcation_picture(lm, multilinear_forms(m), pv, R_range, settings)
            print(f"{label}: {len(pic.equilibria)} equilibrium and {len(pic.cycles)} cycle branches",
                  file=sys.stderr, flush=True)
            rows += pic.branch_rows(**context)
            special_rows += [sp.row(parameter, measured, **context, engine="cutterdyn") for sp in pic.special_points]
            info[label] = {**pic.folds_summary(**context), "large_cycle": probe_large_cycles(pic, lm, pv, sim)}
            check_rows += crosscheck_rows(pic, m, pv, R_range, {**context, "tag": f"{system} Kc={Kc:g} Kn={Kn:g}"},
                                          auto_runner, settings)
            panel = pic.panel(label, v, system=system, Kn=Kn, xlabel=r"$R$ [$\Omega$]",
                              ylabel=r"amplitude of $\omega_1$ [rad/s]")
            panel["simulated"] = simulated_cycles(simulations, v, system, Kc, Kn, parameter, f"amplitude_{measured}")
            panel["normal_form"] = normal_form_overlay(normal_forms.get(v) or {}, params["chi"], system, Kc, Kn,
                                                       R_range)
            panels[v].append(panel)
        write_csv(rows, branch_columns(context_columns, parameter, measured, models[(variants[0], system)].state_names),
                  out_dir / f"branch_{branch_tag(spec)}.csv")
    write_csv(special_rows, special_point_columns(context_columns, parameter, measured), out_dir / "special_points.csv")
    write_csv(check_rows, CROSSCHECK_COLUMNS, out_dir / "crosscheck.csv")
    write_json(info, out_dir / "folds.json")
    for v in variants:
        plot_bifurcation_diagram(panels[v], f"bifurcation diagram in R, {v} model",
                                 [out_dir / f"diagram_{v}.png", out_dir / f"diagram_{v}.svg"])
    # The report's headline: per variant, the original system beside the first controlled
    # system with a cubic gain (where the bistability lies).
    headline = []
    for v in variants:
        first = [pn for pn in panels[v] if pn["system"] == "original"][:1]
        cubic = [pn for pn in panels[v] if pn["system"] == "controlled" and pn["Kn"] > 0][:1]
        headline += first + cubic
    plot_bifurcation_diagram(headline, "bifurcation diagrams in R, " + " and ".join(variants) + " models",
                             [out_dir / "diagram_headline.png", out_dir / "diagram_headline.svg"],
                             panel_height=1.9)
