"""Snakemake adapter: the figure cases of one scenario."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.simulate import run_simulations

with one_line_errors():
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    run_simulations(models, read_document(snakemake.input.parameters, "parameters")["parameters"], snakemake.params.variants,
                    snakemake.params.simulation, read_document(snakemake.input.normal_form, "normal_form"),
                    snakemake.params.out_dir)
