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

from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import critical_vectors, first_lyapunov
from ..parameters import with_parameters
from .continuation import Continuation, locate_zero, null_tangent
from .points import SpecialPoint
from .shooting import OrbitPoint, ShootingProblem, _newton_step

__all__ = ["SHRANK_AT_START", "CycleSettings", "CycleBranch", "CycleContinuation", "continue_cycles",
           "branch_from_hopf"]


#: How :func:`continue_cycles` ends a branch (``must_grow``) that heads back into its Hopf point.
SHRANK_AT_START = "incomplete: the cycle shrank back toward its Hopf point"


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
    newton_tol: float = 1e-9
    rtol: float = 1e-10
    atol: float = 1e-12

    @classmethod
    def from_config(cls, section: dict | None) -> "CycleSettings":
        """From the config's ``continuation`` section (missing keys: defaults)."""
        s = dict(section or {})
        kw = {k: type(getattr(cls, k))(s[k]) for k in ("ds", "ds_max", "max_steps", "amplitude_max",
                                                         "period_max_factor", "max_turn", "max_jump") if k in s}
        return cls(**kw)


@dataclass
class CycleBranch:
    """A branch of periodic orbits, its located special points and how it ended."""

    id: str = ""
    points: list[OrbitPoint] = field(default_factory=list)
    special: list[SpecialPoint] = field(default_factory=list)
    end: str = ""
    complete: bool = True


class CycleContinuation(Continuation):
    """One direction of a branch of periodic orbits: the shooting system in u = (x0, T, R)
    (:class:`cutterdyn.bifurcation.shooting.ShootingProblem`), the test functions LPC, PD, NS
    and BPC of the nontrivial multipliers, and the ends of :func:`continue_cycles`.

    The phase condition's reference is the current orbit, with the flow direction in the scaled
    metric as its normal; the steps are scaled by the current cycle's size.
    """

    tests = ("LPC", "PD", "NS", "BPC")
    rcond = 1e-10    # truncated SVD: directions the residual barely sees get no noise-driven step

    def __init__(self, problem: ShootingProblem, first: OrbitPoint, t: np.ndarray, *, R_range: tuple[float, float],
                 settings: CycleSettings, period_max: float, branch_id: str, floor: np.ndarray, i_omega1: int,
                 must_grow: bool):
        super().__init__(settings.ds, settings.ds_max, settings.ds_min, settings.max_steps)
        self.max_iter = settings.max_iter
        self.pr, self.s, self.n = problem, settings, problem.n
        self.R_range, self.period_max, self.floor, self.iw, self.must_grow = R_range, period_max, floor, i_omega1, must_grow
        self.br = CycleBranch(id=branch_id, points=[first])
        self.u = np.concatenate([first.x0, [first.T, first.R]])
        self.t = t
        self.peak = self.first_peak = float(first.amplitude[i_omega1])
        self.ref: tuple | None = None

    def scale(self, pt: OrbitPoint) -> np.ndarray:
        return np.concatenate([np.maximum(pt.amplitude, self.floor), [pt.T, max(abs(pt.R), 1e-12)]])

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
        self.sc = self.scale(pt0)
        self.ref = (self.u[:self.n].copy(), self.normal(self.u, self.sc))
        res = self.newton(self.u, self.t, self.sc, ds)
        if res is None:
            return None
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
            return "left the R range"
        if float(np.max(pt.amplitude)) > s.amplitude_max:
            return f"amplitude bound {s.amplitude_max:g} reached"
        if pt.T > self.period_max:
            return f"period blow-up (homoclinic approach): T = {pt.T:.6g} > {self.period_max:.6g}"
        a = float(pt.amplitude[self.iw])
        if self.must_grow and self.peak <= self.first_peak and a < 0.5 * self.first_peak:
            return SHRANK_AT_START
        self.peak = max(self.peak, a)
        if self.peak > 8 * self.first_peak and a < 0.05 * self.peak and len(self.br.points) > 3:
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
        br.end, br.complete = note, complete and note != SHRANK_AT_START
        br.special.append(SpecialPoint("END", br.id, last.R, float(last.amplitude[self.iw]), last.T,
                                       x=last.x0.copy(), note=note))
        return br


def continue_cycles(problem: ShootingProblem, first: OrbitPoint, t0: np.ndarray, *, R_range: tuple[float, float],
                    settings: CycleSettings, period_max: float, branch_id: str = "PO1",
                    amplitude_floor: np.ndarray | None = None, i_omega1: int = 0,
                    must_grow: bool = False) -> CycleBranch:
    """Follow a branch of periodic orbits from a converged orbit ``first`` along ``t0``.

    The branch ends, in order of the checks: on leaving the R range; at the amplitude
    bound; at the period bound (period blow-up: a homoclinic approach); when the cycle
    shrinks back to an equilibrium (arrival at a Hopf point); or, as ``incomplete``, at
    ``max_steps`` or when the step size underflows. With ``must_grow`` (a branch leaving its
    Hopf point), also as :data:`SHRANK_AT_START` when the amplitude falls to half the first
    orbit's before ever exceeding it: the branch is heading back into its Hopf point.
    """
    n = problem.n
    floor = amplitude_floor if amplitude_floor is not None else np.full(n, 1e-9)
    cont = CycleContinuation(problem, first, t0, R_range=R_range, settings=settings, period_max=period_max,
                             branch_id=branch_id, floor=floor, i_omega1=i_omega1, must_grow=must_grow)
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


