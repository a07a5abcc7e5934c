"""Snakemake adapter: limit-cycle continuation for one scenario."""
import csv
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.io import read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_continuation


def rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
run_continuation(models, read_json(snakemake.input.parameters)["parameters"], rows(snakemake.input.hopf),
                 snakemake.params.variants, snakemake.params.continuation, tuple(snakemake.params.R_range),
                 read_json(snakemake.input.normal_form), rows(snakemake.input.simulations), snakemake.params.out_dir)
