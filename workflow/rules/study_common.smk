# Helpers of a study's rules (study.smk): a config whose run.scenarios are all of models the config
# gives by their equations or energies (models:), with its own claims (claims:). The config is validated here,
# before anything runs; a bad value stops the workflow with one line naming the key and the value.
import sys
from pathlib import Path

from cutterdyn.pipeline.loader import ConfigError, load_yaml
from cutterdyn.pipeline.config import validate_config
from cutterdyn.pipeline.sources import script_sources

try:
    for _file in workflow.configfiles:
        load_yaml(_file)
    CONFIG = validate_config(config)
except ConfigError as _err:
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)

SCENARIOS = CONFIG["run"]["scenarios"]
MODELS = sorted({CONFIG["scenarios"][_name]["model"] for _name in SCENARIOS})
STUDY_CLAIMS = CONFIG.get("claims", [])
CASES = sorted(CONFIG.get("cases") or {})
CHARTS = [_name for _name in SCENARIOS if "chart" in CONFIG["scenarios"][_name]]
for _case, _spec in (CONFIG.get("cases") or {}).items():
    if _spec["scenario"] not in SCENARIOS:
        sys.stderr.write(f"config error: cases.{_case}.scenario = {_spec['scenario']!r}: is not one of run.scenarios "
                         f"({', '.join(SCENARIOS)})\n")
        sys.exit(1)
for _i, _claim in enumerate(STUDY_CLAIMS):
    if _claim["measure"] == "outcome" and _claim.get("case") not in CASES:
        sys.stderr.write(f"config error: claims[{_i}].case = {_claim.get('case')!r}: an outcome claim names one of "
                         f"the cases ({', '.join(CASES) or 'the config has none'})\n")
        sys.exit(1)
for _i, _claim in enumerate(STUDY_CLAIMS):
    if _claim["scenario"] not in SCENARIOS:
        sys.stderr.write(f"config error: claims[{_i}].scenario = {_claim['scenario']!r}: is not one of run.scenarios "
                         f"({', '.join(SCENARIOS)})\n")
        sys.exit(1)
for _name in SCENARIOS:
    if "range" not in CONFIG["scenarios"][_name]:
        sys.stderr.write(f"config error: scenarios.{_name}.range: required: the range of the scenario's "
                         "continuation parameter that the study analyses\n")
        sys.exit(1)

#: What a study's run makes (the Snakefile's rule all; an included file cannot name the default target).
STUDY_TARGETS = ["results/study/claims.csv", "results/study/report.html", "results/study/report.pdf"]


def scenario_model_record(wildcards):
    """The model record (study_model's) of a scenario's model, or of a case's scenario's."""
    scenario = CONFIG["cases"][wildcards.case]["scenario"] if hasattr(wildcards, "case") else wildcards.scenario
    return f"results/study/models/{CONFIG['scenarios'][scenario]['model']}.json"


def rule_sources(script):
    """The package sources behind a study rule's adapter (changing them reruns the rule)."""
    return script_sources(Path(workflow.basedir) / "workflow" / "scripts" / f"{script}.py")


def study_section(wildcards):
    """The part of the config a study job reads, and so reruns for (its params): the model, the
    scenario (with a case, the case and the simulation settings), never the whole config."""
    out = {}
    if hasattr(wildcards, "case"):
        out["cases"] = {wildcards.case: CONFIG["cases"][wildcards.case]}
        out["simulation"] = CONFIG.get("simulation") or {}
        scenario = CONFIG["cases"][wildcards.case]["scenario"]
    else:
        scenario = getattr(wildcards, "scenario", None)
    if scenario is not None:
        out["scenarios"] = {scenario: CONFIG["scenarios"][scenario]}
    model = CONFIG["scenarios"][scenario]["model"] if scenario is not None else wildcards.model
    out["models"] = {model: CONFIG["models"][model]}
    return out
