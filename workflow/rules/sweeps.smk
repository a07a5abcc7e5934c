rule chi_sweep:
    """Every figure case over a grid of chi (batched, compiled): where each figure claim holds."""
    input:
        kernels=KERNELS,
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        lyapunov="results/nonlinear/{scenario}/lyapunov.csv",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        code=rule_sources("chi_sweep"),
    output:
        csv="results/sweeps/{scenario}/chi_{variant}.csv",
        json="results/sweeps/{scenario}/chi_{variant}.json",
        png="results/sweeps/{scenario}/chi_{variant}.png",
        svg="results/sweeps/{scenario}/chi_{variant}.svg",
        claims="results/sweeps/{scenario}/chi_claims_{variant}.csv",
        consistency="results/sweeps/{scenario}/chi_consistency_{variant}.json",
        claims_png="results/sweeps/{scenario}/chi_claims_{variant}.png",
        claims_svg="results/sweeps/{scenario}/chi_claims_{variant}.svg",
    params:
        simulation=SIMULATION,
    priority: PRIORITY["chi_sweep"]
    log:
        "logs/sweeps/{scenario}_chi_{variant}.log",
    benchmark:
        "results/benchmarks/sweeps/{scenario}_chi_{variant}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/chi_sweep.py"


rule basins:
    """Which initial conditions decay at the bistable case, on a 2-D slice (batched)."""
    input:
        kernels=KERNELS,
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        branch=basin_branch,
        code=rule_sources("basins"),
    output:
        csv="results/basins/{scenario}/basin_{variant}.csv",
        json="results/basins/{scenario}/basin_{variant}.json",
        png="results/basins/{scenario}/basin_{variant}.png",
        svg="results/basins/{scenario}/basin_{variant}.svg",
    params:
        simulation=SIMULATION,
        basins=CONFIG.get("basins", {}),
    priority: PRIORITY["basins"]
    log:
        "logs/basins/{scenario}_{variant}.log",
    benchmark:
        "results/benchmarks/basins/{scenario}_{variant}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/basins.py"


rule scenario_sweep:
    """Where a configured model's scenario's claims hold as its sweep's parameter runs over its range."""
    input:
        model=scenario_model_record,
        code=rule_sources("scenario_sweep"),
    output:
        record="results/study/{scenario}/sweep.json",
        table="results/study/{scenario}/sweep.csv",
        figure="results/study/{scenario}/sweep.png",
    params:
        config=lambda wildcards: {**model_section(wildcards),
                                  "claims": [c for c in MODEL_CLAIMS if c["scenario"] == wildcards.scenario]},
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}",
    priority: PRIORITY["chi_sweep"]
    log:
        "logs/study/sweep_{scenario}.log",
    benchmark:
        "results/benchmarks/study/sweep_{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/scenario_sweep.py"


rule case_basins:
    """A study case's basins of attraction over two of its states (the case's basins:)."""
    input:
        model=scenario_model_record,
        code=rule_sources("case_basins"),
    output:
        record="results/study/cases/{case}_basins.json",
        table="results/study/cases/{case}_basins.csv",
        figure="results/study/cases/{case}_basins.png",
    params:
        config=model_section,
        out_dir=lambda wildcards: "results/study/cases",
    priority: PRIORITY["basins"]
    log:
        "logs/study/basins_{case}.log",
    benchmark:
        "results/benchmarks/study/basins_{case}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/case_basins.py"
