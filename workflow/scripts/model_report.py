"""Snakemake adapter: a study's report, HTML and PDF."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.files import read_csv, read_json
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.model_report import run_model_report

with one_line_errors():
    records = {r["model"]: r for r in map(read_json, snakemake.input.models)}
    analyses = {a["scenario"]: a for a in map(read_json, snakemake.input.analyses)}
    checks = {a: read_csv(p) for a, p in zip(analyses, snakemake.input.crosschecks)}
    cases = [(read_json(j), f) for j, f in zip(snakemake.input.cases, snakemake.input.figures)]
    charts = [(read_json(j), f) for j, f in zip(snakemake.input.charts, snakemake.input.chart_figures)]
    diagrams = dict(zip(analyses, snakemake.input.diagrams))
    sweeps = [(read_json(j), f) for j, f in zip(snakemake.input.sweeps, snakemake.input.sweep_figures)]
    basins = [(read_json(j), f) for j, f in zip(snakemake.input.basins, snakemake.input.basin_figures)]
    comparisons = [read_json(j) for j in snakemake.input.comparisons]
    calibrations = {c["scenario"]: c for c in map(read_json, snakemake.input.calibrations)}
    figs = list(snakemake.input.uncertainty_figures)
    robustness = [(read_json(s), figs[2 * i], figs[2 * i + 1]) for i, s in enumerate(snakemake.input.uncertainty)]
    run_model_report(snakemake.params.config, records, analyses, read_csv(snakemake.input.claims), checks,
                     snakemake.params.template_dir, snakemake.output.html, snakemake.output.pdf, cases=cases,
                     charts=charts, diagrams=diagrams, robustness=robustness, sweeps=sweeps, basins=basins,
                     comparisons=comparisons, calibrations=calibrations)
