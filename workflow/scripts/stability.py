"""Snakemake adapter: the stability stage for one scenario."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.scenarios import apply_fit
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.stability import run_stability

with one_line_errors():
    spec = snakemake.params.scenario
    fit = read_document(snakemake.input.fit[0], "fit") if snakemake.input.fit else None
    params, provenance = apply_fit(spec, fit)
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    pattern = snakemake.params.map_pattern
    run_stability(
        models, params, provenance, snakemake.params.variants, snakemake.params.stability, spec["title"],
        out={
            "hopf": snakemake.output.hopf,
            "claims": snakemake.output.claims,
            "equilibria": snakemake.output.equilibria,
            "scan": snakemake.output.scan,
            "parameters": snakemake.output.parameters,
            "gains": snakemake.output.gains,
            "map_csv": pattern + ".csv",
            "map_png": pattern + ".png",
            "map_svg": pattern + ".svg",
        },
    )
