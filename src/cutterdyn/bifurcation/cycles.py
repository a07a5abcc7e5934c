"""Branches of periodic orbits in R, by single shooting (:mod:`cutterdyn.bifurcation.shooting`),
with their special points located.

Pseudo-arclength steps are scaled by the current cycle's size, so a branch can grow by orders
of magnitude in a few dozen steps. A step is rejected and retried smaller when the corrector
needs too many iterations, the tangent turns by more than ``max_turn``, or the amplitude or
period jumps (the guard against jumping onto another family of cycles). The nontrivial Floquet
multipliers decide stability and the test functions of the special points:

- LPC: the R component of the oriented tangent;
- PD: prod (mu_i + 1);
- NS: prod_{i<j} (mu_i mu_j - 1), kept where a complex pair sits on the unit circle;
- BPC: prod (mu_i - 1), where no fold lies in the same step.

Chosen over pycont-lite (fixed midpoint mesh, no Floquet multipliers of cycles) and
jaxcont (pulls in JAX for a four- or five-state ODE).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .continuation import Continuation, locate_zero, null_tangent
from .cycle_ends import NEAR, PERIOD_GROWTH, SETTLED, CycleEnds
from .points import SpecialPoint, amplitude_bound_note
from .shooting import OrbitPoint, ShootingProblem

__all__ = ["SHRANK_AT_START", "SHRUNK", "HOMOCLINIC", "NEAR", "SETTLED", "PERIOD_GROWTH", "CycleSettings", "CycleBranch", "CycleContinuation", "continue_cycles"]


#: How :func:`continue_cycles` ends a branch (``must_grow``) that heads back into its Hopf point.
SHRANK_AT_START = "incomplete: the cycle shrank back toward its Hopf point"
#: A branch that grew ends where its cycle has shrunk to this fraction of its largest amplitude:
#: it has arrived at a Hopf point (AUTO-07p's runs stop at the same fraction, PVLS's PAR(22)).
SHRUNK = 1e-3
#: How a branch that nears a homoclinic orbit ends (the END point's type is ``HOM``).
HOMOCLINIC = "homoclinic orbit"


@dataclass(frozen=True)
class CycleSettings:
    """Numerical settings of the cycle continuation (``continuation`` in the config)."""

    ds: float = 0.02            # first step, in scaled arclength
    ds_max: float = 0.25        # largest step: a relative change of about a quarter per step
    ds_min: float = 1e-5
    max_steps: int = 400        # a safety limit: reaching it ends the branch as ``incomplete``
    max_iter: int = 8           # corrector iterations before a step is rejected
    max_turn: float = 0.35      # largest tangent turn per step [rad]
    max_jump: float = 0.5       # largest relative jump of amplitude or period per step
    amplitude_max: float = 2000.0
    period_max_factor: float = 20.0   # period bound, in multiples of the Hopf period
    homoclinic_factor: float = 2.0    # a period above this many Hopf periods, on an orbit that
    #                                   nears an equilibrium, is the approach to a homoclinic orbit
    newton_tol: float = 1e-9
    rtol: float = 1e-10
    atol: float = 1e-12
    engine: str = "collocation"  # or "shooting"
    ntst: int = 40              # collocation: mesh intervals
    ncol: int = 4               # collocation: Gauss points per interval (the polynomials' degree)
    adapt: int = 3              # collocation: the mesh is adapted every this many steps (0: never)
    ntst_max: int = 640         # collocation: the mesh is refined (doubled) up to this many intervals
    max_branches: int = 8       # collocation: cycle branches of one picture, switched ones included
    switches_per_branch: int = 1  # collocation: the branch points and period doublings followed, per branch
    precision: float = 1e-7     # collocation: ... where the trivial multiplier's error passes this
    precision_max: float = 1e-3  # collocation: a special point is confirmed only on orbits resolved to this

    @classmethod
    def from_config(cls, section: dict | None) -> "CycleSettings":
        """From the config's ``continuation`` section (missing keys: defaults)."""
        s = dict(section or {})
        kw = {k: type(getattr(cls, k))(s[k]) for k in ("ds", "ds_max", "max_steps", "amplitude_max",
                                                         "period_max_factor", "homoclinic_factor", "max_turn",
                                                         "max_jump", "engine", "ntst", "ncol", "adapt", "ntst_max",
                                                         "precision", "precision_max", "max_branches", "switches_per_branch")
              if k in s}
        return cls(**kw)


