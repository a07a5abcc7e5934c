rule calibrate:
    """Fit a calibration's free parameters to its target claims."""
    input:
        models=expand(MODEL_PATTERN, variant=["derived", "printed"], system=SYSTEMS),
        code=package_sources(
            "calibration.py", "linear.py", "stability.py", "stages.py", "io.py", "claims.py",
            "data/claims.yaml", "model.py"
        ),
    output:
        "results/calibration/{calibration}/fit.json",
    params:
        spec=lambda wildcards: CALIBRATIONS[wildcards.calibration],
        base=lambda wildcards: scenario_spec(CONFIG, CALIBRATIONS[wildcards.calibration]["base"])[
            "parameters"
        ],
        stability=CONFIG.get("stability", {}),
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
        fits=expand("results/calibration/{calibration}/fit.json", calibration=CALIBRATIONS),
        code=package_sources("stages.py", "io.py"),
    output:
        "results/calibration/comparison.csv",
    log:
        "logs/calibration/comparison.log",
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/compare_calibrations.py"
