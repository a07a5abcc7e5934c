"""A study scenario's design chart (``chart:`` in the scenario): the chart of
:mod:`cutterdyn.bifurcation.chart` over (its continuation parameter, ``y``), ``held`` at its value;
its regions, Bautin points and fold-of-cycles curve named after the scenario's parameters
(``chart.json``), and drawn (``chart.png``; under the scenario's ``temperature`` law with a
winding-temperature axis on top, and the Hopf point's critical temperature in the record).
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

from ..bifurcation.chart import ChartSettings
from ..bifurcation.chart_study import axis_label, chart_names, chart_over, chart_plot_data, rename_rows
from ..figures.chart import plot_design_chart
from ..figures.style import literal
from ..files import write_json
from ..linear.temperature import critical_temperature, scenario_law, temperature_axis
from ..model.state_model import StateModel, load_model_record
from ..pipeline.loader import ConfigError
from ..pipeline.scenarios import resolve_model_scenario

__all__ = ["scenario_chart", "run_scenario_chart"]


def scenario_chart(config: Mapping, name: str, model: StateModel | None = None) -> tuple[dict, dict]:
    """The chart of scenario ``name``: its JSON record and what its figure draws.

    ``model``: the scenario's model already built (its study record), else built from the config."""
    spec = config["scenarios"][name]
    section = spec["chart"]
    key = f"scenarios.{name}.chart"
    sc = resolve_model_scenario(config, name, model=model)
    x, held = sc.chart_axes(section["y"], section.get("held"), f"{key}.y", f"{key}.held")
    y = section["y"]
    lo, hi = (float(v) for v in section["y_range"])
    if not lo < hi:
        raise ConfigError(f"{key}.y_range", section["y_range"], "must satisfy LO < HI")
    x_range = tuple(float(v) for v in spec["range"])
    settings = ChartSettings.from_config({"check_n_y": 0, **section})
    ch = chart_over(sc.model, sc.parameters, x_range, y, held, settings,
                    seeds=sc.equilibrium_seeds(sc.parameters, x_range[0]))
    names = chart_names(x, y, held, sc.model.measured_state)
    value = float(sc.parameters[sc.model.parameter_names.index(held)])
    hopf = None if ch.R0 is None else {x: ch.R0, "omega0": ch.omega0,
                                       **critical_temperature(scenario_law(sc.temperature), ch.R0)}
    record = {"scenario": name, "x": x, "y": y, "held": {held: value}, "hopf": hopf,
              "bautin": rename_rows(ch.bautin, names), "fold_of_cycles": rename_rows(ch.lpc, names),
              "regions": rename_rows(ch.regions, names),
              "y_grid": ch.y_grid.tolist()}
    return record, chart_plot_data(ch, x_range)


def run_scenario_chart(config: Mapping, name: str, out_dir: str | Path, model_record: str | Path) -> dict:
    """:func:`scenario_chart` of the model in its record (``model_record``'s), written: ``chart.json``
    and ``chart.png``."""
    out_dir = Path(out_dir)
    record, plot = scenario_chart(config, name, load_model_record(model_record))
    title = f"{literal(config['scenarios'][name].get('title', name))}: design chart in ({record['x']}, {record['y']})"
    plot_design_chart(plot, title, [out_dir / "chart.png"], parameter=record["x"], xlabel=record["x"],
                      ylabel=axis_label(record["y"]), secondary_x=temperature_axis(scenario_law(config["scenarios"][name].get("temperature"))))
    write_json(record, out_dir / "chart.json")
    for b in record["bautin"]:
        print(f"{name}: Bautin point at {record['x']} = {b[record['x']]:.10g}, {record['y']} = {b[record['y']]:.10g}")
    return record
