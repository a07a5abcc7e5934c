# Helpers shared by all rules. The config is validated here, before anything runs;
# a bad value stops the workflow with one line naming the key and the value.
import sys
from pathlib import Path

from cutterdyn.claims.claims import ClaimsError
from cutterdyn.pipeline.loader import ConfigError, load_yaml
from cutterdyn.linear.settings import StabilitySettings
from cutterdyn.pipeline.selection import branch_tag, chart_axes, claims_scenario, detail_scenarios
from cutterdyn.pipeline.selection import paper_scenarios, run_calibrations
from cutterdyn.pipeline.scenarios import is_model_scenario, scenario_laws, scenario_spec
from cutterdyn.pipeline.config import validate_config
from cutterdyn.pipeline.environment import check_disk_space, run_size_mb
from cutterdyn.names import SYSTEMS, VARIANTS as MODEL_VARIANTS
from cutterdyn.pipeline.sources import script_sources

try:
    # Snakemake has merged the files already, keeping the last of a duplicated key: read each
    # again strictly, so that a duplicate is an error naming the key and its line.
    for _file in workflow.configfiles:
        load_yaml(_file)
    CONFIG = validate_config(config)
except (ConfigError, ClaimsError) as _err:  # a bad config value, or damaged claims data
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)

VARIANTS = CONFIG["run"]["variants"]
# The run's scenarios of the paper's built-in model (its stages: derivation to report), and those
# of models the config gives by their equations or energies (models:, the model_* and scenario_*
# rules). A run may hold both; each kind writes its own report.
SCENARIOS = paper_scenarios(CONFIG)
MODEL_SCENARIOS = [_n for _n in CONFIG["run"]["scenarios"] if is_model_scenario(CONFIG, _n)]
try:
    # A full disk is said before any job, not by two empty job logs.
    check_disk_space(Path.cwd(), run_size_mb(len(SCENARIOS)))
except ConfigError as _err:
    sys.stderr.write(f"{_err}\n")
    sys.exit(1)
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
CHART_FIGURES = (_CHART_NAMES if len(_CHART_AT_VALUES or [None]) == 1
                 else [f"{n}_{_CHART_AT}{k:g}" for k in _CHART_AT_VALUES for n in _CHART_NAMES])
BRANCH_TAGS = [branch_tag(b) for b in CONFIG.get("continuation", {}).get("branches", [])]
# The linear analysis' settings: R_range is also the window of the continuation and the chart.
STABILITY = StabilitySettings.from_config(CONFIG.get("stability"))
STAGE_CLAIM_VALUES = [
    "results/stability/{scenario}/claim_values.json",
    "results/nonlinear/{scenario}/claim_values.json",
    "results/simulations/{scenario}/claim_values.json",
]


wildcard_constraints:
    scenario="|".join(SCENARIOS + MODEL_SCENARIOS),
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
    case = CONFIG["simulation"]["cases"][CONFIG["basins"]["case"]]
    return f"results/continuation/{wildcards.scenario}/branch_{branch_tag(case)}.csv"


# The uncertainty stage (config uncertainty:): which run scenarios it samples, in how many chunks.
UNCERTAINTY = CONFIG.get("uncertainty") or {}
UNCERTAINTY_SCENARIOS = [n for n in (UNCERTAINTY.get("scenarios") or {}) if n in SCENARIOS]


def uncertainty_variant(wildcards):
    """The model variant a scenario's samples are of: its own (a calibration's), else the first run's."""
    spec = UNCERTAINTY["scenarios"][wildcards.scenario]
    return spec.get("variant") or CALIBRATIONS.get(wildcards.scenario, {}).get("variant") or VARIANTS[0]


def uncertainty_chunks(wildcards):
    """The chunk files of a scenario's samples."""
    return expand("results/uncertainty/{scenario}/chunks/{chunk}.csv", scenario=wildcards.scenario,
                  chunk=range(int(UNCERTAINTY["chunks"])))


