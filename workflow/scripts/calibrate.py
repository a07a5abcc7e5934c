"""Snakemake adapter: run every calibration under each model variant."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.model import load_model
from cutterdyn.stages import run_calibration
from cutterdyn.adapters import one_line_errors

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
