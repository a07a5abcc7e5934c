"""What AUTO-07p's runs on one model give (:class:`AutoPicture`): its equilibrium branches, a
cycle branch per Hopf point and the runs that failed; a cycle branch ended where it passes
through a Hopf point (:func:`cut_at_hopf`) or its period bound (:func:`cut_at_period`), and the cycle points on the vanishing cycles at a Hopf
point cleared (:func:`demote_degenerate`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np

from .fort7 import AutoBranch, AutoPoint

__all__ = ["AutoPicture", "cut_at_hopf", "cut_at_period", "demote_degenerate", "HOPF_NEAR", "DEGENERATE"]


#: A cycle point within this fraction of R of a Hopf point, on a cycle below :data:`DEGENERATE`
#: of its branch's largest amplitude, is the Hopf point's own (see :func:`demote_degenerate`).
HOPF_NEAR = 1e-4
DEGENERATE = 1e-2


def demote_degenerate(branch: AutoBranch, hopf_R: Sequence[float]) -> AutoBranch:
    """``branch`` with its cycle points on the vanishing cycles at a Hopf point made regular.

    Where a family arrives at a Hopf point (or starts from one), R is extremal and the critical
    pair's multipliers are both 1 as the amplitude vanishes: AUTO's fold and branch-point tests
    fire on those cycles (plp: an LPC at 4.65045924 with amplitude 7e-4 of the family's, beside
    the Hopf point 4.6504578; a BPC at 3.4999538 beside the other), points no refinement of the
    cycles confirms. They are kept as points of the branch, their type cleared."""
    amp = [abs(q.amplitude) for q in branch.points]
    peak = max(amp, default=0.0)
    out = []
    for q, a in zip(branch.points, amp):
        if (q.type in (5, 6, 7, 8) and a < DEGENERATE * peak
                and any(abs(q.R - r) <= HOPF_NEAR * max(abs(r), 1e-12) for r in hopf_R)):
            q = replace(q, type=0)
        out.append(q)
    return AutoBranch(out)


def cut_at_hopf(branch: AutoBranch) -> AutoBranch:
    """``branch`` up to where it first passes through a Hopf point, that point its end (a UZ).

    There the cycle's first Fourier coefficient, PVLS's PAR(25), changes sign on a cycle below
    :data:`DEGENERATE` of the largest so far. AUTO stops at that sign change (UZSTOP) unless a
    special point is located in the same step: the printed controlled model's family arriving at
    R = 0.055973 met a BPC there (the Hopf point's double multiplier 1) and ran on round the
    family to its own Hopf point."""
    pts = branch.points
    peak = 0.0
    for k, q in enumerate(pts):
        a = abs(q.amplitude)
        peak = max(peak, a)
        if k == 0 or "PAR(25)" not in q.values:
            continue
        s0, s1 = pts[k - 1].values["PAR(25)"], q.values["PAR(25)"]
        if s0 * s1 < 0 and a < DEGENERATE * peak:
            return AutoBranch(pts[:k] + [replace(q, type=-4)])
    return branch


def cut_at_period(branch: AutoBranch, factor: float) -> AutoBranch:
    """``branch`` up to where its period first passes ``factor`` times the Hopf period it was
    continued from, that point its end (a UZ): PVLS's PAR(26) stop, kept where AUTO loses it to a special
    point located in the same step (lrz at NTST 100: folds located near its homoclinic orbit, and
    the run went on to periods of 1e7)."""
    pts = branch.points
    if not pts or not np.isfinite(factor):
        return branch
    # A switched run's bound is its root Hopf period's multiple, which PVLS carries in PAR(28).
    bound = factor * pts[0].values.get("PAR(28)", pts[0].period)
    for k, q in enumerate(pts):
        if q.period > bound:
            return AutoBranch(pts[:k] + [replace(q, type=-4)])
    return branch


@dataclass
class AutoPicture:
    """What one :meth:`AutoRunner.picture` computes.

    ``cycles`` holds (Hopf point, cycle branch) pairs, one per Hopf point met: two Hopf points
    at one R on symmetric equilibrium branches (Lorenz's C+ and C-) are two entries, and a
    Hopf point met again from a branch point shares the branch continued from it first.
    ``switched``: the families switched onto at a period doubling (the doubled one) or a branch
    point of cycles (the other one, both ways), each with the point it was switched at.
    ``errors``: one line for each AUTO run that failed or timed out (its branch is missing).
    """

    equilibria: list[AutoBranch] = field(default_factory=list)   # the first is through the start
    cycles: list[tuple[AutoPoint, AutoBranch]] = field(default_factory=list)
    switched: list[tuple[AutoPoint, AutoBranch]] = field(default_factory=list)  # (its PD or BPC, branch)
    errors: list[str] = field(default_factory=list)

    def cycles_from(self, R: float, rel: float = 1e-6, x: Mapping[int, float] | None = None) -> AutoBranch | None:
        """The cycle branch from the Hopf point at R (within ``rel``), or None; of several there,
        the one whose Hopf point's printed states lie nearest ``x`` (by 0-based index) if given."""
        near = [(hb, b) for hb, b in self.cycles if abs(hb.R - R) <= rel * abs(R)]
        if not near:
            return None
        if x is not None:
            def gap(hb):
                return sum((v - x[i]) ** 2 / (1.0 + abs(x[i])) ** 2 for i, v in hb.state().items() if i in x)
            return min(near, key=lambda e: (gap(e[0]), abs(e[0].R - R)))[1]
        return min(near, key=lambda e: abs(e[0].R - R))[1]

    def cycle_branches(self) -> list[tuple[AutoPoint, AutoBranch]]:
        """Each distinct cycle branch once, with the Hopf point it was continued from."""
        out: list[tuple[AutoPoint, AutoBranch]] = []
        for hb, b in self.cycles:
            if all(b is not o for _, o in out):
                out.append((hb, b))
        return out

    def points(self, *types: int) -> list[AutoPoint]:
        """The special points of the given AUTO type codes on every equilibrium branch."""
        return [q for b in self.equilibria for q in b.points if q.type in types]
