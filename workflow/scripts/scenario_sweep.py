"""Snakemake adapter: where a configured model's scenario's claims hold over its swept parameter."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.scenario_sweep import run_scenario_sweep

with one_line_errors():
    run_scenario_sweep(snakemake.params.config, snakemake.wildcards.scenario, snakemake.params.out_dir,
                       snakemake.input.model)
