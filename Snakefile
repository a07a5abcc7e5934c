# cutterdyn: regenerate the whole analysis with `snakemake --cores 2`.
# Runs from any directory: snakemake -s PATH/TO/Snakefile -d WORKDIR --configfile MY.yaml
from snakemake.utils import min_version

min_version("9.0")


configfile: f"{workflow.basedir}/config.yaml"


report: "report/workflow.rst"


# A study (every run scenario of a model the config gives by its equations) has stages of its
# own; otherwise the paper's analysis runs.
from cutterdyn.pipeline.selection import study_scenarios

if study_scenarios(config):

    include: "workflow/rules/study_common.smk"
    include: "workflow/rules/study.smk"

    rule all:
        default_target: True
        input:
            STUDY_TARGETS,

else:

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
            "results/derivation/audit.csv",
            "results/claims.csv",
            "results/report/report.html",
            "results/report/report.pdf",
            expand("results/stability/{scenario}/hopf_points.csv", scenario=SCENARIOS),
            expand("results/stability/{scenario}/critical_temperatures.csv", scenario=SCENARIOS),
            expand("results/nonlinear/{scenario}/normal_form.json", scenario=SCENARIOS),
            expand("results/simulations/{scenario}/summary.csv", scenario=SCENARIOS),
            expand(rules.case_figures.output, scenario=DETAIL_SCENARIOS),
            expand("results/continuation/{scenario}/folds.json", scenario=SCENARIOS),
            expand("results/charts/{scenario}/chart.json", scenario=DETAIL_SCENARIOS),
            expand("results/sweeps/{scenario}/chi_{variant}.json", scenario=DETAIL_SCENARIOS, variant=VARIANTS),
            expand("results/basins/{scenario}/basin_{variant}.json", scenario=DETAIL_SCENARIOS, variant=VARIANTS),
            "results/calibration/comparison.csv" if RUN_CALIBRATIONS else [],
            expand("results/uncertainty/{scenario}/summary.json", scenario=UNCERTAINTY_SCENARIOS),
