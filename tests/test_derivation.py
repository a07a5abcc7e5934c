"""The derivation against independent truths: energy conservation, the transform's
orthogonality, and Lagrange–Maxwell on a system with a known equation of motion."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from cutterdyn.model.derivation.lagrange_maxwell import apply_lagrange_maxwell
from cutterdyn.model.derivation.park import park_matrix
from cutterdyn.model.derivation.pmsm import abc_state_equations, charge_to_current
from cutterdyn.model.symbols import PARAMETER_NAMES, abc_functions, param, state, t

# Nonzero inputs and every friction term active; moderate stiffness keeps the
# integration short while the shaft mode still oscillates many times.
PARAMS = dict(R=0.09, L=2.3e-3, H=6.2e-5, K=4.0e4, J1=100.0, J2=80.0, psi_f=3.8, C=50.0,
              kappa=-30.0, gamma=-20.0, chi=-3.0, T_L=-200.0, u_d=5.0, u_q=40.0, Kc=0.0, Kn=0.0)


def _energy_check(states, rhs, stored, power_in, power_diss, x0, t_end, extra_args=()):
    """Integrate x' = f and W' = P_in - P_diss; return (ΔE, ∫P, scale)."""
    args = [states, *extra_args]
    f = sp.lambdify(args, list(rhs) + [power_in - power_diss, sp.Abs(power_in) + sp.Abs(power_diss)],
                    cse=True)
    e = sp.lambdify([states], stored)

    def ode(tt, y):
        return np.array(f(y[:-2], *([tt] if extra_args else [])), dtype=float)

    y0 = np.concatenate([x0, [0.0, 0.0]])
    sol = solve_ivp(ode, (0.0, t_end), y0, method="DOP853", rtol=1e-12, atol=1e-12)
    assert sol.success
    xT = sol.y[:-2, -1]
    return e(xT) - e(x0), sol.y[-2, -1], sol.y[-1, -1]


@pytest.mark.slow
def test_abc_model_conserves_energy(derivation):
    """d/dt(stored energy) = input power - dissipated power along a three-phase trajectory."""
    abc = derivation.abc
    states, rhs = abc_state_equations(abc)
    i_a, i_b, i_c, th1, th2, w1, w2 = states
    f = abc_functions()
    # Balanced phase voltages at 50 rad/s electrical.
    U, we = 60.0, 50.0
    volts = [U * sp.cos(we * t + s) for s in (0, -2 * sp.pi / 3, 2 * sp.pi / 3)]
    subs = {param(n): v for n, v in PARAMS.items()}
    subs.update({f["u_a"]: volts[0], f["u_b"]: volts[1], f["u_c"]: volts[2]})
    rhs = rhs.subs(subs)
    en = abc.energies
    to_state = {f["theta1"].diff(t): w1, f["theta2"].diff(t): w2, f["theta1"]: th1, f["theta2"]: th2}
    i_rules = {f[n].diff(t): s for n, s in zip(("e_a", "e_b", "e_c"), (i_a, i_b, i_c))}
    stored = en.stored_energy.subs(i_rules).subs(to_state).subs(subs)
    p_in = (sum(v * i for v, i in zip(volts, (i_a, i_b, i_c)))
            + en.forces[4].subs(to_state).subs(subs) * w2)
    p_diss = (2 * en.dissipation).subs(i_rules).subs(to_state).subs(subs)
    x0 = np.array([10.0, -4.0, -6.0, 0.3, 0.1, 2.0, 1.5])
    dE, work, scale = _energy_check(states, rhs, stored, p_in, p_diss, x0, 0.3, extra_args=(t,))
    assert abs(dE) > 1e-3 * scale  # the check is not trivially 0 = 0
    assert_allclose(dE, work, rtol=0, atol=1e-8 * scale)


def _dq_energy_terms(model):
    I_d, I_q, alpha, w1, w2 = (state(n) for n in ("I_d", "I_q", "alpha", "omega1", "omega2"))
    p = {n: param(n) for n in PARAMETER_NAMES}
    stored = ((p["L"] - p["H"]) * (I_d**2 + I_q**2) / 2 + p["J1"] * w1**2 / 2 + p["J2"] * w2**2 / 2
              + p["K"] * alpha**2 / 2)
    friction = p["T_L"] + p["kappa"] + p["gamma"] * w2 + p["chi"] * w2**2
    p_in = p["u_d"] * I_d + p["u_q"] * I_q + friction * w2
    p_diss = p["R"] * (I_d**2 + I_q**2) + p["C"] * (w1 - w2) ** 2
    return stored, p_in, p_diss


def _dq_balance(model):
    subs = {param(n): v for n, v in PARAMS.items()}
    stored, p_in, p_diss = (e.subs(subs) for e in _dq_energy_terms(model))
    x0 = np.array([3.0, -5.0, 0.02, 2.0, 1.0])
    return _energy_check(model.states, model.rhs.subs(subs), stored, p_in, p_diss, x0, 0.5)


def test_dq_model_conserves_energy(derivation):
    dE, work, scale = _dq_balance(derivation.models[("derived", "original")])
    assert abs(dE) > 1e-3 * scale
    assert_allclose(dE, work, rtol=0, atol=1e-8 * scale)


def test_dq_energy_rate_is_an_identity(derivation):
    """Pointwise: grad(E) . f = P_in - P_diss holds symbolically for the derived model."""
    model = derivation.models[("derived", "original")]
    stored, p_in, p_diss = _dq_energy_terms(model)
    rate = sum(stored.diff(x) * fx for x, fx in zip(model.states, model.rhs))
    assert sp.simplify(rate - (p_in - p_diss)) == 0


def test_printed_model_violates_energy_balance(derivation):
    """The printed torque sign creates energy: the same check fails by far."""
    dE, work, scale = _dq_balance(derivation.models[("printed", "original")])
    assert abs(dE - work) > 1e-3 * scale


def test_park_transform_is_orthogonal():
    th = sp.Symbol("theta", real=True)
    C = park_matrix(th)
    assert sp.simplify(C * C.T - sp.eye(3)) == sp.zeros(3, 3)


def test_park_maps_balanced_set_to_constants():
    th, phi, X = sp.symbols("theta phi X", real=True)
    balanced = sp.Matrix([X * sp.cos(th + phi + s) for s in (0, -2 * sp.pi / 3, 2 * sp.pi / 3)])
    dq0 = (park_matrix(th) * balanced).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    expected = sp.Matrix([sp.sqrt(sp.Rational(3, 2)) * X * sp.cos(phi),
                          sp.sqrt(sp.Rational(3, 2)) * X * sp.sin(phi), 0])
    assert sp.simplify(dq0 - expected) == sp.zeros(3, 1)
    # Numerically too, at several rotor angles.
    f = sp.lambdify([th], (park_matrix(th) * balanced).subs({X: 2.0, phi: 0.4}))
    vals = np.array([np.array(f(a), dtype=float).ravel() for a in np.linspace(0, 7, 9)])
    assert_allclose(vals, np.tile(vals[0], (9, 1)), atol=1e-12)


def test_lagrange_maxwell_on_a_driven_damped_oscillator():
    """m q'' + c q' + k q = F follows from L = m q'^2/2 - k q^2/2, F = c q'^2/2."""
    m, c, k, F = sp.symbols("m c k F", positive=True)
    q = sp.Function("q")(t)
    lag = m * q.diff(t) ** 2 / 2 - k * q**2 / 2
    diss = c * q.diff(t) ** 2 / 2
    (eq,) = apply_lagrange_maxwell(lag, diss, [q], [F], t)
    assert sp.expand(eq.residual - (m * q.diff(t, 2) + c * q.diff(t) + k * q - F)) == 0


def test_lagrange_maxwell_rejects_mismatched_forces():
    q = sp.Function("q")(t)
    with pytest.raises(ValueError, match="1 coordinates but 2"):
        apply_lagrange_maxwell(q.diff(t) ** 2, 0 * q, [q], [0, 0], t)


def test_dq_torque_is_motoring_with_positive_iq(derivation):
    """Derived: positive I_q accelerates the rotor (torque +sqrt(6)/2 psi_f I_q)."""
    rhs = derivation.models[("derived", "original")].rhs
    assert sp.simplify(rhs[3].diff(state("I_q")) - sp.sqrt(6) * param("psi_f") / (2 * param("J1"))) == 0


def test_charge_rates_become_currents():
    f = abc_functions()
    expr = f["e_a"].diff(t, 2) + 3 * f["e_b"].diff(t)
    out = charge_to_current(expr)
    assert not out.has(f["e_a"]) and not out.has(f["e_b"])