@dataclass
class CycleBranch:
    """A branch of periodic orbits, its located special points and how it ended."""

    id: str = ""
    points: list[OrbitPoint] = field(default_factory=list)
    special: list[SpecialPoint] = field(default_factory=list)
    end: str = ""
    complete: bool = True
    #: (special point, orbit state) of each BPC and PD located by collocation, where other
    #: families branch off (:mod:`cutterdyn.bifurcation.cycle_switching`)
    switches: list = field(default_factory=list)


class CycleContinuation(CycleEnds, Continuation):
    """One direction of a branch of periodic orbits: the shooting system in u = (x0, T, R)
    (:class:`cutterdyn.bifurcation.shooting.ShootingProblem`), the test functions LPC, PD, NS
    and BPC of the nontrivial multipliers, and the ends of :func:`continue_cycles`.

    The phase condition's reference is the current orbit, with the flow direction in the scaled
    metric as its normal; the steps are scaled by the current cycle's size, or by the drift of its
    center (mid-range) from the first orbit's where that is larger and the cycle is not shrinking.
    """

    tests = ("LPC", "PD", "NS", "BPC")
    rcond = 1e-10    # truncated SVD: directions the residual barely sees get no noise-driven step
    #: Move the last orbit onto a bound (of R, of the amplitude) it crossed inside the last step.
    locate_bounds = True

    def __init__(self, problem: ShootingProblem, first: OrbitPoint, t: np.ndarray, *, R_range: tuple[float, float],
                 settings: CycleSettings, hopf_period: float, branch_id: str, floor: np.ndarray, i_measured: int,
                 must_grow: bool):
        super().__init__(settings.ds, settings.ds_max, settings.ds_min, settings.max_steps)
        self.max_iter = settings.max_iter
        self.pr, self.s, self.n = problem, settings, problem.n
        self.R_range, self.floor, self.iw, self.must_grow = R_range, floor, i_measured, must_grow
        self.hopf_period, self.period_max = hopf_period, settings.period_max_factor * hopf_period
        self.br = CycleBranch(id=branch_id, points=[first])
        self.u = np.concatenate([first.x0, [first.T, first.R]])
        self.origin = first.center.copy() if first.center.size else first.x0.copy()
        self.t = t
        self.peak = self.first_peak = float(first.amplitude[i_measured])
        self.ref: tuple | None = None

    def scale(self, pt: OrbitPoint) -> np.ndarray:
        # A state whose cycle drifts far from where the branch began (an integrator's mean,
        # growing like the amplitude squared) is scaled by that drift, not by its own small
        # swing, which would make every step a crawl along it; but a cycle shrinking toward a
        # Hopf point (below a tenth of the branch's peak) is stepped by its own size, or the
        # corrector jumps past the arrival.
        size = pt.amplitude
        if float(pt.amplitude[self.iw]) >= 0.1 * self.peak and pt.center.size:
            size = np.maximum(size, np.abs(pt.center - self.origin))
        return np.concatenate([np.maximum(size, self.floor), [pt.T, max(abs(pt.R), 1e-12)]])

    def normal(self, u: np.ndarray, sc: np.ndarray) -> np.ndarray:
        """The phase condition's normal at ``u``: the flow direction in the scaled metric, so
        that a fast state with a large time derivative (the current) does not make the
        section nearly ``I_q = const``, which turns tangent to a shrinking cycle."""
        n = self.n
        g = self.pr.f(u[:n], self.pr._p(u[n + 1])) / sc[:n] ** 2
        return g / np.linalg.norm(g * sc[:n])

    def point(self, v, D, Phi, ext, sc, orient) -> OrbitPoint:
        """The orbit at ``v``, with its tangent for the phase condition the next step uses
        (referred to ``v`` itself): only the phase row of dF depends on the reference."""
        n = self.n
        pt = self.pr.orbit_point(v, Phi, ext)
        D = D.copy()
        D[n, :n] = self.normal(v, sc)
        pt.tangent = null_tangent(D * sc, orient)
        return pt

    # -- the corrector on the shooting system ----------------------------------------------
    def system(self, v):
        try:
            return self.pr.residual(v, self.ref)
        except RuntimeError:
            return None

    def bordered(self, D, t, sc):
        return np.vstack([D, t / sc]) * sc

    def admissible(self, v) -> bool:
        return not v[self.n] <= 0

    def converged(self, dv, F, sc) -> bool:
        n = self.n
        return bool(np.max(np.abs(dv / sc)) < self.s.newton_tol or np.max(np.abs(F[:n] / sc[:n])) < 1e-9)

    def solution(self, v, iterations):
        try:
            F, D, Phi, ext = self.pr.residual(v, self.ref)
        except RuntimeError:
            return None
        return v, D, Phi, ext, iterations

    # -- the steps ------------------------------------------------------------------------
    def step(self, ds: float):
        pt0 = self.br.points[-1]
        before, self.sc = getattr(self, "sc", None), self.scale(pt0)
        self.ref = (self.u[:self.n].copy(), self.normal(self.u, self.sc))
        if before is not None:
            # The tangent is a unit vector in the previous step's scaled variables: the same
            # direction in this step's. Where the scale jumps (a shrinking cycle drops its drift
            # from the scale) the phase condition, scaled too, turns with it: the tangent is
            # taken afresh under the new one.
            t = self.t * before / self.sc
            t = t / np.linalg.norm(t)
            if np.max(np.abs(np.log(before / self.sc))) > np.log(1.5):
                try:
                    D = self.pr.residual(self.u, self.ref)[1]
                    t = null_tangent(D * self.sc, t)
                except RuntimeError:
                    pass
            self.t = t
        res = self.newton(self.u, self.t, self.sc, ds)
        if res is None:
            return None
        self.last_step = (self.u, self.t, ds, pt0)  # where the step began, to locate an end in it
        v, D, Phi, ext, iters = res
        pt = self.point(v, D, Phi, ext, self.sc, self.t)
        n, s = self.n, self.s
        a0, a1 = float(np.max(pt0.amplitude / self.sc[:n])), float(np.max(pt.amplitude / self.sc[:n]))
        if not (float(np.arccos(np.clip(pt.tangent @ self.t, -1.0, 1.0))) <= s.max_turn
                and abs(a1 - a0) <= s.max_jump * max(a0, 1.0)
                and abs(pt.T - pt0.T) <= s.max_jump * pt0.T):
            return None
        return v, pt, iters

    def test_values(self, new) -> dict:
        return (self.br.points[-1] if new is None else new[1]).tests()

    def changes(self, kind: str, before: dict, after: dict) -> bool:
        # BPC's test also changes sign at a fold: a BPC is sought only where no fold is.
        lpc_here = before["LPC"] * after["LPC"] < 0
        return not (before[kind] * after[kind] >= 0 or (kind == "BPC" and lpc_here))

    def locate(self, kind: str, new, ds: float, before: float, after: float):
        """A sign change of ``kind``'s test function inside the step: (the special point, its
        orbit, its arclength from the current point), or None."""
        cache = {}

        def at(s_):
            res = self.newton(self.u, self.t, self.sc, s_)
            if res is None:
                return np.nan
            pt = self.point(*res[:4], self.sc, self.t)
            cache[s_] = pt
            return pt.tests()[kind]

        s_tol = 1e-10 * ds if kind == "LPC" else 1e-8 * ds
        s_zero = locate_zero(at, ds, before, after, s_tol=s_tol)
        at(s_zero)
        pt = cache.get(s_zero)
        if pt is None or not abs(pt.tests()[kind]) <= 1e-3 * max(abs(before), abs(after)):
            return None  # a jump of the test function (e.g. a tangent flipped at a branch's start), no zero
        if not self.R_range[0] <= pt.R <= self.R_range[1]:
            return None  # beyond the bound where the branch ends
        mu = pt.multipliers
        data = {"multipliers": [[float(m.real), float(m.imag)] for m in mu]}
        if kind == "NS":
            on_circle = [m for m in mu if abs(m.imag) > 1e-6 and abs(abs(m) - 1.0) < 1e-3]
            if not on_circle:
                return None  # a real pair with mu_i mu_j = 1: no torus bifurcation
            note = f"Neimark-Sacker (torus): multipliers {on_circle[0].real:.6g} +/- {abs(on_circle[0].imag):.6g}i"
        elif kind == "PD":
            note = "period doubling: a multiplier at -1"
        elif kind == "BPC":
            note = "branch point of cycles: a second multiplier at +1"
        else:
            note = "fold of cycles"
        return (SpecialPoint(kind, self.br.id, pt.R, float(pt.amplitude[self.iw]), pt.T, x=pt.x0.copy(), note=note,
                             data=data), pt, s_zero)

    def accept(self, new, hits: list) -> None:
        v, pt, _ = new
        # Located points join the branch in their place along the step, so that stability
        # intervals end exactly at them.
        for sp, opt, _ in sorted(hits, key=lambda h: h[2]):
            self.br.special.append(sp)
            opt.special = True
            self.br.points.append(opt)
        self.br.points.append(pt)
        self.u, self.t = v, pt.tangent

    def end(self, new) -> str:
        _, pt, _ = new
        s = self.s
        if not self.R_range[0] <= pt.R <= self.R_range[1]:
            if self.locate_bounds:
                self._end_on_bound(pt)
            return f"left the {self.pr.lm.continued} range"
        if float(np.max(pt.amplitude)) > s.amplitude_max:
            if self.locate_bounds:
                pt = self._end_on_amplitude(pt)
            return amplitude_bound_note(self.pr.lm.model, pt.amplitude, self.pr.lm.continued, pt.R)
        if pt.T > s.homoclinic_factor * self.hopf_period and self._period_grows_at_settled_R(pt) \
                and self._homoclinic(pt):
            return HOMOCLINIC
        if pt.T > self.period_max:
            return f"period bound reached: T = {pt.T:.6g} > {self.period_max:.6g} at {self.pr.lm.continued} = {pt.R:.6g}"
        a = float(pt.amplitude[self.iw])
        if self.must_grow and self.peak <= self.first_peak and a < 0.5 * self.first_peak:
            return SHRANK_AT_START
        self.peak = max(self.peak, a)
        if self.peak > 8 * self.first_peak and a < SHRUNK * self.peak and len(self.br.points) > 3:
            return "the cycle shrinks to an equilibrium: arrival at a Hopf point"
        return ""

    def grow(self, step: float, new) -> float:
        iters = new[2]
        if iters <= 3:
            return min(step * 1.5, self.s.ds_max)
        if iters >= self.s.max_iter - 2:
            return max(step / 1.5, self.s.ds_min)
        return step

    def exhausted(self, attempts: int) -> bool:
        return len(self.br.points) >= self.max_steps

    def underflow_note(self) -> str:
        return "incomplete: step size underflow (the corrector failed or the branch jumped)"

    def finish(self, note: str, complete: bool) -> CycleBranch:
        br, last = self.br, self.br.points[-1]
        kind, data = "END", {}
        if note != HOMOCLINIC and not complete and last.T > self.s.homoclinic_factor * self.hopf_period \
                and self._period_grows_at_settled_R(last) and self._homoclinic(last):
            # The shooting gave up on a long orbit that nears an equilibrium: the same end, R
            # known to the last step's change.
            prev = br.points[-2] if len(br.points) > 1 else last
            note, complete = HOMOCLINIC, True
            data["R_accuracy"] = abs(last.R - prev.R)
        if note == HOMOCLINIC:
            x_eq, dist = self.saddle
            kind = "HOM"
            # Where R has settled on the homoclinic one (to 1e-8), its wiggles are the shooting's
            # error, not folds.
            noise = [sp for sp in br.special if abs(sp.R - last.R) <= 1e-8 * abs(last.R)]
            br.special = [sp for sp in br.special if not any(sp is q for q in noise)]
            for q in br.points:
                if q.special and any(q.R == sp.R and q.T == sp.period for sp in noise):
                    q.special = False
            data.update(equilibrium=[float(v) for v in x_eq], distance=float(dist),
                        period_ratio=float(last.T / self.hopf_period))
            name = self.pr.lm.model.parameter_names[0]
            note = (f"homoclinic orbit at {name} = {last.R:.10g}: the period {last.T:.6g} is "
                    f"{last.T / self.hopf_period:.3g} Hopf periods and the orbit passes within {dist:.2g} of "
                    f"its size from an equilibrium")
        br.end, br.complete = note, complete and note != SHRANK_AT_START
        br.special.append(SpecialPoint(kind, br.id, last.R, float(last.amplitude[self.iw]), last.T,
                                       x=last.x0.copy(), note=note, data=data))
        return br


