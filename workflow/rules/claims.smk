rule claims:
    """Judge every claim of the paper against the computed values."""
    input:
        audit="results/derivation/audit.csv",
        code=package_sources("claims.py", "audit.py", "data/claims.yaml"),
    output:
        "results/claims.csv",
    params:
        variants=VARIANTS,
        scenario=claims_scenario(),
        values=[],
    log:
        "logs/claims.log",
    benchmark:
        "results/benchmarks/claims.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/claims.py"
