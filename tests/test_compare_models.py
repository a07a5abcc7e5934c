"""Two configured models of one system side by side (cutterdyn.stages.compare_models): the gear
drive's equations as printed (the paper's eq (27), extended by the gear) against those its
energies give differ in one place only, the sign of the motor torque in omega1' (the paper's
erratum, found again on a drive nobody here derived by hand), and each claim is judged under both."""

import csv
from pathlib import Path

import pytest
import yaml

from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.pipeline.loader import ConfigError

ROOT = Path(__file__).resolve().parents[1]
GEAR = ROOT / "workflow" / "examples" / "gear_drive" / "config.yaml"


def _analysis(value):
    return {"parameter": "R", "range": [0.01, 0.2],
            "crossings": [{"value": value, "kind": "hopf", "omega0": 1.0, "l1": -1.0, "criticality": "supercritical"}]}


@pytest.mark.slow
def test_the_printed_gear_drive_differs_from_its_energies_in_the_torque_sign_only(tmp_path):
    from cutterdyn.stages.compare_models import run_compare_models
    from cutterdyn.stages.model_record import run_model_record

    cfg = load_config(GEAR)
    cfg["claims"] = [{"id": "hopf", "text": "t", "scenario": "gear", "measure": "crossing", "kind": "hopf",
                      "value": 0.05, "tolerance": 1e-3}]
    for m in ("gear_drive_energies", "gear_drive"):
        run_model_record(cfg, m, tmp_path / f"{m}.json")
    out = run_compare_models(cfg, "printed_vs_energies",
                             [tmp_path / "gear_drive_energies.json", tmp_path / "gear_drive.json"],
                             [_analysis(0.0502), _analysis(0.09)], tmp_path)
    rows = {r["equation"]: r for r in csv.DictReader((tmp_path / "printed_vs_energies_audit.csv").open())}
    assert [n for n, r in rows.items() if r["status"] == "differs"] == ["omega1"]
    assert "sign of term sqrt(6)*I_q*psi_f/(2*J1) flipped" in rows["omega1"]["note"]
    assert out["differs"] == 1 and out["models"] == ["gear_drive_energies", "gear_drive"]
    (claim,) = out["claims"]
    assert (claim["verdict_first"], claim["verdict_second"]) == ("reproduced", "not_reproduced")
    assert out["verdicts_turned"] == 1


@pytest.mark.parametrize("scenarios, key, says", [
    (["gear", "nowhere"], "comparisons.c.scenarios[1]", "must be a run scenario"),
    (["gear", "gear"], "comparisons.c.scenarios", "one scenario twice"),
])
def test_a_comparison_of_no_run_scenario_or_of_one_twice_is_a_config_error(scenarios, key, says):
    raw = yaml.safe_load(GEAR.read_text())
    raw["comparisons"] = {"c": {"scenarios": scenarios}}
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert err.value.key == key and says in str(err.value)
