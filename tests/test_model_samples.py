"""A configured model's claims under sampled parameters (cutterdyn.uncertainty.model_samples),
against a model whose Hopf point and l1 are known in closed form: u' = (mu - s) u - w v - u r²,
v' = w u + (mu - s) v - v r² has its Hopf point at mu = s for every w, and l1 ∝ 1/w (time
rescaled by w leaves the cubic term's coefficient divided by w)."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.pipeline.loader import ConfigError

CONFIG = Path(__file__).resolve().parent / "config" / "shifted_hopf_study.yaml"


@pytest.fixture(scope="module")
def sampled(tmp_path_factory):
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.scenario_uncertainty import run_scenario_uncertainty

    out = tmp_path_factory.mktemp("samples")
    cfg = load_config(CONFIG)
    run_model_record(cfg, "shifted", out / "shifted.json")
    summary = run_scenario_uncertainty(cfg, "onset", out / "u", out / "shifted.json")
    rows = list(csv.DictReader((out / "u" / "samples.csv").open()))
    sens = list(csv.DictReader((out / "u" / "sensitivity.csv").open()))
    return summary, rows, sens, out / "u"


def test_each_sample_has_the_closed_form_hopf_point_and_l1(sampled):
    summary, rows, _, _ = sampled
    assert summary["n_samples"] == 32 * (2 + 2) == len(rows) and summary["failed"] == 0
    s, w = (np.array([float(r[k]) for r in rows]) for k in ("s", "w"))
    assert_allclose([float(r["hopf:mu"]) for r in rows], s, rtol=0, atol=1e-10)
    l1 = np.array([float(r["hopf:l1"]) for r in rows])
    assert np.all(l1 < 0)
    assert_allclose(l1 * w, l1[0] * w[0], rtol=1e-8)  # l1 ∝ 1/w


def test_each_samples_verdict_is_the_one_its_numbers_give(sampled):
    summary, rows, _, _ = sampled
    expect = ["reproduced" if abs(float(r["s"]) - 1.0) <= 0.05 else "not_reproduced" for r in rows]
    assert [r["verdict:onset.hopf"] for r in rows] == expect
    assert {r["verdict:onset.super"] for r in rows} == {"reproduced"}
    hopf, sup = summary["verdicts"]
    assert hopf["n_reproduced"] == expect.count("reproduced")
    assert hopf["p_low"] < hopf["p_reproduced"] < hopf["p_high"] and hopf["flips"]
    assert sup["p_reproduced"] == 1.0 and not sup["flips"]
    assert hopf["base_verdict"] == sup["base_verdict"] == "reproduced"  # at s = 1 itself


def test_the_sobol_indices_put_the_onset_on_s_and_l1_on_w(sampled):
    _, _, sens, out = sampled
    idx = {(r["measure"], r["parameter"]): r for r in sens}
    assert float(idx[("hopf:mu", "w")]["ST"]) == 0.0  # the onset does not depend on w at all
    assert abs(float(idx[("hopf:mu", "s")]["ST"]) - 1.0) < float(idx[("hopf:mu", "s")]["ST_conf"]) + 0.05
    assert float(idx[("hopf:l1", "s")]["ST"]) == 0.0
    assert idx[("reproduced:onset.super", "s")]["note"].startswith("the same in every sample")
    for name in ("verdicts.png", "tornado.png", "summary.json"):
        assert (out / name).stat().st_size > 0
    assert json.loads((out / "summary.json").read_text())["most_sensitive"]["hopf:mu"]["parameter"] == "s"


@pytest.mark.parametrize("parameters, key, says", [
    ({"mu": {"uniform": [0.5, 1.0]}}, "uncertainty.scenarios.onset.parameters.mu", "continuation parameter"),
    ({"q": {"uniform": [0.5, 1.0]}}, "uncertainty.scenarios.onset.parameters.q", "no parameter of the scenario's model"),
    ({"s": {"from_fit": "x"}}, "uncertainty.scenarios.onset.parameters.s.from_fit", "no calibration"),
    ({"s": {"uniform": [1.0, 0.5]}}, "uncertainty.scenarios.onset.parameters.s.uniform", "lo < hi"),
    # Each bound finite, the width not: every sample would be infinite (issue 47).
    ({"s": {"uniform": [-1.0e308, 1.0e308]}}, "uncertainty.scenarios.onset.parameters.s.uniform", "overflows"),
])
def test_a_bad_sampled_parameter_of_a_configured_model_is_a_config_error_naming_it(parameters, key, says):
    cfg = yaml.safe_load(CONFIG.read_text())
    cfg["uncertainty"]["scenarios"]["onset"]["parameters"] = parameters
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert err.value.key == key and says in str(err.value)
