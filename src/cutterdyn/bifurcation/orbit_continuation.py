"""Branches of periodic orbits by collocation (:mod:`cutterdyn.bifurcation.collocation`): pseudo-
arclength steps on the collocation system, the mesh adapted every few steps, the Floquet
multipliers of every orbit (:mod:`cutterdyn.bifurcation.floquet`), the special points located
and confirmed, and every branch followed to an end of a named kind.

A step from the orbit u along the tangent t (unit in the weighted norm below) solves

    F(v) = 0  (collocation and phase, the phase against the current orbit),
    <v - u, t> = ds,

by Newton's method on the bordered Jacobian, condensed onto the mesh points
(:mod:`cutterdyn.bifurcation.condensation`); the tangent at the new point is the
bordered system's solution for the unit right-hand side. The inner product is
``∫ (x - x̂)ᵀ W (x - x̂) dτ + θ² (λ - λ̂)²`` (the period has weight 0, AUTO's ``THL(11) = 0``), W the
inverse squares of each state's size on the branch (its amplitude, its mean's drift from the start,
1e-5 of its largest amplitude so far), θ the inverse width of the parameter range: a step is
a relative change of the orbit, so a branch grows from a Hopf point by orders of magnitude in a few
dozen steps.

Test functions between accepted points, each located along the step by regula falsi
(:func:`cutterdyn.bifurcation.continuation.locate_zero`) and kept only where the located orbit
confirms it:

- LPC: the λ component of the tangent (confirmed: λ inside the range, an extremum of λ);
- PD: Re Π (μ_i + 1) (confirmed: a real multiplier at -1);
- NS: Re Π_{i<j} (μ_i μ_j - 1) (confirmed: a complex pair on the unit circle, and the count of
  multipliers outside it changed across the step);
- BPC: t_λ Re Π (μ_i - 1): at a fold both factors vanish together and the product keeps its sign,
  at a branch point only the second (confirmed: a multiplier at +1 where the bordered Jacobian is
  singular).

Each branch ends in one of the kinds of :mod:`cutterdyn.bifurcation.orbit_ends`; ``incomplete`` only
where the corrector fails at the smallest step (but on a cycle all but arrived at a Hopf point) or the
step budget is spent, which the note says.
"""

from __future__ import annotations

import numpy as np

from .collocation import CollocationProblem, Orbit
from .condensation import CondensedJacobian, LocalCondensation
from .continuation import Continuation, locate_zero, step_cap_scale
from .orbit_ends import ARRIVAL, OrbitEnds
from .orbit_state import OrbitState, orbit_point, tests_of
from .points import SpecialPoint
from .shooting import OrbitPoint

#: The mesh resolves the linearization's fastest rotation to about this angle per interval (the
#: Gauss collocation's stability function, the (m, m) Padé approximant of exp, is exact to ~1e-8
#: per interval there at m = 4).
RADIANS_PER_INTERVAL = 1.0

#: A cycle shrinking toward a Hopf point is stepped in units of no less than this fraction of each
#: state's largest swing on the branch (the 18-state chain's family from R = 0.01328 arrives at
#: 0.18288 in 159 steps; sized by its own swing, it stopped at 400 steps, 0.002 short of it).
ARRIVAL_FLOOR = 0.1

__all__ = ["ARRIVAL_FLOOR", "OrbitContinuation"]


