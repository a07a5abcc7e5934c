# Helpers shared by all rules. The config is validated here, before anything runs;
# a bad value stops the workflow with one line naming the key and the value.
import sys
from pathlib import Path

import cutterdyn
from cutterdyn.config import ConfigError, validate_config

try:
    CONFIG = validate_config(config)
except ConfigError as _err:
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)

PACKAGE_DIR = Path(cutterdyn.__file__).parent
VARIANTS = CONFIG["run"]["variants"]
SCENARIOS = CONFIG["run"]["scenarios"]
SYSTEMS = ["original", "controlled"]
MODEL_PATTERN = "results/derivation/model_{variant}_{system}.json"


def claims_scenario():
    """The scenario the claims table judges."""
    return CONFIG["run"].get("claims_scenario", SCENARIOS[0])


def package_sources(*names):
    """Absolute paths of the package sources a rule depends on (files or folders),
    so that changing the science code reruns exactly the rules that use it."""
    paths = []
    for name in names:
        p = PACKAGE_DIR / name
        paths += sorted(str(f) for f in p.rglob("*.py")) if p.is_dir() else [str(p)]
    return paths
