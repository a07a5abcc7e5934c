rule calibrate:
    """Fit a calibration's free parameters to its target claims, under each model variant."""
    input:
        models=calibration_models,
        code=package_sources(
            "calibration.py", "linear.py", "stability.py", "stages.py", "io.py", "claims.py",
            "data/claims.yaml", "model.py"
        ),
    output:
        # One job per calibration: a fit takes a few seconds, as long as a job's start-up.
        fits=expand(FIT_PATTERN, calibration="{calibration}", variant=FIT_VARIANTS),
    params:
        # The same targets and bounds under each variant.
        spec=lambda wildcards: CALIBRATIONS[wildcards.calibration],
        variants=FIT_VARIANTS,
        base=lambda wildcards: scenario_spec(CONFIG, CALIBRATIONS[wildcards.calibration]["base"])[
            "parameters"
        ],
        stability=CONFIG.get("stability", {}),
    priority: calibration_priority
    log:
        "logs/calibration/{calibration}.log",
    benchmark:
        "results/benchmarks/calibration/{calibration}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/calibrate.py"


rule calibration_comparison:
    """Every calibration side by side."""
    input:
        fits=expand(FIT_PATTERN, calibration=RUN_CALIBRATIONS, variant=FIT_VARIANTS),
        code=package_sources("stages.py", "io.py"),
    output:
        "results/calibration/comparison.csv",
    log:
        "logs/calibration/comparison.log",
    benchmark:
        "results/benchmarks/calibration/comparison.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/compare_calibrations.py"
