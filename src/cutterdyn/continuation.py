"""Continuation of the periodic orbits born at a Hopf point, in R.

Single shooting with the exact variational equations: for u = (x0, T, R),

    F(u) = [ phi_T(x0; R) - x0 ;  f(x_ref; R_ref) . (x0 - x_ref) ] = 0,

where phi is the flow. Integrating x' = f, Phi' = J Phi, s' = J s + df/dR alongside
gives the whole Jacobian of F: the monodromy matrix Phi(T) (whose eigenvalues are the
Floquet multipliers), f(x(T)) and s(T). Pseudo-arclength steps (predictor along the
null vector of dF, corrector with the arclength condition) pass folds of cycles, which
are found as sign changes of the tangent's R component.

Chosen over pycont-lite (fixed midpoint mesh, no Floquet multipliers of cycles) and
jaxcont (pulls in JAX for a four- or five-state ODE): shooting on these small, mildly
stiff systems gives the multipliers exactly and is short.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from scipy.integrate import solve_ivp

from .linear import LinearModel
from .symbols import PARAMETER_NAMES

__all__ = ["OrbitPoint", "Branch", "ShootingProblem", "continue_orbits", "BRANCH_COLUMNS"]

_IR = PARAMETER_NAMES.index("R")
BRANCH_COLUMNS = ("variant", "system", "Kc", "Kn", "R", "amplitude_omega1", "period", "stable",
                  "max_multiplier", "fold")


@dataclass
class OrbitPoint:
    """One periodic orbit on a branch."""

    x0: np.ndarray
    T: float
    R: float
    multipliers: np.ndarray
    amplitude: np.ndarray      # half peak-to-peak of each state
    tangent_R: float = 0.0

    @property
    def stable(self) -> bool:
        """All multipliers but the trivial one (nearest 1) inside the unit circle."""
        mu = np.asarray(self.multipliers)
        k = int(np.argmin(np.abs(mu - 1.0)))
        return bool(np.all(np.abs(np.delete(mu, k)) < 1.0))

    @property
    def max_multiplier(self) -> float:
        mu = np.asarray(self.multipliers)
        k = int(np.argmin(np.abs(mu - 1.0)))
        rest = np.delete(mu, k)
        return float(np.max(np.abs(rest))) if rest.size else 0.0


@dataclass
class Branch:
    """A branch of periodic orbits and its folds."""

    points: list[OrbitPoint] = field(default_factory=list)
    folds: list[int] = field(default_factory=list)
    stop_reason: str = ""


class ShootingProblem:
    """Periodic orbits of ``x' = f(x; p)`` with R free.

    Parameters
    ----------
    rhs, jac, dfdR : callables ``(x, p) -> array``
    p : array
        Parameters (R is replaced).
    rtol, atol : float
        Integration tolerances of the shooting.
    """

    def __init__(self, rhs: Callable, jac: Callable, dfdR: Callable, p: np.ndarray, rtol: float = 1e-11,
                 atol: float = 1e-13, bound: float = 1e6, variational: Callable | None = None):
        self.f, self.J, self.fR = rhs, jac, dfdR
        self.variational = variational
        self.p = np.array(p, dtype=float)
        self.rtol, self.atol = rtol, atol
        self.bound = bound  # a trial orbit leaving |x - x0| < bound fails at once, never hangs

    @classmethod
    def from_linear_model(cls, lm: LinearModel, p: np.ndarray, **kw) -> "ShootingProblem":
        """The shooting problem of a model, with its variational equations compiled."""
        return cls(lm.rhs, lm.jacobian, lambda x, q: np.asarray(lm._fR(x, q), dtype=float), p,
                   variational=lm.model.variational, **kw)

    def _p(self, R: float) -> np.ndarray:
        q = self.p.copy()
        q[_IR] = R
        return q

    def flow(self, x0: np.ndarray, T: float, R: float, dense: bool = False):
        """x(T), monodromy Phi(T) and sensitivity dx(T)/dR (and the solution if dense)."""
        n = x0.size
        q = self._p(R)

        if self.variational is not None:
            var = self.variational

            def rhs(t, y):
                out = np.empty_like(y)
                var(y, q, out)
                return out
        else:
            def rhs(t, y):
                x = y[:n]
                Phi = y[n:n + n * n].reshape(n, n)
                s = y[n + n * n:]
                J = self.J(x, q)
                return np.concatenate([self.f(x, q), (J @ Phi).ravel(), J @ s + self.fR(x, q)])

        y0 = np.concatenate([x0, np.eye(n).ravel(), np.zeros(n)])

        def escape(t, y):
            return self.bound - np.max(np.abs(y[:n] - x0))

        escape.terminal = True
        with np.errstate(over="ignore", invalid="ignore"):
            sol = solve_ivp(rhs, (0.0, T), y0, method="DOP853", rtol=self.rtol, atol=self.atol,
                            dense_output=dense, events=escape)
        if sol.status != 0:
            raise RuntimeError(f"shooting integration failed: {sol.message}")
        y = sol.y[:, -1]
        return y[:n], y[n:n + n * n].reshape(n, n), y[n + n * n:], (sol if dense else None)

    def residual(self, u: np.ndarray, ref: tuple[np.ndarray, np.ndarray]):
        """F(u) and dF/du for u = (x0, T, R); ``ref`` = (x_ref, f(x_ref)) of the phase condition."""
        n = u.size - 2
        x0, T, R = u[:n], u[n], u[n + 1]
        xT, Phi, s, _ = self.flow(x0, T, R)
        x_ref, f_ref = ref
        F = np.concatenate([xT - x0, [f_ref @ (x0 - x_ref)]])
        D = np.zeros((n + 1, n + 2))
        D[:n, :n] = Phi - np.eye(n)
        D[:n, n] = self.f(xT, self._p(R))
        D[:n, n + 1] = s
        D[n, :n] = f_ref
        return F, D, Phi

    def orbit_point(self, u: np.ndarray, Phi: np.ndarray) -> OrbitPoint:
        n = u.size - 2
        _, _, _, sol = self.flow(u[:n], u[n], u[n + 1], dense=True)
        tt = np.linspace(0.0, u[n], 801)
        X = sol.sol(tt)[:n]
        amp = np.array([0.5 * (_extremum(row, np.argmax) - _extremum(row, np.argmin)) for row in X])
        return OrbitPoint(x0=u[:n].copy(), T=float(u[n]), R=float(u[n + 1]),
                          multipliers=np.linalg.eigvals(Phi), amplitude=amp)


def _extremum(y: np.ndarray, pick) -> float:
    """Extremum of a periodic sample, refined by the vertex of a parabola through three points."""
    y = y[:-1]  # the last sample repeats the first
    k = int(pick(y))
    a, b, c = y[k - 1], y[k], y[(k + 1) % y.size]
    den = a - 2 * b + c
    return float(b - (a - c) ** 2 / (8 * den)) if den != 0 else float(b)


def _newton_step(A: np.ndarray, b: np.ndarray, sc: np.ndarray) -> np.ndarray:
    """Newton step in scaled variables by truncated SVD: directions the residual barely
    sees (a slow mode with multiplier near 1) get no noise-driven step."""
    return sc * np.linalg.lstsq(A * sc, b, rcond=1e-10)[0]


def _tangent(D: np.ndarray, previous: np.ndarray | None) -> np.ndarray:
    t = np.linalg.svd(D)[2][-1]
    if previous is not None and t @ previous < 0:
        t = -t
    return t / np.linalg.norm(t)


def continue_orbits(problem: ShootingProblem, x0: np.ndarray, T0: float, R0: float, *, ds: float,
                    max_steps: int, R_range: tuple[float, float], amplitude_max: float,
                    scale: np.ndarray | None = None, newton_tol: float = 1e-9, direction: float = 1.0,
                    x_center: np.ndarray | None = None) -> Branch:
    """Follow a branch of periodic orbits from a guess (x0, T0, R0).

    Parameters
    ----------
    problem : ShootingProblem
    x0, T0, R0 :
        Initial guess (e.g. the normal-form cycle near the Hopf point).
    ds : float
        Initial arclength step, in the scaled variables.
    max_steps : int
    R_range : (float, float)
        The branch stops on leaving it.
    amplitude_max : float
        The branch stops when |x0 - x_ref| of a cycle grows past it.
    scale : array, optional
        Scale of (x0, T, R) in the arclength metric (default: 1 for x, T0 for T, R0 for R).
    direction : float
        Initial sign of dR along the branch.
    x_center : array, optional
        The equilibrium the seed cycle surrounds: the first point then keeps the seed's
        amplitude along ``x0 - x_center`` and solves for R.
    """
    n = x0.size
    sc = np.concatenate([np.ones(n) if scale is None else scale, [T0, max(abs(R0), 1e-12)]])
    branch = Branch()
    u = np.concatenate([x0, [T0, R0]]).astype(float)
    ref = (u[:n].copy(), problem.f(u[:n], problem._p(R0)))

    xs = sc[:n]

    def done(du: np.ndarray, F: np.ndarray) -> bool:
        # A slow mode (multiplier near 1) makes dF nearly singular: the step then stalls at
        # the integration-error floor while the residual is already negligible.
        return bool(np.max(np.abs(du / sc)) < newton_tol or np.max(np.abs(F[:n] / xs)) < 1e-8)

    # First point: Newton with the amplitude along the seed direction pinned and R free.
    # Near a Hopf point R - R0 grows like the amplitude squared: R is well determined by
    # the amplitude, while the amplitude is ill determined by R.
    d = x0 - (x_center if x_center is not None else x0)
    pin = np.concatenate([d / np.linalg.norm(d), [0.0, 0.0]]) if np.linalg.norm(d) > 0 else np.eye(n + 2)[n + 1]
    u_seed = u.copy()
    for _ in range(30):
        try:
            F, D, Phi = problem.residual(u, ref)
        except RuntimeError:
            branch.stop_reason = "the initial cycle did not converge (trial orbit escaped)"
            return branch
        A = np.vstack([D, pin])
        du = _newton_step(A, -np.concatenate([F, [pin @ (u - u_seed)]]), sc)
        u = u + du
        if done(du, F):
            break
    else:
        branch.stop_reason = "the initial cycle did not converge"
        return branch
    F, D, Phi = problem.residual(u, ref)
    t = _tangent(D * sc, None)
    if np.sign(t[-1]) != np.sign(direction) and t[-1] != 0:
        t = -t
    pt = problem.orbit_point(u, Phi)
    pt.tangent_R = float(t[-1])
    branch.points.append(pt)

    step = ds
    visited = [u.copy()]
    while len(branch.points) < max_steps:
        ref = (u[:n].copy(), problem.f(u[:n], problem._p(u[-1])))
        v = u + step * t * sc
        converged = False
        for it in range(12):
            try:
                F, D, Phi = problem.residual(v, ref)
            except RuntimeError:
                break
            G = np.concatenate([F, [t @ ((v - u) / sc) - step]])
            A = np.vstack([D, t / sc])
            dv = _newton_step(A, -G, sc)
            v = v + dv
            if done(dv, F):
                converged = True
                break
        if not converged or v[n] <= 0:
            step /= 2
            if step < ds * 1e-3:
                branch.stop_reason = "step size underflow"
                break
            continue
        F, D, Phi = problem.residual(v, ref)
        t_new = _tangent(D * sc, t)
        # A slow mode with a multiplier near 1 leaves dF with a two-dimensional near-null
        # space, where the tangent is ambiguous: stop rather than walk back over the branch.
        if len(visited) > 2 and min(np.max(np.abs((v - w) / sc)) for w in visited[:-2]) < 0.5 * step:
            branch.stop_reason = "the branch retraced itself (ambiguous tangent near a second unit multiplier)"
            break
        visited.append(v.copy())
        u, t = v, t_new
        pt = problem.orbit_point(u, Phi)
        pt.tangent_R = float(t[-1])
        if np.sign(pt.tangent_R) != np.sign(branch.points[-1].tangent_R):
            branch.folds.append(len(branch.points) - 1)  # the turning point precedes the sign change
        branch.points.append(pt)
        if not (R_range[0] <= u[-1] <= R_range[1]):
            branch.stop_reason = "left the R range"
            break
        if np.max(pt.amplitude) > amplitude_max:
            branch.stop_reason = "amplitude bound reached"
            break
        if it <= 3:
            step = min(step * 1.3, 5 * ds)
    else:
        branch.stop_reason = "maximum number of steps"
    return branch


def branch_from_hopf(lm: LinearModel, forms, p: np.ndarray, R0: float, omega0: float, x_eq: np.ndarray, *,
                     R_range: tuple[float, float], max_steps: int, amplitude_max: float,
                     seed_amplitude: float = 1.0) -> tuple[Branch, dict]:
    """Continue the cycles born at a Hopf point, starting from the normal-form prediction.

    With x = z q + c.c. (|q| = 1) and d Re λ/dR = δ, the first Lyapunov coefficient gives
    the cycle of |z| at R = R0 + η, η = -Re(c1) |z|^2 / δ. The seed is that cycle with
    amplitude 2|z| = ``seed_amplitude``; the first point keeps the amplitude and solves
    for R.
    """
    from .lyapunov import critical_vectors, first_lyapunov

    q0 = np.array(p, dtype=float)
    q0[_IR] = R0
    A, H2, H3 = forms.at(x_eq, q0)
    qv, _ = critical_vectors(A, omega0)
    c1 = first_lyapunov(A, H2, H3, omega0)
    dlam = lm.eigenvalue_derivative(x_eq, q0, 1j * omega0)
    z = seed_amplitude / 2
    eta = -c1.real * z**2 / dlam.real if dlam.real != 0 else 0.0
    x0 = x_eq + 2 * z * qv.real  # x = z q + c.c. at phase 0
    T0 = 2 * np.pi / (omega0 + dlam.imag * eta)
    problem = ShootingProblem.from_linear_model(lm, p, bound=10 * amplitude_max)
    branch = continue_orbits(problem, x0, T0, R0 + eta, ds=0.02, max_steps=max_steps, R_range=R_range,
                             amplitude_max=amplitude_max, scale=np.full(x0.size, 2 * z),
                             direction=np.sign(eta) or 1.0, x_center=x_eq)
    seed = {"R": R0 + eta, "T": T0, "amplitude": 2 * z, "c1": [c1.real, c1.imag],
            "dlambda_dR": [dlam.real, dlam.imag]}
    return branch, seed


__all__.append("branch_from_hopf")


def orbit_at(problem: ShootingProblem, start: OrbitPoint, R: float, newton_tol: float = 1e-10,
             max_iter: int = 30) -> OrbitPoint:
    """The periodic orbit at a given R, by Newton from a nearby branch point (R pinned)."""
    n = start.x0.size
    u = np.concatenate([start.x0, [start.T, R]])
    ref = (start.x0.copy(), problem.f(start.x0, problem._p(start.R)))
    sc = np.concatenate([np.maximum(start.amplitude, 1e-12), [start.T, abs(R)]])
    for _ in range(max_iter):
        F, D, Phi = problem.residual(u, ref)
        du = _newton_step(np.vstack([D, np.eye(n + 2)[n + 1]]), -np.concatenate([F, [0.0]]), sc)
        u = u + du
        if np.max(np.abs(du / sc)) < newton_tol or np.max(np.abs(F[:n] / sc[:n])) < 1e-10:
            break
    else:
        raise RuntimeError(f"no periodic orbit converged at R = {R:g}")
    F, D, Phi = problem.residual(u, ref)
    return problem.orbit_point(u, Phi)


__all__.append("orbit_at")
