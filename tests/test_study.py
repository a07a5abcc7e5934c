"""A study of another paper by its configured model: its claims judged against analytic
cases, and the whole study run by the workflow (Li et al. 2002: every claim reproduced, every
cross-check row agreeing with AUTO-07p)."""

import csv
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from cutterdyn.claims.study import judge_study_claim
from cutterdyn.pipeline.selection import study_scenarios
from cutterdyn.stages.model_claims import run_model_claims

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "workflow" / "examples" / "pmsm_li2002" / "config.yaml"

ANALYSIS = {"parameter": "gamma", "range": [2.0, 20.0],
            "crossings": [{"value": 1.0, "kind": "static", "omega0": 0.0},
                          {"value": 14.9282081, "kind": "hopf", "omega0": 4.5, "l1": 0.0013, "criticality": "subcritical"}]}
CASES = {"a20": {"case": "a20", "parameter": "gamma", "at": 20.0, "outcome": "chaotic",
                 "note": "largest Lyapunov exponent 0.47 ± 0.02, positive: chaotic"}}


def _claim(**kw):
    return {"id": "c", "text": "t", "scenario": "s", **kw}


@pytest.mark.parametrize("claim, verdict", [
    (_claim(measure="crossing", kind="hopf", value=14.9282, tolerance=1e-4), "reproduced"),
    (_claim(measure="crossing", kind="hopf", value=14.9, tolerance=1e-4), "not_reproduced"),
    (_claim(measure="crossing", kind="static", value=1.0), "reproduced"),
    (_claim(measure="criticality", value="subcritical", at=14.93), "reproduced"),
    (_claim(measure="criticality", value="supercritical", at=14.93), "not_reproduced"),
    (_claim(measure="outcome", case="a20", value="chaotic"), "reproduced"),
    (_claim(measure="outcome", case="a20", value="limit_cycle"), "not_reproduced"),
    (_claim(measure="outcome", case="a10", value="chaotic"), "not_checkable"),
])
def test_each_measure_gives_the_verdict_its_numbers_say(claim, verdict):
    assert judge_study_claim(claim, ANALYSIS, CASES)["verdict"] == verdict


def test_a_claim_with_nothing_to_compare_is_not_checkable_and_says_why(tmp_path):
    none = {**ANALYSIS, "crossings": [c for c in ANALYSIS["crossings"] if c["kind"] != "hopf"]}
    row = judge_study_claim(_claim(measure="crossing", kind="hopf", value=14.9), none)
    assert row["verdict"] == "not_checkable" and "no hopf crossing" in row["note"]
    rows = run_model_claims([_claim(scenario="other", measure="crossing", value=1.0)], {"s": ANALYSIS},
                            tmp_path / "claims.csv")
    assert rows[0]["verdict"] == "not_checkable" and "not among run.scenarios" in rows[0]["note"]


def test_a_config_is_a_study_only_when_every_run_scenario_is_of_a_configured_model():
    cfg = yaml.safe_load(STUDY.read_text())
    assert study_scenarios(cfg) == ["origin", "nontrivial"]
    paper = yaml.safe_load((ROOT / "config.yaml").read_text())
    assert study_scenarios(paper) is None


def _snakemake(workdir, *extra):
    return subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
                           "--configfile", str(STUDY), *extra], capture_output=True, text=True, timeout=900)


@pytest.mark.slow
def test_the_li2002_study_runs_end_to_end_with_every_claim_reproduced(tmp_path):
    r = _snakemake(tmp_path, "--cores", "2")
    assert r.returncode == 0, r.stderr[-2000:]
    claims = list(csv.DictReader((tmp_path / "results/study/claims.csv").open()))
    assert [c["id"] for c in claims] == ["li2002.origin_branch_point", "li2002.hopf_point",
                                         "li2002.hopf_subcritical", "li2002.chaos_gamma20"]
    assert all(c["verdict"] == "reproduced" for c in claims)
    for scenario in ("origin", "nontrivial"):
        rows = list(csv.DictReader((tmp_path / f"results/study/{scenario}/crosscheck.csv").open()))
        if shutil.which("gfortran") and Path("/usr/lib/auto-07p").is_dir():
            assert rows and all(row["verdict"] == "agree" for row in rows)
    html = (tmp_path / "results/study/report.html").read_text()
    text = re.sub(r'src="data:[^"]*"', "", html).lower()  # the words, not the embedded figures' base64
    assert "Li et al. (2002)" in html and "coal" not in text and "cutter " not in text
    assert (tmp_path / "results/study/report.pdf").read_bytes().startswith(b"%PDF")
    case = yaml.safe_load((tmp_path / "results/study/cases/attractor_gamma20.json").read_text())
    assert case["outcome"] == "chaotic" and case["lyapunov_exponent"] > 3 * case["lyapunov_stderr"]
    assert "The simulated cases" in html and "attractor_gamma20" in html
    # Sampled sigma: each sample's Hopf point is Li et al.'s closed form sigma (sigma + 4) / (sigma - 2).
    samples = list(csv.DictReader((tmp_path / "results/study/nontrivial/uncertainty/samples.csv").open()))
    sigma = np.array([float(r["sigma"]) for r in samples])
    assert len(samples) == 64 * 3 and sigma.min() >= 5.455 and sigma.max() <= 5.465
    assert_allclose([float(r["hopf:gamma"]) for r in samples], sigma * (sigma + 4) / (sigma - 2), rtol=1e-9)
    assert "How robust are the verdicts" in html and "li2002.hopf_point" in html


