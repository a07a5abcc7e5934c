"""Snakemake adapter: a configured model's scenario under its sampled parameters."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.scenario_uncertainty import run_scenario_uncertainty

with one_line_errors():
    run_scenario_uncertainty(snakemake.params.config, snakemake.wildcards.scenario, snakemake.params.out_dir,
                             snakemake.input.model)
