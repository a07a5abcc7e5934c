"""Snakemake adapter: the figure cases of one scenario."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_simulations

models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
run_simulations(models, read_json(snakemake.input.parameters)["parameters"], snakemake.params.variants,
                snakemake.params.simulation, read_json(snakemake.input.normal_form), snakemake.params.title,
                snakemake.params.out_dir)
