"""Config validation: every bad input gets one line naming the key and the value."""

import copy
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from cutterdyn.pipeline.loader import ConfigError, check_finite, load_yaml
from cutterdyn.pipeline.config import apply_overrides, load_config, validate_config
from cutterdyn.cli import parse_assignment
from cutterdyn.pipeline.scenarios import resolve_scenario
from cutterdyn.model.symbols import PARAMETER_NAMES

ROOT = Path(__file__).resolve().parents[1]
BASE = yaml.safe_load((ROOT / "config.yaml").read_text())


def _param(cfg, name, value):
    cfg["scenarios"]["stated"]["parameters"][name] = value


BAD_CASES = {
    "nan_parameter": (lambda c: _param(c, "K", float("nan")), "scenarios.stated.parameters.K", "must be a finite"),
    "inf_span": (lambda c: c["simulation"].__setitem__("t_end", float("inf")), "simulation.t_end", "finite"),
    "nan_initial_condition": (lambda c: c["simulation"]["cases"]["fig3"].__setitem__("x0", float("nan")),
                              "simulation.cases.fig3.x0", "finite"),
    "nan_range": (lambda c: c["simulation"]["chi_sweep"].__setitem__("range", [float("nan"), 1.0]),
                  "simulation.chi_sweep.range[0]", "finite"),
    "nan_gain": (lambda c: c["stability"].__setitem__("Kc", [0.0, float("inf")]), "stability.Kc[1]", "finite"),
    "huge_sweep": (lambda c: c["simulation"]["chi_sweep"].__setitem__("n", 10**9), "simulation.chi_sweep.n",
                   "must be <= 10000"),
    "huge_span": (lambda c: c["simulation"].__setitem__("t_end", 1e9), "simulation.t_end", "must be <= 100000"),
    "unphysical_R_window": (lambda c: c["stability"].__setitem__("R_range", [0.01, 1e300]), "stability.R_range",
                            "<= 100 ohm"),
    "negative_mutual_inductance": (lambda c: _param(c, "H", -0.01), "scenarios.stated.parameters.H",
                                   "positive definite"),
    "negative_resistance": (lambda c: _param(c, "R", -0.1), "scenarios.stated.parameters.R", "-0.1"),
    "zero_resistance": (lambda c: _param(c, "R", 0), "scenarios.stated.parameters.R", "0"),
    "zero_inductance": (lambda c: _param(c, "L", 0.0), "scenarios.stated.parameters.L", "0.0"),
    "negative_inertia": (lambda c: _param(c, "J2", -100), "scenarios.stated.parameters.J2", "-100"),
    "string_for_number": (lambda c: _param(c, "K", "stiff"), "scenarios.stated.parameters.K", "'stiff'"),
    "missing_parameter": (lambda c: c["scenarios"]["stated"]["parameters"].pop("psi_f"),
                          "scenarios.stated.parameters.psi_f", "missing"),
    "missing_parameter_new_scenario": (
        lambda c: (c["scenarios"].__setitem__("mine", {"parameters": {
            k: v for k, v in c["scenarios"]["stated"]["parameters"].items() if k != "J1"}}),
                   c["run"].__setitem__("scenarios", ["mine"])),
        "scenarios.mine.parameters.J1", "missing"),
    "unknown_key": (lambda c: _param(c, "Rs", 0.1), "scenarios.stated.parameters.Rs", "unknown key"),
    "unknown_top_key": (lambda c: c.__setitem__("stabilty", {}), "stabilty", "did you mean 'stability'"),
    "unknown_scenario": (lambda c: c["run"].__setitem__("scenarios", ["stat"]), "run.scenarios[0]", "'stat'"),
    "unknown_base": (lambda c: c["scenarios"].__setitem__("x", {"base": "nope"}), "scenarios.x.base", "'nope'"),
    "range_reversed": (lambda c: c["stability"].__setitem__("R_range", [0.2, 0.1]), "stability.R_range",
                       "[0.2, 0.1]"),
    "inductance_order": (lambda c: _param(c, "H", 0.01), "scenarios.stated.parameters.H", "0.01"),
    "negative_reference_resistance": (lambda c: c["temperature"].__setitem__("R_ref", -0.05),
                                      "temperature.R_ref", "-0.05"),
    "temperature_below_absolute_zero": (lambda c: c["temperature"].__setitem__("T_ref", -300),
                                        "temperature.T_ref", "-300"),
    "missing_reference_resistance": (lambda c: c["temperature"].pop("R_ref"), "temperature.R_ref", "missing"),
    "unknown_simulation_step": (lambda c: c["simulation"].__setitem__("h", 0), "simulation.h", "0"),
}


