"""The design chart over any axes: the chart of :mod:`cutterdyn.bifurcation.chart`, which works in
the places R (continued), Kn (stepped) and Kc (held), run over any three parameters of a model by
relabelling them (:func:`cutterdyn.model.relabel.relabel_parameters`), with its results named
back after those parameters; the Hopf curve in (x, held) through the first Hopf point found; the
values each configured branch and figure case marks on it; and what the chart says at each held
value (the soft-onset y, the widest bistable interval at each marked y).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..linear.equilibria import EquilibriumError, nearest_equilibrium
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from ..nonlinear.second_lyapunov import HigherForms
from ..parameters import with_parameters
from .chart import ChartSettings, DesignChart, design_chart
from .codim2 import HopfCurve, continue_hopf_curve

__all__ = ["ChartAxes", "held_hopf_curve", "held_value_summary", "chart_plot_data", "axis_label", "chart_over"]


@dataclass(frozen=True)
class ChartAxes:
    """The chart's parameters: x continued (in R's place), y stepped (in Kn's), the held one (in
    Kc's) at its values, and the windows of x and of the held parameter's Hopf curve."""

    x: str
    y: str
    at: str
    at_values: tuple[float, ...]
    x_range: tuple[float, float]
    at_range: tuple[float, float]
    measured: str  # the model's measured state, whose amplitude the folds give

    @property
    def places(self) -> dict[str, str]:
        """The relabelling that puts the axes in the chart's places."""
        return {"R": self.x, "Kn": self.y, "Kc": self.at}

    @property
    def names(self) -> dict[str, str]:
        """The chart's result keys renamed after the axes (``R_from`` becomes ``<x>_from``, ...) and
        the measured state (``amplitude`` becomes ``amplitude_<state>``)."""
        x = self.x
        return {"R": x, "Kn": self.y, "Kc": self.at, "R_from": f"{x}_from", "R_to": f"{x}_to",
                "R_sample": f"{x}_sample", "amplitude": f"amplitude_{self.measured}"}

    def rename(self, rows: Sequence[Mapping]) -> list[dict]:
        """Rows of the chart's results with their keys named after the axes."""
        names = self.names
        return [{names.get(k, k): v for k, v in r.items()} for r in rows]

    def value(self, entry: Mapping, name: str, params: Mapping[str, float]) -> float | None:
        """A branch's or case's value of a parameter: its own, else 0 for an absent gain, else the
        scenario's (None for an absent R, which a branch spans)."""
        if name in entry:
            return float(entry[name])
        return None if name == "R" else 0.0 if name in ("Kc", "Kn") else float(params[name])

    def marks(self, branches: Sequence[Mapping], nonlinear_Kn: Sequence[float], held: float,
              params: Mapping[str, float]) -> list[float]:
        """The y values the chart's grid must hold at one held value: those of the configured
        controlled branches there, and the nonlinear stage's Kn where y is Kn."""
        ys = {self.value(b, self.y, params) for b in branches
              if b["system"] == "controlled" and self.value(b, self.y, params) is not None
              and np.isclose(self.value(b, self.at, params) or 0.0, held)}
        return sorted(ys | ({float(k) for k in nonlinear_Kn} if self.y == "Kn" else set()))

    def case_marks(self, cases: Mapping[str, Mapping], held: float, params: Mapping[str, float]) -> list:
        """(label, x, y) of each controlled figure case at one held value."""
        return [(f"Fig. {c.get('figure', name)}", self.value(c, self.x, params), self.value(c, self.y, params))
                for name, c in cases.items()
                if c["system"] == "controlled" and np.isclose(self.value(c, self.at, params) or 0.0, held)
                and self.value(c, self.x, params) is not None and self.value(c, self.y, params) is not None]


def held_hopf_curve(model: StateModel, lm: LinearModel, forms: MultilinearForms, higher: HigherForms,
                    p: np.ndarray, chart: DesignChart, held: float, axes: ChartAxes
                    ) -> tuple[HopfCurve, np.ndarray, list[dict], list[dict]]:
    """The Hopf curve in (x, held) through the chart's Hopf point at one held value, l1 along it at
    the chart's first y; with the parameters at its start, its rows (``hopf_curve_<variant>.csv``,
    in the chart's places) and the Bautin points on it."""
    q = with_parameters(p, model.parameter_names, R=chart.R0, Kc=held, Kn=chart.y_start)
    x = nearest_equilibrium(lm, q)
    if x is None:
        raise EquilibriumError("no operating equilibrium at the chart's Hopf point")
    curve = continue_hopf_curve(model, lm, forms, q, "Kc", x, chart.omega0, axes.x_range, axes.at_range,
                                higher=higher)
    rows = [{"Kc": k, "R": r, "omega0": w, "l1": l} for r, k, w, l in
            zip(curve.R, curve.other, curve.omega0, curve.l1)]
    bautin = [{"Kc": b.gains["Kc"], "R": b.R, "Kn": chart.y_start, "omega0": b.omega0, "l2": b.l2}
              for b in curve.bautin]
    return curve, q, rows, bautin


def held_value_summary(chart: DesignChart, marks: Sequence[float], law: CopperLaw | None,
                       names: Mapping[str, str]) -> dict:
    """What the chart says at one held value: the soft-onset y, the widest bistable interval in
    x (and, x being R, in temperature) at each configured y, whether each removes the
    bistability, the check counts. Keys carry the axes' names (``at_Kn``, ``bistable_R``)."""
    x, y = names["R"], names["Kn"]
    out = {"R0": chart.R0, "omega0": chart.omega0,
           "bautin": [{names.get(k, k): v for k, v in b.items()} for b in chart.bautin],
           "check_counts": chart.check_counts(), "soft_onset": None, f"at_{y}": {}}
    for b in chart.bautin:
        out["soft_onset"] = {y: b["Kn"], "side": b["soft_side"]}  # where l1 < 0: supercritical
    for k in marks:
        rows = [r for r in chart.regions if np.isclose(r["Kn"], k) and r["label"] == "bistable"]
        widest = max(rows, key=lambda r: r["R_to"] - r["R_from"], default=None)
        found = {f"bistable_{x}": [widest["R_from"], widest["R_to"]] if widest else None}
        if law is not None:
            found["bistable_T"] = [law.temperature(widest["R_from"]), law.temperature(widest["R_to"])] if widest else None
        out[f"at_{y}"][f"{k:g}"] = {**found, "bistable": widest is not None}
    return out


def chart_plot_data(chart: DesignChart, x_range: tuple[float, float]) -> dict:
    """The chart as :func:`cutterdyn.figures.chart.plot_design_chart` draws it."""
    return {"regions": chart.regions, "Kn_grid": chart.Kn_grid.tolist(), "R0": chart.R0, "hopf_line": chart.hopf_line,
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
    search's first).

    The three parameters are put in the chart's places R, Kn and Kc
    (:func:`cutterdyn.model.relabel.place_parameters`); the chart's results stay in those places,
    which :class:`ChartAxes` names back.
    """
    from ..model.relabel import place_parameters

    names = model.parameter_names
    placed, q = place_parameters(model, p, {"R": names[0], "Kn": y, "Kc": held})
    return design_chart(placed, LinearModel(placed), MultilinearForms(placed), HigherForms(placed), q,
                        float(p[list(names).index(held)]), tuple(x_range), settings, seeds=seeds)