def uncertainty_design_chunks(design):
    """The chunk files of a scenario's smaller design ``design`` (bistable, figure_cases): an input
    function, empty where the uncertainty section does not configure that design."""

    def chunks(wildcards):
        if not UNCERTAINTY.get(design):
            return []
        return expand("results/uncertainty/{scenario}/chunks/{design}_{chunk}.csv", scenario=wildcards.scenario,
                      design=design, chunk=range(int(UNCERTAINTY["chunks"])))

    return chunks


# A chunk job's outputs beyond the main design's: each smaller design's blocks, where configured.
UNCERTAINTY_DESIGN_CHUNKS = {d: f"results/uncertainty/{{scenario}}/chunks/{d}_{{chunk}}.csv"
                             for d in ("bistable", "figure_cases") if UNCERTAINTY.get(d)}
# The gathered stage's figures and each smaller design's files, where configured.
UNCERTAINTY_OUTPUTS = (["verdicts.png", "tornado.png"]
                       + (["bistability.png", "bistable.csv"] if UNCERTAINTY.get("bistable") else [])
                       + (["figure_cases.csv"] if UNCERTAINTY.get("figure_cases") else []))


def uncertainty_fits(wildcards):
    """The fits a scenario's from_fit distributions read."""
    spec = UNCERTAINTY["scenarios"][wildcards.scenario]
    cals = sorted({d["from_fit"] for d in spec["parameters"].values() if isinstance(d, dict) and "from_fit" in d})
    return [FIT_PATTERN.format(calibration=c, variant=CALIBRATIONS[c]["variant"]) for c in cals]


# A study of configured models (models:): its claims (claims:), its cases (cases:) and charts
# (a scenario's chart:), each checked against the run's scenarios before anything runs.
MODELS = sorted({CONFIG["scenarios"][_name]["model"] for _name in MODEL_SCENARIOS})
MODEL_CLAIMS = CONFIG.get("claims", [])
MODEL_CASES = sorted(CONFIG.get("cases") or {})
MODEL_CHARTS = [_name for _name in MODEL_SCENARIOS if "chart" in CONFIG["scenarios"][_name]]
MODEL_SWEEPS = [_name for _name in MODEL_SCENARIOS if "sweep" in CONFIG["scenarios"][_name]]
MODEL_BASINS = [_case for _case in MODEL_CASES if "basins" in CONFIG["cases"][_case]]
MODEL_CALIBRATIONS = [_name for _name in MODEL_SCENARIOS if "calibration" in CONFIG["scenarios"][_name]]
if MODEL_SCENARIOS:
    for _case, _spec in (CONFIG.get("cases") or {}).items():
        if _spec["scenario"] not in MODEL_SCENARIOS:
            sys.stderr.write(f"config error: cases.{_case}.scenario = {_spec['scenario']!r}: is not one of run.scenarios "
                             f"({', '.join(MODEL_SCENARIOS)})\n")
            sys.exit(1)
    for _i, _claim in enumerate(MODEL_CLAIMS):
        if _claim["measure"] == "outcome" and _claim.get("case") not in MODEL_CASES:
            sys.stderr.write(f"config error: claims[{_i}].case = {_claim.get('case')!r}: an outcome claim names one of "
                             f"the cases ({', '.join(MODEL_CASES) or 'the config has none'})\n")
            sys.exit(1)
    for _i, _claim in enumerate(MODEL_CLAIMS):
        if _claim["scenario"] not in MODEL_SCENARIOS:
            sys.stderr.write(f"config error: claims[{_i}].scenario = {_claim['scenario']!r}: is not one of run.scenarios "
                             f"({', '.join(MODEL_SCENARIOS)})\n")
            sys.exit(1)
    for _name in MODEL_SCENARIOS:
        if "range" not in CONFIG["scenarios"][_name]:
            sys.stderr.write(f"config error: scenarios.{_name}.range: required: the range of the scenario's "
                             "continuation parameter that the study analyses\n")
            sys.exit(1)


