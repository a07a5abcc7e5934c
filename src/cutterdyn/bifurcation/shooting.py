"""Periodic orbits by single shooting: the residual, its exact Jacobian and the Floquet multipliers.

For u = (x0, T, R) the shooting residual is

    F(u) = [ phi_T(x0; R) - x0 ;  g . (x0 - x_ref) ] = 0,

with phi the flow and g the phase condition's normal. The state, the monodromy Phi(T) and the
R-sensitivity are integrated together in compiled code
(:func:`cutterdyn.simulation.kernels.compiled.compile_variational`), which gives the whole
Jacobian of F and the Floquet multipliers. The trivial multiplier is identified by its
eigenvector, the flow direction f(x0) (an exact eigenvector of Phi(T) with multiplier 1), and
removed; the others decide stability. An orbit's closest approach to an equilibrium
(:func:`approach_to_equilibrium`) tells a cycle near a homoclinic orbit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import LinearModel
from ..parameters import with_continued
from ..simulation.kernels.compiled import compiled_variational

__all__ = ["nontrivial_multipliers", "OrbitPoint", "ShootingProblem", "orbit_at", "orbits_at", "approach_to_equilibrium"]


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
    center: np.ndarray = field(default_factory=lambda: np.zeros(0))  # mid-range of each state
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
        return with_continued(self.p, R)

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
                          amplitude=0.5 * (hi - lo), center=0.5 * (hi + lo))

    def samples(self, x0: np.ndarray, T: float, R: float, k: int = 300, bound: float | None = None) -> np.ndarray:
        """The orbit sampled at ``k`` equally spaced times over one period (rows: times); only
        those before the integration leaves ``|x - x0| < bound`` (default: the shooting's bound).
        An orbit near a homoclinic one can leave by the saddle's unstable manifold and escape
        to infinity, in a blow-up that stiffens as it goes: a bound near the orbit's size ends
        the integration at once."""
        from scipy.integrate import solve_ivp

        q = self._p(R)
        bound = self.bound if bound is None else bound

        def escape(t, x):
            return bound - float(np.max(np.abs(x - x0)))

        escape.terminal = True
        sol = solve_ivp(lambda t, x: self.f(x, q), (0.0, T), x0, method="DOP853", rtol=self.rtol,
                        atol=self.atol, t_eval=np.linspace(0.0, T, k), events=escape)
        return sol.y.T


def _newton_step(A: np.ndarray, b: np.ndarray, sc: np.ndarray) -> np.ndarray:
    """Newton step in scaled variables by truncated SVD: directions the residual barely
    sees (a slow mode with multiplier near 1) get no noise-driven step."""
    return sc * np.linalg.lstsq(A * sc, b, rcond=1e-10)[0]


def orbit_at(problem: ShootingProblem, start: OrbitPoint, R: float, newton_tol: float = 1e-10,
             max_iter: int = 30) -> OrbitPoint:
    """The periodic orbit at a given R, by Newton from a nearby branch point (R pinned).

    The phase condition's normal is the flow direction in the metric scaled by the orbit's
    amplitudes, as the continuation's: with the plain flow direction a fast state of large
    amplitude (a current) makes the section nearly that state's level, and Newton can run off
    to a negative period."""
    n = start.x0.size
    u = np.concatenate([start.x0, [start.T, R]])
    sc = np.concatenate([np.maximum(start.amplitude, 1e-12), [start.T, abs(R)]])
    g = problem.f(start.x0, problem._p(start.R)) / sc[:n]
    ref = (start.x0.copy(), g / sc[:n] / np.linalg.norm(g))
    for _ in range(max_iter):
        F, D, Phi, ext = problem.residual(u, ref)
        du = _newton_step(np.vstack([D, np.eye(n + 2)[n + 1]]), -np.concatenate([F, [0.0]]), sc)
        u = u + du
        u[n + 1] = R  # pinned: its Newton step is zero but for rounding
        if not u[n] > 0:
            raise RuntimeError(f"no periodic orbit converged at {problem.lm.continued} = {R:g}: the period fell to "
                               f"{u[n]:.3g}")
        if np.max(np.abs(du / sc)) < newton_tol or np.max(np.abs(F[:n] / sc[:n])) < 1e-10:
            break
    else:
        raise RuntimeError(f"no periodic orbit converged at {problem.lm.continued} = {R:g}")
    F, D, Phi, ext = problem.residual(u, ref)
    return problem.orbit_point(u, Phi, ext)


def approach_to_equilibrium(problem: ShootingProblem, pt: OrbitPoint, floor: np.ndarray,
                            k: int = 400) -> tuple[np.ndarray, float] | None:
    """The equilibrium an orbit passes closest to, and how close, relative to the orbit's size.

    The orbit is sampled at ``k`` equal times; Newton's method from the slowest sample (an
    orbit near a homoclinic one spends most of its period by the equilibrium) gives the
    equilibrium; the distance is the least, over the samples, of the largest state difference
    in units of that state's amplitude. None where Newton fails.
    """
    X = problem.samples(pt.x0, pt.T, pt.R, k, bound=10 * float(np.max(pt.amplitude)))
    q = problem._p(pt.R)
    size = np.maximum(pt.amplitude, floor)
    speed = [float(np.max(np.abs(problem.f(x, q)) / size)) for x in X]
    x_eq = problem.lm.newton(X[int(np.argmin(speed))], q)
    if x_eq is None:
        return None
    return x_eq, float(np.min(np.max(np.abs(X - x_eq) / size, axis=1)))


def orbits_at(problem: ShootingProblem, branch_rows: Sequence[Mapping], state_names: Sequence[str], R: float,
              k: int = 300) -> list[tuple[bool, np.ndarray]]:
    """Every cycle of the continued branches (``branch_<...>.csv`` rows of one variant) at R:
    (stable, the orbit sampled at ``k`` times over one period), by Newton from the branch point
    before R on each stretch of a branch that crosses it."""
    out = []
    mine = [r for r in branch_rows if r.get("kind", "cycle") == "cycle"]
    n = len(state_names)
    for j in range(len(mine) - 1):
        r0, r1 = mine[j], mine[j + 1]
        if r0["branch"] != r1["branch"] or (float(r0["R"]) - R) * (float(r1["R"]) - R) > 0:
            continue
        start = OrbitPoint(x0=np.array([float(r0[f"x0_{s}"]) for s in state_names]), T=float(r0["period"]),
                           R=float(r0["R"]), multipliers=np.array([]), amplitude=np.ones(n))
        try:
            orb = orbit_at(problem, start, R)
        except RuntimeError:
            continue
        out.append((orb.stable, problem.samples(orb.x0, orb.T, R, k)))
    return out