def continue_cycles(problem: ShootingProblem, first: OrbitPoint, t0: np.ndarray, *, R_range: tuple[float, float],
                    settings: CycleSettings, hopf_period: float, branch_id: str = "PO1",
                    amplitude_floor: np.ndarray | None = None, i_measured: int = 0,
                    must_grow: bool = False, kind: type[CycleContinuation] | None = None) -> CycleBranch:
    """Follow a branch of periodic orbits from a converged orbit ``first`` along ``t0``.

    The branch ends, in order of the checks: on leaving the R range (on the bound); at the
    amplitude bound (on it); at a homoclinic orbit (:data:`HOMOCLINIC`: the period above
    ``homoclinic_factor`` Hopf periods and grown by :data:`PERIOD_GROWTH` while R changed by less
    than :data:`SETTLED`, the orbit within :data:`NEAR` of its size from an equilibrium; also where the shooting fails on such
    an orbit); at the period bound; when the cycle shrinks back to an equilibrium (arrival at a
    Hopf point); or, as ``incomplete``, at ``max_steps`` or when the step size underflows. With ``must_grow`` (a branch leaving its
    Hopf point), also as :data:`SHRANK_AT_START` when the amplitude falls to half the first
    orbit's before ever exceeding it: the branch is heading back into its Hopf point. ``kind``: a
    subclass of :class:`CycleContinuation` to follow it with (its own tests and ends).
    """
    n = problem.n
    floor = amplitude_floor if amplitude_floor is not None else np.full(n, 1e-9)
    cont = (kind or CycleContinuation)(problem, first, t0, R_range=R_range, settings=settings, hopf_period=hopf_period,
                                       branch_id=branch_id, floor=floor, i_measured=i_measured, must_grow=must_grow)
    # The tangent depends on the phase condition's reference: take it with this
    # continuation's (the first orbit itself), oriented like t0.
    sc = cont.scale(first)
    cont.ref = (cont.u[:n].copy(), cont.normal(cont.u, sc))
    try:
        D = problem.residual(cont.u, cont.ref)[1]
    except RuntimeError:
        return CycleBranch(id=branch_id, points=[first], end="incomplete: the first cycle cannot be integrated",
                           complete=False)
    cont.t = null_tangent(D * sc, t0)
    first.tangent = cont.t
    return cont.run()
