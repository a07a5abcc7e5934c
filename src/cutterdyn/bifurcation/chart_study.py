"""The design chart over named axes: the chart of :mod:`cutterdyn.bifurcation.chart` (x the
continued parameter, y stepped, one held), its results' keys named after those parameters and
the measured state; the Hopf curve in (x, held) through the first Hopf point found; and what
the chart says at each held value (the soft-onset y, the widest bistable interval at each
marked y).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..linear.equilibria import EquilibriumError, nearest_equilibrium
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from ..nonlinear.second_lyapunov import HigherForms
from ..parameters import with_continued, with_parameters
from .chart import ChartSettings, DesignChart, design_chart
from .codim2 import HopfCurve, continue_hopf_curve

__all__ = ["chart_names", "rename_rows", "held_hopf_curve", "held_value_summary", "chart_plot_data", "axis_label", "chart_over"]


def chart_names(x: str, y: str, held: str, measured: str) -> dict[str, str]:
    """The chart's result keys (:mod:`cutterdyn.bifurcation.chart`'s) renamed after its three
    parameters and the measured state."""
    return {"R": x, "y": y, "held": held, "R_from": f"{x}_from", "R_to": f"{x}_to", "R_sample": f"{x}_sample",
            "amplitude": f"amplitude_{measured}"}


def rename_rows(rows: Sequence[Mapping], names: Mapping[str, str]) -> list[dict]:
    """Rows of the chart's results with their keys renamed by ``names`` (:func:`chart_names`)."""
    return [{names.get(k, k): v for k, v in r.items()} for r in rows]


def held_hopf_curve(model: StateModel, lm: LinearModel, forms: MultilinearForms, higher: HigherForms,
                    p: np.ndarray, chart: DesignChart, y: str, held: str, x_range: tuple[float, float],
                    held_range: tuple[float, float]) -> tuple[HopfCurve, np.ndarray, list[dict], list[dict]]:
    """The Hopf curve in (x, ``held``) through the chart's Hopf point, l1 along it at the chart's
    first y; with the parameters at its start, its rows (``held``, ``R``, ``omega0``, ``l1``) and
    the Bautin points on it."""
    q = with_continued(with_parameters(p, model.parameter_names, **{held: chart.held, y: chart.y_start}), chart.R0)
    x = nearest_equilibrium(lm, q)
    if x is None:
        raise EquilibriumError("no operating equilibrium at the chart's Hopf point")
    curve = continue_hopf_curve(model, lm, forms, q, held, x, chart.omega0, x_range, held_range, higher=higher)
    rows = [{"held": k, "R": r, "omega0": w, "l1": l} for r, k, w, l in
            zip(curve.R, curve.other, curve.omega0, curve.l1)]
    bautin = [{"held": b.gains[held], "R": b.R, "y": chart.y_start, "omega0": b.omega0, "l2": b.l2}
              for b in curve.bautin]
    return curve, q, rows, bautin


def held_value_summary(chart: DesignChart, marks: Sequence[float], law: CopperLaw | None,
                       names: Mapping[str, str]) -> dict:
    """What the chart says at one held value: the soft-onset y, the widest bistable interval in
    x (and, x being R, in temperature) at each configured y, whether each removes the
    bistability, the check counts. Keys carry the axes' names (``at_<y>``, ``bistable_<x>``)."""
    x, y = names["R"], names["y"]
    out = {"R0": chart.R0, "omega0": chart.omega0,
           "bautin": [{names.get(k, k): v for k, v in b.items()} for b in chart.bautin],
           "check_counts": chart.check_counts(), "soft_onset": None, f"at_{y}": {}}
    for b in chart.bautin:
        out["soft_onset"] = {y: b["y"], "side": b["soft_side"]}  # where l1 < 0: supercritical
    for k in marks:
        rows = [r for r in chart.regions if np.isclose(r["y"], k) and r["label"] == "bistable"]
        widest = max(rows, key=lambda r: r["R_to"] - r["R_from"], default=None)
        found = {f"bistable_{x}": [widest["R_from"], widest["R_to"]] if widest else None}
        if law is not None:
            found["bistable_T"] = [law.temperature(widest["R_from"]), law.temperature(widest["R_to"])] if widest else None
        out[f"at_{y}"][f"{k:g}"] = {**found, "bistable": widest is not None}
    return out


def chart_plot_data(chart: DesignChart, x_range: tuple[float, float]) -> dict:
    """The chart as :func:`cutterdyn.figures.chart.plot_design_chart` draws it."""
    return {"regions": chart.regions, "y_grid": chart.y_grid.tolist(), "R0": chart.R0, "hopf_line": chart.hopf_line,
            "special_at": chart.special_at, "other_lines": chart.other_lines, "lpc": chart.lpc,
            "bautin": chart.bautin, "R_window": list(x_range)}


def axis_label(name: str) -> str:
    """A parameter's axis label: K_n, K_c, ... as mathtext, others as they are."""
    if len(name) > 1 and name[0] == "K":
        return f"${name[0]}_{name[1:]}$" if len(name) == 2 else f"${name[0]}_{{{name[1:]}}}$"
    return name


def chart_over(model: StateModel, p: np.ndarray, x_range: tuple[float, float], y: str, held: str,
               settings: ChartSettings, seeds: Sequence | None = None) -> DesignChart:
    """The design chart of any model over (its first parameter, ``y``), ``held`` at its value in p,
    of the equilibrium branch through ``seeds`` (states at the range's foot; None: the multistart
    search's first). Its results' keys are the chart's (:func:`chart_names` names them)."""
    return design_chart(model, LinearModel(model), MultilinearForms(model), HigherForms(model), p, y, held,
                        float(p[list(model.parameter_names).index(held)]), tuple(x_range), settings, seeds=seeds)
