"""Where a configured model's claims hold over a swept parameter (cutterdyn.claims.model_sweep),
against the shifted Hopf normal form whose Hopf point is mu = s exactly: the claim "Hopf point at
mu = 1 within 0.05" holds for s in [0.95, 1.05] and nowhere else, its criticality everywhere."""

import csv
import json
from pathlib import Path

import pytest
import yaml
from numpy.testing import assert_allclose

from cutterdyn.claims.model_sweep import intersect_intervals
from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.pipeline.loader import ConfigError

CONFIG = Path(__file__).resolve().parent / "config" / "shifted_hopf_study.yaml"


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    from cutterdyn.stages.model_record import run_model_record
    from cutterdyn.stages.scenario_sweep import run_scenario_sweep

    out = tmp_path_factory.mktemp("sweep")
    cfg = load_config(CONFIG)
    run_model_record(cfg, "shifted", out / "shifted.json")
    record = run_scenario_sweep(cfg, "onset", out, out / "shifted.json")
    return record, list(csv.DictReader((out / "sweep.csv").open())), out


def test_the_holding_intervals_are_the_closed_form_ones(swept):
    record, rows, out = swept
    holds = {h["claim"]: h for h in record["claims"]}
    (interval,) = holds["onset.hopf"]["intervals"]
    assert_allclose(interval, [0.95, 1.05], atol=0.05 / 2 ** 20)  # grid step / 2**21 from each change
    assert [tuple(i) for i in holds["onset.super"]["intervals"]] == [(0.8, 1.2)]
    assert_allclose(record["all_hold"], [interval])
    assert record["scenario_value"] == 1.0 and record["failed"] == 0
    assert_allclose([float(r["hopf:mu"]) for r in rows], [float(r["s"]) for r in rows], atol=1e-10)
    assert json.loads((out / "sweep.json").read_text())["parameter"] == "s"
    assert (out / "sweep.png").stat().st_size > 0


def test_intervals_common_to_every_claim():
    assert intersect_intervals([[(0.0, 2.0), (3.0, 5.0)], [(1.0, 4.0)]]) == [(1.0, 2.0), (3.0, 4.0)]
    assert intersect_intervals([[(0.0, 1.0)], [(2.0, 3.0)]]) == []
    assert intersect_intervals([]) == []


@pytest.mark.parametrize("edit, key, says", [
    ({"sweep": {"parameter": "mu", "range": [0.8, 1.2]}}, "scenarios.onset.sweep.parameter", "other than the continued"),
    ({"sweep": {"parameter": "q", "range": [0.8, 1.2]}}, "scenarios.onset.sweep.parameter", "one of s, w"),
    ({"sweep": {"parameter": "s", "range": [1.2, 0.8]}}, "scenarios.onset.sweep.range", "must be below"),
    ({"range": [1.5, 0.5]}, "scenarios.onset.range", "must be below"),
])
def test_a_bad_sweep_or_a_reversed_range_is_a_config_error_naming_it(edit, key, says):
    cfg = yaml.safe_load(CONFIG.read_text())
    cfg["scenarios"]["onset"].update(edit)
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert err.value.key == key and says in str(err.value)
