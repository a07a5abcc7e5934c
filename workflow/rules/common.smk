# Helpers shared by all rules. The config is validated here, before anything runs;
# a bad value stops the workflow with one line naming the key and the value.
import sys
from pathlib import Path

from cutterdyn.pipeline.loader import ConfigError, load_yaml
from cutterdyn.pipeline.selection import chart_axes, claims_scenario, detail_scenarios, run_calibrations
from cutterdyn.pipeline.scenarios import scenario_laws, scenario_spec
from cutterdyn.pipeline.config import validate_config
from cutterdyn.pipeline.environment import EnvironmentMismatch, check_environment
from cutterdyn.intermediates import IntermediateError
from cutterdyn.files import verify_tree
from cutterdyn.names import SYSTEMS, VARIANTS as MODEL_VARIANTS
from cutterdyn.pipeline.sources import script_sources

try:
    # Snakemake has merged the files already, keeping the last of a duplicated key: read each
    # again strictly, so that a duplicate is an error naming the key and its line.
    for _file in workflow.configfiles:
        load_yaml(_file)
    CONFIG = validate_config(config)
    # Every result file as its stage wrote it: one changed behind Snakemake's back (which an
    # unchanged modification time hides from it) stops the run here, naming the file. Only in
    # the main process: a job's own process (on a cluster) may meet a file mid-write.
    if workflow.is_main_process:
        verify_tree("results")
        # The running packages against the lock: one line per difference, an error when strict.
        for _line in check_environment(Path(workflow.basedir) / "requirements.lock",
                                       bool(CONFIG["run"].get("strict_environment", False))):
            print(_line, file=sys.stderr)
except (ConfigError, IntermediateError, EnvironmentMismatch) as _err:
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)

VARIANTS = CONFIG["run"]["variants"]
SCENARIOS = CONFIG["run"]["scenarios"]
# The scenarios whose design chart, chi sweep and basins are computed (run.detail).
DETAIL_SCENARIOS = detail_scenarios(CONFIG)
CALIBRATIONS = CONFIG.get("calibrations", {})
# Calibrations fitted and compared, each under both model variants; a calibration's
# scenario takes the fit under its configured variant.
RUN_CALIBRATIONS = run_calibrations(CONFIG)
FIT_VARIANTS = list(MODEL_VARIANTS)
FIT_PATTERN = "results/calibration/{calibration}/{variant}/fit.json"
MODEL_PATTERN = "results/derivation/model_{variant}_{system}.json"
# Every stage reads the models of both variants (the derivation writes them all).
MODEL_FILES = expand(MODEL_PATTERN, variant=MODEL_VARIANTS, system=SYSTEMS)
# The compiled-kernel record: an input of every rule that integrates, so that its job finds
# the kernels compiled (the record names the cached module of each template).
KERNELS = "results/kernels.json"
# A scenario with its own controller or load law reads its own models (rule laws); a
# calibration, those of its base scenario.
LAW_PATTERN = "results/laws/{lawset}/model_{variant}_{system}.json"
LAW_SETS = [n for n in [*CONFIG["scenarios"], *CALIBRATIONS] if scenario_laws(CONFIG, n)]
# Every stage that judges claims writes one of these per scenario.
CASES = list(CONFIG.get("simulation", {}).get("cases", {}))
# The simulation settings the computing rules see: the figure captions are left out, as
# only the report shows them (so editing a caption reruns the report alone).
SIMULATION = {
    **CONFIG.get("simulation", {}),
    "cases": {name: {k: v for k, v in case.items() if k != "caption"}
              for name, case in CONFIG.get("simulation", {}).get("cases", {}).items()},
}
# (Kc, Kn) of each continued branch, formatted as in the file names (the original
# system has no feedback: Kc = Kn = 0).
# The design chart's figures: one per held value, and in temperature where x is R.
_CHART_X, _, _CHART_AT, _CHART_AT_VALUES = chart_axes(CONFIG.get("chart", {}))
_CHART_NAMES = ["chart", "chart_T"] if _CHART_X == "R" else ["chart"]
CHART_FIGURES = (_CHART_NAMES if len(_CHART_AT_VALUES) == 1
                 else [f"{n}_{_CHART_AT}{k:g}" for k in _CHART_AT_VALUES for n in _CHART_NAMES])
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
    lawset="|".join(LAW_SETS) or "no-laws",
    calibration="|".join(CALIBRATIONS) or "no-calibration",
    variant="|".join(MODEL_VARIANTS),


def models_of(name):
    """The model files a scenario's or a calibration's stages read."""
    if name not in LAW_SETS:
        return MODEL_FILES
    return expand(LAW_PATTERN, lawset=name, variant=MODEL_VARIANTS, system=SYSTEMS)


def scenario_models(wildcards):
    """The model files of the scenario of a job."""
    return models_of(wildcards.scenario)


