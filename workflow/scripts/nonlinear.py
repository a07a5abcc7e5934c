"""Snakemake adapter: the nonlinear stage for one scenario."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document, read_table
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.nonlinear import run_nonlinear

with one_line_errors():
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    rows = read_table(snakemake.input.hopf, "hopf_points")
    run_nonlinear(models, read_document(snakemake.input.parameters, "parameters")["parameters"], rows, snakemake.params.variants,
                  snakemake.params.nonlinear, out=dict(snakemake.output.items()))
