"""Snakemake adapter: the nonlinear stage for one scenario."""
import csv
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_nonlinear

models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
with open(snakemake.input.hopf, newline="") as fh:
    rows = list(csv.DictReader(fh))
run_nonlinear(models, read_json(snakemake.input.parameters)["parameters"], rows, snakemake.params.variants,
              snakemake.params.nonlinear, out=dict(snakemake.output.items()))
