"""Models the config gives by their energies (cutterdyn.model.derivation.energies): against the
built-in Lagrange–Maxwell derivation of the paper's drive, against Newton's equations written out
by hand, through a transform and without it, and the bad inputs' one-line errors."""

import copy
import math
from pathlib import Path

import pytest
import sympy as sp

from cutterdyn.linear.crossings import find_crossings
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.configured import configured_model, configured_parameters, outline_model
from cutterdyn.model.derivation.energies import derive_energies_model
from cutterdyn.model.derivation.results import build_state_model
from cutterdyn.model.expressions import LawError
from cutterdyn.names import PARAMETER_NAMES
from cutterdyn.parameters import parameter_vector
from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.pipeline.loader import ConfigError
from cutterdyn.pipeline.scenarios import resolve_model_scenario

ROOT = Path(__file__).resolve().parents[1]
GEAR = ROOT / "workflow" / "examples" / "gear_drive" / "config.yaml"

MAGNETIC = ("L*(i_a**2 + i_b**2 + i_c**2)/2 + H*(i_a*i_b + i_b*i_c + i_a*i_c)"
            " + psi_f*(i_a*cos(theta1) + i_b*cos(theta1 - 2*pi/3) + i_c*cos(theta1 + 2*pi/3))")

#: The paper's drive, eqs (1)-(6), with the transform of eq (16): the route of the built-in derivation.
PAPER = {
    "coordinates": {"e_a": "i_a", "e_b": "i_b", "e_c": "i_c", "theta1": "omega1", "theta2": "omega2"},
    "parameters": {"R": 0.09, "L": 2.3e-3, "H": 6.2e-5, "K": 4.0e5, "J1": 100.0, "J2": 100.0, "psi_f": 3.8,
                   "C": 2.0, "kappa": 0.0, "gamma": 50.0, "chi": 10.0, "T_L": 0.0, "u_d": 0.0, "u_q": 0.0,
                   "Kc": 0.0, "Kn": 0.0},
    "energies": {"kinetic": "J1*omega1**2/2 + J2*omega2**2/2", "magnetic": MAGNETIC,
                 "potential": "K*(theta1 - theta2)**2/2",
                 "dissipation": "R*(i_a**2 + i_b**2 + i_c**2)/2 + C*(omega1 - omega2)**2/2",
                 "forces": {"theta2": "T_L + kappa + gamma*omega2 + chi*omega2**2"}},
    "transform": {"park": "theta1", "rates": ["i_a", "i_b", "i_c"], "to": ["i_d", "i_q", "i_0"],
                  "forces": {"i_d": "u_d", "i_q": "u_q"}, "held": ["i_0"]},
    "states": {"I_d": "i_d", "I_q": "i_q", "alpha": "theta1 - theta2", "omega1": "omega1", "omega2": "omega2"},
}


def _by_name(expr):
    return expr.xreplace({s: sp.Symbol(s.name) for s in expr.free_symbols})


@pytest.fixture(scope="module")
def paper_by_energies():
    return derive_energies_model("paper", PAPER, "R")


@pytest.mark.slow
def test_the_papers_energies_give_the_built_in_derived_model_exactly(paper_by_energies):
    """The generic route against the paper's own (pmsm.py, park.py): the same five state equations."""
    ours = paper_by_energies.model
    built_in = build_state_model("derived", "original")
    assert ours.state_names == built_in.state_names
    for a, b in zip(ours.rhs, built_in.rhs):
        assert sp.simplify(_by_name(a) - _by_name(b)) == 0
    assert paper_by_energies.balance_residual == 0
    keys = [s.key for s in paper_by_energies.steps]
    assert {"lagrangian", "lm.theta1.equation", "transform.matrix", "mass_matrix", "state_equations",
            "energy_balance"} <= set(keys)


@pytest.mark.slow
def test_a_matrix_transform_written_out_gives_what_park_gives(paper_by_energies):
    spec = copy.deepcopy(PAPER)
    shifts = ("", " - 2*pi/3", " + 2*pi/3")
    spec["transform"].pop("park")
    spec["transform"]["matrix"] = ([[f"sqrt(2/3)*cos(theta1{s})" for s in shifts],
                                    [f"-sqrt(2/3)*sin(theta1{s})" for s in shifts], ["1/sqrt(3)"] * 3])
    ours = derive_energies_model("paper", spec, "R").model
    for a, b in zip(ours.rhs, paper_by_energies.model.rhs):
        assert sp.simplify(a - b) == 0


