"""Every crossing on every equilibrium branch the continuation reaches: the scan's crossings on
the seed's branch (:func:`cutterdyn.linear.crossings.find_crossings`, eqs (22)/(32)'s route), and
the Hopf and static points of the other branches, those switched onto at branch points
(:func:`cutterdyn.bifurcation.picture.equilibrium_picture`), with the same eigenvalue and Hurwitz
data (:func:`cutterdyn.linear.crossings.crossing_at`). Lorenz's system from the origin: the scan
finds the pitchfork at rho = 1; its C+ and C- branches hold the two Hopf points at 24.7368.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..linear.crossings import Crossing, crossing_at, find_crossings
from ..linear.numeric import LinearModel
from .picture import equilibrium_picture

__all__ = ["crossings_on_branches"]


def _same(c: Crossing, kind: str, R: float, x: np.ndarray) -> bool:
    return (c.kind == kind and abs(c.value - R) <= 1e-8 * max(abs(R), 1e-12)
            and np.allclose(c.equilibrium, x, rtol=1e-6, atol=1e-9))


def crossings_on_branches(lm: LinearModel, p: np.ndarray, value_range: tuple[float, float], n_grid: int,
                          seed: np.ndarray | None = None, seeds: Sequence[np.ndarray] | None = None
                          ) -> list[Crossing]:
    """The crossings of the seed's branch by the scan, then each Hopf point (kind ``hopf``) and
    fold or branch point (``static``) on the continuation's other branches not among them, in
    order of their value.

    Parameters
    ----------
    lm : LinearModel
    p : array
        Parameters (the first, the continuation parameter, is replaced).
    value_range : (float, float)
    n_grid : int
        The scan's grid points.
    seed : array, optional
        The scan's equilibrium at the range's lower end (default: the one nearest the origin).
    seeds : sequence of arrays, optional
        The continuation's starting equilibria (default: every one found at both ends).
    """
    out = list(find_crossings(lm, p, value_range, n_grid, x_start=seed)[0])
    for b in equilibrium_picture(lm, p, value_range, seeds=seeds):
        for sp in b.special:
            kind = {"HB": "hopf", "LP": "static", "BP": "static"}.get(sp.type)
            x = np.asarray(sp.x, dtype=float)
            if kind is None or any(_same(c, kind, sp.R, x) for c in out):
                continue
            c = crossing_at(lm, p, sp.R, x, kind)
            # Located again (a large model's point is refined): the scan's own may be it.
            if c is not None and not any(_same(o, kind, c.value, np.asarray(c.equilibrium)) for o in out):
                out.append(c)
    return sorted(out, key=lambda c: c.value)
