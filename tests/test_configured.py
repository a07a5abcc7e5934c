"""Models the config gives by their equations, through the linear analysis and l1: against the
analytic results of Li et al. (2002) and against the paper's built-in model written out as equations."""

import json
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml
from numpy.testing import assert_allclose

from cutterdyn.cli import main
from cutterdyn.linear.crossings import find_crossings
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.configured import configured_model, configured_parameters
from cutterdyn.model.expressions import LawError
from cutterdyn.names import PARAMETER_NAMES
from cutterdyn.nonlinear.lyapunov import MultilinearForms, hopf_coefficients
from cutterdyn.parameters import parameter_vector, with_parameters
from cutterdyn.pipeline.config import load_config
from cutterdyn.pipeline.loader import ConfigError
from cutterdyn.pipeline.scenarios import resolve_model_scenario

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "workflow" / "examples" / "pmsm_li2002" / "config.yaml"
SIGMA = 5.46


@pytest.fixture(scope="module")
def li2002():
    return load_config(STUDY)


def test_li2002_origin_has_its_branch_point_at_gamma_1(li2002):
    sc = resolve_model_scenario(li2002, "origin")
    crossings, _ = find_crossings(LinearModel(sc.model), sc.parameters, (0.5, 3.0), 200, x_start=sc.seed)
    assert [c.kind for c in crossings] == ["static"]
    assert_allclose(crossings[0].value, 1.0, rtol=1e-12)
    assert crossings[0].loses_stability


@pytest.mark.parametrize("window, n_grid", [((0.5, 2.0), 400), ((0.5, 1.5), 3), ((1.0, 2.0), 50)])
def test_a_static_crossing_exactly_on_the_grid_is_found_not_called_degenerate(li2002, window, n_grid):
    """On grids that hit gamma = 1 exactly (inside, at the middle of three points, at an end) the
    singular Jacobian there is the crossing itself, not lost precision (its neighbours are well
    conditioned)."""
    sc = resolve_model_scenario(li2002, "origin")
    grid = np.linspace(*window, n_grid)
    assert np.any(grid == 1.0)
    crossings, _ = find_crossings(LinearModel(sc.model), sc.parameters, window, n_grid, x_start=sc.seed)
    assert [c.kind for c in crossings] == ["static"]
    assert_allclose(crossings[0].value, 1.0, rtol=1e-12)


@pytest.mark.parametrize("window", [(1.0, 1.5), (0.5, 1.0), (0.5, 1.5)])
def test_a_hopf_point_at_an_end_of_the_range_is_in_the_range(window):
    """The shifted normal form's Hopf point mu = s = 1 at the range's lower end, its upper end,
    and inside (an end has no neighbour beyond it to bracket the root with)."""
    cfg = load_config(ROOT / "tests" / "config" / "shifted_hopf_study.yaml")
    sc = resolve_model_scenario(cfg, "onset")
    crossings, _ = find_crossings(LinearModel(sc.model), sc.parameters, window, 11, x_start=sc.seed)
    assert [c.kind for c in crossings] == ["hopf"]
    assert_allclose([crossings[0].value, crossings[0].omega0], [1.0, 2.0], rtol=1e-12)


def test_li2002_hopf_point_and_frequency_are_the_analytic_ones_and_subcritical(li2002):
    """At omega = sqrt(gamma - 1) the characteristic polynomial is lambda^3 + (sigma + 2) lambda^2 +
    (sigma + gamma) lambda + 2 sigma (gamma - 1): a Hopf point where (sigma + 2)(sigma + gamma) =
    2 sigma (gamma - 1), i.e. gamma_H = sigma (sigma + 4) / (sigma - 2), with omega0^2 = sigma + gamma_H."""
    sc = resolve_model_scenario(li2002, "nontrivial")
    lm = LinearModel(sc.model)
    crossings, _ = find_crossings(lm, sc.parameters, (2.0, 20.0), 200, x_start=sc.seed)
    hopf = [c for c in crossings if c.kind == "hopf"]
    assert len(hopf) == 1
    gamma_h = SIGMA * (SIGMA + 4) / (SIGMA - 2)
    assert_allclose(hopf[0].value, gamma_h, rtol=1e-12)
    assert_allclose(hopf[0].omega0, math.sqrt(SIGMA + gamma_h), rtol=1e-10)
    w = math.sqrt(gamma_h - 1)
    assert_allclose(hopf[0].equilibrium, [w * w, w, w], rtol=1e-10)
    hc = hopf_coefficients(MultilinearForms(sc.model), np.array(hopf[0].equilibrium),
                           with_parameters(sc.parameters, R=hopf[0].value), hopf[0].omega0)
    assert hc.l1 > 0  # subcritical, as Li et al. find


def test_the_papers_model_written_as_equations_gives_the_built_in_hopf_point():
    """The generic route against the specific one: the printed controlled model's right-hand
    sides as config strings, continued in R, give the built-in model's crossings exactly."""
    from cutterdyn.model.derivation.results import derive_all

    built_in = derive_all().models[("printed", "controlled")]
    values = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
                  kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.0)
    spec = {"states": list(built_in.state_names), "parameters": values,
            "equations": {s: sp.sstr(e) for s, e in zip(built_in.state_names, built_in.rhs)}}
    model = configured_model("paper_printed", spec, "R")
    assert model.parameter_names == PARAMETER_NAMES
    p = configured_parameters(model, values, {}, "test")
    assert_allclose(p, parameter_vector(values))
    ours, _ = find_crossings(LinearModel(model), p, (0.01, 0.2), 200)
    theirs, _ = find_crossings(LinearModel(built_in), parameter_vector(values), (0.01, 0.2), 200)
    assert [c.kind for c in ours] == [c.kind for c in theirs] and ours
    assert_allclose([c.value for c in ours], [c.value for c in theirs], rtol=1e-12)
    assert_allclose([c.omega0 for c in ours], [c.omega0 for c in theirs], rtol=1e-12)


