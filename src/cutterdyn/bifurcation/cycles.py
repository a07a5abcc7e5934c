"""Branches of periodic orbits in R, by single shooting, with their special points located.

For u = (x0, T, R) the shooting residual is

    F(u) = [ phi_T(x0; R) - x0 ;  f(x_ref; R_ref) . (x0 - x_ref) ] = 0,

with phi the flow. The state, the monodromy Phi(T) and the R-sensitivity are integrated
together in compiled code (:func:`cutterdyn.batch.compile_variational`), which gives the
whole Jacobian of F and the Floquet multipliers. Pseudo-arclength steps are scaled by
the current cycle's size, so a branch can grow by orders of magnitude in a few dozen
steps. A step is rejected and retried smaller when the corrector needs too many
iterations, the tangent turns by more than ``max_turn``, or the amplitude or period jumps
(the guard against jumping onto another family of cycles).

The trivial multiplier is identified by its eigenvector, which is the flow direction
f(x0) (an exact eigenvector of Phi(T) with multiplier 1), and removed; the others decide
stability and the test functions of the special points:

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

from ..batch import compiled_variational
from ..linear import LinearModel
from ..lyapunov import critical_vectors, first_lyapunov
from ..symbols import PARAMETER_INDEX
from .points import SpecialPoint, locate_zero

__all__ = ["OrbitPoint", "CycleBranch", "CycleSettings", "ShootingProblem", "continue_cycles",
           "branch_from_hopf", "orbit_at", "nontrivial_multipliers", "SHRANK_AT_START"]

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


def nontrivial_multipliers(Phi: np.ndarray, f0: np.ndarray) -> np.ndarray:
    """The Floquet multipliers of a monodromy matrix but the trivial one.

    The trivial multiplier belongs to the flow direction ``f0`` = f(x0): the removed one is
    that whose eigenvector is most nearly parallel to it, not the one nearest 1 (which
    near a fold or a branch point of cycles may be another)."""
    mu, V = np.linalg.eig(Phi)
    fn = f0 / np.linalg.norm(f0)
    align = np.abs(np.conj(V).T @ fn) / np.linalg.norm(V, axis=0)
    return np.delete(mu, int(np.argmax(align)))


@dataclass
class OrbitPoint:
    """One periodic orbit on a branch."""

    x0: np.ndarray
    T: float
    R: float
    multipliers: np.ndarray      # the nontrivial ones
    amplitude: np.ndarray        # half peak-to-peak of each state
    tangent: np.ndarray = field(default_factory=lambda: np.zeros(0))
    special: bool = False        # a located special point, inserted between two steps

    @property
    def stable(self) -> bool:
        """Every nontrivial multiplier inside the unit circle."""
        return bool(np.all(np.abs(self.multipliers) < 1.0))

    @property
    def max_multiplier(self) -> float:
        """The largest modulus of a nontrivial multiplier."""
        return float(np.max(np.abs(self.multipliers))) if self.multipliers.size else 0.0

    def tests(self) -> dict[str, float]:
        """The test functions of LPC, PD, NS and BPC at this point."""
        mu = self.multipliers
        ns = 1.0
        for i in range(mu.size):
            for j in range(i + 1, mu.size):
                ns *= mu[i] * mu[j] - 1.0
        return {"LPC": float(self.tangent[-1]) if self.tangent.size else 0.0,
                "PD": float(np.real(np.prod(mu + 1.0))), "NS": float(np.real(ns)),
                "BPC": float(np.real(np.prod(mu - 1.0)))}


@dataclass
class CycleBranch:
    """A branch of periodic orbits, its located special points and how it ended."""

    id: str = ""
    points: list[OrbitPoint] = field(default_factory=list)
    special: list[SpecialPoint] = field(default_factory=list)
    end: str = ""
    complete: bool = True


class ShootingProblem:
    """Periodic orbits of ``x' = f(x; p)`` with R free.

    Parameters
    ----------
    lm : LinearModel
    p : array
        Parameters (R is replaced).
    rtol, atol : float
        Integration tolerances of the shooting.
    bound : float
        A trial orbit leaving ``|x - x0| < bound`` fails at once instead of running on.
    """

    def __init__(self, lm: LinearModel, p: np.ndarray, rtol: float = 1e-10, atol: float = 1e-12,
                 bound: float = 1e6):
        self.lm = lm
        self.f = lm.rhs
        self.shoot = compiled_variational(lm.model).shoot
        self.p = np.array(p, dtype=float)
        self.rtol, self.atol, self.bound = rtol, atol, bound
        self.n = lm.n

    def _p(self, R: float) -> np.ndarray:
        q = self.p.copy()
        q[PARAMETER_INDEX["R"]] = R
        return q

    def flow(self, x0: np.ndarray, T: float, R: float):
        """x(T), the monodromy Phi(T), dx(T)/dR and the extrema (lo, hi) of each state."""
        n = self.n
        y0 = np.concatenate([x0, np.eye(n).ravel(), np.zeros(n)])
        y = np.empty_like(y0)
        lo, hi = np.empty(n), np.empty(n)
        status = self.shoot(y0, self._p(R), float(T), self.rtol, self.atol, self.bound, n, y, lo, hi)
        if status != 0 or not np.all(np.isfinite(y)):
            raise RuntimeError("the trial orbit escaped" if status == 1 else "the shooting integration failed")
        return y[:n], y[n:n + n * n].reshape(n, n), y[n + n * n:], (lo, hi)

    def residual(self, u: np.ndarray, ref: tuple[np.ndarray, np.ndarray]):
        """F(u), dF/du, Phi and the state extrema for u = (x0, T, R); ``ref`` = (x_ref, g): the
        phase condition is g . (x0 - x_ref) = 0 (g the flow direction at x_ref, maybe scaled)."""
        n = self.n
        x0, T, R = u[:n], u[n], u[n + 1]
        xT, Phi, s, ext = self.flow(x0, T, R)
        x_ref, f_ref = ref
        F = np.concatenate([xT - x0, [f_ref @ (x0 - x_ref)]])
        D = np.zeros((n + 1, n + 2))
        D[:n, :n] = Phi - np.eye(n)
        D[:n, n] = self.f(xT, self._p(R))
        D[:n, n + 1] = s
        D[n, :n] = f_ref
        return F, D, Phi, ext

    def orbit_point(self, u: np.ndarray, Phi: np.ndarray, ext) -> OrbitPoint:
        n = self.n
        lo, hi = ext
        mu = nontrivial_multipliers(Phi, self.f(u[:n], self._p(u[n + 1])))
        return OrbitPoint(x0=u[:n].copy(), T=float(u[n]), R=float(u[n + 1]), multipliers=mu,
                          amplitude=0.5 * (hi - lo))

    def samples(self, x0: np.ndarray, T: float, R: float, k: int = 300) -> np.ndarray:
        """The orbit sampled at ``k`` equally spaced times over one period (rows: times)."""
        from scipy.integrate import solve_ivp

        q = self._p(R)
        sol = solve_ivp(lambda t, x: self.f(x, q), (0.0, T), x0, method="DOP853", rtol=self.rtol,
                        atol=self.atol, t_eval=np.linspace(0.0, T, k))
        return sol.y.T


def _newton_step(A: np.ndarray, b: np.ndarray, sc: np.ndarray) -> np.ndarray:
    """Newton step in scaled variables by truncated SVD: directions the residual barely
    sees (a slow mode with multiplier near 1) get no noise-driven step."""
    return sc * np.linalg.lstsq(A * sc, b, rcond=1e-10)[0]


def _tangent(D: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    t = np.linalg.svd(D)[2][-1]
    if previous is not None and t @ previous < 0:
        t = -t
    return t / np.linalg.norm(t)


class _Stepper:
    """Corrector and tangent of the cycle continuation, in scaled variables."""

    def __init__(self, problem: ShootingProblem, settings: CycleSettings):
        self.pr, self.s = problem, settings
        self.n = problem.n

    def scale(self, pt: OrbitPoint, floor: np.ndarray) -> np.ndarray:
        return np.concatenate([np.maximum(pt.amplitude, floor), [pt.T, max(abs(pt.R), 1e-12)]])

    def correct(self, u: np.ndarray, t: np.ndarray, sc: np.ndarray, ds: float, ref):
        """The point at arclength ``ds`` from ``u`` along ``t``: (v, D, Phi, ext, iterations) or None."""
        n, s = self.n, self.s
        v = u + ds * t * sc
        for it in range(1, s.max_iter + 1):
            try:
                F, D, Phi, ext = self.pr.residual(v, ref)
            except RuntimeError:
                return None
            G = np.concatenate([F, [t @ ((v - u) / sc) - ds]])
            dv = _newton_step(np.vstack([D, t / sc]), -G, sc)
            v = v + dv
            if v[n] <= 0:
                return None
            if np.max(np.abs(dv / sc)) < s.newton_tol or np.max(np.abs(F[:n] / sc[:n])) < 1e-9:
                try:
                    F, D, Phi, ext = self.pr.residual(v, ref)
                except RuntimeError:
                    return None
                return v, D, Phi, ext, it
        return None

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
        pt.tangent = _tangent(D * sc, orient)
        return pt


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
    s = settings
    st = _Stepper(problem, s)
    n = problem.n
    floor = amplitude_floor if amplitude_floor is not None else np.full(n, 1e-9)
    br = CycleBranch(id=branch_id, points=[first])
    u = np.concatenate([first.x0, [first.T, first.R]])
    # The tangent depends on the phase condition's reference: take it with this
    # continuation's (the first orbit itself), oriented like t0.
    sc = st.scale(first, floor)
    ref = (u[:n].copy(), st.normal(u, sc))
    try:
        D = problem.residual(u, ref)[1]
    except RuntimeError:
        return CycleBranch(id=branch_id, points=[first], end="incomplete: the first cycle cannot be integrated",
                           complete=False)
    t = _tangent(D * sc, t0)
    first.tangent = t
    step = s.ds
    peak = first_peak = float(first.amplitude[i_omega1])

    def end(note: str, complete: bool = True):
        last = br.points[-1]
        br.end, br.complete = note, complete
        br.special.append(SpecialPoint("END", branch_id, last.R, float(last.amplitude[i_omega1]), last.T,
                                       x=last.x0.copy(), note=note))
        return br

    while len(br.points) < s.max_steps:
        pt0 = br.points[-1]
        sc = st.scale(pt0, floor)
        ref = (u[:n].copy(), st.normal(u, sc))
        res = st.correct(u, t, sc, step, ref)
        ok = res is not None
        if ok:
            v, D, Phi, ext, iters = res
            pt = st.point(v, D, Phi, ext, sc, t)
            a0, a1 = float(np.max(pt0.amplitude / sc[:n])), float(np.max(pt.amplitude / sc[:n]))
            ok = (float(np.arccos(np.clip(pt.tangent @ t, -1.0, 1.0))) <= s.max_turn
                  and abs(a1 - a0) <= s.max_jump * max(a0, 1.0)
                  and abs(pt.T - pt0.T) <= s.max_jump * pt0.T)
        if not ok:
            step /= 2
            if step < s.ds_min:
                return end("incomplete: step size underflow (the corrector failed or the branch jumped)", False)
            continue
        tests0, tests1 = pt0.tests(), pt.tests()
        lpc_here = tests0["LPC"] * tests1["LPC"] < 0
        found = []
        for kind in ("LPC", "PD", "NS", "BPC"):
            if tests0[kind] * tests1[kind] >= 0 or (kind == "BPC" and lpc_here):
                continue
            hit = _locate(st, u, t, sc, step, ref, kind, tests0[kind], tests1[kind], branch_id, i_omega1)
            if hit is not None:
                found.append(hit)
        # Located points join the branch in their place along the step, so that stability
        # intervals end exactly at them.
        for sp, opt, _ in sorted(found, key=lambda h: h[2]):
            br.special.append(sp)
            opt.special = True
            br.points.append(opt)
        br.points.append(pt)
        u, t = v, pt.tangent
        if not R_range[0] <= pt.R <= R_range[1]:
            return end("left the R range")
        if float(np.max(pt.amplitude)) > s.amplitude_max:
            return end(f"amplitude bound {s.amplitude_max:g} reached")
        if pt.T > period_max:
            return end(f"period blow-up (homoclinic approach): T = {pt.T:.6g} > {period_max:.6g}")
        a = float(pt.amplitude[i_omega1])
        if must_grow and peak <= first_peak and a < 0.5 * first_peak:
            return end(SHRANK_AT_START, False)
        peak = max(peak, a)
        if peak > 8 * float(first.amplitude[i_omega1]) and a < 0.05 * peak and len(br.points) > 3:
            return end("the cycle shrinks to an equilibrium: arrival at a Hopf point")
        if iters <= 3:
            step = min(step * 1.5, s.ds_max)
        elif iters >= s.max_iter - 2:
            step = max(step / 1.5, s.ds_min)
    return end(f"incomplete: max_steps = {s.max_steps} reached", False)


def _drop_start_artefacts(br: CycleBranch, i_omega1: int) -> None:
    """Drop special points on cycles too small to tell from the equilibrium (below 1 % of
    the branch's largest amplitude), on a branch whose seed had to shrink to converge: there
    the shooting is nearly singular and a test function can change sign without a bifurcation."""
    peak = max((float(p.amplitude[i_omega1]) for p in br.points), default=0.0)
    br.special = [sp for sp in br.special if sp.type == "END" or sp.amplitude_omega1 >= 0.01 * peak]


def _locate(st: _Stepper, u, t, sc, step, ref, kind, psi0, psi1, bid, iw):
    """Locate a sign change of ``kind``'s test function inside the step from ``u``:
    (the special point, its orbit, its arclength from ``u``), or None."""
    cache = {}

    def at(ds):
        res = st.correct(u, t, sc, ds, ref)
        if res is None:
            return np.nan
        pt = st.point(*res[:4], sc, t)
        cache[ds] = pt
        return pt.tests()[kind]

    s_tol = 1e-10 * step if kind == "LPC" else 1e-8 * step
    ds = locate_zero(at, step, psi0, psi1, s_tol=s_tol)
    at(ds)
    pt = cache.get(ds)
    if pt is None or not abs(pt.tests()[kind]) <= 1e-3 * max(abs(psi0), abs(psi1)):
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
    return SpecialPoint(kind, bid, pt.R, float(pt.amplitude[iw]), pt.T, x=pt.x0.copy(), note=note, data=data), pt, ds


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
    q0 = np.array(p, dtype=float)
    q0[PARAMETER_INDEX["R"]] = R0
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
    pt.tangent = _tangent(D * np.concatenate([np.maximum(pt.amplitude, 1e-12), [pt.T, abs(pt.R)]]), None)
    return pt


def orbit_at(problem: ShootingProblem, start: OrbitPoint, R: float, newton_tol: float = 1e-10,
             max_iter: int = 30) -> OrbitPoint:
    """The periodic orbit at a given R, by Newton from a nearby branch point (R pinned)."""
    n = start.x0.size
    u = np.concatenate([start.x0, [start.T, R]])
    ref = (start.x0.copy(), problem.f(start.x0, problem._p(start.R)))
    sc = np.concatenate([np.maximum(start.amplitude, 1e-12), [start.T, abs(R)]])
    for _ in range(max_iter):
        F, D, Phi, ext = problem.residual(u, ref)
        du = _newton_step(np.vstack([D, np.eye(n + 2)[n + 1]]), -np.concatenate([F, [0.0]]), sc)
        u = u + du
        if np.max(np.abs(du / sc)) < newton_tol or np.max(np.abs(F[:n] / sc[:n])) < 1e-10:
            break
    else:
        raise RuntimeError(f"no periodic orbit converged at R = {R:g}")
    F, D, Phi, ext = problem.residual(u, ref)
    return problem.orbit_point(u, Phi, ext)