@pytest.mark.parametrize("case", sorted(BAD_CASES))
def test_bad_config_names_key_and_value(case):
    mutate, key, shown = BAD_CASES[case]
    cfg = copy.deepcopy(BASE)
    mutate(cfg)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    msg = str(err.value)
    assert "\n" not in msg
    assert msg.startswith(f"config error: {key}")
    assert shown in msg


def test_yaml_float_without_exponent_sign_is_explained(tmp_path):
    text = (ROOT / "config.yaml").read_text().replace("K: 4.0e+5", "K: 4.0e5")
    (tmp_path / "c.yaml").write_text(text)
    with pytest.raises(ConfigError, match=r"parameters\.K = '4.0e5'.*write 4.0e\+5"):
        load_config(tmp_path / "c.yaml")


def test_stated_scenario_resolves_every_parameter_with_origin():
    sc = resolve_scenario(load_config(ROOT / "config.yaml"), "stated")
    assert set(sc.parameters) == set(PARAMETER_NAMES)
    assert {p["origin"] for p in sc.provenance.values()} <= {"paper", "choice"}
    for name in ("L", "H", "K", "J1", "J2", "psi_f"):
        assert sc.provenance[name]["origin"] == "paper"
    for name in ("C", "kappa", "gamma", "chi", "T_L"):
        assert sc.provenance[name]["origin"] == "choice"
        assert sc.provenance[name]["note"]


def test_scenario_inherits_from_base():
    cfg = copy.deepcopy(BASE)
    cfg["scenarios"]["mine"] = {"base": "stated", "parameters": {"C": 20.0}}
    sc = resolve_scenario(validate_config(cfg), "mine")
    assert sc.parameters["C"] == 20.0
    assert sc.parameters["K"] == BASE["scenarios"]["stated"]["parameters"]["K"]
    assert sc.provenance["C"]["origin"] == "user"


def test_inheritance_cycle_is_an_error():
    cfg = copy.deepcopy(BASE)
    cfg["scenarios"]["a"] = {"base": "b"}
    cfg["scenarios"]["b"] = {"base": "a"}
    with pytest.raises(ConfigError, match="inheritance cycle"):
        validate_config(cfg)


def test_claims_scenario_must_be_run():
    cfg = copy.deepcopy(BASE)
    cfg["scenarios"]["other"] = {"base": "stated"}
    cfg["run"]["claims_scenario"] = "other"
    with pytest.raises(ConfigError, match="run.claims_scenario = 'other'"):
        validate_config(cfg)


def test_overrides_pass_through_the_schema():
    cfg = apply_overrides(BASE, "stated", dict([parse_assignment("K=3.5e5"), parse_assignment("C = 20")]))
    sc = resolve_scenario(cfg, "stated")
    assert (sc.parameters["K"], sc.parameters["C"]) == (3.5e5, 20.0)
    with pytest.raises(ConfigError, match=r"parameters\.R = -1.0: must be > 0"):
        apply_overrides(BASE, "stated", dict([parse_assignment("R=-1")]))
    with pytest.raises(ConfigError, match="--set Rr: unknown parameter .did you mean 'R'"):
        parse_assignment("Rr=1")
    with pytest.raises(ConfigError, match="--set K = 'abc': must be a number"):
        parse_assignment("K=abc")


def test_missing_and_malformed_files(tmp_path):
    with pytest.raises(ConfigError, match="config file = .*nope.yaml"):
        load_config(tmp_path / "nope.yaml")
    (tmp_path / "bad.yaml").write_text("run: [\n")
    with pytest.raises(ConfigError, match="is not valid YAML"):
        load_config(tmp_path / "bad.yaml")