class OrbitContinuation(OrbitEnds, Continuation):
    """One direction of a branch of periodic orbits by collocation (see the module docstring).

    Parameters
    ----------
    problem : CollocationProblem
    first : OrbitState
        The converged first orbit and its tangent.
    lam_range : (float, float)
    settings : CycleSettings
    ref_period : float
        The period the homoclinic and period bounds count in (the Hopf period).
    branch_id : str
    measured : int
        The state whose amplitude the special points carry.
    start_center : array
        Where the branch starts (the Hopf point's equilibrium): a mean drifting from it sizes a state.
    hopf_start : bool
        The branch leaves a Hopf point (it must not end by shrinking back onto it).
    doubled : bool
        The branch is the doubled family leaving a period doubling (it ends where it halves back
        onto its parent's family, :data:`~cutterdyn.bifurcation.orbit_ends.HALVED`).
    """

    tests = ("LPC", "PD", "NS", "BPC")

    def __init__(self, problem: CollocationProblem, first: OrbitState, *, lam_range: tuple[float, float],
                 settings, ref_period: float, branch_id: str, measured: int, start_center: np.ndarray,
                 hopf_start: bool = True, doubled: bool = False):
        super().__init__(settings.ds, settings.ds_max * step_cap_scale(problem.n), settings.ds_min, settings.max_steps)
        self.pr, self.s, self.n = problem, settings, problem.n
        self.lam_range, self.ref_period, self.iw = lam_range, ref_period, measured
        self.lam_scale = max(abs(lam_range[1] - lam_range[0]), 1e-12)
        self.start_center = np.asarray(start_center, dtype=float)
        self.hopf_start, self.doubled = hopf_start, doubled
        self.half_peak = self.farthest = self.excursion = 0.0  # (the ends' tests: orbit_ends)
        from .cycles import CycleBranch

        self.br = CycleBranch(id=branch_id)
        self.cur = first
        first.point = orbit_point(first, measured)
        self.peak_all = first.point.amplitude.copy()
        self.peak = self.first_peak = float(first.point.amplitude[measured])
        self.br.points.append(first.point)
        self.steps_since_adapt = 0
        self.S = self.scale(first.point)
        self.switches: list = []

    def point_of(self, st: OrbitState) -> OrbitPoint:
        """The branch's record of a converged orbit."""
        return orbit_point(st, self.iw)

    # -- the metric -------------------------------------------------------------------------
    def scale(self, pt: OrbitPoint) -> np.ndarray:
        """Each state's size on the branch: its amplitude, its mean's drift from the start, and
        1e-5 of its largest amplitude so far; a state that never swings (one held at 0 on an invariant
        plane, say) a millionth of the largest. A cycle shrinking toward a Hopf point (below a tenth
        of the branch's peak) is sized by its swing, not the equilibrium's drift, or the steps jump
        past its arrival; and by no less than :data:`ARRIVAL_FLOOR` of its largest swing, or the
        steps shrink with the cycle and approach the arrival geometrically, in hundreds of steps."""
        size = pt.amplitude
        if float(pt.amplitude[self.iw]) >= 0.1 * getattr(self, "peak", 0.0):
            size = np.maximum(size, np.abs(pt.center - self.start_center))
            size = np.maximum(size, 1e-5 * self.peak_all)
        else:
            size = np.maximum(size, ARRIVAL_FLOOR * self.peak_all)
        return np.maximum(size, 1e-6 * float(np.max(size)) + 1e-300)

    def _row(self, orbit: Orbit, t: np.ndarray) -> np.ndarray:
        """The arclength row r with <a, t> = r · a."""
        nX = orbit.X.size
        r = np.empty(nX + 2)
        r[:nX] = self.pr.weighted(orbit, t[:nX].reshape(orbit.X.shape), 1.0 / self.S ** 2).ravel()
        r[nX] = 0.0
        r[nX + 1] = t[nX + 1] / self.lam_scale ** 2
        return r

    def _normalize(self, orbit: Orbit, t: np.ndarray) -> np.ndarray:
        return t / np.sqrt(max(float(self._row(orbit, t) @ t), 1e-300))

    # -- the corrector ------------------------------------------------------------------------
    def correct(self, base: OrbitState, s: float, pin: np.ndarray | None = None,
                ref: np.ndarray | None = None) -> OrbitState | None:
        """The orbit at arclength ``s`` from ``base`` along its tangent (or, with ``pin``, on the
        hyperplane ``pin · (v - u) = s``), by Newton on the bordered system, the phase against
        ``base`` (or against the derivative weights ``ref``); None where it fails."""
        orb0 = base.orbit
        u0 = orb0.vector()
        t0 = base.t
        r = self._row(orb0, t0) if pin is None else pin
        ref = self.pr.phase_reference(orb0) if ref is None else ref
        v = u0 + s * t0
        nX = u0.size - 2
        # Converged when the step is below the tolerance of each state's size, or of 1e-4 of its
        # magnitude (a cycle of 1e-4 of its mean is resolved to rounding, not to 1e-9 of its swing).
        size = np.maximum(self.S, 1e-4 * np.max(np.abs(orb0.X), axis=0))
        scale = np.concatenate([np.tile(size, orb0.X.shape[0]), [orb0.T, self.lam_scale]])
        e = np.zeros(nX + 2)
        e[-1] = 1.0
        phase = self.pr.phase_row(orb0, ref)
        last_err = np.inf
        for it in range(1, self.s.max_iter + 1):
            orb = orb0.with_vector(v)
            got = self.pr.system(orb, ref)
            if got is None:
                return None
            F, parts = got
            try:
                jac = CondensedJacobian(LocalCondensation(parts, orb.m), phase, r)
            except (RuntimeError, np.linalg.LinAlgError):
                return None
            dv = jac.solve(-np.append(F, r @ (v - u0) - s))
            if not np.all(np.isfinite(dv)):
                return None
            v = v + dv
            if not v[nX] > 0:
                return None
            err = float(np.max(np.abs(dv) / scale))
            # Converged, or stalled at rounding (a step no smaller than a quarter of the last,
            # below 1e-6 of the sizes: the noise of a well-conditioned solve).
            if err < self.s.newton_tol or (it >= 2 and err < 1e-6 and err >= 0.25 * last_err):
                break
            last_err = err
        else:
            return None
        orb = orb0.with_vector(v)
        # The last Jacobian (a step of less than the tolerance away) gives the tangent and the
        # multipliers.
        t = jac.solve(e)
        t = self._normalize(orb, t)
        if t @ r < 0:
            t = -t
        flow = self.pr.lm.rhs_batch(orb.X[::orb.m], np.broadcast_to(self.pr.params(orb.lam), (orb.N, self.pr.p.size)))
        return OrbitState(orb, t, None, None, it, jac=jac, flow=np.asarray(flow))

    def restart(self, first: OrbitState) -> None:
        """Start the branch afresh at ``first`` (a converged orbit with its tangent)."""
        first.point = first.point or self.point_of(first)
        self.cur = first
        self.peak_all = first.point.amplitude.copy()
        self.peak = self.first_peak = float(first.point.amplitude[self.iw])
        self.half_peak = self.farthest = self.excursion = 0.0
        self.br.points = [first.point]
        self.S = self.scale(first.point)
        first.t = self._normalize(first.orbit, first.t)

    # -- the steps ------------------------------------------------------------------------------
    def _resolved(self, st: OrbitState) -> OrbitState:
        """``st``, or where its trivial multiplier's error passes ``precision``, the same orbit on an
        adapted mesh of twice as many intervals, and where the mesh misses the linearization's floor
        (:meth:`_linear_floor`) with the floor's intervals added, corrected there: a special point
        is located on a mesh that resolves it (the branch's own steps refine theirs at the next
        adaptation; their tests only detect the point)."""
        s, N = self.s, st.orbit.N
        floor = self._linear_floor(st.orbit)
        coarse = abs(st.trivial - 1.0) > s.precision and 2 * N <= s.ntst_max
        turning = np.max(floor * st.orbit.h) > 1.5 and N < s.ntst_max
        if not (coarse or turning):
            return st
        extra = int(np.ceil(np.sum(floor * st.orbit.h))) if turning else 0
        orb, (tX,) = st.orbit.adapted(self.S, (st.t[:-2].reshape(st.orbit.X.shape),),
                                      min((2 if coarse else 1) * N + extra, s.ntst_max), floor if turning else None)
        moved = OrbitState(orb, self._normalize(orb, np.concatenate([tX.ravel(), st.t[-2:]])), None, None, 0)
        fine = self.correct(moved, 0.0)
        if fine is None:
            return st
        fine.t = moved.t
        return fine

    def _linear_floor(self, orbit: Orbit) -> np.ndarray:
        """(N,) the least mesh density (intervals per unit τ) on each interval that resolves the
        linearization's fastest rotation, T max |Im λ(J(x))| / :data:`RADIANS_PER_INTERVAL`: the
        multipliers come from it, and a mesh adapted to the orbit alone starves a slow stretch
        (a saddle-focus passage) where the variational flow still turns fast (there a 320-interval
        mesh gave a torus pair 0.9999 for 0.9727)."""
        X = orbit.X[::orbit.m]
        J = self.pr.lm.jacobian_batch(X, np.broadcast_to(self.pr.params(orbit.lam), (orbit.N, self.pr.p.size)))
        with np.errstate(invalid="ignore"):
            w = np.max(np.abs(np.linalg.eigvals(J).imag), axis=1)
        w = np.nan_to_num(w, nan=0.0, posinf=0.0)
        w = np.maximum(w, np.roll(w, -1))  # the faster of an interval's two ends
        return orbit.T * w / RADIANS_PER_INTERVAL

    def _adapt(self) -> None:
        """Move the current orbit and its tangent onto an adapted mesh, twice as fine where the
        trivial multiplier's error passes ``precision`` (up to ``ntst_max`` intervals). As AUTO
        does, the interpolated orbit is the next step's start, not corrected first: the step's
        corrector solves on the new mesh. Its tests stay those of the orbit on the old mesh."""
        cur, s = self.cur, self.s
        N = cur.orbit.N
        if abs(cur.trivial - 1.0) > s.precision and 2 * N <= s.ntst_max:
            N *= 2
        orb, (tX,) = cur.orbit.adapted(self.S, (cur.t[:-2].reshape(cur.orbit.X.shape),), N)
        t = np.concatenate([tX.ravel(), cur.t[-2:]])
        self.cur = OrbitState(orb, self._normalize(orb, t), cur.multipliers, cur.trivial, 0, point=cur.point)

    def step(self, ds: float):
        self.S = self.scale(self.cur.point)
        if self.s.adapt and self.steps_since_adapt >= self.s.adapt:
            self._adapt()
            self.steps_since_adapt = 0
        self.cur.t = self._normalize(self.cur.orbit, self.cur.t)
        new = self.correct(self.cur, ds)
        if new is None:
            return None
        turn = float(np.arccos(np.clip(self._row(new.orbit, self.cur.t) @ new.t, -1.0, 1.0)))
        if turn > self.s.max_turn and ds > self.s.ds_min:
            return None  # the tangent turned too far in one step: retry smaller
        b, a = tests_of(self.cur), tests_of(new)
        if self.changes("BPC", b, a) and (ds > 0.01 or (self.changes("LPC", b, a) and ds > 16 * self.s.ds_min)):
            # A branch point inside a long step, where the arclength plane meets the other family too
            # and the corrector may land on it while the point is located; or a fold and a branch
            # point in one step (a multiplier through 1 twice): split the step until each is alone in
            # a short one. Not on a vertical branch, whose sign changes are rounding (:meth:`changes`):
            # split there, a conservative family crawled at a third of its steps refused.
            return None
        new.point = orbit_point(new, self.iw)
        self.last_ds = ds
        return new

    def test_values(self, new) -> dict:
        st = self.cur if new is None else new
        return tests_of(st)

    def changes(self, kind: str, before: dict, after: dict) -> bool:
        # On a branch vertical in λ (a linear centre's family, a degenerate Hopf point's start) the
        # tangent's λ component is rounding: its sign changes are no folds, nor branch points.
        if kind in ("LPC", "BPC") and max(abs(before["LPC"]), abs(after["LPC"])) < 1e-9 * self.lam_scale:
            return False
        return before[kind] * after[kind] < 0

    def locate(self, kind: str, new: OrbitState, ds: float, before: float, after: float):
        """A confirmed special point inside the step: (the point, its state, its arclength), or None."""
        # The first step off a branch point, whose tests start at a zero (a doubled start's PD and NS: not zero).
        if not self.hopf_start and len(self.br.points) == 1 and (kind in ("LPC", "BPC") or not self.doubled):
            return None
        base = self._resolved(self.cur)
        cache: dict[float, OrbitState] = {}

        def at(s_: float) -> float:
            st = self.correct(base, s_)
            if st is None:
                return np.nan
            cache[s_] = st
            return float(st.t[-1]) if kind == "LPC" else tests_of(st)[kind]  # (a fold's needs no multipliers)

        # A branch point's own orbit is where the corrector's matrix is singular: located to 1e-7 of the
        # step (Newton converges there), the others to rounding.
        # Two estimates within 1e-7 of the step end it: the test functions' own noise, from the
        # corrector's tolerance, is about 1e-9 of their swing across a step, and a fold's λ is
        # extremal there (its error second order in s).
        s_zero = locate_zero(at, ds, before, after, s_tol=(1e-7 if kind == "BPC" else 1e-10) * ds,
                             step_tol=1e-7 * ds)
        if s_zero not in cache:
            at(s_zero)
        st = cache.get(s_zero)
        if st is None and cache:
            # The corrector is singular at a branch point itself: the located orbit nearest it.
            st = min(cache.values(), key=lambda c: abs(tests_of(c)[kind]))
        if st is None:
            return None
        st.point = orbit_point(st, self.iw)
        note = self._confirm(kind, st, base, new)
        if not note:
            return None
        if kind == "BPC":
            # There the bordered Jacobian is singular and its solution, the tangent, is the other
            # family's direction: the branch's own is its regular neighbour's (on the same mesh).
            st.t = base.t.copy()
        mu = st.multipliers
        data = {"multipliers": [[float(m.real), float(m.imag)] for m in mu], "precision": st.point.precision}
        sp = SpecialPoint(kind, self.br.id, st.orbit.lam, float(st.point.amplitude[self.iw]), st.orbit.T,
                          x=st.orbit.X[0].copy(), note=note, data=data)
        return sp, st, s_zero

    def _confirm(self, kind: str, st: OrbitState, base: OrbitState, new: OrbitState) -> str:
        """The special point's note where the located orbit confirms it, else ''."""
        lo, hi = self.lam_range
        lam = st.orbit.lam
        if not lo <= lam <= hi:
            return ""
        mu = st.multipliers
        if st.point.precision > self.s.precision_max:
            return ""  # the orbit is not resolved well enough on its mesh to tell
        tol = max(1e-3, 10 * st.point.precision)
        if kind == "LPC":
            # A fold: λ is an extremum between the step's ends, and moves off it by more than
            # rounding (not a sign of the tangent's λ component flipping where λ stands still).
            d0, d1 = lam - base.orbit.lam, lam - new.orbit.lam
            extremum = d0 * d1 >= 0 and max(abs(d0), abs(d1)) > 1e-12 * (abs(lam) + self.lam_scale)
            return "fold of cycles" if extremum else ""
        if kind == "PD":
            real = mu[np.abs(mu.imag) <= 1e-8 * np.maximum(1.0, np.abs(mu))]
            return "period doubling: a multiplier at -1" if real.size and np.min(np.abs(real + 1.0)) < tol else ""
        if kind == "BPC":
            # A multiplier at +1 where the bordered Jacobian is singular (its inverse's gain ten times
            # the step ends'): at a fold the matrix is regular, and a multiplier at 1 there,
            # misplaced by the discretization, is no branch point.
            singular = st.gain > 10.0 * max(base.gain, new.gain)
            at_one = mu.size and np.min(np.abs(mu - 1.0)) < tol
            return "branch point of cycles: a second multiplier at +1" if singular and at_one else ""
        pair = mu[(np.abs(mu.imag) > 1e-6) & (np.abs(np.abs(mu) - 1.0) < tol)]
        # A torus: a complex pair crosses the unit circle within the step, so the count outside it
        # changes. Where it does not, the test's zero is a neutral saddle (mu_i mu_j = 1, off the
        # circle), which a pair within tol of the circle, as a lightly damped chain has, passed.
        crossed = np.sum(np.abs(base.multipliers) > 1.0) != np.sum(np.abs(new.multipliers) > 1.0)
        if not pair.size or not crossed:
            return ""
        m = pair[int(np.argmin(np.abs(np.abs(pair) - 1.0)))]
        return f"Neimark-Sacker (torus): multipliers {m.real:.6g} +/- {abs(m.imag):.6g}i"

    def accept(self, new: OrbitState, hits: list) -> None:
        self.prev = self.cur
        for sp, st, _ in sorted(hits, key=lambda h: h[2]):
            self.br.special.append(sp)
            st.point.special = True
            self.br.points.append(st.point)
            if sp.type in ("BPC", "PD"):
                self.switches.append((sp, st))  # where other families of cycles branch off
        self.br.points.append(new.point)
        self.cur = new
        self.steps_since_adapt += 1
        self.peak_all = np.maximum(self.peak_all, new.point.amplitude)

    # -- the ends --------------------------------------------------------------------------------
    def grow(self, step: float, new: OrbitState) -> float:
        if new.iterations <= 3:
            return min(step * 1.5, self.ds_max)
        if new.iterations >= self.s.max_iter - 2:
            return max(step / 1.5, self.s.ds_min)
        return step

    def exhausted(self, attempts: int) -> bool:
        return len(self.br.points) >= self.max_steps

    def underflow_note(self) -> str:
        if self.arrived_at_rounding():
            return ARRIVAL
        return "incomplete: step size underflow (the corrector failed at the smallest step)"
