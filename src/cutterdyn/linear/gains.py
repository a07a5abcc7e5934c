"""The Hopf search over a gain: every crossing of the imaginary axis as one gain (a
controller's Kc, a law's own parameter) runs over a range, at given R, the gain in R's place
of the crossing search (``gain_crossings.csv``).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..parameters import with_parameters
from .analysis import StabilityAnalysis
from .crossings import find_crossings_in
from .numeric import LinearModel

__all__ = ["GAIN_COLUMNS", "find_gain_crossings", "gain_search_rows"]

GAIN_COLUMNS = ("variant", "gain", "R", "range_from", "range_to", "value", "kind", "omega0", "dRe_dgain",
                "dIm_dgain", "loses_stability", "direction", "eig_re", "eig_im", "eig_agrees")
_EIG_RTOL = 1e-7   # the eigenvalue route's tolerance on Re λ = 0 and Im λ = ω0, relative to max(1, |λ|)


def find_gain_crossings(lm: LinearModel, p: np.ndarray, gain: str, R_values: Sequence[float],
                        value_range: tuple[float, float], n_grid: int = 400) -> list[dict]:
    """Every crossing of the imaginary axis as one gain runs over ``value_range``, at each R.

    The crossings are found on the Hurwitz determinants (:func:`cutterdyn.linear.crossings.find_crossings_in`,
    the gain in R's place); each is checked by a second route, the eigenvalues of the Jacobian
    at the crossing (``eig_re``, ``eig_im``: the eigenvalue nearest i ω0, ``eig_agrees``: Re λ = 0
    and Im λ = ω0 to ``_EIG_RTOL``). An R with no crossing in the range gets a row of kind
    ``none``. ``direction``: ``stabilizes`` where every other eigenvalue is stable and Re λ falls
    as the gain grows, ``destabilizes`` where it rises, ``among unstable modes`` otherwise.

    Returns
    -------
    list of dict
        Rows of :data:`GAIN_COLUMNS` (``variant`` left to the caller).
    """
    names = list(lm.model.parameter_names)
    if gain not in names:
        raise ValueError(f"{gain!r} is not a parameter of the model")
    rows = []
    for R in R_values:
        q = with_parameters(p, names, R=R)
        base = {"gain": gain, "R": float(R), "range_from": float(value_range[0]), "range_to": float(value_range[1])}
        found = find_crossings_in(lm.model, q, gain, value_range, n_grid)
        if not found:
            rows.append({**base, "kind": "none"})
        for c in found:
            row = {**base, "value": c.value, "kind": c.kind, "omega0": c.omega0, "dRe_dgain": c.dRe,
                   "dIm_dgain": c.dIm, "loses_stability": c.loses_stability,
                   "direction": ("among unstable modes" if not c.loses_stability else
                                 "stabilizes" if c.dRe < 0 else "destabilizes")}
            if c.kind != "unresolved":
                qc = with_parameters(q, names, **{gain: c.value})
                eig = np.linalg.eigvals(lm.jacobian(np.array(c.equilibrium, dtype=float), qc))
                lam = eig[np.argmin(np.abs(eig - 1j * c.omega0))]
                tol = _EIG_RTOL * max(1.0, float(np.max(np.abs(eig))))
                row.update(eig_re=float(lam.real), eig_im=float(abs(lam.imag)),
                           eig_agrees=bool(abs(lam.real) <= tol and abs(abs(lam.imag) - c.omega0) <= tol))
            rows.append(row)
    return rows


def gain_search_rows(sa: StabilityAnalysis, variants: Sequence[str], search: Mapping, n_grid: int,
                     R_default: float) -> tuple[list[dict], list[str]]:
    """The search over each gain of ``stability.gain_search`` (``ranges``: gain -> range), at
    each of its ``R`` (default: the scenario's), for the controlled system of every variant.

    Returns
    -------
    rows : list of dict
        Rows of :data:`GAIN_COLUMNS`.
    skipped : list of str
        The gains that are no parameter of the scenario's controlled model (not searched).
    """
    R_values = [float(r) for r in search.get("R", [R_default])]
    rows, skipped = [], []
    for v in variants:
        lm = sa.lms[(v, "controlled")]
        for gain, rng in search.get("ranges", {}).items():
            if gain not in lm.model.parameter_names:
                skipped.append(gain)
                continue
            rows += [{"variant": v, **r} for r in find_gain_crossings(lm, sa.vector(), gain, R_values, tuple(rng),
                                                                      n_grid)]
    return rows, skipped
