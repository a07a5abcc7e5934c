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


rule compare_models:
    """Two configured models of one system side by side: the second's state equations audited
    against the first's, every claim of their scenarios judged under both."""
    input:
        models=comparison_records,
        analyses=comparison_analyses,
        code=rule_sources("compare_models"),
    output:
        record="results/study/comparisons/{comparison}.json",
        audit="results/study/comparisons/{comparison}_audit.csv",
        claims="results/study/comparisons/{comparison}_claims.csv",
    params:
        config=lambda wildcards: {"comparisons": {wildcards.comparison: COMPARISONS[wildcards.comparison]},
                                  "scenarios": {s: CONFIG["scenarios"][s]
                                                for s in COMPARISONS[wildcards.comparison]["scenarios"]},
                                  "claims": [c for c in MODEL_CLAIMS
                                             if c["scenario"] in COMPARISONS[wildcards.comparison]["scenarios"]]},
        out_dir=lambda wildcards: "results/study/comparisons",
    log:
        "logs/study/compare_{comparison}.log",
    benchmark:
        "results/benchmarks/study/compare_{comparison}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/compare_models.py"
