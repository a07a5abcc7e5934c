"""Snakemake adapter: run one calibration under each model variant."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.model import load_model
from cutterdyn.stages import run_calibration
from cutterdyn.adapters import one_line_errors

with one_line_errors():
    models = {(m.variant, m.system): m for m in map(load_model, snakemake.input.models)}
    for variant, out in zip(snakemake.params.variants, snakemake.output.fits):
        run_calibration(snakemake.wildcards.calibration, {**snakemake.params.spec, "variant": variant},
                        snakemake.params.base, models, snakemake.params.stability, out)
