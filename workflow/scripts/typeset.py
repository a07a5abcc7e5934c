"""Snakemake adapter: typeset the report's equations ahead of the report."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.typeset import run_typeset

with one_line_errors():
    run_typeset("results", snakemake.params.focus, snakemake.params.variants, snakemake.output[0])
