"""Snakemake adapter: one simulated case of a study."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.simulate_case import run_simulate_case

with one_line_errors():
    run_simulate_case(snakemake.params.config, snakemake.wildcards.case, snakemake.params.out_dir,
                   snakemake.input.model)
