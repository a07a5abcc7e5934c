"""Special points of branches: their types and the rows of ``special_points.csv``.

Every continuation detects a special point as a sign change of a test function between two
accepted points and locates it along the step (:func:`cutterdyn.bifurcation.continuation.locate_zero`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["SpecialPoint", "special_point_columns", "EQUILIBRIUM_TYPES", "CYCLE_TYPES", "named_columns",
           "amplitude_bound_note"]

#: Types of special points on equilibrium branches: Hopf, limit (fold) and branch points.
EQUILIBRIUM_TYPES = ("HB", "LP", "BP")
#: On cycle branches: fold, period doubling, Neimark–Sacker (torus), branch point of cycles.
CYCLE_TYPES = ("LPC", "PD", "NS", "BPC")

_FIXED = ("model", "branch", "type", "period", "note")


def special_point_columns(context: tuple[str, ...], parameter: str, measured: str) -> tuple[str, ...]:
    """The columns of :meth:`SpecialPoint.row`: the ``context`` columns (a stage's: the model's
    variant, system and gains), then the point's, the continued parameter and the measured
    state's amplitude by their names, and the engine."""
    return (*context, "branch", "type", parameter, f"amplitude_{measured}", "period", "engine", "note")


def amplitude_bound_note(model, amplitude: np.ndarray, parameter: str, value: float) -> str:
    """The end note of a cycle branch at the amplitude bound (either engine's): the state of the largest
    amplitude, with its unit where ``model`` (a :class:`cutterdyn.model.state_model.StateModel`) has one."""
    k = int(np.argmax(amplitude))
    state = model.state_names[k]
    unit = model.state_units.get(state)
    return (f"amplitude bound reached: the {state} amplitude {amplitude[k]:.6g}{f' {unit}' if unit else ''} "
            f"at {parameter} = {value:.6g}")


def named_columns(parameter: str, measured: str) -> tuple[str, ...]:
    """The columns of a configured model's ``special_points.csv``: the continued parameter and the
    measured state's amplitude by their own names (``r``, ``amplitude_x``), no gains (a parameter
    named like a fixed column is ``parameter_<name>``)."""
    name = f"parameter_{parameter}" if parameter in _FIXED else parameter
    return ("model", "branch", "type", name, f"amplitude_{measured}", "period", "note")


@dataclass
class SpecialPoint:
    """A located special point (or a branch's END) on a branch.

    Attributes
    ----------
    type : str
        One of :data:`EQUILIBRIUM_TYPES`, :data:`CYCLE_TYPES`, or ``END``.
    branch : str
        Id of the branch it lies on.
    R : float
        The continued parameter's value.
    amplitude : float
        The measured state's (half its peak-to-peak); 0 on an equilibrium branch.
    period : float
        The cycle's period; for a Hopf point 2π/ω0; nan for LP and BP.
    x : numpy.ndarray
        The equilibrium, or the cycle's initial point.
    note : str
    data : dict
        Type-specific numbers (ω0, l1, the critical multipliers, ...).
    """

    type: str
    branch: str
    R: float
    amplitude: float = 0.0
    period: float = float("nan")
    x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    note: str = ""
    data: dict = field(default_factory=dict)

    def row(self, parameter: str, measured: str, **context) -> dict:
        """The row of ``special_points.csv`` under :func:`special_point_columns` (``context``: the
        stage's columns and the engine), the continued ``parameter`` and the ``measured`` state's
        amplitude by their names."""
        return {**context, "branch": self.branch, "type": self.type, parameter: self.R,
                f"amplitude_{measured}": self.amplitude, "period": self.period, "note": self.note}

    def named_row(self, columns: tuple[str, ...], model: str) -> dict:
        """The row under :func:`named_columns` ``columns``, of the model named ``model``."""
        return dict(zip(columns, (model, self.branch, self.type, self.R, self.amplitude, self.period,
                                  self.note)))
