"""Snakemake adapter: a study's claims judged."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.files import read_json
from cutterdyn.pipeline.adapters import one_line_errors
from cutterdyn.stages.model_claims import run_model_claims

with one_line_errors():
    analyses = {a["scenario"]: a for a in map(read_json, snakemake.input.analyses)}
    cases = {c["case"]: c for c in map(read_json, snakemake.input.cases)}
    run_model_claims(snakemake.params.claims, analyses, snakemake.output[0], cases)