@pytest.mark.slow
def test_a_study_claim_of_no_run_scenario_is_one_line(tmp_path):
    cfg = yaml.safe_load(STUDY.read_text())
    cfg["claims"][0]["scenario"] = "elsewhere"
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path),
                        "--configfile", str(bad), "-n"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 1
    assert "claims[0].scenario = 'elsewhere': is not one of run.scenarios" in r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("study, scenario, continued", [
    ("gear_drive", "gear", None), ("gear_drive", "gear_energies", None), ("gear_drive", "gear_energies", "K"),
    ("pmsm_li2002", "nontrivial", None)])
@pytest.mark.slow
def test_a_study_job_given_the_model_record_resolves_what_the_config_derives(tmp_path, study, scenario, continued):
    """A study's later jobs take the model from its record (model_record) instead of parsing or
    deriving it again: the same equations, characteristic coefficients, parameter order (the
    continued parameter first) and parameter vector as resolved from the config alone."""
    from numpy.testing import assert_array_equal

    from cutterdyn.model.state_model import load_model_record
    from cutterdyn.pipeline.config import load_config
    from cutterdyn.pipeline.scenarios import resolve_model_scenario
    from cutterdyn.stages.model_record import run_model_record

    cfg = load_config(ROOT / "workflow" / "examples" / study / "config.yaml")
    name = cfg["scenarios"][scenario]["model"]
    run_model_record(cfg, name, tmp_path / f"{name}.json")
    record = load_model_record(tmp_path / f"{name}.json")
    direct = resolve_model_scenario(cfg, scenario, continued)
    given = resolve_model_scenario(cfg, scenario, continued, model=record)
    assert given.model.parameter_names == direct.model.parameter_names
    if continued is not None:
        assert direct.model.parameter_names[0] == continued
    assert given.model.rhs == direct.model.rhs and given.model.charpoly == direct.model.charpoly
    assert given.model == direct.model
    assert_array_equal(given.parameters, direct.parameters)


def test_a_damaged_study_model_record_is_one_line(tmp_path):
    from cutterdyn.intermediates import IntermediateError
    from cutterdyn.model.state_model import load_model_record, load_singular_factors

    bad = tmp_path / "m.json"
    bad.write_text('{"model": "m", "form": "equations", "state_model": {"variant": "m"}, "steps": [], '
                   '"balance_residual": null, "balanced": null, "singular_factors": [{"what": "T"}]}')
    with pytest.raises(IntermediateError, match="m.json: is not a state model"):
        load_model_record(bad)
    with pytest.raises(IntermediateError, match="m.json: has no readable singular factors"):
        load_singular_factors(bad)
    bad.write_text('{"model": "m"}')
    with pytest.raises(IntermediateError, match="lacks the key"):
        load_model_record(bad)


def test_a_case_title_that_would_crash_mathtext_is_drawn_verbatim(tmp_path):
    from cutterdyn.pipeline.config import validate_config
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.simulate_case import run_simulate_case

    cfg = yaml.safe_load(STUDY.read_text())
    cfg["cases"]["attractor_gamma20"].update(title=r"$\def\x{\x}\x$", t_end=5.0)
    cfg = validate_config(cfg)
    run_model_record(cfg, "pmsm_li2002", tmp_path / "m.json")
    summary = run_simulate_case(cfg, "attractor_gamma20", tmp_path, tmp_path / "m.json")
    assert (tmp_path / "attractor_gamma20.png").stat().st_size > 0 and summary["title"] == r"$\def\x{\x}\x$"


