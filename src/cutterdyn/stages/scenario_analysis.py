"""A study's analysis of one scenario (a config whose run scenarios are of configured models;
``model_claims`` judges its claims, ``model_report`` writes its report).

The analysis of one scenario: every crossing of its equilibrium (from its seed) in the
continuation parameter, with l1, Ψ and the criticality at each Hopf point (the paper's
eqs (19)–(22) and (36), on the study's own model) and the third-order normal form there
(eqs (33)–(63), checked against c1 and against the continued cycles); the bifurcation picture (equilibrium and
cycle branches, special points located) and its AUTO-07p cross-check. Chaos is a simulated
case's outcome (``simulate_case``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from ..bifurcation.auto.runner import AutoRunner
from ..bifurcation.auto_drive import auto_step
from ..bifurcation.crosscheck import CROSSCHECK_COLUMNS, crosscheck_rows
from ..bifurcation.cycles import CycleSettings
from ..bifurcation.picture import bifurcation_picture
from ..bifurcation.points import named_columns
from ..bifurcation.regularity import SingularFactor, denominator_factors, explain_lost_branch, find_singular_places
from ..figures.diagrams import plot_bifurcation_diagram
from ..figures.style import literal
from ..files import write_csv, write_json
from ..linear.crossings import find_crossings_before_loss
from ..linear.numeric import linear_model
from ..linear.temperature import critical_temperature, scenario_law, temperature_axis
from ..model.state_model import StateModel, load_model_record, load_singular_factors
from ..nonlinear.lyapunov import crossing_records, multilinear_forms
from ..nonlinear.numeric_normal_form import normal_form_at
from ..parameters import with_continued
from ..pipeline.scenarios import resolve_model_scenario
from ..progress import LOG, timed_stage

__all__ = ["analyse_scenario", "run_scenario_analysis"]

def analyse_scenario(config: Mapping, name: str, claims: Sequence[Mapping], auto_runner: AutoRunner | None,
                     n_grid: int = 400, model: StateModel | None = None,
                     singular_factors: Sequence[tuple[str, sp.Expr]] = ()) -> tuple[dict, list[dict], list[dict], dict]:
    """One scenario's analysis, its special points and its AUTO cross-check rows.

    ``model``: the scenario's model already built (its study record), else built from the config;
    ``singular_factors``: where it is undefined besides its equations' denominators (its record's).

    Returns
    -------
    analysis : dict
        ``parameter``, ``range``, ``measured_state``, ``crossings`` (each with ``value``,
        ``omega0``, ``kind`` and, at a Hopf point, ``l1``, ``psi``, ``criticality``; under the
        scenario's ``temperature`` law also ``T_crit``, the winding temperature there, and
        ``physical``, whether it lies in the winding's operating range),
        ``branches`` (each branch's end), ``warnings`` (where the model is undefined on a
        branch or in the range: :func:`cutterdyn.bifurcation.regularity.find_singular_places`).
    special_points, crosscheck : lists of rows
    panel : dict
        The bifurcation diagram's panel (:func:`cutterdyn.figures.diagrams.plot_bifurcation_diagram`),
        labelled by the model's parameter and measured state.
    """
    sc = resolve_model_scenario(config, name, model=model)
    if "range" not in config["scenarios"][name]:
        from ..pipeline.loader import _MISSING, ConfigError

        raise ConfigError(f"scenarios.{name}.range", _MISSING, "a study's scenario needs the range of its "
                          f"continuation parameter {sc.continuation_parameter}")
    lo, hi = (float(v) for v in config["scenarios"][name]["range"])
    model, p = sc.model, sc.parameters
    lm, forms = linear_model(model), multilinear_forms(model)
    where = f"{name}: {sc.continuation_parameter} over [{lo:g}, {hi:g}]"
    settings = CycleSettings.from_config(config.get("continuation"))
    seeds = sc.equilibrium_seeds(p, lo)  # (a seed given inside the range, followed to its lower end)
    with timed_stage(f"{where}: crossings and l1"):
        crossings, upper, lost = find_crossings_before_loss(lm, p, (lo, hi), n_grid,
                                                            x_start=sc.seed if sc.seed_at is None else seeds[0])
        rows = crossing_records(crossings, forms, p)
    law = scenario_law(sc.temperature)
    for row in rows:
        row.update(critical_temperature(law, row["value"]))
    with timed_stage(f"{where}: continuation of equilibria and cycles"):
        pic = bifurcation_picture(lm, forms, p, (lo, hi), settings, seeds=seeds)
    with timed_stage(f"{where}: normal forms"):
        for c, row in zip(crossings, rows):
            if c.kind == "hopf":
                row["normal_form"] = normal_form_at(model, lm, forms, np.array(c.equilibrium),
                                                    with_continued(p, c.value), c.omega0, pic.cycles)
    factors = [SingularFactor(w, e) for w, e in singular_factors] + denominator_factors(model)
    warnings = explain_lost_branch(sc.continuation_parameter, lost, (lo, upper), pic.equilibria) + find_singular_places(
        factors, model, p, pic.equilibria, (lo, hi))
    for w in warnings:
        LOG.warning("%s: %s", name, w)
    columns = named_columns(sc.continuation_parameter, model.measured_state)
    special = [sp.named_row(columns, model.variant) for sp in pic.special_points]
    with timed_stage(f"{where}: cross-check by AUTO-07p"):
        check = crosscheck_rows(pic, model, p, (lo, hi), {"variant": model.variant, "tag": model.variant}, auto_runner,
                                settings, step=auto_step((lo, hi)))
    analysis = {"scenario": name, "title": sc.title, "model": model.variant, "parameter": sc.continuation_parameter,
                "range": [lo, hi], "measured_state": model.measured_state, "crossings": rows,
                "branches": [{"branch": b.id, "end": b.end, "n_points": len(b.R)} for b in pic.equilibria]
                + [{"branch": b.id, "end": b.end, "n_points": len(b.points)} for b in pic.cycles],
                "warnings": warnings}
    unit = model.state_units.get(model.measured_state)
    panel = pic.panel(f"{model.variant}, continued in {sc.continuation_parameter}", model.variant,
                      xlabel=sc.continuation_parameter,
                      ylabel=f"amplitude of {model.measured_state}" + (f" [{unit}]" if unit else ""),
                      secondary_x=temperature_axis(law))
    return analysis, special, check, panel


def run_scenario_analysis(config: Mapping, name: str, out_dir: str | Path, auto_runner: AutoRunner | None,
                       model_record: str | Path) -> dict:
    """:func:`analyse_scenario` of the model in its record (``model_record``'s), written:
    ``analysis.json``, ``special_points.csv``, ``crosscheck.csv``, ``diagram.png`` and ``.svg``."""
    out_dir = Path(out_dir)
    analysis, special, check, panel = analyse_scenario(config, name, config.get("claims", []), auto_runner,
                                                       model=load_model_record(model_record),
                                                       singular_factors=load_singular_factors(model_record))
    plot_bifurcation_diagram([panel], f"{literal(analysis['title'])}: bifurcation diagram in {analysis['parameter']}",
                             [out_dir / "diagram.png", out_dir / "diagram.svg"], cols=1, panel_height=3.0)
    write_csv(special, named_columns(analysis["parameter"], analysis["measured_state"]), out_dir / "special_points.csv")
    write_csv(check, CROSSCHECK_COLUMNS, out_dir / "crosscheck.csv")
    write_json(analysis, out_dir / "analysis.json")
    for b in analysis["branches"]:
        print(f"{name}: {b['branch']} ends: {b['end']}")
    return analysis
