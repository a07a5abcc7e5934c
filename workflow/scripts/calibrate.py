"""Snakemake adapter: run every calibration under each model variant, and compare them."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.intermediates import read_document
from cutterdyn.model.state_model import load_model
from cutterdyn.stages.calibrate import compare_calibrations, run_calibration

with one_line_errors():
    loaded = {}  # calibrations on the same base scenario's laws share its models
    for name, spec in snakemake.params.specs.items():
        for path in snakemake.params.models[name]:
            if path not in loaded:
                loaded[path] = load_model(path)
        models = {(m.variant, m.system): m for m in (loaded[p] for p in snakemake.params.models[name])}
        for variant in snakemake.params.variants:
            run_calibration(name, {**spec, "variant": variant}, snakemake.params.bases[name], models,
                            snakemake.params.stability, snakemake.params.fit_pattern.format(calibration=name,
                                                                                             variant=variant))
    # From the files, as every later stage reads them.
    compare_calibrations([read_document(p, "fit") for p in snakemake.output.fits], snakemake.output.comparison)
