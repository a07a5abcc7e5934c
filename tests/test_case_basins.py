"""A study case's basins of attraction (cutterdyn.stages.case_basins) against the Bautin normal
form rho' = rho (mu + 2 rho^2 - rho^4) at mu = -3/4: the origin attracts exactly the disc inside
the unstable cycle rho_u^2 = 1 - sqrt(1 + mu) = 1/2, the stable cycle rho_s^2 = 3/2 everything outside."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.pipeline.loader import ConfigError

CONFIG = Path(__file__).resolve().parent / "config" / "bautin_study.yaml"


def test_the_basin_boundary_is_the_unstable_cycle(tmp_path):
    from cutterdyn.stages.case_basins import run_case_basins
    from cutterdyn.stages.model_record import run_model_record

    cfg = load_config(CONFIG)
    run_model_record(cfg, "bautin", tmp_path / "bautin.json")
    summary = run_case_basins(cfg, "bistable", tmp_path, tmp_path / "bautin.json")
    rows = list(csv.DictReader((tmp_path / "bistable_basins.csv").open()))
    assert len(rows) == 15 * 15 and summary["states"] == ["u", "v"] and summary["equilibrium"] == [0.0, 0.0]
    rho = np.hypot([float(r["du"]) for r in rows], [float(r["dv"]) for r in rows])
    outcome = np.array([r["outcome"] for r in rows])
    clear = np.abs(rho - np.sqrt(0.5)) > 0.1  # away from the boundary, where the span decides
    inside = clear & (rho < np.sqrt(0.5)) & (rho > 0)
    outside = clear & (rho > np.sqrt(0.5))
    assert inside.sum() > 10 and outside.sum() > 100
    assert set(outcome[inside]) == {"decays"}
    assert set(outcome[outside]) == {"limit_cycle"}
    assert json.loads((tmp_path / "bistable_basins.json").read_text())["counts"] == summary["counts"]
    assert (tmp_path / "bistable_basins.png").stat().st_size > 0


@pytest.mark.parametrize("states, says", [(["u", "q"], "'q' is no state"), (["u", "u"], "one state twice")])
def test_basins_over_a_wrong_pair_of_states_is_a_config_error_naming_it(states, says):
    raw = yaml.safe_load(CONFIG.read_text())
    raw["cases"]["bistable"]["basins"]["states"] = states
    with pytest.raises(ConfigError) as err:
        validate_config(raw)
    assert err.value.key == "cases.bistable.basins.states" and says in str(err.value)
