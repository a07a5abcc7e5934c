"""Snakemake adapter: the figure of every case of one scenario, from its trajectories."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.case_figures import draw_case_figures

with one_line_errors():
    draw_case_figures(snakemake.input.summary, dict(zip(snakemake.params.cases, snakemake.input.trajectories)),
                      snakemake.params.variants, snakemake.params.title, snakemake.params.out_dir)
