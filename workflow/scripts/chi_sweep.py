"""Snakemake adapter: the chi sweep of one scenario and variant."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document, read_table
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.chi_sweep import run_chi_sweep

with one_line_errors():
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    print(f"chi sweep: scenario {snakemake.wildcards.scenario}, variant {snakemake.wildcards.variant}", file=sys.stderr)
    run_chi_sweep(models, read_document(snakemake.input.parameters, "parameters")["parameters"], snakemake.wildcards.variant,
                  snakemake.params.simulation, dict(snakemake.output.items()),
                  read_table(snakemake.input.lyapunov, "lyapunov"),
                  read_document(snakemake.input.normal_form, "normal_form").get(snakemake.wildcards.variant))