TWO_MASS = {
    "coordinates": {"x1": "v1", "x2": "v2"},
    "parameters": {"c": 0.3, "m1": 1.0, "m2": 2.0, "k": 5.0, "f": 0.0, "eps": 0.1},
    "energies": {"kinetic": "m1*v1**2/2 + m2*v2**2/2", "potential": "k*(x1 - x2)**2/2 + eps*(x1 - x2)**4/4",
                 "dissipation": "c*(v1 - v2)**2/2", "forces": {"x1": "f"}},
    "states": {"d": "x1 - x2", "w1": "v1", "w2": "v2"},
}


def test_two_masses_give_newtons_equations_written_by_hand():
    m = derive_energies_model("two", TWO_MASS, "c").model
    d, w1, w2 = sp.symbols("d w1 w2")
    c, m1, m2, k, f, eps = sp.symbols("c m1 m2 k f eps")
    spring = k * d + eps * d**3 + c * (w1 - w2)
    newton = [w1 - w2, (f - spring) / m1, spring / m2]
    assert all(sp.simplify(_by_name(a) - b) == 0 for a, b in zip(m.rhs, newton))


def test_a_constant_transform_of_the_rates_changes_nothing_but_their_names():
    """v' = T v with T = [[1, 0], [1, -1]] (the first speed and the relative speed): the same
    dynamics, the forces doing the same work; the states say which is which."""
    spec = copy.deepcopy(TWO_MASS)
    spec["transform"] = {"matrix": [[1, 0], [1, -1]], "rates": ["v1", "v2"], "to": ["u1", "u_rel"]}
    # Q' = T^-T Q: with Q = (f, 0), Q'_1 + Q'_2 = f and -Q'_2 = 0.
    spec["energies"]["forces"] = {}
    spec["transform"]["forces"] = {"u1": "f"}
    spec["states"] = {"d": "x1 - x2", "w1": "u1", "w2": "u1 - u_rel"}
    ours = derive_energies_model("two", spec, "c").model
    plain = derive_energies_model("two", TWO_MASS, "c").model
    for a, b in zip(ours.rhs, plain.rhs):
        assert sp.simplify(a - b) == 0


def _gear():
    cfg = load_config(GEAR)
    return cfg["models"]["gear_drive_energies"]


def test_the_gear_drive_by_energies_is_newtons_three_inertia_drive():
    """Worked example 2 by its energies against the same drive's equations written by hand: the
    derived torque sign, the gear ratio's torque 1/n on the gear wheel."""
    m = derive_energies_model("gear", _gear(), "R").model
    x = {s: sp.Symbol(s) for s in m.state_names}
    p = {n: sp.Symbol(n) for n in m.parameter_names}
    Iq, a1, a2, w1, wg, w2 = (x[s] for s in ("I_q", "alpha1", "alpha2", "omega1", "omega_g", "omega2"))
    torque = sp.sqrt(6) * p["psi_f"] * Iq / 2
    shaft1 = p["K"] * a1 + p["C"] * (w1 - wg)
    shaft2 = p["K2"] * a2 + p["C2"] * (wg / p["n"] - w2)
    load = p["T_L"] + p["kappa"] + p["gamma"] * w2 + p["chi"] * w2**2
    u_q = p["Kc"] * w1 + p["Kn"] * w1**3
    hand = [(u_q - p["R"] * Iq - sp.sqrt(6) * p["psi_f"] * w1 / 2) / (p["L"] - p["H"]), w1 - wg, wg / p["n"] - w2,
            (torque - shaft1) / p["J1"], (shaft1 - shaft2 / p["n"]) / p["Jg"], (shaft2 + load) / p["J2"]]
    assert all(sp.simplify(_by_name(a) - b) == 0 for a, b in zip(m.rhs, hand))


