"""Snakemake adapter: the controller design chart of one scenario, cross-checked by AUTO-07p."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import auto_runner, one_line_errors
from cutterdyn.intermediates import read_document
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.chart import run_chart

with one_line_errors():
    runner = auto_runner()
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    p = snakemake.params
    run_chart(models, read_document(snakemake.input.parameters, "parameters")["parameters"], p.variants, p.chart, tuple(p.R_range),
              tuple(p.Kc_range), p.continuation, p.nonlinear, p.temperature, p.simulation, p.out_dir, auto_runner=runner)
