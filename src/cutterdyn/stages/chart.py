"""Front end of rule ``chart``: the controller design chart of one scenario for every variant,
over the configured axes, cross-checked by AUTO-07p, and its figures."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Mapping, Sequence

from ..bifurcation.chart import REGION_COLUMNS, ChartSettings, design_chart
from ..bifurcation.chart_study import axis_label, held_value_summary, chart_plot_data, held_hopf_curve
from ..bifurcation.crosscheck import CROSSCHECK_COLUMNS, chart_crosscheck_rows
from ..figures.chart import plot_design_chart
from ..files import write_csv, write_json
from ..linear.numeric import linear_model
from ..linear.temperature import CopperLaw, temperature_axis
from ..model.relabel import exchange_parameters
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import multilinear_forms
from ..nonlinear.second_lyapunov import higher_forms
from ..parameters import parameter_vector
from ..pipeline.chart_marks import ChartAxes
from ..pipeline.selection import chart_axes
from ..simulation.trajectories import SimulationSettings

__all__ = ["run_chart"]


def run_chart(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variants: Sequence[str],
              chart: Mapping, R_range: tuple[float, float], Kc_range: tuple[float, float],
              continuation: Mapping, nonlinear: Mapping, temperature: Mapping, simulation: Mapping,
              out_dir: str | Path, auto_runner=None) -> None:
    """The controller design chart of one scenario, for every variant (the controlled system).

    The chart is over (x, y) at each value of a held parameter (``chart.x``, ``chart.y``,
    ``chart.at``; by default (R, Kn) at each Kc), x in ``chart.x_range`` (R: ``R_range``) and
    the held parameter's Hopf curve in ``chart.at_range`` (Kc: ``Kc_range``). Writes, in
    ``out_dir``, with those parameters' names for columns and keys: ``hopf_curve_<variant>.csv``
    (the Hopf curve of the operating equilibrium continued in (x, held), l1 along it at the
    chart's first y), ``bautin_<variant>.json``, ``lpc_curve_<variant>.csv``,
    ``regions_<variant>.csv``, ``chart_<variant>.png/svg``, where x is R also
    ``chart_T_<variant>.png/svg`` (winding temperature, y), ``chart.json`` (the findings per
    variant and held value) and ``crosscheck.csv`` (against AUTO-07p's two-parameter
    continuations).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    settings = ChartSettings.from_config(chart)
    law = CopperLaw.from_config(temperature)
    sim = SimulationSettings.from_config(simulation)
    x, y, at, at_values = chart_axes(chart)
    at_values = at_values if at_values is not None else [float(params[at])]  # the scenario's own value
    axes = ChartAxes(x, y, at, tuple(at_values),
                     tuple(R_range) if x == "R" else tuple(float(v) for v in chart["x_range"]),
                     tuple(Kc_range) if at == "Kc" else tuple(float(v) for v in chart["at_range"]),
                     models[(variants[0], "controlled")].measured_state)
    names = axes.names
    summary, checks = {}, []
    for v in variants:
        m, p = models[(v, "controlled")], parameter_vector(params)
        # The chart continues the model's first parameter (R): another x is exchanged with it,
        # and y and the held parameter are then found under each other's names.
        first = m.parameter_names[0]
        swap = {} if x == first else {x: first, first: x}
        if swap:
            m, p = exchange_parameters(m, p, first, x)
        y_at, held_at = swap.get(y, y), swap.get(at, at)
        lm, forms, higher = linear_model(m), multilinear_forms(m), higher_forms(m)
        hopf_rows, bautin, lpc_rows, region_rows, per_Kc = [], [], [], [], {}
        for Kc in at_values:
            marks = axes.marks(continuation.get("branches", []), nonlinear.get("Kn", []), Kc, params)
            ch = design_chart(m, lm, forms, higher, p, y_at, held_at, Kc, axes.x_range, settings, y_marks=marks,
                              simulation=sim)
            print(f"{v}, {at} = {Kc:g}: {x}0* = {ch.R0}, {len(ch.bautin)} Bautin point(s), {len(ch.lpc)} folds on "
                  f"the curve, checks {ch.check_counts()}", file=sys.stderr, flush=True)
            bautin += ch.bautin
            lpc_rows += ch.lpc
            region_rows += ch.regions
            if ch.R0 is not None and not hopf_rows:
                curve, q, hopf_rows, curve_bautin = held_hopf_curve(m, lm, forms, higher, p, ch, y_at, held_at,
                                                                    axes.x_range, axes.at_range)
                bautin += curve_bautin
                checks += chart_crosscheck_rows(m, q, curve, ch, y_at, held_at, axes.x_range, axes.at_range,
                                                settings.y_range, {"variant": v}, auto_runner, names)
            per_Kc[f"{Kc:g}"] = held_value_summary(ch, marks, law if x == "R" else None, names)
            cases = axes.case_marks(simulation.get("cases", {}), Kc, params)
            data = chart_plot_data(ch, axes.x_range)
            tag = "" if len(at_values) == 1 else f"_{at}{Kc:g}"
            # The paper's R axis and its zoom on R0*; another x, its name and the Hopf point.
            labels = {"parameter": x, "ylabel": axis_label(y), "marks": cases, "mark_label": "paper's case",
                      **({"xlabel": r"$R$ [$\Omega$]", "zoom_title": r"zoom on $R_0^*$"} if x == "R"
                         else {"xlabel": axis_label(x)})}
            plot_design_chart(data, f"controller design chart, {v} model, {at} = {Kc:g}",
                              [out_dir / f"chart{tag}_{v}.png", out_dir / f"chart{tag}_{v}.svg"], **labels)
            if x == "R":
                plot_design_chart(data, f"controller design chart in winding temperature, {v} model, {at} = {Kc:g}",
                                  [out_dir / f"chart_T{tag}_{v}.png", out_dir / f"chart_T{tag}_{v}.svg"],
                                  **{**labels, "xlabel": temperature_axis(law)[2]}, to_x=law.temperature)
        write_csv(axes.rename(hopf_rows), [names[k] for k in ("held", "R")] + ["omega0", "l1"],
                  out_dir / f"hopf_curve_{v}.csv")
        write_json(axes.rename(bautin), out_dir / f"bautin_{v}.json")
        write_csv(axes.rename(lpc_rows), [names[k] for k in ("held", "y", "R", "amplitude")] + ["period"],
                  out_dir / f"lpc_curve_{v}.csv")
        write_csv(axes.rename(region_rows), [names.get(k, k) for k in REGION_COLUMNS], out_dir / f"regions_{v}.csv")
        summary[v] = per_Kc
    write_json(summary, out_dir / "chart.json")
    write_csv(checks, CROSSCHECK_COLUMNS, out_dir / "crosscheck.csv")
