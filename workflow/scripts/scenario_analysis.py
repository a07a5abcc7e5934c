"""Snakemake adapter: one scenario of a study's configured model analysed."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import auto_runner, one_line_errors
from cutterdyn.stages.scenario_analysis import run_scenario_analysis

with one_line_errors():
    run_scenario_analysis(snakemake.params.config, snakemake.wildcards.scenario, snakemake.params.out_dir, auto_runner(snakemake.threads),
                       snakemake.input.model)
