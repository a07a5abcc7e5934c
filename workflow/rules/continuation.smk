rule continuation:
    """Branches of limit cycles continued in R from the Hopf points, and bifurcation diagrams."""
    input:
        models=MODEL_FILES,
        hopf="results/stability/{scenario}/hopf_points.csv",
        parameters="results/stability/{scenario}/parameters.json",
        normal_form="results/nonlinear/{scenario}/normal_form.json",
        simulations="results/simulations/{scenario}/summary.csv",
        code=package_sources(
            "continuation.py", "lyapunov.py", "linear.py", "plotting.py", "stages.py", "io.py", "model.py"
        ),
    output:
        branches=expand(
            "results/continuation/{{scenario}}/branch_Kc{Kc}_Kn{Kn}.csv",
            zip,
            Kc=[b[0] for b in BRANCHES],
            Kn=[b[1] for b in BRANCHES],
        ),
        folds="results/continuation/{scenario}/folds.json",
        diagrams=expand(
            "results/continuation/{{scenario}}/diagram_{variant}.{ext}",
            variant=VARIANTS,
            ext=["png", "svg"],
        ),
    params:
        variants=VARIANTS,
        continuation=CONFIG.get("continuation", {}),
        R_range=CONFIG.get("stability", {}).get("R_range", [0.01, 0.2]),
        out_dir=lambda wildcards: f"results/continuation/{wildcards.scenario}",
    log:
        "logs/continuation/{scenario}.log",
    benchmark:
        "results/benchmarks/continuation/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/continuation.py"
