"""Snakemake adapter: a study's model written with its derivation."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.model_record import run_model_record

with one_line_errors():
    run_model_record(snakemake.params.config, snakemake.wildcards.model, snakemake.output[0])