@pytest.mark.slow
def test_the_gear_drive_by_energies_tends_to_the_papers_derived_drive():
    """As Jg -> 0 and K2 -> infinity with n = 1 (the fast mode damped at a ratio of 0.5), the gear
    drive's Hopf point tends to the built-in derived controlled model's at the same parameters
    (with the friction slope gamma = 50, where the two-inertia drive has a Hopf point in R)."""
    spec = _gear()
    model = configured_model("gear_drive_energies", spec, "R")
    base = {**{k: v for k, v in spec["parameters"].items() if k in PARAMETER_NAMES}, "gamma": 50.0}
    built_in = build_state_model("derived", "controlled")
    paper, _ = find_crossings(LinearModel(built_in), parameter_vector({**dict.fromkeys(PARAMETER_NAMES, 0.0),
                                                                       **base}), (0.01, 0.2), 200)
    r_paper = [c.value for c in paper if c.kind == "hopf"]
    assert len(r_paper) == 1
    errors = []
    for eps in (1e-2, 3e-3, 1e-3):
        jg, k2 = eps * base["J1"], base["K"] / eps
        c2 = math.sqrt(k2 * jg * base["J2"] / (jg + base["J2"]))
        p = configured_parameters(model, spec["parameters"], {"Jg": jg, "K2": k2, "C2": c2, "n": 1.0,
                                                              "gamma": base["gamma"]}, "test")
        ours, _ = find_crossings(LinearModel(model), p, (0.01, 0.2), 200)
        hopf = [c.value for c in ours if c.kind == "hopf"]
        assert len(hopf) == 1
        errors.append(abs(hopf[0] - r_paper[0]) / r_paper[0])
    assert errors[0] > errors[1] > errors[2] and errors[2] < 5e-3, errors


def _broken(change):
    spec = copy.deepcopy(TWO_MASS)
    change(spec)
    return spec


BAD_ENERGIES = [
    (lambda s: s["energies"].update(kinetic="m1*v1**2/2"), "models.m.energies", "v2 has no inertia"),
    (lambda s: s["energies"].update(kinetic="(m1*v1 + m2*v2)**2/2"), "models.m.energies", "singular mass matrix"),
    # Singular only at the defaults, and negative: what det ≢ 0 lets through.
    (lambda s: s["energies"].update(kinetic="m1*v1**2/2 + (m2 - 2*m1)*v2**2/2"), "models.m.energies",
     "not positive definite at the parameters' default values (eigenvalues 0, "),
    (lambda s: s["energies"].update(kinetic="m1*v1**2/2 - m2*v2**2/2"), "models.m.energies",
     "not positive definite at the parameters' default values (eigenvalues -"),
    (lambda s: s.update(transform={"matrix": [[1, 1], [2, 2]], "rates": ["v1", "v2"], "to": ["a", "b"]}),
     "models.m.transform.matrix", "not invertible"),
    (lambda s: s.update(transform={"matrix": [[1, "m1"], [1, 1]], "rates": ["v1", "v2"], "to": ["a", "b"]}),
     "models.m.transform.matrix", "not invertible at the parameters' default values"),
    (lambda s: s.update(transform={"park": "x1", "rates": ["v1", "v2"], "to": ["a", "b"]}),
     "models.m.transform.rates", "three rates"),
    (lambda s: s.update(transform={"matrix": [[1, 0]], "rates": ["v1", "v2"], "to": ["a", "b"]}),
     "models.m.transform.matrix", "2 rows of 2"),
    (lambda s: s["energies"].update(potential="k*(x1 - x3)**2/2"), "models.m.energies.potential",
     "unknown symbol 'x3'"),
    (lambda s: s["energies"]["forces"].update(x3="f"), "models.m.energies.forces.x3", "no coordinate"),
    (lambda s: s.update(states={"x": "x1", "w1": "v1", "w2": "v2"}), "models.m.states", "do not determine x2"),
    (lambda s: s["energies"].update(dissipation="c*Abs(v1 - v2)"), "models.m.energies.dissipation", "not smooth"),
    (lambda s: s.update(equations={"d": "w1"}), "models.m", "one of the two"),
    (lambda s: s["coordinates"].update(x2="v1"), "models.m.coordinates", "twice"),
    (lambda s: s["energies"].update(heat="c"), "models.m.energies.heat", "no part of the energies"),
]


