"""The design chart on an analytic Bautin system: fold curve, regions and their simulation check."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.bifurcation.chart import ChartSettings, design_chart
from cutterdyn.nonlinear.second_lyapunov import HigherForms
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state



def bautin_model():
    """r' = 10 (R - 0.1) r + (1 - Kn) r^3 - r^5, theta' = 2: Hopf line R = 0.1, Bautin point at Kn = 1
    (l2 = -4 with <q, q> = 1), folds of cycles at R = 0.1 - (1 - Kn)^2 / 40 with r^2 = (1 - Kn)/2."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = 10 * (param("R") - 0.1) + (1 - param("Kn")) * r2 - r2**2
    return StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - 2 * y,
                                                          2 * x + g * y]))


@pytest.mark.slow
def test_chart_of_a_bautin_system(base_parameters):
    m = bautin_model()
    ch = design_chart(m, LinearModel(m), MultilinearForms(m), HigherForms(m), parameter_vector(base_parameters),
                      "Kn", "Kc", 0.0, (0.05, 0.15), ChartSettings(y_range=(0.0, 2.0), n_y=5, check_n_y=3, t_end=120.0),
                      y_marks=[0.3])
    assert_allclose(ch.R0, 0.1, atol=1e-12)
    (b,) = ch.bautin
    assert_allclose([b["y"], b["R"], b["omega0"]], [1.0, 0.1, 2.0], atol=1e-9)
    assert_allclose(b["l2"], -4.0, rtol=1e-8)
    assert b["soft_side"] == "above"  # l1 = 2 (1 - Kn) / w < 0 for Kn > 1
    # The fold curve from the Bautin point, through the configured Kn = 0.3, on the analytic curve.
    assert ch.lpc and any(np.isclose(f["y"], 0.3) for f in ch.lpc)
    for f in ch.lpc:
        c = 1.0 - f["y"]
        assert_allclose(f["R"], 0.1 - c**2 / 40, atol=1e-8)
        assert_allclose(f["amplitude"], np.sqrt(c / 2), rtol=1e-4)
    # Regions at Kn = 0.3: stable below the fold, bistable up to the Hopf line, a stable cycle only above.
    rows = [r for r in ch.regions if np.isclose(r["y"], 0.3)]
    assert [r["label"] for r in rows] == ["stable", "bistable", "soft"]
    assert_allclose(rows[1]["R_from"], 0.1 - 0.7**2 / 40, atol=1e-8)
    assert_allclose(rows[1]["R_to"], 0.1, atol=1e-10)
    # Above the Bautin point: no bistability, a soft onset.
    rows = [r for r in ch.regions if np.isclose(r["y"], 2.0)]
    assert [r["label"] for r in rows] == ["stable", "soft"]
    counts = ch.check_counts()
    assert counts and all(c["agree"] == c["checked"] for c in counts.values()), counts


