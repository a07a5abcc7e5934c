REPORT_TEMPLATES = Path(workflow.basedir) / "report"


rule typeset:
    """Typeset the report's equations ahead of it, beside the simulations and continuation."""
    input:
        derivation=rules.derive.output,
        steps=f"results/nonlinear/{claims_scenario(CONFIG)}/normal_form_steps.json",
        code=rule_sources("typeset"),
    output:
        "results/report/equations.json",
    params:
        focus=claims_scenario(CONFIG),
        variants=VARIANTS,
    priority: PRIORITY["typeset"]
    log:
        "logs/typeset.log",
    benchmark:
        "results/benchmarks/typeset.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/typeset.py"


rule report:
    """Render the report (HTML and PDF, one template set) from the results."""
    input:
        unpack(report_inputs),
        equations=rules.typeset.output[0],
        templates=sorted(str(p) for p in REPORT_TEMPLATES.glob("*.j2")) + [str(REPORT_TEMPLATES / "style.css")],
        code=rule_sources("report"),
    output:
        html=report("results/report/report.html", caption="../../report/report_html.rst", category="Report"),
        pdf=report("results/report/report.pdf", caption="../../report/report_pdf.rst", category="Report"),
    params:
        config=CONFIG,
    log:
        "logs/report.log",
    benchmark:
        "results/benchmarks/report.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/report.py"


rule model_report:
    """The study's report: its models, its claims with verdicts, each scenario's analysis."""
    input:
        claims="results/study/claims.csv",
        models=expand("results/study/models/{model}.json", model=MODELS),
        analyses=expand("results/study/{scenario}/analysis.json", scenario=MODEL_SCENARIOS),
        crosschecks=expand("results/study/{scenario}/crosscheck.csv", scenario=MODEL_SCENARIOS),
        diagrams=expand("results/study/{scenario}/diagram.png", scenario=MODEL_SCENARIOS),
        cases=expand("results/study/cases/{case}.json", case=MODEL_CASES),
        figures=expand("results/study/cases/{case}.png", case=MODEL_CASES),
        charts=expand("results/study/{scenario}/chart.json", scenario=MODEL_CHARTS),
        chart_figures=expand("results/study/{scenario}/chart.png", scenario=MODEL_CHARTS),
        comparisons=expand("results/study/comparisons/{comparison}.json", comparison=COMPARISONS),
        calibrations=expand("results/study/{scenario}/calibration.json", scenario=MODEL_CALIBRATIONS),
        basins=expand("results/study/cases/{case}_basins.json", case=MODEL_BASINS),
        basin_figures=expand("results/study/cases/{case}_basins.png", case=MODEL_BASINS),
        sweeps=expand("results/study/{scenario}/sweep.json", scenario=MODEL_SWEEPS),
        sweep_figures=expand("results/study/{scenario}/sweep.png", scenario=MODEL_SWEEPS),
        uncertainty=expand("results/study/{scenario}/uncertainty/summary.json", scenario=MODEL_UNCERTAINTY),
        uncertainty_figures=expand("results/study/{scenario}/uncertainty/{figure}.png", scenario=MODEL_UNCERTAINTY,
                                   figure=["verdicts", "tornado"]),
        templates=Path(workflow.basedir) / "report" / "study.html.j2",
        code=rule_sources("model_report"),
    output:
        html="results/study/report.html",
        pdf="results/study/report.pdf",
    params:
        config=study_report_section(),
        template_dir=Path(workflow.basedir) / "report",
    log:
        "logs/study/report.log",
    benchmark:
        "results/benchmarks/study/report.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/model_report.py"


# What a run makes (rule all's input): the paper's stages for its scenarios, a study's for configured models'.
PAPER_TARGETS = [
    "results/derivation/audit.csv",
    "results/claims.csv",
    "results/report/report.html",
    "results/report/report.pdf",
    *expand("results/stability/{scenario}/hopf_points.csv", scenario=SCENARIOS),
    *expand("results/stability/{scenario}/critical_temperatures.csv", scenario=SCENARIOS),
    *expand("results/nonlinear/{scenario}/normal_form.json", scenario=SCENARIOS),
    *expand("results/simulations/{scenario}/summary.csv", scenario=SCENARIOS),
    *expand(rules.case_figures.output, scenario=DETAIL_SCENARIOS),
    *expand("results/continuation/{scenario}/folds.json", scenario=SCENARIOS),
    *expand("results/charts/{scenario}/chart.json", scenario=DETAIL_SCENARIOS),
    *expand("results/sweeps/{scenario}/chi_{variant}.json", scenario=DETAIL_SCENARIOS, variant=VARIANTS),
    *expand("results/basins/{scenario}/basin_{variant}.json", scenario=DETAIL_SCENARIOS, variant=VARIANTS),
    *(["results/calibration/comparison.csv"] if RUN_CALIBRATIONS else []),
    *expand("results/uncertainty/{scenario}/summary.json", scenario=UNCERTAINTY_SCENARIOS),
]
STUDY_TARGETS = ["results/study/claims.csv", "results/study/report.html", "results/study/report.pdf"]
