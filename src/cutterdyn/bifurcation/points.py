"""Special points of branches, and the one root finder that locates them along a branch.

Both the equilibrium and the cycle continuation detect a special point as a sign change
of a test function between two accepted points, and locate it the same way: the point
at arclength ``s`` from the earlier one is corrected on the branch (the same predictor
direction and arclength condition as a step), and ``s`` is refined by the Illinois
variant of regula falsi until the test function's zero is bracketed to ``s_tol``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["SpecialPoint", "SPECIAL_POINT_COLUMNS", "locate_zero", "EQUILIBRIUM_TYPES", "CYCLE_TYPES"]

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


def locate_zero(test: Callable[[float], float], s1: float, psi0: float, psi1: float, s_tol: float,
                max_iter: int = 60) -> float:
    """The zero of ``test(s)`` on ``(0, s1)``, where ``test(0) = psi0`` and ``test(s1) = psi1``
    have opposite signs (Illinois regula falsi; bisection where the secant stalls).

    Returns the arclength ``s`` of the zero, bracketed to ``s_tol``.
    """
    a, b, fa, fb = 0.0, s1, psi0, psi1
    side = 0
    for _ in range(max_iter):
        if abs(b - a) <= s_tol:
            break
        s = (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)
        if not (min(a, b) < s < max(a, b)):
            s = 0.5 * (a + b)
        fs = test(s)
        for _ in range(8):  # no branch point there: move toward the earlier end, which is
            if np.isfinite(fs):
                break
            s = 0.5 * (a + s)
            fs = test(s)
        if not np.isfinite(fs):
            break
        if fs == 0.0:
            return s
        if np.sign(fs) == np.sign(fb):
            b, fb = s, fs
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = s, fs
            if side == 1:
                fb *= 0.5
            side = 1
    return (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)
