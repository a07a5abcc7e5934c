rule laws:
    """A scenario's state models under its own controller and load laws (in place of eqs 26 and 17)."""
    input:
        models=MODEL_FILES,
        code=rule_sources("laws"),
    output:
        models=expand(
            "results/laws/{{lawset}}/model_{variant}_{system}.json",
            variant=MODEL_VARIANTS,
            system=SYSTEMS,
        ),
        summary="results/laws/{lawset}/laws.json",
    params:
        laws=lambda wildcards: scenario_laws(CONFIG, wildcards.lawset),
        model_pattern=lambda wildcards: f"results/laws/{wildcards.lawset}/model_{{variant}}_{{system}}.json",
    log:
        "logs/laws/{lawset}.log",
    benchmark:
        "results/benchmarks/laws/{lawset}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/laws.py"
