# Helpers shared by all rules. The config is validated here, before anything runs;
# a bad value stops the workflow with one line naming the key and the value.
import sys
from pathlib import Path

import cutterdyn
from cutterdyn.config import ConfigError, scenario_spec, validate_config

try:
    CONFIG = validate_config(config)
except ConfigError as _err:
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)

PACKAGE_DIR = Path(cutterdyn.__file__).parent
VARIANTS = CONFIG["run"]["variants"]
SCENARIOS = CONFIG["run"]["scenarios"]
SYSTEMS = ["original", "controlled"]
CALIBRATIONS = CONFIG.get("calibrations", {})
MODEL_PATTERN = "results/derivation/model_{variant}_{system}.json"
# Every stage that judges claims writes one of these per scenario.
CASES = list(CONFIG.get("simulation", {}).get("cases", {}))
# (Kc, Kn) of each continued branch, formatted as in the file names (the original
# system has no feedback: Kc = Kn = 0).
BRANCHES = [
    (f"{float(b.get('Kc', 0)):g}", f"{float(b.get('Kn', 0)):g}") if b["system"] == "controlled" else ("0", "0")
    for b in CONFIG.get("continuation", {}).get("branches", [])
]
STAGE_CLAIM_VALUES = [
    "results/stability/{scenario}/claim_values.json",
    "results/nonlinear/{scenario}/claim_values.json",
    "results/simulations/{scenario}/claim_values.json",
]


wildcard_constraints:
    scenario="|".join(SCENARIOS),
    calibration="|".join(CALIBRATIONS) or "no-calibration",
    variant="derived|printed",


def scenario_fit(wildcards):
    """The fit a calibration scenario's parameters come from (none for a plain scenario)."""
    name = wildcards.scenario
    return [f"results/calibration/{name}/fit.json"] if name in CALIBRATIONS else []


def package_sources(*names):
    """Absolute paths of the package sources a rule depends on (files or folders),
    so that changing the science code reruns exactly the rules that use it."""
    paths = []
    for name in names:
        p = PACKAGE_DIR / name
        paths += sorted(str(f) for f in p.rglob("*.py")) if p.is_dir() else [str(p)]
    return paths


def basin_branch(wildcards):
    """The continued branch whose cycles the basin map overlays (the basin case's system and gains)."""
    case = CONFIG["simulation"]["cases"][CONFIG.get("basins", {}).get("case", "fig5")]
    if case["system"] == "original":
        kc, kn = "0", "0"
    else:
        kc, kn = f"{float(case.get('Kc', 0)):g}", f"{float(case.get('Kn', 0)):g}"
    return f"results/continuation/{wildcards.scenario}/branch_Kc{kc}_Kn{kn}.csv"
