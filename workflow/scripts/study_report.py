"""Snakemake adapter: a study's report, HTML and PDF."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.files import read_csv, read_json
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.report.render import write_report
from cutterdyn.stages.study import study_report_data

with one_line_errors():
    config = snakemake.params.config
    analyses = {a["scenario"]: a for a in map(read_json, snakemake.input.analyses)}
    checks = {a: read_csv(p) for a, p in zip(analyses, snakemake.input.crosschecks)}
    data = study_report_data(config, analyses, config.get("claims", []), read_csv(snakemake.input.claims), checks)
    write_report(data, snakemake.params.template_dir, snakemake.output.html, snakemake.output.pdf,
                 template="study.html.j2")
