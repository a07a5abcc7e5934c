# How robust each verdict is to what the paper leaves out: the config's uncertainty section's
# samples in chunks (one job each: the SLURM profile spreads them), gathered into the verdict
# probabilities, the Sobol' indices and the figures.


wildcard_constraints:
    chunk=r"\d+",


rule uncertainty_chunk:
    """One chunk of a scenario's Sobol' designs: each sample's Hopf points, l1 and Kn threshold; in
    the bistable design's also its bistable intervals, in the figure-case design's its figure claims."""
    input:
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        fits=uncertainty_fits,
        code=rule_sources("uncertainty_chunk"),
    output:
        main="results/uncertainty/{scenario}/chunks/{chunk}.csv",
        # The smaller designs' blocks of this chunk (bistable, figure_cases), where configured.
        **UNCERTAINTY_DESIGN_CHUNKS,
    params:
        uncertainty=CONFIG.get("uncertainty", {}),
        variant=uncertainty_variant,
        R_range=STABILITY.R_range,
        temperature=CONFIG.get("temperature", {}),
        simulation=CONFIG.get("simulation", {}),
    # A failed chunk is retried alone; the others are kept.
    retries: 1
    # Unprioritized, the chunks ran last and their gather held up the report (357 s against 298 s
    # without the stage, in one pair of cold runs).
    priority: PRIORITY["uncertainty_chunk"]
    log:
        "logs/uncertainty/{scenario}/chunk_{chunk}.log",
    benchmark:
        "results/benchmarks/uncertainty/{scenario}/chunk_{chunk}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/uncertainty_chunk.py"


rule uncertainty:
    """A scenario's samples gathered: verdict probabilities, Sobol' indices, figures."""
    input:
        chunks=uncertainty_chunks,
        bistable=uncertainty_design_chunks("bistable"),
        figure_cases=uncertainty_design_chunks("figure_cases"),
        models=scenario_models,
        parameters="results/stability/{scenario}/parameters.json",
        fits=uncertainty_fits,
        code=rule_sources("uncertainty"),
    output:
        samples="results/uncertainty/{scenario}/samples.csv",
        verdicts="results/uncertainty/{scenario}/verdicts.csv",
        sensitivity="results/uncertainty/{scenario}/sensitivity.csv",
        summary="results/uncertainty/{scenario}/summary.json",
        files=expand("results/uncertainty/{{scenario}}/{name}", name=UNCERTAINTY_OUTPUTS),
    params:
        uncertainty=CONFIG.get("uncertainty", {}),
        variant=uncertainty_variant,
        R_range=STABILITY.R_range,
        temperature=CONFIG.get("temperature", {}),
        simulation=CONFIG.get("simulation", {}),
        out_dir=lambda wildcards: f"results/uncertainty/{wildcards.scenario}",
    priority: PRIORITY["uncertainty"]
    log:
        "logs/uncertainty/{scenario}/gather.log",
    benchmark:
        "results/benchmarks/uncertainty/{scenario}/gather.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/uncertainty.py"



rule scenario_uncertainty:
    """A configured model's scenario under its sampled parameters: each sample's crossings and l1,
    its claims judged, their verdict probabilities and the Sobol' indices."""
    input:
        model=scenario_model_record,
        code=rule_sources("scenario_uncertainty"),
    output:
        summary="results/study/{scenario}/uncertainty/summary.json",
        samples="results/study/{scenario}/uncertainty/samples.csv",
        verdicts="results/study/{scenario}/uncertainty/verdicts.csv",
        sensitivity="results/study/{scenario}/uncertainty/sensitivity.csv",
        figures=multiext("results/study/{scenario}/uncertainty/", "verdicts.png", "tornado.png"),
    params:
        config=model_uncertainty_section,
        out_dir=lambda wildcards: f"results/study/{wildcards.scenario}/uncertainty",
    priority: PRIORITY["uncertainty"]
    log:
        "logs/study/uncertainty_{scenario}.log",
    benchmark:
        "results/benchmarks/study/uncertainty_{scenario}.tsv"
    conda:
        "../envs/cutterdyn.yaml"
    script:
        "../scripts/scenario_uncertainty.py"
