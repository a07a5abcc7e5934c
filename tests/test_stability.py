"""The Hopf search over a gain: an analytic crossing, and the round trip with the search over R."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.crossings import find_crossings
from cutterdyn.parameters import parameter_vector
from cutterdyn.model.state_model import StateModel
from cutterdyn.linear.gains import find_gain_crossings
from cutterdyn.model.symbols import param, state



def gain_model() -> StateModel:
    """A pair omega1 + i omega2 with growth Kc - 0.3 - R and frequency 2: a Hopf point at
    Kc = 0.3 + R, d Re/d Kc = 1; the other eigenvalues -1 and -2."""
    mu = param("Kc") - 0.3 - param("R")
    x, y = state("omega1"), state("omega2")
    return StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"),
                                                          mu * x - 2 * y - x**3, 2 * x + mu * y - y**3]))


def test_the_gain_crossing_of_an_analytic_system(base_parameters):
    lm = LinearModel(gain_model())
    # At R = 0.1 the crossing Kc = 0.4 falls exactly on a grid point of linspace(0, 0.6, 400),
    # where the Hurwitz determinant is 0: it is bracketed by the neighbours.
    rows = find_gain_crossings(lm, parameter_vector(base_parameters), "Kc", [0.1, 0.25, 0.5], (0.0, 0.6))
    assert [r["kind"] for r in rows] == ["hopf", "hopf", "none"]
    for r, R in zip(rows[:2], (0.1, 0.25)):
        assert r["R"] == R
        assert_allclose([r["value"], r["omega0"], r["dRe_dgain"], r["dIm_dgain"]], [0.3 + R, 2.0, 1.0, 0.0],
                        atol=1e-9)
        assert r["direction"] == "destabilizes" and r["eig_agrees"]
        assert abs(r["eig_re"]) < 1e-9
    assert (rows[2]["range_from"], rows[2]["range_to"]) == (0.0, 0.6) and "value" not in rows[2]


def test_unknown_gain_is_refused(base_parameters):
    lm = LinearModel(gain_model())
    with pytest.raises(ValueError, match="'Kd' is not a parameter"):
        find_gain_crossings(lm, parameter_vector(base_parameters), "Kd", [0.1], (0.0, 1.0))


def test_the_kc_search_at_the_hopf_point_of_the_r_search_finds_its_kc(base_parameters):
    """Two searches of the same Hopf curve of the printed model: over R at Kc = 1.5, then over Kc
    at that R0; the chain rule ties their transversality numbers (dRe/dR dR + dRe/dKc dKc = 0
    along the curve is not needed: at a fixed R both give the same point)."""
    from cutterdyn.model.derivation.results import derive_all

    lm = LinearModel(derive_all().models[("printed", "controlled")])
    p = dict(base_parameters, R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             gamma=-266.288, chi=10.0, Kc=1.5)
    hopf = [c for c in find_crossings(lm, parameter_vector(p), (0.03, 0.1), 200)[0] if c.kind == "hopf"]
    assert hopf
    for c in hopf:
        rows = find_gain_crossings(lm, parameter_vector(p), "Kc", [c.value], (1.0, 2.0))
        match = [r for r in rows if r["kind"] == "hopf" and abs(r["value"] - 1.5) < 1e-3]
        assert len(match) == 1, rows
        assert_allclose(match[0]["value"], 1.5, rtol=1e-9)
        assert_allclose(match[0]["omega0"], c.omega0, rtol=1e-9)
        assert match[0]["eig_agrees"]
        # The real part's speeds: finite differences in Kc at the crossing.
        h = 1e-7
        lam = []
        for Kc in (1.5 - h, 1.5 + h):
            eig = np.linalg.eigvals(lm.jacobian(np.zeros(4), parameter_vector(p, R=c.value, Kc=Kc)))
            lam.append(eig[np.argmin(np.abs(eig - 1j * c.omega0))])
        assert_allclose(match[0]["dRe_dgain"], ((lam[1] - lam[0]) / (2 * h)).real, rtol=1e-5)
