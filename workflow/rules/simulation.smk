rule simulate:
    """Every figure case under every variant: trajectories and classified outcomes."""
    input:
        kernels=KERNELS,
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        code=rule_sources("simulate"),
    output:
        summary="results/simulations/{scenario}/summary.csv",
        claims="results/simulations/{scenario}/claim_values.json",
        trajectories=expand("results/simulations/{{scenario}}/{case}.csv", case=CASES),
    params:
        variants=VARIANTS,
        simulation=SIMULATION,
        out_dir=lambda wildcards: f"results/simulations/{wildcards.scenario}",
    priority: scenario_priority("chain")
    log:
        "logs/simulation/{scenario}.log",
    benchmark:
        "results/benchmarks/simulation/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/simulate.py"


rule case_figures:
    """The figure of every case (a detail scenario's: the report shows them), from its trajectories."""
    input:
        summary=rules.simulate.output.summary,
        trajectories=rules.simulate.output.trajectories,
        code=rule_sources("case_figures"),
    output:
        figures=expand(
            "results/simulations/{{scenario}}/{case}_{variant}.{ext}",
            case=CASES,
            variant=VARIANTS,
            ext=["png", "svg"],
        ),
    params:
        cases=CASES,
        variants=VARIANTS,
        title=lambda wildcards: f"scenario {wildcards.scenario}",
        out_dir=lambda wildcards: f"results/simulations/{wildcards.scenario}",
    priority: PRIORITY["case_figures"]
    log:
        "logs/simulation/{scenario}_figures.log",
    benchmark:
        "results/benchmarks/simulation/{scenario}_figures.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/case_figures.py"


rule compile_kernels:
    """Compile the model-independent integration kernels into the kernel cache, beside the
    derivation (the run's first job, which leaves the other core idle)."""
    input:
        code=rule_sources("compile_kernels"),
    output:
        KERNELS,
    priority: PRIORITY["compile_kernels"]
    log:
        "logs/compile_kernels.log",
    benchmark:
        "results/benchmarks/compile_kernels.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/compile_kernels.py"


rule simulate_case:
    """One simulated case: a trajectory from the scenario's equilibrium, classified (chaos among the outcomes)."""
    input:
        model=scenario_model_record,
        code=rule_sources("simulate_case"),
    output:
        summary="results/study/cases/{case}.json",
        trajectory="results/study/cases/{case}.csv",
        figure="results/study/cases/{case}.png",
    params:
        config=model_section,
        out_dir=lambda wildcards: "results/study/cases",
    priority: PRIORITY["simulate_case"]
    log:
        "logs/study/case_{case}.log",
    benchmark:
        "results/benchmarks/study/case_{case}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/simulate_case.py"
