"""Snakemake adapter: the bifurcation picture in R for one scenario, cross-checked by AUTO-07p."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import auto_runner, one_line_errors
from cutterdyn.intermediates import read_document, read_table
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.continuation import run_continuation

with one_line_errors():
    runner = auto_runner()
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    run_continuation(models, read_document(snakemake.input.parameters, "parameters")["parameters"], snakemake.params.variants,
                     snakemake.params.continuation, tuple(snakemake.params.R_range),
                     read_document(snakemake.input.normal_form, "normal_form"),
                     read_table(snakemake.input.simulations, "simulation_summary"),
                     snakemake.params.out_dir, auto_runner=runner, simulation=snakemake.params.simulation)