def scenario_model_record(wildcards):
    """The model record (model_record's) of a scenario's model, or of a case's scenario's."""
    scenario = CONFIG["cases"][wildcards.case]["scenario"] if hasattr(wildcards, "case") else wildcards.scenario
    return f"results/study/models/{CONFIG['scenarios'][scenario]['model']}.json"


def model_section(wildcards):
    """The part of the config a configured model's job reads, and so reruns for (its params): the model, the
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


def analysis_section(wildcards):
    """A scenario analysis's part of the config (its params): its model's and scenario's
    (:func:`model_section`) and the continuation settings its picture and cross-check take."""
    return {**model_section(wildcards), "continuation": CONFIG.get("continuation") or {}}


def analysis_threads():
    """A study's scenario analysis's threads: the run's cores shared among its analyses (one study
    of one scenario takes both of two; AUTO's cross-check runs on them, its results the same). A
    cluster run (the SLURM profile) sets no total of cores: one each, as every other job."""
    from snakemake.exceptions import WorkflowError

    try:
        cores = workflow.cores
    except WorkflowError:
        return 1
    return max(1, cores // max(1, len(MODEL_SCENARIOS)))


def study_report_section():
    """The part of the config a study's report reads (its params): the title, the run's models and
    the claims' texts; an edit elsewhere does not rerun it."""
    out = {"models": {m: CONFIG["models"][m] for m in MODELS}, "claims": MODEL_CLAIMS}
    return {**out, "title": CONFIG["title"]} if "title" in CONFIG else out



# The configured models' scenarios the uncertainty stage samples (uncertainty.scenarios).
MODEL_UNCERTAINTY = [n for n in (UNCERTAINTY.get("scenarios") or {}) if n in MODEL_SCENARIOS]


def model_uncertainty_section(wildcards):
    """What a configured model's uncertainty job reads: its model and scenario, the design's size
    and seed, its scenario's distributions and claims."""
    u = {k: UNCERTAINTY[k] for k in ("n", "seed") if k in UNCERTAINTY}
    claims = [c for c in MODEL_CLAIMS if c["scenario"] == wildcards.scenario]
    return {**model_section(wildcards), "claims": claims,
            "uncertainty": {**u, "scenarios": {wildcards.scenario: UNCERTAINTY["scenarios"][wildcards.scenario]}}}


# Two configured models of one system compared (comparisons:, each naming a scenario of each).
COMPARISONS = (CONFIG.get("comparisons") or {}) if MODEL_SCENARIOS else {}


def comparison_records(wildcards):
    """The model records of a comparison's two scenarios' models, in its order."""
    return [f"results/study/models/{CONFIG['scenarios'][s]['model']}.json"
            for s in COMPARISONS[wildcards.comparison]["scenarios"]]


def comparison_analyses(wildcards):
    """The analyses of a comparison's two scenarios, in its order."""
    return [f"results/study/{s}/analysis.json" for s in COMPARISONS[wildcards.comparison]["scenarios"]]


wildcard_constraints:
    comparison="|".join(COMPARISONS) or "no-comparisons",
    case="|".join(MODEL_CASES) or "no-cases",
    model="|".join(MODELS) or "no-models",


def say_failed_jobs(snakemake_log):
    """Print the last line of each failed job's log: a stage's one-line error (a model whose
    derivation fails, a bad value only its stage can see), which Snakemake leaves in the log."""
    import re

    logs, text = [], ""
    for f in [snakemake_log] if isinstance(snakemake_log, (str, Path)) else list(snakemake_log or []):
        try:
            text += Path(f).read_text(errors="replace")
        except OSError:
            pass
    for match in re.finditer(r"^\s*log: (.+?) \(check log file", text, re.M):
        logs.extend(p.strip() for p in match.group(1).split(","))
    for path in dict.fromkeys(logs):
        try:
            lines = [ln for ln in Path(path).read_text(errors="replace").splitlines() if ln.strip()]
        except OSError:
            continue
        if lines:
            sys.stderr.write(f"{path}: {lines[-1]}\n")
