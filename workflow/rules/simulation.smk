rule simulate:
    """Every figure case under every variant: trajectories, figures, classified outcomes."""
    input:
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        code=package_sources(
            "simulation.py", "cases.py", "linear.py", "plotting.py", "stages.py", "io.py",
            "claims.py", "data/claims.yaml", "model.py"
        ),
    output:
        summary="results/simulations/{scenario}/summary.csv",
        claims="results/simulations/{scenario}/claim_values.json",
        trajectories=expand("results/simulations/{{scenario}}/{case}.csv", case=CASES),
        figures=expand(
            "results/simulations/{{scenario}}/{case}_{variant}.{ext}",
            case=CASES,
            variant=VARIANTS,
            ext=["png", "svg"],
        ),
    params:
        variants=VARIANTS,
        simulation=SIMULATION,
        title=lambda wildcards: f"scenario {wildcards.scenario}",
        out_dir=lambda wildcards: f"results/simulations/{wildcards.scenario}",
    log:
        "logs/simulation/{scenario}.log",
    benchmark:
        "results/benchmarks/simulation/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/simulate.py"
