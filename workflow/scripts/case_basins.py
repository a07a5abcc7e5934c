"""Snakemake adapter: a study case's basins of attraction over two states."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.case_basins import run_case_basins

with one_line_errors():
    run_case_basins(snakemake.params.config, snakemake.wildcards.case, snakemake.params.out_dir, snakemake.input.model)
