"""First Lyapunov coefficient against an independent formula; Psi's relation to l1."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import (
    MultilinearForms, criticality, first_lyapunov, hopf_coefficients, lyapunov_polynomial, paper_psi
)
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state
from conftest import gh_coefficient



def planar_model(coeffs, omega):
    """x' = -w y + f(x, y), y' = w x + g(x, y) (in omega1, omega2), plus two stable states."""
    x, y = state("omega1"), state("omega2")
    f = sum(c * x**i * y**j for (i, j), c in coeffs["f"].items())
    g = sum(c * x**i * y**j for (i, j), c in coeffs["g"].items())
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), -omega * y + f, omega * x + g])
    return StateModel("derived", "controlled", rhs)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_l1_matches_the_planar_formula(base_parameters, seed):
    rng = np.random.default_rng(seed)
    monos = [(2, 0), (1, 1), (0, 2), (3, 0), (2, 1), (1, 2), (0, 3)]
    coeffs = {k: {m: float(rng.normal()) for m in monos} for k in ("f", "g")}
    w = 1.7
    model = planar_model(coeffs, w)
    hc = hopf_coefficients(MultilinearForms(model), np.zeros(4), parameter_vector(base_parameters), w)
    # With <q, q> = 1, x + i y = sqrt(2) conj(z): the polar coefficient a = Re(c1)/2.
    assert_allclose(hc.c1.real / 2, gh_coefficient(coeffs, w), rtol=1e-10)


def test_psi_is_minus_two_omega_l1_exactly():
    rng = np.random.default_rng(5)
    for _ in range(5):
        n = 4
        A = rng.normal(size=(n, n))
        # Place a pure imaginary pair: A = S diag-block S^-1.
        S = rng.normal(size=(n, n))
        blk = np.zeros((n, n))
        w = 1.3
        blk[0, 1], blk[1, 0], blk[2, 2], blk[3, 3] = w, -w, -1.0, -2.5
        A = S @ blk @ np.linalg.inv(S)
        H2 = rng.normal(size=(n, n, n))
        H2 = (H2 + H2.transpose(0, 2, 1)) / 2
        H3 = rng.normal(size=(n, n, n, n))
        H3 = sum(H3.transpose(0, *p) for p in [(1, 2, 3), (1, 3, 2), (2, 1, 3), (2, 3, 1), (3, 1, 2), (3, 2, 1)]) / 6
        l1 = first_lyapunov(A, H2, H3, w).real / w
        assert_allclose(paper_psi(A, H2, H3, w), -2 * w * l1, rtol=1e-9)


def test_sign_conventions(base_parameters):
    """Psi > 0 (paper: supercritical) is l1 < 0 (Kuznetsov: supercritical)."""
    x, y = state("omega1"), state("omega2")
    for s, expected in ((-0.3, "supercritical"), (0.3, "subcritical")):
        rhs = sp.Matrix([-state("I_q"), -state("alpha"), -2 * y + s * x * (x**2 + y**2),
                         2 * x + s * y * (x**2 + y**2)])
        hc = hopf_coefficients(MultilinearForms(StateModel("derived", "controlled", rhs)), np.zeros(4),
                               parameter_vector(base_parameters), 2.0)
        assert criticality(hc.l1) == expected
        assert (hc.psi > 0) == (expected == "supercritical")


def test_l1_polynomial_structure_on_the_drive_model(base_parameters, derivation):
    m = derivation.models[("printed", "controlled")]
    p = dict(base_parameters, R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             gamma=-266.288, chi=10.0, Kc=1.5, Kn=0.5)
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.linear.crossings import find_crossings

    (h,) = [c for c in find_crossings(LinearModel(m), parameter_vector(p), (0.03, 0.1), 200)[0]
            if c.kind == "hopf"]
    p["R"] = h.value
    expr = lyapunov_polynomial(m, np.zeros(4), p, h.omega0, ("Kn", "chi"))
    poly = sp.Poly(expr, param("Kn"), param("chi"))
    assert poly.degree(param("Kn")) == 1 and poly.degree(param("chi")) == 2
    assert {mono for mono, _ in poly.terms()} <= {(1, 0), (0, 2), (0, 0)}
    for kn, chi in ((0.5, 10.0), (3.0, -40.0)):
        num = hopf_coefficients(MultilinearForms(m), np.zeros(4), parameter_vector(p, Kn=kn, chi=chi), h.omega0)
        assert_allclose(float(expr.subs({param("Kn"): kn, param("chi"): chi})), num.l1, rtol=1e-9)
    # The nonlinear stage computes it once per Hopf point for every configured Kn: the
    # values given for the kept parameters do not enter it.
    assert lyapunov_polynomial(m, np.zeros(4), dict(p, Kn=10.0, chi=-3.0), h.omega0, ("Kn", "chi")) == expr
