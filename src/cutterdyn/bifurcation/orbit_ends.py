"""Where a branch of cycles by collocation ends, and how: the parameter range's bound and the
amplitude bound (the last orbit moved onto them, located along the step), a homoclinic orbit, the
arrival at a Hopf point, the period bound.

- Homoclinic: the period past ``homoclinic_factor`` reference periods and doubled along the branch
  while λ stayed within 1e-4 of the range (λ converges exponentially in the period: monotonically
  at a saddle, in shrinking wiggles with folds between them at a saddle-focus), the orbit passing
  within :data:`NEAR` of its size from an equilibrium with eigenvalues on both sides of the
  imaginary axis, named in the note with them.
- Arrival at a Hopf point: the amplitude shrunk to :data:`SHRUNK` of the branch's largest, or a
  step through a cycle of zero size (the swing's phase flips against the last orbit's), located there;
  or, where the corrector fails at the smallest step on a cycle shrinking below ten times that (a
  small cycle about a large equilibrium, lost in the solve's rounding), there
  (:meth:`OrbitEnds.arrived_at_rounding`).
- Halved onto the parent family (a doubled family's, :data:`HALVED`): its orbit less itself half a
  period on, zero on the parent's orbit traversed twice where the family was born, changes sign
  along a step (the step passed through the parent's orbit at another period doubling, or the same,
  onto the same family half a period on: the rest of a closed loop), or shrinks to :data:`SHRUNK`
  of its largest; located there.
- A loop (:data:`LOOP`): the branch, once ten steps' length away, comes back to its first orbit
  (the same parameter, period, and each state's amplitude and mid-range, to within the step),
  as a family through two branch points of another does.

:class:`OrbitEnds` is a mixin of :class:`cutterdyn.bifurcation.orbit_continuation.OrbitContinuation`,
whose state (``br``, ``pr``, ``s``, ``cur``, ``prev``, ``last_ds``) it reads.
"""

from __future__ import annotations

import numpy as np

from .continuation import locate_zero
from .points import SpecialPoint, amplitude_bound_note
from .shooting import OrbitPoint

__all__ = ["OrbitEnds", "SHRUNK", "HOMOCLINIC", "ARRIVAL", "HALVED", "LOOP", "NEAR"]

#: A branch that grew ends where its cycle has shrunk to this fraction of its largest amplitude:
#: it has arrived at a Hopf point.
SHRUNK = 1e-3
#: The note of a branch that ends at a homoclinic orbit (its END point's type is ``HOM``).
HOMOCLINIC = "homoclinic orbit"
#: The note's start of a branch that arrives at a Hopf point.
ARRIVAL = "the cycle shrinks to an equilibrium: arrival at a Hopf point"
#: The note's start of a doubled family that halves back onto its parent's family.
HALVED = "the doubled cycle halves onto its parent family: arrival at a period doubling"
#: The note's start of a branch that closes on itself.
LOOP = "the family closes on itself: back at its first orbit"
#: An orbit within this fraction of its size from an equilibrium passes near it.
NEAR = 0.05


def _cosine(a: np.ndarray, b: np.ndarray) -> float:
    """The cosine between two arrays as vectors (0 where either is zero)."""
    return float(np.sum(a * b) / max(np.sqrt(np.sum(a * a) * np.sum(b * b)), 1e-300))


def _overlap(a: OrbitPoint, b: OrbitPoint) -> float:
    """The cosine between two orbits' swings about their means at the same phases (consecutive orbits
    of a branch are phase-aligned by the phase condition): negative once a step passes through a
    cycle of zero size."""
    t = np.linspace(0.0, 1.0, 64, endpoint=False)
    da, db = a.profile.at(t), b.profile.at(t)
    size = np.maximum(b.amplitude, 1e-6 * float(np.max(b.amplitude)) + 1e-300)
    return _cosine((da - da.mean(axis=0)) / size, (db - db.mean(axis=0)) / size)


def _half_difference(pt: OrbitPoint) -> np.ndarray:
    """(64, n) the orbit less itself half a period on, in units of each state's amplitude: zero on a
    cycle traversed twice, opposite on the two phases of a doubled one."""
    t = np.linspace(0.0, 0.5, 64, endpoint=False)
    size = np.maximum(pt.amplitude, 1e-6 * float(np.max(pt.amplitude)) + 1e-300)
    return (pt.profile.at(t) - pt.profile.at(t + 0.5)) / size


