"""Snakemake adapter: basins of the bistable case for one scenario and variant."""
import csv
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_basins

with open(snakemake.input.branch, newline="") as fh:
    branch = list(csv.DictReader(fh))
models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
run_basins(models, read_json(snakemake.input.parameters)["parameters"], snakemake.wildcards.variant,
           snakemake.params.simulation, snakemake.params.basins, branch, dict(snakemake.output.items()))
