"""Snakemake adapter: a scenario's models under its own controller and load laws."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.laws import run_laws

with one_line_errors():
    models = [load_model(p) for p in snakemake.input.models]
    run_laws({m.variant: m for m in models if m.system == "original"}, snakemake.params.laws,
             f"laws of {snakemake.wildcards.lawset}", snakemake.params.model_pattern, snakemake.output.summary)
