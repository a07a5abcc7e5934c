"""The cycles born at a Hopf point: the seed the first Lyapunov coefficient predicts, and the
branch continued from it (:func:`cutterdyn.bifurcation.cycles.continue_cycles`).

Near a Hopf point at R0 with d Re λ/dR = δ, the cycle of complex amplitude z satisfies
R = R0 + η, η = -Re(c1) |z|^2 / δ (c1 by :func:`cutterdyn.nonlinear.lyapunov.first_lyapunov`);
the period is 2π / (ω0 + η d Im λ/dR).
"""

from __future__ import annotations

import numpy as np

from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import critical_vectors, first_lyapunov
from ..parameters import with_continued
from .collocation import CollocationProblem, constant_orbit
from .continuation import null_tangent
from .cycles import SHRANK_AT_START, CycleBranch, CycleSettings, continue_cycles
from .orbit_continuation import OrbitContinuation
from .orbit_state import OrbitState
from .points import SpecialPoint
from .shooting import OrbitPoint, ShootingProblem, _newton_step

__all__ = ["branch_from_hopf", "cycles_from_hopf", "hopf_eigenvector", "first_cycle", "start_direction"]


def _drop_start_artefacts(br: CycleBranch, i_measured: int) -> None:
    """Drop special points on cycles too small to tell from the equilibrium (below 1 % of
    the branch's largest amplitude), on a branch whose seed had to shrink to converge: there
    the shooting is nearly singular and a test function can change sign without a bifurcation."""
    peak = max((float(p.amplitude[i_measured]) for p in br.points), default=0.0)
    br.special = [sp for sp in br.special if sp.type == "END" or sp.amplitude >= 0.01 * peak]


def branch_from_hopf(lm: LinearModel, forms, p: np.ndarray, R0: float, omega0: float, x_eq: np.ndarray, *,
                     R_range: tuple[float, float], settings: CycleSettings, branch_id: str = "PO1",
                     seed_amplitude: float = 1.0) -> tuple[CycleBranch, dict]:
    """Continue the cycles born at a Hopf point: by collocation from the critical eigenvector
    (:func:`cutterdyn.bifurcation.orbit_continuation.cycles_from_hopf`, ``settings.engine``
    "collocation", the default), or by single shooting from the normal-form prediction ("shooting").

    For shooting:
    With x = z q + c.c. (|q| = 1) and d Re λ/dR = δ, the first Lyapunov coefficient gives
    the cycle of |z| at R = R0 + η, η = -Re(c1) |z|^2 / δ. The seed is that cycle with
    amplitude 2|z| = ``seed_amplitude`` (scaled down until the first point converges
    close to it); the first point keeps the amplitude along the seed direction and
    solves for R.
    """
    if settings.engine == "collocation":
        br = cycles_from_hopf(CollocationProblem(lm, p), x_eq, R0, omega0, lam_range=R_range, settings=settings,
                              branch_id=branch_id, measured=lm.model.measured_index)
        first = br.points[0] if br.points else None
        seed = {"engine": "collocation", "ntst": settings.ntst, "ncol": settings.ncol}
        if first is not None:
            seed.update(R=first.R, T=first.T, amplitude=float(first.amplitude[lm.model.measured_index]))
        return br, seed
    problem = ShootingProblem(lm, p, rtol=settings.rtol, atol=settings.atol, bound=10 * settings.amplitude_max)
    first, seed, _ = first_cycle(lm, forms, problem, R0, omega0, x_eq, seed_amplitude)
    iw = lm.model.measured_index
    z = seed["amplitude"] / 2
    if first is None:
        br = CycleBranch(id=branch_id, end="incomplete: the first cycle did not converge", complete=False)
        br.special.append(SpecialPoint("END", branch_id, R0, note=br.end))
        return br, seed
    floor, t = start_direction(first, x_eq, R0)
    br = continue_cycles(problem, first, t, R_range=R_range, settings=settings, hopf_period=2 * np.pi / omega0,
                         branch_id=branch_id, amplitude_floor=floor, i_measured=iw, must_grow=True)
    if br.end == SHRANK_AT_START:
        # The offset test misjudged the way up the branch (it did on the derived controlled
        # model, eig_T35, Kn = 0.5, at R0 = 0.025918: 400 steps crawling on vanishing cycles).
        br = continue_cycles(problem, first, -t, R_range=R_range, settings=settings, hopf_period=2 * np.pi / omega0,
                             branch_id=branch_id, amplitude_floor=floor, i_measured=iw, must_grow=True)
    if z < seed_amplitude / 2:
        _drop_start_artefacts(br, iw)  # the seed had to shrink: the start is nearly singular
    return br, seed


def start_direction(first: OrbitPoint, x_eq: np.ndarray, R0: float) -> tuple[np.ndarray, np.ndarray]:
    """The amplitude floor of a branch's steps and its first tangent, heading away from the Hopf
    point (the amplitude grows along the branch's start)."""
    n = first.x0.size
    # A state that does not swing on the first cycle but is offset from the equilibrium (a mean
    # pushed by the square of the others) is floored by that offset.
    floor = 1e-3 * np.maximum(np.maximum(first.amplitude, np.abs(first.center - x_eq)), 1e-12)
    sc = np.concatenate([np.maximum(first.amplitude, floor), [first.T, R0]])
    t = first.tangent
    d = np.concatenate([(first.x0 - x_eq) / sc[:n], [0.0, 0.0]])
    return floor, (-t if t @ d < 0 else t)


