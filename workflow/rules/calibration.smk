rule calibrate:
    """Fit a calibration's free parameters to its target claims."""
    input:
        models=calibration_models,
        code=package_sources(
            "calibration.py", "linear.py", "stability.py", "stages.py", "io.py", "claims.py",
            "data/claims.yaml", "model.py"
        ),
    output:
        FIT_PATTERN,
    params:
        # The same targets and bounds under each variant.
        spec=lambda wildcards: {**CALIBRATIONS[wildcards.calibration], "variant": wildcards.variant},
        base=lambda wildcards: scenario_spec(CONFIG, CALIBRATIONS[wildcards.calibration]["base"])[
            "parameters"
        ],
        stability=CONFIG.get("stability", {}),
    priority: calibration_priority
    log:
        "logs/calibration/{calibration}_{variant}.log",
    benchmark:
        "results/benchmarks/calibration/{calibration}_{variant}.tsv"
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