def test_a_scenarios_analysis_says_each_stage_and_cycle_branch_as_it_goes(caplog):
    """The progress lines (logger ``cutterdyn``): each stage started and done, each cycle branch
    with where it starts, its points and its end, as the analysis returns them."""
    import logging

    from cutterdyn.pipeline.config import load_config
    from cutterdyn.stages.scenario_analysis import analyse_scenario

    config = load_config(ROOT / "tests" / "config" / "shifted_hopf_study.yaml")
    with caplog.at_level(logging.INFO, logger="cutterdyn"):
        analysis, _, _, _ = analyse_scenario(config, "onset", [], None)
    lines = [r.getMessage() for r in caplog.records if r.name.startswith("cutterdyn")]
    for stage in ("crossings and l1", "continuation of equilibria and cycles", "normal forms",
                  "cross-check by AUTO-07p"):
        what = f"onset: mu over [0.5, 1.5]: {stage}"
        assert f"{what} ..." in lines
        assert any(ln.startswith(f"{what}: done in ") and ln.endswith(" s") for ln in lines), lines
    po = next(b for b in analysis["branches"] if b["branch"] == "PO1")
    assert any(ln.startswith("cycles PO1 from the Hopf point at 1") and f": {po['n_points']} points, {po['end']} ("
               in ln for ln in lines), lines


def test_a_scenarios_copper_law_gives_each_crossing_its_winding_temperature(tmp_path):
    """Under ``temperature:`` each crossing's value (a winding's resistance) is also a winding
    temperature, by the law inverted here independently; the diagram carries the axis."""
    from cutterdyn.pipeline.config import validate_config
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.scenario_analysis import run_scenario_analysis

    cfg = yaml.safe_load((ROOT / "tests" / "config" / "shifted_hopf_study.yaml").read_text())
    cfg["scenarios"]["onset"]["temperature"] = {"R_ref": 0.8, "T_ref": 25.0, "alpha_Cu": 0.004}
    cfg = validate_config(cfg)
    run_model_record(cfg, "shifted", tmp_path / "m.json")
    analysis = run_scenario_analysis(cfg, "onset", tmp_path, None, tmp_path / "m.json")
    (h,) = [c for c in analysis["crossings"] if c["kind"] == "hopf"]
    assert_allclose(h["value"], 1.0, rtol=1e-8)
    # R(T) = R_ref (1 + alpha (T - T_ref)) solved for T at R = 1: 25 + (1/0.8 - 1)/0.004 = 87.5 deg C.
    assert_allclose(h["T_crit"], 25.0 + (h["value"] / 0.8 - 1.0) / 0.004, rtol=1e-12)
    assert_allclose(h["T_crit"], 87.5, rtol=1e-7)
    assert h["physical"] is True
    assert (tmp_path / "diagram.png").stat().st_size > 0
    # Without the law, no temperature.
    cfg["scenarios"]["onset"].pop("temperature")
    plain = run_scenario_analysis(cfg, "onset", tmp_path, None, tmp_path / "m.json")
    assert all("T_crit" not in c for c in plain["crossings"])


def test_a_study_key_on_a_scenario_of_the_papers_model_is_refused_not_ignored():
    from cutterdyn.pipeline.config import validate_config
    from cutterdyn.pipeline.loader import ConfigError

    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenarios"]["stated"]["temperature"] = {"R_ref": 0.05}
    with pytest.raises(ConfigError, match=r"scenarios\.stated\.temperature = .*is for a scenario of a configured model"):
        validate_config(cfg)


def test_the_cli_gives_a_crossings_winding_temperature_only_in_the_configured_parameter(tmp_path, capsys):
    import json

    from cutterdyn.cli import main

    cfg = yaml.safe_load((ROOT / "tests" / "config" / "shifted_hopf_study.yaml").read_text())
    cfg["scenarios"]["onset"]["temperature"] = {"R_ref": 0.8, "T_ref": 25.0, "alpha_Cu": 0.004}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    base = ["--config", str(path), "--scenario", "onset"]
    assert main(["lyapunov", *base, "--over-range", "0.5", "1.5"]) == 0
    (h,) = json.loads(capsys.readouterr().out)["hopf"]
    assert_allclose(h["T_crit"], 25.0 + (h["value"] / 0.8 - 1.0) / 0.004, rtol=1e-12)
    assert main(["hopf", *base, "--over-range", "0.5", "1.5"]) == 0
    (c,) = json.loads(capsys.readouterr().out)["crossings"]
    assert_allclose(c["T_crit"], h["T_crit"], rtol=1e-9) and c["physical"] is True
    # Continued in s instead (--over), the law of mu does not apply.
    assert main(["hopf", *base, "--over", "s", "--over-range", "-1", "1"]) == 0
    crossings = json.loads(capsys.readouterr().out)["crossings"]
    assert crossings and all("T_crit" not in c for c in crossings)