@pytest.mark.parametrize("where", ["scenarios", "calibrations", "cases"])
def test_a_name_with_a_trailing_newline_is_refused(where):
    """A name is matched whole: "$" alone would let a final newline through into folder and log names."""
    cfg = copy.deepcopy(BASE)
    if where == "scenarios":
        cfg["scenarios"]["nl\n"] = {"base": "stated"}
    elif where == "calibrations":
        cfg["calibrations"]["nl\n"] = copy.deepcopy(next(iter(cfg["calibrations"].values())))
    else:
        cfg["simulation"]["cases"]["nl\n"] = copy.deepcopy(cfg["simulation"]["cases"]["fig3"])
    with pytest.raises(ConfigError, match="nl"):
        validate_config(cfg)


def test_an_alias_bomb_is_refused_before_it_is_expanded(tmp_path):
    """Nine levels of ten aliases (10^9 leaves) are one line naming the file, at once; a config
    whose aliases share a node is checked visiting it once."""
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    (tmp_path / "bomb.yaml").write_text("\n".join(lines) + "\n")
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match=r"bomb.yaml.*expands to 1\.\d+e\+09 values through its YAML aliases"):
        load_yaml(tmp_path / "bomb.yaml")
    assert time.perf_counter() - t0 < 1.0
    shared = [float("nan")]
    deep = shared
    for _ in range(40):  # 2^40 paths to one list
        deep = [deep, deep]
    with pytest.raises(ConfigError, match="must be a finite number"):
        check_finite({"x": deep})


# Every case of BAD_CASES is checked through validate_config above; through the workflow (one
# Snakemake start-up each), a schema error, a check after the schema, and a key Snakemake's merge of
# --configfile into config.yaml cannot fill in.
@pytest.mark.parametrize("case", ["negative_resistance", "missing_parameter_new_scenario", "range_reversed"])
@pytest.mark.slow
def test_workflow_reports_bad_config_in_one_line(case, tmp_path):
    mutate, key, shown = BAD_CASES[case]
    cfg = copy.deepcopy(BASE)
    mutate(cfg)
    # Snakemake merges --configfile into the default config.yaml, so a key missing
    # from an existing scenario is filled in from the default; a new scenario is not.
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(cfg))
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path / "wd"),
         "--configfile", str(tmp_path / "bad.yaml"), "-n", "--cores", "1"],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode != 0
    lines = [l for l in proc.stderr.splitlines() if l.startswith("config error:")]
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f"config error: {key}") and shown in lines[0]
    assert "Traceback" not in proc.stderr + proc.stdout


CAL_CASES = {
    "unknown_target": (lambda c: c["calibrations"]["eig_mechanical"]["targets"].__setitem__(0, "eig_re12"),
                       "calibrations.eig_mechanical.targets[0] = 'eig_re12': unknown claim"),
    "non_numeric_target": (lambda c: c["calibrations"]["eig_mechanical"]["targets"].__setitem__(0, "fig3"),
                           "calibrations.eig_mechanical.targets[0] = 'fig3': must be a numeric claim"),
    "bounds_reversed": (lambda c: c["calibrations"]["eig_mechanical"]["free"].__setitem__("C", [10.0, -10.0]),
                        "calibrations.eig_mechanical.free.C = [10.0, -10.0]: lower bound"),
    "unknown_free": (lambda c: c["calibrations"]["eig_mechanical"]["free"].__setitem__("kapa", [0.0, 1.0]),
                     "calibrations.eig_mechanical.free.kapa: unknown key"),
    "unknown_base": (lambda c: c["calibrations"]["eig_mechanical"].__setitem__("base", "stat"),
                     "calibrations.eig_mechanical.base = 'stat': unknown scenario"),
    "overlap": (lambda c: c["calibrations"]["eig_mechanical"].__setitem__("held_out", ["eig_Kc1.5_re12"]),
                "calibrations.eig_mechanical.held_out = ['eig_Kc1.5_re12']: a claim cannot be both"),
    "name_clash": (lambda c: c["scenarios"].__setitem__("eig_mechanical", {"base": "stated"}),
                   "calibrations.eig_mechanical: a scenario has the same name"),
    "unknown_run_calibration": (lambda c: c["run"].__setitem__("calibrations", ["eig_T53"]),
                                "run.calibrations[0] = 'eig_T53': unknown calibration"),
    "run_scenario_not_fitted": (lambda c: c["run"].__setitem__("calibrations", ["eig_mechanical"]),
                                "run.calibrations = ['eig_mechanical']: must list 'eig_T35'"),
}


