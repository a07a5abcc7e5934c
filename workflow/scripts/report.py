"""Snakemake adapter: collect the results and render the report (HTML and PDF)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.report import run_report

with one_line_errors():
    run_report("results", snakemake.params.config, snakemake.input.equations,
               Path(snakemake.input.templates[0]).parent,  # <project>/report
               snakemake.input.benchmarks, snakemake.output.html, snakemake.output.pdf)
