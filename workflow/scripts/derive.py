"""Snakemake adapter: derive the models, write the steps, the models and the audit."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.derive import run_derive

with one_line_errors():
    run_derive(snakemake.output.steps, snakemake.output.tex, snakemake.output.audit, snakemake.params.model_pattern)