@pytest.mark.parametrize("case", sorted(CAL_CASES))
def test_bad_calibration_names_key_and_value(case):
    mutate, expected = CAL_CASES[case]
    cfg = copy.deepcopy(BASE)
    mutate(cfg)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert str(err.value).startswith("config error: " + expected)


def test_calibration_is_a_scenario_with_fitted_values():
    from cutterdyn.pipeline.scenarios import apply_fit, scenario_spec

    spec = scenario_spec(validate_config(BASE), "eig_mechanical")
    assert spec["calibration"] == "eig_mechanical"
    with pytest.raises(ConfigError, match="no matching fit.json"):
        apply_fit(spec, None)
    fit = {"name": "eig_mechanical", "variant": "printed", "fitted": {"K": 6500.0}, "targets": {"x": {}}}
    params, prov = apply_fit(spec, fit)
    assert params["K"] == 6500.0 and prov["K"]["origin"] == "fit"
    assert params["L"] == BASE["scenarios"]["stated"]["parameters"]["L"]


@pytest.mark.slow
def test_a_duplicate_key_is_an_error_naming_it_and_its_line(tmp_path):
    text = (ROOT / "config.yaml").read_text().replace("  n_grid: 400\n", "  n_grid: 400\n  n_grid: 40\n")
    (tmp_path / "dup.yaml").write_text(text)
    with pytest.raises(ConfigError, match=r"n_grid: duplicate key at line \d+ \(first at line \d+\)"):
        load_config(tmp_path / "dup.yaml")
    # The same through Snakemake, for an overlay passed with --configfile.
    (tmp_path / "overlay.yaml").write_text("stability:\n  n_grid: 100\n  n_grid: 200\n")
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path / "wd"),
         "--configfile", str(tmp_path / "overlay.yaml"), "-n", "--cores", "1"],
        capture_output=True, text=True, timeout=120)
    assert proc.returncode != 0
    (line,) = [l for l in proc.stderr.splitlines() if l.startswith("config error:")]
    assert "overlay.yaml" in line and "n_grid: duplicate key at line 3 (first at line 2)" in line
    assert "Traceback" not in proc.stderr


def test_a_non_finite_override_names_it():
    with pytest.raises(ConfigError, match="--set K = 'nan': must be a finite number"):
        parse_assignment("K=nan")


@pytest.mark.parametrize("chart, message", [
    ({"x": "Kd"}, r"chart.x = 'Kd': is not a parameter of scenario"),
    ({"y": "Knn"}, r"chart.y = 'Knn': is not a parameter of scenario .* \(did you mean 'Kn'\?\)"),
    ({"x": "Kc"}, r"chart = .*: x, y and the held parameter must be distinct"),
    ({"x": "Kc", "at": "R", "at_values": [0.0566], "at_range": [0.05, 0.1]}, r"chart.x_range: required: .* is Kc"),
    ({"x": "Kc", "at": "R", "at_values": [0.0566], "x_range": [0.0, 2.5]}, r"chart.at_range: required: .* is R"),
    ({"x": "Kc", "at": "R", "x_range": [0.0, 2.5], "at_range": [0.05, 0.1]}, r"chart.at_values: required: .* R"),
    ({"y_range": [2.0, 1.0]}, r"chart.y_range = \[2.0, 1.0\]: lower bound"),
    ({"at": "Kc", "at_values": []}, r"chart.at_values = \[\]"),
])
def test_chart_axes_are_checked(chart, message):
    cfg = copy.deepcopy(BASE)
    cfg["chart"] = chart
    with pytest.raises(ConfigError, match=message):
        validate_config(cfg)