LI = {"states": ["i_d", "i_q", "omega"], "parameters": {"sigma": 5.46, "gamma": 20.0},
      "equations": {"i_d": "-i_d + omega*i_q", "i_q": "-i_q - omega*i_d + gamma*omega",
                    "omega": "sigma*(i_q - omega)"}}


@pytest.mark.parametrize("change, key, words", [
    ({"equations": {**LI["equations"], "omega": "sigma*(i_q - omeg)"}}, "models.m.equations.omega", "unknown symbol 'omeg'"),
    ({"equations": {k: v for k, v in LI["equations"].items() if k != "i_q"}}, "models.m.equations", "'i_q' has no equation"),
    ({"equations": {**LI["equations"], "theta": "omega"}}, "models.m.equations.theta", "an equation for no state"),
    ({"equations": {**LI["equations"], "omega": "sigma*(Abs(i_q) - omega)"}}, "models.m.equations.omega", "not smooth"),
    ({"parameters": {"sigma": 5.46, "omega": 1.0}}, "models.m.parameters.omega", "also a state"),
    ({"states": ["i_d", "i_q", "i_q"]}, "models.m.states", "twice"),
    ({"states": ["i_d", "i_q", "lambda"]}, "models.m.states[2]", "Python keyword"),
])
def test_bad_model_equations_are_one_line_naming_the_key(change, key, words):
    with pytest.raises(LawError) as err:
        configured_model("m", {**LI, **change}, "gamma")
    assert err.value.key == key and words in str(err.value) and "\n" not in str(err.value)


def _write(tmp_path, **scenario):
    cfg = {"models": {"m": LI}, "scenarios": {"s": {"model": "m", **scenario}},
           "run": {"scenarios": ["s"], "variants": ["derived"]}}
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


@pytest.mark.parametrize("scenario, key", [
    ({"model": "n"}, "scenarios.s.model"),
    ({"continuation_parameter": "gama"}, "scenarios.s.continuation_parameter"),
    ({"parameters": {"beta": 1.0}}, "scenarios.s.parameters.beta"),
    ({"equilibrium_seed": [0.0, 0.0]}, "scenarios.s.equilibrium_seed"),
    ({"gains": ["Kn"]}, "scenarios.s.gains[0]"),
    ({"load": "omega"}, "scenarios.s.load"),
])
def test_bad_study_scenarios_are_config_errors_naming_the_key(tmp_path, scenario, key):
    with pytest.raises(ConfigError) as err:
        load_config(_write(tmp_path, **scenario))
    assert str(err.value).startswith(f"config error: {key}")


