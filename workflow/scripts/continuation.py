"""Snakemake adapter: the bifurcation picture in R for one scenario, cross-checked by AUTO-07p."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.bifurcation.auto import AutoRunner
from cutterdyn.io import read_csv, read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_continuation

runner = AutoRunner()
if runner.reason:
    print(f"AUTO-07p cross-check skipped: {runner.reason}", file=sys.stderr)
models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
run_continuation(models, read_json(snakemake.input.parameters)["parameters"], snakemake.params.variants,
                 snakemake.params.continuation, tuple(snakemake.params.R_range),
                 read_json(snakemake.input.normal_form), read_csv(snakemake.input.simulations),
                 snakemake.params.out_dir, auto_runner=runner)
