"""Snakemake adapter: two configured models of one system side by side."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.files import read_json
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.compare_models import run_compare_models

with one_line_errors():
    run_compare_models(snakemake.params.config, snakemake.wildcards.comparison, snakemake.input.models,
                       [read_json(a) for a in snakemake.input.analyses], snakemake.params.out_dir)
