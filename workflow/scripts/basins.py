"""Snakemake adapter: basins of the bistable case for one scenario and variant."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document, read_table
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.basins import run_basins

with one_line_errors():
    branch = read_table(snakemake.input.branch, "branch")
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    run_basins(models, read_document(snakemake.input.parameters, "parameters")["parameters"], snakemake.wildcards.variant,
               snakemake.params.simulation, snakemake.params.basins, branch, dict(snakemake.output.items()))
