rule stability:
    """Equilibria, crossings, Hopf points over R and over each gain, transversality and the stability map."""
    input:
        models=scenario_models,
        fit=scenario_fit,
        code=rule_sources("stability"),
    output:
        hopf="results/stability/{scenario}/hopf_points.csv",
        claims="results/stability/{scenario}/claim_values.json",
        equilibria="results/stability/{scenario}/equilibria.json",
        scan="results/stability/{scenario}/hurwitz_scan.csv",
        parameters="results/stability/{scenario}/parameters.json",
        gains="results/stability/{scenario}/gain_crossings.csv",
        maps=expand(
            "results/stability/{{scenario}}/stability_map_{variant}.{ext}",
            variant=VARIANTS,
            ext=["csv", "png", "svg"],
        ),
    params:
        scenario=lambda wildcards: scenario_spec(CONFIG, wildcards.scenario),
        variants=VARIANTS,
        stability=CONFIG.get("stability", {}),
        map_pattern=lambda wildcards: f"results/stability/{wildcards.scenario}/stability_map_{{variant}}",
    priority: scenario_priority("chain")
    log:
        "logs/stability/{scenario}.log",
    benchmark:
        "results/benchmarks/stability/{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/stability.py"


rule critical_temperatures:
    """Every stability boundary of every scenario as a critical winding temperature (copper law);
    one job for all: each scenario's takes milliseconds, a job's start-up half a second."""
    input:
        hopf=expand("results/stability/{scenario}/hopf_points.csv", scenario=SCENARIOS),
        code=rule_sources("critical_temperatures"),
    output:
        expand("results/stability/{scenario}/critical_temperatures.csv", scenario=SCENARIOS),
    params:
        temperature=CONFIG["temperature"],
    log:
        "logs/temperature.log",
    benchmark:
        "results/benchmarks/temperature.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/critical_temperatures.py"
