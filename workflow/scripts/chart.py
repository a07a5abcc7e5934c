"""Snakemake adapter: the controller design chart of one scenario, cross-checked by AUTO-07p."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.bifurcation.auto import AutoRunner
from cutterdyn.io import read_json
from cutterdyn.model import load_model
from cutterdyn.stages import run_chart

runner = AutoRunner()
if runner.reason:
    print(f"AUTO-07p cross-check skipped: {runner.reason}", file=sys.stderr)
models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
p = snakemake.params
run_chart(models, read_json(snakemake.input.parameters)["parameters"], p.variants, p.chart, tuple(p.R_range),
          tuple(p.Kc_range), p.continuation, p.nonlinear, p.temperature, p.simulation, p.out_dir, auto_runner=runner)
