"""Where a cycle branch ends, located: a homoclinic orbit, and a bound crossed inside a step.

A family whose period grows at a settled R nears a homoclinic orbit: R converges exponentially
while the period grows like its logarithm, so at double precision the branch ends where R stops
resolving, the period past ``homoclinic_factor`` Hopf periods and grown by :data:`PERIOD_GROWTH`
while R changed by less than :data:`SETTLED`, the orbit within :data:`NEAR` of its size from an
equilibrium (:func:`cutterdyn.bifurcation.shooting.approach_to_equilibrium`). A bound (of R, or
of the largest state amplitude) crossed inside the last step is located along it as the zero of
a signed distance (:func:`cutterdyn.bifurcation.continuation.locate_zero`), the points beyond it
replaced by the orbit on it.

:class:`CycleEnds` is a mixin of :class:`cutterdyn.bifurcation.cycles.CycleContinuation`, whose
state (``br``, ``pr``, ``s``, ``last_step``, ``sc``) it reads.
"""

from __future__ import annotations

import numpy as np

from .continuation import locate_zero
from .shooting import OrbitPoint, approach_to_equilibrium, orbit_at

__all__ = ["NEAR", "SETTLED", "PERIOD_GROWTH", "CycleEnds"]

#: An orbit within this fraction of its size from an equilibrium nears it.
NEAR = 0.1
#: R has settled on a homoclinic orbit when it changes by less than this, relatively, over a
#: stretch of the branch where the period grows by the factor :data:`PERIOD_GROWTH`.
SETTLED = 1e-9
PERIOD_GROWTH = 1.1


class CycleEnds:
    """The end tests and end locations of a cycle continuation (see the module docstring)."""

    def _period_grows_at_settled_R(self, pt: OrbitPoint) -> bool:
        """Whether, over the branch's last points with R within :data:`SETTLED` of ``pt``'s, the
        period has grown by :data:`PERIOD_GROWTH`: a period that grows at a fixed R is the
        signature of an approach to a homoclinic orbit (R converges exponentially, the period
        grows like its logarithm), which at double precision ends where R stops resolving."""
        T_least = pt.T
        for q in reversed(self.br.points):
            if abs(q.R - pt.R) > SETTLED * abs(pt.R):
                break
            T_least = min(T_least, q.T)
        return pt.T >= PERIOD_GROWTH * T_least

    def _homoclinic(self, pt: OrbitPoint) -> bool:
        """Whether the orbit passes within :data:`NEAR` of its size from an equilibrium (kept in
        ``self.saddle``: the equilibrium and the distance)."""
        self.saddle = approach_to_equilibrium(self.pr, pt, self.floor)
        return self.saddle is not None and self.saddle[1] < NEAR

    def _end_on_bound(self, pt: OrbitPoint) -> None:
        """Move the branch's last orbit, just outside the R range, onto the bound it crossed:
        located along the step like a test function's zero, then R pinned to the bound exactly
        by Newton from there (from the last orbit itself where the location fails)."""
        bound = self.R_range[0] if pt.R < self.R_range[0] else self.R_range[1]
        side = 1.0 if bound == self.R_range[1] else -1.0
        near = self._back_along_step(pt, lambda q: side * (q.R - bound))
        try:
            orb = orbit_at(self.pr, near if near is not None else pt, bound)
        except RuntimeError:
            return  # the last orbit stays where the step left the range
        orb.tangent = (near if near is not None else pt).tangent
        self.br.points[-1] = orb
        self.u = np.concatenate([orb.x0, [orb.T, orb.R]])

    def _end_on_amplitude(self, pt: OrbitPoint) -> OrbitPoint:
        """Move the branch's last orbit, whose largest state amplitude passed the bound, back
        along the step to where it equals the bound; the orbit there, or ``pt`` where the
        location fails."""
        bound = self.s.amplitude_max
        orb = self._back_along_step(pt, lambda q: float(np.max(q.amplitude)) - bound)
        return pt if orb is None else orb

    def _back_along_step(self, pt: OrbitPoint, g) -> OrbitPoint | None:
        """The orbit where ``g`` (negative inside, positive beyond a bound) is zero on the last
        step, located as a test function's zero; the step's points beyond the bound (its end,
        and points located inside it) are replaced by it. None where the location fails."""
        u0, t0, ds, start = self.last_step
        a0 = g(start)
        if not a0 < 0:
            return None
        cache = {}

        def at(s_):
            res = self.newton(u0, t0, self.sc, s_)
            if res is None:
                return np.nan
            cache[s_] = self.point(*res[:4], self.sc, t0)
            return g(cache[s_])

        s_zero = locate_zero(at, ds, a0, g(pt), s_tol=1e-10 * abs(ds))
        at(s_zero)
        orb = cache.get(s_zero)
        if orb is None:
            return None
        k = next(i for i in range(len(self.br.points) - 1, -1, -1) if self.br.points[i] is start)
        beyond = [q for q in self.br.points[k + 1:] if g(q) > 0]
        self.br.points = [q for q in self.br.points if not any(q is b for b in beyond)] + [orb]
        gone = {(float(q.R), float(q.T)) for q in beyond}
        self.br.special = [sp for sp in self.br.special if (float(sp.R), float(sp.period)) not in gone]
        self.u, self.t = np.concatenate([orb.x0, [orb.T, orb.R]]), orb.tangent
        return orb
