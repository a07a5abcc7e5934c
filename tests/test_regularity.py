"""Where a model is undefined along its branches (cutterdyn.bifurcation.regularity): a transform
and a mass matrix that turn singular inside the range, against where their determinants vanish
analytically, and a model defined everywhere that gets no word."""

import copy
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp

from cutterdyn.bifurcation.regularity import SingularFactor, denominator_factors, find_singular_places
from cutterdyn.model.configured import configured_model
from cutterdyn.model.derivation.energies import derive_energies_model
from cutterdyn.model.symbols import symbol

#: A van der Pol-like oscillator by its energies: a damping (mu - 1) v that is negative below
#: mu = 1, and a cubic friction v³ (both from the dissipation function), so a Hopf point at mu = 1.
OSCILLATOR = {
    "coordinates": {"x": "v"},
    "parameters": {"mu": 0.5},
    "energies": {"kinetic": "v**2/2", "potential": "x**2/2", "dissipation": "(mu - 1)*v**2/2 + v**4/4"},
    "states": {"x": "x", "v": "v"},
}


def _line(model, values, states=None):
    """One equilibrium branch at the origin over ``values`` of the continued parameter."""
    n = len(model.state_names)
    return SimpleNamespace(id="EQ1", R=list(values), x=list(states) if states is not None else [np.zeros(n)] * len(values))


def test_a_transform_singular_inside_the_range_is_said_with_where():
    """v' = (mu - 2) v: a change of rates that is no change at mu = 2, where the warning's
    interval must hold 2 (the derivation accepts it: T is invertible at the default mu = 0.5)."""
    spec = copy.deepcopy(OSCILLATOR)
    spec["transform"] = {"matrix": [["mu - 2"]], "rates": ["v"], "to": ["w"]}
    spec["states"] = {"x": "x", "w": "w"}
    em = derive_energies_model("osc", spec, "mu")
    # T's determinant mu - 2, and the transformed mass matrix's 1/(mu - 2)**2.
    assert [w for w, _ in em.singular_factors] == ["the transform T", "the mass matrix ∂²L/∂v²"]
    factors = [SingularFactor(w, e) for w, e in em.singular_factors]
    warnings = find_singular_places(factors, em.model, np.array([0.5]), [_line(em.model, np.linspace(0.5, 2.5, 9))],
                                    (0.5, 2.5))
    assert len(warnings) == 1, warnings
    assert warnings[0].startswith("the transform T is singular on the range at mu ")
    assert "(its factor mu - 2 vanishes)" in warnings[0]
    at = warnings[0].split(" at mu ")[1].split(" (")[0]
    lo, hi = (float(v) for v in (at.split("between ")[1].split(" and ") if "between" in at else [at[2:]] * 2))
    assert lo <= 2.0 <= hi and hi - lo <= 2.0 / 400 + 1e-12


def test_a_mass_matrix_singular_inside_the_range_is_said_once():
    """The kinetic energy (2 - mu) v²/2: positive at the default mu = 0.5, singular at mu = 2;
    its determinant is also the equations' denominator, and the two are one warning."""
    spec = copy.deepcopy(OSCILLATOR)
    spec["energies"]["kinetic"] = "(2 - mu)*v**2/2"
    em = derive_energies_model("osc", spec, "mu")
    assert sp.simplify(em.singular_factors[0][1] - (2 - symbol("mu"))) == 0
    factors = [SingularFactor(w, e) for w, e in em.singular_factors] + denominator_factors(em.model)
    assert len(factors) == 2
    warnings = find_singular_places(factors, em.model, np.array([0.5]), [], (0.5, 2.5))
    assert len(warnings) == 1, warnings
    assert warnings[0].startswith("the mass matrix ∂²L/∂v² is singular on the range at mu ")
    at = warnings[0].split(" at mu ")[1].split(" (")[0]
    lo, hi = (float(v) for v in (at.split("between ")[1].split(" and ") if "between" in at else [at[2:]] * 2))
    assert lo <= 2.0 <= hi and hi - lo <= 2.0 / 400 + 1e-12


