"""Snakemake adapter: collect the results and render the report (HTML and PDF)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.report import collect_provenance, collect_report, preload_equations, write_report
from cutterdyn.adapters import one_line_errors
from cutterdyn.io import read_json

with one_line_errors():
    preload_equations(read_json(snakemake.input.equations))
    templates = Path(snakemake.input.templates[0]).parent  # <project>/report
    provenance = collect_provenance(snakemake.params.config, templates.parent, snakemake.input.benchmarks,
                                    "results/benchmarks")
    data = collect_report("results", snakemake.params.config, provenance)
    write_report(data, templates, snakemake.output.html, snakemake.output.pdf)