@pytest.mark.parametrize("change, key, words", BAD_ENERGIES)
def test_bad_energies_are_one_line_naming_the_key(change, key, words):
    with pytest.raises(LawError) as err:
        configured_model("m", _broken(change), "c")
    assert err.value.key == key and words in str(err.value) and "\n" not in str(err.value), str(err.value)


#: What only the derivation finds: the outline (the config check's) lets these through.
DERIVATION_ONLY = ("no inertia", "singular mass matrix", "not positive definite", "do not determine")


@pytest.mark.parametrize("change, key, words", BAD_ENERGIES)
def test_the_outline_finds_every_error_but_the_derivations_the_same_way(change, key, words):
    spec = _broken(change)
    if any(w in words for w in DERIVATION_ONLY):
        outline = outline_model("m", spec, "c")
        assert outline.parameter_names[0] == "c"
        return
    with pytest.raises(LawError) as err:
        outline_model("m", spec, "c")
    assert err.value.key == key and words in str(err.value), str(err.value)


@pytest.mark.parametrize("name, spec, cp", [("paper", PAPER, "R"), ("paper", PAPER, "gamma"), ("m", TWO_MASS, "c"),
                                            *[(n, s, None) for n, s in load_config(GEAR)["models"].items()]])
@pytest.mark.slow
def test_the_outline_names_what_the_derived_model_has(name, spec, cp):
    model, outline = configured_model(name, spec, cp), outline_model(name, spec, cp)
    assert outline.variant == model.variant
    assert outline.state_names == tuple(model.state_names)
    assert outline.parameter_names == tuple(model.parameter_names)
    assert outline.measured_state == model.measured_state


def test_the_config_check_leaves_a_singular_mass_matrix_to_the_derivation():
    spec = _broken(lambda s: s["energies"].update(kinetic="(m1*v1 + m2*v2)**2/2"))
    cfg = validate_config({"models": {"m": spec}, "scenarios": {"s": {"model": "m", "continuation_parameter": "c",
                                                                      "range": [0.5, 2.0]}},
                           "run": {"scenarios": ["s"]}})
    with pytest.raises(ConfigError) as err:
        resolve_model_scenario(cfg, "s")
    assert err.value.key == "models.m.energies" and "singular mass matrix" in str(err.value)


@pytest.mark.slow
def test_a_studys_model_record_holds_every_step_and_the_balance():
    import json

    from cutterdyn.model.state_model import StateModel
    from cutterdyn.stages.model_record import model_record

    cfg = load_config(GEAR)
    record = json.loads(json.dumps(model_record(cfg, "gear_drive_energies")))
    assert record["form"] == "energies" and record["balanced"] is True and record["balance_residual"] == "0"
    keys = [s["key"] for s in record["steps"]]
    assert keys[:5] == ["energy.kinetic", "energy.potential", "energy.magnetic", "energy.dissipation", "lagrangian"]
    assert [k for k in keys if k.startswith("lm.")] == [f"lm.{c}.equation" for c in cfg["models"][
        "gear_drive_energies"]["coordinates"]]
    rebuilt = StateModel.from_dict(record["state_model"])
    direct = derive_energies_model("gear_drive_energies", cfg["models"]["gear_drive_energies"]).model
    assert rebuilt.rhs == direct.rhs
    by_equations = model_record(cfg, "gear_drive")
    assert by_equations["form"] == "equations" and by_equations["steps"] == []


def test_a_derivations_exported_steps_are_the_same_in_every_run():
    """sympy numbers a process's Dummies from a random start: the exported steps renumber them
    1, 2, ... in the order they were made, so a second derivation (fresh Dummies, higher
    indices) writes the same sources, which still rebuild each step with one Dummy per symbol."""
    from cutterdyn.model.derivation.steps import export_steps

    first = export_steps(derive_energies_model("two", TWO_MASS, "c").steps)
    second = export_steps(derive_energies_model("two", TWO_MASS, "c").steps)
    assert "Dummy(" in "".join(s["srepr"] for s in first)
    assert first == second
    names = {}
    for s in first:
        for d in sp.sympify(s["srepr"]).atoms(sp.Dummy):
            assert names.setdefault(d.dummy_index, d.name) == d.name
