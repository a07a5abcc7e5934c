rule derive:
    """Lagrange–Maxwell derivation, Park transform, state models and the audit."""
    input:
        code=rule_sources("derive"),
    output:
        steps="results/derivation/steps.json",
        tex="results/derivation/derivation.tex",
        audit="results/derivation/audit.csv",
        models=MODEL_FILES,
    params:
        model_pattern=lambda wildcards: MODEL_PATTERN,
    log:
        "logs/derive.log",
    benchmark:
        "results/benchmarks/derive.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/derive.py"