def calibration_models():
    """The model files every calibration reads (each its base scenario's laws)."""
    return sorted({f for name in RUN_CALIBRATIONS for f in models_of(name)})


def scenario_fit(wildcards):
    """The fit a calibration scenario's parameters come from (none for a plain scenario)."""
    name = wildcards.scenario
    if name not in CALIBRATIONS:
        return []
    return [FIT_PATTERN.format(calibration=name, variant=CALIBRATIONS[name]["variant"])]


def rule_sources(script):
    """The package sources behind the adapter ``workflow/scripts/<script>.py`` (what it imports,
    its front end in ``cutterdyn.stages`` among them, all they import and the data they read),
    so that changing the science code reruns exactly the rules that use it."""
    return script_sources(Path(workflow.basedir) / "workflow" / "scripts" / f"{script}.py")


def basin_branch(wildcards):
    """The continued branch whose cycles the basin map overlays (the basin case's system and gains)."""
    case = CONFIG["simulation"]["cases"][CONFIG.get("basins", {}).get("case", "fig5")]
    if case["system"] == "original":
        kc, kn = "0", "0"
    else:
        kc, kn = f"{float(case.get('Kc', 0)):g}", f"{float(case.get('Kn', 0)):g}"
    return f"results/continuation/{wildcards.scenario}/branch_Kc{kc}_Kn{kn}.csv"


def benchmark_files():
    """The benchmark file of every job of the run (for the report's provenance section)."""
    files = [rules.derive.benchmark, rules.compile_kernels.benchmark, rules.typeset.benchmark, rules.claims.benchmark]
    files += expand(rules.laws.benchmark, lawset=[n for n in LAW_SETS if n in SCENARIOS or n in RUN_CALIBRATIONS])
    if RUN_CALIBRATIONS:
        files.append(rules.calibrate.benchmark)
    files.append(rules.critical_temperatures.benchmark)
    for rule_ in (rules.stability, rules.nonlinear, rules.simulate, rules.continuation):
        files += expand(rule_.benchmark, scenario=SCENARIOS)
    files += expand([rules.case_figures.benchmark, rules.chart.benchmark], scenario=DETAIL_SCENARIOS)
    for rule_ in (rules.chi_sweep, rules.basins):
        files += expand(rule_.benchmark, scenario=DETAIL_SCENARIOS, variant=VARIANTS)
    return [str(f) for f in files]


def report_inputs(wildcards):
    """Every result the report reads: all scenarios' claims, parameters, stability and
    continuation (the erratum shows each), the focus scenario's other stage outputs, every
    fit, and the benchmark of each job for the provenance section."""
    focus = claims_scenario(CONFIG)
    return {
        "claims": "results/claims.csv",
        "derivation": rules.derive.output,
        "parameters": expand(rules.stability.output.parameters, scenario=SCENARIOS),
        "fits": expand(FIT_PATTERN, calibration=RUN_CALIBRATIONS, variant=FIT_VARIANTS),
        "comparison": rules.calibrate.output.comparison if RUN_CALIBRATIONS else [],
        "stability": expand(rules.stability.output, scenario=SCENARIOS),
        "temperatures": rules.critical_temperatures.output,
        "nonlinear": expand(rules.nonlinear.output, scenario=focus),
        "simulations": expand([*rules.simulate.output, *rules.case_figures.output], scenario=focus),
        "continuation": expand(rules.continuation.output, scenario=SCENARIOS),
        "charts": expand(rules.chart.output, scenario=focus),
        "sweeps": expand(rules.chi_sweep.output, scenario=focus, variant=VARIANTS),
        "basins": expand(rules.basins.output, scenario=focus, variant=VARIANTS),
        "laws": [f"results/laws/{s}/laws.json" for s in SCENARIOS if s in LAW_SETS],
        "benchmarks": benchmark_files(),
    }


# Scheduling. The report waits for every job, so each rule's priority follows the work left
# after its job on the longest path to the report ("bottom level" list scheduling): the
# calibration, then the scenarios' chains (stability, nonlinear, simulation, continuation),
# the report's scenario's first, then the long leaves (design chart, typesetting), the short
# ones last. Left to itself Snakemake's greedy scheduler ran the other scenarios' chains
# last, one job after another, with a core idle before the report.
FOCUS = claims_scenario(CONFIG)
PRIORITY = {"compile_kernels": 9, "calibrate": 9, "chain": (8, 6), "continuation": (7, 4), "chart": 5, "typeset": 5,
            "basins": 3, "case_figures": 3, "chi_sweep": 2}


def scenario_priority(step):
    """The priority of a per-scenario rule's job (``PRIORITY[step]``: the report's scenario's, another's)."""
    focus, other = PRIORITY[step]
    return lambda wildcards: focus if wildcards.scenario == FOCUS else other
