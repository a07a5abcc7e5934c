"""Snakemake adapter: each scenario's stability boundaries as critical winding temperatures."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.critical_temperatures import run_critical_temperatures

with one_line_errors():
    run_critical_temperatures(snakemake.params.temperature, snakemake.input.hopf, snakemake.output)
