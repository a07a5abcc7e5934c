"""The paper's design chart as its config gives it (``chart``, with the ``continuation``
branches and ``simulation`` cases it marks): its axes and windows, its results' keys named
after them, and the values each controlled branch and figure case marks on it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..bifurcation.chart_study import chart_names, rename_rows

__all__ = ["ChartAxes"]


@dataclass(frozen=True)
class ChartAxes:
    """The chart's parameters: x continued, y stepped, the held one at its values, and the
    windows of x and of the held parameter's Hopf curve (:func:`cutterdyn.pipeline.selection.chart_axes`'s)."""

    x: str
    y: str
    at: str
    at_values: tuple[float, ...]
    x_range: tuple[float, float]
    at_range: tuple[float, float]
    measured: str  # the model's measured state, whose amplitude the folds give

    @property
    def names(self) -> dict[str, str]:
        """The chart's result keys renamed after the axes (``R`` and ``R_from`` become ``<x>`` and
        ``<x>_from``, ``y`` and ``held`` the two others' names, ...) and the measured state
        (``amplitude`` becomes ``amplitude_<state>``)."""
        return chart_names(self.x, self.y, self.at, self.measured)

    def rename(self, rows: Sequence[Mapping]) -> list[dict]:
        """Rows of the chart's results with their keys named after the axes."""
        return rename_rows(rows, self.names)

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
