"""The claim measures against systems with known answers, and the registry's one error policy."""

import numpy as np
import pytest
import sympy as sp
import yaml
from numpy.testing import assert_allclose

from cutterdyn.claims.claims import Claim, ClaimsError, judge_claim, load_claims
from cutterdyn.claims.measures import MEASURES, claim_values, evaluate_measure
from cutterdyn.claims.table import BEGIN, END, measure_table
from cutterdyn.linear.analysis import StabilityAnalysis
from cutterdyn.linear.equilibria import EquilibriumError
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.settings import StabilitySettings
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state
from cutterdyn.nonlinear.analysis import NonlinearAnalysis, NonlinearSettings
from cutterdyn.pipeline.sources import PACKAGE_DIR
from conftest import gh_coefficient

RC, RS = 0.07, 0.15      # the analytic Hopf and static points
W = 1.7                  # the planar system's frequency


def _claim(measure, stage, **at):
    kind = "category" if measure == "criticality" else "boolean" if measure == "hopf_condition" else "number"
    value = "subcritical" if kind == "category" else True if kind == "boolean" else 0.0
    return Claim(id=f"t_{measure}", section=3, source="test", quantity="q", kind=kind, stage=stage, paper_value=value,
                 measure=measure, at=at)


def hopf_model() -> StateModel:
    """A Hopf point at R = RC (Re λ = RC - R, Im λ = 1 + 2R), a static crossing at RS, a stable mode."""
    R = param("R")
    x, y, a, iq = state("omega1"), state("omega2"), state("alpha"), state("I_q")
    mu, w = RC - R, 1 + 2 * R
    return StateModel("derived", "controlled", sp.Matrix([(R - RS) * iq, -a, mu * x - w * y - x * (x**2 + y**2),
                                                          w * x + mu * y - y * (x**2 + y**2)]))


@pytest.fixture
def stability(base_parameters):
    lms = {("derived", "controlled"): LinearModel(hopf_model())}
    return StabilityAnalysis(lms, base_parameters, StabilitySettings(R_range=(0.01, 0.3), n_grid=200))


def test_the_stability_measures_give_the_analytic_hopf_point(stability):
    m = lambda measure, **at: evaluate_measure(_claim(measure, "stability", **at), stability, "derived")  # noqa: E731
    assert_allclose(m("hopf_point")["value"], RC, rtol=1e-10)
    assert_allclose(m("transversality", part="re")["value"], -1.0, rtol=1e-7)
    assert_allclose(m("transversality", part="im")["value"], 2.0, rtol=1e-7)
    for condition in ("p_positive", "delta_positive", "delta_zero", "transversal"):
        assert m("hopf_condition", condition=condition)["value"] is True
    # At R = 0.1: the pair (RC - R) ± i(1 + 2R), then -1 and R - RS, most negative first.
    assert_allclose(m("eigenvalue", R=0.1, which="pair_re")["value"], RC - 0.1, atol=1e-12)
    assert_allclose(m("eigenvalue", R=0.1, which="pair_im")["value"], 1.2, rtol=1e-12)
    assert_allclose(m("eigenvalue", R=0.1, which="other_1")["value"], -1.0, rtol=1e-12)
    assert_allclose(m("eigenvalue", R=0.1, which="other_2")["value"], 0.1 - RS, rtol=1e-12)
    assert m("eigenvalue", R=0.1, which="other_3")["absent"]


def test_a_hopf_point_outside_the_range_is_absent_not_uncheckable(base_parameters):
    lms = {("derived", "controlled"): LinearModel(hopf_model())}
    sa = StabilityAnalysis(lms, base_parameters, StabilitySettings(R_range=(0.1, 0.3), n_grid=100))
    v = evaluate_measure(_claim("hopf_point", "stability"), sa, "derived")
    assert v["absent"] and "static at R = 0.15" in v["note"]
    assert judge_claim(_claim("hopf_point", "stability"), v)[1] == "not_reproduced"


def planar_hopf_model(coeffs) -> StateModel:
    """x' = (RC - R) x - W y + f(x, y), y' = W x + (RC - R) y + g(x, y) in (omega1, omega2), and two
    stable modes: a Hopf point at RC whose first Lyapunov coefficient is Guckenheimer–Holmes'."""
    R, x, y = param("R"), state("omega1"), state("omega2")
    f = sum(c * x**i * y**j for (i, j), c in coeffs["f"].items())
    g = sum(c * x**i * y**j for (i, j), c in coeffs["g"].items())
    return StateModel("derived", "controlled", sp.Matrix([-state("I_q"), -2 * state("alpha"),
                                                          (RC - R) * x - W * y + f, W * x + (RC - R) * y + g]))


@pytest.fixture(params=[0, 1])
def planar(request, base_parameters):
    rng = np.random.default_rng(request.param)
    monos = [(2, 0), (1, 1), (0, 2), (3, 0), (2, 1), (1, 2), (0, 3)]
    coeffs = {k: {m: round(float(rng.normal()), 3) for m in monos} for k in ("f", "g")}
    model = planar_hopf_model(coeffs)
    params = base_parameters
    sa = StabilityAnalysis({("derived", "controlled"): LinearModel(model)}, params,
                           StabilitySettings(R_range=(0.01, 0.2), n_grid=100))
    rows = sa.hopf_rows(["derived"], [0.0], systems=("controlled",))
    settings = NonlinearSettings(Kn=(0.0,), nf_Kc=0.0, nf_Kn=0.0, eta=(-0.001, -0.002))
    return NonlinearAnalysis({("derived", "controlled"): model}, params, rows, settings), gh_coefficient(coeffs, W)


