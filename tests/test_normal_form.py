"""Multiple scales + harmonic balance against Kuznetsov's c1 and direct simulation."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.crossings import find_crossings
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms, first_lyapunov
from cutterdyn.nonlinear.normal_form import derive_normal_form, transformation_matrix
from cutterdyn.model.symbols import param

P = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
         kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.5)


@pytest.fixture(scope="module")
def setup(derivation):
    m = derivation.models[("printed", "controlled")]
    lm = LinearModel(m)
    (h,) = [c for c in find_crossings(lm, parameter_vector(P), (0.03, 0.1), 200)[0] if c.kind == "hopf"]
    p = dict(P, R=h.value)
    x0 = np.zeros(4)
    dA = lm.jacobian_derivative(x0, parameter_vector(p))
    nf = derive_normal_form(m, x0, p, dA, h.omega0)
    return m, lm, h, p, nf


def test_cubic_coefficients_equal_kuznetsov_c1_in_the_same_normalization(setup):
    m, lm, h, p, nf = setup
    q = nf.T[:, 0] + 1j * nf.T[:, 1]
    Tinv = np.linalg.inv(nf.T)
    pvec = np.conj((Tinv[0] - 1j * Tinv[1]) / 2)  # <p, q> = 1 with x = z q + c.c., z = (y1 - i y2)/2
    assert_allclose(np.vdot(pvec, q), 1.0, rtol=1e-12)
    for kn, chi in ((0.5, 10.0), (2.0, 300.0), (0.0, 50.0)):
        A_, H2_, H3_ = MultilinearForms(m).at(np.zeros(4), parameter_vector(p, Kn=kn, chi=chi))
        c1 = first_lyapunov(A_, H2_, H3_, h.omega0, q, pvec)
        at = {param("Kn"): kn, param("chi"): chi}
        # ṙ = a r^3, θ̇ = ω0 + b r^2 with r = |y1 - i y2| = 2|z|: a = Re(c1)/4, b = Im(c1)/4.
        assert_allclose(float(nf.a.subs(at)), c1.real / 4, rtol=1e-8)
        assert_allclose(float(nf.b.subs(at)), c1.imag / 4, rtol=1e-8)


def test_linear_terms_are_the_transversality_numbers(setup):
    _, _, h, _, nf = setup
    assert_allclose([nf.delta_r, nf.delta_theta], [h.dRe, h.dIm], rtol=1e-10)
    assert_allclose(nf.omega0, h.omega0)


def test_coefficients_are_polynomials_in_Kn_and_chi(setup):
    nf = setup[4]
    for expr in (nf.a, nf.b):
        poly = sp.Poly(expr, param("Kn"), param("chi"))
        assert {mono for mono, _ in poly.terms()} <= {(1, 0), (0, 2), (0, 0)}


def test_transformation_matrix_block_form(setup):
    m, lm, h, p, nf = setup
    A = lm.jacobian(np.zeros(4), parameter_vector(p))
    T, eig = transformation_matrix(A, h.omega0)
    J = np.linalg.inv(T) @ A @ T
    assert_allclose(J[:2, :2], [[0, h.omega0], [-h.omega0, 0]], atol=1e-9 * np.abs(A).max())
    assert_allclose(np.linalg.norm(T, axis=0)[2:], 1.0)


def _simulated_amplitude(lm, p, R, x_start, t_end):
    q = parameter_vector(p, R=R)
    sol = solve_ivp(lambda t, x: lm.rhs(x, q), (0, t_end), x_start, method="DOP853", rtol=1e-9, atol=1e-12,
                    dense_output=True)
    tt = np.linspace(0.8 * t_end, t_end, 20000)
    w1 = sol.sol(tt)[2]
    return 0.5 * (w1.max() - w1.min())


@pytest.mark.slow
def test_amplitude_matches_simulation_with_error_shrinking_as_eta_goes_to_zero(setup):
    """Supercritical side (Kn = 0.5, R < R0*): relative error ~ O(eta)."""
    m, lm, h, p, nf = setup
    iw1 = m.state_names.index("omega1")
    errors = []
    etas = [-0.004, -0.002, -0.001]
    for eta in etas:
        r = nf.amplitude(eta, 0.5, 10.0)
        predicted = r * nf.state_amplitude(iw1)
        x_start = nf.T[:, 0] * r  # start on the predicted cycle: short transient
        rate = 2 * abs(nf.delta_r * eta)
        measured = _simulated_amplitude(lm, p, h.value + eta, x_start, 12.0 / rate)
        errors.append(abs(predicted - measured) / measured)
    assert errors[-1] < 0.02
    rate = np.polyfit(np.log(np.abs(etas)), np.log(errors), 1)[0]
    assert errors[0] > errors[1] > errors[2]
    assert rate > 0.7  # first order in eta


def test_every_step_is_an_equation_that_holds(setup):
    """Each order's step is its equation (the report typesets them), not sympy's verdict on it:
    order 1 is Y1 = (r cos psi, -r sin psi, 0, 0), and the secular conditions give the normal form."""
    from cutterdyn.nonlinear.normal_form import psi, r

    steps = dict(setup[4].steps)
    assert set(steps) >= {"order1", "order2.rhs", "order2.harmonic_balance", "order2.secular", "order3.rhs",
                          "order3.harmonic_balance", "order3.secular", "normal_form"}
    for key in ("order1", "order2.rhs", "order2.harmonic_balance", "order2.secular", "order3.rhs",
                "order3.harmonic_balance", "order3.secular", "normal_form"):
        assert isinstance(steps[key], sp.Eq), key
        assert "=" in sp.latex(steps[key]) and "False" not in sp.latex(steps[key]), key
    assert sp.Matrix(steps["order1"].rhs) == sp.Matrix([r * sp.cos(psi), -r * sp.sin(psi), 0, 0])
    assert sp.latex(steps["order2.rhs"].lhs) == r"\left(D_{0} - J\right) Y_{2}"


def _hopf_of(model, p, value_range, seed=None):
    lm = LinearModel(model)
    (h,) = [c for c in find_crossings(lm, p, value_range, 200, x_start=seed)[0] if c.kind == "hopf"]
    q = np.array(p, dtype=float)
    q[0] = h.value
    return lm, h, q


def _numeric_models():
    """Configured models of several sizes and kinds: Lorenz's C+ (3 states), Li et al.'s PMSM (3),
    the gear drive by its energies (6)."""
    from pathlib import Path

    from cutterdyn.model.configured import configured_model, configured_parameters
    from cutterdyn.pipeline.config import load_config

    root = Path(__file__).resolve().parents[1]
    out = []
    for example, model, cp, rng, seed in (("lorenz", "lorenz", "r", (20.0, 30.0), [7.0, 7.0, 20.0]),
                                          ("pmsm_li2002", "pmsm_li2002", "gamma", (10.0, 20.0), [3.0, 3.0, 3.0]),
                                          ("gear_drive", "gear_drive_energies", "R", (0.01, 0.2), None)):
        spec = load_config(root / "workflow" / "examples" / example / "config.yaml")["models"][model]
        m = configured_model(model, spec, cp)
        out.append((example, m, configured_parameters(m, spec["parameters"], {}, "t"), rng, seed))
    return out


def test_the_numeric_normal_form_is_the_symbolic_one(setup, derivation):
    """Two routes to eq (59)'s coefficients: the symbolic procedure on the expanded h(Y) of eq (34),
    and the numeric one on the multilinear forms, agree on models of several sizes."""
    from cutterdyn.nonlinear.numeric_normal_form import numeric_normal_form

    cases = [("paper printed", derivation.models[("printed", "controlled")], parameter_vector(P), (0.03, 0.1), None),
             *_numeric_models()]
    for name, m, p, rng, seed in cases:
        lm, h, q = _hopf_of(m, p, rng, None if seed is None else np.array(seed, float))
        x0 = np.array(h.equilibrium)
        dA = lm.jacobian_derivative(x0, q)
        sym = derive_normal_form(m, x0, dict(zip(m.parameter_names, map(float, q))), dA, h.omega0, keep=())
        num = numeric_normal_form(*MultilinearForms(m).at(x0, q), dA, h.omega0)
        assert_allclose([num.a, num.b], [float(sym.a), float(sym.b)], rtol=1e-8, atol=1e-12 * abs(float(sym.a)),
                        err_msg=name)
        assert_allclose([num.delta_r, num.delta_theta], [sym.delta_r, sym.delta_theta], rtol=1e-10, err_msg=name)
        assert_allclose(num.T, sym.T, err_msg=name)
