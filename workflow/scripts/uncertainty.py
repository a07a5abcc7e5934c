"""Snakemake adapter: a scenario's uncertainty samples gathered."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.files import read_json
from cutterdyn.intermediates import read_document
from cutterdyn.model.state_model import load_model
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.uncertainty import run_uncertainty

with one_line_errors():
    p = snakemake.params
    models = {m.system: m for m in map(load_model, snakemake.input.models) if m.variant == p.variant}
    fits = {f["name"]: f for f in map(read_json, snakemake.input.fits)}
    run_uncertainty(models, read_document(snakemake.input.parameters, "parameters")["parameters"], p.uncertainty,
                    snakemake.wildcards.scenario, snakemake.input.chunks, p.R_range, p.temperature, fits, p.out_dir,
                    snakemake.input.bistable, snakemake.input.figure_cases, p.simulation)
