"""The settings of the linear analysis (the config's ``stability`` section), with their defaults.

The one place of these defaults: the workflow reads them here when it builds its job graph (this
module imports nothing heavy), and every stage builds its settings with :meth:`from_config`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

__all__ = ["StabilitySettings"]


@dataclass(frozen=True)
class StabilitySettings:
    """Numerical settings of the stability stage (from the config's ``stability``).

    Attributes
    ----------
    R_range : (float, float)
        The resistance range searched for crossings; also the window of the continuation and
        of the design chart in R.
    n_grid : int
        Grid points of the crossing search.
    omega_range : (float, float)
        The speeds at which the equilibrium search starts.
    n_starts : int
        Starts of the equilibrium search.
    Kc_values : tuple of float
        The controller gains the controlled system is analysed at.
    Kc_range : (float, float) or None
        ``map.Kc_range``: the Kc window of the stability map and of the design chart's Hopf
        curve in (R, Kc); None for the default, from 0 to the larger of 2.5 and the largest Kc.
    n_R, n_Kc : int
        The stability map's grid.
    """

    R_range: tuple[float, float] = (0.01, 0.2)
    n_grid: int = 400
    omega_range: tuple[float, float] = (-500.0, 500.0)
    n_starts: int = 41
    Kc_values: tuple[float, ...] = (0.0,)
    Kc_range: tuple[float, float] | None = None
    n_R: int = 120
    n_Kc: int = 41

    @property
    def Kc_window(self) -> tuple[float, float]:
        """The Kc window of the map and of the chart's Hopf curve (see :attr:`Kc_range`)."""
        return self.Kc_range if self.Kc_range is not None else (0.0, max([2.5, *self.Kc_values]))

    @classmethod
    def from_config(cls, section: Mapping | None) -> "StabilitySettings":
        """Build from the config's ``stability`` section (missing keys: defaults)."""
        s = dict(section or {})
        mp = dict(s.get("map", {}))
        kw = {}
        if "R_range" in s:
            kw["R_range"] = tuple(s["R_range"])
        if "n_grid" in s:
            kw["n_grid"] = int(s["n_grid"])
        if "equilibrium_omega_range" in s:
            kw["omega_range"] = tuple(s["equilibrium_omega_range"])
        if "Kc" in s:
            kw["Kc_values"] = tuple(float(k) for k in s["Kc"])
        if "Kc_range" in mp:
            kw["Kc_range"] = tuple(mp["Kc_range"])
        for key in ("n_R", "n_Kc"):
            if key in mp:
                kw[key] = int(mp[key])
        return cls(**kw)
