rule continuation:
    """Every equilibrium and cycle branch in R, special points located, cross-checked by AUTO-07p."""
    input:
        kernels=KERNELS,
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        simulations="results/simulations/{scenario}/summary.csv",
        code=rule_sources("continuation"),
    output:
        branches=expand("results/continuation/{{scenario}}/branch_{tag}.csv", tag=BRANCH_TAGS),
        folds="results/continuation/{scenario}/folds.json",
        special_points="results/continuation/{scenario}/special_points.csv",
        crosscheck="results/continuation/{scenario}/crosscheck.csv",
        diagrams=expand(
            "results/continuation/{{scenario}}/diagram_{variant}.{ext}",
            variant=VARIANTS,
            ext=["png", "svg"],
        ),
        headline=multiext("results/continuation/{scenario}/diagram_headline", ".png", ".svg"),
    params:
        variants=VARIANTS,
        continuation=CONFIG.get("continuation", {}),
        simulation=SIMULATION,
        R_range=STABILITY.R_range,
        out_dir=lambda wildcards: f"results/continuation/{wildcards.scenario}",
    priority: scenario_priority("continuation")
    log:
        "logs/continuation/{scenario}.log",
    benchmark:
        "results/benchmarks/continuation/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/continuation.py"


rule scenario_analysis:
    """One scenario of a configured model: crossings, l1, the bifurcation picture and its diagram, AUTO's
    cross-check."""
    input:
        model=scenario_model_record,
        code=rule_sources("scenario_analysis"),
    output:
        analysis="results/study/{scenario}/analysis.json",
        special_points="results/study/{scenario}/special_points.csv",
        crosscheck="results/study/{scenario}/crosscheck.csv",
        diagram="results/study/{scenario}/diagram.png",
        diagram_svg="results/study/{scenario}/diagram.svg",
    params:
        config=analysis_section,
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}",
    # The cores shared among the study's analyses: AUTO's cross-check runs on them.
    threads: analysis_threads()
    priority: PRIORITY["scenario_analysis"]
    log:
        "logs/study/{scenario}.log",
    benchmark:
        "results/benchmarks/study/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/scenario_analysis.py"
