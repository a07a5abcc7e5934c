"""Snakemake adapter: a study's model written with its derivation."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.study_model import run_study_model

with one_line_errors():
    run_study_model(snakemake.params.config, snakemake.wildcards.model, snakemake.output[0])
