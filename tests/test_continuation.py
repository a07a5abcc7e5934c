"""Limit-cycle continuation against analytic cycles, a known fold, and simulation."""

import numpy as np
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from cutterdyn.batch import compile_variational
from cutterdyn.continuation import ShootingProblem, branch_from_hopf, continue_orbits, orbit_at
from cutterdyn.linear import LinearModel, find_crossings, parameter_vector
from cutterdyn.lyapunov import MultilinearForms
from cutterdyn.model import StateModel
from cutterdyn.symbols import param, state

BASE = dict(R=0.1, L=1.0, H=0.0, K=1.0, J1=1.0, J2=1.0, psi_f=1.0, C=0.0, kappa=0.0, gamma=0.0, chi=0.0,
            T_L=0.0, u_d=0.0, u_q=0.0, Kc=0.0, Kn=0.0)


def oscillator(mu, cubic, quintic, w=2.0):
    """r' = mu r + cubic r^3 + quintic r^5, theta' = w in (omega1, omega2); two stable states."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = mu + cubic * r2 + quintic * r2**2
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - w * y, w * x + g * y])
    return LinearModel(StateModel("derived", "controlled", rhs))


def test_supercritical_cycles_period_amplitude_and_multipliers():
    lm = oscillator(param("R") - 0.07, -1, 0)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(BASE), 0.07, 2.0, np.zeros(4),
                          R_range=(0.0, 0.4), max_steps=25, amplitude_max=10.0, seed_amplitude=0.05)[0]
    assert len(br.points) > 10 and not br.folds
    for pt in br.points:
        mu = pt.R - 0.07
        assert_allclose(pt.amplitude[2], np.sqrt(mu), rtol=1e-6)
        assert_allclose(pt.T, np.pi, rtol=1e-6)
        assert pt.stable
        assert_allclose(sorted(np.abs(pt.multipliers)), sorted([np.exp(-2 * np.pi), np.exp(-np.pi),
                                                                 np.exp(-2 * mu * np.pi), 1.0]), rtol=1e-6)


def test_fold_of_cycles_is_passed_and_found():
    """mu = 10 (R - 0.1): subcritical at R = 0.1, fold at mu = -1/4 (R = 0.075), r^2 = 1/2."""
    lm = oscillator(10 * (param("R") - 0.1), 1, -1)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(BASE), 0.1, 2.0, np.zeros(4),
                          R_range=(0.0, 0.2), max_steps=80, amplitude_max=10.0, seed_amplitude=0.1)[0]
    assert len(br.folds) == 1
    k = br.folds[0]
    Rs = np.array([p.R for p in br.points])
    assert_allclose(Rs.min(), 0.075, atol=2e-4)
    assert abs(br.points[k].R - 0.075) < 2e-3
    # Unstable before the fold (small cycles), stable after it (large ones).
    assert not br.points[1].stable and br.points[-1].stable
    for pt in br.points:  # every point lies on the analytic branch
        mu = 10 * (pt.R - 0.1)
        r2 = pt.amplitude[2] ** 2
        assert_allclose(mu + r2 - r2**2, 0.0, atol=1e-7)


def test_stable_branch_matches_direct_simulation(derivation):
    """The printed controlled model at a supercritical Hopf point (Kn = 0.5): the
    continued orbit at R = 0.05 has the amplitude a long simulation settles to, within 1 %."""
    m = derivation.models[("printed", "controlled")]
    lm = LinearModel(m)
    P = dict(BASE, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             gamma=-266.288, chi=10.0, Kc=1.5, Kn=0.5)
    (h,) = [c for c in find_crossings(lm, parameter_vector(P), (0.03, 0.1), 200)[0] if c.kind == "hopf"]
    p = parameter_vector(P, R=h.R0)
    br, _ = branch_from_hopf(lm, MultilinearForms(m), p, h.R0, h.omega0, np.zeros(4), R_range=(0.04, 0.1),
                             max_steps=40, amplitude_max=2000.0)
    assert br.points and all(pt.stable for pt in br.points)
    start = min(br.points, key=lambda pt: abs(pt.R - 0.05))
    orbit = orbit_at(ShootingProblem.from_linear_model(lm, p), start, 0.05)
    q = parameter_vector(P, R=0.05)
    sol = solve_ivp(lambda t, x: lm.rhs(x, q), (0, 150), [0.1] * 4, method="DOP853", rtol=1e-9, atol=1e-11,
                    dense_output=True)
    w1 = sol.sol(np.linspace(120, 150, 30000))[2]
    assert_allclose(orbit.amplitude[2], 0.5 * (w1.max() - w1.min()), rtol=0.01)
    assert orbit.stable


def test_continue_orbits_stops_on_the_R_range():
    lm = oscillator(param("R") - 0.07, -1, 0)
    pr = ShootingProblem.from_linear_model(lm, parameter_vector(BASE))
    br = continue_orbits(pr, np.array([0, 0, 0.3, 0]), np.pi, 0.16, ds=0.05, max_steps=200, R_range=(0.0, 0.2),
                         amplitude_max=10.0)
    assert br.stop_reason == "left the R range" and br.points[-1].R > 0.2


def test_compiled_variational_equations_match_the_python_ones(derivation):
    # The compiled [f, J Phi, J s + df/dR] against the same built from the lambdified model.
    m = derivation.models[("printed", "original")]
    lm = LinearModel(m)
    var = compile_variational(m)
    rng = np.random.default_rng(3)
    n = lm.n
    for _ in range(4):
        x, p = rng.normal(size=n), rng.uniform(0.5, 2.0, size=len(m.parameters))
        Phi, s = rng.normal(size=(n, n)), rng.normal(size=n)
        y = np.concatenate([x, Phi.ravel(), s])
        out = np.empty_like(y)
        var(y, p, out)
        J = lm.jacobian(x, p)
        expected = np.concatenate([lm.rhs(x, p), (J @ Phi).ravel(), J @ s + np.asarray(lm._fR(x, p), float)])
        assert_allclose(out, expected, rtol=1e-12, atol=1e-12)
