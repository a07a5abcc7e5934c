"""The linear analysis of one scenario, eqs (18)–(32): every crossing of each system and gain
in the R range, the stability boundary, the equilibria and spectra at given R, and the rows of
``hopf_points.csv``.

Every result is cached, so the claims measured on one analysis (:mod:`cutterdyn.claims`) and a
calibration's many evaluations share one computation of each.
"""

from __future__ import annotations

from typing import Callable, Mapping, Sequence

import numpy as np

from ..parameters import parameter_vector
from .crossings import Crossing, boundary_crossing, find_crossings, split_eigenvalues
from .equilibria import find_equilibria, nearest_equilibrium
from .numeric import LinearModel
from .settings import StabilitySettings

__all__ = ["StabilitySettings", "StabilityAnalysis", "HOPF_COLUMNS", "boundary_row"]

HOPF_COLUMNS = ("variant", "system", "Kc", "R0", "omega0", "dRe_dR", "dIm_dR", "kind", "loses_stability",
                "boundary", "others", "p_positive", "delta_positive", "delta_zero", "transversal", "dDelta_dR")


class StabilityAnalysis:
    """Linear analysis of one scenario for every variant, system and gain.

    Parameters
    ----------
    linear_models : mapping
        ``{(variant, system): LinearModel}``.
    params : mapping
        The scenario's parameters.
    settings : StabilitySettings
    """

    def __init__(self, linear_models: Mapping[tuple[str, str], LinearModel], params: Mapping[str, float],
                 settings: StabilitySettings):
        self.lms = linear_models
        self.params = dict(params)
        self.settings = settings
        self._cache: dict = {}

    def vector(self, **overrides: float) -> np.ndarray:
        """The scenario's parameter vector with overrides (e.g. Kc, R)."""
        return parameter_vector(self.params, **overrides)

    @staticmethod
    def gains(system: str, Kc: float | None) -> dict:
        """The gain overrides of a system: Kc for the controlled one, none for the original."""
        return {"Kc": float(Kc)} if system == "controlled" and Kc is not None else {}

    @staticmethod
    def key(kind: str, variant: str, system: str, Kc: float | None, *R: float) -> tuple:
        """The cache key of one result: the original system has no gain."""
        return (kind, variant, system, None if system == "original" else float(Kc or 0.0), *map(float, R))

    def memo(self, key: tuple, compute: Callable[[], object]) -> object:
        """The cached result under ``key`` (from :meth:`key`), computed once."""
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    def crossings(self, variant: str, system: str, Kc: float | None = None) -> list[Crossing]:
        """All crossings in the configured R range (cached)."""
        def compute():
            p = self.vector(**self.gains(system, Kc))
            s = self.settings
            return find_crossings(self.lms[(variant, system)], p, s.R_range, s.n_grid)[0]

        return self.memo(self.key("crossings", variant, system, Kc), compute)

    def boundary(self, variant: str, system: str, Kc: float | None = None) -> Crossing | None:
        """The Hopf point bounding the stable region from below, as in the paper:
        the largest R0 at which a pair crosses with every other eigenvalue stable and
        the equilibrium stable for R > R0 (d Re λ/dR < 0)."""
        return boundary_crossing(self.crossings(variant, system, Kc))

    def absence(self, variant: str, system: str, Kc: float | None) -> str:
        """Why there is no boundary Hopf point: the crossings the R range holds, if any."""
        found = self.crossings(variant, system, Kc)
        lo, hi = self.settings.R_range
        where = f"{system} system" + (f", Kc = {Kc:g}" if system == "controlled" and Kc is not None else "")
        if not found:
            what = "the spectrum does not cross the imaginary axis"
        else:
            what = "crossings: " + "; ".join(
                f"{c.kind} at R = {c.value:.6g}" + ("" if c.loses_stability else " (others unstable)")
                for c in found)
        return f"no Hopf point bounding a stable region in R in [{lo:g}, {hi:g}] ({where}; {what})"

    def equilibria(self, variant: str, system: str, Kc: float | None = None, R: float | None = None
                   ) -> list[np.ndarray]:
        """Equilibria in the searched region at the scenario's R (or ``R``)."""
        over = self.gains(system, Kc)
        if R is not None:
            over["R"] = R
        s = self.settings
        return find_equilibria(self.lms[(variant, system)], self.vector(**over), s.omega_range, s.n_starts)

    def equilibrium(self, variant: str, system: str, Kc: float | None, R: float) -> np.ndarray | None:
        """The equilibrium nearest the origin at R (cached)."""
        def compute():
            s = self.settings
            return nearest_equilibrium(self.lms[(variant, system)], self.vector(**self.gains(system, Kc), R=R),
                                       s.omega_range, s.n_starts)

        return self.memo(self.key("equilibrium", variant, system, Kc, R), compute)

    def jacobian(self, variant: str, system: str, Kc: float | None, R: float) -> np.ndarray | None:
        """The Jacobian at the equilibrium nearest the origin at R (None without one)."""
        x = self.equilibrium(variant, system, Kc, R)
        if x is None:
            return None
        return self.lms[(variant, system)].jacobian(x, self.vector(**self.gains(system, Kc), R=R))

    def eigenvalues(self, variant: str, system: str, Kc: float | None, R: float) -> np.ndarray | None:
        """Eigenvalues of the Jacobian at the equilibrium nearest the origin, at R (cached)."""
        def compute():
            J = self.jacobian(variant, system, Kc, R)
            return None if J is None else np.linalg.eigvals(J)

        return self.memo(self.key("eig", variant, system, Kc, R), compute)

    def split(self, variant: str, system: str, Kc: float | None, R: float) -> tuple[complex, np.ndarray]:
        """:func:`split_eigenvalues` of :meth:`eigenvalues` (cached: every eigenvalue claim at R reads it)."""
        return self.memo(self.key("split", variant, system, Kc, R),
                         lambda: split_eigenvalues(self.eigenvalues(variant, system, Kc, R)))

    def hopf_rows(self, variants: Sequence[str], Kc_values: Sequence[float],
                  systems: Sequence[str] = ("original", "controlled")) -> list[dict]:
        """One row per crossing: the original system, and the controlled one per Kc."""
        rows = []
        for v in variants:
            for system, gains in [(s, [0.0] if s == "original" else list(Kc_values)) for s in systems]:
                for Kc in gains:
                    b = self.boundary(v, system, Kc)
                    for c in self.crossings(v, system, Kc):
                        cond = c.conditions
                        rows.append({
                            "variant": v, "system": system, "Kc": Kc, "R0": c.value, "omega0": c.omega0,
                            "dRe_dR": c.dRe, "dIm_dR": c.dIm, "kind": c.kind,
                            "loses_stability": c.loses_stability, "boundary": c is b,
                            "others": " ".join(f"{e.real:.6g}{e.imag:+.6g}j" for e in c.others),
                            **cond, "dDelta_dR": c.dDelta,
                        })
        return rows


def boundary_row(rows: Sequence[Mapping], variant: str, system: str, Kc: float | None) -> Mapping | None:
    """The boundary Hopf point of (variant, system, Kc) in ``hopf_points.csv`` rows, or None."""
    for r in rows:
        if (r["variant"] == variant and r["system"] == system and r["kind"] == "hopf"
                and str(r["boundary"]).lower() == "true"
                and (system == "original" or np.isclose(float(r["Kc"]), float(Kc or 0.0)))):
            return r
    return None
