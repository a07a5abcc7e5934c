rule chart:
    """The controller design chart: Hopf, Bautin and fold-of-cycles curves, regions in (R, Kn) and in temperature."""
    input:
        kernels=KERNELS,
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        code=rule_sources("chart"),
    output:
        hopf=expand("results/charts/{{scenario}}/hopf_curve_{variant}.csv", variant=VARIANTS),
        bautin=expand("results/charts/{{scenario}}/bautin_{variant}.json", variant=VARIANTS),
        lpc=expand("results/charts/{{scenario}}/lpc_curve_{variant}.csv", variant=VARIANTS),
        regions=expand("results/charts/{{scenario}}/regions_{variant}.csv", variant=VARIANTS),
        summary="results/charts/{scenario}/chart.json",
        crosscheck="results/charts/{scenario}/crosscheck.csv",
        figures=expand(
            "results/charts/{{scenario}}/{name}_{variant}.{ext}",
            name=CHART_FIGURES,
            variant=VARIANTS,
            ext=["png", "svg"],
        ),
    params:
        variants=VARIANTS,
        chart=CONFIG.get("chart", {}),
        R_range=STABILITY.R_range,
        Kc_range=STABILITY.Kc_window,
        continuation=CONFIG.get("continuation", {}),
        nonlinear=CONFIG.get("nonlinear", {}),
        temperature=CONFIG.get("temperature", {}),
        simulation=SIMULATION,
        out_dir=lambda wildcards: f"results/charts/{wildcards.scenario}",
    priority: PRIORITY["chart"]
    log:
        "logs/charts/{scenario}.log",
    benchmark:
        "results/benchmarks/charts/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/chart.py"


rule scenario_chart:
    """A scenario's design chart over (its continuation parameter, chart.y), chart.held at its value."""
    input:
        model=scenario_model_record,
        code=rule_sources("scenario_chart"),
    output:
        record="results/study/{scenario}/chart.json",
        figure="results/study/{scenario}/chart.png",
    params:
        config=model_section,
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}",
    priority: PRIORITY["chart"]
    log:
        "logs/study/chart_{scenario}.log",
    benchmark:
        "results/benchmarks/study/chart_{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/scenario_chart.py"