def moving_bautin_model():
    """The Bautin system with its Hopf line moved by the stepped parameter and other names in
    the chart's places: x = chi, y = kappa, held gamma. r' = r (10 (chi - 0.1 - 0.02 kappa)
    + (1 - kappa) r^2 - r^4): Hopf line chi = 0.1 + 0.02 kappa, Bautin point at kappa = 1, folds
    at chi = 0.1 + 0.02 kappa - (1 - kappa)^2 / 40."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = 10 * (param("chi") - 0.1 - 0.02 * param("kappa")) + (1 - param("kappa")) * r2 - r2**2
    return StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - 2 * y,
                                                          2 * x + g * y]))


def test_exchanged_parameters_give_the_same_field(base_parameters):
    from cutterdyn.model.relabel import exchange_parameters

    m = moving_bautin_model()
    p = parameter_vector({**base_parameters, "chi": 0.13, "kappa": 0.4})
    ex, q = exchange_parameters(m, p, "R", "chi")
    names = list(m.parameter_names)
    assert (q[names.index("R")], q[names.index("chi")], q[names.index("kappa")]) == (0.13, 0.1, 0.4)
    f, g = LinearModel(m), LinearModel(ex)
    for x in np.random.default_rng(0).normal(size=(5, 4)):
        assert_allclose(g.rhs(x, q), f.rhs(x, p), rtol=1e-14)
    with pytest.raises(ValueError, match="not a parameter"):
        exchange_parameters(m, p, "R", "nothing")


def test_the_chart_refuses_its_continued_parameter_as_an_axis(base_parameters):
    m = bautin_model()
    args = (m, LinearModel(m), MultilinearForms(m), HigherForms(m), parameter_vector(base_parameters))
    with pytest.raises(ValueError, match="y parameter 'R' must be a parameter of the model other than its continued"):
        design_chart(*args, "R", "Kc", 0.0, (0.05, 0.15), ChartSettings())
    with pytest.raises(ValueError, match="held parameter 'Kn' .* and y 'Kn'"):
        design_chart(*args, "Kn", "Kn", 0.0, (0.05, 0.15), ChartSettings())


@pytest.mark.slow
def test_a_chart_over_other_parameters_follows_a_moving_hopf_line(base_parameters, tmp_path):
    from cutterdyn.files import read_csv, read_json
    from cutterdyn.stages.chart import run_chart

    m = moving_bautin_model()
    chart = {"x": "chi", "y": "kappa", "at": "gamma", "at_values": [0.0], "x_range": [0.05, 0.2], "at_range": [-1.0, 1.0],
             "y_range": [0.0, 2.0], "n_y": 5, "check_n_y": 3, "t_end": 120.0}
    run_chart({("derived", "controlled"): m}, base_parameters, ["derived"], chart, (0.01, 0.2), (0.0, 2.5),
              {"branches": []}, {}, {"R_ref": 0.05}, {"cases": {}}, tmp_path)
    (b,) = read_json(tmp_path / "bautin_derived.json")
    assert_allclose([b["kappa"], b["chi"], b["omega0"]], [1.0, 0.12, 2.0], atol=1e-9)
    assert_allclose(b["l2"], -4.0, rtol=1e-8)
    folds = read_csv(tmp_path / "lpc_curve_derived.csv")
    assert folds and set(folds[0]) == {"gamma", "kappa", "chi", "amplitude_omega1", "period"}
    for f in folds:
        k = float(f["kappa"])
        assert_allclose(float(f["chi"]), 0.1 + 0.02 * k - (1 - k) ** 2 / 40, atol=1e-8)
    regions = read_csv(tmp_path / "regions_derived.csv")
    assert {"chi_from", "chi_to", "chi_sample", "kappa", "gamma"} <= set(regions[0])
    # At every kappa the rows tile the chi window exactly.
    for k in {r["kappa"] for r in regions}:
        rows = [r for r in regions if r["kappa"] == k]
        edges = [float(rows[0]["chi_from"])] + [float(r["chi_to"]) for r in rows]
        assert edges[0] == 0.05 and edges[-1] == 0.2 and edges == sorted(edges)
        assert all(float(a["chi_to"]) == float(b["chi_from"]) for a, b in zip(rows[:-1], rows[1:]))
    # At kappa = 0.5 the Hopf line sits at chi = 0.11: bistable from the fold up to it.
    rows = [r for r in regions if np.isclose(float(r["kappa"]), 0.5)]
    assert [r["label"] for r in rows] == ["stable", "bistable", "soft"]
    assert_allclose(float(rows[1]["chi_from"]), 0.11 - 0.25 / 40, atol=1e-8)
    assert_allclose(float(rows[1]["chi_to"]), 0.11, atol=1e-9)
    summary = read_json(tmp_path / "chart.json")["derived"]["0"]
    assert_allclose(summary["soft_onset"]["kappa"], 1.0, atol=1e-9)
    assert all(c["agree"] == c["checked"] for c in summary["check_counts"].values()), summary["check_counts"]
    # The Hopf curve in (x, held) is the line chi = 0.1 + 0.02 kappa at kappa = 0, whatever gamma.
    hopf = read_csv(tmp_path / "hopf_curve_derived.csv")
    assert hopf and set(hopf[0]) == {"gamma", "chi", "omega0", "l1"}
    assert_allclose([float(h["chi"]) for h in hopf], 0.1, atol=1e-9)
    assert (tmp_path / "chart_derived.png").exists() and not (tmp_path / "chart_T_derived.png").exists()
