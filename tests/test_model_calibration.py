"""A configured model's scenario calibrated (cutterdyn.claims.model_calibration), against the
shifted Hopf normal form: its Hopf point is mu = s for every w, so a claim "Hopf at mu = 1.2"
fits s = 1.2 exactly and leaves w undetermined, and the held-out claim "Hopf at mu = 1 +- 0.05"
is then not reproduced."""

from pathlib import Path

import pytest
import yaml
from numpy.testing import assert_allclose

from cutterdyn.pipeline.config import validate_config
from cutterdyn.pipeline.loader import ConfigError

CONFIG = Path(__file__).resolve().parent / "config" / "shifted_hopf_study.yaml"
TARGET = {"id": "onset.at_1_2", "text": "Hopf point at mu = 1.2", "scenario": "onset", "measure": "crossing",
          "kind": "hopf", "value": 1.2, "tolerance": 1e-6}


def _config(**calibration):
    raw = yaml.safe_load(CONFIG.read_text())
    raw["claims"].append(TARGET)
    raw["scenarios"]["onset"]["calibration"] = {"free": {"s": [0.6, 1.4], "w": [1.0, 3.0]},
                                                "targets": ["onset.at_1_2"], "starts": 3, **calibration}
    return raw


def test_the_fit_recovers_the_onset_and_says_w_is_not_determined(tmp_path):
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.scenario_calibration import run_scenario_calibration

    cfg = validate_config(_config())
    run_model_record(cfg, "shifted", tmp_path / "shifted.json")
    fit = run_scenario_calibration(cfg, "onset", tmp_path / "calibration.json", tmp_path / "shifted.json")
    assert_allclose(fit["fitted"]["s"], 1.2, atol=1e-7)
    (target,) = fit["targets"]
    assert abs(target["residual"]) < 1e-3 and target["within_tolerance"]
    assert_allclose(target["model"], 1.2, atol=1e-7)
    assert fit["conditioning"]["pinned"] == ["s"] and fit["conditioning"]["not_pinned"] == ["w"]
    held = {h["id"]: h["verdict"] for h in fit["held_out"]}
    assert held == {"onset.hopf": "not_reproduced", "onset.super": "reproduced"}
    assert len(fit["starts"]) == 3 and (tmp_path / "calibration.json").stat().st_size > 0


@pytest.mark.parametrize("edit, key, says", [
    ({"free": {"mu": [0.5, 1.0]}}, "scenarios.onset.calibration.free.mu", "other than the continued"),
    ({"free": {"s": [1.4, 0.6]}}, "scenarios.onset.calibration.free.s", "must be below"),
    ({"targets": ["onset.super"]}, "scenarios.onset.calibration.targets[0]", "crossing claim"),
])
def test_a_bad_calibration_is_a_config_error_naming_it(edit, key, says):
    with pytest.raises(ConfigError) as err:
        validate_config(_config(**edit))
    assert err.value.key == key and says in str(err.value)
