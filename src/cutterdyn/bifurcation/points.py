"""Special points of branches: their types and the rows of ``special_points.csv``.

Every continuation detects a special point as a sign change of a test function between two
accepted points and locates it along the step (:func:`cutterdyn.bifurcation.continuation.locate_zero`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["SpecialPoint", "SPECIAL_POINT_COLUMNS", "EQUILIBRIUM_TYPES", "CYCLE_TYPES"]

#: Types of special points on equilibrium branches: Hopf, limit (fold) and branch points.
EQUILIBRIUM_TYPES = ("HB", "LP", "BP")
#: On cycle branches: fold, period doubling, Neimark–Sacker (torus), branch point of cycles.
CYCLE_TYPES = ("LPC", "PD", "NS", "BPC")

SPECIAL_POINT_COLUMNS = ("variant", "system", "Kc", "Kn", "branch", "type", "R", "amplitude_omega1", "period",
                         "engine", "note")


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
    amplitude_omega1 : float
        0 on an equilibrium branch.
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
    amplitude_omega1: float = 0.0
    period: float = float("nan")
    x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    note: str = ""
    data: dict = field(default_factory=dict)

    def row(self, **context) -> dict:
        """The row of ``special_points.csv`` (``context``: variant, system, Kc, Kn, engine)."""
        return {**context, "branch": self.branch, "type": self.type, "R": self.R,
                "amplitude_omega1": self.amplitude_omega1, "period": self.period, "note": self.note}
