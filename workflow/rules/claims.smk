rule claims:
    """Judge every claim of the paper against the computed values, per scenario."""
    input:
        audit="results/derivation/audit.csv",
        values=expand(STAGE_CLAIM_VALUES, scenario=SCENARIOS),
        code=rule_sources("claims"),
    output:
        "results/claims.csv",
    params:
        variants=VARIANTS,
        scenarios=SCENARIOS,
        value_patterns=lambda wildcards: STAGE_CLAIM_VALUES,
        fitted={name: cal["targets"] for name, cal in CALIBRATIONS.items()},
    log:
        "logs/claims.log",
    benchmark:
        "results/benchmarks/claims.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/claims.py"


rule model_claims:
    """The study's claims, each judged against its scenario's analysis."""
    input:
        analyses=expand("results/study/{scenario}/analysis.json", scenario=MODEL_SCENARIOS),
        cases=expand("results/study/cases/{case}.json", case=MODEL_CASES),
        code=rule_sources("model_claims"),
    output:
        "results/study/claims.csv",
    params:
        claims=MODEL_CLAIMS,
    log:
        "logs/study/claims.log",
    benchmark:
        "results/benchmarks/study/claims.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/model_claims.py"
