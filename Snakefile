# cutterdyn: regenerate the whole analysis with `snakemake --cores 2`.
# Runs from any directory: snakemake -s PATH/TO/Snakefile -d WORKDIR --configfile MY.yaml
from snakemake.utils import min_version

min_version("9.0")


configfile: f"{workflow.basedir}/config.yaml"


report: "report/workflow.rst"


# One workflow for every config: the rules are the same whatever the config, and the config's
# run.scenarios select the jobs (the paper's built-in model's stages, or those of the models the
# config gives by their equations or energies, a study).
include: "workflow/rules/common.smk"
include: "workflow/rules/startup.smk"
include: "workflow/rules/priorities.smk"
include: "workflow/rules/derivation.smk"
include: "workflow/rules/laws.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/stability.smk"
include: "workflow/rules/nonlinear.smk"
include: "workflow/rules/simulation.smk"
include: "workflow/rules/continuation.smk"
include: "workflow/rules/chart.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/uncertainty.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/report_inputs.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        PAPER_TARGETS if SCENARIOS else [],
        STUDY_TARGETS if MODEL_SCENARIOS else [],


onerror:
    say_failed_jobs(log)