def test_the_cli_analyses_a_configured_model_and_says_value(capsys):
    assert main(["lyapunov", "--config", str(STUDY), "--scenario", "nontrivial", "--over-range", "2", "20"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["parameter"] == "gamma" and [h["criticality"] for h in out["hopf"]] == ["subcritical"]
    assert_allclose(out["hopf"][0]["value"], SIGMA * (SIGMA + 4) / (SIGMA - 2), rtol=1e-12)
    # Held at gamma = 14, sigma has no Hopf point (sigma^2 - 10 sigma + 28 > 0 for every sigma).
    assert main(["hopf", "--config", str(STUDY), "--scenario", "nontrivial", "--over", "sigma",
                 "--over-range", "3", "10", "--set", "gamma=14"]) == 0
    assert json.loads(capsys.readouterr().out) == {"parameter": "sigma", "crossings": []}


@pytest.mark.parametrize("argv, words", [
    (["hopf", "--scenario", "nontrivial"], "--over-range"),
    (["hopf", "--scenario", "nontrivial", "--over-range", "2", "20", "--variant", "printed"], "--variant"),
    (["hopf", "--scenario", "nontrivial", "--over", "gama", "--over-range", "2", "20"], "--over"),
    (["continue", "--scenario", "nontrivial", "--R-range", "0.01", "0.2"], "--R-range"),
    (["chart", "--scenario", "nontrivial", "--over-range", "8", "20", "--y", "gamma"], "config error: --y = 'gamma'"),
    (["chart", "--scenario", "nontrivial", "--over-range", "8", "20", "--y", "sigma", "--held", "sigma"],
     "config error: --held = 'sigma'"),
])
def test_the_cli_refuses_what_a_configured_model_cannot_take_in_one_line(capsys, argv, words):
    assert main(argv[:1] + ["--config", str(STUDY)] + argv[1:]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and "\n" not in err


@pytest.mark.slow
def test_a_run_of_the_papers_scenarios_and_a_configured_ones_schedules_both(tmp_path):
    """Mixed with the paper's scenarios, a configured one gets its study's jobs beside the paper's
    (each kind its own report); the paper report's scenario is the first of the paper's."""
    import subprocess
    import sys

    cfg = yaml.safe_load(STUDY.read_text())
    cfg["run"] = {"scenarios": ["origin", "nontrivial", "stated"], "variants": ["derived"], "claims_scenario": "stated"}
    mixed = tmp_path / "mixed.yaml"
    mixed.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([sys.executable, "-m", "snakemake", "-n", "-d", str(tmp_path), "-s", str(ROOT / "Snakefile"),
                        "--configfile", str(mixed)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    import re

    jobs, rule, wild = set(), None, None
    for ln in r.stdout.splitlines() + ["rule end:"]:
        m = re.match(r"(?:local)?rule (\w+):", ln)
        if m:
            if rule:
                jobs.add((rule, wild))
            rule, wild = m.group(1), None
        elif rule and "wildcards:" in ln and "scenario=" in ln:
            wild = ln.split("scenario=")[1].split(",")[0].strip()
    assert {("stability", "stated"), ("report", None), ("scenario_analysis", "origin"), ("model_report", None)} <= jobs
    assert {w for j, w in jobs if j == "stability"} == {"stated"}
    assert {w for j, w in jobs if j == "scenario_analysis"} == {"origin", "nontrivial"}
    from cutterdyn.pipeline.selection import claims_scenario, detail_scenarios

    assert claims_scenario({**cfg, "run": {"scenarios": ["origin", "stated"]}}) == "stated"
    assert detail_scenarios({**cfg, "run": {"scenarios": ["origin", "stated"], "detail": "all"}}) == ["stated"]
    assert "Traceback" not in r.stderr


@pytest.mark.slow
def test_continue_follows_a_configured_model_and_auto_finds_the_same_hopf_point(capsys):
    """``cutterdyn continue`` on Li et al.'s model in gamma: the Hopf point of the nontrivial
    equilibrium by both engines (AUTO's located to its EPSS, 1e-8), the cycles' amplitude in the
    measured state omega, and the unstable family heading down in gamma from the subcritical point."""
    from cutterdyn.bifurcation.auto.runner import AutoRunner

    argv = ["continue", "--config", str(STUDY), "--scenario", "nontrivial", "--over-range", "2", "20"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert (out["parameter"], out["measured_state"]) == ("gamma", "omega")
    gamma_h = SIGMA * (SIGMA + 4) / (SIGMA - 2)
    hb = [p for p in out["special_points"] if p["type"] == "HB"]
    assert len(hb) == 1 and abs(hb[0]["value"] - gamma_h) < 1e-10 * gamma_h
    po = next(b for b in out["branches"] if b["branch"] == "PO1")
    assert abs(po["from"] - gamma_h) < 1e-10 * gamma_h
    if AutoRunner().reason:
        pytest.skip(AutoRunner().reason)
    assert main(argv + ["--engine", "auto"]) == 0
    auto = json.loads(capsys.readouterr().out)
    hb = [p for p in auto["special_points"] if p["type"] == "HB"]
    assert len(hb) == 1 and abs(hb[0]["value"] - gamma_h) < 1e-8 * gamma_h


def test_a_measured_state_that_is_no_state_is_one_line():
    with pytest.raises(LawError) as err:
        configured_model("m", {**LI, "measured_state": "theta"}, "gamma")
    assert err.value.key == "models.m.measured_state" and "no state" in str(err.value)


def test_a_studys_diagram_names_its_measured_states_unit_where_the_model_gives_it():
    """The diagram's axes: the continued parameter, and the measured state's amplitude with its
    unit from ``units`` (none without)."""
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    config = load_config(ROOT / "tests" / "config" / "shifted_hopf_study.yaml")
    labels = []
    for units in ({}, {"u": "m", "v": "m/s"}):
        config["models"]["shifted"]["units"] = units
        panel = analyse_scenario(config, "onset", [], None)[3]
        labels.append((panel["parameter"], panel["xlabel"], panel["ylabel"]))
    assert labels == [("mu", "mu", "amplitude of u"), ("mu", "mu", "amplitude of u [m]")]


def test_a_model_of_large_equations_is_analysed_numerically_and_finds_its_hopf_point():
    """The Hopf normal form times g = 2 + sum_k exp(sin(k x) cos(k y))/k (535 operations in its
    Jacobian): no symbolic characteristic polynomial is formed (past SYMBOLIC_CHARPOLY_OPS its
    expansion blows up: AUTO's demo pla had not finished in 10 min), and the crossing from the
    numeric Jacobian is where the closed form puts it, mu = 0 with omega0 = g(0) w."""
    from cutterdyn.model.spec import SYMBOLIC_CHARPOLY_OPS

    g = "(2 + " + " + ".join(f"exp(sin({k}*x)*cos({k}*y))/{k}" for k in range(1, 7)) + ")"
    model = configured_model("big", {"states": ["x", "y"], "parameters": {"mu": -0.5, "w": 1.5}, "equations": {
        "x": f"{g}*(mu*x - w*y - x*(x**2 + y**2))", "y": f"{g}*(w*x + mu*y - y*(x**2 + y**2))"}})
    assert sum(sp.count_ops(e) for e in model.jacobian()) > SYMBOLIC_CHARPOLY_OPS
    lm = LinearModel(model)
    assert model.charpoly is None and lm.numeric_charpoly
    (c,) = find_crossings(lm, np.array([-0.5, 1.5]), (-0.5, 0.5), 100, x_start=np.zeros(2))[0]
    assert c.kind == "hopf"
    assert_allclose([c.value, c.omega0], [0.0, (2 + sum(1 / k for k in range(1, 7))) * 1.5], atol=1e-10)


def test_a_fold_of_the_equilibrium_in_the_range_leaves_the_crossings_below_it_and_the_picture_past_it():
    """x' = x - x^3 - mu folds at mu = 2/(3 sqrt 3): the scan along mu from the seed's branch (x > 1/sqrt 3)
    has nothing to follow past it (it raised, and the study's job failed); its crossings are those
    below, a warning says where, and the picture's arclength branch turns at the fold, located where
    the closed form puts it."""
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    config = {"models": {"s": {"states": ["x", "y"], "parameters": {"mu": -1.0},
                               "equations": {"x": "x - x**3 - mu", "y": "-y"}}},
              "scenarios": {"fold": {"model": "s", "continuation_parameter": "mu", "range": [-1.0, 1.0],
                                     "equilibrium_seed": [1.3, 0.0]}},
              "run": {"scenarios": ["fold"]}}
    analysis, special, _, _ = analyse_scenario(config, "fold", [], None)
    fold = 2 / (3 * np.sqrt(3))
    (warning,) = [w for w in analysis["warnings"] if "lost" in w]
    lost = float(warning.split("lost at mu = ")[1].split()[0])
    assert fold < lost < fold + 0.01, warning
    assert "its crossings are those in [-1, " in warning and "past it" in warning
    assert_allclose(float(warning.split("folds back at mu = ")[1].split(")")[0]), fold, atol=1e-9)
    assert [c["kind"] for c in analysis["crossings"]] == []
    lp = [r for r in special if r["type"] == "LP"]
    assert lp and all(abs(abs(r["mu"]) - fold) < 1e-8 for r in lp), lp


def test_a_seed_given_inside_the_range_is_followed_through_a_fold_to_its_lower_end():
    """x' = x - x^3 - mu seeded at x = 0 given at mu = 0 (the branch's middle sheet): followed from
    there, through the fold at mu = 2/(3 sqrt 3), to mu = -1 it is the root of x^3 - x - 1 = 0, and the
    study is the one seeded there; a seed whose branch never reaches the lower end (x' = mu - x^2
    folds at 0) or given outside the range is an error naming the key."""
    from cutterdyn.linear.equilibria import EquilibriumError
    from cutterdyn.pipeline.scenarios import resolve_model_scenario
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    def config(equation, seed, **at):
        return {"models": {"s": {"states": ["x", "y"], "parameters": {"mu": -1.0},
                                 "equations": {"x": equation, "y": "-y"}}},
                "scenarios": {"s": {"model": "s", "continuation_parameter": "mu", "range": [-1.0, 1.0],
                                    "equilibrium_seed": seed, **at}}, "run": {"scenarios": ["s"]}}

    inside = config("x - x**3 - mu", [0.0, 0.0], equilibrium_seed_at=0.0)
    sc = resolve_model_scenario(inside, "s")
    (x,) = sc.equilibrium_seeds(sc.parameters, -1.0)
    assert_allclose(x, [np.roots([1.0, 0.0, -1.0, -1.0]).real.max(), 0.0], atol=1e-12)
    got = analyse_scenario(inside, "s", [], None)
    want = analyse_scenario(config("x - x**3 - mu", [1.3, 0.0]), "s", [], None)
    assert got[0]["warnings"] == want[0]["warnings"] and got[0]["crossings"] == want[0]["crossings"]
    assert_allclose([r["mu"] for r in got[1]], [r["mu"] for r in want[1]], rtol=1e-12)
    sc = resolve_model_scenario(config("mu - x**2", [0.7, 0.0], equilibrium_seed_at=0.5), "s")
    with pytest.raises(EquilibriumError, match=r"scenarios.s.equilibrium_seed at mu = 0.5 does not reach mu = -1"):
        sc.equilibrium_seeds(sc.parameters, -1.0)
    with pytest.raises(ConfigError, match=r"scenarios.s.equilibrium_seed_at.*outside the scenario's range"):
        resolve_model_scenario(config("mu - x**2", [0.7, 0.0], equilibrium_seed_at=2.0), "s")


def test_a_studys_continuation_section_sets_its_cycle_continuation():
    """A study's picture takes the config's ``continuation`` settings, as the paper's does: a step
    budget of 5 ends the Hopf normal form's family of r^2 = mu (it went on to the range's end)."""
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    config = {"models": {"h": {"states": ["x", "y"], "parameters": {"mu": -0.5},
                               "equations": {"x": "mu*x - y - x*(x**2 + y**2)", "y": "x + mu*y - y*(x**2 + y**2)"}}},
              "scenarios": {"h": {"model": "h", "continuation_parameter": "mu", "range": [-0.5, 1.0],
                                  "equilibrium_seed": [0.0, 0.0]}}, "run": {"scenarios": ["h"]}}
    ends = {b["branch"]: b["end"] for b in analyse_scenario(config, "h", [], None)[0]["branches"]}
    assert ends["PO1"] == "left the mu range"
    ends = {b["branch"]: b for b in analyse_scenario({**config, "continuation": {"max_steps": 5}}, "h", [], None)[0]["branches"]}
    assert ends["PO1"]["end"] == "incomplete: max_steps = 5 reached" and ends["PO1"]["n_points"] == 5


def test_a_unit_of_no_state_or_not_a_string_is_one_line_naming_it():
    """The config check, as a user meets it: ``units`` naming no state, or an empty unit."""
    from cutterdyn.pipeline.config import validate_config

    config = load_config(ROOT / "workflow" / "examples" / "lorenz" / "config.yaml")
    for units, key, why in (({"x": "m", "theta": "rad"}, "models.lorenz.units.theta", "a unit of no state"),
                            ({"x": ""}, "models.lorenz.units.x", "")):
        config["models"]["lorenz"]["units"] = units
        with pytest.raises(ConfigError) as err:
            validate_config(config)
        assert key in str(err.value) and why in str(err.value) and "\n" not in str(err.value)


@pytest.mark.slow
def test_the_auto_cross_check_of_a_configured_model_agrees_at_its_hopf_point(li2002):
    """The continuation's cross-check rows on Li et al.'s model: the Hopf point, its frequency
    and the start of its cycle family agree with AUTO's (its steps scaled to the gamma range)."""
    from cutterdyn.bifurcation.auto.runner import AutoRunner
    from cutterdyn.bifurcation.crosscheck import crosscheck_rows
    from cutterdyn.bifurcation.picture import bifurcation_picture
    from cutterdyn.linear.numeric import linear_model
    from cutterdyn.nonlinear.lyapunov import multilinear_forms

    runner = AutoRunner()
    if runner.reason:
        pytest.skip(runner.reason)
    sc = resolve_model_scenario(li2002, "nontrivial")
    lm = linear_model(sc.model)
    x = lm.newton(sc.seed, with_parameters(sc.parameters, R=2.0))
    pic = bifurcation_picture(lm, multilinear_forms(sc.model), sc.parameters, (2.0, 20.0), seeds=[x])
    rows = crosscheck_rows(pic, sc.model, sc.parameters, (2.0, 20.0), {"variant": "li", "tag": "li"}, runner, step=18 / 0.19)
    hopf = [r for r in rows if r["quantity"].startswith("HB")]
    assert len(hopf) == 2 and all(r["verdict"] == "agree" and r["rel_diff"] < 1e-8 for r in hopf)
    start = [r for r in rows if r["branch"].endswith("PO1")][:2]
    assert start and all(r["verdict"] == "agree" for r in start)


@pytest.mark.slow
def test_the_gear_drive_tends_to_the_papers_two_inertia_drive():
    """Worked example 2 by its equations: the paper's printed controlled drive with a gear wheel
    (Jg) and a second shaft (K2, C2) through a ratio n. As Jg -> 0 and K2 -> infinity with n = 1
    (the fast mode damped at a ratio of 0.5) its Hopf point R0* tends to the paper model's, at the
    same parameters; the static crossing, which the shaft does not move, stays where it is."""
    from cutterdyn.model.derivation.results import derive_all

    cfg = load_config(ROOT / "workflow" / "examples" / "gear_drive" / "config.yaml")
    spec = cfg["models"]["gear_drive"]
    base = {k: v for k, v in spec["parameters"].items() if k in PARAMETER_NAMES}
    paper, _ = find_crossings(LinearModel(derive_all().models[("printed", "controlled")]),
                              parameter_vector({**dict.fromkeys(PARAMETER_NAMES, 0.0), **base}), (0.01, 0.2), 200)
    r_paper = max(c.value for c in paper if c.kind == "hopf")
    static = [c.value for c in paper if c.kind == "static"]
    errors = []
    for eps in (1e-1, 1e-2, 1e-3):
        jg, k2 = eps * base["J1"], base["K"] / eps
        c2 = math.sqrt(k2 * jg * base["J2"] / (jg + base["J2"]))  # 2 * 0.5 * sqrt(K2 * reduced inertia)
        model = configured_model("gear_drive", spec, "R")
        p = configured_parameters(model, spec["parameters"], {"Jg": jg, "K2": k2, "C2": c2, "n": 1.0}, "test")
        ours, _ = find_crossings(LinearModel(model), p, (0.01, 0.2), 200)
        errors.append(abs(max(c.value for c in ours if c.kind == "hopf") - r_paper) / r_paper)
        assert_allclose([c.value for c in ours if c.kind == "static"], static, rtol=1e-12)
    assert errors[0] > errors[1] > errors[2] and errors[2] < 5e-3, errors


def test_a_study_needs_no_model_variants_but_the_papers_run_does(tmp_path):
    cfg = yaml.safe_load(STUDY.read_text())
    assert "variants" not in cfg["run"] and load_config(STUDY)["run"]["scenarios"] == ["origin", "nontrivial"]
    paper = yaml.safe_load((ROOT / "config.yaml").read_text())
    del paper["run"]["variants"]
    path = tmp_path / "paper.yaml"
    path.write_text(yaml.safe_dump(paper))
    with pytest.raises(ConfigError, match=r"^config error: run.variants: required"):
        load_config(path)


@pytest.mark.slow
def test_the_chart_of_a_configured_model_puts_its_bautin_point_where_l1_vanishes(capsys):
    """The design chart over a configured model's (R, Kn), Kc held: its Bautin point, located on
    the Hopf curve by the codimension-two continuation, against the root of l1(Kn) at the Hopf
    point, which Kn (a cubic gain at the origin) does not move: l1 is affine in Kn there."""
    gear = ROOT / "workflow" / "examples" / "gear_drive" / "config.yaml"
    assert main(["chart", "--config", str(gear), "--scenario", "gear_energies", "--over-range", "0.01", "0.2",
                 "--y", "Kn", "--y-range", "-0.2", "0.1", "--n-y", "2", "--held", "Kc"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["parameter"] == "R" and out["y"] == "Kn" and out["held"] == {"Kc": 1.5}
    (b,) = out["bautin"]
    sc = resolve_model_scenario(load_config(gear), "gear_energies")
    forms, lm = MultilinearForms(sc.model), LinearModel(sc.model)
    crossing = [c for c in find_crossings(lm, sc.parameters, (0.01, 0.2), 200, x_start=sc.seed)[0] if c.kind == "hopf"][0]
    names = sc.model.parameter_names
    l1 = []
    for kn in (-0.1, 0.1):
        p = np.array(sc.parameters)
        p[names.index("Kn")], p[0] = kn, crossing.value
        l1.append(hopf_coefficients(forms, np.array(crossing.equilibrium), p, crossing.omega0).l1)
    root = -0.1 + 0.2 * l1[0] / (l1[0] - l1[1])
    assert_allclose(b["Kn"], root, rtol=1e-6)
    assert_allclose(b["R"], crossing.value, rtol=1e-9)


def test_the_normal_form_of_a_configured_model_agrees_with_c1_transversality_and_the_cycles(li2002):
    """Li et al.'s Hopf point: the multiple-scales normal form (eqs (33)-(63), every number the
    model's) against Kuznetsov's c1 in the same normalization, its linear term against the
    crossing's dRe, and its predicted cycle against the continued one near the Hopf point."""
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    analysis, special, _, panel = analyse_scenario(li2002, "nontrivial", [], None)
    (hopf,) = [c for c in analysis["crossings"] if c["kind"] == "hopf"]
    # Its special points in the model's own names: no gains, no R, no omega1.
    name, amp = analysis["parameter"], f"amplitude_{analysis['measured_state']}"
    assert name != "R" and all(set(r) == {"model", "branch", "type", name, amp, "period", "note"} for r in special)
    assert_allclose([r[name] for r in special if r["type"] == "HB"], [hopf["value"]], rtol=1e-9)
    assert (panel["parameter"], panel["xlabel"], panel["ylabel"]) == (name, name, f"amplitude of {analysis['measured_state']}")
    assert [b["kind"] for b in panel["branches"]].count("cycle") == len(analysis["branches"]) - sum(
        1 for b in analysis["branches"] if b["branch"].startswith("EQ"))
    nf = hopf["normal_form"]
    assert_allclose([nf["a"], nf["b"]], [nf["a_from_c1"], nf["b_from_c1"]], rtol=1e-10)
    sc = resolve_model_scenario(li2002, "nontrivial")
    (c,) = [c for c in find_crossings(LinearModel(sc.model), sc.parameters, (8.0, 20.0), 200, x_start=sc.seed)[0]
            if c.kind == "hopf"]
    assert_allclose(nf["delta_r"], c.dRe, rtol=1e-8)
    check = nf["cycle_check"]
    assert check is not None and check["R"] < hopf["value"]  # subcritical: the cycles lie below
    assert_allclose(check["predicted"], check["continued"], rtol=2e-2)


@pytest.mark.slow
def test_a_family_ending_homoclinic_is_cross_checked_to_its_end():
    """Lorenz from C+ in r over [2, 30] (the issue's own study): the family from the Hopf point
    24.7368 ends at the homoclinic orbit r = 13.92656, where single shooting cannot converge; its
    end is compared with AUTO-07p's end instead of left not_run, and every row agrees."""
    from cutterdyn.bifurcation.auto.runner import AutoRunner
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    runner = AutoRunner()
    if runner.reason:
        pytest.skip(runner.reason)
    config = {"models": {"lorenz": {"states": ["x", "y", "z"], "measured_state": "x",
                                    "parameters": {"sigma": 10.0, "r": 2.0, "b": 8.0 / 3.0},
                                    "equations": {"x": "sigma*(y - x)", "y": "r*x - y - x*z", "z": "x*y - b*z"}}},
              "scenarios": {"cplus": {"model": "lorenz", "continuation_parameter": "r", "range": [2.0, 30.0],
                                      "equilibrium_seed": [math.sqrt(8 / 3), math.sqrt(8 / 3), 1.0]}}}
    analysis, _, rows, _ = analyse_scenario(config, "cplus", [], runner)
    assert any("homoclinic orbit at r = 13.9265" in b["end"] for b in analysis["branches"])
    ends = [r for r in rows if r["quantity"] == "r at the end"]
    assert len(ends) == 1 and abs(ends[0]["cutterdyn"] - 13.92655744) < 1e-6
    assert rows and all(r["verdict"] == "agree" for r in rows), [r for r in rows if r["verdict"] != "agree"]


def _hopf_with_a_chain(n_chain: int) -> dict:
    """The Hopf normal form in (u, v), onset at mu = 1, omega0 = 2, l1 = -1, beside a stable
    chain x_i' = -(1 + 0.1 i) x_i + 0.1 x_{i-1} driven by u (issue 47's growing model)."""
    eqs = {"u": "(mu - 1)*u - 2*v - u*(u**2 + v**2)", "v": "2*u + (mu - 1)*v - v*(u**2 + v**2)"}
    prev = "u"
    for i in range(1, n_chain + 1):
        eqs[f"x{i}"] = f"-(1 + {0.1 * i:g})*x{i} + 0.1*{prev}"
        prev = f"x{i}"
    return {"models": {"m": {"states": list(eqs), "parameters": {"mu": 0.5}, "equations": eqs}},
            "scenarios": {"s": {"model": "m", "continuation_parameter": "mu", "range": [0.5, 2.1],
                                "equilibrium_seed": [0.0] * len(eqs)}},
            "run": {"scenarios": ["s"]}}


@pytest.mark.parametrize("n_chain", [8, 24])
def test_a_hopf_point_is_found_to_1e_12_however_many_states_the_model_has(n_chain):
    """Past 8 states the characteristic polynomial is not formed symbolically: the crossings come
    from the numeric Jacobian's eigenvalues (24, 26, 32 and 40 states found none before)."""
    from cutterdyn.pipeline.config import validate_config

    cfg = validate_config(_hopf_with_a_chain(n_chain))
    sc = resolve_model_scenario(cfg, "s")
    assert len(sc.model.state_names) == n_chain + 2
    assert (sc.model.charpoly is None) == (n_chain + 2 > 8)
    crossings, _ = find_crossings(LinearModel(sc.model), sc.parameters, (0.5, 2.1), 400, x_start=sc.seed)
    (c,) = crossings
    assert c.kind == "hopf"
    assert_allclose([c.value, c.omega0], [1.0, 2.0], rtol=1e-12)
    assert c.loses_stability and c.dRe > 0  # the pair leaves the left half plane as mu grows, the rest stable


def test_the_eigenvalue_route_and_the_hurwitz_route_give_one_hopf_point():
    """Two methods on one 10-state model: the numeric route (eigenvalue count, the crossing
    eigenvalue's real part) and the symbolic characteristic polynomial's Hurwitz determinant."""
    from cutterdyn.pipeline.config import validate_config

    sc = resolve_model_scenario(validate_config(_hopf_with_a_chain(8)), "s")
    numeric = LinearModel(sc.model)
    symbolic = LinearModel(sc.model.with_charpoly())
    assert numeric.numeric_charpoly and not symbolic.numeric_charpoly
    (a,), _ = find_crossings(numeric, sc.parameters, (0.5, 2.1), 200, x_start=sc.seed)
    (b,), _ = find_crossings(symbolic, sc.parameters, (0.5, 2.1), 200, x_start=sc.seed)
    assert_allclose([a.value, a.omega0, a.dRe], [b.value, b.omega0, b.dRe], rtol=1e-10)
    assert (a.kind, a.loses_stability) == (b.kind, b.loses_stability)


@pytest.mark.parametrize("onset, window", [(1.0, (0.5, 2.0)), (0.0, (-1.0, 1.0))])
def test_a_one_state_model_has_its_static_crossing_only(onset, window):
    """x' = (mu - s) x - x^3: a pitchfork at mu = s, where the eigenvalue mu - s crosses with
    d lambda / d mu = 1, and no Hopf point to look for (issue 47: an extra unresolved crossing with
    NaN fields; a crossing at mu = 0 divided by a zero step)."""
    from cutterdyn.pipeline.config import validate_config

    cfg = validate_config({"models": {"one": {"states": ["x"], "parameters": {"mu": window[0], "s": onset},
                                              "equations": {"x": "(mu - s)*x - x**3"}}},
                           "scenarios": {"s": {"model": "one", "continuation_parameter": "mu", "range": list(window),
                                               "equilibrium_seed": [0.0]}},
                           "run": {"scenarios": ["s"]}})
    sc = resolve_model_scenario(cfg, "s")
    crossings, _ = find_crossings(LinearModel(sc.model), sc.parameters, window, 200, x_start=sc.seed)
    assert [(c.kind, c.value) for c in crossings] == [("static", pytest.approx(onset, rel=1e-12, abs=1e-12))]
    assert_allclose(crossings[0].dRe, 1.0, rtol=1e-6)


def test_a_model_undefined_at_its_seed_is_one_line_not_a_traceback(tmp_path, capsys):
    """u' = ... + 0.01/u seeded at u = 0, where Python's float division raises: the seed is no
    equilibrium, and the CLI says so in one line (issue 47)."""
    cfg = {"models": {"b": {"states": ["u", "v"], "parameters": {"mu": 0.5, "w": 2.0},
                            "equations": {"u": "(mu - 1)*u - w*v - u*(u**2 + v**2) + 0.01/u",
                                          "v": "w*u + (mu - 1)*v - v*(u**2 + v**2)"}}},
           "scenarios": {"s": {"model": "b", "continuation_parameter": "mu", "range": [0.5, 2.1],
                               "equilibrium_seed": [0.0, 0.0]}},
           "run": {"scenarios": ["s"]}}
    path = tmp_path / "inv.yaml"
    path.write_text(yaml.safe_dump(cfg))
    assert main(["hopf", "--config", str(path), "--scenario", "s", "--over-range", "0.5", "2.1"]) == 1
    err = capsys.readouterr().err
    assert err == "no result: no equilibrium near scenarios.s.equilibrium_seed at mu = 0.5\n", err


def test_a_stiff_models_slow_hopf_pair_is_found_by_the_scan_and_the_continuation():
    """B's Hopf point (mu = 1, omega0 = 2, l1 = -1) with time slowed by 1e6, beside a state
    z' = -1e6 z + u^2 (cond J ~ 1e12): the pair 2e-6 i counts as a pair against its own modulus,
    not the fastest eigenvalue's (issue 47: 'crossings: []'). Slowing time keeps l1 (c1 and
    omega0 scale alike)."""
    from cutterdyn.bifurcation.picture import equilibrium_picture
    from cutterdyn.nonlinear.lyapunov import crossing_records, multilinear_forms
    from cutterdyn.pipeline.config import validate_config

    cfg = validate_config({"models": {"s3": {"states": ["u", "v", "z"], "parameters": {"mu": 0.5, "w": 2.0},
                                             "equations": {"u": "1e-6*((mu - 1)*u - w*v - u*(u**2 + v**2))",
                                                           "v": "1e-6*(w*u + (mu - 1)*v - v*(u**2 + v**2))",
                                                           "z": "-1e6*z + u**2"}}},
                           "scenarios": {"s": {"model": "s3", "continuation_parameter": "mu", "range": [0.5, 2.1],
                                               "equilibrium_seed": [0.0, 0.0, 0.0]}},
                           "run": {"scenarios": ["s"]}})
    sc = resolve_model_scenario(cfg, "s")
    lm = LinearModel(sc.model)
    crossings, _ = find_crossings(lm, sc.parameters, (0.5, 2.1), 200, x_start=sc.seed)
    (row,) = crossing_records(crossings, multilinear_forms(sc.model), sc.parameters)
    assert row["kind"] == "hopf"
    assert_allclose([row["value"], row["omega0"], row["l1"]], [1.0, 2e-6, -1.0], rtol=1e-8)
    branches = equilibrium_picture(lm, sc.parameters, (0.5, 2.1), seeds=[sc.seed])
    (hb,) = [p for b in branches for p in b.special if p.type == "HB"]
    assert_allclose([hb.R, hb.data["omega0"]], [1.0, 2e-6], rtol=1e-6)


def test_names_sympy_would_decorate_are_typeset_as_written():
    """A state u__2 and a parameter uabs (issue 47: typeset as u² and |u|) are set as written, in
    the model's record and its typeset state equation; the paper's names print as before."""
    from cutterdyn.model.symbols import latex_name
    from cutterdyn.report.equations import render_equation, state_equation

    assert (latex_name("u__2"), latex_name("uabs"), latex_name("xhat")) == (
        r"\mathrm{u\_\_2}", r"\mathrm{uabs}", r"\mathrm{xhat}")
    assert (latex_name("omega1"), latex_name("psi_f"), latex_name("I_q")) == (r"\omega_{1}", r"\psi_{f}", "I_{q}")
    model = configured_model("m", {"states": ["u__2", "v"], "parameters": {"uabs": 1.0},
                                   "equations": {"u__2": "uabs*v", "v": "-u__2"}})
    rec = model.to_dict()["latex"]
    assert rec == [r"\mathrm{uabs} v", r"- \mathrm{u\_\_2}"], rec
    svg = render_equation(state_equation("u__2", rec[0]))
    assert svg.startswith("<svg") and "u\\_\\_2" in svg


def test_a_configured_models_notes_name_its_own_parameter():
    """Li et al.'s model continued in gamma: the branches' origins and ends, and the lost
    equilibrium's error, name gamma, not the paper's R (issue 45)."""
    from cutterdyn.bifurcation.picture import equilibrium_picture
    from cutterdyn.linear.equilibria import EquilibriumError, follow_equilibrium

    sc = resolve_model_scenario(load_config(STUDY), "nontrivial")
    lm = LinearModel(sc.model)
    assert lm.continued == "gamma"
    branches = equilibrium_picture(lm, sc.parameters, (8.0, 20.0))
    assert branches and all(b.origin == "equilibrium found at gamma = 8" and b.end == "left the gamma range"
                            for b in branches)
    with pytest.raises(EquilibriumError, match=r"lost at gamma = "):
        follow_equilibrium(lm, sc.parameters, np.array([8.0, float("nan")]), np.ones(3))


def test_an_equilibrium_where_the_model_is_undefined_is_one_line_naming_it():
    """u'' = -(u + 1)(1 + mu)/u - u', its branch u = -1, started at the pole u = 0 of the
    equation: the follower says where the model is undefined (it raised SVD's LinAlgError)."""
    from cutterdyn.linear.equilibria import EquilibriumError, follow_equilibrium

    model = configured_model("pole", {"states": ["u", "v"], "parameters": {"mu": 0.5},
                                      "equations": {"u": "v", "v": "-(u + 1)*(1 + mu)/u - v"}})
    lm = LinearModel(model)
    with pytest.raises(EquilibriumError, match=r"undefined at the equilibrium \(0, 0\) at mu = 0\.5: its "
                                               r"Jacobian is not finite"):
        follow_equilibrium(lm, np.array([0.5]), np.linspace(0.5, 1.0, 5), np.zeros(2))
    # Away from the pole the branch u = -1 is followed.
    X = follow_equilibrium(lm, np.array([0.5]), np.linspace(0.5, 1.0, 5), np.array([-1.0, 0.0]))
    assert_allclose(X, np.tile([-1.0, 0.0], (5, 1)), atol=1e-12)


def test_a_configured_models_equilibria_are_searched_on_its_diagonal_whatever_its_states_are_named():
    """States named like the paper's speeds do not make a model the paper's drive: its
    equilibrium at omega1 = 600, beyond the paper's speed window of +-500, is found (the
    paper's search axes and window dropped it)."""
    from cutterdyn.linear.equilibria import find_equilibria

    model = configured_model("speeds", {"states": ["I", "omega1", "omega2"], "parameters": {"mu": 600.0},
                                        "equations": {"I": "-I", "omega1": "mu - omega1", "omega2": "omega1 - omega2"}})
    assert model.search_axes == ((0, 1, 2), False)
    (x,) = find_equilibria(LinearModel(model), np.array([600.0]))
    assert_allclose(x, [0.0, 600.0, 600.0], atol=1e-9)