def test_the_nonlinear_analysis_gives_guckenheimer_holmes_l1(planar):
    na, a = planar
    (row,) = na.lyapunov_rows(["derived"])
    # With <q, q> = 1, Re(c1) = 2a: l1 = 2a/omega0, and Psi = -2 omega0 l1 = -4a.
    assert_allclose(row["R0"], RC, rtol=1e-10)
    assert_allclose(row["omega0"], W, rtol=1e-10)
    assert_allclose(row["l1"], 2 * a / W, rtol=1e-9)
    assert_allclose(row["psi"], -4 * a, rtol=1e-9)
    assert row["criticality"] == ("supercritical" if a < 0 else "subcritical")


def test_the_normal_form_has_the_analytic_coefficients_and_amplitude(planar):
    na, a = planar
    nf = na.normal_form_summary("derived")
    # T's first columns are u, v of the unit critical eigenvector (1, -i)/sqrt(2): the normal
    # form's r is sqrt(2) times the radius in (omega1, omega2), so its cubic coefficient is a/2.
    assert_allclose(nf["delta_r"], -1.0, rtol=1e-7)
    assert_allclose(nf["omega0"], W, rtol=1e-10)
    assert_allclose(nf["a"]["value"], a / 2, rtol=1e-8)
    assert nf["kn_threshold"] is None
    for pred in nf["amplitude_prediction"]:
        r2 = -nf["delta_r"] * pred["eta"] / nf["a"]["value"]
        assert (pred["r"] is None) == (r2 <= 0)
        if r2 > 0:
            assert_allclose(pred["r"], np.sqrt(r2), rtol=1e-10)


@pytest.mark.slow
def test_the_nonlinear_measures_read_the_same_coefficients(planar):
    na, a = planar
    m = lambda measure, **at: evaluate_measure(_claim(measure, "nonlinear", **at), na, "derived")  # noqa: E731
    assert_allclose(m("psi", system="controlled", Kc=0.0)["value"], -4 * a, rtol=1e-9)
    assert m("criticality", system="controlled", Kc=0.0)["value"] == ("supercritical" if a < 0 else "subcritical")
    assert_allclose(m("nf_omega", Kc=0.0)["value"], W, rtol=1e-10)
    assert_allclose(m("nf_coefficient", Kc=0.0, coefficient="a", term="constant")["value"], a / 2, rtol=1e-8)
    assert m("nf_kn_threshold", Kc=0.0)["absent"]  # a does not depend on Kn


def test_a_measure_that_cannot_be_evaluated_is_not_checkable_with_the_reason():
    class NoEquilibrium:
        def boundary(self, *a):
            raise EquilibriumError("no equilibrium found at R = 0.05")

    c = _claim("hopf_point", "stability")
    v = evaluate_measure(c, NoEquilibrium(), "derived")
    assert v == {"note": "not checkable: no equilibrium found at R = 0.05"}
    assert judge_claim(c, v) == ("", "not_checkable", "not checkable: no equilibrium found at R = 0.05")
    assert claim_values([c], "stability", NoEquilibrium(), ["derived"]) == {"derived": {c.id: v}}


def test_an_unknown_measure_is_a_claims_error_not_an_absence():
    for measure, stage in (("no_such_measure", "stability"), ("psi", "stability")):
        with pytest.raises(ClaimsError, match=rf"^claims error: claim 't_{measure}': measure = '{measure}': "):
            evaluate_measure(_claim(measure, stage), object(), "derived")


def test_claims_data_errors_are_one_line_naming_the_file_the_claim_and_the_field(tmp_path):
    item = {"id": "R0x", "section": 3, "source": "s", "quantity": "q", "kind": "number", "stage": "stability",
            "paper_value": 0.09, "measure": "hopf_pointt", "at": {}}
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump({"claims": [item]}))
    with pytest.raises(ClaimsError) as err:
        load_claims(path)
    text = str(err.value)
    assert text.startswith(f"claims error: {path}: claim 'R0x': measure = 'hopf_pointt': must be one of ")
    assert "\n" not in text


def test_the_schemas_list_of_measures_is_the_registry():
    schema = yaml.safe_load((PACKAGE_DIR / "schemas" / "claims.schema.yaml").read_text())
    listed = schema["properties"]["claims"]["items"]["properties"]["measure"]["enum"]
    assert sorted(listed) == sorted(MEASURES)
    assert {c.measure for c in load_claims() if c.measure} <= set(MEASURES)


def test_the_stages_table_of_measures_is_current():
    doc = (PACKAGE_DIR.parents[1] / "workflow" / "docs" / "stages.md").read_text()
    block = doc.split(BEGIN, 1)[1].split(END, 1)[0]
    assert block == "\n" + measure_table(load_claims()), "run: python -m cutterdyn.claims.table workflow/docs/stages.md"
