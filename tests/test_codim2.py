"""Codimension two: l2 against planar normal forms, the Hopf curve and its Bautin point."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.nonlinear.second_lyapunov import HigherForms, second_lyapunov
from cutterdyn.bifurcation.codim2 import continue_hopf_curve
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms, first_lyapunov
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state



def planar(mu, c1, c2, w=1.0, bend=False):
    """z' = (mu + i w + c1 |z|^2 + c2 |z|^4) z in (omega1, omega2) = (Re z, Im z), plus two decaying
    states; with ``bend``, in the coordinates x2 = y2 + y1^2 (tangent to the identity, so the
    Lyapunov coefficients do not change, but B, C and D are no longer zero)."""
    y1, y2 = sp.symbols("y1 y2", real=True)
    r2 = y1**2 + y2**2
    g = mu + sp.I * w + c1 * r2 + c2 * r2**2
    gz = sp.expand(g * (y1 + sp.I * y2))
    g1, g2 = sp.re(gz), sp.im(gz)
    x1, x2 = state("omega1"), state("omega2")
    if bend:
        f1, f2 = g1, g2 + 2 * y1 * g1
        back = {y1: x1, y2: x2 - x1**2}
    else:
        f1, f2 = g1, g2
        back = {y1: x1, y2: x2}
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), sp.expand(f1.subs(back)), sp.expand(f2.subs(back))])
    return StateModel("derived", "controlled", rhs)


def _l1_l2(base_parameters, model, omega=1.0):
    forms = MultilinearForms(model)
    x, p = np.zeros(4), parameter_vector(base_parameters)
    A, H2, H3 = forms.at(x, p)
    l2, G21 = second_lyapunov(forms, HigherForms(model), x, p, omega)
    return first_lyapunov(A, H2, H3, omega), l2, G21


def test_l2_of_the_planar_normal_form(base_parameters):
    """With <q, q> = 1, z = sqrt(2) w: G21/2 = 2 c1 and G32/12 = 4 c2, so l2 = 4 Re(c2)."""
    c1, l2, G21 = _l1_l2(base_parameters, planar(0, 0, sp.Rational(-3, 10) + sp.I / 5))
    assert_allclose(l2, -1.2, rtol=1e-12)
    assert abs(G21) < 1e-14
    c1, l2, G21 = _l1_l2(base_parameters, planar(0, sp.Rational(1, 4) - sp.I / 2, sp.Rational(-3, 10)))
    assert_allclose(G21 / 2, 2 * (0.25 - 0.5j), rtol=1e-12)
    assert_allclose(c1, G21 / 2, rtol=1e-12)  # the same c1 as the l1 code


@pytest.mark.slow
def test_l2_is_invariant_under_a_nonlinear_change_of_coordinates(base_parameters):
    """The bent system has quadratic, cubic and quartic terms; l1 = 0 and l2 = 4 Re(c2) still."""
    c1, l2, _ = _l1_l2(base_parameters, planar(0, 0, sp.Rational(-3, 10) + sp.I / 5, bend=True))
    assert abs(c1.real) < 1e-12
    assert_allclose(l2, -1.2, rtol=1e-10)


def test_hopf_curve_and_its_bautin_point(base_parameters):
    """mu = R - 0.5 + 0.2 Kc, cubic Kc - 1, quintic -1, w = 2: the Hopf curve is R = 0.5 - 0.2 Kc,
    l1 = 2 (Kc - 1)/w along it, a Bautin point at Kc = 1 (R = 0.3) with l2 = -4."""
    x, y = state("omega1"), state("omega2")
    R, Kc = param("R"), param("Kc")
    r2 = x**2 + y**2
    g = R - 0.5 + 0.2 * Kc + (Kc - 1) * r2 - r2**2
    m = StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - 2 * y,
                                                        2 * x + g * y]))
    lm, forms = LinearModel(m), MultilinearForms(m)
    p = parameter_vector(base_parameters, R=0.4, Kc=0.5)
    curve = continue_hopf_curve(m, lm, forms, p, "Kc", np.zeros(4), 2.0, (0.0, 1.0), (0.0, 2.0),
                                higher=HigherForms(m))
    Rs, Ks = np.array(curve.R), np.array(curve.other)
    assert Ks.min() < 0.01 and Ks.max() > 1.99
    assert_allclose(Rs, 0.5 - 0.2 * Ks, atol=1e-12)
    assert_allclose(curve.l1, (Ks - 1.0), atol=1e-10)  # 2 (Kc - 1) / w with w = 2
    (b,) = curve.bautin
    assert_allclose([b.R, b.gains["Kc"], b.omega0], [0.3, 1.0, 2.0], atol=1e-10)
    assert_allclose(b.l2, -4.0, rtol=1e-9)


def test_a_configured_models_hopf_curve_ends_naming_its_own_parameter():
    """u' = (mu - a) u - w v - u r^2, v' = w u + (mu - a) v - v r^2: the Hopf curve is mu = a at
    omega0 = w; from (0.5, 0.5) it leaves the mu range [0, 1] at both ends, before a leaves [-1, 2],
    and says so in mu, not in the paper's R."""
    from cutterdyn.model.configured import configured_model

    m = configured_model("t", {"states": ["u", "v"], "parameters": {"mu": 0.5, "a": 0.5, "w": 2.0}, "equations": {
        "u": "(mu - a)*u - w*v - u*(u**2 + v**2)", "v": "w*u + (mu - a)*v - v*(u**2 + v**2)"}})
    lm, forms = LinearModel(m), MultilinearForms(m)
    curve = continue_hopf_curve(m, lm, forms, np.array([0.5, 0.5, 2.0]), "a", np.zeros(2), 2.0, (0.0, 1.0),
                                (-1.0, 2.0))
    assert curve.end == "left the mu range; left the mu range"
    assert_allclose(curve.R, curve.other, atol=1e-12)
    assert_allclose(curve.omega0, 2.0, atol=1e-12)
    assert min(curve.R) < 0.01 and max(curve.R) > 0.99