def _drop_start_artefacts(br: CycleBranch, i_omega1: int) -> None:
    """Drop special points on cycles too small to tell from the equilibrium (below 1 % of
    the branch's largest amplitude), on a branch whose seed had to shrink to converge: there
    the shooting is nearly singular and a test function can change sign without a bifurcation."""
    peak = max((float(p.amplitude[i_omega1]) for p in br.points), default=0.0)
    br.special = [sp for sp in br.special if sp.type == "END" or sp.amplitude_omega1 >= 0.01 * peak]


def branch_from_hopf(lm: LinearModel, forms, p: np.ndarray, R0: float, omega0: float, x_eq: np.ndarray, *,
                     R_range: tuple[float, float], settings: CycleSettings, branch_id: str = "PO1",
                     seed_amplitude: float = 1.0) -> tuple[CycleBranch, dict]:
    """Continue the cycles born at a Hopf point, starting from the normal-form prediction.

    With x = z q + c.c. (|q| = 1) and d Re λ/dR = δ, the first Lyapunov coefficient gives
    the cycle of |z| at R = R0 + η, η = -Re(c1) |z|^2 / δ. The seed is that cycle with
    amplitude 2|z| = ``seed_amplitude`` (scaled down until the first point converges
    close to it); the first point keeps the amplitude along the seed direction and
    solves for R.
    """
    q0 = with_parameters(p, R=R0)
    A, H2, H3 = forms.at(x_eq, q0)
    qv, _ = critical_vectors(A, omega0)
    c1 = first_lyapunov(A, H2, H3, omega0)
    dlam = lm.eigenvalue_derivative(x_eq, q0, 1j * omega0)
    n = lm.n
    problem = ShootingProblem(lm, p, rtol=settings.rtol, atol=settings.atol, bound=10 * settings.amplitude_max)
    iw = lm.model.state_names.index("omega1")
    period_max = settings.period_max_factor * 2 * np.pi / omega0
    z = seed_amplitude / 2
    for _ in range(6):
        eta = -c1.real * z**2 / dlam.real if dlam.real != 0 else 0.0
        eta = float(np.clip(eta, -0.05 * R0, 0.05 * R0))
        x0 = x_eq + 2 * z * qv.real  # x = z q + c.c. at phase 0
        T0 = 2 * np.pi / (omega0 + dlam.imag * eta)
        first = _first_point(problem, x0, T0, R0 + eta, x_eq, np.full(n, 2 * z))
        if first is not None and abs(first.amplitude @ np.abs(qv) - 2 * z) < 0.5 * 2 * z:
            break
        z /= 4
    seed = {"R": R0 + eta, "T": T0, "amplitude": 2 * z, "c1": [c1.real, c1.imag],
            "dlambda_dR": [dlam.real, dlam.imag]}
    if first is None:
        br = CycleBranch(id=branch_id, end="incomplete: the first cycle did not converge", complete=False)
        br.special.append(SpecialPoint("END", branch_id, R0, note=br.end))
        return br, seed
    floor = 1e-3 * np.maximum(first.amplitude, 1e-12)
    sc = np.concatenate([np.maximum(first.amplitude, floor), [first.T, R0]])
    t = first.tangent
    # Head away from the Hopf point: the amplitude grows along the branch's start.
    d = np.concatenate([(first.x0 - x_eq) / sc[:n], [0.0, 0.0]])
    if t @ d < 0:
        t = -t
    br = continue_cycles(problem, first, t, R_range=R_range, settings=settings, period_max=period_max,
                         branch_id=branch_id, amplitude_floor=floor, i_omega1=iw, must_grow=True)
    if br.end == SHRANK_AT_START:
        # The offset test misjudged the way up the branch (it did on the derived controlled
        # model, eig_T35, Kn = 0.5, at R0 = 0.025918: 400 steps crawling on vanishing cycles).
        br = continue_cycles(problem, first, -t, R_range=R_range, settings=settings, period_max=period_max,
                             branch_id=branch_id, amplitude_floor=floor, i_omega1=iw, must_grow=True)
    if z < seed_amplitude / 2:
        _drop_start_artefacts(br, iw)  # the seed had to shrink: the start is nearly singular
    return br, seed


def _first_point(problem: ShootingProblem, x0: np.ndarray, T0: float, R0: float, x_eq: np.ndarray,
                 sc_x: np.ndarray) -> OrbitPoint | None:
    """Newton from the seed with the amplitude along the seed direction pinned and R free.

    Near a Hopf point R - R0 grows like the amplitude squared: R is well determined by the
    amplitude, while the amplitude is ill determined by R."""
    n = problem.n
    sc = np.concatenate([sc_x, [T0, max(abs(R0), 1e-12)]])
    u = np.concatenate([x0, [T0, R0]])
    ref = (x0.copy(), problem.f(x0, problem._p(R0)))
    d = x0 - x_eq
    pin = np.concatenate([d / np.linalg.norm(d), [0.0, 0.0]])
    u_seed = u.copy()
    for _ in range(30):
        try:
            F, D, Phi, ext = problem.residual(u, ref)
        except RuntimeError:
            return None
        du = _newton_step(np.vstack([D, pin]), -np.concatenate([F, [pin @ (u - u_seed)]]), sc)
        u = u + du
        if np.max(np.abs(du / sc)) < 1e-10 or np.max(np.abs(F[:n] / sc[:n])) < 1e-9:
            break
    else:
        return None
    try:
        F, D, Phi, ext = problem.residual(u, ref)
    except RuntimeError:
        return None
    pt = problem.orbit_point(u, Phi, ext)
    pt.tangent = null_tangent(D * np.concatenate([np.maximum(pt.amplitude, 1e-12), [pt.T, abs(pt.R)]]), None)
    return pt
