"""Snakemake adapter: judge the paper's claims for every scenario and write claims.csv."""
import sys

sys.stderr = open(snakemake.log[0], "w")

from cutterdyn.audit import read_audit_csv
from cutterdyn.claims import evaluate_claims, load_claims, read_claim_values, write_claims_csv
from cutterdyn.adapters import one_line_errors

with one_line_errors():
    claims = load_claims()
    audit = read_audit_csv(snakemake.input.audit)
    results = []
    for scenario in snakemake.params.scenarios:
        files = [pattern.format(scenario=scenario) for pattern in snakemake.params.value_patterns]
        results += evaluate_claims(claims, read_claim_values(files), audit,
                                   variants=snakemake.params.variants, scenario=scenario,
                                   fitted=snakemake.params.fitted.get(scenario, []))
    write_claims_csv(results, snakemake.output[0])
