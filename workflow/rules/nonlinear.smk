rule nonlinear:
    """First Lyapunov coefficient, Psi, and the multiple-scales normal form."""
    input:
        models=scenario_models,
        hopf="results/stability/{scenario}/hopf_points.csv",
        parameters="results/stability/{scenario}/parameters.json",
        code=rule_sources("nonlinear"),
    output:
        lyapunov="results/nonlinear/{scenario}/lyapunov.csv",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        steps="results/nonlinear/{scenario}/normal_form_steps.json",
        claims="results/nonlinear/{scenario}/claim_values.json",
    params:
        variants=VARIANTS,
        nonlinear=CONFIG.get("nonlinear", {}),
    priority: scenario_priority("chain")
    log:
        "logs/nonlinear/{scenario}.log",
    benchmark:
        "results/benchmarks/nonlinear/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/nonlinear.py"
