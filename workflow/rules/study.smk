# A study's stages, in place of the paper's: each model's derivation record, each scenario's
# analysis, the claims judged, the report.


rule study_model:
    """One model of the study as the analysis uses it (the later jobs read it, none derives it again):
    by energies, every step of its derivation."""
    input:
        code=rule_sources("study_model"),
    output:
        "results/study/models/{model}.json",
    params:
        config=study_section,
    log:
        "logs/study/model_{model}.log",
    benchmark:
        "results/benchmarks/study/model_{model}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_model.py"


rule study_analysis:
    """One scenario of a configured model: crossings, l1, the bifurcation picture and its diagram, AUTO's
    cross-check."""
    input:
        model=scenario_model_record,
        code=rule_sources("study_analysis"),
    output:
        analysis="results/study/{scenario}/analysis.json",
        special_points="results/study/{scenario}/special_points.csv",
        crosscheck="results/study/{scenario}/crosscheck.csv",
        diagram="results/study/{scenario}/diagram.png",
        diagram_svg="results/study/{scenario}/diagram.svg",
    params:
        config=study_section,
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}",
    log:
        "logs/study/{scenario}.log",
    benchmark:
        "results/benchmarks/study/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_analysis.py"


rule study_chart:
    """A scenario's design chart over (its continuation parameter, chart.y), chart.held at its value."""
    input:
        model=scenario_model_record,
        code=rule_sources("study_chart"),
    output:
        record="results/study/{scenario}/chart.json",
        figure="results/study/{scenario}/chart.png",
    params:
        config=study_section,
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}",
    log:
        "logs/study/chart_{scenario}.log",
    benchmark:
        "results/benchmarks/study/chart_{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_chart.py"


rule study_case:
    """One simulated case: a trajectory from the scenario's equilibrium, classified (chaos among the outcomes)."""
    input:
        model=scenario_model_record,
        code=rule_sources("study_case"),
    output:
        summary="results/study/cases/{case}.json",
        trajectory="results/study/cases/{case}.csv",
        figure="results/study/cases/{case}.png",
    params:
        config=study_section,
        out_dir=lambda wildcards: "results/study/cases",
    log:
        "logs/study/case_{case}.log",
    benchmark:
        "results/benchmarks/study/case_{case}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_case.py"


rule study_claims:
    """The study's claims, each judged against its scenario's analysis."""
    input:
        analyses=expand("results/study/{scenario}/analysis.json", scenario=SCENARIOS),
        cases=expand("results/study/cases/{case}.json", case=CASES),
        code=rule_sources("study_claims"),
    output:
        "results/study/claims.csv",
    params:
        claims=STUDY_CLAIMS,
    log:
        "logs/study/claims.log",
    benchmark:
        "results/benchmarks/study/claims.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_claims.py"


rule study_report:
    """The study's report: its models, its claims with verdicts, each scenario's analysis."""
    input:
        claims="results/study/claims.csv",
        models=expand("results/study/models/{model}.json", model=MODELS),
        analyses=expand("results/study/{scenario}/analysis.json", scenario=SCENARIOS),
        crosschecks=expand("results/study/{scenario}/crosscheck.csv", scenario=SCENARIOS),
        diagrams=expand("results/study/{scenario}/diagram.png", scenario=SCENARIOS),
        cases=expand("results/study/cases/{case}.json", case=CASES),
        figures=expand("results/study/cases/{case}.png", case=CASES),
        charts=expand("results/study/{scenario}/chart.json", scenario=CHARTS),
        chart_figures=expand("results/study/{scenario}/chart.png", scenario=CHARTS),
        templates=Path(workflow.basedir) / "report" / "study.html.j2",
        code=rule_sources("study_report"),
    output:
        html="results/study/report.html",
        pdf="results/study/report.pdf",
    params:
        config=CONFIG,
        template_dir=Path(workflow.basedir) / "report",
    log:
        "logs/study/report.log",
    benchmark:
        "results/benchmarks/study/report.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/study_report.py"
