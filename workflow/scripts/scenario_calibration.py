"""Snakemake adapter: a configured model's scenario's unstated parameters fitted to its claims."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.scenario_calibration import run_scenario_calibration

with one_line_errors():
    run_scenario_calibration(snakemake.params.config, snakemake.wildcards.scenario, snakemake.output[0],
                             snakemake.input.model)
