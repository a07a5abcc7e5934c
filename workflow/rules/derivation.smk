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


rule model_record:
    """One model of the study as the analysis uses it (the later jobs read it, none derives it again):
    by energies, every step of its derivation."""
    input:
        code=rule_sources("model_record"),
    output:
        "results/study/models/{model}.json",
    params:
        config=model_section,
    log:
        "logs/study/model_{model}.log",
    benchmark:
        "results/benchmarks/study/model_{model}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/model_record.py"
