"""State models: construction, serialization, numerics."""

import json

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.model.derivation.results import build_state_model
from cutterdyn.intermediates import IntermediateError
from cutterdyn.model.state_model import _from_srepr, characteristic_coefficients, load_model, save_model
from cutterdyn.model.symbols import PARAMETER_NAMES, param, state


@pytest.mark.parametrize("variant", ["derived", "printed"])
@pytest.mark.parametrize("system", ["original", "controlled"])
def test_model_json_roundtrip_is_exact(derivation, variant, system, tmp_path):
    m = derivation.models[(variant, system)]
    save_model(m, tmp_path / "m.json")
    back = load_model(tmp_path / "m.json")
    assert back.variant == variant and back.system == system
    assert sp.simplify(back.rhs - m.rhs) == sp.zeros(len(m.states), 1)


def test_srepr_is_read_back_exactly_and_a_damaged_one_names_the_file(derivation, tmp_path):
    x = sp.Symbol("x", real=True)
    # A user's law can bring in functions the derivation does not (a Piecewise prints
    # ExprCondPair, a class sympy does not export).
    extra = [sp.Piecewise((x, x > 0), (0, True)), sp.Heaviside(x) * sp.tanh(x), sp.Function("u")(x),
             sp.Float("1e-300") * sp.sqrt(6) * sp.pi + sp.Rational(1, 3) * sp.Min(x, 1)]
    m = derivation.models[("derived", "original")]
    for e in [*m.rhs, *m.charpoly, *extra]:
        back = _from_srepr(sp.srepr(e))
        assert back == e and sp.srepr(back) == sp.srepr(e)
    save_model(m, tmp_path / "m.json")
    text = (tmp_path / "m.json").read_text()
    first = m.to_dict()["rhs"][0]
    for damaged in (first[:-3], "Foo(" + first + ")", "__import__('os').getcwd()",
                    "__builtins__['__import__']('os').getcwd()", "[1, 2]"):
        (tmp_path / "bad.json").write_text(text.replace(json.dumps(first), json.dumps(damaged), 1))
        with pytest.raises(IntermediateError, match=r"bad\.json.*not a state model"):
            load_model(tmp_path / "bad.json")


def test_controlled_model_is_the_original_under_vector_control(derivation):
    orig = derivation.models[("derived", "original")]
    ctrl = derivation.models[("derived", "controlled")]
    w1 = state("omega1")
    subs = {state("I_d"): 0, param("u_q"): param("Kc") * w1 + param("Kn") * w1**3}
    for a, b in zip(ctrl.rhs, orig.rhs[1:]):
        assert sp.expand(a - b.subs(subs)) == 0


def test_lambdified_rhs_matches_sympy(derivation, stated_parameters):
    m = derivation.models[("derived", "controlled")]
    p = np.array([stated_parameters[n] for n in PARAMETER_NAMES])
    x = np.array([0.3, -0.01, 0.5, 0.4])
    exact = m.rhs.subs(dict(zip(m.states, x))).subs(dict(zip(m.parameters, p)))
    assert_allclose(m.lambdify()(x, p), np.array(exact, dtype=float).ravel(), rtol=1e-12)


def test_unknown_variant_or_system():
    with pytest.raises(ValueError, match="variant must be one of"):
        build_state_model("guessed", "original")
    with pytest.raises(ValueError, match="system must be one of"):
        build_state_model("printed", "open-loop")


def test_characteristic_coefficients_of_a_known_matrix():
    # diag(1, 2, 3): (λ-1)(λ-2)(λ-3) = λ^3 - 6λ^2 + 11λ - 6
    assert characteristic_coefficients(sp.diag(1, 2, 3)) == (-6, 11, -6)


def test_characteristic_coefficients_expand_the_determinant():
    """A symbolic 3x3 with fractions, against det(λI - A) expanded directly."""
    a, b, c, lam = sp.symbols("a b c lambda")
    A = sp.Matrix([[-a / b, 1, 0], [c, -1 / (a + b), b], [0, a * c, -2]])
    det = sp.Poly(sp.expand((lam * sp.eye(3) - A).det() * b * (a + b)), lam)
    expected = [sp.cancel(k / det.all_coeffs()[0]) for k in det.all_coeffs()[1:]]
    got = characteristic_coefficients(A)
    assert len(got) == 3
    for g, e in zip(got, expected):
        assert sp.simplify(g - e) == 0
