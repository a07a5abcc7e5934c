"""Stability over grids, for the report's curves and maps: the Hurwitz determinants and the
spectrum along R (``hurwitz_scan.csv``), the stability map over (R, Kc)
(``stability_map_<variant>.csv``), and the equilibria found at the scenario's R
(``equilibria.json``).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..parameters import parameter_vector
from .analysis import StabilityAnalysis
from .equilibria import EquilibriumError, nearest_equilibrium, scan_R
from .numeric import LinearModel

__all__ = ["stability_map", "MAP_COLUMNS", "map_rows", "scan_rows", "scan_columns", "equilibria_report"]

MAP_COLUMNS = ("R", "Kc", "n_unstable", "max_re", "delta_crit", "p_last")


def stability_map(lm: LinearModel, params: Mapping[str, float], R_values: np.ndarray, Kc_values: np.ndarray
                  ) -> dict[str, np.ndarray]:
    """Sample stability over an (R, Kc) grid of the controlled system.

    Returns
    -------
    dict
        ``n_unstable``, ``max_re``, ``delta_crit`` (Δ_{n-1}), ``p_last`` (p_n), each of
        shape (len(Kc_values), len(R_values)); the equilibrium is followed along R.
    """
    shape = (len(Kc_values), len(R_values))
    out = {k: np.full(shape, np.nan) for k in ("n_unstable", "max_re", "delta_crit", "p_last")}
    for i, Kc in enumerate(Kc_values):
        p = parameter_vector(params, Kc=float(Kc), R=float(R_values[0]))
        # The equilibrium nearest the origin (find_equilibria's first), for one Newton step
        # where the origin is itself one, not 41.
        x0 = nearest_equilibrium(lm, p)
        if x0 is None:
            continue
        try:
            scan = scan_R(lm, p, R_values, x0)
        except EquilibriumError:
            continue
        scale = np.maximum(1.0, np.max(np.abs(scan.eig), axis=1))
        out["n_unstable"][i] = np.sum(scan.eig.real > 1e-9 * scale[:, None], axis=1)
        out["max_re"][i] = np.max(scan.eig.real, axis=1)
        out["delta_crit"][i] = scan.delta[:, lm.n - 2]
        out["p_last"][i] = scan.p[:, -1]
    return out


def map_rows(R_grid: np.ndarray, Kc_grid: np.ndarray, data: Mapping[str, np.ndarray]) -> list[dict]:
    """The rows of a stability map's file (:data:`MAP_COLUMNS`), Kc slowest."""
    return [{"R": float(R_grid[j]), "Kc": float(Kc_grid[i]),
             **{k: float(data[k][i, j]) for k in MAP_COLUMNS[2:]}}
            for i in range(len(Kc_grid)) for j in range(len(R_grid))]


def scan_rows(sa: StabilityAnalysis, variants: Sequence[str], Kc_values: Sequence[float], n: int) -> list[dict]:
    """Hurwitz determinants and spectrum along R, for the report's curves: the original system
    and the controlled one at each Kc, the equilibrium followed from the range's lower end."""
    lo, hi = sa.settings.R_range
    R = np.linspace(lo, hi, n)
    rows = []
    for v in variants:
        for system, gains in (("original", [0.0]), ("controlled", list(Kc_values))):
            lm = sa.lms[(v, system)]
            for Kc in gains:
                x0 = sa.equilibrium(v, system, Kc, lo)
                if x0 is None:
                    continue
                p = sa.vector(**sa.gains(system, Kc))
                try:
                    scan = scan_R(lm, p, R, x0)
                except EquilibriumError:
                    continue
                for k in range(n):
                    row = {"variant": v, "system": system, "Kc": Kc, "R": float(R[k]),
                           "max_re": float(np.max(scan.eig[k].real))}
                    row.update({f"p{i + 1}": float(c) for i, c in enumerate(scan.p[k])})
                    row.update({f"Delta{i + 1}": float(d) for i, d in enumerate(scan.delta[k])})
                    rows.append(row)
    return rows


def scan_columns(n_max: int) -> list[str]:
    """The columns of ``hurwitz_scan.csv`` for models of up to ``n_max`` states."""
    return (["variant", "system", "Kc", "R", "max_re"] + [f"p{i}" for i in range(1, n_max + 1)]
            + [f"Delta{i}" for i in range(1, n_max + 1)])


def equilibria_report(sa: StabilityAnalysis, variants: Sequence[str], Kc_values: Sequence[float]) -> list[dict]:
    """The equilibria found at the scenario's R, per variant, system and Kc, and whether the one
    analysed (the nearest the origin) is unique in the searched region."""
    report = []
    lo, hi = sa.settings.omega_range
    for v in variants:
        for system, gains in (("original", [0.0]), ("controlled", Kc_values)):
            names = sa.lms[(v, system)].model.state_names
            for Kc in gains:
                eqs = sa.equilibria(v, system, Kc if system == "controlled" else None)
                report.append({
                    "variant": v, "system": system, "Kc": Kc, "R": sa.params["R"], "n_found": len(eqs),
                    "equilibria": [dict(zip(names, map(float, e))) for e in eqs],
                    "analysed": "the one nearest the origin" if eqs else None,
                    "note": ("no equilibrium" if not eqs else "unique" if len(eqs) == 1 else
                             f"not unique: {len(eqs)} equilibria") + f" with omega in [{lo:g}, {hi:g}] rad/s",
                })
    return report