def test_a_denominator_in_the_states_is_found_on_the_branch_it_crosses():
    """u' = (mu - u)/(u - 1): the equilibria u = mu pass the pole u = 1 at mu = 1."""
    model = configured_model("pole", {"states": ["u"], "parameters": {"mu": 0.0},
                                      "equations": {"u": "(mu - u)/(u - 1)"}})
    factors = denominator_factors(model)
    assert [str(f.expression) for f in factors] == ["u - 1"]
    mus = np.linspace(0.0, 2.0, 21)
    branch = _line(model, mus, [np.array([m]) for m in mus])
    warnings = find_singular_places(factors, model, np.array([0.0]), [branch], (0.0, 2.0))
    assert warnings == ["the equation of u is singular on branch EQ1 at mu = 1 (its factor u - 1 vanishes): the "
                        "model is undefined there, and the analysis through it is not to be trusted"]


def test_a_gating_denominator_in_exponentials_is_found_where_it_vanishes():
    """u' = (mu - u) / ((u - 1)/(1050 exp(a (u - 1)) - 1050) - 4 exp(b u)), a = -127/1050, b = -127/1890,
    a Hodgkin-Huxley rate as AUTO-07p's demo pla has them: its factor exp(a (u - 1)) - 1 vanishes at
    u = 1 (0/0 there), which the branch u = mu passes at mu = 1. Cancelling it as a polynomial in
    exp(u / lcm) had not finished in 60 s; it is said once (not again as 1050 exp(...) - 1050), with
    the numerator's 0 beside it."""
    model = configured_model("gate", {"states": ["u"], "parameters": {"mu": 0.0}, "equations": {
        "u": "(mu - u)/((u - 1)/(1050*exp(-127*(u - 1)/1050) - 1050) - 4*exp(-127*u/1890))"}})
    mus = np.linspace(0.0, 2.0, 21)
    with np.errstate(all="ignore"):
        warnings = find_singular_places(denominator_factors(model), model, np.array([0.0]),
                                        [_line(model, mus, [np.array([m]) for m in mus])], (0.0, 2.0))
    assert len(warnings) == 2 and all(" at mu = 1 " in w for w in warnings), warnings
    u = sp.Symbol("u")
    factors = [sp.sympify(w.split("(its factor ")[1].split(" vanishes")[0], locals={"u": u}) for w in warnings]
    assert any(sp.simplify(f - (sp.exp(sp.Rational(-127, 1050) * (u - 1)) - 1)) == 0 for f in factors)
    assert all(abs(float(f.subs(u, 1))) < 1e-12 for f in factors)


def test_a_model_defined_everywhere_gets_no_warning():
    """The oscillator as given: its mass matrix is 1, and it has no denominator."""
    em = derive_energies_model("osc", OSCILLATOR, "mu")
    assert em.singular_factors == [] and denominator_factors(em.model) == []
    gear = configured_model("g", {"states": ["u"], "parameters": {"mu": 0.0, "J": 2.0},
                                  "equations": {"u": "(mu - u)/J"}})
    assert find_singular_places(denominator_factors(gear), gear, np.array([0.0, 2.0]), [], (-1.0, 1.0)) == []


@pytest.mark.slow
def test_a_studys_analysis_warns_where_its_transform_is_singular(tmp_path):
    """Through the stage: the scenario over [0.5, 2.5] names mu = 2 in its analysis's warnings,
    and the Hopf point at mu = 1 is still found."""
    from cutterdyn.pipeline.config import validate_config
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.scenario_analysis import run_scenario_analysis

    spec = copy.deepcopy(OSCILLATOR)
    spec["transform"] = {"matrix": [["mu - 2"]], "rates": ["v"], "to": ["w"]}
    spec["states"] = {"x": "x", "w": "w"}
    config = validate_config({"models": {"osc": spec},
                              "scenarios": {"s": {"model": "osc", "continuation_parameter": "mu",
                                                  "range": [0.5, 2.5], "equilibrium_seed": [0.0, 0.0]}},
                              "run": {"scenarios": ["s"]}})
    run_model_record(config, "osc", tmp_path / "osc.json")
    analysis = run_scenario_analysis(config, "s", tmp_path, None, tmp_path / "osc.json")
    assert [c["value"] for c in analysis["crossings"] if c["kind"] == "hopf"] == pytest.approx([1.0], abs=1e-9)
    assert analysis["warnings"] and all(w.startswith("the transform T is singular on the range at mu")
                                        for w in analysis["warnings"])
