if RUN_CALIBRATIONS:

    rule calibrate:
        """Fit every calibration's free parameters to its target claims, under each model variant,
        and set the fits side by side."""
        input:
            models=calibration_models(),
            code=rule_sources("calibrate"),
        output:
            # One job for them all: a fit takes 1-4 s, less than a job's start-up (imports,
            # models, the first evaluation) costs each.
            fits=expand(FIT_PATTERN, calibration=RUN_CALIBRATIONS, variant=FIT_VARIANTS),
            comparison="results/calibration/comparison.csv",
        params:
            # The same targets and bounds under each variant.
            specs={name: CALIBRATIONS[name] for name in RUN_CALIBRATIONS},
            models={name: models_of(name) for name in RUN_CALIBRATIONS},
            bases={name: scenario_spec(CONFIG, CALIBRATIONS[name]["base"])["parameters"]
                   for name in RUN_CALIBRATIONS},
            variants=FIT_VARIANTS,
            fit_pattern=lambda wildcards: FIT_PATTERN,
            stability=CONFIG.get("stability", {}),
        # It heads every calibrated scenario's chain, the report's among them.
        priority: PRIORITY["calibrate"]
        log:
            "logs/calibration/calibrate.log",
        benchmark:
            "results/benchmarks/calibration/calibrate.tsv"
        conda:
            "../envs/cutterdyn.yaml"
        script:
            "../scripts/calibrate.py"


rule scenario_calibration:
    """A configured model's scenario's unstated parameters fitted to the crossings it claims."""
    input:
        model=scenario_model_record,
        code=rule_sources("scenario_calibration"),
    output:
        "results/study/{scenario}/calibration.json",
    params:
        config=lambda wildcards: {**model_section(wildcards),
                                  "claims": [c for c in MODEL_CLAIMS if c["scenario"] == wildcards.scenario]},
    priority: PRIORITY["calibrate"]
    log:
        "logs/study/calibration_{scenario}.log",
    benchmark:
        "results/benchmarks/study/calibration_{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/scenario_calibration.py"
