"""Snakemake adapter: typeset the report's equations ahead of the report."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.adapters import one_line_errors
from cutterdyn.report import typeset_report

with one_line_errors():
    typeset_report("results", snakemake.params.focus, snakemake.params.variants, snakemake.output[0])
