"""Winding temperature and stator resistance: the copper law, both ways.

The paper motivates the changes in R by winding temperature; every stability boundary
in R is also reported as the critical winding temperature,
``R(T) = R_ref (1 + alpha_Cu (T - T_ref))``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

__all__ = ["CopperLaw", "critical_temperatures", "critical_temperature", "scenario_law", "temperature_axis", "TEMPERATURE_COLUMNS",
           "OPERATING_RANGE"]

TEMPERATURE_COLUMNS = ("variant", "system", "Kc", "kind", "R", "T_crit", "boundary", "loses_stability",
                       "physical")


@dataclass(frozen=True)
class CopperLaw:
    """Linear resistance–temperature law of a copper winding.

    Attributes
    ----------
    R_ref : float
        Resistance [ohm] at the reference temperature.
    T_ref : float
        Reference temperature [deg C].
    alpha_Cu : float
        Temperature coefficient [1/K] (copper: 0.00393 at 20 deg C).
    """

    R_ref: float
    T_ref: float = 20.0
    alpha_Cu: float = 0.00393

    @classmethod
    def from_config(cls, section: Mapping) -> "CopperLaw":
        return cls(R_ref=float(section["R_ref"]), T_ref=float(section.get("T_ref", 20.0)),
                   alpha_Cu=float(section.get("alpha_Cu", 0.00393)))

    def resistance(self, T: float) -> float:
        """R(T) [ohm]."""
        return self.R_ref * (1.0 + self.alpha_Cu * (T - self.T_ref))

    def temperature(self, R: float) -> float:
        """The winding temperature [deg C] at which the resistance is ``R``."""
        return self.T_ref + (R / self.R_ref - 1.0) / self.alpha_Cu


def scenario_law(section: Mapping | None) -> CopperLaw | None:
    """A study scenario's copper law from its ``temperature`` section (None without one)."""
    return CopperLaw.from_config(section) if section else None


def critical_temperature(law: CopperLaw | None, R: float) -> dict:
    """``T_crit``, the winding temperature at the resistance ``R`` by the law, and ``physical``,
    whether it lies in :data:`OPERATING_RANGE`; empty without a law (the keys a crossing gains)."""
    if law is None:
        return {}
    T = law.temperature(R)
    return {"T_crit": T, "physical": OPERATING_RANGE[0] <= T <= OPERATING_RANGE[1]}


def temperature_axis(law: CopperLaw | None) -> tuple | None:
    """A figure's second x axis in winding temperature (the law's both ways and its label), None
    without a law (:func:`cutterdyn.figures.style.add_secondary_x_axis`)."""
    if law is None:
        return None
    return law.temperature, law.resistance, "winding temperature [°C] (copper law)"


# The operating range of a mining motor winding: from a -40 deg C ambient (cold start)
# to the 180 deg C limit of class-H insulation. A boundary outside it is not reachable
# by heating or cooling the winding.
OPERATING_RANGE = (-40.0, 180.0)


def critical_temperatures(hopf_rows: Sequence[Mapping[str, str]], law: CopperLaw) -> list[dict]:
    """Each crossing of ``hopf_points.csv`` as a critical winding temperature.

    Parameters
    ----------
    hopf_rows : sequence of mapping
        Rows of ``hopf_points.csv`` (text values).
    law : CopperLaw

    Returns
    -------
    list of dict
        One row per crossing, with ``T_crit`` and whether it lies in a physical range.
    """
    out = []
    for r in hopf_rows:
        R = float(r["R0"])
        T = law.temperature(R)
        out.append({"variant": r["variant"], "system": r["system"], "Kc": float(r["Kc"]), "kind": r["kind"],
                    "R": R, "T_crit": T, "boundary": r["boundary"] == "true",
                    "loses_stability": r["loses_stability"] == "true",
                    "physical": OPERATING_RANGE[0] <= T <= OPERATING_RANGE[1]})
    return out
