"""Snakemake adapter: a study scenario's design chart."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.scenario_chart import run_scenario_chart

with one_line_errors():
    run_scenario_chart(snakemake.params.config, snakemake.wildcards.scenario, snakemake.params.out_dir,
                    snakemake.input.model)
