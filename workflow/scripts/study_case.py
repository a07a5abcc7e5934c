"""Snakemake adapter: one simulated case of a study."""
import sys

sys.stderr = open(snakemake.log[0], "w")
sys.stdout = sys.stderr

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.study_case import run_study_case

with one_line_errors():
    run_study_case(snakemake.params.config, snakemake.wildcards.case, snakemake.params.out_dir,
                   snakemake.input.model)