def test_a_chart_over_a_law_gain_is_accepted():
    cfg = copy.deepcopy(BASE)
    # The report's scenario (a calibration) takes the laws of its base, the stated scenario.
    cfg["scenarios"]["stated"]["controller"] = {"u_q": "Kc*omega1 + Kd*(omega1 - omega2)", "parameters": {"Kd": 0.0}}
    cfg["chart"] = {"x": "Kd", "y": "Kn", "at": "Kc", "at_values": [1.5], "x_range": [-0.1, 0.1]}
    assert validate_config(cfg)["chart"]["x"] == "Kd"


@pytest.mark.parametrize("damage, says", [
    (lambda d: d["claims"][3].__setitem__("measure", "no_such_measure"), "measure = 'no_such_measure'"),
    (lambda d: d["claims"].append(dict(d["claims"][0])), "is the id of an earlier claim too"),
])
@pytest.mark.slow
def test_damaged_claims_data_stop_the_workflow_in_one_line(damage, says, tmp_path):
    """The package's claims file damaged (a copy of the package on the path): ``snakemake -n``
    says so in one ``claims error:`` line naming the file, the claim and the field."""
    import shutil

    src = tmp_path / "src"
    shutil.copytree(ROOT / "src" / "cutterdyn", src / "cutterdyn", ignore=shutil.ignore_patterns("__pycache__"))
    claims = src / "cutterdyn" / "data" / "claims.yaml"
    data = yaml.safe_load(claims.read_text())
    damage(data)
    claims.write_text(yaml.safe_dump(data))
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path / "wd"), "-n",
         "--cores", "1"], capture_output=True, text=True, timeout=120,
        env={**__import__("os").environ, "PYTHONPATH": str(src)})
    assert proc.returncode != 0
    lines = [l for l in proc.stderr.splitlines() if l.startswith("claims error:")]
    assert len(lines) == 1 and str(claims) in lines[0] and says in lines[0], proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr + proc.stdout


LI_STUDY = ROOT / "workflow" / "examples" / "pmsm_li2002" / "config.yaml"


@pytest.mark.parametrize("i, field, value, says", [
    (1, "value", True, "not bool"),
    (1, "value", "abc", "must be a number"),
    (1, "value", '=HYPERLINK("x"&A1,"click")', "must be a number"),
    (2, "value", "superduper", "must be one of subcritical, supercritical, degenerate"),
    (3, "value", "wobbly", "must be one of decays, limit_cycle, diverges, chaotic, other"),
    (1, "id", "li2002.origin_branch_point", "is claims[0]'s too"),
])
def test_a_study_claim_of_the_wrong_kind_or_a_second_id_is_a_config_error(i, field, value, says):
    """A crossing claim's value is a number (true is not), a criticality's and an outcome's one
    of theirs (a spreadsheet formula is none of them), and each id is one claim's."""
    cfg = yaml.safe_load(LI_STUDY.read_text())
    cfg["claims"][i][field] = value
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert err.value.key == f"claims[{i}].{field}" and says in str(err.value)


@pytest.mark.parametrize("content, says", [
    (b"a: \x80\x81\n", "is not UTF-8 text"),
    (b"x: " + b"9" * 401 + b"\n", "401-digit integer"),
    (b"x: " + b"9" * 5000 + b"\n", "cannot be read"),
])
def test_a_binary_or_huge_number_config_is_one_line(tmp_path, content, says):
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(content)
    with pytest.raises(ConfigError) as err:
        check_finite(load_yaml(bad))
    assert says in str(err.value)


def test_an_endless_config_file_is_refused_after_its_limit():
    with pytest.raises(ConfigError) as err:
        load_yaml("/dev/zero")
    assert "is larger than" in str(err.value)


def test_a_step_that_makes_a_trajectory_endless_is_a_config_error():
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["simulation"]["h"] = 1e-12
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert err.value.key == "simulation.h" and "steps, more than" in str(err.value)


@pytest.mark.parametrize("text", ["sigma=5_46", "sigma=0x10", "sigma=nan", "sigma=1e999"])
def test_set_takes_a_decimal_number_only(text):
    """Python's float() reads 5_46 as 546: --set takes the digits a config would hold."""
    with pytest.raises(ConfigError):
        parse_assignment(text, ["sigma"])
    assert parse_assignment("sigma=5.46", ["sigma"]) == ("sigma", 5.46)
