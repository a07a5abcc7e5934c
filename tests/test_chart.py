"""The design chart on an analytic Bautin system: fold curve, regions and their simulation check."""

import numpy as np
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.chart import ChartSettings, design_chart
from cutterdyn.bifurcation.codim2 import HigherForms
from cutterdyn.linear import LinearModel, parameter_vector
from cutterdyn.lyapunov import MultilinearForms
from cutterdyn.model import StateModel
from cutterdyn.symbols import param, state

BASE = dict(R=0.1, L=1.0, H=0.0, K=1.0, J1=1.0, J2=1.0, psi_f=1.0, C=0.0, kappa=0.0, gamma=0.0, chi=0.0,
            T_L=0.0, u_d=0.0, u_q=0.0, Kc=0.0, Kn=0.0)


def bautin_model():
    """r' = 10 (R - 0.1) r + (1 - Kn) r^3 - r^5, theta' = 2: Hopf line R = 0.1, Bautin point at Kn = 1
    (l2 = -4 with <q, q> = 1), folds of cycles at R = 0.1 - (1 - Kn)^2 / 40 with r^2 = (1 - Kn)/2."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = 10 * (param("R") - 0.1) + (1 - param("Kn")) * r2 - r2**2
    return StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - 2 * y,
                                                          2 * x + g * y]))


def test_chart_of_a_bautin_system():
    m = bautin_model()
    ch = design_chart(m, LinearModel(m), MultilinearForms(m), HigherForms(m), parameter_vector(BASE), 0.0,
                      (0.05, 0.15), ChartSettings(Kn_range=(0.0, 2.0), n_Kn=5, check_n_Kn=3, t_end=120.0),
                      Kn_marks=[0.3])
    assert_allclose(ch.R0, 0.1, atol=1e-12)
    (b,) = ch.bautin
    assert_allclose([b["Kn"], b["R"], b["omega0"]], [1.0, 0.1, 2.0], atol=1e-9)
    assert_allclose(b["l2"], -4.0, rtol=1e-8)
    assert b["soft_side"] == "above"  # l1 = 2 (1 - Kn) / w < 0 for Kn > 1
    # The fold curve from the Bautin point, through the configured Kn = 0.3, on the analytic curve.
    assert ch.lpc and any(np.isclose(f["Kn"], 0.3) for f in ch.lpc)
    for f in ch.lpc:
        c = 1.0 - f["Kn"]
        assert_allclose(f["R"], 0.1 - c**2 / 40, atol=1e-8)
        assert_allclose(f["amplitude_omega1"], np.sqrt(c / 2), rtol=1e-4)
    # Regions at Kn = 0.3: stable below the fold, bistable up to the Hopf line, a stable cycle only above.
    rows = [r for r in ch.regions if np.isclose(r["Kn"], 0.3)]
    assert [r["label"] for r in rows] == ["stable", "bistable", "soft"]
    assert_allclose(rows[1]["R_from"], 0.1 - 0.7**2 / 40, atol=1e-8)
    assert_allclose(rows[1]["R_to"], 0.1, atol=1e-10)
    # Above the Bautin point: no bistability, a soft onset.
    rows = [r for r in ch.regions if np.isclose(r["Kn"], 2.0)]
    assert [r["label"] for r in rows] == ["stable", "soft"]
    counts = ch.check_counts()
    assert counts and all(c["agree"] == c["checked"] for c in counts.values()), counts