class OrbitEnds:
    """The end tests, locations and the final record of a collocation continuation."""

    def end(self, new) -> str:
        s, pt, name = self.s, new.point, self.pr.lm.model.parameter_names[0]
        lo, hi = self.lam_range
        if not lo <= pt.R <= hi:
            bound = lo if pt.R < lo else hi
            self._end_on(lambda q: (q.R - bound) * (1.0 if bound == hi else -1.0))
            return f"left the {name} range"
        if float(np.max(pt.amplitude)) > s.amplitude_max:
            self._end_on(lambda q: float(np.max(q.amplitude)) - s.amplitude_max)
            return amplitude_bound_note(self.pr.lm.model, self.br.points[-1].amplitude, name, self.br.points[-1].R)
        if pt.T > s.homoclinic_factor * self.ref_period and self._settled(pt):
            saddle = self._saddle(new)
            if saddle is not None:
                self.saddle = saddle
                return HOMOCLINIC
        if pt.T > s.period_max_factor * self.ref_period:
            return f"period bound reached: T = {pt.T:.6g} > {s.period_max_factor * self.ref_period:.6g} at {name} = {pt.R:.6g}"
        if self.doubled and self._halved(pt):
            return HALVED
        a = float(pt.amplitude[self.iw])
        self.peak = max(self.peak, a)
        away = self._away(a)
        if away and a < SHRUNK * self.peak:
            return ARRIVAL
        if away and _overlap(pt, self.prev.point) < 0:
            # The step passed through a cycle of zero size, onto the same family half a period on:
            # the branch arrived at a Hopf point inside it, located where the size changes sign.
            ref = self.prev.point
            self._end_on(lambda q: -_overlap(q, ref))
            return ARRIVAL
        if self.hopf_start and self.peak <= self.first_peak and a < 0.5 * self.first_peak:
            return "incomplete: the cycle shrank back toward its Hopf point"
        if self._closed(pt):
            return f"{LOOP} at {self.pr.lm.model.parameter_names[0]} = {pt.R:.10g}"
        return ""

    def _apart(self, a: OrbitPoint, b: OrbitPoint, size: np.ndarray) -> float:
        """How far apart two orbits are, phase aside: the largest difference of the parameter (in the
        range), the period (in its own), and each state's amplitude and mid-range (in ``size``)."""
        return float(max(abs(a.R - b.R) / self.lam_scale, abs(a.T - b.T) / b.T,
                         np.max(np.abs(a.amplitude - b.amplitude) / size), np.max(np.abs(a.center - b.center) / size)))

    def _closed(self, pt: OrbitPoint) -> bool:
        """Whether the last step passed the branch's first orbit, ten steps' length or more after it
        was that far from it: the start lies within the step (its distances from the step's two ends
        add up to the step's, to half of it), each state sized by its largest swing or mid-range's
        excursion on the branch (a state that does not swing, a mean drifting through 0 at a branch
        point, is measured in its whole excursion, not its own small size there)."""
        first, prev = self.br.points[0], self.prev.point
        self.excursion = np.maximum(self.excursion, np.abs(pt.center - first.center))
        size = np.maximum(np.maximum(self.peak_all, self.excursion), 1e-12 * float(np.max(self.peak_all)) + 1e-300)
        step, gone, back = self._apart(pt, prev, size), self._apart(prev, first, size), self._apart(pt, first, size)
        self.farthest = max(self.farthest, gone, back)
        return self.farthest > 10 * step and gone + back <= 1.5 * step

    def _halved(self, pt: OrbitPoint) -> bool:
        """Whether a doubled family has halved onto its parent's: the orbit less itself half a period
        on changed sign along the step (located where it vanishes), or shrank to :data:`SHRUNK` of its
        largest, once it grew eight times its first step's."""
        d, d0 = _half_difference(pt), _half_difference(self.prev.point)
        h = float(np.max(np.abs(d)))
        self.half_peak = max(self.half_peak, h)
        if self.prev.point is self.br.points[0]:
            self.half_first = h  # the first step off the parent's orbit traversed twice (d0 is rounding)
            return False
        if _cosine(d, d0) < 0:
            ref = d0
            self._end_on(lambda q: -_cosine(_half_difference(q), ref))
            return True
        return self.half_peak > 8 * self.half_first and h < SHRUNK * self.half_peak

    def arrived_at_rounding(self) -> bool:
        """Whether a branch whose corrector failed at the smallest step had all but arrived: away
        from its start, its cycle shrinking over the last three orbits to below ten times
        :data:`SHRUNK` of its peak. A small cycle about a large equilibrium (a swing of 1e-6 of the
        mean, whose drift weighs in the step) is lost in the solve's rounding before it passes
        SHRUNK; the Hopf point it was shrinking onto is the arrival's (``bifurcation_picture``
        checks that one lies there)."""
        a = [float(q.amplitude[self.iw]) for q in self.br.points[-3:]]
        return len(a) == 3 and self._away(a[-1]) and a[-1] < 10 * SHRUNK * self.peak and a[0] > a[1] > a[2]

    def _away(self, a: float) -> bool:
        """Whether a cycle of amplitude ``a`` is away from the branch's start: it grew from a small
        first one, or (a first cycle seeded large, a thousandth of a far-drifted equilibrium's size)
        it has shrunk far below it."""
        return self.peak > 8 * self.first_peak or a < SHRUNK * self.first_peak

    def _settled(self, pt: OrbitPoint) -> bool:
        """Whether the period has doubled along the branch while, over the points since it was half
        what it is, λ stayed within 1e-4 of the range: the approach to a homoclinic orbit, where λ
        converges exponentially in the period (monotonically at a saddle, in shrinking wiggles,
        folds between them, at a saddle-focus)."""
        recent = []
        for q in reversed(self.br.points):
            if q.T < 0.5 * pt.T:
                lam = [r.R for r in recent]
                return bool(max(lam) - min(lam) <= 1e-4 * self.lam_scale)
            recent.append(q)
        return False

    def _saddle(self, st):
        """The saddle equilibrium the orbit passes near, as (x, eigenvalues, distance), or None: Newton
        from the orbit's slowest point; the distance is the least, over the orbit, of the largest
        state difference in units of that state's amplitude."""
        orb = st.orbit
        _, x = orb.samples()
        q = self.pr.params(orb.lam)
        speed = np.max(np.abs(self.pr.lm.rhs_batch(x, np.broadcast_to(q, (x.shape[0], q.size)))) / self.S, axis=1)
        x_eq = self.pr.lm.newton(x[int(np.argmin(speed))], q)
        if x_eq is None:
            return None
        size = np.maximum(st.point.amplitude, 1e-12)
        dist = float(np.min(np.max(np.abs(x - x_eq) / size, axis=1)))
        lam = np.linalg.eigvals(self.pr.lm.jacobian(x_eq, q))
        saddle = bool(np.any(lam.real > 0) and np.any(lam.real < 0))
        return (x_eq, lam, dist) if saddle and dist < NEAR else None

    def _end_on(self, g) -> None:
        """Move the branch's last orbit, past a bound, back along its step onto it (``g`` of an
        :class:`OrbitPoint`, negative inside): located like a test function's zero; the step's
        points past the bound go, those inside it (located special points) stay."""
        base = self.prev
        g0 = g(base.point)
        if not g0 < 0:
            return
        cache: dict = {}

        def at(s_):
            st = self.correct(base, s_)
            if st is None:
                return np.nan
            st.point = self.point_of(st)
            cache[s_] = st
            return g(st.point)

        ds = self.last_ds
        s_zero = locate_zero(at, ds, g0, g(self.cur.point), s_tol=1e-10 * ds)
        if s_zero not in cache:
            at(s_zero)
        st = cache.get(s_zero)
        if st is None:
            return
        k = next(i for i in range(len(self.br.points) - 1, -1, -1) if self.br.points[i] is base.point)
        beyond = [q for q in self.br.points[k + 1:] if g(q) >= 0]
        self.br.points = [q for q in self.br.points if not any(q is b for b in beyond)] + [st.point]
        gone = {(float(q.R), float(q.T)) for q in beyond}
        self.br.special = [sp for sp in self.br.special if (float(sp.R), float(sp.period)) not in gone]
        self.cur = st

    def finish(self, note: str, complete: bool):
        br, last = self.br, self.br.points[-1]
        kind, data = "END", {}
        if note == HOMOCLINIC:
            x_eq, lam, dist = self.saddle
            kind = "HOM"
            data = {"equilibrium": [float(v) for v in x_eq], "distance": dist,
                    "eigenvalues": [[float(z.real), float(z.imag)] for z in lam],
                    "period_ratio": float(last.T / self.ref_period)}
            name = self.pr.lm.model.parameter_names[0]
            focus = "saddle-focus" if np.any(np.abs(lam.imag) > 1e-9 * np.max(np.abs(lam))) else "saddle"
            eig = ", ".join(f"{z.real:.4g}{z.imag:+.4g}i" if abs(z.imag) > 0 else f"{z.real:.4g}" for z in lam)
            note = (f"homoclinic orbit at {name} = {last.R:.10g}: the period {last.T:.6g} is "
                    f"{last.T / self.ref_period:.3g} reference periods and the orbit passes within {dist:.2g} of "
                    f"its size from an equilibrium, a {focus} with eigenvalues {eig}")
        # (an arrival located at the corrector's rounding, :meth:`arrived_at_rounding`, is an end too)
        br.end, br.complete = note, (complete or note == ARRIVAL) and not note.startswith("incomplete")
        br.switches = self.switches
        br.special.append(SpecialPoint(kind, br.id, last.R, float(last.amplitude[self.iw]), last.T,
                                       x=last.x0.copy(), note=note, data=data))
        return br