def first_cycle(lm: LinearModel, forms, problem: ShootingProblem, R0: float, omega0: float, x_eq: np.ndarray,
                seed_amplitude: float = 1.0) -> tuple[OrbitPoint | None, dict, np.ndarray]:
    """The first cycle of the branch born at a Hopf point: the normal form's seed of amplitude
    2|z| = ``seed_amplitude``, scaled down by 4 (up to 5 times) until Newton, with that
    amplitude pinned, converges close to it. Returns the cycle (None if none converged), the
    seed's numbers and the critical eigenvector q."""
    q0 = with_continued(problem.p, R0)
    A, H2, H3 = forms.at(x_eq, q0)
    qv, _ = critical_vectors(A, omega0)
    c1 = first_lyapunov(A, H2, H3, omega0)
    dlam = lm.eigenvalue_derivative(x_eq, q0, 1j * omega0)
    n = lm.n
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
    return first, seed, qv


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


def hopf_eigenvector(A: np.ndarray, omega0: float) -> np.ndarray:
    """The eigenvector of ``A`` for the eigenvalue nearest i ω0, its largest component 1."""
    w, V = np.linalg.eig(A)
    q = V[:, int(np.argmin(np.abs(w - 1j * omega0)))]
    return q / q[int(np.argmax(np.abs(q)))]


def cycles_from_hopf(problem: CollocationProblem, x_eq: np.ndarray, lam0: float, omega0: float, *,
                     lam_range: tuple[float, float], settings, branch_id: str = "PO1", measured: int = 0,
                     amplitude: float | None = None):
    """The branch of cycles born at the Hopf point (x_eq, λ0) with frequency ω0, by collocation.

    The first cycle has ``amplitude`` (default a thousandth of the equilibrium's largest state, or
    1e-3 at the origin or where that one does not converge) along the critical eigenvector; the branch is followed from there to its end
    (:class:`OrbitContinuation`). Returns a :class:`cutterdyn.bifurcation.cycles.CycleBranch`."""
    x_eq = np.asarray(x_eq, dtype=float)
    q = hopf_eigenvector(problem.lm.jacobian(x_eq, problem.params(lam0)), omega0)
    T0 = 2 * np.pi / omega0
    hopf = OrbitState(constant_orbit(x_eq, T0, lam0, settings.ntst, settings.ncol), np.zeros(0),
                      np.zeros(0, dtype=complex), 1.0 + 0j, 0)
    cont = OrbitContinuation(problem, hopf, lam_range=lam_range, settings=settings, ref_period=T0,
                             branch_id=branch_id, measured=measured, start_center=x_eq)
    size = float(np.max(np.abs(x_eq)))
    a0 = amplitude if amplitude is not None else 1e-3 * (size if size > 1e-12 else 1.0)  # (the origin in rounding)
    # An equilibrium near the origin by more than rounding (located on a branch drifting through
    # it, at 1e-10) gives a first cycle too small to converge: then the origin's, 1e-3.
    if not _leave_hopf(cont, q, a0) and not (amplitude is None and a0 < 1e-3 and _leave_hopf(cont, q, 1e-3)):
        br = CycleBranch(id=branch_id, end="incomplete: the first cycle did not converge", complete=False)
        br.special.append(SpecialPoint("END", branch_id, lam0, note=br.end))
        return br
    return cont.run()


def _leave_hopf(cont: OrbitContinuation, q: np.ndarray, amplitude: float) -> bool:
    """From the Hopf point that is the continuation's current (constant) orbit, the first cycle: the
    critical eigenvector ``q`` (largest component 1) times ``amplitude`` added over one period,
    Newton with that projection held and λ free (near a Hopf point λ is well determined by the
    amplitude, not the amplitude by λ), scaled down by 4 (up to 5 times) until it converges close to
    it. The branch then starts there, its tangent toward growing amplitude. False where none
    converged."""
    hopf = cont.cur
    orb = hopf.orbit
    nodes = (orb.tau[:-1, None] + orb.h[:, None] * (np.arange(orb.m) / orb.m)[None, :]).ravel()
    phi = np.real(q[None, :] * np.exp(2j * np.pi * nodes)[:, None])
    t = np.concatenate([phi.ravel(), [0.0, 0.0]])
    # The phase against the eigenvector's rotation: the Hopf point's constant orbit has no derivative.
    ref = cont.pr.phase_reference(orb, phi)
    for _ in range(6):
        cont.S = np.maximum(amplitude * np.abs(q), 1e-3 * amplitude)
        pin = np.concatenate([cont.pr.weighted(orb, phi, 1.0 / cont.S ** 2).ravel(), [0.0, 0.0]])
        pin /= float(pin @ t)
        first = cont.correct(OrbitState(orb, t, hopf.multipliers, hopf.trivial, 0), amplitude, pin=pin, ref=ref)
        if first is not None:
            first.point = cont.point_of(first)
            size = float(first.point.amplitude @ np.abs(q)) / float(np.abs(q) @ np.abs(q))
            if abs(size - amplitude) < 0.5 * amplitude:
                cont.restart(first)
                return True
        amplitude /= 4
    return False
