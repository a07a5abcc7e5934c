"""Snakemake adapter: judge the paper's claims for every scenario and write claims.csv."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.claims import run_claims

with one_line_errors():
    run_claims(snakemake.input.audit, snakemake.params.scenarios, snakemake.params.variants,
               snakemake.params.value_patterns, snakemake.params.fitted, snakemake.output[0])
